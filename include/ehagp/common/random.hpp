#pragma once
// The one random generator of the project: SplitMix64 (Steele, Lea, Flood 2014)
// and a Box-Muller normal draw, written out here so a seed gives the same stream
// with every standard library (std::normal_distribution differs between them).
// Used by the sensor noise, the sweep's random axes and fit-gp's restarts.

#include <cstdint>

namespace ehagp {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  std::uint64_t next() noexcept;
  double uniform() noexcept;            // in (0, 1): (k + 1/2) 2^-53, never 0, so log() is finite
  double uniform_from_zero() noexcept;  // in [0, 1): k 2^-53
  // Standard normal from two uniform() draws: sqrt(-2 ln u1) cos(2 pi u2) (Box-Muller;
  // the sine half is not kept, so each call is independent of the previous one).
  double normal() noexcept;

 private:
  std::uint64_t state_;
};

// Mixes values into one seed: mix_seed(mix_seed(a, b), c) differs for every (a, b, c).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t value) noexcept;

}  // namespace ehagp
