// check_reference (scenario/envelope_check.hpp) against the reference's peak
// speed and acceleration worked out by hand from its formula, and the run
// status vocabulary (run_status.hpp) on hand-built metrics.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "ehagp/scenario/envelope_check.hpp"
#include "ehagp/scenario/run_status.hpp"

namespace ehagp {
namespace {

// v_max at 10 V by eq. (3) at PL = 0 with the section 5 values.
const double kVExtend = 0.6 * 0.025 * 2.2e-6 * (10.0 - 0.9) * std::sqrt(7e6 / 850.0) / 1.1e-3;
const double kVRetract = 0.6 * 0.025 * 1.8e-6 * (10.0 - 1.1) * std::sqrt(7e6 / 850.0) / 1.1e-3;

TEST(EnvelopeCheck, ThePapersCosineIsTwoPointOneTimesOutside) {
  const EnvelopeCheck c = check_reference(builtin_scenario("cobem2019"));
  ASSERT_TRUE(c.known);
  EXPECT_TRUE(c.limit_assumed);  // the paper sets no amplifier limit
  EXPECT_EQ(c.envelope.u_max_V, 10.0);
  // x_d = 0.2 (1 - cos(2 pi t / 30)): peak speed 0.2 2 pi / 30 both ways, peak acceleration 0.2 (2 pi / 30)^2.
  const double w = 2.0 * std::numbers::pi / 30.0;
  EXPECT_NEAR(c.demand.peak_speed_extend_m_s, 0.2 * w, 1e-6);
  EXPECT_NEAR(c.demand.peak_speed_retract_m_s, 0.2 * w, 1e-6);
  EXPECT_NEAR(c.demand.peak_abs_acceleration_m_s2, 0.2 * w * w, 1e-8);
  EXPECT_NEAR(c.demand.mean_abs_acceleration_m_s2(), 0.2 * w * w * 2.0 / std::numbers::pi, 1e-5);  // 3 periods
  EXPECT_NEAR(c.speed_ratio_retract, 0.2 * w / kVRetract, 1e-4);
  EXPECT_NEAR(c.speed_ratio_extend, 0.2 * w / kVExtend, 1e-4);
  EXPECT_NEAR(c.ratio, 2.11, 0.01);  // issue 22: "2.1x outside"
  const std::string warning = envelope_warning(c);
  EXPECT_NE(warning.find("2.11x outside"), std::string::npos) << warning;
  EXPECT_NE(warning.find("assumed"), std::string::npos) << warning;
  EXPECT_NE(warning.find("retracting"), std::string::npos) << warning;
}

TEST(EnvelopeCheck, ASmoothedStepOnlyExtendsAndStaysInside) {
  Scenario s = builtin_scenario("cobem2019-1khz");
  s.trajectory.kind = TrajectoryKind::kStep;
  s.trajectory.amplitude_m = 0.05;
  s.trajectory.rise_time_s = 12.0;
  s.trajectory.start_time_s = 1.0;
  s.simulation.duration_s = 20.0;
  const EnvelopeCheck c = check_reference(s);
  EXPECT_FALSE(c.limit_assumed);  // the rate-aware scenarios drive a +-10 V amplifier
  EXPECT_EQ(c.envelope.u_max_V, 10.0);
  EXPECT_NEAR(c.demand.peak_speed_extend_m_s, 2.1875 * 0.05 / 12.0, 1e-6);  // 35/16 A/r at mid-rise
  EXPECT_EQ(c.demand.peak_speed_retract_m_s, 0.0);
  EXPECT_EQ(c.speed_ratio_retract, 0.0);
  EXPECT_NEAR(c.ratio, 2.1875 * 0.05 / 12.0 / kVExtend, 1e-4);
  EXPECT_TRUE(envelope_warning(c).empty());
}

TEST(EnvelopeCheck, FollowsTheAmplifierLimit) {
  Scenario s = builtin_scenario("cobem2019");
  s.controller.smc.u_max_V = 5.0;
  const EnvelopeCheck c = check_reference(s);
  EXPECT_FALSE(c.limit_assumed);
  EXPECT_NEAR(c.envelope.v_max_retract_m_s, kVRetract * (5.0 - 1.1) / (10.0 - 1.1), 1e-12);
  EXPECT_EQ(envelope_warning(c).find("assumed"), std::string::npos);
}

TEST(EnvelopeCheck, AnExternalReferenceIsNotChecked) {
  Scenario s = builtin_scenario("cobem2019-tuned");
  s.trajectory.kind = TrajectoryKind::kExternal;
  const EnvelopeCheck c = check_reference(s);
  EXPECT_FALSE(c.known);
  EXPECT_TRUE(std::isnan(c.ratio));
  EXPECT_TRUE(envelope_warning(c).empty());
}

Metrics completed(double steady_share, double tv_per_s, double bound, double saturated) {
  Metrics m;
  m.steady_error_share = steady_share;
  m.rms_error_second_half_m = 0.4 * steady_share;
  m.tv_u_V_per_s = tv_per_s;
  m.chatter_bound_V_per_s = bound;
  m.saturated_share = saturated;
  m.ticks = 1000;
  m.saturations = static_cast<std::uint64_t>(1000 * saturated);
  return m;
}

TEST(RunStatus, NamesEachFlagAboveItsDocumentedBound) {
  EXPECT_EQ(run_status(completed(0.099, 27.9, 28.0, 0.049)), "completed");
  EXPECT_EQ(run_status(completed(0.11, 10.0, 28.0, 0.0)), "completed, inaccurate");
  EXPECT_EQ(run_status(completed(0.01, 101.0, 28.0, 0.0)), "completed, chatters");
  EXPECT_EQ(run_status(completed(0.01, 10.0, 28.0, 0.84)), "completed, saturates");
  EXPECT_EQ(run_status(completed(1.66, 500.0, 28.0, 0.84)), "completed, inaccurate, chatters, saturates");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(run_status(completed(nan, 10.0, nan, nan)), "completed");  // nothing known raises nothing
}

TEST(RunStatus, ADivergedOrInterruptedRunHasNoFlags) {
  Metrics m = completed(1.0, 1e6, 28.0, 1.0);
  m.diverged = true;
  m.diverged_time_s = 3.6612;
  EXPECT_EQ(run_status(m), "diverged at t = 3.66 s");
  EXPECT_TRUE(run_warnings(m).empty());
  m.diverged = false;
  m.interrupted = true;
  EXPECT_EQ(run_status(m), "interrupted");
}

TEST(RunStatus, WarningsCarryTheValueAndTheBound) {
  const std::vector<std::string> w = run_warnings(completed(0.25, 101.0, 28.0, 0.84));
  ASSERT_EQ(w.size(), 3U);
  EXPECT_NE(w[0].find("25 % of the reference's range, above 10 %"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("101 V/s, above 28 V/s"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("84 % of the ticks (840 of 1000), above 5 %"), std::string::npos) << w[2];
}

TEST(RunStatus, TheChatterBoundIsTheFloorPlusTenFeedForwards) {
  const EnvelopeCheck c = check_reference(builtin_scenario("cobem2019"));
  const double w = 2.0 * std::numbers::pi / 30.0;
  const double feed_forward = 10.0 / kVRetract * 0.2 * w * w * 2.0 / std::numbers::pi;  // (u_max / v) mean |x_d''|
  EXPECT_NEAR(chatter_bound_V_per_s(c), 20.0 + 10.0 * feed_forward, 0.05);  // the sampled mean
}

}  // namespace
}  // namespace ehagp
