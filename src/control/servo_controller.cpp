#include "ehagp/control/servo_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/common/validate.hpp"
#include "ehagp/control/reference_sample.hpp"

namespace ehagp {

void ServoParams::validate(const std::string& section) const {
  require_non_negative(section + ".velocity_gain_1_s", velocity_gain_1_s);
  require_non_negative(section + ".lag_hz", lag_hz);
  if (!(max_sensitivity > 1.0) || !std::isfinite(max_sensitivity)) {
    throw FieldError(section + ".max_sensitivity", shortest_double(max_sensitivity), "> 1 and finite");
  }
  require_non_negative(section + ".integral_ratio", integral_ratio);
  require_non_negative(section + ".derivative_ratio", derivative_ratio);
  require_positive(section + ".deadzone_blend_V", deadzone_blend_V);
}

ServoController::ServoController(const ControllerParams& params, const ServoParams& servo, bool with_pid,
                                 const TrajectoryParams& trajectory, double control_period_s)
    : servo_(servo),
      with_pid_(with_pid),
      u_max_V_(params.smc.u_max_V),
      lead_s_(params.smc.feedforward_lead_ticks * control_period_s),
      clock_(control_period_s),
      reference_(trajectory) {
  params.validate();
  require_positive("control period", control_period_s);
  servo_.validate(with_pid_ ? "pid_ff" : "p_ff");
  model_ = servo_model(params.nominal);
  gains_ = servo_rule(model_, servo_, with_pid_, control_period_s);
  lag_pole_ = gains_.lag_hz > 0.0 ? std::exp(-2.0 * std::numbers::pi * gains_.lag_hz * control_period_s) : 0.0;
  differentiator_ = make_differentiator(params.differentiator);
}

void ServoController::reset() noexcept {
  differentiator_->reset();
  clock_.reset();
  reference_.reset();
  lag_state_ = integral_ = 0.0;
}

// The model inverse of eq. (1) linearized at rest, as far as servo_.feedforward asks.
double ServoController::feedforward(const ReferenceSample& r) const noexcept {
  const LinearCoefficients& a = model_.a;
  double w = 0.0;
  switch (servo_.feedforward) {
    case ServoFeedforward::kModel: w += r.jerk + a.a0 * r.position; [[fallthrough]];
    case ServoFeedforward::kAcceleration: w += a.a2 * r.acceleration; [[fallthrough]];
    case ServoFeedforward::kVelocity: w += a.a1 * r.velocity; break;
    case ServoFeedforward::kNone: break;
  }
  return w / model_.b_mean;
}

// 1 / sqrt(1 - sgn(w) P_L / Ps) with P_L = (M x_d'' + B x_d' + K x_d) / Ap (eq. 1's flow root),
// the drop kept >= 5 % of Ps.
double ServoController::pressure_factor(const ReferenceSample& r, double w) const noexcept {
  if (!servo_.pressure_compensation || w == 0.0) return 1.0;
  const double pl = model_.mass_per_area * r.acceleration + model_.damping_per_area * r.velocity +
                    model_.stiffness_per_area * r.position;
  const double drop = 1.0 - std::copysign(1.0, w) * pl / model_.supply_pressure_Pa;
  return 1.0 / std::sqrt(std::max(drop, 0.05));
}

// The symmetric-valve input w (gain b_mean, no dead zone) as the valve's u: the side's gain
// and the dead-zone edge added back, ramped in over |w| < deadzone_blend_V so u is continuous.
double ServoController::deadzone_inverse(double w) const noexcept {
  if (w >= 0.0) {
    const double edge = servo_.deadzone_inverse ? model_.deadzone_right_V * std::min(1.0, w / servo_.deadzone_blend_V) : 0.0;
    return edge + w * model_.b_mean / model_.b_right;
  }
  const double edge = servo_.deadzone_inverse ? model_.deadzone_left_V * std::min(1.0, -w / servo_.deadzone_blend_V) : 0.0;
  return edge + w * model_.b_mean / model_.b_left;
}

ControlOutput ServoController::step(const TickInput& in) noexcept {
  ControlOutput out;
  const TickClock::Time time = clock_.time_of(in.t, out.flags);
  const double dt = time.dt;
  out.dt = dt;
  out.ref = reference_.at(in, time.t, out.flags);
  if (!std::isfinite(in.y)) {  // a bad sample: the valve closed (0 V), no state touched
    out.flags |= kFlagBadSample;
    for (int i = 0; i < 3; ++i) out.x_hat[i] = differentiator_->estimate(i);
    return out;
  }
  differentiator_->update(in.y, dt);
  for (int i = 0; i < 3; ++i) out.x_hat[i] = differentiator_->estimate(i);

  // Feedback on the measured position (not the estimate: no observer lag in the loop).
  const double e = out.ref.position - in.y;
  double c = gains_.kp_V_m * e;
  if (with_pid_) c += gains_.ki_V_ms * integral_ + gains_.kd_V_s_m * (out.ref.velocity - out.x_hat[1]);
  lag_state_ = lag_pole_ * lag_state_ + (1.0 - lag_pole_) * c;  // exact discrete first-order lag
  // The feed-forward of the reference lead_s_ ahead: 0.5 Tc is the middle of the zero-order hold.
  const ReferenceSample ff_ref = ahead(out.ref, lead_s_);
  const double w = feedforward(ff_ref) + lag_state_;
  double u = deadzone_inverse(w * pressure_factor(ff_ref, w));
  bool saturated = false;
  if (u_max_V_ > 0.0 && std::abs(u) > u_max_V_) {
    u = std::copysign(u_max_V_, u);
    out.flags |= kFlagSaturated;
    saturated = true;
  }
  // Integrate unless saturated with e pushing further into the limit (conditional anti-windup).
  if (with_pid_ && !(saturated && e * u > 0.0)) integral_ += e * dt;
  out.u = u;
  clock_.commit(time.t);
  reference_.commit(out.ref);
  return out;
}

}  // namespace ehagp
