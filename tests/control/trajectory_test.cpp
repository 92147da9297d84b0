// Reference trajectories: analytic derivatives against central finite
// differences for all three kinds, the paper's values, and the
// point-to-point move's rest-to-rest endpoints.

#include <gtest/gtest.h>

#include <algorithm>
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


// Issue 17: step, square, chirp, multisine.

TrajectoryParams step_params() {
  TrajectoryParams p;
  p.kind = TrajectoryKind::kStep;
  p.amplitude_m = -0.12;
  p.offset_m = 0.03;
  p.start_time_s = 0.5;
  p.rise_time_s = 0.8;
  return p;
}

TrajectoryParams square_params() {
  TrajectoryParams p;
  p.kind = TrajectoryKind::kSquare;
  p.amplitude_m = 0.1;
  p.offset_m = 0.02;
  p.period_s = 4.0;
  p.start_time_s = 1.0;
  p.rise_time_s = 0.5;
  return p;
}

TrajectoryParams chirp_params() {
  TrajectoryParams p;
  p.kind = TrajectoryKind::kChirp;
  p.amplitude_m = 0.05;
  p.offset_m = 0.01;
  p.chirp_start_hz = 0.1;
  p.chirp_end_hz = 2.0;
  p.chirp_time_s = 5.0;
  return p;
}

TrajectoryParams multisine_params() {
  TrajectoryParams p;
  p.kind = TrajectoryKind::kMultisine;
  p.offset_m = 0.05;
  p.amplitudes_m = {0.03, -0.01, 0.005};
  p.frequencies_hz = {0.2, 1.3, 3.0};
  p.phases_rad = {0.0, 1.0, -2.5};
  return p;
}

// max |x_d'|, |x_d''|, |x_d'''| over a fine grid of [t0, t1].
ReferenceSample max_abs_derivatives(const Trajectory& tr, double t0, double t1) {
  ReferenceSample m;
  for (int k = 0; k <= 20000; ++k) {
    const ReferenceSample r = tr(t0 + (t1 - t0) * k / 20000.0);
    m.velocity = std::max(m.velocity, std::abs(r.velocity));
    m.acceleration = std::max(m.acceleration, std::abs(r.acceleration));
    m.jerk = std::max(m.jerk, std::abs(r.jerk));
  }
  return m;
}

TEST(Trajectory, NewKindsDerivativesMatchFiniteDifferences) {
  // Before, inside and after the step's rise.
  expect_derivatives_match(step_params(), {0.2, 0.55, 0.9, 1.2, 1.29, 1.31, 5.0});
  // Rises and falls of three periods, both flat parts, just around the switch at T/2.
  expect_derivatives_match(square_params(), {0.5, 1.1, 1.4, 2.0, 2.9, 2.99, 3.01, 3.1, 3.45, 4.7, 5.2, 7.3, 9.2, 11.4});
  // During the sweep and after it (at the held end frequency).
  expect_derivatives_match(chirp_params(), {0.01, 0.7, 2.2, 3.9, 4.9, 5.2, 7.7, 12.1});
  expect_derivatives_match(multisine_params(), {0.0, 0.13, 0.9, 2.6, 4.44, 10.0});
}

TEST(Trajectory, StepIsTheSmoothedStepWithItsBounds) {
  const TrajectoryParams p = step_params();
  const Trajectory tr(p);
  const double a = p.amplitude_m, r = p.rise_time_s;
  EXPECT_EQ(tr(0.0).position, p.offset_m);
  EXPECT_EQ(tr(0.0).jerk, 0.0);
  EXPECT_NEAR(tr(p.start_time_s + r).position, p.offset_m + a, 1e-15);
  EXPECT_NEAR(tr(30.0).position, p.offset_m + a, 1e-15);
  EXPECT_NEAR(tr(30.0).velocity, 0.0, 1e-15);
  // By symmetry of p(q) = 35q^4 - 84q^5 + 70q^6 - 20q^7 about q = 1/2: half way, at the largest speed
  // p'(1/2) = 140 q^3 (1 - q)^3 = 35/16.
  EXPECT_NEAR(tr(p.start_time_s + r / 2).position, p.offset_m + a / 2, 1e-15);
  EXPECT_NEAR(tr(p.start_time_s + r / 2).velocity, a * 35.0 / 16.0 / r, 1e-14);
  // The bounds of p', p'', p''' on [0, 1] (2.1875 at 1/2; 7.5132 at (5 -+ sqrt 5)/10; 52.5 at 1/2), reached.
  const ReferenceSample m = max_abs_derivatives(tr, 0.0, 3.0);
  const double bounds[] = {35.0 / 16.0 * std::abs(a) / r, 7.5132 * std::abs(a) / (r * r), 52.5 * std::abs(a) / (r * r * r)};
  const double got[] = {m.velocity, m.acceleration, m.jerk};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(got[i], bounds[i] * (1.0 + 1e-9)) << "derivative " << i + 1;
    EXPECT_GE(got[i], bounds[i] * 0.999) << "derivative " << i + 1;
  }
}

