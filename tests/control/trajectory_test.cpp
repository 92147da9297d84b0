// Reference trajectories: analytic derivatives against central finite
// differences for all three kinds, the paper's values, and the
// point-to-point move's rest-to-rest endpoints.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/control/trajectory.hpp"

namespace ehagp {
namespace {

TrajectoryParams cosine_params() {
  TrajectoryParams p;  // the defaults are the paper's: 0.2 [1 - cos(pi t / 15)]
  return p;
}

TrajectoryParams sine_params() {
  TrajectoryParams p;
  p.kind = TrajectoryKind::kSine;
  p.amplitude_m = 0.15;
  p.period_s = 4.0;
  p.offset_m = 0.05;
  return p;
}

TrajectoryParams p2p_params() {
  TrajectoryParams p;
  p.kind = TrajectoryKind::kPointToPoint;
  p.start_m = -0.1;
  p.end_m = 0.3;
  p.start_time_s = 1.0;
  p.move_time_s = 2.0;
  return p;
}

// Each derivative against the central difference of the one below it.
void expect_derivatives_match(const TrajectoryParams& params, const std::vector<double>& times) {
  const Trajectory tr(params);
  const double h = 1e-5;
  for (const double t : times) {
    const ReferenceSample r = tr(t);
    const ReferenceSample a = tr(t + h);
    const ReferenceSample b = tr(t - h);
    const double fd_v = (a.position - b.position) / (2 * h);
    const double fd_a = (a.velocity - b.velocity) / (2 * h);
    const double fd_j = (a.acceleration - b.acceleration) / (2 * h);
    // Truncation h^2 f'''/6 plus rounding eps |f| / h; the scales below bound both.
    const auto tol = [&](double scale) { return 1e-6 * (1.0 + scale); };
    EXPECT_NEAR(r.velocity, fd_v, tol(std::abs(r.velocity))) << mode_name(params.kind) << " t = " << t;
    EXPECT_NEAR(r.acceleration, fd_a, tol(std::abs(r.acceleration))) << mode_name(params.kind) << " t = " << t;
    EXPECT_NEAR(r.jerk, fd_j, tol(std::abs(r.jerk))) << mode_name(params.kind) << " t = " << t;
  }
}

TEST(Trajectory, CosineDerivativesMatchFiniteDifferences) {
  expect_derivatives_match(cosine_params(), {0.3, 1.0, 7.5, 11.1, 15.0, 22.2, 29.9, 44.4, 89.0});
}

TEST(Trajectory, SineDerivativesMatchFiniteDifferences) {
  expect_derivatives_match(sine_params(), {0.0, 0.1, 0.77, 1.0, 2.5, 3.9, 10.3});
}

TEST(Trajectory, PointToPointDerivativesMatchFiniteDifferences) {
  // Before, inside (both halves) and after the move.
  expect_derivatives_match(p2p_params(), {0.5, 1.05, 1.3, 1.5, 2.0, 2.01, 2.6, 2.95, 3.5, 10.0});
}

TEST(Trajectory, PaperCosineValues) {
  const Trajectory tr(cosine_params());
  // The paper's x_d = 0.2 [1 - cos(pi t / 15)], written out independently.
  for (const double t : {0.0, 1.0, 3.3, 7.5, 15.0, 20.0, 30.0, 45.0, 90.0}) {
    const double w = std::numbers::pi / 15.0;
    const ReferenceSample r = tr(t);
    EXPECT_NEAR(r.position, 0.2 * (1.0 - std::cos(w * t)), 1e-15) << t;
    EXPECT_NEAR(r.velocity, 0.2 * w * std::sin(w * t), 1e-15) << t;
    EXPECT_NEAR(r.acceleration, 0.2 * w * w * std::cos(w * t), 1e-15) << t;
    EXPECT_NEAR(r.jerk, -0.2 * w * w * w * std::sin(w * t), 1e-15) << t;
  }
  // x_d(7.5 s) = 0.2 m: cos(pi/2) in floating point is 6.1e-17, not 0, so the
  // value is 0.2 to within an ulp (0.2 * (1 - 6.1e-17) rounds next to 0.2).
  EXPECT_DOUBLE_EQ(tr(7.5).position, 0.2);
  EXPECT_NEAR(tr(7.5).position, 0.2, 1e-16);
  EXPECT_EQ(tr(0.0).position, 0.0);
  EXPECT_EQ(tr(15.0).position, 0.4);  // 0.2 (1 - (-1)), exact
  EXPECT_NEAR(tr(30.0).position, 0.0, 1e-16);
}

TEST(Trajectory, PointToPointRestsAtBothEnds) {
  const TrajectoryParams p = p2p_params();
  const Trajectory tr(p);
  const double t_end = p.start_time_s + p.move_time_s;
  for (const double t : {0.0, 0.99, p.start_time_s}) {
    const ReferenceSample r = tr(t);
    EXPECT_EQ(r.position, p.start_m) << t;
    EXPECT_EQ(r.velocity, 0.0) << t;
    EXPECT_EQ(r.acceleration, 0.0) << t;
    EXPECT_EQ(r.jerk, 0.0) << t;
  }
  for (const double t : {t_end, t_end + 0.01, 100.0}) {
    const ReferenceSample r = tr(t);
    EXPECT_NEAR(r.position, p.end_m, 1e-15) << t;
    EXPECT_NEAR(r.velocity, 0.0, 1e-14) << t;
    EXPECT_NEAR(r.acceleration, 0.0, 1e-13) << t;
    EXPECT_NEAR(r.jerk, 0.0, 1e-12) << t;
  }
  // Just inside the move the jerk leaves 0 continuously (it grows like 840 q span / T^3).
  // p'''(q) = 840 q + O(q^2) at q = 0 and 840 (1 - q) + O((1 - q)^2) at q = 1.
  const double span = p.end_m - p.start_m;
  const double q = 1e-6 / p.move_time_s;
  const double leading = 840.0 * q * span / std::pow(p.move_time_s, 3);
  EXPECT_NEAR(tr(p.start_time_s + 1e-6).jerk, leading, 1e-3 * leading);
  EXPECT_NEAR(tr(t_end - 1e-6).jerk, leading, 1e-3 * leading);
}

TEST(Trajectory, PointToPointMidpointBySymmetry) {
  // p(q) = 35q^4 - 84q^5 + 70q^6 - 20q^7: p(1/2) = 1/2, p'(1/2) = 35/16, p''(1/2) = 0.
  const TrajectoryParams p = p2p_params();
  const Trajectory tr(p);
  const double mid = p.start_time_s + 0.5 * p.move_time_s;
  const double span = p.end_m - p.start_m;
  const ReferenceSample r = tr(mid);
  EXPECT_NEAR(r.position, 0.5 * (p.start_m + p.end_m), 1e-15);
  EXPECT_NEAR(r.velocity, span * 35.0 / 16.0 / p.move_time_s, 1e-14);
  EXPECT_NEAR(r.acceleration, 0.0, 1e-13);
  // The move is monotonic: velocity has the sign of the span throughout.
  for (int k = 1; k < 200; ++k) {
    const double t = p.start_time_s + p.move_time_s * k / 200.0;
    EXPECT_GT(tr(t).velocity, 0.0) << t;
  }
}

TEST(Trajectory, MaxAbsPosition) {
  EXPECT_NEAR(cosine_params().max_abs_position_m(), 0.4, 1e-15);
  EXPECT_NEAR(sine_params().max_abs_position_m(), 0.2, 1e-15);
  EXPECT_NEAR(p2p_params().max_abs_position_m(), 0.3, 1e-15);
  TrajectoryParams neg = cosine_params();
  neg.amplitude_m = -0.3;
  neg.offset_m = 0.1;  // range [0.1 - 0.6, 0.1] = [-0.5, 0.1]
  EXPECT_NEAR(neg.max_abs_position_m(), 0.5, 1e-15);
}

TEST(Trajectory, RejectsBadParameters) {
  const auto message = [](TrajectoryParams p) -> std::string {
    try {
      Trajectory t(p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  TrajectoryParams p;
  p.period_s = 0.0;
  EXPECT_NE(message(p).find("trajectory.period_s"), std::string::npos) << message(p);
  p = p2p_params();
  p.move_time_s = -1.0;
  EXPECT_NE(message(p).find("trajectory.move_time_s"), std::string::npos) << message(p);
  p = p2p_params();
  p.start_time_s = -0.5;
  EXPECT_NE(message(p).find("trajectory.start_time_s"), std::string::npos) << message(p);
  p = {};
  p.amplitude_m = std::nan("");
  EXPECT_NE(message(p).find("trajectory.amplitude_m"), std::string::npos) << message(p);
}

}  // namespace
}  // namespace ehagp
