#include "ehagp/sweep/random_draw.hpp"

#include <algorithm>
#include <cmath>

namespace ehagp {

double draw(const Distribution& d, double base_value, SplitMix64& rng) {
  double x = 0.0;
  switch (d.kind) {
    case DistributionKind::kUniform: x = d.a + (d.b - d.a) * rng.uniform(); break;
    case DistributionKind::kNormal: x = d.a + d.b * rng.normal(); break;
    case DistributionKind::kLogNormal: x = std::exp(d.a + d.b * rng.normal()); break;
    case DistributionKind::kInteger: x = std::min(d.b, d.a + std::floor(rng.uniform() * (d.b - d.a + 1.0))); break;
  }
  return d.relative ? base_value * x : x;
}

}  // namespace ehagp
