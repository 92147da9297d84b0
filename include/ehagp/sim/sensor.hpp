#pragma once
// Position sensor: only x is measured (paper, section 5), optionally with a
// transport delay, a smooth stroke-dependent error (magnetostrictive
// transducers specify about +-40 um over the stroke), seeded Gaussian noise
// (common/random.hpp: the same noise with every standard library) and
// quantization, applied in that order:
//   y_k = Q( x_{k-d} + A sin(2 pi x_{k-d} / L) + noise_k ).
// Every option is off by default: y_k = x_k.

#include <cstdint>
#include <vector>

#include "ehagp/common/random.hpp"

namespace ehagp {

struct SensorParams {
  double noise_std_m = 0.0;     // std of additive Gaussian noise, m; 0 = none
  double quantization_m = 0.0;  // resolution, m; 0 = none
  std::uint64_t seed = 1;       // noise seed: the same seed gives the same run
  int delay_ticks = 0;          // transport delay d, whole controller ticks, in [0, 1000]; 0 = none
  double nonlinearity_amplitude_m = 0.0;  // A of the stroke-dependent error, m, >= 0; 0 = none
  double nonlinearity_stroke_m = 0.2;     // L, the stroke over which the error runs through +-A, m, > 0

  void validate() const;
};

class PositionSensor {
 public:
  // samples_per_tick: how often measure() is called per controller tick (the
  // delay is d * samples_per_tick calls). Validates; allocates the delay line.
  explicit PositionSensor(const SensorParams& params, int samples_per_tick = 1);
  // The measurement of this call's x (delayed, distorted, noisy, quantized). Allocation-free.
  double measure(double x) noexcept;

 private:
  SensorParams params_;
  SplitMix64 rng_;
  std::vector<double> delay_line_;  // the last d * samples_per_tick positions, a ring
  std::size_t delay_next_ = 0;      // oldest entry, overwritten by the next call
  bool delay_primed_ = false;       // before the first call the line holds no position yet
};

}  // namespace ehagp
