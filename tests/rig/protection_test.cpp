// The hardware protection (ehagp/rig/protection.hpp) against values worked out
// by hand from its rules, and docs/rig.md's table of trip reasons against the
// library's list.

#include "ehagp/rig/protection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ehagp::rig {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ProtectionParams params(double u_max, double stroke, double soft, double slew) {
  return ProtectionParams{u_max, stroke, soft, slew};
}

TEST(Protection, DefaultsAreOnForEveryRigPath) {
  const ProtectionParams p;
  EXPECT_EQ(p.u_max_V, 10.0);
  EXPECT_EQ(p.stroke_m, 0.5);
  EXPECT_EQ(p.soft_zone_m, 0.05);
  EXPECT_EQ(p.slew_V_per_s, 2000.0);
  static_assert(noexcept(std::declval<Protection&>().check_measurement(0.0, 0.0)));
  static_assert(noexcept(std::declval<Protection&>().limit_command(0.0)));
}

TEST(Protection, ClampsToUMax) {
  Protection p(params(10, kInf, 0, kInf), 0.01);
  ASSERT_EQ(p.check_measurement(0.0, 0.0), TripReason::kNone);
  EXPECT_EQ(p.limit_command(12.0), 10.0);
  EXPECT_EQ(p.limited(), kLimitClamp);
  EXPECT_EQ(p.limit_command(-1e308), -10.0);
  EXPECT_EQ(p.limit_command(3.5), 3.5);
  EXPECT_EQ(p.limited(), 0U);
  EXPECT_EQ(p.clamped(), 2U);
  EXPECT_FALSE(p.tripped());
}

TEST(Protection, SlewLimitsEachStepFromZero) {
  // 100 V/s at 0.01 s: at most 1 V per command, from the valve's 0 V.
  Protection p(params(10, kInf, 0, 100), 0.01);
  EXPECT_DOUBLE_EQ(p.limit_command(5.0), 1.0);
  EXPECT_EQ(p.limited(), kLimitSlew);
  EXPECT_DOUBLE_EQ(p.limit_command(5.0), 2.0);
  EXPECT_DOUBLE_EQ(p.limit_command(2.5), 2.5);
  EXPECT_DOUBLE_EQ(p.limit_command(-9.0), 1.5);
  EXPECT_EQ(p.slewed(), 3U);
}

TEST(Protection, SoftStopRampsOnlyOutwardCommandsToZeroAtTheEdge) {
  // Window |y| <= 0.1 m, soft zone 0.02 m: at y = 0.09 (0.01 m of room) an
  // outward command keeps half of itself; at the edge none.
  Protection p(params(10, 0.1, 0.02, kInf), 0.01);
  ASSERT_EQ(p.check_measurement(0.00, 0.09), TripReason::kNone);
  EXPECT_NEAR(p.limit_command(4.0), 2.0, 1e-12);
  EXPECT_EQ(p.limited(), kLimitSoftStop);
  EXPECT_EQ(p.limit_command(-4.0), -4.0);  // inward: untouched
  ASSERT_EQ(p.check_measurement(0.01, -0.095), TripReason::kNone);
  EXPECT_NEAR(p.limit_command(-4.0), -1.0, 1e-12);
  ASSERT_EQ(p.check_measurement(0.02, 0.1), TripReason::kNone);  // on the edge: still inside
  EXPECT_EQ(p.limit_command(4.0), 0.0);
  ASSERT_EQ(p.check_measurement(0.03, 0.05), TripReason::kNone);
  EXPECT_EQ(p.limit_command(4.0), 4.0);
  EXPECT_EQ(p.soft_stopped(), 3U);
}

TEST(Protection, LeavingTheStrokeTripsAndLatchesZeroVoltsWhateverTheSlew) {
  Protection p(params(10, 0.1, 0, 100), 0.01);  // 1 V per period
  ASSERT_EQ(p.check_measurement(0.00, 0.0), TripReason::kNone);
  EXPECT_EQ(p.limit_command(1.0), 1.0);
  ASSERT_EQ(p.check_measurement(0.01, 0.05), TripReason::kNone);
  EXPECT_EQ(p.limit_command(2.0), 2.0);
  EXPECT_EQ(p.check_measurement(0.02, -0.1001), TripReason::kStroke);
  EXPECT_EQ(p.limit_command(2.0), 0.0);  // from 2 V to 0 V in one command: the slew limit does not apply
  EXPECT_EQ(p.limited(), kLimitTripped);
  EXPECT_EQ(p.exit_code(), 5);
  EXPECT_EQ(p.trip_time_s(), 0.02);
  EXPECT_EQ(p.trip_value(), -0.1001);
  // Latched: a good sample does not clear it.
  EXPECT_EQ(p.check_measurement(0.03, 0.0), TripReason::kStroke);
  EXPECT_EQ(p.limit_command(1.0), 0.0);
  EXPECT_NE(p.describe().find("stroke: |y| = 0.1001 m > stroke 0.1 m at t = 0.02 s"), std::string::npos)
      << p.describe();
}

