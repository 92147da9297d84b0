// The log marginal likelihood (R&W eq. 5.8) and its gradient (eq. 5.9):
// gradient against central finite differences, value and gradient against
// scikit-learn (tools/gp_lml_reference.py, tests/data/gp/lml/), the training
// posterior against a dense refit, and the input checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "ehagp/gp/marginal_likelihood.hpp"
#include "gp_test_support.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

const fs::path kDataDir = fs::path(EHAGP_TEST_DATA_DIR) / "gp" / "lml";

GpTrainingSet random_set(std::size_t n, std::size_t dim, unsigned seed, double prior_mean = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  GpTrainingSet data;
  data.inputs.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(dim));
  data.targets.resize(static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
    double y = prior_mean;
    for (Eigen::Index d = 0; d < data.inputs.cols(); ++d) {
      data.inputs(i, d) = u(rng);
      y += std::sin(1.5 * data.inputs(i, d) + static_cast<double>(d));
    }
    data.targets(i) = y + 0.1 * u(rng);
  }
  data.prior_mean = prior_mean;
  return data;
}

// Central differences of the value in theta, step h.
void expect_gradient_matches_differences(const GpTrainingSet& data, const GpHyperparameters& hp) {
  const Eigen::VectorXd theta = to_log_parameters(hp);
  const MarginalLikelihood m = log_marginal_likelihood(data, hp);
  ASSERT_EQ(m.gradient.size(), theta.size());
  constexpr double h = 1e-5;
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    Eigen::VectorXd up = theta, down = theta;
    up(j) += h, down(j) -= h;
    const double fd = (log_marginal_likelihood(data, from_log_parameters(up), false).value -
                       log_marginal_likelihood(data, from_log_parameters(down), false).value) / (2.0 * h);
    EXPECT_NEAR(m.gradient(j), fd, 1e-6 * std::max(std::abs(fd), 1.0)) << "theta index " << j;
  }
}

TEST(MarginalLikelihood, GradientMatchesFiniteDifferencesD1) {
  const GpTrainingSet data = random_set(30, 1, 1);
  expect_gradient_matches_differences(data, test::hyperparameters(1.3, {0.7}, 0.2));
  expect_gradient_matches_differences(data, test::hyperparameters(0.4, {3.0}, 0.8));
}

TEST(MarginalLikelihood, GradientMatchesFiniteDifferencesD3Ard) {
  const GpTrainingSet data = random_set(40, 3, 2);
  expect_gradient_matches_differences(data, test::hyperparameters(1.1, {0.6, 1.7, 4.0}, 0.15));
  expect_gradient_matches_differences(data, test::hyperparameters(2.0, {0.3, 0.9, 1.2}, 0.5));
}

TEST(MarginalLikelihood, GradientMatchesFiniteDifferencesD3IsotropicWithPriorMean) {
  const GpTrainingSet data = random_set(40, 3, 3, 2.5);
  expect_gradient_matches_differences(data, test::hyperparameters(1.5, {1.1}, 0.3));
}

TEST(MarginalLikelihood, PriorMeanIsSubtracted) {
  GpTrainingSet shifted = random_set(20, 2, 4, 0.0);
  const GpTrainingSet plain = shifted;
  shifted.targets.array() += 3.0;
  shifted.prior_mean = 3.0;
  const GpHyperparameters hp = test::hyperparameters(1.0, {0.8, 1.4}, 0.2);
  EXPECT_NEAR(log_marginal_likelihood(shifted, hp).value, log_marginal_likelihood(plain, hp).value, 1e-10);
  shifted.prior_mean = 0.0;
  EXPECT_LT(log_marginal_likelihood(shifted, hp).value, log_marginal_likelihood(plain, hp).value - 10.0);
}

TEST(MarginalLikelihood, SinglePointHasTheGaussianDensity) {
  GpTrainingSet data;
  data.inputs = GpInputMatrix::Constant(1, 1, 0.3);
  data.targets = Eigen::VectorXd::Constant(1, 1.2);
  const double var = 2.0 * 2.0 + 0.5 * 0.5;  // sigma_f^2 + sigma_eps^2
  const double expected = -0.5 * 1.2 * 1.2 / var - 0.5 * std::log(2.0 * M_PI * var);
  EXPECT_NEAR(log_marginal_likelihood(data, test::hyperparameters(2.0, {1.0}, 0.5)).value, expected, 1e-14);
}

