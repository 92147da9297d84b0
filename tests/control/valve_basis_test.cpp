// The valve basis (valve_basis.hpp) against the simulator's d* (sim/reference_residual.hpp, itself
// checked against a bisection of the plant's ODE): with beta = the true plant's parameter errors,
// derived here from the parameters alone, h^T beta reproduces d* at the envelope grid's reference states.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <vector>

#include "ehagp/control/model_feedforward.hpp"
#include "ehagp/control/valve_basis.hpp"
#include "ehagp/common/field_error.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/gp/basis_regression.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "ehagp/sim/reference_residual.hpp"
#include "support/mismatched_plant.hpp"

namespace ehagp {
namespace {

// Another draw of the Monte Carlo set's kind: the two gains apart, one edge narrower, Ps and beta_e higher.
EhaParams other_draw() {
  EhaParams p;
  p.valve_gain_left_m_V = 1.53e-6;
  p.valve_gain_right_m_V = 2.46e-6;
  p.deadzone_left_V = -0.95;
  p.deadzone_right_V = 1.03;
  p.supply_pressure_Pa = 7.9e6;
  p.bulk_modulus_Pa = 8.1e8;
  return p;
}

// beta of valve_basis.hpp from the parameters: rho = b_hat / b at PL = 0, eps = beta_e / beta_e_hat - 1.
std::array<double, kValveBasisSize> true_coefficients(const EhaParams& nominal, const EhaParams& plant) {
  const double root = std::sqrt(nominal.supply_pressure_Pa / plant.supply_pressure_Pa);
  const double g = nominal.bulk_modulus_Pa / plant.bulk_modulus_Pa;
  const double rho_r = g * nominal.valve_gain_right_m_V / plant.valve_gain_right_m_V * root;
  const double rho_l = g * nominal.valve_gain_left_m_V / plant.valve_gain_left_m_V * root;
  const double eps = plant.bulk_modulus_Pa / nominal.bulk_modulus_Pa - 1.0;
  return {1.0 - rho_r, plant.deadzone_right_V - nominal.deadzone_right_V, 1.0 - rho_l,
          plant.deadzone_left_V - nominal.deadzone_left_V, -rho_r * eps, -rho_l * eps};
}

// States of the envelope grid's cosines x_d = A (1 - cos 2 pi f t), A at 10 % and 50 % of A_max(f)
// (docs/envelope.md), 64 per period.
std::vector<ReferenceSample> grid_states() {
  const std::array<double, 6> f{0.03, 0.1, 0.3, 1.0, 3.0, 10.0};
  const std::array<double, 6> a_max{0.105, 0.0316, 0.0105, 0.00316, 0.00105, 0.000316};
  std::vector<ReferenceSample> out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * f[i];
    for (const double share : {0.1, 0.5}) {
      const double a = share * a_max[i];
      for (int k = 0; k < 64; ++k) {
        const double ph = 2.0 * std::numbers::pi * (k + 0.37) / 64.0;
        out.push_back({a * (1.0 - std::cos(ph)), a * w * std::sin(ph), a * w * w * std::cos(ph),
                       -a * w * w * w * std::sin(ph)});
      }
    }
  }
  return out;
}

struct Fit {
  double worst = 0.0;       // max |h^T beta - d*| / (1 + |r_hat|): relative to what the model asks of the valve
  double worst_zero = 0.0;  // the same with beta = 0 (d* itself): what the basis must explain
  int used = 0;
  int skipped = 0;
};

// Prints the counts, so a change of the grid shows.
std::ostream& operator<<(std::ostream& os, const Fit& f) {
  return os << "worst " << f.worst << ", with beta = 0 " << f.worst_zero << ", " << f.used << " states, " << f.skipped
            << " left out";
}

Fit fit(const EhaParams& plant) {
  const EhaParams nominal;
  const ModelFeedforward model(nominal, 0.0);
  const ValveBasis basis(nominal);
  const ReferenceResidual residual(nominal, plant);
  const LinearCoefficients a = linear_coefficients(plant);
  const std::array<double, kValveBasisSize> beta = true_coefficients(nominal, plant);
  Fit out;
  for (const ReferenceSample& ref : grid_states()) {
    const double r_hat = ref.jerk - model.drift(ref);
    const double r = ref.jerk + a.a0 * ref.position + a.a1 * ref.velocity + a.a2 * ref.acceleration;
    // Left out, near a reversal: the true plant on the other branch than the model, or u* inside the
    // nominal dead zone (a true edge narrower than the model's: no output of the nominal inverse but its middle).
    const double u_star = residual.true_inverse_V(ref);
    if ((r > 0.0) != (r_hat > 0.0) || (u_star > nominal.deadzone_left_V && u_star < nominal.deadzone_right_V)) {
      ++out.skipped;
      continue;
    }
    ++out.used;
    const std::array<double, kValveBasisSize> h = basis(ref, r_hat, model.gains(ref));
    double g = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i) g += h[i] * beta[i];
    const double d = residual(ref);
    out.worst = std::max(out.worst, std::abs(g - d) / (1.0 + std::abs(r_hat)));
    out.worst_zero = std::max(out.worst_zero, std::abs(d) / (1.0 + std::abs(r_hat)));
  }
  return out;
}

