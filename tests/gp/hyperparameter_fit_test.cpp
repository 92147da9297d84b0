// Maximization of the log marginal likelihood: the box L-BFGS on known
// problems, recovery of known hyperparameters from data drawn from a GP, the
// optimum against scikit-learn's own optimizer (tools/gp_lml_reference.py,
// tests/data/gp/lml/fit_*.csv), bounds and determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/gp/hyperparameter_fit.hpp"
#include "gp_test_support.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;
using Vector = Eigen::VectorXd;

const fs::path kDataDir = fs::path(EHAGP_TEST_DATA_DIR) / "gp" / "lml";

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// f = (1 - x)^2 + 100 (y - x^2)^2, minimum 0 at (1, 1).
double rosenbrock(const Vector& p, Vector& g) {
  const double x = p(0), y = p(1);
  g.resize(2);
  g(0) = -2.0 * (1.0 - x) - 400.0 * x * (y - x * x);
  g(1) = 200.0 * (y - x * x);
  return (1.0 - x) * (1.0 - x) + 100.0 * (y - x * x) * (y - x * x);
}

TEST(BoxLbfgs, MinimizesRosenbrock) {
  const Vector big = Vector::Constant(2, 1e3);
  const BoxLbfgsResult r = minimize_box_lbfgs(rosenbrock, vec({-1.2, 1.0}), -big, big);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x(0), 1.0, 1e-5);
  EXPECT_NEAR(r.x(1), 1.0, 1e-5);
  EXPECT_LT(r.value, 1e-10);
  EXPECT_LT(r.iterations, 100u);
}

TEST(BoxLbfgs, StopsAtAnActiveBound) {
  // With x <= 0.5 the minimum is (0.5, 0.25): df/dx = -1 there pushes out of the box.
  const BoxLbfgsResult r = minimize_box_lbfgs(rosenbrock, vec({-1.2, 1.0}), vec({-2.0, -2.0}), vec({0.5, 2.0}));
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.x(0), 0.5);
  EXPECT_NEAR(r.x(1), 0.25, 1e-6);
  EXPECT_NEAR(r.gradient(0), -1.0, 1e-4);
}

TEST(BoxLbfgs, SeparableQuadraticWithMixedBounds) {
  // f = sum_i c_i (x_i - t_i)^2; targets inside, below and above the box.
  const Vector c = vec({1.0, 10.0, 0.1, 100.0}), t = vec({0.3, -5.0, 7.0, 0.9});
  const auto f = [&](const Vector& x, Vector& g) {
    g = 2.0 * c.cwiseProduct(x - t);
    return c.dot((x - t).cwiseAbs2());
  };
  const Vector lo = Vector::Constant(4, -1.0), hi = Vector::Constant(4, 1.0);
  const BoxLbfgsResult r = minimize_box_lbfgs(f, Vector::Zero(4), lo, hi);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x(0), 0.3, 1e-6);
  EXPECT_EQ(r.x(1), -1.0);
  EXPECT_EQ(r.x(2), 1.0);
  EXPECT_NEAR(r.x(3), 0.9, 1e-6);
}

TEST(BoxLbfgs, StepsBackFromUndefinedPoints) {
  // log barrier: undefined (+inf) for x <= 0; minimum of x - log(x) at x = 1.
  const auto f = [](const Vector& x, Vector& g) {
    if (x(0) <= 0.0) return std::numeric_limits<double>::infinity();
    g = vec({1.0 - 1.0 / x(0)});
    return x(0) - std::log(x(0));
  };
  const BoxLbfgsResult r = minimize_box_lbfgs(f, vec({8.0}), vec({-100.0}), vec({100.0}));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x(0), 1.0, 1e-5);
}

TEST(BoxLbfgs, RejectsBadArguments) {
  const Vector two = Vector::Zero(2);
  EXPECT_THROW(minimize_box_lbfgs(rosenbrock, Vector::Zero(3), two, two), std::invalid_argument);
  EXPECT_THROW(minimize_box_lbfgs(rosenbrock, two, vec({1.0, 0.0}), vec({0.0, 1.0})), std::invalid_argument);
  const auto undefined = [](const Vector&, Vector&) { return std::numeric_limits<double>::quiet_NaN(); };
  EXPECT_THROW(minimize_box_lbfgs(undefined, two, -Vector::Ones(2), Vector::Ones(2)), std::invalid_argument);
}

// ---- fits ---------------------------------------------------------------

