#pragma once
// The distributions of a sweep's random axis, drawn from the portable
// generator of common/random.hpp, so a draw is the same with every standard library.

#include "ehagp/common/random.hpp"

namespace ehagp {

enum class DistributionKind { kUniform, kNormal, kLogNormal, kInteger };

// uniform: low = a, high = b; normal: mean = a, std = b; log-normal: exp(N(mu = a, sigma = b));
// integer: uniform in {a, ..., b}. relative: the draw multiplies the base value.
struct Distribution {
  DistributionKind kind = DistributionKind::kUniform;
  double a = 0.0;
  double b = 1.0;
  bool relative = false;
};

double draw(const Distribution& d, double base_value, SplitMix64& rng);

}  // namespace ehagp
