#pragma once
// Analytic test signals with all their derivatives, and a driver that feeds a
// differentiator with samples and records the worst estimation errors. Shared
// by the estimate tests and by the measurement program behind the figure.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "ehagp/estimate/differentiator.hpp"

namespace ehagp::test {

using Errors = std::array<double, kMaxDifferentiatorOrder + 1>;

// f^(i)(t) for i >= 0.
using Signal = std::function<double(double t, int i)>;

// a sin(w t + phi): |f^(k)| <= a w^k.
inline Signal sine(double amplitude, double omega, double phase = 0.0) {
  return [=](double t, int i) { return amplitude * std::pow(omega, i) * std::sin(omega * t + phase + i * std::numbers::pi / 2); };
}

// sin(t) + 0.5 cos(2 t): |f^(k)| <= 1 + 0.5 2^k.
inline Signal two_tone() {
  const Signal a = sine(1.0, 1.0);
  const Signal b = sine(0.5, 2.0, std::numbers::pi / 2);
  return [=](double t, int i) { return a(t, i) + b(t, i); };
}

// sum_k c[k] t^k (degree < c.size()).
template <std::size_t N>
Signal polynomial(std::array<double, N> c) {
  return [=](double t, int i) {
    double sum = 0.0;
    for (std::size_t k = static_cast<std::size_t>(i); k < N; ++k) {
      double falling = 1.0;  // k (k-1) ... (k-i+1)
      for (int m = 0; m < i; ++m) falling *= double(k - m);
      sum += c[k] * falling * std::pow(t, double(k) - i);
    }
    return sum;
  };
}

struct RunOptions {
  double tau = 0.01;           // sampling period
  double duration = 20.0;      // samples at t = 0, tau, ..., duration
  double measure_from = 10.0;  // errors are recorded for t >= measure_from
  double noise = 0.0;          // uniform noise in [-noise, noise]
  unsigned seed = 1;
  double jitter = 0.0;         // tau_k = tau (1 + jitter u_k), u_k uniform in [-1, 1]
};

// Worst |z_i(t_k) - f^(i)(t_k)| over t_k >= measure_from.
inline Errors worst_errors(Differentiator& d, const Signal& f, const RunOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Errors worst{};
  double t = 0.0;
  double tau = 0.0;
  while (t <= o.duration) {
    d.update(f(t, 0) + o.noise * unit(rng), tau);
    if (t >= o.measure_from) {
      for (int i = 0; i <= d.order(); ++i) worst[i] = std::max(worst[i], std::abs(d.estimate(i) - f(t, i)));
    }
    tau = o.tau * (1.0 + o.jitter * unit(rng));
    t += tau;
  }
  return worst;
}

inline DifferentiatorParams levant(int order, double lipschitz, LevantDiscretization discretization,
                                   int substeps = 1) {
  DifferentiatorParams p;
  p.kind = DifferentiatorKind::kLevant;
  p.order = order;
  p.lipschitz = lipschitz;
  p.discretization = discretization;
  p.substeps = substeps;
  return p;
}

}  // namespace ehagp::test
