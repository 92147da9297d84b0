#include "ehagp/estimate/levant_differentiator.hpp"

#include <algorithm>
#include <cmath>

#include "ehagp/common/sign.hpp"
#include "ehagp/estimate/levant_coefficients.hpp"
#include "taylor_flow.hpp"

namespace ehagp {
namespace {

// Positive root w of w^(n+1) + a w^n = q (q > 0, a >= 0): |s| = w^(n+1) solves
// |s| + a |s|^(n/(n+1)) = q. The left side is increasing and convex in w, so
// Newton started right of the root decreases monotonically onto it.
double injection_root(int n, double a, double q) noexcept {
  double w = std::pow(q, 1.0 / (n + 1));
  if (a > 0.0) w = std::min(w, std::pow(q / a, 1.0 / n));
  for (int it = 0; it < 100; ++it) {
    const double wn1 = std::pow(w, n - 1);
    const double g = wn1 * w * (w + a) - q;
    if (g <= 0.0) break;
    const double step = g / (wn1 * ((n + 1) * w + n * a));
    w -= step;
    if (step <= 1e-16 * w) break;
  }
  return w;
}

}  // namespace

LevantDifferentiator::LevantDifferentiator(int order, double lipschitz, LevantDiscretization discretization,
                                           int substeps)
    : DifferentiatorBase(order), discretization_(discretization), substeps_(substeps) {
  for (int i = 0; i <= n_; ++i) {
    gain_[i] = kLevantCoefficients[n_][n_ - i] * std::pow(lipschitz, double(i + 1) / (n_ + 1));
  }
  // gamma_j = j! [m^j] (m+1)(m+2)...(m+n)/n!: the injection b makes the
  // discrete sliding dynamics on s = 0 deadbeat (docs/differentiator.md).
  Vector poly{};
  poly[0] = 1.0;
  for (int m = 1; m <= n_; ++m) {
    for (int j = m; j >= 1; --j) poly[j] = poly[j] * m + poly[j - 1];
    poly[0] *= m;
  }
  double n_factorial = 1.0;
  for (int m = 2; m <= n_; ++m) n_factorial *= m;
  double j_factorial = 1.0;
  for (int j = 0; j <= n_; ++j) {
    if (j > 0) j_factorial *= j;
    sliding_weight_[j] = j_factorial * poly[j] / n_factorial;
  }
}

void LevantDifferentiator::advance(double y, double tau) noexcept {
  if (discretization_ == LevantDiscretization::kImplicit) {
    step_implicit(y, tau);
  } else {
    step_explicit(tau);
  }
  last_y_ = y;
}

void LevantDifferentiator::step_explicit(double tau) noexcept {
  const double e = z_[0] - last_y_;  // the one error evaluation of this step
  const double r = std::pow(std::abs(e), 1.0 / (n_ + 1));
  const double sgn = sign_of(e);
  Vector injection{};  // k_i(e) = gain_i |e|^((n-i)/(n+1)) sgn(e)
  double power = 1.0;
  for (int i = n_; i >= 0; --i) {
    injection[i] = gain_[i] * power * sgn;
    power *= r;
  }
  const double h = tau / substeps_;
  for (int s = 0; s < substeps_; ++s) {
    if (discretization_ == LevantDiscretization::kProper) {
      detail::taylor_flow(z_, n_, h);  // sum_j h^j/j! z_{i+j}
      for (int i = 0; i <= n_; ++i) z_[i] -= h * injection[i];
    } else {
      for (int i = 0; i < n_; ++i) z_[i] += h * (z_[i + 1] - injection[i]);
      z_[n_] -= h * injection[n_];
    }
  }
}

void LevantDifferentiator::step_implicit(double y, double tau) noexcept {
  detail::taylor_flow(z_, n_, tau);  // prediction p = Phi(tau) z
  const double p = z_[0] - y;
  // Row 0 of the implicit equation: s = p - a |s|^(n/(n+1)) sgn(s) - c u,
  // with u in sgn(s) (the set [-1, 1] at s = 0).
  const double a = tau * gain_[0];
  const double c = std::pow(tau, n_ + 1) * sliding_weight_[0] * gain_[n_];
  double w = 0.0;  // |s|^(1/(n+1))
  double u = 0.0;
  if (std::abs(p) <= c) {
    u = c > 0.0 ? p / c : 0.0;  // s = 0: sliding, u strictly inside [-1, 1]
  } else {
    w = injection_root(n_, a, std::abs(p) - c);
    u = sign_of(p);
  }
  const double sgn = sign_of(p);
  // Rows n..1: z_i = p_i - tau k_i(s) - b_i gain_n u with b_i = gamma_i tau^(n+1-i);
  // k_i(s) = gain_i w^(n-i) sgn(s) is continuous (0 at s = 0) for i < n.
  double w_power = 1.0;    // w^(n-i)
  double tau_power = tau;  // tau^(n+1-i)
  for (int i = n_; i >= 1; --i) {
    const double continuous = i < n_ ? gain_[i] * w_power * sgn : 0.0;
    z_[i] -= tau * continuous + sliding_weight_[i] * tau_power * gain_[n_] * u;
    w_power *= w;
    tau_power *= tau;
  }
  z_[0] = y + sgn * w_power * w;  // s = sgn(p) w^(n+1): row 0 solved exactly
}

}  // namespace ehagp
