// The pieces of the envelope design (docs/envelope.md): the model-inverse
// feed-forward against the plant model itself (EhaPlant, an independent
// implementation of eq. 1 with the dead zone), the conformal gain's coverage
// against the Gaussian quantile, the uniform-bound scale by hand, and the
// validation of the new options.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ehagp/common/field_error.hpp"
#include "ehagp/control/calibrated_gain.hpp"
#include "ehagp/control/compensator.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/control/model_feedforward.hpp"
#include "ehagp/plant/eha_plant.hpp"

namespace ehagp {
namespace {

ReferenceSample reference(double x, double v, double a, double j) { return {x, v, a, j}; }

// Outside the blend, the plant driven by u = B^-1(w) at the reference's state has x''' = w - a^T x_d.
TEST(ModelFeedforward, InverseMakesThePlantProduceTheAskedJerk) {
  const EhaParams p;
  const EhaPlant plant(p);
  const ModelFeedforward ff(p, 0.0);
  for (const ReferenceSample& r : {reference(0.0, 0.0, 0.0, 0.0), reference(0.05, 0.01, 0.5, 2.0),
                                   reference(-0.1, -0.015, -3.0, -40.0), reference(0.2, 0.02, 100.0, 0.0)}) {
    const ModelFeedforward::Gains g = ff.gains(r);
    const State x(r.position, r.velocity, r.acceleration);
    for (double w : {-3000.0, -100.0, -1.0, 1.0, 50.0, 2500.0}) {
      const double u = ff.inverse(w, g);
      const double expected = w + ff.drift(r);
      EXPECT_NEAR(plant.jerk(x, u), expected, 1e-9 * std::abs(w) + 1e-9) << "w = " << w;
      EXPECT_NEAR(ff.input_term(u, g), w, 1e-9 * std::abs(w));
    }
    // The drift is the plant's jerk with the spool closed (u inside the dead zone).
    EXPECT_NEAR(ff.drift(r), plant.jerk(x, 0.0), 1e-9 * std::abs(plant.jerk(x, 0.0)) + 1e-12);
  }
}

// The inverse with shifted edges is the inverse of the plant whose dead zone has those edges (the gains do not
// depend on the edges); with no shift it is the plain inverse to the bit.
TEST(ModelFeedforward, ShiftedEdgesInvertThePlantWithThoseEdges) {
  const EhaParams p;
  const ModelFeedforward ff(p, 0.0);
  for (const ModelFeedforward::EdgeShift shift :
       {ModelFeedforward::EdgeShift{0.22, -0.18}, ModelFeedforward::EdgeShift{-0.3, 0.25}}) {
    EhaParams q = p;
    q.deadzone_left_V += shift.left;
    q.deadzone_right_V += shift.right;
    const EhaPlant plant(q);
    for (const ReferenceSample& r : {reference(0.0, 0.0, 0.0, 0.0), reference(0.05, 0.01, 0.5, 2.0),
                                     reference(-0.1, -0.015, -3.0, -40.0)}) {
      const ModelFeedforward::Gains g = ff.gains(r);
      const State x(r.position, r.velocity, r.acceleration);
      for (double w : {-3000.0, -100.0, -1.0, 1.0, 50.0, 2500.0}) {
        const double u = ff.inverse(w, g, shift);
        EXPECT_NEAR(plant.jerk(x, u), w + ff.drift(r), 1e-9 * std::abs(w) + 1e-9) << "w = " << w;
        EXPECT_EQ(ff.inverse(w, g, ModelFeedforward::EdgeShift{}), ff.inverse(w, g));
      }
      EXPECT_DOUBLE_EQ(ff.inverse(0.0, g, shift), 0.5 * (q.deadzone_left_V + q.deadzone_right_V));
    }
  }
}

// The hold margin (controller.deadzone_hold_margin_V): on a valve whose edges lie up to the margin inside the
// model's, a small demand against the reference's branch leaves the valve on that branch (the true valve still
// opens that way or closes) where the exact inverse jumps past the other true edge and reverses the flow (a relay).
TEST(ModelFeedforward, TheHoldMarginKeepsTheReferencesBranchThroughANarrowerDeadZone) {
  const EhaParams p;
  const double m = 0.1;
  const ModelFeedforward exact(p, 0.0);
  const ModelFeedforward held(p, 0.0, m);
  EhaParams q = p;  // edges 0.06 V inside the model's on both sides
  q.deadzone_left_V += 0.06;
  q.deadzone_right_V -= 0.06;
  const EhaPlant plant(q);
  const ModelFeedforward::EdgeShift none{};
  for (const ReferenceSample& r : {reference(0.0, 0.0, 0.0, 0.0), reference(0.05, 0.0, 0.0, 0.0), reference(-0.03, 0.0, 0.0, 0.0)}) {
    const ModelFeedforward::Gains g = held.gains(r);
    const State x(r.position, r.velocity, r.acceleration);
    const double flow_at_rest = plant.jerk(x, 0.5 * (q.deadzone_left_V + q.deadzone_right_V));  // valve closed
    for (double share : {0.05, 0.3, 0.59, 0.9}) {
      const double w_right = -share * m * g.right;  // a demand against the right branch, within the margin
      const double u_held = held.inverse(w_right, g, none, +1);
      EXPECT_GE(u_held, p.deadzone_right_V - m);
      EXPECT_GE(plant.jerk(x, u_held), flow_at_rest) << "share " << share;     // on the right branch or closed
      EXPECT_LT(plant.jerk(x, exact.inverse(w_right, g)), flow_at_rest);    // the exact inverse reverses it
      const double w_left = share * m * g.left;
      const double u_left = held.inverse(w_left, g, none, -1);
      EXPECT_LE(u_left, p.deadzone_left_V + m);
      EXPECT_LE(plant.jerk(x, u_left), flow_at_rest) << "share " << share;
      EXPECT_GT(plant.jerk(x, exact.inverse(w_left, g)), flow_at_rest);
    }
    for (double w : {-3000.0, -1.5 * m * g.right, -1.0, 0.0, 1.0, 1.5 * m * g.left, 2500.0}) {
      // No reference branch, or a demand beyond the margin or with the branch: the exact inverse, bit for bit.
      EXPECT_EQ(held.inverse(w, g, none, 0), exact.inverse(w, g)) << "w = " << w;
      if (w <= -m * g.right || w > 0.0) EXPECT_EQ(held.inverse(w, g, none, +1), exact.inverse(w, g)) << "w = " << w;
      if (w >= m * g.left || w < 0.0) EXPECT_EQ(held.inverse(w, g, none, -1), exact.inverse(w, g)) << "w = " << w;
      EXPECT_EQ(exact.inverse(w, g, none, +1), exact.inverse(w, g));  // a margin of 0 changes nothing
      EXPECT_EQ(exact.inverse(w, g, none, -1), exact.inverse(w, g));
    }
  }
}

TEST(ModelFeedforward, BlendIsContinuousAndMonotone) {
  const EhaParams p;
  const double w0 = 20.0;
  const ModelFeedforward exact(p, 0.0);
  const ModelFeedforward ff(p, w0);
  const ModelFeedforward::Gains g = ff.gains(ReferenceSample{});
  EXPECT_DOUBLE_EQ(ff.inverse(w0, g), exact.inverse(w0, g));
  EXPECT_DOUBLE_EQ(ff.inverse(-w0, g), exact.inverse(-w0, g));
  EXPECT_NEAR(ff.inverse(w0 * (1.0 - 1e-12), g), exact.inverse(w0, g), 1e-9);
  double before = ff.inverse(-2.0 * w0, g);
  for (double w = -2.0 * w0; w <= 2.0 * w0; w += 0.25) {
    const double u = ff.inverse(w, g);
    EXPECT_GE(u, before) << "w = " << w;
    before = u;
  }
  // Exact inverse at w = 0: the middle of the dead zone, where the spool is closed.
  EXPECT_DOUBLE_EQ(exact.inverse(0.0, g), 0.5 * (p.deadzone_left_V + p.deadzone_right_V));
}

// Gibbs & Candes (2021), Prop. 1 on log beta: |miss rate - alpha| <= (log beta_max - log beta_min + gamma) / (gamma K).
// On i.i.d. N(0, 1) residuals with sigma = 1 the threshold settles near the 97.5 % quantile, 1.95996.
TEST(ConformalGain, ReachesItsCoverageAndTheGaussianQuantile) {
  const double gamma = 0.005;
  ConformalGain gain(0.95, gamma, 3.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 400000;
  int misses = 0;
  double beta_max = 3.0;
  double beta_min = 3.0;
  double beta_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = normal(rng);
    if (std::abs(r) > gain.beta()) ++misses;
    gain.observe(r, 1.0);
    beta_max = std::max(beta_max, gain.beta());
    beta_min = std::min(beta_min, gain.beta());
    if (k >= n / 2) beta_sum += gain.beta();
  }
  const double bound = (std::log(beta_max / beta_min) + gamma) / (gamma * n);
  EXPECT_LE(std::abs(static_cast<double>(misses) / n - 0.05), bound);
  EXPECT_NEAR(beta_sum / (n / 2), 1.95996, 0.03);
  gain.reset();
  EXPECT_DOUBLE_EQ(gain.beta(), 3.0);
  gain.observe(std::nan(""), 1.0);  // ignored
  EXPECT_DOUBLE_EQ(gain.beta(), 3.0);
}

TEST(ConformalGain, UniformBoundScaleByHand) {
  // sqrt(2 log(M / delta)) with M / delta = e^2: exactly 2.
  EXPECT_NEAR(uniform_bound_scale(std::exp(2.0) * 0.05, 0.05), 2.0, 1e-12);
  EXPECT_NEAR(uniform_bound_scale(10.0, 0.05), std::sqrt(2.0 * std::log(200.0)), 1e-12);
}

TEST(EnvelopeOptions, ConflictsAndRangesAreNamed) {
  ControllerParams p;
  p.smc.feedforward = FeedforwardKind::kModelInverse;
  p.nominal_model = true;
  try {
    p.validate();
    FAIL() << "feedforward with nominal_model accepted";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "controller.feedforward");
  }
  p.nominal_model = false;
  p.label = LabelSource::kFeedbackError;
  p.gp.prior_mean = GpPriorMean::kHeldInput;
  try {
    p.validate();
    FAIL() << "feedback-error label with the held-input prior accepted";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "gp.prior_mean");
  }
  p.gp.prior_mean = GpPriorMean::kZero;
  EXPECT_NO_THROW(p.validate());
  p.smc.coverage = 1.0;
  EXPECT_THROW(p.validate(), FieldError);
  p.smc.coverage = 0.95;
  p.smc.conformal_step = 0.0;
  EXPECT_THROW(p.validate(), FieldError);
  p.smc.conformal_step = 0.01;
  p.smc.deadzone_blend_m_s3 = -1.0;
  EXPECT_THROW(p.validate(), FieldError);
  p.smc.deadzone_blend_m_s3 = 10.0;
  p.smc.deadzone_hold_margin_V = 0.1;  // the margin keeps a branch of the exact inverse, which the blend replaces
  try {
    p.validate();
    ADD_FAILURE() << "a hold margin with a blend";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "controller.deadzone_hold_margin_V");
  }
  p.smc.deadzone_blend_m_s3 = 0.0;
  EXPECT_NO_THROW(p.validate());
  p.smc.deadzone_hold_margin_V = -0.1;
  EXPECT_THROW(p.validate(), FieldError);
}

