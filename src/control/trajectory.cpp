#include "ehagp/control/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ehagp/common/validate.hpp"

namespace ehagp {
namespace {

constexpr std::array<Named<TrajectoryKind>, 4> kKindNames{{
    {"cosine", TrajectoryKind::kCosine},
    {"sine", TrajectoryKind::kSine},
    {"point-to-point", TrajectoryKind::kPointToPoint},
    {"external", TrajectoryKind::kExternal},
}};

}  // namespace

std::span<const Named<TrajectoryKind>> mode_names(TrajectoryKind) noexcept { return kKindNames; }

void TrajectoryParams::validate() const {
  require_finite("trajectory.amplitude_m", amplitude_m);
  require_positive("trajectory.period_s", period_s);
  require_finite("trajectory.offset_m", offset_m);
  require_finite("trajectory.start_m", start_m);
  require_finite("trajectory.end_m", end_m);
  require_non_negative("trajectory.start_time_s", start_time_s);
  require_positive("trajectory.move_time_s", move_time_s);
}

double TrajectoryParams::max_abs_position_m() const {
  switch (kind) {
    case TrajectoryKind::kCosine: return std::max(std::abs(offset_m), std::abs(offset_m + 2.0 * amplitude_m));
    case TrajectoryKind::kSine: return std::abs(offset_m) + std::abs(amplitude_m);
    case TrajectoryKind::kPointToPoint: break;
    case TrajectoryKind::kExternal: return 0.0;
  }
  return std::max(std::abs(start_m), std::abs(end_m));
}

double TrajectoryParams::range_m() const {
  switch (kind) {
    case TrajectoryKind::kCosine:
    case TrajectoryKind::kSine: return 2.0 * std::abs(amplitude_m);
    case TrajectoryKind::kPointToPoint: break;
    case TrajectoryKind::kExternal: return 0.0;  // unknown in advance: the tracking-error bound is off
  }
  return std::abs(end_m - start_m);
}

Trajectory::Trajectory(const TrajectoryParams& params) : params_(params) { params_.validate(); }

ReferenceSample Trajectory::operator()(double t) const noexcept {
  ReferenceSample r;
  const double a = params_.amplitude_m;
  const double w = 2.0 * std::numbers::pi / params_.period_s;
  switch (params_.kind) {
    case TrajectoryKind::kExternal: break;  // zero: the reference comes with each sample (TickInput::reference)
    case TrajectoryKind::kCosine: {  // paper: x_d = 0.2 [1 - cos(pi t / 15)]
      const double c = std::cos(w * t);
      const double s = std::sin(w * t);
      r.position = params_.offset_m + a * (1.0 - c);
      r.velocity = a * w * s;
      r.acceleration = a * w * w * c;
      r.jerk = -a * w * w * w * s;
      break;
    }
    case TrajectoryKind::kSine: {
      const double c = std::cos(w * t);
      const double s = std::sin(w * t);
      r.position = params_.offset_m + a * s;
      r.velocity = a * w * c;
      r.acceleration = -a * w * w * s;
      r.jerk = -a * w * w * w * c;
      break;
    }
    case TrajectoryKind::kPointToPoint: {
      const double d = params_.move_time_s;
      const double q = std::clamp((t - params_.start_time_s) / d, 0.0, 1.0);
      const double span = params_.end_m - params_.start_m;
      const double q2 = q * q;
      const double q3 = q2 * q;
      // p(q) = 35 q^4 - 84 q^5 + 70 q^6 - 20 q^7 and its derivatives in q.
      const double p = q3 * q * (35.0 + q * (-84.0 + q * (70.0 - 20.0 * q)));
      const double p1 = q3 * (140.0 + q * (-420.0 + q * (420.0 - 140.0 * q)));
      const double p2 = q2 * (420.0 + q * (-1680.0 + q * (2100.0 - 840.0 * q)));
      const double p3 = q * (840.0 + q * (-5040.0 + q * (8400.0 - 4200.0 * q)));
      r.position = params_.start_m + span * p;
      r.velocity = span * p1 / d;
      r.acceleration = span * p2 / (d * d);
      r.jerk = span * p3 / (d * d * d);
      break;
    }
  }
  return r;
}

}  // namespace ehagp
