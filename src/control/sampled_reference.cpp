#include "ehagp/control/sampled_reference.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"

namespace ehagp {
namespace {

constexpr std::size_t kFitPoints = 4;  // a cubic

// "SOURCE: sample I (t = T s) WHAT".
[[noreturn]] void fail_at(const std::string& source, const std::vector<double>& t, std::size_t i,
                          const std::string& what) {
  throw std::invalid_argument(source + ": sample " + std::to_string(i) + " (t = " + shortest_double(t[i]) + " s) " +
                              what);
}

void check_columns(const ReferenceColumns& c, bool given, const std::string& source) {
  const std::size_t n = c.t.size();
  const std::size_t minimum = given ? 2 : kFitPoints;
  if (n < minimum) {
    throw std::invalid_argument(source + ": " + std::to_string(n) + " sample(s): a reference needs at least " +
                                std::to_string(minimum) + (given ? "" : " (a cubic is fitted to estimate x_d''')"));
  }
  if (c.position.size() != n || (given && (c.velocity.size() != n || c.acceleration.size() != n || c.jerk.size() != n)) ||
      (!given && (!c.acceleration.empty() || !c.jerk.empty()))) {
    throw std::invalid_argument(source + ": the columns differ in length, or only some derivatives are given: "
                                "give t and x_d, or t, x_d and all of x_d', x_d'', x_d'''");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(c.t[i]) && std::isfinite(c.position[i]) &&
                        (!given || (std::isfinite(c.velocity[i]) && std::isfinite(c.acceleration[i]) &&
                                    std::isfinite(c.jerk[i])));
    if (!finite) fail_at(source, c.t, i, "has a value that is not a finite number");
    if (i > 0 && !(c.t[i] > c.t[i - 1])) {
      fail_at(source, c.t, i, "is not after the sample before (t = " + shortest_double(c.t[i - 1]) +
                                  " s): t must increase strictly");
    }
  }
}

// Knots every smoothing_s / 2 at most, from the first sample to the last.
std::vector<double> knot_times(const std::vector<double>& t, double smoothing_s) {
  const double span = t.back() - t.front();
  const double steps = std::ceil(span / (0.5 * std::min(smoothing_s, span)));
  const auto k_max = static_cast<std::size_t>(steps);
  std::vector<double> knots(k_max + 1);
  for (std::size_t k = 0; k <= k_max; ++k) knots[k] = t.front() + span * static_cast<double>(k) / steps;
  knots.back() = t.back();
  return knots;
}

// x, x', x'', x''' at each knot from the least-squares cubic over the samples within smoothing_s around it.
std::array<std::vector<double>, 4> local_cubic_fit(const std::vector<double>& t, const std::vector<double>& x,
                                                   const std::vector<double>& knots, double smoothing_s,
                                                   const std::string& source) {
  const std::size_t n = t.size();
  std::array<std::vector<double>, 4> d;
  for (auto& v : d) v.resize(knots.size());
  const double half = 0.5 * std::min(smoothing_s, t.back() - t.front());  // a file shorter than the window: one
  std::size_t lo = 0, hi = 0;  // the window is [lo, hi)
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const double a = std::clamp(knots[i] - half, t.front(), t.back() - 2.0 * half);
    const double b = a + 2.0 * half;
    while (lo < n && t[lo] < a) ++lo;
    hi = std::max(hi, lo);
    while (hi < n && t[hi] <= b) ++hi;
    if (hi - lo < kFitPoints) {
      throw FieldError("trajectory.smoothing_s", shortest_double(smoothing_s),
                       "wide enough to hold at least 4 samples everywhere",
                       source + ": trajectory.smoothing_s = " + shortest_double(smoothing_s) + " s holds only " +
                           std::to_string(hi - lo) + " sample(s) around t = " + shortest_double(knots[i]) +
                           " s: a cubic needs at least 4 (widen it, or give the columns xd_dot, xd_ddot, xd_dddot)");
    }
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (std::size_t j = lo; j < hi; ++j) {
      const double tau = (t[j] - knots[i]) / half;  // in [-2, 2]: well conditioned
      const Eigen::Vector4d phi(1.0, tau, tau * tau, tau * tau * tau);
      normal.noalias() += phi * phi.transpose();
      rhs += phi * x[j];
    }
    const Eigen::Vector4d c = normal.ldlt().solve(rhs);
    d[0][i] = c(0);
    d[1][i] = c(1) / half;
    d[2][i] = 2.0 * c(2) / (half * half);
    d[3][i] = 6.0 * c(3) / (half * half * half);
  }
  return d;
}

// The septic on [0, 1] with value and three derivatives y0 at 0 and y1 at 1 (derivatives per unit s).
std::array<double, 8> septic_hermite(const std::array<double, 4>& y0, const std::array<double, 4>& y1) {
  std::array<double, 8> c{y0[0], y0[1], y0[2] / 2.0, y0[3] / 6.0, 0.0, 0.0, 0.0, 0.0};
  // What c0..c3 leave of the conditions at s = 1, then c4..c7 from the inverse of
  // [[1,1,1,1],[4,5,6,7],[12,20,30,42],[24,60,120,210]] (the conditions on s^4..s^7).
  const double r0 = y1[0] - (c[0] + c[1] + c[2] + c[3]);
  const double r1 = y1[1] - (c[1] + 2.0 * c[2] + 3.0 * c[3]);
  const double r2 = y1[2] - (2.0 * c[2] + 6.0 * c[3]);
  const double r3 = y1[3] - 6.0 * c[3];
  c[4] = 35.0 * r0 - 15.0 * r1 + 2.5 * r2 - r3 / 6.0;
  c[5] = -84.0 * r0 + 39.0 * r1 - 7.0 * r2 + 0.5 * r3;
  c[6] = 70.0 * r0 - 34.0 * r1 + 6.5 * r2 - 0.5 * r3;
  c[7] = -20.0 * r0 + 10.0 * r1 - 2.0 * r2 + r3 / 6.0;
  return c;
}

// p(s) and its first three derivatives in s.
std::array<double, 4> evaluate(const std::array<double, 8>& c, double s) noexcept {
  std::array<double, 4> p{0.0, 0.0, 0.0, 0.0};
  for (int k = 7; k >= 0; --k) {
    const auto kd = static_cast<double>(k);
    const auto ci = c[static_cast<std::size_t>(k)];
    p[0] = p[0] * s + ci;
    if (k >= 1) p[1] = p[1] * s + kd * ci;
    if (k >= 2) p[2] = p[2] * s + kd * (kd - 1.0) * ci;
    if (k >= 3) p[3] = p[3] * s + kd * (kd - 1.0) * (kd - 2.0) * ci;
  }
  return p;
}

}  // namespace