// The law with the feed-forward: at rest on a constant reference inside the exact model, no feedback,
// no compensator, u is the dead-zone inverse of the model's jerk demand (eq. 12 with f_hat on x_d).
TEST(EnvelopeOptions, LawAppliesTheInverseAndReportsTheModelResidualBase) {
  ControllerParams p;
  p.kind = "smc";
  p.smc.feedforward = FeedforwardKind::kModelInverse;
  p.smc.kappa = 0.0;
  TrajectoryParams t;
  t.kind = TrajectoryKind::kCosine;
  t.amplitude_m = 0.0;  // x_d = 0: w = 0 - feedback; with y = 0 the feedback is 0
  SmcController c(p, t, 1e-3);
  const ControlOutput out = c.step({0.0, 0.0});
  EXPECT_DOUBLE_EQ(out.u, 0.5 * (p.nominal.deadzone_left_V + p.nominal.deadzone_right_V));
  // f_hat + b_hat u is the model's jerk (0 here: the spool closed, at rest).
  EXPECT_NEAR(out.smc.f_hat + c.b_hat() * out.u, 0.0, 1e-12);
}

// controller.differentiate: fed the reference itself (y = x_d, a 3 Hz cosine), the law that differentiates the
// tracking error estimates x = x_d and its derivatives exactly (the observer sees 0), so e = s = 0 and the
// feedback is nothing; the one that differentiates the position lags the cosine by the observer's dynamics:
// its e_hat'' is the observer's error on x_d'' (here more than 1 % of the cosine's acceleration).
TEST(EnvelopeOptions, DifferentiatingTheTrackingErrorSeesNoLagOnTheReference) {
  TrajectoryParams t;
  t.kind = TrajectoryKind::kCosine;
  t.amplitude_m = 0.5e-3;
  t.period_s = 1.0 / 3.0;
  const double tc = 1e-3;
  const double w = 2.0 * std::acos(-1.0) * 3.0;
  double worst_on_error = 0.0;
  double worst_on_position = 0.0;
  for (DifferentiatedSignal signal : {DifferentiatedSignal::kTrackingError, DifferentiatedSignal::kPosition}) {
    ControllerParams p;
    p.kind = "smc";
    p.smc.feedforward = FeedforwardKind::kModelInverse;
    p.smc.differentiate = signal;
    p.differentiator.kind = DifferentiatorKind::kHighGain;
    p.differentiator.high_gain_bandwidth_rad_s = 98.0;
    SmcController c(p, t, tc);
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double time = k * tc;
      const double y = t.amplitude_m * (1.0 - std::cos(w * time));  // x_d of the cosine, by hand
      const ControlOutput out = c.step({time, y});
      if (k < 1000) continue;  // the observer's start-up
      worst = std::max(worst, std::abs(out.x_hat[2] - out.ref.acceleration));
      if (signal == DifferentiatedSignal::kTrackingError) {
        EXPECT_NEAR(out.x_hat[0], y, 1e-15);
        EXPECT_NEAR(out.x_hat[1], t.amplitude_m * w * std::sin(w * time), 1e-12);
        EXPECT_NEAR(out.smc.s, 0.0, 1e-9);
      }
    }
    (signal == DifferentiatedSignal::kTrackingError ? worst_on_error : worst_on_position) = worst;
  }
  const double acceleration = t.amplitude_m * w * w;
  EXPECT_LT(worst_on_error, 1e-9 * acceleration);
  EXPECT_GT(worst_on_position, 0.01 * acceleration);
}

