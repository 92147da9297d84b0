#pragma once
// The controller of the paper (Algorithm 1): Levant differentiator -> sliding
// variable (eq. 10) -> disturbance compensator -> control law (eq. 12).
// It sees only the measured time and position (and, optionally, a reference
// sample streamed by the rig), so it runs on a rig as it runs in the simulator.
// The simulator's oracle (the true jerk) reaches it only through
// SimulatedController (ehagp/sim/simulated_controller.hpp), never on a rig.
// It is the law of the kinds smc, smc-gp and smc-oracle (controller_kinds.hpp),
// which choose its compensator.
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
#include "ehagp/control/error_gain_schedule.hpp"
#include "ehagp/control/compensator.hpp"
#include "ehagp/control/control_law.hpp"
#include "ehagp/control/controller_kinds.hpp"
#include "ehagp/control/controller_modes.hpp"
#include "ehagp/control/controller_params.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/control/gp_window.hpp"
#include "ehagp/control/label_alignment.hpp"
#include "ehagp/control/model_feedforward.hpp"
#include "ehagp/control/smc_params.hpp"
#include "ehagp/control/tick_context.hpp"
#include "ehagp/control/trajectory.hpp"
#include "ehagp/control/valve_basis.hpp"
#include "ehagp/estimate/differentiator.hpp"
#include "ehagp/gp/online_gp.hpp"
#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

class SmcController final : public Controller {
 public:
  // Validates and allocates all the storage step() uses (the GP factor: 8 N^2 bytes).
  // The compensator is params.kind's (smc: none, smc-gp: gp, smc-oracle: the true d).
  // Throws std::invalid_argument on invalid parameters, a kind that is not a sliding-mode
  // kind, a non-positive period, or, unless access is kSimulator, the oracle kind or
  // label (they need the simulator's true jerk: SimulatedController).
  SmcController(const ControllerParams& params, const TrajectoryParams& trajectory, double control_period_s,
                OracleAccess access = OracleAccess::kNone);

  // One tick of Algorithm 1 on the sample (see TickInput and kJitterTolerance); a
  // non-finite y gives u = 0 V (the valve closed) with kFlagBadSample and leaves the
  // state untouched. Never throws, never allocates.
  ControlOutput step(const TickInput& in) noexcept override;
  // Back to the state after construction: differentiators restarted, GP window
  // emptied. Never throws, never allocates.
  void reset() noexcept override;
  // True for the oracle compensator or label.
  bool needs_oracle() const noexcept override { return needs_oracle_; }
  // reset(), then the GP window refilled with a saved window's pairs (oldest first, as
  // gp_window() gave them), so learning resumes where it stopped; the differentiators
  // restart from the next sample. Allocates nothing. Throws std::invalid_argument (the
  // controller then stays reset, with an empty window) when the compensator is not "gp",
  // the window's input dimension is not the feature count, or it holds more than gp.window pairs.
  void warm_start(const GpWindow& window);

  // Never throw, never allocate.
  const ControllerParams& params() const noexcept { return params_; }
  double control_period_s() const noexcept override { return clock_.period_s(); }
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

 private:
  double observed_jerk(double oracle_jerk, double dt) const noexcept;
  // x, x', x'' from the differentiator: its estimates, or x_d + e_hat (controller.differentiate).
  std::array<double, 3> state_estimate(const ReferenceSample& ref) const noexcept;
  // e, e', e'' from the label's observer (label_differentiator_ must exist).
  std::array<double, 3> label_errors(const ReferenceSample& ref) const noexcept;
  // 2 lambda e'' + lambda^2 e' + kappa sat(s / phi) (+ the linear layer's term): the feedback of eq. (12) at e, with
  // lambda and omega_s times this tick's gain scale g (error_gain_schedule.hpp; 1: as given).
  double feedback_of(const std::array<double, 3>& e, double kappa, double phi, double g) const noexcept;
  double f_hat(const std::array<double, 3>& x_hat, const ReferenceSample& ref) const noexcept;
  // f_hat plus, with the model-inverse feed-forward, B(u) - b_hat u (see step()).
  double model_f_hat(double fh, double u, const ModelFeedforward::Gains& gains) const noexcept;
  GpCompensator* gp_compensator() noexcept;

  ControllerParams params_;
  CompensatorKind compensator_kind_;
  bool needs_oracle_;
  TickClock clock_;
  ReferenceSource reference_;
  double layer_time_s_;  // 1 / sliding_bandwidth_rad_s: phi_k = max(phi, kappa_k * this) under kBandwidth
  double b_hat_;
  LinearCoefficients nominal_a_;  // zero unless nominal_model or the model-inverse feed-forward
  FeatureMap feature_map_;
  std::unique_ptr<Differentiator> differentiator_;
  std::unique_ptr<Differentiator> jerk_differentiator_;
  std::unique_ptr<Differentiator> label_differentiator_;  // controller.label_observer_bandwidth_rad_s > 0
  std::unique_ptr<Compensator> compensator_;
  GpCompensator* gp_ = nullptr;                  // the compensator's window GP (smc-gp; with gp.basis, its residual GP)
  const BasisRegression* basis_edges_ = nullptr;  // gp.basis_edges_in_inverse: the basis whose edges the inverse uses
  std::optional<ValveBasis> valve_basis_;        // gp.basis = valve
  std::optional<ModelFeedforward> feedforward_;  // controller.feedforward = model-inverse
  ConformalGain conformal_;                      // controller.gain_rule = conformal
  ErrorGainSchedule gain_schedule_;              // controller.gain_floor < 1

  // What the previous tick left for this one (the pair completed by this sample).
  double u_prev_ = 0.0;
  double f_hat_prev_ = 0.0;
  double xddot_prev_ = 0.0;
  double d_hat_prev_ = 0.0;  // the estimate and std the label of this tick is scored against (conformal rule)
  double sigma_prev_ = 0.0;
  double feedback_prev_ = 0.0;  // 2 lambda e'' + lambda^2 e' + kappa sat(s/phi) of eq. (12) at k-1 (+ a_hat^T e)
  std::array<double, kMaxGpFeatures> features_now_{};
  LabelAlignment alignment_;  // which features each label is paired with (gp.label_lead_ticks, gp.subsample)
};

}  // namespace ehagp
