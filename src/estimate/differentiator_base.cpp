#include "ehagp/estimate/differentiator_base.hpp"

#include <cmath>
#include <limits>

namespace ehagp {

void DifferentiatorBase::update(double y, double tau) noexcept {
  if (!initialized_) {
    if (!std::isfinite(y)) {
      ++rejected_;
      return;
    }
    z_.fill(0.0);
    z_[0] = y;
    restart(y);
    initialized_ = true;
    return;
  }
  if (!std::isfinite(y) || !std::isfinite(tau) || tau <= 0.0) {
    ++rejected_;
    return;
  }
  advance(y, tau);
}

double DifferentiatorBase::estimate(int i) const noexcept {
  if (!initialized_ || i < 0 || i > n_) return std::numeric_limits<double>::quiet_NaN();
  return z_[i];
}

void DifferentiatorBase::reset() noexcept {
  z_.fill(0.0);
  restart(0.0);
  initialized_ = false;
}

}  // namespace ehagp
