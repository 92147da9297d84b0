// The rig side of SmcController (issue 14): the measured period and its jitter
// tolerance, a reference streamed by the rig (trajectory.kind = "external"), the
// GP window saved, read back and used for a warm start, and the read-only checks.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ehagp/control/controller.hpp"
#include "ehagp/estimate/differentiator.hpp"

namespace ehagp {
namespace {

constexpr double kTc = 0.01;

double position_at(double t) {
  return 0.2 * (1 - std::cos(std::numbers::pi * t / 15.0)) + 1e-3 * std::sin(7.0 * t);
}

ControllerParams gp_params() {
  ControllerParams p;  // the tuned defaults
  p.gp.window = 20;
  return p;
}

// --- measured period -------------------------------------------------------

// Time stamps off the k Tc grid by up to 10% of Tc (periods within 12%, inside kJitterTolerance): the
// estimates are those of exact time stamps, bit for bit, and nothing is flagged.
TEST(RigApi, JitterWithinToleranceIntegratesOverTc) {
  SmcController exact(gp_params(), TrajectoryParams{}, kTc);
  SmcController jittery(gp_params(), TrajectoryParams{}, kTc);
  int differing = 0;
  ControlOutput prev;
  for (int k = 0; k < 500; ++k) {
    const double t = k * kTc;
    const double y = position_at(t);
    const ControlOutput a = exact.step({t, y});
    const ControlOutput b = jittery.step({t + 0.1 * kTc * std::sin(1.3 * k), y});
    EXPECT_EQ(b.flags & kFlagJitter, 0U) << k;
    EXPECT_EQ(b.dt, kTc) << k;
    for (int i = 0; i < 3; ++i) differing += std::bit_cast<std::uint64_t>(a.x_hat[i]) != std::bit_cast<std::uint64_t>(b.x_hat[i]);
    if (k > 0) {  // eq. (11) over Tc (u differs: the reference is taken at the measured t)
      const double expected = (b.x_hat[2] - prev.x_hat[2]) / kTc - prev.smc.f_hat - jittery.b_hat() * prev.u;
      EXPECT_NEAR(b.smc.label, expected, 1e-9 * (1.0 + std::abs(expected))) << k;
    }
    prev = b;
  }
  EXPECT_EQ(differing, 0);
}

// A missed tick (2 Tc): flagged, the differentiator and the label use the measured period.
TEST(RigApi, MissedTickUsesTheMeasuredPeriod) {
  ControllerParams p = gp_params();
  SmcController c(p, TrajectoryParams{}, kTc);
  std::unique_ptr<Differentiator> reference = make_differentiator(p.differentiator);  // fed by hand
  const double times[] = {1.0, 1.0 + kTc, 1.0 + 3 * kTc, 1.0 + 4 * kTc};
  const double taus[] = {kTc, kTc, 2 * kTc, kTc};
  ControlOutput prev;
  for (int k = 0; k < 4; ++k) {
    const double y = position_at(times[k]);
    reference->update(y, k == 2 ? times[2] - times[1] : kTc);  // the measured period
    const ControlOutput out = c.step({times[k], y});
    EXPECT_EQ((out.flags & kFlagJitter) != 0U, k == 2) << k;
    EXPECT_NEAR(out.dt, taus[k], 1e-15) << k;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out.x_hat[i], reference->estimate(i)) << k << " " << i;
    if (k == 2) {  // eq. (11) label over the real period
      const double expected = (out.x_hat[2] - prev.x_hat[2]) / (2 * kTc) - prev.smc.f_hat - c.b_hat() * prev.u;
      EXPECT_NEAR(out.smc.label, expected, 1e-9 * std::abs(expected));
    }
    prev = out;
  }
}

TEST(RigApi, BadTimeStampsAreFlaggedAndTheOutputStaysFinite) {
  SmcController c(gp_params(), TrajectoryParams{}, kTc);
  c.step({1.0, position_at(1.0)});
  for (const double t : {1.0, 0.5, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const ControlOutput out = c.step({t, position_at(1.0)});
    EXPECT_NE(out.flags & kFlagJitter, 0U) << t;
    EXPECT_EQ(out.dt, kTc) << t;
    EXPECT_TRUE(std::isfinite(out.u) && std::isfinite(out.ref.position)) << t;
  }
}

// --- streamed reference ----------------------------------------------------

// Streaming the trajectory's own samples reproduces the internal trajectory bit for bit.
TEST(RigApi, StreamedReferenceEqualsTheInternalTrajectory) {
  const TrajectoryParams cosine;
  TrajectoryParams external;
  external.kind = TrajectoryKind::kExternal;
  const Trajectory trajectory(cosine);
  SmcController own(gp_params(), cosine, kTc);
  SmcController streamed(gp_params(), external, kTc);
  int differing = 0;
  for (int k = 0; k < 800; ++k) {
    const double t = k * kTc;
    const ControlOutput a = own.step({t, position_at(t)});
    const ControlOutput b = streamed.step({t, position_at(t), trajectory(t)});
    differing += std::bit_cast<std::uint64_t>(a.u) != std::bit_cast<std::uint64_t>(b.u);
    EXPECT_EQ(b.flags & kFlagNoReference, 0U);
  }
  EXPECT_EQ(differing, 0);
}

// eq. (10) with the streamed sample, and a missing sample holds the last one.
TEST(RigApi, ExternalReferenceIsUsedAndHeld) {
  TrajectoryParams external;
  external.kind = TrajectoryKind::kExternal;
  ControllerParams p = gp_params();
  SmcController c(p, external, kTc);
  const ReferenceSample r{0.01, 0.002, -0.03, 0.5};
  const double y = 0.012;
  const ControlOutput first = c.step({2.0, y, r});
  const double lam = p.smc.lambda;
  // First sample: x_hat = [y, 0, 0] (differentiator.hpp).
  const double s = (0.0 - r.acceleration) + 2 * lam * (0.0 - r.velocity) + lam * lam * (y - r.position);
  EXPECT_NEAR(first.smc.s, s, 1e-12 * std::abs(s));
  EXPECT_EQ(first.ref.jerk, r.jerk);
  const ControlOutput held = c.step({2.0 + kTc, y});
  EXPECT_NE(held.flags & kFlagNoReference, 0U);
  EXPECT_EQ(held.ref.position, r.position);
  EXPECT_EQ(held.ref.acceleration, r.acceleration);
}

// --- GP window: save, read back, warm start ----------------------------------

SmcController trained(int ticks) {
  SmcController c(gp_params(), TrajectoryParams{}, kTc);
  for (int k = 0; k < ticks; ++k) c.step({k * kTc, position_at(k * kTc)});
  return c;
}

TEST(RigApi, GpWindowRoundTripsBitForBit) {
  const SmcController c = trained(300);
  const GpWindow w = c.gp_window();
  ASSERT_EQ(w.size(), 20U);
  ASSERT_EQ(w.input_dim, 1U);
  std::stringstream text;
  write_gp_window(text, w);
  const GpWindow back = read_gp_window(text, "window.txt");
  ASSERT_EQ(back.size(), w.size());
  for (std::size_t i = 0; i < w.inputs.size(); ++i) EXPECT_EQ(std::bit_cast<std::uint64_t>(back.inputs[i]), std::bit_cast<std::uint64_t>(w.inputs[i]));
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(std::bit_cast<std::uint64_t>(back.targets[i]), std::bit_cast<std::uint64_t>(w.targets[i]));
}

// After a warm start the first tick's d_hat is the GP posterior mean of the saved
// pairs at that tick's s (eq. 7a), computed here by a dense solve.
TEST(RigApi, WarmStartPredictsFromTheSavedPairs) {
  const GpWindow w = trained(300).gp_window();
  SmcController c(gp_params(), TrajectoryParams{}, kTc);
  c.warm_start(w);
  ASSERT_EQ(c.gp()->size(), w.size());
  const double t = 3.0, y = position_at(3.0);
  const ControlOutput out = c.step({t, y});

  const GpHyperparameters& h = c.params().gp.hyper;
  const auto k = [&](double a, double b) {  // eq. (14)
    return h.signal_std * h.signal_std * std::exp(-0.5 * (a - b) * (a - b) / (h.lengthscales[0] * h.lengthscales[0]));
  };
  const Eigen::Index n = static_cast<Eigen::Index>(w.size());
  Eigen::MatrixXd K(n, n);
  Eigen::VectorXd ks(n), targets(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    targets(i) = w.targets[static_cast<std::size_t>(i)];
    ks(i) = k(w.inputs[static_cast<std::size_t>(i)], out.smc.s);
    for (Eigen::Index j = 0; j < n; ++j) K(i, j) = k(w.inputs[static_cast<std::size_t>(i)], w.inputs[static_cast<std::size_t>(j)]);
  }
  K.diagonal().array() += h.noise_std * h.noise_std;
  const double mean = ks.dot(K.llt().solve(targets));
  EXPECT_NEAR(out.smc.d_hat, mean, 1e-9 * (1.0 + std::abs(mean)));
  EXPECT_LT(c.gp_consistency_error(), 1e-12);
}

TEST(RigApi, WarmStartRejectsAWindowThatDoesNotFit) {
  const GpWindow w = trained(300).gp_window();
  ControllerParams small = gp_params();
  small.gp.window = 5;
  SmcController c(small, TrajectoryParams{}, kTc);
  EXPECT_THROW(c.warm_start(w), std::invalid_argument);
  EXPECT_EQ(c.gp()->size(), 0U);
  GpWindow two_d = w;
  two_d.input_dim = 2;
  two_d.inputs.resize(2 * w.size());
  SmcController d(gp_params(), TrajectoryParams{}, kTc);
  EXPECT_THROW(d.warm_start(two_d), std::invalid_argument);
  ControllerParams none = gp_params();
  none.kind = "smc";
  SmcController e(none, TrajectoryParams{}, kTc);
  EXPECT_THROW(e.warm_start(w), std::invalid_argument);
  EXPECT_EQ(e.gp_window().size(), 0U);
}

TEST(RigApi, ReadGpWindowNamesTheBadLine) {
  const struct {
    const char* text;
    const char* line;
  } cases[] = {
      {"ehagp-gp-window 2\ninput_dim 1\npairs 0\n", "w:1:"},
      {"ehagp-gp-window 1\ninput_dim 0\npairs 0\n", "w:2:"},
      {"ehagp-gp-window 1\ninput_dim 1\npairs 9999999\n", "w:3:"},
      {"ehagp-gp-window 1\ninput_dim 1\npairs 2\n0.5 1.0\n", "w:5:"},
      {"ehagp-gp-window 1\ninput_dim 1\npairs 1\n0.5 nan\n", "w:4:"},
      {"ehagp-gp-window 1\ninput_dim 1\npairs 1\n0.5 1.0 7\n", "w:4:"},
      {"ehagp-gp-window 1\ninput_dim 2\npairs 1\n0.5 1.0\n", "w:4:"},
  };
  for (const auto& c : cases) {
    std::istringstream in(c.text);
    try {
      read_gp_window(in, "w");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.line, 0), 0U) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    }
  }
}

// --- defaults --------------------------------------------------------------

TEST(RigApi, DefaultsAreTheTunedValuesAndPaperThePrintedOnes) {
  const ControllerParams d;
  EXPECT_EQ(d.smc.b_hat, 380.0);
  EXPECT_EQ(d.smc.boundary_layer, BoundaryLayer::kSampled);
  EXPECT_EQ(d.gp.window, 10U);
  EXPECT_EQ(d.differentiator.lipschitz, 1.0);
  const ControllerParams p = ControllerParams::paper();
  EXPECT_EQ(p.smc.b_hat, 1.0);
  EXPECT_EQ(p.smc.phi, 0.8);
  EXPECT_EQ(p.smc.kappa, 0.5);
  EXPECT_EQ(p.smc.boundary_layer, BoundaryLayer::kFixed);
  EXPECT_EQ(p.gp.hyper.noise_std, 0.6);
  EXPECT_EQ(p.gp.hyper.signal_std, 3.0);
  EXPECT_EQ(p.gp.hyper.lengthscales[0], 50.0);
}

}  // namespace
}  // namespace ehagp