TEST(MarginalLikelihood, LogParametersRoundTrip) {
  const GpHyperparameters hp = test::hyperparameters(1.7, {0.2, 3.0}, 0.05);
  const Eigen::VectorXd theta = to_log_parameters(hp);
  ASSERT_EQ(theta.size(), 4);
  EXPECT_DOUBLE_EQ(theta(0), std::log(1.7));
  EXPECT_DOUBLE_EQ(theta(2), std::log(3.0));
  EXPECT_DOUBLE_EQ(theta(3), std::log(0.05));
  const GpHyperparameters back = from_log_parameters(theta);
  EXPECT_NEAR(back.signal_std, 1.7, 1e-15);
  EXPECT_NEAR(back.noise_std, 0.05, 1e-15);
  ASSERT_EQ(back.lengthscales.size(), 2u);
  EXPECT_NEAR(back.lengthscales[0], 0.2, 1e-15);
  EXPECT_THROW(from_log_parameters(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(MarginalLikelihood, RejectsBadInput) {
  const GpTrainingSet data = random_set(5, 2, 5);
  EXPECT_THROW(log_marginal_likelihood(GpTrainingSet{}, test::hyperparameters(1.0, {1.0}, 0.1)), std::invalid_argument);
  EXPECT_THROW(log_marginal_likelihood(data, test::hyperparameters(1.0, {1.0}, 0.0)), std::invalid_argument);
  EXPECT_THROW(log_marginal_likelihood(data, test::hyperparameters(1.0, {1.0, 1.0, 1.0}, 0.1)), std::invalid_argument);
  GpTrainingSet short_targets = data;
  short_targets.targets.conservativeResize(4);
  EXPECT_THROW(log_marginal_likelihood(short_targets, test::hyperparameters(1.0, {1.0}, 0.1)), std::invalid_argument);
  GpTrainingSet nan_input = data;
  nan_input.inputs(2, 1) = std::nan("");
  EXPECT_THROW(log_marginal_likelihood(nan_input, test::hyperparameters(1.0, {1.0}, 0.1)), std::invalid_argument);
  // Two equal inputs and a noise whose square underflows: K_y is singular.
  GpTrainingSet twins;
  twins.inputs = GpInputMatrix::Constant(2, 1, 0.5);
  twins.targets = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_THROW(log_marginal_likelihood(twins, test::hyperparameters(1.0, {1.0}, 1e-200)), std::domain_error);
}

TEST(TrainingPosterior, MatchesDenseRefits) {
  const GpTrainingSet data = random_set(12, 2, 6, 0.7);
  const GpHyperparameters hp = test::hyperparameters(1.2, {0.9, 1.6}, 0.25);
  const TrainingPosterior post = training_posterior(data, hp);
  auto dense_on = [&](std::size_t skip) {
    test::DenseGp gp;
    gp.hp = hp;
    for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
      if (static_cast<std::size_t>(i) == skip) continue;
      gp.x.push_back({data.inputs(i, 0), data.inputs(i, 1)});
      gp.y.push_back(data.targets(i) - data.prior_mean);
    }
    return gp;
  };
  const test::DenseGp all = dense_on(data.size());
  for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
    const std::vector<double> q{data.inputs(i, 0), data.inputs(i, 1)};
    double mean = 0.0, variance = 0.0;
    all.predict(q, mean, variance);
    EXPECT_NEAR(post.mean(i), mean + data.prior_mean, 1e-10);
    EXPECT_NEAR(post.latent_variance(i), variance, 1e-10);
    dense_on(static_cast<std::size_t>(i)).predict(q, mean, variance);  // leave i out
    EXPECT_NEAR(post.loo_mean(i), mean + data.prior_mean, 1e-10);
    EXPECT_NEAR(post.loo_variance(i), variance + hp.noise_std * hp.noise_std, 1e-10);
  }
}

// ---- scikit-learn reference data -------------------------------------------

struct LmlEval {
  Eigen::VectorXd theta;
  double value = 0.0;
  Eigen::VectorXd gradient;
};

struct LmlReference {
  std::string name;
  GpTrainingSet data;
  std::vector<LmlEval> evals;
};

LmlReference load_lml_reference(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::map<std::string, std::string> meta;
  std::vector<std::vector<double>> rows;
  LmlReference ref;
  ref.name = path.stem().string();
  std::string line;
  std::vector<std::vector<double>> evals;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto eq = line.find('=');
      if (eq != std::string::npos) meta[line.substr(2, eq - 2)] = line.substr(eq + 1);
    } else if (line.rfind("data,", 0) == 0) {
      rows.push_back(test::numbers_after_tag(line));
    } else if (line.rfind("eval,", 0) == 0) {
      evals.push_back(test::numbers_after_tag(line));
    } else {
      throw std::runtime_error("unexpected line in " + path.string() + ": " + line);
    }
  }
  const auto dim = static_cast<Eigen::Index>(std::stoul(meta.at("dim")));
  const auto params = static_cast<Eigen::Index>(std::stoul(meta.at("lengthscale_count"))) + 2;
  ref.data = test::training_set_from_rows(rows, dim, path.string());
  ref.data.prior_mean = std::stod(meta.at("prior_mean"));
  for (const auto& e : evals) {
    if (e.size() != static_cast<std::size_t>(2 * params + 1)) throw std::runtime_error("bad eval row in " + path.string());
    LmlEval ev;
    ev.theta = Eigen::Map<const Eigen::VectorXd>(e.data(), params);
    ev.value = e[params];
    ev.gradient = Eigen::Map<const Eigen::VectorXd>(e.data() + params + 1, params);
    ref.evals.push_back(std::move(ev));
  }
  return ref;
}

