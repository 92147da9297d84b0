#pragma once
// The controller of the paper (Algorithm 1): Levant differentiator -> sliding
// variable (eq. 10) -> disturbance compensator -> control law (eq. 12).
// It sees only the time and the measured position, so it runs on a rig as it
// runs in the simulator; step() allocates nothing and throws nothing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ehagp/control/compensator.hpp"
#include "ehagp/control/controller_modes.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/control/smc_params.hpp"
#include "ehagp/control/trajectory.hpp"
#include "ehagp/estimate/differentiator.hpp"
#include "ehagp/gp/online_gp.hpp"
#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

// Largest GP window: its factor takes 8 N^2 bytes (200 MB) and a tick O(N^2)
// time (about 6 ms at 5000, within the 10 ms period of 100 Hz on a quiet core).
inline constexpr std::size_t kMaxGpWindow = 5000;

struct GpCompensatorParams {
  std::size_t window = 100;                        // capacity N of the online data set, 1..kMaxGpWindow
  WindowPolicyKind policy = WindowPolicyKind::kFifo;  // see make_window_policy
  GpHyperparameters hyper;                         // sigma_eps, sigma_f, gamma (eq. 14)
  std::vector<GpFeature> features{GpFeature::kS};  // GP input (paper: s)
  std::vector<double> feature_scales{1.0};         // one per feature
  // Prior mean of the GP (mean as prior): kZero (the paper) or kHeldInput,
  // mu = -b_hat u[k-1]: the label is d = jerk - f_hat - b_hat u, so with this prior
  // the GP learns only jerk - f_hat, the part of d that the input does not explain.
  GpPriorMean prior_mean = GpPriorMean::kZero;
};

struct ControllerParams {
  CompensatorKind compensator = CompensatorKind::kGp;  // the paper's
  // Observed disturbance used as the GP label (Algorithm 1 line 16; the paper leaves it open).
  LabelSource label = LabelSource::kEstimateDifference;
  SmcParams smc;
  // Nominal model (prior mean as model): f_hat = -a_hat^T x_hat (eqs. 2a-2c of the nominal
  // parameters) and b_hat = the mean of the nominal input gains at rest (eq. 3), replacing
  // smc.f_hat and smc.b_hat, so the compensator learns only the residual.
  bool nominal_model = false;
  EhaParams nominal;
  DifferentiatorParams differentiator;       // estimates x, x', x'' from the position
  DifferentiatorParams jerk_differentiator;  // order 3; runs only for label = jerk-differentiator
  GpCompensatorParams gp;

  ControllerParams();
  void validate() const;
};

struct TickInput {
  double t = 0.0;  // s
  double y = 0.0;  // measured position, m
  // True x''' at the current state with the held input, from a simulator; NaN on a rig.
  double oracle_jerk = std::numeric_limits<double>::quiet_NaN();
};

// Bits of ControlOutput::flags.
inline constexpr std::uint32_t kFlagSaturated = 1U << 0;  // |u| clipped to u_max_V
inline constexpr std::uint32_t kFlagGpRepair = 1U << 1;   // the GP repaired or rejected a pair
inline constexpr std::uint32_t kFlagNoOracle = 1U << 2;   // oracle requested but not supplied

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
  std::uint32_t flags = 0;
};

class SmcController {
 public:
  SmcController(const ControllerParams& params, const TrajectoryParams& trajectory, double control_period_s);

  ControlOutput step(const TickInput& in) noexcept;
  void reset() noexcept;

  const ControllerParams& params() const noexcept { return params_; }
  // The b_hat of eq. (12) in use: smc.b_hat, or the nominal model's.
  double b_hat() const noexcept { return b_hat_; }
  // The GP of the kGp compensator, or nullptr. The non-const one is for
  // maintenance between ticks (check_consistency, refactor), not for training.
  const OnlineGp* gp() const noexcept;
  OnlineGp* gp() noexcept;

 private:
  double observed_jerk(const TickInput& in) const noexcept;
  double f_hat(const std::array<double, 3>& x_hat) const noexcept;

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

  // What the previous tick left for this one (the pair completed by this sample).
  bool has_previous_ = false;
  double u_prev_ = 0.0;
  double f_hat_prev_ = 0.0;
  double xddot_prev_ = 0.0;
  std::array<double, kMaxGpFeatures> features_prev_{};
  std::array<double, kMaxGpFeatures> features_now_{};
};

}  // namespace ehagp
