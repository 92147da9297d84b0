#pragma once
// The logs' numbers handed to the figure script compare starts before its runs (StartedFigureScript): as each run
// streams its log.csv, the same rows' values are kept here (log_row_values, every column but flags; a value that is
// not finite as NaN, which is what tools/run_logs.py reads from the CSV's empty cell), and written, once the runs
// are done, into an anonymous file the script inherits (its --columns-fd). The script takes them from there instead
// of parsing the CSVs again (tools/run_logs.py, read_column_file: 0.08 s of CPU on compare's path), and reads a
// log.csv only for a run the file does not hold. The same numbers either way: a log's cells are the shortest text
// that reads back as the same double.

#include <cstddef>
#include <string>
#include <vector>

#include "ehagp/record/tick_sink.hpp"

namespace ehagp::cli {

// One run's values: kLogValueColumns doubles a row, row after row.
struct RunColumns {
  std::size_t dir = 0;  // the compare folder's place among the script's DIR arguments
  std::string name;     // the run's subfolder in it (its controller kind)
  std::vector<double> values;
};

// The most values a run keeps for the script: 2^21 (16 MB, 104 857 rows: a 90 s run at 1 kHz). A longer run keeps
// none, and the script reads its log.csv: memory stays bounded whatever the duration.
inline constexpr std::size_t kMaxKeptValues = std::size_t{1} << 21;

// Appends every row's values to *values (NaN for a value that is not finite); past kMaxKeptValues it empties
// *values, releases its memory and keeps nothing more.
class ColumnKeeper final : public TickSink {
 public:
  explicit ColumnKeeper(std::vector<double>& values) : values_(values) {}
  void on_tick(const TickRecord& row) override;

 private:
  std::vector<double>& values_;
  bool full_ = false;
};

// The file's text head: "ehagp figure columns 1", the value columns' names (comma-separated), one line
// "DIR ROWS NAME" per run, then an empty line; the runs' values follow as float64 in this machine's byte order,
// in the order of those lines.
std::string column_file_head(const std::vector<RunColumns>& runs);

// Writes the head and the values at the start of the file fd (pwrite: the offset the script shares is not moved);
// false when a write fails, the file then truncated to nothing (the script reads the CSVs).
bool write_column_file(int fd, const std::vector<RunColumns>& runs);

}  // namespace ehagp::cli
