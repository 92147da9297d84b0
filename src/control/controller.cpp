#include "ehagp/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/sign.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/common/validate.hpp"
#include "ehagp/control/calibrated_gain.hpp"
#include "ehagp/control/label_alignment.hpp"
#include "ehagp/control/training_pair.hpp"

namespace ehagp {
namespace {

// sat(s/phi) of eq. (12).
double sat(double v) noexcept { return std::clamp(v, -1.0, 1.0); }

// The labels made from the law's own feedback (no jerk), learned with a zero prior.
bool feedback_label(LabelSource l) noexcept {
  return l == LabelSource::kFeedbackError || l == LabelSource::kReferenceResidual;
}

}  // namespace

ControllerParams::ControllerParams() {
  differentiator.lipschitz = 1.0;  // cobem2019(-tuned): about the 99th percentile of |jerk| in closed loop
  jerk_differentiator.order = 3;
}

ControllerParams ControllerParams::paper() {
  ControllerParams p;
  p.smc.b_hat = 1.0;
  p.smc.kappa = 0.5;
  p.smc.boundary_layer = BoundaryLayer::kFixed;
  p.gp.window = 100;
  p.differentiator.lipschitz = 0.1;
  return p;
}

void SmcParams::validate() const {
  require_positive("controller.lambda", lambda);
  require_positive("controller.phi", phi);
  require_non_negative("controller.eta", eta);
  require_finite("controller.b_hat", b_hat);
  if (b_hat == 0.0) throw FieldError("controller.b_hat", "0", "finite and non-zero");
  require_finite("controller.f_hat", f_hat);
  require_non_negative("controller.kappa", kappa);
  require_non_negative("controller.u_max_V", u_max_V);
  require_positive("controller.sliding_bandwidth_rad_s", sliding_bandwidth_rad_s);
  require_non_negative("controller.deadzone_blend_m_s3", deadzone_blend_m_s3);
  require_non_negative("controller.deadzone_hold_margin_V", deadzone_hold_margin_V);
  if (deadzone_hold_margin_V > 0.0 && deadzone_blend_m_s3 > 0.0) {
    throw FieldError("controller.deadzone_hold_margin_V", shortest_double(deadzone_hold_margin_V),
                     "0 with controller.deadzone_blend_m_s3 > 0",
                     "controller.deadzone_hold_margin_V = " + shortest_double(deadzone_hold_margin_V) +
                         " is not allowed with controller.deadzone_blend_m_s3 = " + shortest_double(deadzone_blend_m_s3) +
                         ": the hold margin keeps a branch of the exact inverse, which the blend replaces; set one of them");
  }
  require_non_negative("controller.feedforward_lead_ticks", feedforward_lead_ticks);
  require_in_range("controller.coverage", coverage, 0.5, 0.9999);
  require_positive("controller.conformal_step", conformal_step);
  require_positive("controller.label_gain", label_gain);
  require_non_negative("controller.label_observer_bandwidth_rad_s", label_observer_bandwidth_rad_s);
  if (!(gain_floor > 0.0 && gain_floor <= 1.0)) {
    const std::string value = shortest_double(gain_floor);
    throw FieldError("controller.gain_floor", value, "in (0, 1]",
                     "controller.gain_floor = " + value + " is not allowed: it is the smallest share of lambda and "
                     "sliding_bandwidth_rad_s the law runs at, in (0, 1] (1: fixed gains)");
  }
  require_positive("controller.full_gain_error_m", full_gain_error_m);
  require_positive("controller.gain_attack_s", gain_attack_s);
  require_positive("controller.gain_release_s", gain_release_s);
}

void ControllerParams::validate() const {
  controller_kind(kind);  // throws FieldError listing the kinds
  smc.validate();
  p_ff.validate("p_ff");
  pid_ff.validate("pid_ff");
  nominal.validate("nominal");  // checked even when unused: a typo is reported, not kept
  if (nominal_model && smc.feedforward == FeedforwardKind::kModelInverse) {
    throw FieldError("controller.feedforward", "\"model-inverse\"", "\"none\" with controller.nominal_model = true",
                     "controller.feedforward = \"model-inverse\" is not allowed with controller.nominal_model = true: "
                     "both set f_hat from [nominal] (on the reference and on the estimates); choose one");
  }
  if (smc.residual == ResidualKind::kReference && smc.feedforward != FeedforwardKind::kModelInverse) {
    throw FieldError("controller.residual", "\"reference\"", "\"tick\" unless controller.feedforward = \"model-inverse\"",
                     "controller.residual = \"reference\" is not allowed with controller.feedforward = \"none\": d* is the "
                     "correction of the model-inverse feed-forward at the reference; set both or neither");
  }
  differentiator.validate();
  if (differentiator.order < 2) {
    const std::string value = std::to_string(differentiator.order);
    throw FieldError("differentiator.order", value, ">= 2",
                     "differentiator.order = " + value + " is not allowed: the controller needs x'' so it must be >= 2");
  }
  jerk_differentiator.validate("jerk_differentiator");
  if (smc.label_observer_bandwidth_rad_s > 0.0) {
    const std::string value = shortest_double(smc.label_observer_bandwidth_rad_s);
    if (!feedback_label(label)) {
      throw FieldError("controller.label_observer_bandwidth_rad_s", value,
                       "0 unless controller.label = \"feedback-error\" or \"reference-residual\"",
                       "controller.label_observer_bandwidth_rad_s = " + value + " is not allowed with controller.label = \"" +
                           std::string(mode_name(label)) + "\": it sets the observer of the labels made from the feedback (feedback-error, reference-residual); set it to 0");
    }
    if (differentiator.kind != DifferentiatorKind::kHighGain) {
      throw FieldError("controller.label_observer_bandwidth_rad_s", value,
                       "0 unless differentiator.kind = \"high-gain\"",
                       "controller.label_observer_bandwidth_rad_s = " + value +
                           " is not allowed with differentiator.kind = \"" + std::string(mode_name(differentiator.kind)) +
                           "\": the label's observer is the [differentiator] at another bandwidth, which only the high-gain observer has; set it to 0");
    }
  }
  if (label == LabelSource::kJerkDifferentiator) {
    if (jerk_differentiator.order < 3) {
      const std::string value = std::to_string(jerk_differentiator.order);
      throw FieldError("jerk_differentiator.order", value, ">= 3",
                       "jerk_differentiator.order = " + value + " is not allowed: a jerk estimate needs order >= 3");
    }
  }
  if (feedback_label(label) && gp.prior_mean != GpPriorMean::kZero) {
    const std::string name(mode_name(label));
    throw FieldError("gp.prior_mean", "\"held-input\"", "\"zero\" with controller.label = \"" + name + "\"",
                     "gp.prior_mean = \"held-input\" is not allowed with controller.label = \"" + name +
                         "\": that label is already the correction beyond the model, so the prior mean must be \"zero\"");
  }
  if (label == LabelSource::kReferenceResidual && smc.feedforward != FeedforwardKind::kModelInverse) {
    throw FieldError("controller.label", "\"reference-residual\"", "not \"reference-residual\" unless controller.feedforward = \"model-inverse\"",
                     "controller.label = \"reference-residual\" is not allowed with controller.feedforward = \"none\": set "
                     "controller.feedforward = \"model-inverse\" (the label adds the [nominal] model's drift at the error "
                     "to the feedback, which is the residual only with f_hat on the reference)");
  }
  if (gp.window < 1 || gp.window > kMaxGpWindow) {
    throw FieldError("gp.window", std::to_string(gp.window),
                     ">= 1 and <= " + std::to_string(kMaxGpWindow) +
                         " (the factor takes 8 N^2 bytes, 200 MB at the limit, and a tick about 6 ms)");
  }
  if (gp.label_lead_ticks > kMaxLabelLead) {
    throw FieldError("gp.label_lead_ticks", std::to_string(gp.label_lead_ticks), "<= " + std::to_string(kMaxLabelLead));
  }
  if (gp.subsample < 1 || gp.subsample > kMaxLabelSubsample) {
    throw FieldError("gp.subsample", std::to_string(gp.subsample), ">= 1 and <= " + std::to_string(kMaxLabelSubsample));
  }
  if (gp.basis != GpBasis::kNone) {
    if (smc.feedforward != FeedforwardKind::kModelInverse) {
      throw FieldError("gp.basis", "\"valve\"", "\"none\" unless controller.feedforward = \"model-inverse\"",
                       "gp.basis = \"valve\" is not allowed with controller.feedforward = \"none\": its basis functions "
                       "are the model-inverse feed-forward's terms at the reference; set both or neither");
    }
    if (gp.label_lead_ticks != 0 || gp.subsample != 1) {
      throw FieldError("gp.basis", "\"valve\"", "\"none\" unless gp.label_lead_ticks = 0 and gp.subsample = 1",
                       "gp.basis = \"valve\" pairs each label with the basis of its own tick: it needs "
                       "gp.label_lead_ticks = 0 and gp.subsample = 1");
    }
    require_positive("gp.basis_prior_std", gp.basis_prior_std);
    require_positive("gp.basis_noise_std", gp.basis_noise_std);
    require_non_negative("gp.basis_drift", gp.basis_drift);
    if (!(gp.basis_spool_share >= 0.0 && gp.basis_spool_share < 1.0)) {
      const std::string value = shortest_double(gp.basis_spool_share);
      throw FieldError("gp.basis_spool_share", value, "in [0, 1)",
                       "gp.basis_spool_share = " + value + " is not allowed: it is the share of the valve's relative "
                       "gain and edge errors that the spool's gain explains on both sides, in [0, 1) (at 1 the "
                       "edges' errors would follow the gains' exactly and the prior would be singular)");
    }
  }
  FeatureMap check(gp.features, gp.feature_scales);
  gp.hyper.validate(check.dim(), "gp");
}

SmcController::SmcController(const ControllerParams& params, const TrajectoryParams& trajectory,
                             double control_period_s, OracleAccess access)
    : params_(params),
      compensator_kind_(controller_kind(params.kind).compensator),
      needs_oracle_(compensator_kind_ == CompensatorKind::kOracle ||
                    (compensator_kind_ == CompensatorKind::kGp && params.label == LabelSource::kOracle)),
      clock_(control_period_s),
      reference_(trajectory),
      layer_time_s_(1.0 / params.smc.sliding_bandwidth_rad_s),
      feature_map_(params.gp.features, params.gp.feature_scales),
      conformal_(params.smc.coverage, params.smc.conformal_step,
                 uniform_bound_scale(static_cast<double>(params.gp.window), 1.0 - params.smc.coverage)),
      gain_schedule_(params.smc.gain_floor, params.smc.full_gain_error_m, params.smc.gain_attack_s,
                     params.smc.gain_release_s),
      alignment_(feature_map_.dim(), params.gp.label_lead_ticks, params.gp.subsample) {
  params_.validate();
  if (!controller_kind(params_.kind).sliding_mode) {
    throw FieldError("controller.kind", params_.kind, "smc, smc-gp or smc-oracle for SmcController",
                     "controller.kind = \"" + params_.kind +
                         "\" is not a sliding-mode kind: make it with ehagp::make_controller (controller_kinds.hpp)");
  }
  if (needs_oracle_ && access != OracleAccess::kSimulator) {
    const std::string field = compensator_kind_ == CompensatorKind::kOracle ? "controller.kind" : "controller.label";
    const std::string value = compensator_kind_ == CompensatorKind::kOracle ? params_.kind : "oracle";
    throw FieldError(field, value, "not oracle on a rig",
                     field + " = \"" + value + "\" is not allowed here: it needs the simulator's true jerk, which a rig "
                             "does not have (use ehagp::SimulatedController from ehagp/sim/simulated_controller.hpp)");
  }
  require_positive("control period", control_period_s);
  b_hat_ = params_.smc.b_hat;
  if (params_.smc.feedforward == FeedforwardKind::kModelInverse) {
    feedforward_.emplace(params_.nominal, params_.smc.deadzone_blend_m_s3, params_.smc.deadzone_hold_margin_V);
  }
  if (params_.nominal_model || feedforward_) {
    const DerivedQuantities q = derived_quantities(params_.nominal);
    nominal_a_ = q.a;
    b_hat_ = 0.5 * (q.b_at_rest_left + q.b_at_rest_right);
  }
  differentiator_ = make_differentiator(params_.differentiator);
  if (params_.smc.label_observer_bandwidth_rad_s > 0.0) {
    DifferentiatorParams label_observer = params_.differentiator;
    label_observer.high_gain_bandwidth_rad_s = params_.smc.label_observer_bandwidth_rad_s;
    label_differentiator_ = make_differentiator(label_observer);
  }
  if (params_.label == LabelSource::kJerkDifferentiator) jerk_differentiator_ = make_differentiator(params_.jerk_differentiator);
  switch (compensator_kind_) {
    case CompensatorKind::kNone: compensator_ = std::make_unique<NoCompensator>(); break;
    case CompensatorKind::kOracle: {
      const GpCompensatorParams& g = params_.gp;
      auto gp = params_.oracle_learns ? std::make_unique<GpCompensator>(feature_map_.dim(), g.window, g.hyper,
                                                                         make_window_policy(g.policy))
                                      : nullptr;
      gp_ = gp.get();
      compensator_ = std::make_unique<OracleCompensator>(std::move(gp));
      break;
    }
    case CompensatorKind::kGp: {
      const GpCompensatorParams& g = params_.gp;
      const bool with_gp = g.basis == GpBasis::kNone || g.basis_residual_gp;
      auto gp = with_gp ? std::make_unique<GpCompensator>(feature_map_.dim(), g.window, g.hyper,
                                                          make_window_policy(g.policy))
                        : nullptr;
      gp_ = gp.get();
      if (g.basis == GpBasis::kNone) {
        compensator_ = std::move(gp);
        break;
      }
      valve_basis_.emplace(params_.nominal);
      const std::array<double, kValveBasisSize> prior_mean{};
      const std::array<double, kValveBasisSize * kValveBasisSize> prior_cov =
          valve_prior_covariance(params_.nominal, g.basis_prior_std, g.basis_spool_share);
      const BasisRegression regression(kValveBasisSize, prior_mean, prior_cov, g.basis_noise_std,
                                       g.basis_drift * std::sqrt(control_period_s));  // per pair: one per tick
      auto basis = std::make_unique<BasisCompensator>(regression, std::move(gp));
      if (g.basis_edges_in_inverse) basis_edges_ = &basis->regression();
      compensator_ = std::move(basis);
      break;
    }
  }
}

GpCompensator* SmcController::gp_compensator() noexcept { return gp_; }

const OnlineGp* SmcController::gp() const noexcept { return gp_ == nullptr ? nullptr : &gp_->gp(); }

void SmcController::reset() noexcept {
  differentiator_->reset();
  if (jerk_differentiator_) jerk_differentiator_->reset();
  if (label_differentiator_) label_differentiator_->reset();
  compensator_->reset();
  clock_.reset();
  reference_.reset();
  u_prev_ = f_hat_prev_ = xddot_prev_ = d_hat_prev_ = sigma_prev_ = feedback_prev_ = 0.0;
  conformal_.reset();
  gain_schedule_.reset();
  alignment_.reset();
}

GpWindow SmcController::gp_window() const {
  GpWindow w;
  const OnlineGp* model = gp();
  if (model == nullptr) return w;
  w.input_dim = model->input_dim();
  for (std::size_t i = 0; i < model->size(); ++i) {
    const std::span<const double> x = model->input(i);
    w.inputs.insert(w.inputs.end(), x.begin(), x.end());
    w.targets.push_back(model->target(i));
  }
  return w;
}

void SmcController::warm_start(const GpWindow& window) {
  reset();
  GpCompensator* c = gp_compensator();
  if (c == nullptr) {
    throw std::invalid_argument("warm start: controller.kind = \"" + params_.kind +
                                "\" has no GP window; it must be a kind with the GP compensator (smc-gp)");
  }
  if (window.input_dim != feature_map_.dim() || window.inputs.size() != window.size() * window.input_dim) {
    throw std::invalid_argument("warm start: the window has input_dim " + std::to_string(window.input_dim) +
                                " but gp.features has " + std::to_string(feature_map_.dim()) + " feature(s)");
  }
  if (window.size() > params_.gp.window) {
    throw std::invalid_argument("warm start: the window holds " + std::to_string(window.size()) +
                                " pairs, more than gp.window = " + std::to_string(params_.gp.window));
  }
  for (std::size_t i = 0; i < window.size(); ++i) c->gp().add(window.input(i), window.targets[i]);
}

double SmcController::gp_consistency_error() const {
  const OnlineGp* model = gp();
  return model == nullptr ? 0.0 : model->consistency_error();
}

double SmcController::observed_jerk(double oracle_jerk, double dt) const noexcept {
  switch (params_.label) {
    case LabelSource::kEstimateDifference: return (differentiator_->estimate(2) - xddot_prev_) / dt;
    case LabelSource::kJerkDifferentiator: return jerk_differentiator_->estimate(3);
    case LabelSource::kOracle: return oracle_jerk;
    case LabelSource::kFeedbackError:
    case LabelSource::kReferenceResidual: break;  // not a jerk: see step()
  }
  return 0.0;
}

std::array<double, 3> SmcController::state_estimate(const ReferenceSample& ref) const noexcept {
  std::array<double, 3> x_hat{};
  for (int i = 0; i < 3; ++i) x_hat[i] = differentiator_->estimate(i);
  if (params_.smc.differentiate == DifferentiatedSignal::kTrackingError) {  // x_hat = x_d + e_hat
    x_hat[0] += ref.position;
    x_hat[1] += ref.velocity;
    x_hat[2] += ref.acceleration;
  }
  return x_hat;
}

double SmcController::f_hat(const std::array<double, 3>& x_hat, const ReferenceSample& ref) const noexcept {
  if (feedforward_) return feedforward_->drift(ref);  // -a^T x_d, eq. (1) on the reference
  if (!params_.nominal_model) return params_.smc.f_hat;
  return -(nominal_a_.a0 * x_hat[0] + nominal_a_.a1 * x_hat[1] + nominal_a_.a2 * x_hat[2]);  // -a^T x, eq. (1)
}

double SmcController::model_f_hat(double fh, double u, const ModelFeedforward::Gains& gains) const noexcept {
  // With the dead-zone model the input term is B(u), not b_hat u: its excess joins f_hat so that
  // d = jerk - f_hat - b_hat u (eq. 11) is the model's residual for the label, the oracle and d_true.
  return feedforward_ ? fh + feedforward_->input_term(u, gains) - b_hat_ * u : fh;
}

std::array<double, 3> SmcController::label_errors(const ReferenceSample& ref) const noexcept {
  std::array<double, 3> e{};
  for (int i = 0; i < 3; ++i) e[i] = label_differentiator_->estimate(i);
  if (params_.smc.differentiate == DifferentiatedSignal::kPosition) {  // it estimated x: e = x_hat - x_d
    e[0] -= ref.position;
    e[1] -= ref.velocity;
    e[2] -= ref.acceleration;
  }
  return e;
}

double SmcController::feedback_of(const std::array<double, 3>& e, double kappa, double phi, double g) const noexcept {
  const SmcParams& p = params_.smc;
  const double lambda = p.lambda * g;
  const double s = e[2] + 2.0 * lambda * e[1] + lambda * lambda * e[0];  // eq. (10)
  const double linear = p.boundary_layer == BoundaryLayer::kLinear ? p.sliding_bandwidth_rad_s * g * s : 0.0;
  return 2.0 * lambda * e[2] + lambda * lambda * e[1] + kappa * sat(s / phi) + linear;
}

ControlOutput SmcController::step(const TickInput& in) noexcept {
  ControlOutput out;
  SmcDiagnostics& diag = out.smc;
  const SmcParams& p = params_.smc;
  const CompensatorKind kind = compensator_kind_;
  const bool held_input_prior = params_.gp.prior_mean == GpPriorMean::kHeldInput;
  const double oracle_jerk = in.oracle_jerk;

  const TickClock::Time time = clock_.time_of(in.t, out.flags);
  const double dt = time.dt;
  out.dt = dt;
  diag.b_hat = b_hat_;
  if (!std::isfinite(in.y)) {  // a bad sample: the valve closed (0 V), no state touched
    out.flags |= kFlagBadSample;
    out.ref = reference_.at(in, time.t, out.flags);
    out.x_hat = state_estimate(out.ref);
    return out;
  }

  // Algorithm 1 lines 6-8: reference, tracking errors from the estimates, s (eq. 10).
  out.ref = reference_.at(in, time.t, out.flags);
  const double observed = p.differentiate == DifferentiatedSignal::kTrackingError ? in.y - out.ref.position : in.y;
  differentiator_->update(observed, dt);
  if (jerk_differentiator_) jerk_differentiator_->update(in.y, dt);
  if (label_differentiator_) label_differentiator_->update(observed, dt);
  out.x_hat = state_estimate(out.ref);
  const double e = out.x_hat[0] - out.ref.position;
  const double e_dot = out.x_hat[1] - out.ref.velocity;
  const double e_ddot = out.x_hat[2] - out.ref.acceleration;
  // lambda and omega_s of this tick (controller.gain_floor < 1: scheduled on the error; otherwise as given).
  const double g = gain_schedule_.update(e, dt);
  const double lambda = p.lambda * g;
  diag.s = e_ddot + 2.0 * lambda * e_dot + lambda * lambda * e;  // eq. (10)
  const ReferenceSample ff_ref = feedforward_ ? ahead(out.ref, p.feedforward_lead_ticks * clock_.period_s()) : out.ref;
  const double fh = f_hat(out.x_hat, ff_ref);
  const ModelFeedforward::Gains gains = feedforward_ ? feedforward_->gains(ff_ref) : ModelFeedforward::Gains{};
  diag.f_hat = fh;

  // Line 16 of the previous tick: add the pair completed by this sample.
  if (clock_.has_previous()) {
    diag.label = feedback_label(params_.label)
                     ? d_hat_prev_ + p.label_gain * feedback_prev_  // what the loop added beyond the model at k-1
                     : observed_disturbance(observed_jerk(oracle_jerk, dt), f_hat_prev_, b_hat_, u_prev_);  // eq. (11)
    if ((kind == CompensatorKind::kGp || (kind == CompensatorKind::kOracle && params_.oracle_learns)) &&
        std::isfinite(diag.label)) {
      const std::optional<LabelAlignment::Pair> pair = alignment_.offer(diag.label);
      if (pair && compensator_->learn(pair->features, gp_target(pair->label, u_prev_, held_input_prior ? b_hat_ : 0.0))) {
        out.flags |= kFlagGpRepair;
      }
    }
    conformal_.observe(diag.label - d_hat_prev_, sigma_prev_);
  }

  // Lines 9-12: d_hat, sigma_d, delta, kappa.
  const double u_ff = feedforward_ ? feedforward_->inverse(out.ref.jerk - fh, gains) : 0.0;  // eq. (12) at e = 0, d_hat = 0
  FeatureSignals sig{diag.s, out.x_hat, u_prev_, out.ref, u_ff};
  const std::span<const double> features = feature_map_(sig, features_now_);
  const double oracle_d = p.residual == ResidualKind::kReference
                              ? in.oracle_residual  // d* at the reference (SimulatedController)
                              : oracle_jerk - model_f_hat(fh, u_prev_, gains) - b_hat_ * u_prev_;
  if (kind == CompensatorKind::kOracle && !std::isfinite(oracle_d)) out.flags |= kFlagNoOracle;
  const double r_hat = out.ref.jerk - fh;  // the reference's own demand x_d''' - f_hat(x_d)
  std::array<double, kValveBasisSize> h{};
  if (valve_basis_) {  // gp.basis = valve: h of this tick (valve_basis.hpp)
    h = (*valve_basis_)(ff_ref, r_hat, gains);
    compensator_->set_basis(h);
  }
  const DisturbanceEstimate est = compensator_->estimate(features, oracle_d);
  diag.d_hat = std::isfinite(est.mean) ? est.mean : 0.0;
  if (kind == CompensatorKind::kGp && held_input_prior) diag.d_hat -= b_hat_ * u_prev_;  // + mu at this tick
  diag.sigma_d = std::isfinite(est.std) ? est.std : 0.0;
  if (kind == CompensatorKind::kNone) {
    diag.kappa = p.kappa;
  } else if (p.gain_rule == GainRule::kConformal) {
    diag.kappa = p.eta + (diag.sigma_d > 0.0 ? conformal_.beta() * diag.sigma_d : 0.0);  // calibrated_gain.hpp
  } else {
    // The oracle goes through the same rule with sigma_d = 0, so only the estimate differs.
    const double delta = std::abs(diag.d_hat) + 2.0 * diag.sigma_d;  // line 11 (Consideration 2)
    diag.kappa = p.eta + std::abs(diag.d_hat) + delta;                 // line 12
  }
  diag.bound = diag.kappa - p.eta;
  switch (p.boundary_layer) {
    case BoundaryLayer::kFixed: diag.phi = p.phi; break;
    case BoundaryLayer::kSampled: diag.phi = std::max(p.phi, diag.kappa * clock_.period_s()); break;
    case BoundaryLayer::kBandwidth: diag.phi = std::max(p.phi, diag.kappa * layer_time_s_ / g); break;
    case BoundaryLayer::kLinear: diag.phi = p.phi; break;
  }
  const double linear = p.boundary_layer == BoundaryLayer::kLinear ? p.sliding_bandwidth_rad_s * g * diag.s : 0.0;

  // Line 13, eq. (12).
  const double w = -fh - diag.d_hat + out.ref.jerk - 2.0 * lambda * e_ddot - lambda * lambda * e_dot -
                   diag.kappa * sat(diag.s / diag.phi) - linear;  // in the printed order: reproduce stays bit for bit
  // The feedback part of w, for the feedback-error label: on the label's own observer's errors if it has one.
  const std::array<double, 3> label_e = label_differentiator_ ? label_errors(out.ref) : std::array{e, e_dot, e_ddot};
  const double feedback = feedback_of(label_e, diag.kappa, diag.phi, g);
  const int reference_branch = static_cast<int>(sign_of(r_hat));  // the branch the hold margin keeps
  double u = 0.0;
  if (basis_edges_ != nullptr) {
    // gp.basis_edges_in_inverse: d_hat carries the basis's edge error on r_hat's branch (h[1] or h[3]); without it
    // the demand v picks the branch, and the inverse jumps to that branch's learned edge, delta + beta_edge. On
    // r_hat's branch this is the same u; across it (the feedback turned the demand) it lands on the other branch's
    // own learned edge instead of carrying this one's error over (docs/envelope.md design item 8).
    const std::span<const double> beta = basis_edges_->coefficients();
    const double v = w + h[1] * beta[1] + h[3] * beta[3];
    u = feedforward_->inverse(v, gains, ModelFeedforward::EdgeShift{beta[3], beta[1]}, reference_branch);
  } else {
    u = feedforward_ ? feedforward_->inverse(w, gains, ModelFeedforward::EdgeShift{}, reference_branch) : w / b_hat_;
  }
  if (p.u_max_V > 0.0 && std::abs(u) > p.u_max_V) {
    u = std::copysign(p.u_max_V, u);
    out.flags |= kFlagSaturated;
  }
  out.u = u;
  diag.f_hat = model_f_hat(fh, u, gains);

  clock_.commit(time.t);
  reference_.commit(out.ref);
  u_prev_ = u;
  f_hat_prev_ = diag.f_hat;
  d_hat_prev_ = diag.d_hat;
  sigma_prev_ = diag.sigma_d;
  // reference-residual: plus the nominal model's own response to the error, a_hat^T e (the plant's f - f_hat(x_d)),
  // so that the label is d* up to e''': e''' + a^T e + feedback = d* - d_hat inside the loop (docs/envelope.md).
  feedback_prev_ = params_.label == LabelSource::kReferenceResidual
                       ? feedback + (nominal_a_.a0 * label_e[0] + nominal_a_.a1 * label_e[1] + nominal_a_.a2 * label_e[2])
                       : feedback;
  xddot_prev_ = out.x_hat[2];
  alignment_.push(features);
  return out;
}

}  // namespace ehagp