TEST(Trajectory, SquareIsPeriodicUpThenDown) {
  const TrajectoryParams p = square_params();
  const Trajectory tr(p);
  const double t0 = p.start_time_s, T = p.period_s;
  EXPECT_EQ(tr(0.5).position, p.offset_m);
  for (int k = 0; k < 4; ++k) {
    const double base = t0 + k * T;
    EXPECT_NEAR(tr(base + T / 4).position, p.offset_m + p.amplitude_m, 1e-15) << k;  // up, flat
    EXPECT_NEAR(tr(base + 3 * T / 4).position, p.offset_m, 1e-15) << k;             // down, flat
    EXPECT_NEAR(tr(base + T / 2 + p.rise_time_s / 2).position, p.offset_m + p.amplitude_m / 2, 1e-15) << k;
    EXPECT_NEAR(tr(base + T / 2 + p.rise_time_s / 2).velocity, -p.amplitude_m * 35.0 / 16.0 / p.rise_time_s, 1e-13);
    for (const double dt : {0.1, 0.33, 1.7, 2.2}) {
      const ReferenceSample a = tr(base + dt), b = tr(base + T + dt);
      EXPECT_NEAR(a.position, b.position, 1e-14) << k << " " << dt;
      EXPECT_NEAR(a.jerk, b.jerk, 1e-9) << k << " " << dt;
    }
  }
  const double r = p.rise_time_s, a = p.amplitude_m;
  EXPECT_LE(max_abs_derivatives(tr, 0.0, 13.0).jerk, 52.5 * a / (r * r * r) * (1.0 + 1e-9));
}

TEST(Trajectory, ChirpIsTheCosineWithASweptFrequency) {
  const TrajectoryParams p = chirp_params();
  const Trajectory tr(p);
  const double two_pi = 2.0 * std::numbers::pi, T = p.chirp_time_s;
  const double f0 = p.chirp_start_hz, f1 = p.chirp_end_hz;
  // phase(t) = 2 pi (f0 t + (f1 - f0) t^2 / (2 T)) during the sweep, then advancing at 2 pi f1.
  const auto phase = [&](double t) {
    const double ts = std::min(t, T);
    return two_pi * (f0 * ts + (f1 - f0) * ts * ts / (2.0 * T) + f1 * (t - ts));
  };
  for (const double t : {0.0, 0.4, 1.0, 2.5, 4.99, 5.0, 6.1, 9.3}) {
    EXPECT_NEAR(tr(t).position, p.offset_m + p.amplitude_m * (1.0 - std::cos(phase(t))), 1e-14) << t;
  }
  EXPECT_NEAR(tr(0.0).velocity, 0.0, 1e-17);  // at rest at t = 0, as the paper's cosine
  // |x'''| <= A (w^3 + 3 w |w'|) with w <= 2 pi f1 and w' = 2 pi (f1 - f0) / T.
  const double w1 = two_pi * f1, w_dot = two_pi * (f1 - f0) / T;
  const double bound = p.amplitude_m * (w1 * w1 * w1 + 3.0 * w1 * w_dot);
  EXPECT_LE(max_abs_derivatives(tr, 0.0, 10.0).jerk, bound);
  EXPECT_NEAR(p.max_abs_position_m(), 0.11, 1e-15);
  EXPECT_NEAR(p.range_m(), 0.1, 1e-15);
}

TEST(Trajectory, MultisineIsTheSumOfItsSines) {
  const TrajectoryParams p = multisine_params();
  const Trajectory tr(p);
  double jerk_bound = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double w = 2.0 * std::numbers::pi * p.frequencies_hz[i];
    jerk_bound += std::abs(p.amplitudes_m[i]) * w * w * w;
  }
  for (const double t : {0.0, 0.3, 1.7, 8.8}) {
    double x = p.offset_m;
    for (std::size_t i = 0; i < 3; ++i) {
      x += p.amplitudes_m[i] * std::sin(2.0 * std::numbers::pi * p.frequencies_hz[i] * t + p.phases_rad[i]);
    }
    EXPECT_NEAR(tr(t).position, x, 1e-15) << t;
  }
  EXPECT_LE(max_abs_derivatives(tr, 0.0, 20.0).jerk, jerk_bound);
  EXPECT_NEAR(p.max_abs_position_m(), 0.05 + 0.045, 1e-15);
  EXPECT_NEAR(p.range_m(), 0.09, 1e-15);
}

TEST(Trajectory, RejectsBadParametersOfTheNewKinds) {
  const auto message = [](const TrajectoryParams& p) -> std::string {
    try {
      Trajectory t(p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  TrajectoryParams p = square_params();
  p.rise_time_s = 2.5;  // > T / 2
  EXPECT_NE(message(p).find("trajectory.rise_time_s = 2.5 s is not allowed for a square wave"), std::string::npos)
      << message(p);
  p.kind = TrajectoryKind::kStep;  // a long rise is fine for a single step
  EXPECT_EQ(message(p), "(no error)");
  p.rise_time_s = 0.0;
  EXPECT_NE(message(p).find("trajectory.rise_time_s"), std::string::npos) << message(p);
  p = multisine_params();
  p.phases_rad.pop_back();
  EXPECT_NE(message(p).find("3, 3, 2 entries"), std::string::npos) << message(p);
  p = multisine_params();
  p.frequencies_hz[1] = -1.0;
  EXPECT_NE(message(p).find("trajectory.frequencies_hz[1]"), std::string::npos) << message(p);
  p = chirp_params();
  p.chirp_time_s = 0.0;
  EXPECT_NE(message(p).find("trajectory.chirp_time_s"), std::string::npos) << message(p);
  p = {};
  p.kind = TrajectoryKind::kCsv;
  EXPECT_NE(message(p).find("trajectory.file is empty"), std::string::npos) << message(p);
  p.file = "/nowhere/ref.csv";  // named but not read into samples
  EXPECT_NE(message(p).find("has not been read"), std::string::npos) << message(p);
}

}  // namespace
}  // namespace ehagp