// controller.oracle_learns: the oracle adds a window GP that learns label - truth of the label's tick; a second
// GP fed those differences by hand predicts what the oracle adds to each tick's truth, and the oracle's sigma
// is that GP's. Without the GP the oracle is the truth alone, sigma 0.
TEST(OracleCompensator, LearnsWhatTheTruthLeavesInTheLabel) {
  GpHyperparameters hyper;
  hyper.noise_std = 0.1;
  hyper.signal_std = 2.0;
  hyper.lengthscales = {0.5};
  OracleCompensator oracle(std::make_unique<GpCompensator>(1, 8, hyper, make_window_policy(WindowPolicyKind::kFifo)));
  GpCompensator by_hand(1, 8, hyper, make_window_policy(WindowPolicyKind::kFifo));
  double previous_truth = 0.0;
  std::array<double, 1> previous_x{0.0};
  for (int k = 0; k < 30; ++k) {
    const std::array<double, 1> x{std::sin(0.4 * k)};
    const double truth = 3.0 * std::cos(0.25 * k);
    if (k > 0) {
      const double label = previous_truth + 0.7 * previous_x[0] * previous_x[0];  // the truth misses x^2
      oracle.learn(previous_x, label);
      by_hand.learn(previous_x, label - previous_truth);
    }
    const DisturbanceEstimate got = oracle.estimate(x, truth);
    const DisturbanceEstimate want = by_hand.estimate(x, truth);
    EXPECT_NEAR(got.mean, truth + want.mean, 1e-12) << k;
    EXPECT_NEAR(got.std, want.std, 1e-12) << k;
    previous_truth = truth;
    previous_x = x;
  }
  EXPECT_GT(std::abs(oracle.estimate(std::array<double, 1>{0.9}, 0.0).mean), 0.3);  // it learned 0.7 x^2
  OracleCompensator truth_alone;
  EXPECT_FALSE(truth_alone.learn(std::array<double, 1>{0.0}, 5.0));
  const DisturbanceEstimate t = truth_alone.estimate(std::array<double, 1>{0.0}, -4.0);
  EXPECT_EQ(t.mean, -4.0);
  EXPECT_EQ(t.std, 0.0);
}

