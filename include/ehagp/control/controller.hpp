#pragma once
// The controller of the paper (Algorithm 1): Levant differentiator -> sliding
// variable (eq. 10) -> disturbance compensator -> control law (eq. 12).
// It sees only the measured time and position (and, optionally, a reference
// sample streamed by the rig), so it runs on a rig as it runs in the simulator.
// The simulator's oracle (the true jerk) reaches it only through
// SimulatedController (ehagp/sim/simulated_controller.hpp), never on a rig.
//
// On a rig (the whole program: examples/rig_minimal.cpp):
//   ehagp::SmcController c(ehagp::ControllerParams{}, ehagp::TrajectoryParams{}, 0.01);
//   every 10 ms:  const double u = c.step({t_measured_s, y_measured_m}).u;


#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ehagp/control/calibrated_gain.hpp"
#include "ehagp/control/compensator.hpp"
#include "ehagp/control/controller_modes.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/control/gp_window.hpp"
#include "ehagp/control/model_feedforward.hpp"
#include "ehagp/control/smc_params.hpp"
#include "ehagp/control/trajectory.hpp"
#include "ehagp/estimate/differentiator.hpp"
#include "ehagp/gp/online_gp.hpp"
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
};

struct ControllerParams {
  CompensatorKind compensator = CompensatorKind::kGp;  // the paper's (kOracle: simulator only)
  // Observed disturbance used as the GP label (Algorithm 1 line 16; the paper leaves it open).
  LabelSource label = LabelSource::kEstimateDifference;
  SmcParams smc;
  // Nominal model (prior mean as model): f_hat = -a_hat^T x_hat (eqs. 2a-2c of the nominal
  // parameters) and b_hat = the mean of the nominal input gains at rest (eq. 3), replacing
  // smc.f_hat and smc.b_hat, so the compensator learns only the residual.
  bool nominal_model = false;
  EhaParams nominal;
  // Estimates x, x', x'' from the position; default Levant of order 2 with L = 1 m/s^3
  // (about the 99th percentile of |jerk| in closed loop).
  DifferentiatorParams differentiator;
  DifferentiatorParams jerk_differentiator;  // order 3; runs only for label = jerk-differentiator
  GpCompensatorParams gp;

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

// Jitter tolerance of step(), a fraction of Tc. A measured period t_k - t_{k-1}
// within (1 +- kJitterTolerance) Tc is taken as Tc; any other is flagged kFlagJitter
// and, when positive, used as it is (otherwise Tc is used; a non-finite time is
// flagged and taken as t_{k-1} + Tc).
// Why: the differentiator (its Taylor step) and the GP label ((x''_k - x''_{k-1}) / dt)
// integrate over the step, so a late or missed sample (2 Tc) must use its real period;
// but a loop woken by an absolute-time timer samples on the k Tc grid and its time stamps
// carry only the wake-up latency (tens of microseconds, well inside 25% of 1 ms or
// 10 ms), which must not enter the estimates as noise. The simulator's t = k Tc is always
// within the tolerance, so simulated runs integrate over exactly Tc.
inline constexpr double kJitterTolerance = 0.25;


struct TickInput {
  double t = 0.0;  // measured time of the sample, s (any origin; increasing from tick to tick)
  double y = 0.0;  // measured position, m
  // The reference at t streamed by the rig (x_d and its derivatives), or nullopt for the
  // controller's own trajectory. With trajectory.kind = "external" it is needed every
  // tick: a tick without one holds the last sample (zero at first) and is flagged kFlagNoReference.
  std::optional<ReferenceSample> reference = std::nullopt;
};


// Bits of ControlOutput::flags.
inline constexpr std::uint32_t kFlagSaturated = 1U << 0;  // |u| clipped to u_max_V
inline constexpr std::uint32_t kFlagGpRepair = 1U << 1;   // the GP repaired or rejected a pair
inline constexpr std::uint32_t kFlagNoOracle = 1U << 2;   // oracle requested but not supplied
inline constexpr std::uint32_t kFlagJitter = 1U << 3;     // period outside (1 +- kJitterTolerance) Tc
inline constexpr std::uint32_t kFlagNoReference = 1U << 4;  // external trajectory, no reference this tick

struct ControlOutput {
  double u = 0.0;                   // V, applied (after saturation)
  std::array<double, 3> x_hat{};    // differentiator estimates of x, x', x''
  ReferenceSample ref;              // x_d and its derivatives
  double s = 0.0;                   // sliding variable, eq. (10)
  double f_hat = 0.0;               // f_hat used in eq. (12) this tick
  double d_hat = 0.0;               // compensator mean
  double sigma_d = 0.0;             // compensator std
  double kappa = 0.0;               // Algorithm 1 line 12
  double phi = 0.0;                 // boundary layer used this tick
  double label = std::numeric_limits<double>::quiet_NaN();  // d observed for the previous tick
  double dt = 0.0;                  // period integrated over this tick, s (Tc unless kFlagJitter)
  std::uint32_t flags = 0;
};

class SmcController {
 public:
  // Validates and allocates all the storage step() uses (the GP factor: 8 N^2 bytes).
  // Throws std::invalid_argument on invalid parameters, a non-positive period, or the
  // oracle compensator or label (they need the simulator's true jerk: SimulatedController).
  SmcController(const ControllerParams& params, const TrajectoryParams& trajectory, double control_period_s);

