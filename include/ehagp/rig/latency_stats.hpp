#pragma once
// Order statistics of a timing series (latencies, compute times) for the rig
// reports: p50, p99, p99.9 and the maximum.

#include <cstddef>
#include <vector>

namespace ehagp::rig {

struct Percentiles {
  std::size_t count = 0;
  double p50 = 0.0;
  double p99 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
};

// Nearest-rank percentiles (the smallest value with at least q of the samples
// at or below it); all zero for no samples. Sorts a copy (allocates).
Percentiles percentiles(std::vector<double> values);

}  // namespace ehagp::rig