// n inputs uniform in [lo, hi]^D, targets one draw from GP(0, K_f + sigma_eps^2 I).
GpTrainingSet draw_from_gp(const GpHyperparameters& truth, std::size_t n, std::size_t dim, double lo, double hi,
                           unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::normal_distribution<double> normal;
  test::DenseGp gp;
  gp.hp = truth;
  GpTrainingSet data;
  data.inputs.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(dim));
  for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
    std::vector<double> x(dim);
    for (std::size_t d = 0; d < dim; ++d) data.inputs(i, static_cast<Eigen::Index>(d)) = x[d] = u(rng);
    gp.x.push_back(x);
  }
  Vector z(static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = normal(rng);
  data.targets = gp.factor() * z;
  return data;
}

double relative_error(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

// Every theta either interior with dL/dtheta ~ 0, or at a bound with dL/dtheta pointing out of the box.
void expect_stationary_in_box(const GpFitResult& fit, double tolerance) {
  const Vector theta = to_log_parameters(fit.hyperparameters);
  const Vector lo = to_log_parameters(fit.bounds.lower), hi = to_log_parameters(fit.bounds.upper);
  ASSERT_EQ(fit.gradient.size(), theta.size());
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    EXPECT_GE(theta(j), lo(j) - 1e-12);
    EXPECT_LE(theta(j), hi(j) + 1e-12);
    if (theta(j) >= hi(j) - 1e-12) {
      EXPECT_GT(fit.gradient(j), -tolerance) << "theta index " << j << " at its upper bound";
    } else if (theta(j) <= lo(j) + 1e-12) {
      EXPECT_LT(fit.gradient(j), tolerance) << "theta index " << j << " at its lower bound";
    } else {
      EXPECT_LT(std::abs(fit.gradient(j)), tolerance) << "theta index " << j;
    }
  }
}

// Tolerances for N = 300 draws: sigma_eps is seen in every residual (relative
// std ~ 1/sqrt(2N) ~ 4%), so 10%; each gamma_d in the ~25 lengthscales the
// inputs span (spread ~ 10% over seeds), so 30%; sigma_f only through those
// ~25 independent stretches of the function (relative std ~ 15-20%), so 50%.
// All ~3 standard deviations, from the spread of the fits over 12 seeds.
constexpr double kNoiseTolerance = 0.10;
constexpr double kLengthscaleTolerance = 0.30;
constexpr double kSignalTolerance = 0.50;

void expect_recovers(const GpHyperparameters& truth, const GpFitResult& fit) {
  EXPECT_LE(relative_error(fit.hyperparameters.noise_std, truth.noise_std), kNoiseTolerance)
      << fit.hyperparameters.noise_std;
  EXPECT_LE(relative_error(fit.hyperparameters.signal_std, truth.signal_std), kSignalTolerance)
      << fit.hyperparameters.signal_std;
  ASSERT_EQ(fit.hyperparameters.lengthscales.size(), truth.lengthscales.size());
  for (std::size_t d = 0; d < truth.lengthscales.size(); ++d) {
    EXPECT_LE(relative_error(fit.hyperparameters.lengthscales[d], truth.lengthscales[d]), kLengthscaleTolerance)
        << "lengthscale " << d << " = " << fit.hyperparameters.lengthscales[d];
  }
  EXPECT_TRUE(fit.converged);
  expect_stationary_in_box(fit, 1e-3);
  // An interior maximum: no theta at a bound.
  const Vector theta = to_log_parameters(fit.hyperparameters);
  EXPECT_TRUE((theta.array() > to_log_parameters(fit.bounds.lower).array()).all());
  EXPECT_TRUE((theta.array() < to_log_parameters(fit.bounds.upper).array()).all());
}

TEST(HyperparameterFit, RecoversKnownHyperparametersD1) {
  const GpHyperparameters truth = test::hyperparameters(1.5, {0.8}, 0.3);
  const GpTrainingSet data = draw_from_gp(truth, 300, 1, 0.0, 20.0, 11);
  GpFitOptions options;
  options.restarts = 2;
  const GpFitResult fit = fit_hyperparameters(data, options);
  expect_recovers(truth, fit);
  // The maximum is at least as likely as the truth.
  EXPECT_GE(fit.log_marginal_likelihood, log_marginal_likelihood(data, truth, false).value);
}

TEST(HyperparameterFit, RecoversKnownHyperparametersD2Ard) {
  const GpHyperparameters truth = test::hyperparameters(1.5, {0.7, 2.0}, 0.3);
  const GpTrainingSet data = draw_from_gp(truth, 300, 2, -3.0, 3.0, 12);
  GpFitOptions options;
  options.restarts = 2;
  const GpFitResult fit = fit_hyperparameters(data, options);
  expect_recovers(truth, fit);
  EXPECT_GE(fit.log_marginal_likelihood, log_marginal_likelihood(data, truth, false).value);
}

