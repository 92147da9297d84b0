#pragma once
// The parameters of every controller kind (controller_kinds.hpp), one struct:
// the kind, the amplifier limit all kinds honour, the sliding-mode law's gains
// and GP, the servo loops' rules, the nominal model and the differentiators.

#include <cstddef>
#include <string>
#include <vector>

#include "ehagp/control/controller_modes.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/control/smc_params.hpp"
#include "ehagp/estimate/differentiator.hpp"
#include "ehagp/gp/gp_hyperparameters.hpp"
#include "ehagp/gp/window_policy.hpp"
#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

// Largest GP window: its factor takes 8 N^2 bytes (200 MB) and a tick O(N^2)
// time (about 6 ms at 5000, within the 10 ms period of 100 Hz on a quiet core).
inline constexpr std::size_t kMaxGpWindow = 5000;

// The defaults of the structs below are the values that work on the built-in plant
// at 100 Hz: those of the scenario cobem2019-tuned (docs/reproduction.md).
// ControllerParams::paper() gives the values printed in the paper, which diverge.

struct GpCompensatorParams {
  // Capacity N of the online data set, 1..kMaxGpWindow: 10 (cobem2019-tuned; the
  // paper prints none, cobem2019 uses 100).
  std::size_t window = 10;
  WindowPolicyKind policy = WindowPolicyKind::kFifo;  // see make_window_policy
  GpHyperparameters hyper;                         // sigma_eps, sigma_f, gamma (eq. 14), as printed
  std::vector<GpFeature> features{GpFeature::kS};  // GP input (paper: s)
  std::vector<double> feature_scales{1.0};         // one per feature
  // Prior mean of the GP (mean as prior): kZero (the paper) or kHeldInput,
  // mu = -b_hat u[k-1]: the label is d = jerk - f_hat - b_hat u, so with this prior
  // the GP learns only jerk - f_hat, the part of d that the input does not explain.
  GpPriorMean prior_mean = GpPriorMean::kZero;
  // Pairing of labels and features (label_alignment.hpp): the label of tick k-1 with the
  // features of tick k-1-m, one pair per n labels (their mean). 0 and 1: the paper.
  std::size_t label_lead_ticks = 0;  // m, 0..kMaxLabelLead
  std::size_t subsample = 1;         // n, 1..kMaxLabelSubsample
  // Explicit basis functions of the mean (GPML 2.7; docs/envelope.md "A GP with explicit basis functions"):
  // d_hat = h(x_d)^T beta (+ the GP's mean on the rest), beta ~ N(0, B) with B = valve_prior_covariance(...)
  // learned from the label by the recursion of basis_regression.hpp with the label noise noise_std and a random
  // walk of drift per sqrt(s). The basis learns the controller's label (controller.label: feedback-error, or
  // reference-residual for the model's residual at the state). The defaults of the basis_* fields are session 7's
  // basis design (docs/envelope.md); the envelope scenarios set their own (rate_design.hpp).
  GpBasis basis = GpBasis::kNone;
  double basis_prior_std = 0.01;   // the gain coefficients' prior std (edges: V; bulk modulus: / 1.5), > 0
  double basis_noise_std = 300.0;  // sigma_n of the recursion, m/s^3, > 0: sets its gain h'Ph / (h'Ph + sigma_n^2)
  double basis_drift = 0.1;        // each coefficient's random walk, std per sqrt(s), >= 0 (0: no forgetting)
  double basis_spool_share = 0.0;  // share of the valve's relative errors from its spool's gain (both sides), in [0, 1)
  bool basis_residual_gp = false;  // true: the window GP learns what the basis misses (diverges with the linear layer)
};

// The servo loops p-ff and pid-ff (servo_controller.hpp, docs/baselines.md). A gain
// left at 0 is the tuning rule's (servo_tuning.hpp): the largest loop gain that keeps the
// sensitivity peak within max_sensitivity on the [nominal] model with the sample-and-hold delay.
struct ServoParams {
  double velocity_gain_1_s = 0.0;  // Kv = Kp b / a1, 1/s, >= 0 (0 = the rule's)
  double lag_hz = 0.0;             // corner of the feedback path's first-order lag, Hz, >= 0 (0 = the rule's)
  double max_sensitivity = 1.6;    // Ms of the rule, > 1 (1.6: gain margin >= 2.67, phase margin >= 36 deg)
  double integral_ratio = 0.2;     // pid-ff: omega_i / Kv (Ki = Kp omega_i), >= 0
  double derivative_ratio = 0.0;   // pid-ff: Td Kv (Kd = Kp Td), >= 0 (0: see docs/baselines.md)
  ServoFeedforward feedforward = ServoFeedforward::kModel;
  bool pressure_compensation = true;  // divide by sqrt(1 - sgn(w) P_L(x_d) / Ps)
  bool deadzone_inverse = true;
  double deadzone_blend_V = 0.05;  // the smooth inverse's ramp through the dead zone, V, > 0

