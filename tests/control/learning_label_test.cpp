// The labels made from the law's own feedback (controller.label = feedback-error,
// reference-residual) with the learning gain controller.label_gain: each tick's label
// recomputed by hand from the previous tick's outputs (eq. 12's feedback terms, the
// nominal model's a^T e), and the learning loop converging on d* (the simulator's
// exact correction at the reference, reference_residual.hpp) in a closed loop of the
// mismatched plant.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/estimate/differentiator.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "support/expect_refused.hpp"
#include "support/mismatched_plant.hpp"

namespace ehagp {
namespace {

ControllerParams learning_params(LabelSource label, double gain) {
  ControllerParams p;
  p.kind = "smc-gp";
  p.label = label;
  p.smc.feedforward = FeedforwardKind::kModelInverse;
  p.smc.boundary_layer = BoundaryLayer::kLinear;
  p.smc.lambda = 60.0;
  p.smc.sliding_bandwidth_rad_s = 30.0;
  p.smc.phi = 0.01;
  p.smc.label_gain = gain;
  p.gp.features = {GpFeature::kUFeedforward};
  p.gp.feature_scales = {1.0};
  p.gp.window = 20;
  p.gp.hyper.lengthscales = {0.5};
  p.gp.hyper.signal_std = 300.0;
  p.gp.hyper.noise_std = 30.0;
  return p;
}

// label_k = d_hat[k-1] + gamma (2 lambda e'' + lambda^2 e' + kappa sat(s/phi) + omega_s s)[k-1]
//           (+ gamma (a0 e + a1 e' + a2 e'')[k-1] for reference-residual), from the outputs of tick k-1.
double label_by_hand(const ControllerParams& p, const ControlOutput& prev, bool with_model) {
  const double lam = p.smc.lambda;
  const double e = prev.x_hat[0] - prev.ref.position;
  const double e1 = prev.x_hat[1] - prev.ref.velocity;
  const double e2 = prev.x_hat[2] - prev.ref.acceleration;
  const double s = e2 + 2.0 * lam * e1 + lam * lam * e;
  double feedback = 2.0 * lam * e2 + lam * lam * e1 + prev.smc.kappa * std::clamp(s / prev.smc.phi, -1.0, 1.0) +
                    p.smc.sliding_bandwidth_rad_s * s;
  if (with_model) {
    const LinearCoefficients a = derived_quantities(p.nominal).a;
    feedback += a.a0 * e + a.a1 * e1 + a.a2 * e2;
  }
  return prev.smc.d_hat + p.smc.label_gain * feedback;
}

// The reference of the label tests (1 mm cosine, 1 s), and the position they feed the law at tick k (1 kHz): 20 %
// off the reference, with a 3 um ripple, so that every feedback term is at work.
TrajectoryParams label_test_reference() {
  TrajectoryParams t;
  t.kind = TrajectoryKind::kCosine;
  t.amplitude_m = 1e-3;
  t.period_s = 1.0;
  return t;
}
double label_test_position(int k) {
  return 1.2e-3 * (1.0 - std::cos(2.0 * std::numbers::pi * (k * 1e-3))) + 3e-6 * std::sin(37.0 * k);
}

void expect_labels_by_hand(LabelSource label, double gain) {
  const ControllerParams p = learning_params(label, gain);
  SmcController c(p, label_test_reference(), 1e-3);
  ControlOutput prev = c.step({0.0, 0.0});
  int checked = 0;
  for (int k = 1; k < 400; ++k) {
    const ControlOutput out = c.step({k * 1e-3, label_test_position(k)});
    const double expected = label_by_hand(p, prev, label == LabelSource::kReferenceResidual);
    EXPECT_NEAR(out.smc.label, expected, 1e-9 * (1.0 + std::abs(expected))) << "tick " << k;
    checked += std::abs(expected - prev.smc.d_hat) > 1.0 ? 1 : 0;  // a label that differs from d_hat
    prev = out;
  }
  EXPECT_GT(checked, 300);
}

TEST(LearningLabel, FeedbackErrorIsDhatPlusGammaTimesTheFeedback) {
  expect_labels_by_hand(LabelSource::kFeedbackError, 1.0);
  expect_labels_by_hand(LabelSource::kFeedbackError, 0.2);
}

TEST(LearningLabel, ReferenceResidualAddsTheModelsDriftAtTheError) {
  expect_labels_by_hand(LabelSource::kReferenceResidual, 1.0);
  expect_labels_by_hand(LabelSource::kReferenceResidual, 0.05);
}

// controller.label_observer_bandwidth_rad_s: the label's feedback is eq. (12)'s feedback at the errors of a second
// high-gain observer of that bandwidth, here a separate Differentiator fed the same signal (y - x_d when the law
// differentiates the tracking error, y when it differentiates the position); the law's own x_hat stays its
// [differentiator]'s, at 40 rad/s.
TEST(LearningLabel, TheLabelsObserverMakesTheLabelsFeedback) {
  for (const DifferentiatedSignal signal : {DifferentiatedSignal::kTrackingError, DifferentiatedSignal::kPosition}) {
    ControllerParams p = learning_params(LabelSource::kFeedbackError, 0.7);
    p.differentiator.kind = DifferentiatorKind::kHighGain;
    p.differentiator.high_gain_bandwidth_rad_s = 40.0;
    p.smc.differentiate = signal;
    p.smc.label_observer_bandwidth_rad_s = 150.0;
    DifferentiatorParams label_params = p.differentiator;
    label_params.high_gain_bandwidth_rad_s = 150.0;
    const std::unique_ptr<Differentiator> label_observer = make_differentiator(label_params);
    SmcController c(p, label_test_reference(), 1e-3);
    ControlOutput prev = c.step({0.0, 0.0});
    label_observer->update(signal == DifferentiatedSignal::kTrackingError ? 0.0 - prev.ref.position : 0.0, 1e-3);
    double largest_gap = 0.0;  // between the label's errors and the law's own
    for (int k = 1; k < 400; ++k) {
      const double y = label_test_position(k);
      const ControlOutput out = c.step({k * 1e-3, y});
      // The label of tick k is made from tick k-1: the observer's estimates after the sample of k-1.
      ControlOutput by_hand = prev;
      for (int i = 0; i < 3; ++i) by_hand.x_hat[i] = label_observer->estimate(i);
      if (signal == DifferentiatedSignal::kTrackingError) {
        by_hand.x_hat[0] += prev.ref.position;
        by_hand.x_hat[1] += prev.ref.velocity;
        by_hand.x_hat[2] += prev.ref.acceleration;
      }
      largest_gap = std::max(largest_gap, std::abs(by_hand.x_hat[2] - prev.x_hat[2]));
      const double expected = label_by_hand(p, by_hand, false);
      EXPECT_NEAR(out.smc.label, expected, 1e-9 * (1.0 + std::abs(expected))) << "tick " << k;
      label_observer->update(signal == DifferentiatedSignal::kTrackingError ? y - out.ref.position : y, 1e-3);
      prev = out;
    }
    EXPECT_GT(largest_gap, 1e-4) << "the two observers must differ for the test to show anything";
  }
}

// RMS of d_hat - d* and of d* over the ticks from t_from on (d_true is d* with controller.residual = reference).
struct ResidualFit {
  double rms_miss = 0.0;
  double rms_dstar = 0.0;
};
ResidualFit residual_fit(const Scenario& s, double t_from) {
  const ScenarioRun run = run_scenario(s);
  double miss = 0.0;
  double dstar = 0.0;
  int n = 0;
  for (const TickRecord& r : run.record.ticks) {
    if (r.t < t_from) continue;
    miss += (r.control.smc.d_hat - r.d_true) * (r.control.smc.d_hat - r.d_true);
    dstar += r.d_true * r.d_true;
    ++n;
  }
  return {std::sqrt(miss / n), std::sqrt(dstar / n)};
}

// The learning loop on d*, the simulator's exact correction of the feed-forward at the reference (computed
// from the true plant by reference_residual.hpp, no code shared with the label): on the mismatched plant, a
// quiet feedback (lambda = 60, omega_s = 30: position gain lambda^2 omega_s / a1 = 0.7 1/s) and the GP on u_ff,
// the reference-residual label makes d_hat converge on d* (within 5 % RMS after 5 s of a 0.1 Hz cosine); the
// feedback-error label, which sees only the feedback's share (lambda^2 + 2 lambda omega_s) / (a1 + ...) = 4.5 %
// of d* - d_hat above that gain, does not (docs/envelope.md, "The learned part on the reference").
TEST(LearningLabel, ReferenceResidualConvergesOnDstarWhereTheFeedbackErrorDoesNot) {
  Scenario s = builtin_scenario("cobem2019-1khz-envelope");
  s.plant = test::mismatched_plant();
  ControllerParams& c = s.controller;
  c.label = LabelSource::kReferenceResidual;
  c.gp.basis = GpBasis::kNone;  // the window GP alone learns, on the position's estimates (the design of session 7)
  c.smc.differentiate = DifferentiatedSignal::kPosition;
  c.smc.boundary_layer = BoundaryLayer::kLinear;
  c.smc.lambda = 60.0;
  c.smc.sliding_bandwidth_rad_s = 30.0;
  c.smc.phi = 1000.0;  // kappa sat(s/phi) negligible: the linear term alone
  c.gp.features = {GpFeature::kUFeedforward};
  c.gp.feature_scales = {1.0};
  c.gp.window = 100;
  c.gp.subsample = 10;
  c.gp.hyper.lengthscales = {2.0};
  c.gp.hyper.signal_std = 300.0;
  c.gp.hyper.noise_std = 30.0;
  s.trajectory.amplitude_m = 2.34e-3;  // 0.1 Hz at 10 % of the mismatched plant's envelope
  s.trajectory.period_s = 10.0;
  s.simulation.duration_s = 10.0;
  const ResidualFit residual = residual_fit(s, 5.0);
  EXPECT_GT(residual.rms_dstar, 100.0);  // d* is large on this plant: most of the valve's command
  EXPECT_LT(residual.rms_miss, 0.05 * residual.rms_dstar);
  c.label = LabelSource::kFeedbackError;
  const ResidualFit feedback = residual_fit(s, 5.0);
  EXPECT_GT(feedback.rms_miss, 0.5 * feedback.rms_dstar);
}

// validate() names the field, and the message says what would be allowed.
using test::expect_refused;

TEST(LearningLabel, GainAndModelAreValidated) {
  ControllerParams p = learning_params(LabelSource::kFeedbackError, 0.0);
  expect_refused(p, "controller.label_gain", "> 0");
  p.smc.label_gain = 0.5;
  p.label = LabelSource::kReferenceResidual;
  EXPECT_NO_THROW(p.validate());
  p.smc.feedforward = FeedforwardKind::kNone;
  expect_refused(p, "controller.label", "model-inverse");
  p.smc.feedforward = FeedforwardKind::kModelInverse;
  p.gp.prior_mean = GpPriorMean::kHeldInput;
  expect_refused(p, "gp.prior_mean", "reference-residual");
  p.gp.prior_mean = GpPriorMean::kZero;
  p.smc.label_observer_bandwidth_rad_s = -1.0;
  expect_refused(p, "controller.label_observer_bandwidth_rad_s", ">= 0");
  p.smc.label_observer_bandwidth_rad_s = 150.0;
  expect_refused(p, "controller.label_observer_bandwidth_rad_s", "high-gain");  // the default differentiator is levant
  p.differentiator.kind = DifferentiatorKind::kHighGain;
  EXPECT_NO_THROW(p.validate());
  p.label = LabelSource::kEstimateDifference;
  expect_refused(p, "controller.label_observer_bandwidth_rad_s", "feedback-error");
}

}  // namespace
}  // namespace ehagp
