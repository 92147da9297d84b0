#include "ehagp/control/gp_window.hpp"

#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "ehagp/control/controller.hpp"
#include "ehagp/control/gp_features.hpp"

namespace ehagp {
namespace {

constexpr const char* kMagic = "ehagp-gp-window";
constexpr int kVersion = 1;

class LineReader {
 public:
  LineReader(std::istream& is, const std::string& source) : is_(is), source_(source) {}

  // The next line as a stream; throws naming what was expected at the end of the input.
  std::istringstream next(const char* expected) {
    std::string line;
    ++line_;
    if (!std::getline(is_, line)) fail(expected, "the input ends");
    return std::istringstream(line);
  }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw std::invalid_argument(source_ + ":" + std::to_string(line_) + ": expected " + expected + ", but " + found);
  }
  // "key value" with value in [lo, hi].
  std::size_t count(const char* key, std::size_t lo, std::size_t hi) {
    const std::string expected = std::string("\"") + key + " N\" with N in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "]";
    std::istringstream row = next(expected.c_str());
    std::string name;
    long long n = -1;
    if (!(row >> name >> n) || name != key || n < static_cast<long long>(lo) || n > static_cast<long long>(hi) ||
        !at_end(row)) {
      fail(expected, "the line is \"" + row.str() + "\"");
    }
    return static_cast<std::size_t>(n);
  }
  static bool at_end(std::istringstream& row) {
    row >> std::ws;
    return row.eof();
  }

 private:
  std::istream& is_;
  const std::string& source_;
  std::size_t line_ = 0;
};

}  // namespace

void write_gp_window(std::ostream& os, const GpWindow& window) {
  os.precision(std::numeric_limits<double>::max_digits10);
  os << kMagic << ' ' << kVersion << '\n' << "input_dim " << window.input_dim << '\n' << "pairs " << window.size() << '\n';
  for (std::size_t i = 0; i < window.size(); ++i) {
    for (double v : window.input(i)) os << v << ' ';
    os << window.targets[i] << '\n';
  }
  if (!os) throw std::runtime_error("writing the GP window failed");
}

GpWindow read_gp_window(std::istream& is, const std::string& source) {
  LineReader reader(is, source);
  const std::string header = std::string("\"") + kMagic + " " + std::to_string(kVersion) + "\"";
  {
    std::istringstream row = reader.next(header.c_str());
    std::string magic;
    int version = 0;
    if (!(row >> magic >> version) || magic != kMagic || version != kVersion || !LineReader::at_end(row)) {
      reader.fail(header, "the line is \"" + row.str() + "\"");
    }
  }
  GpWindow w;
  w.input_dim = reader.count("input_dim", 1, kMaxGpFeatures);
  const std::size_t pairs = reader.count("pairs", 0, kMaxGpWindow);
  w.inputs.reserve(pairs * w.input_dim);
  w.targets.reserve(pairs);
  const std::string expected = std::to_string(w.input_dim + 1) + " finite numbers (the features, then the target)";
  for (std::size_t i = 0; i < pairs; ++i) {
    std::istringstream row = reader.next(expected.c_str());
    for (std::size_t j = 0; j <= w.input_dim; ++j) {
      double v = 0.0;
      if (!(row >> v) || !std::isfinite(v)) reader.fail(expected, "the line is \"" + row.str() + "\"");
      (j < w.input_dim ? w.inputs : w.targets).push_back(v);
    }
    if (!LineReader::at_end(row)) reader.fail(expected, "the line is \"" + row.str() + "\"");
  }
  return w;
}

}  // namespace ehagp
