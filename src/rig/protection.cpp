#include "ehagp/rig/protection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ehagp/common/text.hpp"

namespace ehagp::rig {
namespace {

[[noreturn]] void reject(const char* field, double value, const char* allowed) {
  throw std::invalid_argument(std::string("protection ") + field + " = " + shortest_double(value) + ": allowed is " +
                              allowed);
}

}  // namespace

void ProtectionParams::validate() const {
  if (!(std::isfinite(u_max_V) && u_max_V > 0.0)) reject("u_max_V", u_max_V, "a finite voltage > 0 V");
  if (!(stroke_m > 0.0)) reject("stroke_m", stroke_m, "> 0 m (inf: no stroke window)");
  if (!(soft_zone_m >= 0.0 && soft_zone_m < stroke_m && std::isfinite(soft_zone_m))) {
    reject("soft_zone_m", soft_zone_m, "in [0, stroke_m) m");
  }
  if (!(slew_V_per_s > 0.0)) reject("slew_V_per_s", slew_V_per_s, "> 0 V/s (inf: no slew limit)");
}

Protection::Protection(const ProtectionParams& params, double period_s) : p_(params), max_step_V_(0.0) {
  p_.validate();
  if (!(std::isfinite(period_s) && period_s > 0.0)) reject("period_s", period_s, "a finite period > 0 s");
  max_step_V_ = p_.slew_V_per_s * period_s;  // +inf when there is no slew limit
}

void Protection::trip(TripReason reason, double t, double value) noexcept {
  if (tripped() || reason == TripReason::kNone) return;
  reason_ = reason;
  trip_t_ = t;
  trip_value_ = value;
}

TripReason Protection::check_measurement(double t, double y) noexcept {
  if (tripped()) return reason_;
  if (!std::isfinite(t) || !std::isfinite(y)) {
    trip(TripReason::kNonFiniteMeasurement, t, y);
  } else if (have_sample_ && !(t > last_t_)) {
    trip(TripReason::kStaleMeasurement, t, y);
  } else if (std::abs(y) > p_.stroke_m) {
    trip(TripReason::kStroke, t, y);
  }
  have_sample_ = true;
  last_t_ = t;
  last_y_ = y;
  return reason_;
}

double Protection::limit_command(double u) noexcept {
  limited_ = 0;
  if (!tripped() && !std::isfinite(u)) trip(TripReason::kNonFiniteCommand, last_t_, u);
  if (tripped()) {
    limited_ = kLimitTripped;
    last_u_ = 0.0;
    return 0.0;
  }
  double v = u;
  if (std::abs(v) > p_.u_max_V) {
    v = std::copysign(p_.u_max_V, v);
    limited_ |= kLimitClamp;
  }
  // The soft stop: positive u makes y grow (docs/rig.md, "Units and signs"),
  // so a u of y's sign pushes y towards the edge it is nearest to.
  const double room = p_.stroke_m - std::abs(last_y_);
  if (p_.soft_zone_m > 0.0 && room < p_.soft_zone_m && v * last_y_ > 0.0) {
    v *= std::max(room, 0.0) / p_.soft_zone_m;
    limited_ |= kLimitSoftStop;
  }
  if (std::abs(v - last_u_) > max_step_V_) {
    v = last_u_ + std::copysign(max_step_V_, v - last_u_);
    limited_ |= kLimitSlew;
  }
  clamped_ += (limited_ & kLimitClamp) != 0 ? 1 : 0;
  soft_stopped_ += (limited_ & kLimitSoftStop) != 0 ? 1 : 0;
  slewed_ += (limited_ & kLimitSlew) != 0 ? 1 : 0;
  last_u_ = v;
  return v;
}

std::string Protection::describe() const {
  const std::string at = " at t = " + shortest_double(trip_t_) + " s";
  switch (reason_) {
    case TripReason::kNone: return "none";
    case TripReason::kPeerLost: return std::string("peer-lost: the other side stopped answering") + at;
    case TripReason::kStroke:
      return "stroke: |y| = " + shortest_double(std::abs(trip_value_)) + " m > stroke " + shortest_double(p_.stroke_m) +
             " m" + at;
    case TripReason::kNonFiniteMeasurement:
      return "non-finite-measurement: y = " + shortest_double(trip_value_) + at;
    case TripReason::kStaleMeasurement:
      return "stale-measurement: the sample time " + shortest_double(trip_t_) +
             " s did not advance past the previous sample's";
    case TripReason::kNonFiniteCommand: return "non-finite-command: u = " + shortest_double(trip_value_) + at;
  }
  return "unknown";
}

}  // namespace ehagp::rig
