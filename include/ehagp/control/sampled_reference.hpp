#pragma once
// A reference given as samples (t_i, x_i), optionally with x_i', x_i'', x_i''',
// made into a trajectory whose derivatives up to the third are continuous and
// bounded (trajectory.kind = "csv"; the file is read by io/reference_csv.hpp).
//
// Derivatives not given are estimated by local least-squares cubics (a
// Savitzky-Golay filter for any spacing): at knots every smoothing_s / 2 (at
// most) from the first sample to the last, the cubic fitted to the samples
// within a window of smoothing_s around the knot (shifted inward at the ends of
// the file, so every window is smoothing_s wide) gives x and its three
// derivatives there; so the positions are smoothed too (noise and corners are
// filtered over smoothing_s). Knots sparser than the samples keep the small
// disagreements of neighbouring fits from being amplified by 1/h^3 in x_d'''.
// Between two knots (the samples themselves when the derivatives are given)
// x_d is the septic Hermite polynomial that matches x, x', x'', x''' at both:
// x_d is C3, and each derivative is exactly the derivative of the one above it.
// Before the first sample x_d holds the first position and after the last the
// last one, with zero derivatives.

#include <array>
#include <string>
#include <vector>

#include "ehagp/control/reference_sample.hpp"

namespace ehagp {

struct ReferenceColumns {
  std::vector<double> t;             // s, strictly increasing, finite
  std::vector<double> position;      // x_d, m
  std::vector<double> velocity;      // x_d', m/s; empty: estimated (all three derivatives, or none)
  std::vector<double> acceleration;  // x_d'', m/s^2
  std::vector<double> jerk;          // x_d''', m/s^3
};

class SampledReference {
 public:
  // Samples fewer than the minimum (2 with derivatives, 4 without) or of different
  // lengths, t not strictly increasing, a non-finite value, or a smoothing window
  // holding fewer than 4 samples: std::invalid_argument naming sample i (0-based)
  // and what is allowed. source names the file in messages and is kept (source()).
  // Allocates the interpolant: 72 B per knot.
  SampledReference(const ReferenceColumns& columns, double smoothing_s, std::string source);

  // Allocation-free; O(log n).
  ReferenceSample operator()(double t) const noexcept;

  const std::string& source() const noexcept { return source_; }
  double smoothing_s() const noexcept { return smoothing_s_; }
  bool derivatives_given() const noexcept { return derivatives_given_; }
  std::size_t samples() const noexcept { return t_.size(); }
  // Extremes of x_d, from the interpolant at the samples and at quarters of each interval, m.
  double max_position_m() const noexcept { return max_; }
  double min_position_m() const noexcept { return min_; }

 private:
  std::vector<double> t_;  // the knots
  std::vector<std::array<double, 8>> coefficients_;  // interval i: x_d = sum_k c_k s^k, s = (t - t_i) / h_i
  ReferenceSample first_;
  ReferenceSample last_;
  std::string source_;
  double smoothing_s_ = 0.0;
  bool derivatives_given_ = false;
  double max_ = 0.0;
  double min_ = 0.0;
};

}  // namespace ehagp