// ahead() (controller.feedforward_lead_ticks) is the Taylor series with the jerk held: exact on a
// cubic, checked against the cubic evaluated at t + h by hand.
TEST(ReferenceAhead, ExactOnACubic) {
  const auto at = [](double t) {  // x = 1 + 2t - 3t^2 + 4t^3
    return ReferenceSample{1.0 + 2.0 * t - 3.0 * t * t + 4.0 * t * t * t, 2.0 - 6.0 * t + 12.0 * t * t, -6.0 + 24.0 * t, 24.0};
  };
  for (double t : {0.0, 0.3, -1.2}) {
    for (double h : {0.0, 5e-4, 0.25}) {
      const ReferenceSample a = ahead(at(t), h);
      const ReferenceSample b = at(t + h);
      EXPECT_NEAR(a.position, b.position, 1e-12);
      EXPECT_NEAR(a.velocity, b.velocity, 1e-12);
      EXPECT_NEAR(a.acceleration, b.acceleration, 1e-12);
      EXPECT_EQ(a.jerk, b.jerk);
    }
  }
  const ReferenceSample r{0.1, -0.2, 0.3, -0.4};
  const ReferenceSample same = ahead(r, 0.0);  // no lead: the sample itself, bit for bit
  EXPECT_EQ(same.position, r.position);
  EXPECT_EQ(same.velocity, r.velocity);
  EXPECT_EQ(same.acceleration, r.acceleration);
}

}  // namespace
}  // namespace ehagp
