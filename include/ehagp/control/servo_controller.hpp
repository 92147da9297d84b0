#pragma once
// The servo loops a hydraulics engineer writes first (issue 21; docs/baselines.md):
// controller.kind = "p-ff" (a proportional position loop) and "pid-ff" (PID), both
// with a first-order lag in the feedback path, feed-forward of the reference through
// the inverse of the identified third-order model, a load-pressure correction of the
// flow gain and a smooth dead-zone inverse (Merritt, Hydraulic Control Systems, 1967,
// ch. 8; Jelali & Kroll, Hydraulic Servo-systems, 2003, ch. 7).
//
//   w   = w_ff(x_d) + lag(C(e)),  e = x_d - y                    (the symmetric-valve input, V)
//   w_ff = (x_d''' + a2 x_d'' + a1 x_d' + a0 x_d) / b              (model inverse of eq. 1-3)
//   C(e) = Kp e [+ Ki int e dt + Kd (x_d' - x_hat')]              (pid-ff: back-calculation anti-windup)
//   u   = DZ^-1( w / sqrt(1 - sgn(w) P_L(x_d) / Ps) ),  |u| <= u_max_V
//
// Every gain left at 0 comes from the tuning rule (servo_tuning.hpp) on the [nominal] model.

#include <memory>

#include "ehagp/control/control_law.hpp"
#include "ehagp/control/controller_params.hpp"
#include "ehagp/control/servo_tuning.hpp"
#include "ehagp/control/tick_context.hpp"
#include "ehagp/control/trajectory.hpp"
#include "ehagp/estimate/differentiator.hpp"

namespace ehagp {

class ServoController final : public Controller {
 public:
  // with_pid: the I and D terms of pid-ff (p-ff: off). Validates; throws std::invalid_argument.
  // Allocates (the differentiator, the trajectory).
  ServoController(const ControllerParams& params, const ServoParams& servo, bool with_pid,
                  const TrajectoryParams& trajectory, double control_period_s);

  ControlOutput step(const TickInput& in) noexcept override;
  void reset() noexcept override;
  double control_period_s() const noexcept override { return clock_.period_s(); }
  // The gains in use (the rule's where the parameters left them at 0).
  const ServoGains& gains() const noexcept { return gains_; }

 private:
  double feedforward(const ReferenceSample& r) const noexcept;
  double pressure_factor(const ReferenceSample& r, double w) const noexcept;
  double deadzone_inverse(double w) const noexcept;

  ServoParams servo_;
  bool with_pid_;
  double u_max_V_;
  double lead_s_;  // controller.feedforward_lead_ticks * Tc: where the feed-forward takes the reference
  TickClock clock_;
  ReferenceSource reference_;
  ServoModel model_;
  ServoGains gains_;
  double lag_pole_;  // exp(-omega_f Tc) of the discrete first-order lag
  std::unique_ptr<Differentiator> differentiator_;

  double lag_state_ = 0.0;
  double integral_ = 0.0;  // of e, m s
};

}  // namespace ehagp
