// controller.gain_floor: the sliding law's lambda and omega_s scheduled on the low-passed tracking error's
// peak (error_gain_schedule.hpp). The schedule against its closed forms (a first-order low-pass of a
// constant, a geometric release, the low-pass of an alternating sequence), and its wiring into the law:
// s of eq. (10) at a constant error c after the observer has settled is (g lambda)^2 c.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ehagp/control/controller.hpp"
#include "ehagp/control/error_gain_schedule.hpp"
#include "ehagp/control/trajectory.hpp"
#include "support/expect_refused.hpp"

namespace ehagp {
namespace {

constexpr double kDt = 1e-3;
constexpr double kFloor = 0.3;
constexpr double kFull = 1e-6;
constexpr double kAttack = 0.03;
constexpr double kRelease = 1.0;

double expected_scale(double peak) { return kFloor + (1.0 - kFloor) * std::min(1.0, peak / kFull); }

TEST(ErrorGainSchedule, FloorOneKeepsTheGainsFixed) {
  ErrorGainSchedule fixed(1.0, kFull, kAttack, kRelease);
  for (double e : {0.0, 1e-9, 1e-3, -5.0}) EXPECT_EQ(fixed.update(e, kDt), 1.0);
}

TEST(ErrorGainSchedule, AConstantErrorRaisesTheGainAsAFirstOrderLowPass) {
  ErrorGainSchedule g(kFloor, kFull, kAttack, kRelease);
  const double e = 0.5 * kFull;  // the low-pass settles at half the full-gain error: g -> floor + (1 - floor) / 2
  const double a = kDt / kAttack;
  for (int n = 1; n <= 400; ++n) {
    const double got = g.update(-e, kDt);  // the sign does not matter
    const double low_passed = e * (1.0 - std::pow(1.0 - a, n));
    ASSERT_NEAR(got, expected_scale(low_passed), 1e-12) << "tick " << n;
  }
  EXPECT_NEAR(g.scale(), kFloor + 0.5 * (1.0 - kFloor), 1e-5);
  for (int n = 0; n < 400; ++n) g.update(3.0 * kFull, kDt);
  EXPECT_DOUBLE_EQ(g.scale(), 1.0);  // past e_full: the full gains
}

TEST(ErrorGainSchedule, TheFullGainsAreReleasedOverTheReleaseTime) {
  ErrorGainSchedule g(kFloor, kFull, kAttack, kRelease);
  for (int n = 0; n < 1000; ++n) g.update(4.0 * kFull, kDt);  // low-pass at 4 e_full (to 1e-14)
  const double peak0 = 4.0 * kFull * (1.0 - std::pow(1.0 - kDt / kAttack, 1000));
  const double r = kDt / kRelease;
  for (int n = 1; n <= 3000; ++n) {
    const double got = g.update(0.0, kDt);  // the low-pass falls within tau_a; the peak by (1 - r) a tick
    ASSERT_NEAR(got, expected_scale(peak0 * std::pow(1.0 - r, n)), 1e-9) << "tick " << n;
  }
  // Full gains while the released peak is above e_full: ln 4 / r ticks (1.386 s), then down towards the floor.
  EXPECT_LT(g.scale(), kFloor + 0.25 * (1.0 - kFloor));
}

TEST(ErrorGainSchedule, ZeroMeanNoiseKeepsTheFloor) {
  // An error alternating +-sigma every tick: the low-pass's steady amplitude is sigma a / (2 - a).
  ErrorGainSchedule g(kFloor, kFull, kAttack, kRelease);
  const double sigma = 2.0 * kFull;  // twice the full-gain error, tick by tick
  for (int n = 0; n < 5000; ++n) g.update(n % 2 == 0 ? sigma : -sigma, kDt);
  const double a = kDt / kAttack;
  EXPECT_NEAR(g.scale(), expected_scale(sigma * a / (2.0 - a)), 1e-9);
  EXPECT_LT(g.scale(), kFloor + 0.05);
}

TEST(ErrorGainSchedule, ANonFiniteErrorOrStepIsIgnored) {
  ErrorGainSchedule g(kFloor, kFull, kAttack, kRelease);
  g.update(0.5 * kFull, kDt);
  const double before = g.scale();
  EXPECT_EQ(g.update(NAN, kDt), before);
  EXPECT_EQ(g.update(INFINITY, kDt), before);
  EXPECT_EQ(g.update(kFull, 0.0), before);
  g.reset();
  EXPECT_EQ(g.scale(), 1.0);
}

// The law: y = x_d + c (the observer on the tracking error sees the constant c), so after it settles
// e = c, e' = e'' = 0 and s = (g lambda)^2 c, with g from c alone: floor + (1 - floor) min(1, c / e_full).
TEST(ErrorGainSchedule, TheLawsSlidingVariableUsesTheScheduledLambda) {
  for (const double c : {0.25 * kFull, 0.6 * kFull, 2.0 * kFull}) {
    ControllerParams p;
    p.kind = "smc";
    p.smc.lambda = 100.0;
    p.smc.differentiate = DifferentiatedSignal::kTrackingError;
    p.differentiator.kind = DifferentiatorKind::kHighGain;
    p.differentiator.high_gain_bandwidth_rad_s = 100.0;
    p.smc.gain_floor = kFloor;
    p.smc.full_gain_error_m = kFull;
    SmcController law(p, TrajectoryParams{}, kDt, OracleAccess::kNone);
    const Trajectory reference(TrajectoryParams{});
    ControlOutput out;
    for (int k = 0; k < 3000; ++k) {
      const double t = kDt * k;
      out = law.step({t, reference(t).position + c});
    }
    const double g = expected_scale(c);
    EXPECT_NEAR(out.smc.s, g * g * 1e4 * c, 1e-6 * g * g * 1e4 * c) << "c = " << c;
  }
}

using test::expect_refused;

TEST(ErrorGainSchedule, ItsFieldsAreValidated) {
  ControllerParams p;
  for (double bad : {0.0, -0.1, 1.5, static_cast<double>(NAN)}) {
    p.smc.gain_floor = bad;
    expect_refused(p, "controller.gain_floor", "(0, 1]");
  }
  p.smc.gain_floor = 0.3;
  EXPECT_NO_THROW(p.validate());
  p.smc.full_gain_error_m = 0.0;
  expect_refused(p, "controller.full_gain_error_m", "> 0");
  p.smc.full_gain_error_m = 1e-6;
  p.smc.gain_attack_s = -1.0;
  expect_refused(p, "controller.gain_attack_s", "> 0");
  p.smc.gain_attack_s = 0.03;
  p.smc.gain_release_s = 0.0;
  expect_refused(p, "controller.gain_release_s", "> 0");
}

}  // namespace
}  // namespace ehagp
