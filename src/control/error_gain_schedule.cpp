#include "ehagp/control/error_gain_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace ehagp {

double ErrorGainSchedule::update(double error, double dt) noexcept {
  if (floor_ >= 1.0 || !std::isfinite(error) || !(dt > 0.0)) return scale_;
  low_passed_ += std::min(1.0, dt / attack_) * (error - low_passed_);
  peak_ = std::max(std::abs(low_passed_), peak_ * (1.0 - std::min(1.0, dt / release_)));
  scale_ = floor_ + (1.0 - floor_) * std::min(1.0, peak_ / full_gain_error_);
  return scale_;
}

}  // namespace ehagp
