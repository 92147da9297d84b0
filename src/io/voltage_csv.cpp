#include "ehagp/io/voltage_csv.hpp"

#include "ehagp/io/csv_cells.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/text_file.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ehagp {
namespace {

constexpr std::size_t kMaxLineLength = 4096;

std::string trim(const std::string& s) { return std::string(trim_cell(s)); }

}  // namespace

CsvVoltageSource::CsvVoltageSource(const std::string& path)
    : file_(std::make_unique<std::ifstream>(path, std::ios::binary)), in_(file_.get()), name_(path) {
  refuse_directory(path, "a CSV voltage file with header t,u");
  if (!*file_) throw InputError(path + ": cannot open the voltage file: it must be a readable CSV with header t,u");
  read_header();
}

CsvVoltageSource::CsvVoltageSource(std::istream& in, std::string source_name) : in_(&in), name_(std::move(source_name)) {
  read_header();
}

void CsvVoltageSource::fail(const std::string& what) const {
  throw InputError(name_ + ":" + std::to_string(line_) + ": " + what);
}

bool CsvVoltageSource::read_line(std::string& line) {
  line.clear();
  char ch = 0;
  bool any = false;
  while (in_->get(ch)) {
    any = true;
    if (ch == '\n') break;
    if (ch == '\0') {
      ++line_;
      fail("contains a NUL byte: the voltage file must be CSV text");
    }
    line.push_back(ch);
    if (line.size() > kMaxLineLength) {
      ++line_;
      fail("line longer than " + std::to_string(kMaxLineLength) + " characters: expected two numbers t,u");
    }
  }
  if (!any) return false;
  ++line_;
  return true;
}

void CsvVoltageSource::read_header() {
  std::string line;
  if (!read_line(line)) {
    line_ = 1;
    fail("the file is empty: expected the header t,u");
  }
  strip_byte_order_mark(line);
  const auto comma = line.find(',');
  const std::string a = trim(line.substr(0, comma));
  const std::string b = comma == std::string::npos ? "" : trim(line.substr(comma + 1));
  if (a != "t" || b != "u") fail("header is \"" + trim(line) + "\": expected exactly t,u (time in s, voltage in V)");
}

bool CsvVoltageSource::next(VoltageSample& out) {
  std::string line;
  while (read_line(line)) {
    const std::string row = trim(line);
    if (row.empty()) continue;  // blank lines (e.g. a trailing newline) are skipped
    const auto comma = row.find(',');
    if (comma == std::string::npos || row.find(',', comma + 1) != std::string::npos) {
      fail("row \"" + row + "\" must have exactly two columns t,u");
    }
    double values[2] = {0.0, 0.0};
    const std::string cells[2] = {trim(row.substr(0, comma)), trim(row.substr(comma + 1))};
    for (int i = 0; i < 2; ++i) {
      if (!parse_number(cells[i], values[i])) {
        fail(std::string(i == 0 ? "t" : "u") + " = \"" + cells[i] + "\" is not a number");
      }
      if (!std::isfinite(values[i])) {
        fail(std::string(i == 0 ? "t" : "u") + " = " + cells[i] + " is not allowed: it must be finite");
      }
    }
    if (has_previous_ && !(values[0] > previous_t_)) {
      std::ostringstream os;
      os.precision(17);
      os << "t = " << values[0] << " s does not increase (previous row: t = " << previous_t_ << " s)";
      fail(os.str());
    }
    has_previous_ = true;
    previous_t_ = values[0];
    out = {values[0], values[1]};
    return true;
  }
  if (in_->bad()) fail("read error");
  return false;
}

}  // namespace ehagp
