#include "ehagp/io/reference_csv.hpp"

#include <algorithm>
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
  // The regular-file check comes first: a FIFO or a device is never opened (opening a FIFO blocks).
  explicit ReferenceReader(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) fail_file("is not a regular file");
    in_.open(path, std::ios::binary);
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
        // The messages never quote the file (it may be any file a scenario names): the column and the rule only.
        if (!parse_number(cell, v) || !std::isfinite(v)) {
          fail("cell " + std::to_string(k + 1) + " (" + std::string(kColumns[k]) +
               ") is not a finite number: expected a number in every cell");
        }
        if (k == 0 && !c.t.empty() && !(v > c.t.back())) {
          fail("t is not after the row before: t must increase strictly");
        }
        out[k]->push_back(v);
        if (comma != std::string_view::npos) rest.remove_prefix(comma + 1);
      }
    }
    if (in_.bad()) fail("read error");
    return c;
  }

 private:
  // 2 or 5, or fails (naming the cells, never their text).
  std::size_t header_width(const std::string& line) const {
    std::string_view rest(line);
    std::size_t cells = 0;
    std::size_t matching = 0;  // leading cells that are the expected names
    for (;;) {
      const std::size_t comma = rest.find(',');
      const std::string_view cell = trim_cell(rest.substr(0, comma));
      if (matching == cells && cells < kColumns.size() && cell == kColumns[cells]) ++matching;
      ++cells;
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    if (matching != cells || (cells != 2 && cells != 5)) {
      fail("the header (" + std::to_string(cells) + " cell(s)) is not the expected one" +
           (matching < cells && matching < kColumns.size()
                ? ": cell " + std::to_string(matching + 1) + " should be \"" + std::string(kColumns[matching]) + "\""
                : std::string()) +
           "; expected " + kExpected);
    }
    return cells;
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

// The knots of sampled_reference.hpp lie every smoothing_s / 2 over the file's span: at most
// kMaxReferenceKnots, so a tiny smoothing_s is a bad input, not an allocation of billions.
void check_knot_count(const ReferenceColumns& c, double smoothing_s, const std::string& path) {
  if (!c.velocity.empty() || c.t.size() < 2 || !(std::isfinite(smoothing_s) && smoothing_s > 0.0)) return;
  const double span = c.t.back() - c.t.front();
  const double knots = std::ceil(span / (0.5 * std::min(smoothing_s, span)));
  if (knots <= static_cast<double>(kMaxReferenceKnots)) return;
  const std::string least = shortest_double(2.0 * span / static_cast<double>(kMaxReferenceKnots));
  throw FieldError("trajectory.smoothing_s", shortest_double(smoothing_s), ">= " + least + " s",
                   path + ": trajectory.smoothing_s = " + shortest_double(smoothing_s) + " s over the file's " +
                       shortest_double(span) + " s needs " + shortest_double(knots) + " knots (one every smoothing_s / 2), " +
                       "more than the " + std::to_string(kMaxReferenceKnots) + " allowed: it must be >= " + least + " s");
}

}  // namespace

std::shared_ptr<const SampledReference> read_reference_csv(const std::string& path, double smoothing_s) {
  const ReferenceColumns columns = ReferenceReader(path).read();
  check_knot_count(columns, smoothing_s, path);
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