TEST(HyperparameterFit, IrrelevantInputGetsALongLengthscale) {
  // y depends on input 0 only: the ARD lengthscale of input 1 grows to (or toward) its upper bound.
  const GpHyperparameters truth = test::hyperparameters(1.0, {0.5}, 0.1);
  GpTrainingSet one = draw_from_gp(truth, 120, 1, -2.0, 2.0, 13);
  GpTrainingSet data = one;
  data.inputs.conservativeResize(Eigen::NoChange, 2);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) data.inputs(i, 1) = u(rng);
  const GpFitResult fit = fit_hyperparameters(data);
  ASSERT_EQ(fit.hyperparameters.lengthscales.size(), 2u);
  EXPECT_GT(fit.hyperparameters.lengthscales[1], 20.0 * fit.hyperparameters.lengthscales[0]);
  expect_stationary_in_box(fit, 1e-3);
}

TEST(HyperparameterFit, IsotropicFitHasOneLengthscale) {
  const GpHyperparameters truth = test::hyperparameters(1.0, {0.6}, 0.2);
  const GpTrainingSet data = draw_from_gp(truth, 100, 2, -2.0, 2.0, 15);
  GpFitOptions options;
  options.ard = false;
  options.restarts = 2;
  const GpFitResult fit = fit_hyperparameters(data, options);
  ASSERT_EQ(fit.hyperparameters.lengthscales.size(), 1u);
  ASSERT_EQ(fit.gradient.size(), 3);
  expect_stationary_in_box(fit, 1e-3);
}

TEST(HyperparameterFit, RestartsAreDeterministicAndReported) {
  const GpTrainingSet data = draw_from_gp(test::hyperparameters(1.0, {0.5}, 0.2), 60, 1, -2.0, 2.0, 16);
  GpFitOptions options;
  options.restarts = 4;
  options.seed = 99;
  const GpFitResult a = fit_hyperparameters(data, options), b = fit_hyperparameters(data, options);
  ASSERT_EQ(a.restarts.size(), 4u);
  EXPECT_EQ(a.log_marginal_likelihood, b.log_marginal_likelihood);
  EXPECT_EQ(a.hyperparameters.lengthscales, b.hyperparameters.lengthscales);
  double best = -std::numeric_limits<double>::infinity();
  for (const GpFitRestart& r : a.restarts) best = std::max(best, r.log_marginal_likelihood);
  EXPECT_EQ(a.log_marginal_likelihood, best);
  EXPECT_EQ(a.restarts[a.best_restart].log_marginal_likelihood, best);
  // The starts after the first are seeded draws: another seed, other starts.
  options.seed = 100;
  const GpFitResult c = fit_hyperparameters(data, options);
  EXPECT_EQ(c.restarts[0].start.signal_std, a.restarts[0].start.signal_std);
  EXPECT_NE(c.restarts[1].start.signal_std, a.restarts[1].start.signal_std);
  for (const GpFitRestart& r : a.restarts) {
    const Vector s = to_log_parameters(r.start);
    EXPECT_TRUE((s.array() >= to_log_parameters(a.bounds.lower).array()).all());
    EXPECT_TRUE((s.array() <= to_log_parameters(a.bounds.upper).array()).all());
  }
}

TEST(HyperparameterFit, ScreenedRestartsEndAtTheSameMaximum) {
  const GpTrainingSet data = draw_from_gp(test::hyperparameters(1.0, {0.6, 1.5}, 0.2), 200, 2, -2.0, 2.0, 19);
  GpFitOptions full, screened;
  full.restarts = screened.restarts = 3;
  full.screening_points = 0;
  screened.screening_points = 60;
  const GpFitResult a = fit_hyperparameters(data, full), b = fit_hyperparameters(data, screened);
  EXPECT_FALSE(a.screened);
  EXPECT_TRUE(b.screened);
  EXPECT_NEAR(b.log_marginal_likelihood, a.log_marginal_likelihood, 1e-6 * std::abs(a.log_marginal_likelihood));
  const Vector ta = to_log_parameters(a.hyperparameters), tb = to_log_parameters(b.hyperparameters);
  for (Eigen::Index j = 0; j < ta.size(); ++j) EXPECT_NEAR(tb(j), ta(j), 2e-3) << "theta index " << j;
  // The reported likelihood and gradient are those of the whole set.
  EXPECT_NEAR(b.log_marginal_likelihood, log_marginal_likelihood(data, b.hyperparameters, false).value, 1e-9);
  expect_stationary_in_box(b, 1e-3);
}

