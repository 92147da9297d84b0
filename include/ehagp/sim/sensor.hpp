#pragma once
// Position sensor: only x is measured (paper, section 5), optionally with
// seeded Gaussian noise (common/random.hpp: the same noise with every standard
// library) and quantization.

#include <cstdint>

#include "ehagp/common/random.hpp"

namespace ehagp {

struct SensorParams {
  double noise_std_m = 0.0;     // std of additive Gaussian noise, m; 0 = none
  double quantization_m = 0.0;  // resolution, m; 0 = none
  std::uint64_t seed = 1;       // noise seed: the same seed gives the same run

  void validate() const;
};

class PositionSensor {
 public:
  explicit PositionSensor(const SensorParams& params);
  double measure(double x) noexcept;

 private:
  SensorParams params_;
  SplitMix64 rng_;
};

}  // namespace ehagp