TEST(ValveBasis, TheTrueParameterErrorsReproduceDStarOnTheMismatchedPlant) {
  const Fit f = fit(test::mismatched_plant());
  std::cout << f << '\n';
  EXPECT_GT(f.used, 700);
  EXPECT_LT(f.skipped, 20);
  EXPECT_LT(f.worst, 1e-3);       // the load pressure's share of rho: PL / Ps < 1e-3 on the grid
  EXPECT_GT(f.worst_zero, 0.3);  // d* itself is large: the check can fail
}

TEST(ValveBasis, TheTrueParameterErrorsReproduceDStarOnAnotherDraw) {
  const Fit f = fit(other_draw());
  std::cout << f << '\n';
  EXPECT_GT(f.used, 700);
  EXPECT_LT(f.skipped, 60);
  EXPECT_LT(f.worst, 1e-3);
  EXPECT_GT(f.worst_zero, 0.3);
}

TEST(ValveBasis, IsZeroOnTheModelAndOnOneBranchAtATime) {
  const EhaParams nominal;
  const ModelFeedforward model(nominal, 0.0);
  const ValveBasis basis(nominal);
  const ReferenceSample ref{0.01, 0.003, 0.1, -2.0};
  const std::array<double, kValveBasisSize> right = basis(ref, 400.0, model.gains(ref));
  const std::array<double, kValveBasisSize> left = basis(ref, -400.0, model.gains(ref));
  EXPECT_EQ(right[2], 0.0);
  EXPECT_EQ(right[3], 0.0);
  EXPECT_EQ(right[5], 0.0);
  EXPECT_EQ(left[0], 0.0);
  EXPECT_EQ(left[1], 0.0);
  EXPECT_EQ(left[4], 0.0);
  EXPECT_DOUBLE_EQ(right[1], -model.gains(ref).right);
  EXPECT_DOUBLE_EQ(left[3], -model.gains(ref).left);
  const std::array<double, kValveBasisSize> zero = true_coefficients(nominal, nominal);
  for (const double b : zero) EXPECT_DOUBLE_EQ(b, 0.0);
  const std::array<double, kValveBasisSize> none = basis(ref, 0.0, model.gains(ref));
  for (const double h : none) EXPECT_EQ(h, 0.0);
}

