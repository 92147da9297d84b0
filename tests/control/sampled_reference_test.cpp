// trajectory.kind = "csv" without the file: the interpolant of samples of a
// known function against that function's own derivatives, its C3 continuity
// across the samples (central differences), the smoothing of noisy samples,
// and the errors for bad samples.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/control/sampled_reference.hpp"

namespace ehagp {
namespace {

constexpr double kA = 0.1;
constexpr double kW = 2.0 * std::numbers::pi * 0.5;  // 0.5 Hz

// x = A sin(w t) sampled at rate_hz over [0, duration_s], with or without its derivatives.
ReferenceColumns sine_samples(double rate_hz, double duration_s, bool derivatives) {
  ReferenceColumns c;
  const auto n = static_cast<std::size_t>(duration_s * rate_hz) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    c.t.push_back(t);
    c.position.push_back(kA * std::sin(kW * t));
    if (derivatives) {
      c.velocity.push_back(kA * kW * std::cos(kW * t));
      c.acceleration.push_back(-kA * kW * kW * std::sin(kW * t));
      c.jerk.push_back(-kA * kW * kW * kW * std::cos(kW * t));
    }
  }
  return c;
}

// |interpolant - A sin| for x and its three derivatives, at points between the samples.
void expect_near_sine(const SampledReference& ref, double t0, double t1, const double (&tol)[4]) {
  for (double t = t0; t <= t1; t += 0.0123) {
    const ReferenceSample r = ref(t);
    const double s = std::sin(kW * t), c = std::cos(kW * t);
    EXPECT_NEAR(r.position, kA * s, tol[0]) << t;
    EXPECT_NEAR(r.velocity, kA * kW * c, tol[1]) << t;
    EXPECT_NEAR(r.acceleration, -kA * kW * kW * s, tol[2]) << t;
    EXPECT_NEAR(r.jerk, -kA * kW * kW * kW * c, tol[3]) << t;
  }
}

// Each derivative against the central difference of the one above it, also across samples.
void expect_consistent(const SampledReference& ref, double t0, double t1, double h) {
  for (double t = t0; t <= t1; t += 0.0071) {
    const ReferenceSample r = ref(t), a = ref(t + h), b = ref(t - h);
    const auto tol = [](double v) { return 1e-5 * (1.0 + std::abs(v)); };
    EXPECT_NEAR(r.velocity, (a.position - b.position) / (2 * h), tol(r.velocity)) << t;
    EXPECT_NEAR(r.acceleration, (a.velocity - b.velocity) / (2 * h), tol(r.acceleration)) << t;
    EXPECT_NEAR(r.jerk, (a.acceleration - b.acceleration) / (2 * h), tol(r.jerk)) << t;
  }
}

TEST(SampledReference, GivenDerivativesAreInterpolatedToTheFunction) {
  const SampledReference ref(sine_samples(100.0, 4.0, true), 0.05, "sine.csv");
  EXPECT_TRUE(ref.derivatives_given());
  // Septic Hermite over h = 10 ms: error ~ h^8 |x^(8)| / 8!, far below these.
  expect_near_sine(ref, 0.001, 4.0, {1e-12, 1e-10, 1e-8, 1e-6});
  expect_consistent(ref, 0.01, 3.99, 1e-5);
}

TEST(SampledReference, EstimatedDerivativesMatchTheFunction) {
  const SampledReference ref(sine_samples(1000.0, 4.0, false), 0.05, "sine.csv");
  EXPECT_FALSE(ref.derivatives_given());
  // The local cubic over 50 ms is biased by |x^(5)| (25 ms)^2 / 18 = 1e-3 m/s^3 in x''' inside, but the
  // fits at neighbouring knots, 25 ms apart, are not exactly the derivatives of one another, and the
  // septic between them turns that into a few percent of the jerk (measured: at most 3.4 %). At the ends
  // the window is one-sided (bias ~ |x^(4)| 50 ms), so they get a wider tolerance.
  const double jerk_amplitude = kA * kW * kW * kW;  // 3.1 m/s^3
  expect_near_sine(ref, 0.05, 3.95, {1e-7, 1e-5, 1e-3, 0.05 * jerk_amplitude});
  expect_near_sine(ref, 0.001, 4.0, {1e-5, 1e-3, 2e-2, 0.1 * jerk_amplitude});
  expect_consistent(ref, 0.001, 3.999, 1e-5);
}

TEST(SampledReference, SmoothsNoiseSoTheJerkStaysBounded) {
  ReferenceColumns c = sine_samples(1000.0, 4.0, false);
  std::mt19937_64 rng(7);
  for (double& x : c.position) x += 1e-6 * (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5);  // +-0.5 um
  const SampledReference ref(c, 0.1, "noisy.csv");
  // The raw third difference of +-0.5 um at 1 kHz reaches ~ 4 um / (1 ms)^3 = 4000 m/s^3; the
  // cubic over 100 ms keeps the jerk within 10 % of the sine's 3.1 m/s^3 (measured: 7 %).
  for (double t = 0.2; t <= 3.8; t += 0.0037) {
    EXPECT_NEAR(ref(t).jerk, -kA * kW * kW * kW * std::cos(kW * t), 0.1 * kA * kW * kW * kW) << t;
  }
  expect_consistent(ref, 0.001, 3.999, 1e-6);  // its higher derivatives are larger: a shorter difference
}

TEST(SampledReference, HoldsTheEndsAtRest) {
  const SampledReference ref(sine_samples(100.0, 1.0, true), 0.05, "sine.csv");
  const ReferenceSample before = ref(-1.0), after = ref(5.0);
  EXPECT_EQ(before.position, 0.0);
  EXPECT_EQ(before.velocity, 0.0);
  EXPECT_NEAR(after.position, kA * std::sin(kW * 1.0), 1e-15);
  EXPECT_EQ(after.jerk, 0.0);
  EXPECT_NEAR(ref.max_position_m(), kA, 1e-6);  // sin reaches 1 at t = 0.5 s
  EXPECT_NEAR(ref.min_position_m(), 0.0, 1e-15);
}

TEST(SampledReference, RejectsBadSamples) {
  const auto message = [](const ReferenceColumns& c, double smoothing) -> std::string {
    try {
      SampledReference ref(c, smoothing, "f.csv");
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  ReferenceColumns c = sine_samples(100.0, 0.02, false);  // 3 samples
  EXPECT_NE(message(c, 0.05).find("3 sample(s): a reference needs at least 4"), std::string::npos) << message(c, 0.05);
  c = sine_samples(100.0, 1.0, false);
  c.t[5] = c.t[4];
  EXPECT_NE(message(c, 0.05).find("sample 5 (t = 0.04 s) is not after"), std::string::npos) << message(c, 0.05);
  c = sine_samples(100.0, 1.0, false);
  c.position[3] = std::nan("");
  EXPECT_NE(message(c, 0.05).find("sample 3"), std::string::npos) << message(c, 0.05);
  c = sine_samples(100.0, 1.0, false);
  EXPECT_NE(message(c, 0.02).find("trajectory.smoothing_s = 0.02 s holds only 3 sample(s)"), std::string::npos)
      << message(c, 0.02);
  EXPECT_NE(message(c, 0.0).find("trajectory.smoothing_s"), std::string::npos) << message(c, 0.0);
  c.jerk = c.position;  // only some derivatives
  EXPECT_NE(message(c, 0.05).find("only some derivatives"), std::string::npos) << message(c, 0.05);
}

}  // namespace
}  // namespace ehagp