  // Throws FieldError naming section.field.
  void validate(const std::string& section) const;
};

struct ControllerParams {
  // The law, by its name in the controller-kind table (controller_kinds.hpp):
  // smc, smc-gp (the paper), smc-oracle (simulator only), p-ff, pid-ff.
  std::string kind = "smc-gp";
  // Observed disturbance used as the GP label (Algorithm 1 line 16; the paper leaves it open).
  LabelSource label = LabelSource::kEstimateDifference;
  SmcParams smc;  // also u_max_V, which every kind honours
  // Nominal model (prior mean as model): f_hat = -a_hat^T x_hat (eqs. 2a-2c of the nominal
  // parameters) and b_hat = the mean of the nominal input gains at rest (eq. 3), replacing
  // smc.f_hat and smc.b_hat, so the compensator learns only the residual. The servo
  // loops always design from [nominal].
  bool nominal_model = false;
  // smc-oracle only. false: d_hat = the simulator's true residual (the truth alone). true: the true
  // residual plus the window GP of [gp] learning what it leaves in the label (the sampled loop's own
  // residual: the hold, the feedback through the true dead zone), so that the oracle is the learned law
  // started from the truth (docs/envelope.md).
  bool oracle_learns = false;
  EhaParams nominal;
  // Estimates x, x', x'' from the position; default Levant of order 2 with L = 1 m/s^3
  // (about the 99th percentile of |jerk| in closed loop).
  DifferentiatorParams differentiator;
  DifferentiatorParams jerk_differentiator;  // order 3; runs only for label = jerk-differentiator
  GpCompensatorParams gp;
  ServoParams p_ff;    // [p_ff]
  ServoParams pid_ff;  // [pid_ff]

  // The tuned defaults above. Allocates (vectors); may throw std::bad_alloc.
  ControllerParams();
  // The values printed in the paper (b_hat = 1, f_hat = 0, fixed boundary layer,
  // kappa = 0.5), with the choices the paper leaves open as the library had them:
  // GP window 100, Levant L = 0.1 m/s^3 (the scenario cobem2019 then sets L = 1).
  // Diverges on the built-in plant (docs/reproduction.md). May throw std::bad_alloc.
  static ControllerParams paper();
  // Throws std::invalid_argument naming the field, its value and what is allowed.
  void validate() const;
};

// The fields of each law's own section, v(section, key, member, doc) as
// visit_scenario_fields (scenario_fields.hpp), which calls this. A law with a
// section of its own adds its member above and its line here.
template <class Visitor>
void visit_servo_fields(const char* section, ServoParams& p, bool with_pid, Visitor& v) {
  v(section, "velocity_gain_1_s", p.velocity_gain_1_s, "Kv = Kp b / a1, 1/s, >= 0 (0 = the tuning rule's)");
  v(section, "lag_hz", p.lag_hz, "first-order lag of the feedback path, Hz, >= 0 (0 = the tuning rule's)");
  v(section, "max_sensitivity", p.max_sensitivity,
    "Ms of the tuning rule: the largest |1/(1 + L)|, > 1 (1.6: gain margin >= 2.67, phase margin >= 36 deg)");
  if (with_pid) {
    v(section, "integral_ratio", p.integral_ratio, "omega_i / Kv of the integral term (Ki = Kp omega_i), >= 0");
    v(section, "derivative_ratio", p.derivative_ratio, "Td Kv of the derivative term (Kd = Kp Td), >= 0");
  }
  v(section, "feedforward", p.feedforward,
    "none | velocity: a1 xd'/b | acceleration: + a2 xd''/b | model: (xd''' + a2 xd'' + a1 xd' + a0 xd)/b");
  v(section, "pressure_compensation", p.pressure_compensation,
    "divide by sqrt(1 - sgn(w) P_L(x_d)/Ps), the load pressure of the reference");
  v(section, "deadzone_inverse", p.deadzone_inverse, "add the [nominal] dead zone back (smooth inverse)");
  v(section, "deadzone_blend_V", p.deadzone_blend_V, "ramp of the smooth dead-zone inverse, V, > 0");
}

template <class Visitor>
void visit_law_fields(ControllerParams& c, Visitor& v) {
  visit_servo_fields("p_ff", c.p_ff, false, v);
  visit_servo_fields("pid_ff", c.pid_ff, true, v);
}

}  // namespace ehagp
