#pragma once
// The controller's modes, each an enum with one name table (common/name_table.hpp):
// the names are the TOML values of the scenario fields beside each enum.

#include <span>

#include "ehagp/common/name_table.hpp"

namespace ehagp {

// The d_hat of eq. (12), chosen by controller.kind (smc, smc-gp, smc-oracle); its names
// are the legacy values of controller.compensator, still read from older files.
enum class CompensatorKind {
  kNone,    // "none": plain SMC with the constant kappa
  kGp,      // "gp": the online GP (the paper)
  kOracle,  // "oracle": the simulator's true d (comparison only)
};
std::span<const Named<CompensatorKind>> mode_names(CompensatorKind) noexcept;

// controller.label: the observed disturbance used as the GP label (Algorithm 1 line 16).
enum class LabelSource {
  kEstimateDifference,  // "estimate-difference": (x''_hat[k] - x''_hat[k-1]) / Tc - f_hat - b_hat u[k-1]
  kJerkDifferentiator,  // "jerk-differentiator": a third-order differentiator's jerk - f_hat - b_hat u[k-1]
  kOracle,              // "oracle": the simulator's true jerk (comparison only)
  // "feedback-error": d_hat[k-1] + the feedback part of eq. (12) at k-1, the correction the loop applied
  // beyond the model (feedback-error learning, Kawato et al. 1987; docs/envelope.md)
  kFeedbackError,
  // "reference-residual": the feedback-error label plus the nominal model's drift at the error,
  // d_hat + feedback + a_hat^T e at k-1 (model-inverse only): with f_hat on the reference the plant's
  // own a^T e (a1 e', the valve's velocity feedback) carries most of d* - d_hat between the position
  // loop's corner and omega_h; with it the label is d* up to e''' (docs/envelope.md, "The design")
  kReferenceResidual,
};
std::span<const Named<LabelSource>> mode_names(LabelSource) noexcept;

// controller.boundary_layer: the phi of sat(s/phi) in eq. (12).
enum class BoundaryLayer {
  kFixed,    // "fixed": phi as given (the paper)
  kSampled,  // "sampled": phi_k = max(phi, kappa_k Tc), so kappa/phi <= 1/Tc at the tick rate
  // "bandwidth": phi_k = max(phi, kappa_k / omega_s), so kappa/phi <= omega_s at any rate (docs/rates.md)
  kBandwidth,
  // "linear": phi as given, and the linear sliding term omega_s s added to kappa sat(s/phi), so that the
  // loop keeps its sliding gain omega_s at any kappa (the calibrated gain's small one; docs/envelope.md)
  kLinear,
};
std::span<const Named<BoundaryLayer>> mode_names(BoundaryLayer) noexcept;

// gp.prior_mean: the GP's prior mean (eqs. 4, 5a).
enum class GpPriorMean {
  kZero,       // "zero": the paper
  kHeldInput,  // "held-input": mu = -b_hat u[k-1], so the GP learns jerk - f_hat
};
std::span<const Named<GpPriorMean>> mode_names(GpPriorMean) noexcept;

// gp.basis: explicit basis functions of the compensator's mean (GPML section 2.7, valve_basis.hpp).
enum class GpBasis {
  kNone,   // "none": the GP alone (the paper)
  kValve,  // "valve": h(x_d)^T beta, the valve's mismatch in known functions of the reference, beta by a
           // recursive Bayesian regression, plus the GP on what it misses (model-inverse only; docs/envelope.md)
};
std::span<const Named<GpBasis>> mode_names(GpBasis) noexcept;

// controller.feedforward: where eq. (12)'s model terms are evaluated (docs/envelope.md).
enum class FeedforwardKind {
  kNone,          // "none": f_hat and b_hat as given (or nominal_model's f_hat on the estimates): the paper
  kModelInverse,  // "model-inverse": f_hat = -a^T x_d from [nominal] on the reference, u = B^-1(w) through its dead zone
};
std::span<const Named<FeedforwardKind>> mode_names(FeedforwardKind) noexcept;

// controller.differentiate: what the differentiator of Algorithm 1 (Levant's, or the high-gain observer) is fed.
enum class DifferentiatedSignal {
  kPosition,       // "position": y, so x_hat, x_hat', x_hat'' and e = x_hat - x_d (Algorithm 1 lines 6-7: the paper)
  // "tracking-error": y - x_d, so e_hat, e_hat', e_hat'' directly and x_hat = x_d + e_hat: the estimator's lag
  // acts on the error alone, not on the reference the plant follows (docs/envelope.md)
  kTrackingError,
};
std::span<const Named<DifferentiatedSignal>> mode_names(DifferentiatedSignal) noexcept;

// controller.gain_rule: the switching gain kappa of eq. (12) with a compensator.
enum class GainRule {
  kPaper,      // "paper": kappa = eta + 2 |d_hat| + 2 sigma (Algorithm 1 lines 11-12)
  kConformal,  // "conformal": kappa = eta + beta sigma, beta calibrated online on the residual (calibrated_gain.hpp)
};
std::span<const Named<GainRule>> mode_names(GainRule) noexcept;

// controller.residual: what the oracle feeds and what d_true (two_sigma_coverage) logs.
enum class ResidualKind {
  kTick,  // "tick": d = x''' - f_hat - b_hat u at the state and held input, eq. (11) (the paper)
  // "reference": d* at the reference, the correction that makes the model-inverse feed-forward the
  // true plant's inverse (model-inverse only; simulated_controller.hpp, docs/envelope.md)
  kReference,
};
std::span<const Named<ResidualKind>> mode_names(ResidualKind) noexcept;
// p_ff.feedforward, pid_ff.feedforward: the reference feed-forward of the servo loops
// (servo_controller.hpp), terms of the model inverse w = (x_d''' + a2 x_d'' + a1 x_d' + a0 x_d) / b.
enum class ServoFeedforward {
  kNone,          // "none": feedback only
  kVelocity,      // "velocity": a1 x_d' / b, the classic velocity feed-forward A_p x_d' / k_q
  kAcceleration,  // "acceleration": + a2 x_d'' / b
  kModel,         // "model": the whole model inverse, + (x_d''' + a0 x_d) / b
};
std::span<const Named<ServoFeedforward>> mode_names(ServoFeedforward) noexcept;

}  // namespace ehagp
