#pragma once
// Gains of the sliding-mode law, eqs. (10) and (12). The defaults are those of the
// scenario cobem2019-tuned (they work on the built-in plant at 100 Hz); the values
// printed in the paper (section 5) are given beside each and by ControllerParams::paper().

#include "ehagp/control/controller_modes.hpp"

namespace ehagp {

struct SmcParams {
  double lambda = 25.0;      // lambda of eq. (10), 1/s (as printed)
  double phi = 0.8;          // boundary-layer width of sat(s/phi), m/s^2 (units of s) (as printed)
  double eta = 0.5;          // eta of Algorithm 1 line 12, m/s^3 (as printed)
  // b_hat of eq. (12), m/(s^3 V): 380, near the plant's true input gain (343..419 at rest);
  // printed: 1.
  double b_hat = 380.0;
  double f_hat = 0.0;        // f_hat of eq. (12), m/s^3 (as printed)
  double kappa = 1.0e4;      // constant kappa of the plain SMC (no compensator), m/s^3; printed: 0.5
  // kFixed: phi as given (printed). kSampled (default): phi_k = max(phi, kappa_k Tc), which
  // keeps the discrete boundary-layer gain kappa/phi <= 1/Tc (stable at the tick rate).
  // kBandwidth: phi_k = max(phi, kappa_k / sliding_bandwidth_rad_s), which keeps the
  // sliding pole kappa/phi at or below a chosen bandwidth at any rate (docs/rates.md).
  BoundaryLayer boundary_layer = BoundaryLayer::kSampled;
  double sliding_bandwidth_rad_s = 100.0;  // omega_s of kBandwidth, rad/s, > 0
  double u_max_V = 0.0;      // saturation |u| <= u_max_V; 0 = off (the paper)
  // kNone: eq. (12) as printed. kModelInverse: f_hat = -a^T x_d of [nominal] on the reference
  // and u = B^-1(w) through the nominal dead zone (model_feedforward.hpp, docs/envelope.md).
  FeedforwardKind feedforward = FeedforwardKind::kNone;
  double deadzone_blend_m_s3 = 0.0;  // w_0 of the continuous dead-zone inverse, m/s^3, >= 0 (0 = exact)
  // The exact inverse's hold margin m, V, >= 0 (model_feedforward.hpp; 0: the jump at w = 0; not with a blend).
  double deadzone_hold_margin_V = 0.0;
  // kModelInverse (and the servo loops p-ff, pid-ff): the feed-forward's reference taken this many ticks
  // ahead (0.5: the middle of the zero-order hold, whose delay is Tc/2), >= 0. 0: at the sample's time.
  double feedforward_lead_ticks = 0.0;
  // kPosition: the differentiator estimates x, x', x'' from y (the paper). kTrackingError: it estimates
  // e, e', e'' from y - x_d, and x_hat = x_d + e_hat (the reference's derivatives are exact).
  DifferentiatedSignal differentiate = DifferentiatedSignal::kPosition;
  // kPaper: kappa = eta + 2|d_hat| + 2 sigma. kConformal: kappa = eta + beta sigma, beta calibrated
  // online to the coverage below (calibrated_gain.hpp).
  GainRule gain_rule = GainRule::kPaper;
  double coverage = 0.95;        // 1 - alpha of the conformal rule, in [0.5, 0.9999]
  double conformal_step = 0.05;  // gamma of the conformal rule, the step of log beta per tick, > 0
  // kTick: the oracle and d_true are eq. (11)'s d at the state (the paper). kReference (model-inverse
  // only): both are d* at the reference, B_hat^-1(x_d''' - f_hat(x_d) - d*) = the true plant's inverse.
  ResidualKind residual = ResidualKind::kTick;
  // gamma of the feedback-error label (controller.label = feedback-error): label_k = d_hat[k-1] +
  // gamma feedback[k-1], the learning gain of iterative learning control, > 0 (1: the whole feedback).
  double label_gain = 1.0;
  // The feedback of the feedback-error labels from a second high-gain observer of this bandwidth, rad/s, >= 0
  // (0: from the feedback's own estimates). The learners average the label over many ticks, so its observer can be
  // fast and noisy; what it must not be is late: the feedback's observer at omega_o passes e'' with a lag of
  // 3 atan(omega / omega_o), past 90 degrees where the reference's frequency nears omega_o, and a label that
  // late makes the learning integrate the wrong sign (docs/envelope.md, session 9).
  double label_observer_bandwidth_rad_s = 0.0;
  // The gains scheduled on the tracking error (error_gain_schedule.hpp): lambda and omega_s times g_k in
  // [gain_floor, 1], g_k = 1 once the low-passed error's peak reaches full_gain_error_m. gain_floor in (0, 1]
  // (1: fixed gains, the paper); the rest > 0.
  double gain_floor = 1.0;
  double full_gain_error_m = 1.0e-6;  // e_full, m: the sensor's noise std is the natural scale
  double gain_attack_s = 0.03;        // tau_a, s: the error's low-pass (averages the sensor's noise out)
  double gain_release_s = 1.0;        // tau_r, s: how long the full gains hold after the error falls

  // Throws std::invalid_argument naming the field, its value and what is allowed.
  void validate() const;
};

}  // namespace ehagp