// The prior's correlations against those of the true coefficients over a population of plants, sampled.
// spool_share = 0: the Monte Carlo set's (beta_e, k_l, k_r, Ps, delta_l, delta_r each uniform within +-20 %,
// tune's robust_cost set). spool_share = s > 0: the spool's gain c (V to stroke) drawn once per plant for both
// sides, k = K_q c and delta = lap / c: k_x *= (1 + e_c)(1 + e_qx), delta_x *= (1 + e_lapx) / (1 + e_c), e_c
// uniform with s of the +-20 % draw's variance, e_q and e_lap with 1 - s of it: the population the prior assumes.
std::array<double, kValveBasisSize * kValveBasisSize> sampled_coefficient_covariance(double spool_share) {
  const EhaParams nominal;
  std::mt19937 rng(2019);
  std::uniform_real_distribution<double> u(0.8, 1.2);
  std::uniform_real_distribution<double> spool(-0.2 * std::sqrt(spool_share), 0.2 * std::sqrt(spool_share));
  std::uniform_real_distribution<double> side(-0.2 * std::sqrt(1.0 - spool_share), 0.2 * std::sqrt(1.0 - spool_share));
  constexpr std::size_t n = kValveBasisSize;
  std::array<double, n> sum{};
  std::array<double, n * n> sum2{};
  const int draws = 20000;
  for (int k = 0; k < draws; ++k) {
    EhaParams p = nominal;
    p.bulk_modulus_Pa *= u(rng);
    p.supply_pressure_Pa *= u(rng);
    const double c = 1.0 + spool(rng);
    p.valve_gain_left_m_V *= c * (1.0 + side(rng));
    p.valve_gain_right_m_V *= c * (1.0 + side(rng));
    p.deadzone_left_V *= (1.0 + side(rng)) / c;
    p.deadzone_right_V *= (1.0 + side(rng)) / c;
    const std::array<double, n> b = true_coefficients(nominal, p);
    for (std::size_t i = 0; i < n; ++i) {
      sum[i] += b[i];
      for (std::size_t j = 0; j < n; ++j) sum2[i * n + j] += b[i] * b[j];
    }
  }
  std::array<double, n * n> cov{};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) cov[i * n + j] = sum2[i * n + j] / draws - sum[i] * sum[j] / draws / draws;
  }
  return cov;
}

TEST(ValveBasis, ThePriorCorrelationsAreThoseOfTheMonteCarloPlants) {
  constexpr std::size_t n = kValveBasisSize;
  for (const double spool_share : {0.0, 0.5, 0.8}) {
    const std::array<double, n * n> cov = sampled_coefficient_covariance(spool_share);
    const std::array<double, n * n> prior = valve_prior_covariance(EhaParams{}, 0.5, spool_share);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        const double sampled = cov[i * n + j] / std::sqrt(cov[i * n + i] * cov[j * n + j]);
        const double assumed = prior[i * n + j] / std::sqrt(prior[i * n + i] * prior[j * n + j]);
        EXPECT_NEAR(assumed, sampled, 0.1) << "spool share " << spool_share << ": correlation " << i << ", " << j;
      }
    }
    // The gain coefficients' std over 1.5 is the bulk-modulus ones': their ratio within 15 %.
    EXPECT_NEAR(std::sqrt(cov[0] / cov[4 * n + 4]), 1.5, 0.225) << spool_share;
    const std::array<double, n> zero{};
    EXPECT_NO_THROW(BasisRegression(n, zero, prior, 1.0, 0.0)) << spool_share;  // positive definite
  }
}

// With the spool's share, the edge of a branch not yet visited is predicted from the other's: the posterior mean
// of delta_l - delta_hat_l after the right branch's coefficients are learned exactly has the sign of the true
// error when both edges widen (the mismatched plant: a weaker drive), none without it.
TEST(ValveBasis, TheSpoolsSharePredictsTheOtherBranchsEdge) {
  constexpr std::size_t n = kValveBasisSize;
  const EhaParams nominal;
  const std::array<double, n> truth = true_coefficients(nominal, test::mismatched_plant());
  ASSERT_GT(truth[1], 0.0);  // the right edge moved right
  ASSERT_LT(truth[3], 0.0);  // the left edge moved left
  for (const double spool_share : {0.0, 0.5}) {
    const std::array<double, n> zero{};
    BasisRegression r(n, zero, valve_prior_covariance(nominal, 0.3, spool_share), 1e-3, 0.0);
    // Exact labels of the right branch's coefficients alone, each seen on its own: h = e_i for i in {0, 1, 4}.
    for (int repeat = 0; repeat < 50; ++repeat) {
      for (const std::size_t i : {0u, 1u, 4u}) {
        std::array<double, n> h{};
        h[i] = 1.0;
        ASSERT_TRUE(r.update(h, truth[i]));
      }
    }
    const double left_edge = r.coefficients()[3];
    if (spool_share == 0.0) {
      EXPECT_NEAR(left_edge, 0.0, 1e-6);
    } else {
      EXPECT_LT(left_edge, 0.3 * truth[3]);  // at least 30 % of the true error predicted, the same sign
      EXPECT_GT(left_edge, 1.5 * truth[3]);  // and not past it by half
    }
  }
}

