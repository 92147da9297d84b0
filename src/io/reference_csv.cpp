#include "ehagp/io/reference_csv.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/io/csv_cells.hpp"
#include "ehagp/io/errors.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxLineLength = 4096;
constexpr std::array<std::string_view, 5> kColumns{"t", "xd", "xd_dot", "xd_ddot", "xd_dddot"};
constexpr const char* kExpected = "t,xd or t,xd,xd_dot,xd_ddot,xd_dddot (s, m, m/s, m/s^2, m/s^3)";

class ReferenceReader {
 public:
  explicit ReferenceReader(const std::string& path) : in_(path, std::ios::binary), path_(path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) fail_file("is not a regular file");
    if (!in_) fail_file("cannot be opened");
  }

  ReferenceColumns read() {
    std::string line;
    if (!next_line(line)) fail("the file is empty: expected the header " + std::string(kExpected));
    strip_byte_order_mark(line);
    const std::size_t width = header_width(line);
    ReferenceColumns c;
    std::array<std::vector<double>*, 5> out{&c.t, &c.position, &c.velocity, &c.acceleration, &c.jerk};
    while (next_line(line)) {
      if (trim_cell(line).empty()) continue;  // blank lines (a trailing newline) are skipped
      if (c.t.size() == kMaxReferenceRows) {
        fail("more than " + std::to_string(kMaxReferenceRows) + " rows: a reference file may have at most that many");
      }
      std::string_view rest(line);
      for (std::size_t k = 0; k < width; ++k) {
        const std::size_t comma = rest.find(',');
        if ((comma == std::string_view::npos) != (k + 1 == width)) {
          fail("the row does not have " + std::to_string(width) + " cells, as the header");
        }
        const std::string_view cell = trim_cell(rest.substr(0, comma));
        double v = 0.0;
        if (!parse_number(cell, v) || !std::isfinite(v)) {
          fail(std::string(kColumns[k]) + " = \"" + std::string(cell) + "\" is not a finite number");
        }
        if (k == 0 && !c.t.empty() && !(v > c.t.back())) {
          fail("t = " + std::string(cell) + " is not after the row before (t = " + shortest_double(c.t.back()) +
               "): t must increase strictly");
        }
        out[k]->push_back(v);
        if (comma != std::string_view::npos) rest.remove_prefix(comma + 1);
      }
    }
    if (in_.bad()) fail("read error");
    return c;
  }

 private:
  // 2 or 5, or fails.
  std::size_t header_width(const std::string& line) const {
    std::string names;
    std::string_view rest(line);
    std::size_t width = 0;
    for (;;) {
      const std::size_t comma = rest.find(',');
      const std::string_view cell = trim_cell(rest.substr(0, comma));
      names += std::string(names.empty() ? "" : ",") + std::string(cell);
      if (width >= kColumns.size() || cell != kColumns[width]) width = kColumns.size() + 1;
      ++width;
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (width != 2 && width != 5) fail("the header is \"" + names + "\": expected " + kExpected);
    return width;
  }

  bool next_line(std::string& line) {
    line.clear();
    char ch = 0;
    bool any = false;
    while (in_.get(ch)) {
      any = true;
      if (ch == '\n') break;
      if (ch == '\0') fail_next("contains a NUL byte: a reference file must be CSV text");
      line.push_back(ch);
      if (line.size() > kMaxLineLength) {
        fail_next("line longer than " + std::to_string(kMaxLineLength) + " characters: expected " + kExpected);
      }
    }
    if (any) ++line_;
    return any;
  }

  [[noreturn]] void fail_next(const std::string& what) {
    ++line_;
    fail(what);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_ == 0 ? 1 : line_) + ": " + what);
  }
  [[noreturn]] void fail_file(const std::string& what) const {
    throw InputError(path_ + ": " + what + ": trajectory.file must be a readable CSV file with the header " + kExpected);
  }

  std::ifstream in_;
  std::string path_;
  std::size_t line_ = 0;
};

}  // namespace

std::shared_ptr<const SampledReference> read_reference_csv(const std::string& path, double smoothing_s) {
  const ReferenceColumns columns = ReferenceReader(path).read();
  try {
    return std::make_shared<const SampledReference>(columns, smoothing_s, path);
  } catch (const FieldError&) {
    throw;  // trajectory.smoothing_s: the scenario loader locates it
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

void load_reference_file(TrajectoryParams& trajectory, const std::filesystem::path& base_dir) {
  if (trajectory.kind != TrajectoryKind::kCsv || trajectory.file.empty()) return;
  fs::path file(trajectory.file);
  if (file.is_relative()) file = base_dir.empty() ? fs::absolute(file) : fs::absolute(base_dir / file);
  trajectory.file = file.lexically_normal().string();
  const auto& held = trajectory.samples;
  if (held && held->source() == trajectory.file &&
      (held->derivatives_given() || held->smoothing_s() == trajectory.smoothing_s)) {
    return;
  }
  trajectory.samples = read_reference_csv(trajectory.file, trajectory.smoothing_s);
}

}  // namespace ehagp