SampledReference::SampledReference(const ReferenceColumns& columns, double smoothing_s, std::string source)
    : source_(std::move(source)), smoothing_s_(smoothing_s), derivatives_given_(!columns.velocity.empty()) {
  check_columns(columns, derivatives_given_, source_);
  if (!derivatives_given_ && !(std::isfinite(smoothing_s) && smoothing_s > 0.0)) {
    throw FieldError("trajectory.smoothing_s", shortest_double(smoothing_s), "finite and > 0");
  }
  t_ = derivatives_given_ ? columns.t : knot_times(columns.t, smoothing_s);
  const std::array<std::vector<double>, 4> d =
      derivatives_given_ ? std::array<std::vector<double>, 4>{columns.position, columns.velocity, columns.acceleration,
                                                              columns.jerk}
                         : local_cubic_fit(columns.t, columns.position, t_, smoothing_s, source_);
  const std::size_t n = t_.size();
  coefficients_.reserve(n - 1);
  max_ = min_ = d[0][n - 1];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t_[i + 1] - t_[i];
    const auto scaled = [&](std::size_t j) {
      return std::array<double, 4>{d[0][j], d[1][j] * h, d[2][j] * h * h, d[3][j] * h * h * h};
    };
    coefficients_.push_back(septic_hermite(scaled(i), scaled(i + 1)));
    for (const double s : {0.0, 0.25, 0.5, 0.75}) {
      const double x = evaluate(coefficients_.back(), s)[0];
      max_ = std::max(max_, x);
      min_ = std::min(min_, x);
    }
  }
  first_.position = d[0].front();
  last_.position = d[0].back();
}

ReferenceSample SampledReference::operator()(double t) const noexcept {
  if (!(t > t_.front())) return first_;  // also NaN: the first sample
  if (t >= t_.back()) return last_;
  const auto i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i];
  const std::array<double, 4> p = evaluate(coefficients_[i], (t - t_[i]) / h);
  return ReferenceSample{p[0], p[1] / h, p[2] / (h * h), p[3] / (h * h * h)};
}

}  // namespace ehagp
