#pragma once
// A CSV file of numbers written row by row and renamed into place by commit()
// (AtomicFile): one header line, then one line per row, each cell the
// shortest round-trip decimal (common/text.hpp), empty for NaN (a value the
// row does not have). The log.csv writer (log_csv_writer.hpp) and the rig
// processes' tables (timing.csv) are written by it.

#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "ehagp/record/atomic_file.hpp"

namespace ehagp {

class CsvWriter {
 public:
  // Throws InputError/std::runtime_error as AtomicFile does.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  // One row of exactly as many cells as columns (else std::invalid_argument);
  // throws std::runtime_error as soon as a write fails (a full disk). Allocates
  // nothing once the line buffer has grown to the longest row.
  void row(std::span<const double> cells);
  void row(std::initializer_list<double> cells) { row(std::span<const double>(cells.begin(), cells.size())); }
  // The line built by the caller (cells already joined, no newline): the
  // log.csv writer's rows, whose last cell is an integer.
  void raw_row(const std::string& line);
  void commit();  // flush, check, rename (AtomicFile::commit)
  const std::string& path() const { return file_.path(); }

 private:
  AtomicFile file_;
  std::size_t columns_;
  std::string line_;
};

}  // namespace ehagp
