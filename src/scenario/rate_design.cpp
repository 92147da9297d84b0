#include "ehagp/scenario/rate_design.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/validate.hpp"
#include "ehagp/estimate/differentiator.hpp"
#include "ehagp/scenario/envelope_check.hpp"

namespace ehagp {
namespace {

// Impulse responses shorter than this fraction of their first value are cut off.
constexpr double kImpulseTail = 1e-12;
constexpr int kMaxImpulseTicks = 1000000;

double input_gain(const ControllerParams& c) {
  if (!c.nominal_model) return c.smc.b_hat;
  const DerivedQuantities q = derived_quantities(c.nominal);
  return 0.5 * (q.b_at_rest_left + q.b_at_rest_right);  // as SmcController takes it
}

}  // namespace

double predicted_noise_tv_V_per_s(double bandwidth_rad_s, double period_s, double lambda, double b_hat,
                                  double sensor_std_m) {
  require_positive("observer bandwidth", bandwidth_rad_s);
  require_positive("control period", period_s);
  require_positive("controller.lambda", lambda);
  require_finite("controller.b_hat", b_hat);
  if (b_hat == 0.0) throw FieldError("controller.b_hat", "0", "finite and non-zero");
  require_non_negative("sensor std", sensor_std_m);
  DifferentiatorParams p;
  p.kind = DifferentiatorKind::kHighGain;
  p.order = 2;
  p.high_gain_bandwidth_rad_s = bandwidth_rad_s;
  const auto observer = make_differentiator(p);
  const double w_s = 1.0 / period_s;  // kappa/phi of the sampled boundary layer at its limit
  const double c2 = 2.0 * lambda + w_s;
  const double c1 = lambda * lambda + 2.0 * lambda * w_s;
  const double c0 = lambda * lambda * w_s;
  observer->update(0.0, period_s);  // initializes at rest
  double sum_sq = 0.0;
  double u_before = 0.0;
  double first = 0.0;
  for (int k = 0; k < kMaxImpulseTicks; ++k) {
    observer->update(k == 0 ? 1.0 : 0.0, period_s);  // a unit impulse of position noise
    const double u = -(c2 * observer->estimate(2) + c1 * observer->estimate(1) + c0 * observer->estimate(0)) / b_hat;
    const double du = u - u_before;
    u_before = u;
    sum_sq += du * du;
    if (k == 0) first = std::abs(du);
    if (k > 10 && std::abs(du) < kImpulseTail * first) break;
  }
  return sensor_std_m * std::sqrt(sum_sq) * std::sqrt(2.0 / std::numbers::pi) / period_s;
}

double sensor_noise_std_m(const SensorParams& sensor) noexcept {
  const double q = sensor.quantization_m;
  return std::sqrt(q * q / 12.0 + sensor.noise_std_m * sensor.noise_std_m);
}

RateDesign design_for_rate(const ControllerParams& controller, double control_rate_hz, const SensorParams& sensor) {
  require_positive("control rate", control_rate_hz);
  sensor.validate();
  RateDesign d;
  d.control_rate_hz = control_rate_hz;
  d.sim_rate_hz = kSimRatePerControlRate * control_rate_hz;
  d.omega_h_rad_s = std::sqrt(derived_quantities(controller.nominal).a.a1);
  d.sensor_std_m = sensor_noise_std_m(sensor);
  const double tc = 1.0 / control_rate_hz;
  const double b_hat = input_gain(controller);
  const auto tv = [&](double w) {
    return predicted_noise_tv_V_per_s(w, tc, controller.smc.lambda, b_hat, d.sensor_std_m);
  };
  double w = kObserverFractionOfHydraulicMode * d.omega_h_rad_s;
  if (tv(w) > kNoiseTvBudgetVPerS) {  // the noise-added TV grows with w: bisect for the budget
    double lo = 0.0;
    double hi = w;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (tv(mid) > kNoiseTvBudgetVPerS ? hi : lo) = mid;
    }
    w = lo;
  }
  d.observer_bandwidth_rad_s = w;
  d.noise_tv_V_per_s = tv(w);
  d.sliding_bandwidth_rad_s = kSlidingGainFactor * d.omega_h_rad_s * w * tc;
  return d;
}