TEST(Protection, ANonFiniteMeasurementTrips) {
  for (const double y : {kNan, kInf, -kInf}) {
    Protection p(ProtectionParams{}, 0.01);
    ASSERT_EQ(p.check_measurement(0.0, 0.0), TripReason::kNone);
    EXPECT_EQ(p.check_measurement(0.01, y), TripReason::kNonFiniteMeasurement);
    EXPECT_EQ(p.limit_command(3.0), 0.0);
    EXPECT_EQ(p.exit_code(), 6);
  }
  Protection p(ProtectionParams{}, 0.01);
  EXPECT_EQ(p.check_measurement(kNan, 0.0), TripReason::kNonFiniteMeasurement);
}

TEST(Protection, ASampleTimeThatDoesNotAdvanceIsStale) {
  Protection p(ProtectionParams{}, 0.01);
  ASSERT_EQ(p.check_measurement(1.00, 0.0), TripReason::kNone);
  ASSERT_EQ(p.check_measurement(1.01, 0.0), TripReason::kNone);
  EXPECT_EQ(p.check_measurement(1.01, 0.0), TripReason::kStaleMeasurement);
  EXPECT_EQ(p.exit_code(), 7);
  Protection q(ProtectionParams{}, 0.01);
  ASSERT_EQ(q.check_measurement(1.00, 0.0), TripReason::kNone);
  EXPECT_EQ(q.check_measurement(0.99, 0.0), TripReason::kStaleMeasurement);  // backwards
}

TEST(Protection, ANonFiniteCommandTripsAndSendsZero) {
  Protection p(ProtectionParams{}, 0.01);
  ASSERT_EQ(p.check_measurement(0.5, 0.0), TripReason::kNone);
  EXPECT_EQ(p.limit_command(1.0), 1.0);
  EXPECT_EQ(p.limit_command(kNan), 0.0);
  EXPECT_EQ(p.reason(), TripReason::kNonFiniteCommand);
  EXPECT_EQ(p.exit_code(), 8);
  EXPECT_NE(p.describe().find("non-finite-command: u = nan at t = 0.5 s"), std::string::npos) << p.describe();
}

TEST(Protection, AnOutsideTripKeepsTheFirstReason) {
  Protection p(ProtectionParams{}, 0.01);
  p.trip(TripReason::kPeerLost, 2.0, 0.0);
  p.trip(TripReason::kStroke, 3.0, 1.0);
  EXPECT_EQ(p.reason(), TripReason::kPeerLost);
  EXPECT_EQ(p.exit_code(), 4);
  EXPECT_EQ(p.limit_command(5.0), 0.0);
}

TEST(Protection, BadParametersNameTheFieldAndWhatIsAllowed) {
  const auto message = [](const ProtectionParams& p) {
    try {
      Protection(p, 0.01);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(params(0, 1, 0, 1)).find("u_max_V = 0: allowed is a finite voltage > 0 V"), std::string::npos);
  EXPECT_NE(message(params(kInf, 1, 0, 1)).find("u_max_V"), std::string::npos);
  EXPECT_NE(message(params(kNan, 1, 0, 1)).find("u_max_V"), std::string::npos);
  EXPECT_NE(message(params(10, -1, 0, 1)).find("stroke_m = -1: allowed is > 0 m"), std::string::npos);
  EXPECT_NE(message(params(10, 1, 1, 1)).find("soft_zone_m = 1: allowed is in [0, stroke_m) m"), std::string::npos);
  EXPECT_NE(message(params(10, 1, 0, 0)).find("slew_V_per_s = 0"), std::string::npos);
  EXPECT_EQ(message(params(10, kInf, 0, kInf)), "accepted");
}

// docs/rig.md lists every reason with its exit code, as "| 5 | `stroke` | ...".
TEST(Protection, DocsListEveryTripReasonWithItsExitCode) {
  std::ifstream f(std::string(EHAGP_SOURCE_DIR) + "/docs/rig.md");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  std::set<int> codes;
  for (const TripReasonInfo& r : kTripReasons) {
    if (r.reason == TripReason::kNone) continue;
    EXPECT_TRUE(codes.insert(r.exit_code).second) << "two reasons share exit code " << r.exit_code;
    const std::string row = "| " + std::to_string(r.exit_code) + " | `" + r.name + "` |";
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/rig.md has no row " << row;
  }
}

}  // namespace
}  // namespace ehagp::rig