  // One tick of Algorithm 1 on the sample (see TickInput and kJitterTolerance).
  // Never throws, never allocates.
  ControlOutput step(const TickInput& in) noexcept;
  // Back to the state after construction: differentiators restarted, GP window
  // emptied. Never throws, never allocates.
  void reset() noexcept;
  // reset(), then the GP window refilled with a saved window's pairs (oldest first, as
  // gp_window() gave them), so learning resumes where it stopped; the differentiators
  // restart from the next sample. Allocates nothing. Throws std::invalid_argument (the
  // controller then stays reset, with an empty window) when the compensator is not "gp",
  // the window's input dimension is not the feature count, or it holds more than gp.window pairs.
  void warm_start(const GpWindow& window);

  // Never throw, never allocate.
  const ControllerParams& params() const noexcept { return params_; }
  double control_period_s() const noexcept { return tc_; }
  // The b_hat of eq. (12) in use: smc.b_hat, or the nominal model's.
  double b_hat() const noexcept { return b_hat_; }
  // The GP of the "gp" compensator, or nullptr. Read-only: only step() trains it.
  const OnlineGp* gp() const noexcept;

  // The GP window's pairs, oldest first (empty without a GP). Allocates; may throw std::bad_alloc.
  GpWindow gp_window() const;
  // The GP factor's drift from a fresh factorization, max |L - L_fresh| / max |L_fresh|
  // (0 without a GP). O(N^3); allocates two factor-sized workspaces, may throw
  // std::bad_alloc: between ticks or sessions, never in the loop.
  double gp_consistency_error() const;

 protected:
  // For SimulatedController only: allows the oracle compensator and label.
  struct AllowOracle {};
  SmcController(const ControllerParams& params, const TrajectoryParams& trajectory, double control_period_s,
                AllowOracle);
  // step() with the simulator's true x''' at the current state and the held input.
  // Never throws, never allocates.
  ControlOutput step_with_oracle(const TickInput& in, double oracle_jerk) noexcept;

 private:
  double observed_jerk(double oracle_jerk, double dt) const noexcept;
  double f_hat(const std::array<double, 3>& x_hat, const ReferenceSample& ref) const noexcept;
  // f_hat plus, with the model-inverse feed-forward, B(u) - b_hat u (see step()).
  double model_f_hat(double fh, double u, const ModelFeedforward::Gains& gains) const noexcept;
  // The sample's time (a non-finite one is replaced by the expected t_prev + Tc) and the
  // period to integrate over (kJitterTolerance); sets kFlagJitter.
  struct TickTime {
    double t;
    double dt;
  };
  TickTime tick_time(double t, std::uint32_t& flags) const noexcept;
  ReferenceSample reference(const TickInput& in, double t, std::uint32_t& flags) const noexcept;
  GpCompensator* gp_compensator() noexcept;

  ControllerParams params_;
  Trajectory trajectory_;
  double tc_;
  double layer_time_s_;  // 1 / sliding_bandwidth_rad_s: phi_k = max(phi, kappa_k * this) under kBandwidth
  double b_hat_;
  LinearCoefficients nominal_a_;  // zero unless nominal_model
  FeatureMap feature_map_;
  std::unique_ptr<Differentiator> differentiator_;
  std::unique_ptr<Differentiator> jerk_differentiator_;
  std::unique_ptr<Compensator> compensator_;
  std::optional<ModelFeedforward> feedforward_;  // controller.feedforward = model-inverse
  ConformalGain conformal_;                      // controller.gain_rule = conformal
  bool external_reference_;

  // What the previous tick left for this one (the pair completed by this sample).
  bool has_previous_ = false;
  double t_prev_ = 0.0;
  ReferenceSample ref_prev_;  // the last reference used (held when an external one is missing)
  double u_prev_ = 0.0;
  double f_hat_prev_ = 0.0;
  double xddot_prev_ = 0.0;
  double d_hat_prev_ = 0.0;  // the estimate and std the label of this tick is scored against (conformal rule)
  double sigma_prev_ = 0.0;
  double feedback_prev_ = 0.0;  // 2 lambda e'' + lambda^2 e' + kappa sat(s/phi) of eq. (12) at k-1
  std::array<double, kMaxGpFeatures> features_prev_{};
  std::array<double, kMaxGpFeatures> features_now_{};
};

}  // namespace ehagp