Scenario rate_aware_scenario(const Scenario& base, const std::string& name, double control_rate_hz,
                             const SensorParams& sensor) {
  const RateDesign d = design_for_rate(base.controller, control_rate_hz, sensor);
  Scenario s = base;
  s.name = name;
  s.simulation.control_rate_hz = d.control_rate_hz;
  s.simulation.sim_rate_hz = d.sim_rate_hz;
  s.sensor = sensor;
  s.controller.differentiator.kind = DifferentiatorKind::kHighGain;
  s.controller.differentiator.order = 2;
  s.controller.differentiator.high_gain_bandwidth_rad_s = d.observer_bandwidth_rad_s;
  s.controller.gp.prior_mean = GpPriorMean::kHeldInput;
  s.controller.smc.boundary_layer = BoundaryLayer::kBandwidth;
  s.controller.smc.sliding_bandwidth_rad_s = d.sliding_bandwidth_rad_s;
  s.controller.smc.u_max_V = amplifier_limit_V(base.controller);  // a rig's amplifier (issue 22)
  return s;
}

Scenario envelope_scenario(const Scenario& base, const std::string& name, double control_rate_hz,
                           const SensorParams& sensor) {
  Scenario s = rate_aware_scenario(base, name, control_rate_hz, sensor);
  const double omega_h = std::sqrt(derived_quantities(s.controller.nominal).a.a1);
  const double r = std::clamp(control_rate_hz / kEnvelopeReferenceRateHz, kEnvelopeObserverRateFloor, 1.0);
  ControllerParams& c = s.controller;
  c.smc.u_max_V = kEnvelopeAmplifierV;
  c.smc.feedforward = FeedforwardKind::kModelInverse;
  c.smc.feedforward_lead_ticks = kEnvelopeFeedforwardLeadTicks;
  c.nominal_model = false;
  c.label = LabelSource::kFeedbackError;
  c.gp.prior_mean = GpPriorMean::kZero;
  c.gp.basis = GpBasis::kValve;
  c.gp.basis_residual_gp = true;
  c.gp.basis_edges_in_inverse = true;  // each branch's learned edge in the inverse (docs/envelope.md design item 8)
  // The reference's branch kept at holds (design item 9), a share of the model's dead zone.
  c.smc.deadzone_hold_margin_V = kEnvelopeHoldMarginShare * (c.nominal.deadzone_right_V - c.nominal.deadzone_left_V);
  c.gp.basis_noise_std = kEnvelopeBasisNoiseStd;
  c.gp.basis_prior_std = kEnvelopeBasisPriorStd;
  c.gp.basis_drift = kEnvelopeBasisDrift;
  c.smc.lambda = kEnvelopeLambdaPerOmegaH * omega_h;
  c.smc.differentiate = DifferentiatedSignal::kTrackingError;
  c.differentiator.high_gain_bandwidth_rad_s = r * kEnvelopeObserverPerOmegaH * omega_h;
  c.smc.sliding_bandwidth_rad_s = kEnvelopeSlidingPerOmegaH * omega_h;
  c.smc.label_observer_bandwidth_rad_s = kEnvelopeLabelObserverPerOmegaH * omega_h;
  const double sensor_std = sensor_noise_std_m(sensor);
  if (sensor_std > 0.0) {  // a noiseless sensor leaves nothing for the schedule to keep out
    c.smc.gain_floor = kEnvelopeGainFloor;
    c.smc.full_gain_error_m = sensor_std;
  }
  // kappa = eta + beta sigma, beta calibrated to 95 % on the observed residual; phi small so that the
  // layer is kappa / omega_s at every kappa (the sliding gain stays omega_s when kappa is small).
  c.smc.gain_rule = GainRule::kConformal;
  c.smc.phi = kEnvelopeMinimumLayer;
  // The oracle is the same law fed d*, the exact feed-forward, with its window GP learning what d* leaves
  // (the hold, the feedback through the true dead zone): the learned law started from the truth, a bound on
  // what learning can reach. d_true / two_sigma_coverage refer to d* (reference_residual.hpp).
  c.smc.residual = ResidualKind::kReference;
  c.oracle_learns = true;
  return s;
}

}  // namespace ehagp
