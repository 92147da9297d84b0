// Position sensor: seeded noise is reproducible, seeds differ, quantization.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "ehagp/sim/sensor.hpp"

namespace ehagp {
namespace {

std::vector<double> samples(const SensorParams& p, int n, double x = 0.1) {
  PositionSensor s(p);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(s.measure(x));
  return out;
}

TEST(PositionSensor, NoiselessIsExact) {
  PositionSensor s(SensorParams{});
  for (const double x : {0.0, 0.1234567890123, -0.3, 1e-12}) EXPECT_EQ(s.measure(x), x);
}

TEST(PositionSensor, SameSeedSameNoise) {
  SensorParams p;
  p.noise_std_m = 1e-3;
  p.seed = 42;
  EXPECT_EQ(samples(p, 1000), samples(p, 1000));
}

TEST(PositionSensor, DifferentSeedsDiffer) {
  SensorParams a;
  a.noise_std_m = 1e-3;
  a.seed = 42;
  SensorParams b = a;
  b.seed = 43;
  const auto sa = samples(a, 1000);
  const auto sb = samples(b, 1000);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += sa[i] == sb[i] ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

TEST(PositionSensor, NoiseHasTheRequestedStd) {
  SensorParams p;
  p.noise_std_m = 2e-3;
  p.seed = 7;
  const auto s = samples(p, 20000, 0.5);
  double mean = 0.0, var = 0.0;
  for (const double v : s) mean += v - 0.5;
  mean /= static_cast<double>(s.size());
  for (const double v : s) var += (v - 0.5 - mean) * (v - 0.5 - mean);
  const double std = std::sqrt(var / static_cast<double>(s.size() - 1));
  // 20000 samples: the std of the sample std is about 1/sqrt(40000) = 0.5%.
  EXPECT_NEAR(std, 2e-3, 2e-3 * 0.03);
  EXPECT_NEAR(mean, 0.0, 5.0 * 2e-3 / std::sqrt(20000.0));
}

// The same noise with every standard library: the first draws of seed 7 equal
// an independent SplitMix64 + Box-Muller written in Python (common/random.hpp's
// algorithm; math.log/cos may differ from libm in the last bit, hence 1e-14).
TEST(PositionSensor, NoiseIsThePortableStream) {
  SensorParams p;
  p.noise_std_m = 1.0;
  p.seed = 7;
  const std::vector<double> reference{1.3649922974572282, -0.3965239752538177, 0.004498526159831532,
                                      -0.5806130552620294};
  const auto s = samples(p, 4, 0.0);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    EXPECT_NEAR(s[i], reference[i], 1e-14 * std::max(1.0, std::abs(reference[i]))) << i;
  }
}

TEST(PositionSensor, Quantization) {
  SensorParams p;
  p.quantization_m = 1e-3;
  PositionSensor s(p);
  EXPECT_NEAR(s.measure(0.0126), 0.013, 1e-15);
  EXPECT_NEAR(s.measure(0.0124), 0.012, 1e-15);
  EXPECT_NEAR(s.measure(-0.0126), -0.013, 1e-15);
  EXPECT_EQ(s.measure(0.0), 0.0);
}

TEST(PositionSensor, NoisyAndQuantizedStaysOnTheGrid) {
  SensorParams p;
  p.noise_std_m = 5e-4;
  p.quantization_m = 1e-4;
  p.seed = 3;
  for (const double v : samples(p, 200, 0.2)) {
    const double k = v / 1e-4;
    EXPECT_NEAR(k, std::round(k), 1e-6) << v;
  }
}

TEST(PositionSensor, RejectsNegativeParameters) {
  SensorParams p;
  p.noise_std_m = -1e-3;
  EXPECT_THROW(PositionSensor{p}, std::invalid_argument);
  p = {};
  p.quantization_m = -1.0;
  EXPECT_THROW(PositionSensor{p}, std::invalid_argument);
  p = {};
  p.delay_ticks = -1;
  EXPECT_THROW(PositionSensor{p}, std::invalid_argument);
  p.delay_ticks = 1001;
  EXPECT_THROW(PositionSensor{p}, std::invalid_argument);
  p = {};
  p.nonlinearity_stroke_m = 0.0;
  EXPECT_THROW(PositionSensor{p}, std::invalid_argument);
}

TEST(PositionSensor, RealismIsOffByDefault) {
  const SensorParams p;
  EXPECT_EQ(p.delay_ticks, 0);
  EXPECT_EQ(p.nonlinearity_amplitude_m, 0.0);
  EXPECT_EQ(p.noise_std_m, 0.0);
  EXPECT_EQ(p.quantization_m, 0.0);
}

TEST(PositionSensor, DelayReportsThePositionOfDTicksAgo) {
  SensorParams p;
  p.delay_ticks = 3;
  PositionSensor s(p);
  // Before three ticks have passed the sensor holds the first position.
  EXPECT_EQ(s.measure(1.0), 1.0);
  EXPECT_EQ(s.measure(2.0), 1.0);
  EXPECT_EQ(s.measure(3.0), 1.0);
  EXPECT_EQ(s.measure(4.0), 1.0);
  EXPECT_EQ(s.measure(5.0), 2.0);
  EXPECT_EQ(s.measure(6.0), 3.0);
  for (int k = 7; k < 50; ++k) EXPECT_EQ(s.measure(k), k - 3.0);
}

TEST(PositionSensor, DelayCountsTicksWhenSampledSeveralTimesPerTick) {
  SensorParams p;
  p.delay_ticks = 2;
  PositionSensor s(p, 5);  // 5 samples per tick: 10 samples of delay
  for (int k = 0; k < 10; ++k) s.measure(100.0 + k);
  for (int k = 10; k < 40; ++k) EXPECT_EQ(s.measure(100.0 + k), 100.0 + k - 10);
}

TEST(PositionSensor, StrokeErrorHasTheConfiguredAmplitude) {
  SensorParams p;
  p.nonlinearity_amplitude_m = 40e-6;
  p.nonlinearity_stroke_m = 0.2;
  PositionSensor s(p);
  // A sin(2 pi x / L): +A a quarter stroke up, -A a quarter stroke down, 0 at the ends and the middle.
  EXPECT_NEAR(s.measure(0.05) - 0.05, 40e-6, 1e-15);
  EXPECT_NEAR(s.measure(-0.05) + 0.05, -40e-6, 1e-15);
  EXPECT_NEAR(s.measure(0.1) - 0.1, 0.0, 1e-15);
  double worst = 0.0;
  for (int i = -1000; i <= 1000; ++i) {
    const double x = 1e-4 * i;
    worst = std::max(worst, std::abs(s.measure(x) - x));
  }
  EXPECT_NEAR(worst, 40e-6, 1e-9);
}

}  // namespace
}  // namespace ehagp