std::vector<fs::path> lml_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("lml_", 0) == 0 && entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

double relative_error(double value, double reference) {
  const double diff = std::abs(value - reference);
  return diff == 0.0 ? 0.0 : diff / std::abs(reference);
}

// Value and gradient at every stored theta; returns the number of evaluations compared.
std::size_t expect_matches_references(const fs::path& dir) {
  std::size_t compared = 0;
  for (const auto& file : lml_files(dir)) {
    const LmlReference ref = load_lml_reference(file);
    SCOPED_TRACE(ref.name);
    for (const LmlEval& ev : ref.evals) {
      const MarginalLikelihood m = log_marginal_likelihood(ref.data, from_log_parameters(ev.theta));
      EXPECT_LE(relative_error(m.value, ev.value), 1e-9) << m.value << " vs " << ev.value;
      const double scale = ev.gradient.cwiseAbs().maxCoeff();
      for (Eigen::Index j = 0; j < ev.gradient.size(); ++j) {
        EXPECT_NEAR(m.gradient(j), ev.gradient(j), 1e-9 * scale) << "theta index " << j;
      }
      ++compared;
    }
  }
  return compared;
}

TEST(MarginalLikelihoodOracle, MatchesScikitLearn) {
  const auto files = lml_files(kDataDir);
  ASSERT_GE(files.size(), 4u);
  bool d3_ard = false, d3_iso = false, prior = false;
  for (const auto& f : files) {
    const LmlReference ref = load_lml_reference(f);
    const Eigen::Index params = ref.evals.empty() ? 0 : ref.evals.front().theta.size();
    d3_ard = d3_ard || (ref.data.dim() == 3 && params == 5);
    d3_iso = d3_iso || (ref.data.dim() == 3 && params == 3);
    prior = prior || ref.data.prior_mean != 0.0;
  }
  EXPECT_TRUE(d3_ard && d3_iso && prior);
  EXPECT_GE(expect_matches_references(kDataDir), 9u);
}

// Regenerates the LML sets with the installed scikit-learn and compares again.
TEST(MarginalLikelihoodOracle, LiveScikitLearnRerun) {
  if (std::system("/usr/bin/python3 -c 'import sklearn' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "scikit-learn is not importable by /usr/bin/python3";
  }
  const fs::path out = fs::temp_directory_path() / ("ehagp_lml_ref_" + std::to_string(::getpid()));
  const std::string cmd = "/usr/bin/python3 " + std::string(EHAGP_SOURCE_DIR) +
                          "/tools/gp_lml_reference.py --lml-only --out " + out.string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(lml_files(out).size(), lml_files(kDataDir).size());
  EXPECT_GE(expect_matches_references(out), 9u);
  fs::remove_all(out);
}

}  // namespace
}  // namespace ehagp