// Any gp.basis_prior_std > 0 gives a covariance symmetric to the bit, which BasisRegression accepts (0.3 was
// refused as "not symmetric" when each entry multiplied corr * sd_i * sd_j in row order).
TEST(ValveBasis, PriorCovarianceIsSymmetricForAnyStd) {
  constexpr std::size_t n = kValveBasisSize;
  const std::array<double, n> zero{};
  for (double std : {0.01, 0.1, 0.3, 0.7, 1.9, 123.4}) {
    for (const double spool_share : {0.0, 0.5, 0.99}) {
      const std::array<double, n * n> prior = valve_prior_covariance(EhaParams{}, std, spool_share);
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
          EXPECT_EQ(prior[i * n + j], prior[j * n + i]) << std << ", " << spool_share << ": " << i << ", " << j;
        }
      }
      EXPECT_NO_THROW(BasisRegression(n, zero, prior, 1.0, 0.0)) << std << ", " << spool_share;
    }
  }
}

// docs/envelope.md's basis design at 0.1 Hz / 50 % of the mismatched plant's envelope (30 s).
Scenario basis_design(double prior_std, double drift) {
  Scenario s = builtin_scenario("cobem2019-1khz-envelope");
  s.plant = test::mismatched_plant();
  s.controller.smc.boundary_layer = BoundaryLayer::kLinear;
  s.controller.smc.phi = 100.0;
  s.controller.smc.lambda = 60.0;
  s.controller.smc.sliding_bandwidth_rad_s = 30.0;
  s.controller.gp.basis = GpBasis::kValve;
  s.controller.gp.basis_residual_gp = false;
  s.controller.label = LabelSource::kReferenceResidual;  // the model's residual at the state
  s.controller.gp.basis_noise_std = 300.0;
  s.controller.gp.basis_drift = drift;
  s.controller.gp.basis_prior_std = prior_std;
  s.trajectory.amplitude_m = 11.7e-3;
  s.trajectory.period_s = 10.0;
  s.simulation.duration_s = 30.0;
  return s;
}

// The learning loop in closed loop: the same law with the basis learning (the design: prior std 0.01, drift
// 0.1 per sqrt(s)) and with beta pinned at 0 (prior std 1e-9, no drift: nothing can be learned), against the
// 2 % of A bound and each other.
TEST(ValveBasis, TheClosedLoopLearnsTheMismatchedValve) {
  const Metrics learned = run_scenario(basis_design(0.01, 0.1)).metrics;
  const Metrics pinned = run_scenario(basis_design(1e-9, 0.0)).metrics;
  ASSERT_FALSE(learned.diverged);
  EXPECT_LT(learned.rms_error_second_half_m, 0.0002 * 11.7e-3);  // 2.3 um; measured 0.59 um
  EXPECT_GT(pinned.rms_error_second_half_m, 20.0 * learned.rms_error_second_half_m);
  EXPECT_LT(learned.rms_disturbance_error, 0.2 * pinned.rms_disturbance_error);  // d_hat - d*, the whole run
}

TEST(ValveBasis, TheBasisIsRefusedWithoutTheModelInverseNamingBothFields) {
  ControllerParams p;
  p.gp.basis = GpBasis::kValve;
  try {
    p.validate();
    FAIL() << "gp.basis = valve without the model-inverse feed-forward was accepted";
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("gp.basis"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("controller.feedforward"), std::string::npos) << e.what();
  }
  p.smc.feedforward = FeedforwardKind::kModelInverse;
  p.gp.subsample = 2;
  EXPECT_THROW(p.validate(), FieldError);
  p.gp.subsample = 1;
  p.gp.basis_noise_std = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.gp.basis_noise_std = 300.0;
  EXPECT_NO_THROW(p.validate());
  for (const double bad : {-0.1, 1.0, 1.5, std::nan("")}) {
    p.gp.basis_spool_share = bad;
    try {
      p.validate();
      FAIL() << "gp.basis_spool_share = " << bad << " was accepted";
    } catch (const FieldError& e) {
      EXPECT_NE(std::string(e.what()).find("gp.basis_spool_share"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 1)"), std::string::npos) << e.what();
    }
  }
  p.gp.basis_spool_share = 0.0;
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
}  // namespace ehagp
