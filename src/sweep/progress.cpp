#include "ehagp/sweep/progress.hpp"

#include <cmath>

#include "ehagp/common/text.hpp"

namespace ehagp {

std::string progress_line(const SweepProgress& p, std::size_t bar_width) {
  const double share = p.total > 0 ? static_cast<double>(p.done) / static_cast<double>(p.total) : 1.0;
  const auto filled = static_cast<std::size_t>(std::round(share * static_cast<double>(bar_width)));
  std::string bar(bar_width + 2, '-');
  bar.front() = '[';
  bar.back() = ']';
  bar.replace(1, filled, filled, '#');
  const double rate = p.elapsed_s > 0.0 ? static_cast<double>(p.done) / p.elapsed_s : 0.0;
  std::string eta = "ETA -";
  if (rate > 0.0) {
    const double left = static_cast<double>(p.total - p.done) / rate;
    eta = left < 120.0 ? "ETA " + fixed(left, 0) + " s" : "ETA " + fixed(left / 60.0, 0) + " min";
  }
  return bar + "  " + std::to_string(p.done) + "/" + std::to_string(p.total) + " runs  " + fixed(rate, 1) +
         " runs/s  " + eta;
}

}  // namespace ehagp
