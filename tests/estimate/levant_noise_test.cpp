// Bounded noise |eta| <= eps with tau small: |z_i - f^(i)| <= mu_i L^(i/(n+1)) eps^((n+1-i)/(n+1))
// (Levant 2003, Theorem 5). The mu_i below are about 1.5 times the worst
// measured values; the second check pins the exponent (n+1-i)/(n+1).
#include <gtest/gtest.h>

#include <cmath>

#include "signals.hpp"

namespace ehagp {
namespace {

constexpr std::array<std::array<double, 6>, 6> kMu{{
    {},
    {2, 2.5},
    {1.7, 3, 3},
    {1.6, 4.5, 5.5, 4},
    {1.6, 7, 13, 12, 6},
    {1.5, 10, 32, 42, 27, 9},
}};

TEST(LevantNoise, ErrorsWithinLevantBounds) {
  const double lipschitz = 1.0;
  for (auto disc : {LevantDiscretization::kProper, LevantDiscretization::kImplicit}) {
    for (int n = 1; n <= kMaxDifferentiatorOrder; ++n) {
      std::array<test::Errors, 2> normalized{};
      const std::array<double, 2> eps{1e-2, 1e-4};
      for (int k = 0; k < 2; ++k) {
        auto d = make_differentiator(test::levant(n, lipschitz, disc));
        test::RunOptions o;
        o.tau = 2.5e-4;
        o.duration = 25.0;
        o.measure_from = 12.0;
        o.noise = eps[k];
        o.seed = 7 + n;
        const auto e = test::worst_errors(*d, test::sine(1.0, 1.0), o);
        for (int i = 0; i <= n; ++i) {
          const double scale = std::pow(lipschitz, double(i) / (n + 1)) * std::pow(eps[k], double(n + 1 - i) / (n + 1));
          normalized[k][i] = e[i] / scale;
          EXPECT_LE(normalized[k][i], kMu[n][i]) << mode_name(disc) << " n=" << n << " i=" << i << " eps=" << eps[k];
        }
      }
      for (int i = 0; i <= n; ++i) {
        const double ratio = normalized[0][i] / normalized[1][i];
        EXPECT_GT(ratio, 1.0 / 3.0) << mode_name(disc) << " n=" << n << " i=" << i;
        EXPECT_LT(ratio, 3.0) << mode_name(disc) << " n=" << n << " i=" << i;
      }
    }
  }
}

TEST(LevantNoise, BackwardDifferencesAmplifyNoiseWhereLevantDoesNot) {
  // eps / tau^i against L^(i/3) eps^((3-i)/3): at tau = 1e-3, eps = 1e-4 the
  // backward-difference acceleration is off by ~eps/tau^2 = 100.
  test::RunOptions o;
  o.tau = 1e-3;
  o.duration = 20.0;
  o.measure_from = 10.0;
  o.noise = 1e-4;
  DifferentiatorParams bd;
  bd.kind = DifferentiatorKind::kBackwardDifference;
  bd.order = 2;
  auto backward = make_differentiator(bd);
  auto levant = make_differentiator(test::levant(2, 1.0, LevantDiscretization::kProper));
  const auto eb = test::worst_errors(*backward, test::sine(1.0, 1.0), o);
  const auto el = test::worst_errors(*levant, test::sine(1.0, 1.0), o);
  EXPECT_GT(eb[2], 10.0);
  EXPECT_LT(el[2], 3 * std::cbrt(1e-4));
}

}  // namespace
}  // namespace ehagp