TEST(HyperparameterFit, HonoursGivenBounds) {
  const GpTrainingSet data = draw_from_gp(test::hyperparameters(1.0, {0.5}, 0.3), 80, 1, -2.0, 2.0, 17);
  GpFitOptions options;
  options.use_bounds = true;
  options.bounds.lower = test::hyperparameters(0.1, {0.05}, 0.5);  // noise at least 0.5, above the truth
  options.bounds.upper = test::hyperparameters(10.0, {5.0}, 2.0);
  options.restarts = 2;
  const GpFitResult fit = fit_hyperparameters(data, options);
  EXPECT_EQ(fit.hyperparameters.noise_std, 0.5);
  expect_stationary_in_box(fit, 1e-3);
}

TEST(HyperparameterFit, RejectsBadInput) {
  GpTrainingSet data = draw_from_gp(test::hyperparameters(1.0, {0.5}, 0.3), 10, 2, -2.0, 2.0, 18);
  GpFitOptions zero;
  zero.restarts = 0;
  EXPECT_THROW(fit_hyperparameters(data, zero), std::invalid_argument);
  GpTrainingSet constant_target = data;
  constant_target.targets.setConstant(2.0);
  EXPECT_THROW(fit_hyperparameters(constant_target), std::invalid_argument);
  GpTrainingSet constant_input = data;
  constant_input.inputs.col(1).setConstant(1.0);
  EXPECT_THROW(fit_hyperparameters(constant_input), std::invalid_argument);
  GpFitOptions wrong_bounds;
  wrong_bounds.use_bounds = true;
  wrong_bounds.bounds.lower = test::hyperparameters(0.1, {0.1}, 0.1);  // 1 lengthscale for an ARD fit in D = 2
  wrong_bounds.bounds.upper = test::hyperparameters(1.0, {1.0}, 1.0);
  EXPECT_THROW(fit_hyperparameters(data, wrong_bounds), std::invalid_argument);
}

// ---- against scikit-learn's optimizer ---------------------------------------

struct FitReference {
  GpTrainingSet data;
  Vector theta;  // scikit-learn's optimum
  double value = 0.0;
};

FitReference load_fit_reference(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::vector<std::vector<double>> rows;
  std::vector<double> optimum;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("data,", 0) == 0) rows.push_back(test::numbers_after_tag(line));
    if (line.rfind("optimum,", 0) == 0) optimum = test::numbers_after_tag(line);
  }
  if (rows.empty() || optimum.size() < 4) throw std::runtime_error("incomplete reference " + path.string());
  FitReference ref;
  ref.data = test::training_set_from_rows(rows, static_cast<Eigen::Index>(rows[0].size() - 1), path.string());
  ref.theta = Eigen::Map<const Vector>(optimum.data(), static_cast<Eigen::Index>(optimum.size() - 1));
  ref.value = optimum.back();
  return ref;
}

void expect_matches_scikit_learn_optimum(const std::string& file) {
  SCOPED_TRACE(file);
  const FitReference ref = load_fit_reference(kDataDir / file);
  // The same likelihood at scikit-learn's optimum ...
  EXPECT_NEAR(log_marginal_likelihood(ref.data, from_log_parameters(ref.theta), false).value, ref.value,
              1e-9 * std::abs(ref.value));
  GpFitOptions options;
  options.restarts = 3;
  const GpFitResult fit = fit_hyperparameters(ref.data, options);
  // ... and the same maximum: both stop where the gradient is ~1e-5, so theta agrees to ~1e-3.
  EXPECT_GE(fit.log_marginal_likelihood, ref.value - 1e-6 * std::abs(ref.value));
  const Vector theta = to_log_parameters(fit.hyperparameters);
  ASSERT_EQ(theta.size(), ref.theta.size());
  for (Eigen::Index j = 0; j < theta.size(); ++j) EXPECT_NEAR(theta(j), ref.theta(j), 2e-3) << "theta index " << j;
}

TEST(HyperparameterFitOracle, SameMaximumAsScikitLearnD1) { expect_matches_scikit_learn_optimum("fit_d1_n200.csv"); }

TEST(HyperparameterFitOracle, SameMaximumAsScikitLearnD2) { expect_matches_scikit_learn_optimum("fit_d2_n200.csv"); }

}  // namespace
}  // namespace ehagp
