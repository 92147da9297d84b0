#include "ehagp/record/csv_writer.hpp"

#include <cmath>
#include <stdexcept>

#include "ehagp/common/text.hpp"

namespace ehagp {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(path), columns_(columns.size()) {
  std::string header;
  for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
  raw_row(header);
}

void CsvWriter::row(std::span<const double> cells) {
  if (cells.size() != columns_) {
    throw std::invalid_argument(file_.path() + ": a row of " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(columns_) + " columns");
  }
  line_.clear();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line_ += ',';
    if (std::isfinite(cells[i])) append_shortest_double(line_, cells[i]);
  }
  raw_row(line_);
}

void CsvWriter::raw_row(const std::string& line) {
  std::ostream& os = file_.stream();
  os << line << '\n';
  if (!os) throw std::runtime_error(file_.path() + ": writing failed (disk full?)");
}

void CsvWriter::commit() { file_.commit(); }

}  // namespace ehagp
