#include "ehagp/control/calibrated_gain.hpp"

#include <algorithm>
#include <cmath>

namespace ehagp {

void ConformalGain::observe(double residual, double sigma) noexcept {
  if (!std::isfinite(residual) || !std::isfinite(sigma)) return;
  const double miss = std::abs(residual) > beta_ * sigma ? 1.0 : 0.0;
  beta_ = std::max(0.0, beta_ + step_ * (miss - alpha_));  // the quantile tracker's step
}

double uniform_bound_scale(double points, double delta) noexcept {
  return std::sqrt(2.0 * std::log(points / delta));
}

}  // namespace ehagp
