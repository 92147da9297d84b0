// Behaviour of OnlineGp beyond the scikit-learn oracle: validation, guards,
// window policies, reuse of the predict solve, prior means, consistency.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/gp/online_gp.hpp"
#include "gp_test_support.hpp"

namespace ehagp {
namespace {

using Vec = std::vector<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(GpHyperparameters, PaperDefaults) {
  const GpHyperparameters hp;
  EXPECT_EQ(hp.noise_std, 0.6);
  EXPECT_EQ(hp.signal_std, 3.0);
  EXPECT_EQ(hp.lengthscales, Vec{50.0});
  EXPECT_NO_THROW(hp.validate(1));
  EXPECT_NO_THROW(hp.validate(4));  // isotropic for any D
}

TEST(GpHyperparameters, ValidateNamesFieldAndValue) {
  GpHyperparameters hp;
  hp.noise_std = -0.1;
  EXPECT_NE(message_of([&] { hp.validate(1); }).find("noise_std = -0.1"), std::string::npos);
  hp = {};
  hp.signal_std = 0.0;
  EXPECT_NE(message_of([&] { hp.validate(1); }).find("signal_std"), std::string::npos);
  hp = {};
  hp.lengthscales = {1.0, 2.0};
  EXPECT_NE(message_of([&] { hp.validate(3); }).find("lengthscales"), std::string::npos);
  EXPECT_NO_THROW(hp.validate(2));
  hp.lengthscales = {1.0, kNaN};
  EXPECT_NE(message_of([&] { hp.validate(2); }).find("lengthscales[1]"), std::string::npos);
  EXPECT_THROW(GpHyperparameters{}.validate(0), std::invalid_argument);
}

TEST(OnlineGp, ConstructorRejectsBadArguments) {
  EXPECT_THROW(OnlineGp(0, 10, GpHyperparameters{}), std::invalid_argument);
  EXPECT_THROW(OnlineGp(1, 0, GpHyperparameters{}), std::invalid_argument);
  GpHyperparameters hp;
  hp.lengthscales = {1.0, 2.0};
  EXPECT_THROW(OnlineGp(3, 10, hp), std::invalid_argument);
  GpNumericalOptions options;
  options.min_pivot_ratio = -1.0;
  EXPECT_THROW(OnlineGp(1, 10, GpHyperparameters{}, nullptr, {}, options), std::invalid_argument);
  EXPECT_THROW(PriorMean::constant(kInf), std::invalid_argument);
}

TEST(WindowPolicy, FactoryKnowsTheThreeNames) {
  EXPECT_EQ(make_window_policy(WindowPolicyKind::kFifo)->name(), "fifo");
  EXPECT_EQ(make_window_policy(WindowPolicyKind::kKeepFirst)->name(), "keep-first");
  EXPECT_EQ(make_window_policy(WindowPolicyKind::kLeastInformative)->name(), "least-informative");
  const std::string msg = message_of([] { parse_mode<WindowPolicyKind>("gp.policy", "lifo"); });
  EXPECT_NE(msg.find("gp.policy = \"lifo\""), std::string::npos);
  EXPECT_NE(msg.find("fifo, keep-first, least-informative"), std::string::npos);
  EXPECT_EQ(OnlineGp(1, 3, GpHyperparameters{}).policy().name(), "fifo");  // null = FIFO
}

TEST(RbfKernel, IsotropicAndArdValues) {
  GpHyperparameters hp;  // sigma_f = 3, gamma = 50
  const RbfKernel iso(1, hp);
  const double a = 10.0, b = -20.0;
  EXPECT_DOUBLE_EQ(iso(&a, &b), 9.0 * std::exp(-900.0 / 5000.0));
  EXPECT_DOUBLE_EQ(iso(&a, &a), 9.0);
  EXPECT_EQ(iso.signal_variance(), 9.0);

  hp.signal_std = 2.0;
  hp.lengthscales = {1.0, 2.0, 0.5};
  const RbfKernel ard(3, hp);
  const Vec p{1.0, 2.0, 3.0}, q{1.5, 2.0, 2.0};
  EXPECT_DOUBLE_EQ(ard(p, q), 4.0 * std::exp(-0.5 * (0.25 + 0.0 + 4.0)));
  Vec out(2);
  const Vec rows{1.5, 2.0, 2.0, 1.0, 2.0, 3.0};
  ard.evaluate_against(p.data(), rows.data(), 2, out.data());
  EXPECT_DOUBLE_EQ(out[0], ard(p, q));
  EXPECT_DOUBLE_EQ(out[1], 4.0);
  EXPECT_EQ(ard.lengthscales().size(), 3u);
}

TEST(OnlineGp, EmptyModelGivesThePrior) {
  OnlineGp gp(1, 5, GpHyperparameters{}, nullptr, PriorMean::constant(1.5));
  const Vec x{3.0};
  const GpPrediction p = gp.predict(x);
  EXPECT_EQ(p.mean, 1.5);
  EXPECT_EQ(p.latent_variance, 9.0);
  EXPECT_DOUBLE_EQ(gp.predictive_variance(x), 9.0 + 0.36);
  EXPECT_EQ(gp.size(), 0u);
  EXPECT_EQ(gp.capacity(), 5u);
  EXPECT_EQ(gp.input_dim(), 1u);
}

TEST(OnlineGp, PredictiveVarianceAddsTheNoise) {
  OnlineGp gp(1, 5, GpHyperparameters{});
  for (double x : {-3.0, 1.0, 4.0}) gp.add(Vec{x}, x * x);
  const Vec q{0.5};
  EXPECT_DOUBLE_EQ(gp.predictive_variance(q), gp.predict(q).latent_variance + 0.36);
}

TEST(OnlineGp, NonFiniteOrWrongSizePairsAreRejectedAndLeaveTheModelUnchanged) {
  OnlineGp gp(2, 8, GpHyperparameters{});
  for (int i = 0; i < 5; ++i) ASSERT_EQ(gp.add(Vec{1.0 * i, -2.0 * i}, std::sin(i)), GpAddResult::kAdded);
  const Vec q{0.3, 0.7};
  const GpPrediction before = gp.predict(q);
  EXPECT_EQ(gp.add(Vec{kNaN, 1.0}, 1.0), GpAddResult::kRejectedNonFinite);
  EXPECT_EQ(gp.add(Vec{1.0, kInf}, 1.0), GpAddResult::kRejectedNonFinite);
  EXPECT_EQ(gp.add(q, kNaN), GpAddResult::kRejectedNonFinite);  // same input as the last predict
  EXPECT_EQ(gp.add(Vec{1.0}, 1.0), GpAddResult::kRejectedWrongDimension);
  EXPECT_EQ(gp.size(), 5u);
  const GpPrediction after = gp.predict(q);
  EXPECT_EQ(after.mean, before.mean);
  EXPECT_EQ(after.latent_variance, before.latent_variance);
  const auto& d = gp.diagnostics();
  EXPECT_EQ(d.rejected, 4u);
  EXPECT_EQ(d.rejected_non_finite, 3u);
  EXPECT_EQ(d.rejected_wrong_dimension, 1u);
  EXPECT_EQ(d.added, 5u);

  const GpPrediction bad = gp.predict(Vec{kNaN, 0.0});
  EXPECT_TRUE(std::isnan(bad.mean));
  EXPECT_TRUE(std::isnan(bad.latent_variance));
  EXPECT_TRUE(std::isnan(gp.predict(Vec{1.0}).mean));
  EXPECT_EQ(gp.diagnostics().invalid_queries, 2u);
}

TEST(OnlineGp, DuplicateInputWithoutNoiseIsRepairedByJitter) {
  GpHyperparameters hp;
  hp.noise_std = 0.0;
  OnlineGp gp(1, 10, hp);
  EXPECT_EQ(gp.add(Vec{1.0}, 2.0), GpAddResult::kAdded);
  EXPECT_EQ(gp.add(Vec{1.0}, 2.0), GpAddResult::kAddedWithJitter);
  EXPECT_EQ(gp.size(), 2u);
  EXPECT_EQ(gp.diagnostics().jitter_repairs, 1u);
  const GpPrediction p = gp.predict(Vec{1.0});
  EXPECT_NEAR(p.mean, 2.0, 1e-6);
  EXPECT_GE(p.latent_variance, 0.0);
  EXPECT_LT(p.latent_variance, 1e-6);
  // The repaired pair is part of the model the consistency check rebuilds.
  EXPECT_LT(gp.check_consistency(), 1e-9);
}

TEST(OnlineGp, DuplicateInputWithoutNoiseIsRejectedWhenRepairIsOff) {
  GpHyperparameters hp;
  hp.noise_std = 0.0;
  GpNumericalOptions options;
  options.repair_with_jitter = false;
  OnlineGp gp(1, 10, hp, nullptr, {}, options);
  ASSERT_EQ(gp.add(Vec{1.0}, 2.0), GpAddResult::kAdded);
  const GpPrediction before = gp.predict(Vec{4.0});
  EXPECT_EQ(gp.add(Vec{1.0}, 3.0), GpAddResult::kRejectedIllConditioned);
  EXPECT_EQ(gp.size(), 1u);
  EXPECT_EQ(gp.diagnostics().rejected_ill_conditioned, 1u);
  EXPECT_EQ(gp.predict(Vec{4.0}).mean, before.mean);
}

TEST(OnlineGp, LatentVarianceIsNeverNegative) {
  GpHyperparameters hp;
  hp.noise_std = 1e-7;
  hp.lengthscales = {1.0};
  OnlineGp gp(1, 50, hp);
  for (int i = 0; i < 50; ++i) gp.add(Vec{0.01 * i}, std::cos(0.01 * i));
  for (int i = 0; i < 200; ++i) EXPECT_GE(gp.predict(Vec{0.0025 * i}).latent_variance, 0.0);
}

TEST(OnlineGp, KeepFirstStopsAtCapacity) {
  OnlineGp gp(1, 4, GpHyperparameters{}, make_window_policy(WindowPolicyKind::kKeepFirst));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(gp.add(Vec{10.0 * i}, i), GpAddResult::kAdded);
  EXPECT_EQ(gp.add(Vec{99.0}, 1.0), GpAddResult::kRejectedFull);
  EXPECT_EQ(gp.size(), 4u);
  EXPECT_EQ(gp.input(3)[0], 30.0);
  EXPECT_EQ(gp.diagnostics().rejected_full, 1u);
  EXPECT_EQ(gp.diagnostics().evicted, 0u);
}

TEST(OnlineGp, FifoKeepsTheNewestPairsOldestFirst) {
  OnlineGp gp(1, 3, GpHyperparameters{});
  for (int i = 0; i < 7; ++i) gp.add(Vec{1.0 * i}, 0.5 * i);
  ASSERT_EQ(gp.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(gp.input(i)[0], 4.0 + i);
    EXPECT_EQ(gp.target(i), 0.5 * (4.0 + i));
  }
  EXPECT_EQ(gp.diagnostics().evicted, 4u);
}

TEST(OnlineGp, CapacityOneIsTheOnePointPosterior) {
  // One pair (s, y): mean = k y / (sf2 + sn2), variance = sf2 - k^2 / (sf2 + sn2).
  OnlineGp gp(1, 1, GpHyperparameters{});
  for (int i = 0; i < 5; ++i) {
    const double s = 10.0 * i, y = 1.0 + i;
    gp.predict(Vec{s});
    ASSERT_EQ(gp.add(Vec{s}, y), GpAddResult::kAdded);
    const double q = s + 20.0;
    const double k = 9.0 * std::exp(-400.0 / 5000.0);
    const GpPrediction p = gp.predict(Vec{q});
    EXPECT_NEAR(p.mean, k * y / 9.36, 1e-14);
    EXPECT_NEAR(p.latent_variance, 9.0 - k * k / 9.36, 1e-14);
  }
  EXPECT_EQ(gp.size(), 1u);
  EXPECT_EQ(gp.diagnostics().evicted, 4u);
}

TEST(OnlineGp, LeastInformativeDropsTheSmallestLeaveOneOutVariance) {
  // Brute force with Eigen: among the window plus the new pair, drop the pair
  // with the largest diagonal entry of (K + sigma^2 I)^-1.
  GpHyperparameters hp;
  hp.noise_std = 0.2;
  hp.lengthscales = {1.0};
  const std::size_t capacity = 8;
  OnlineGp gp(1, capacity, hp, make_window_policy(WindowPolicyKind::kLeastInformative));
  test::DenseGp ref{{}, {}, hp};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int t = 0; t < 300; ++t) {
    const double x = u(rng);
    ASSERT_EQ(gp.add(Vec{x}, std::sin(x)), GpAddResult::kAdded);
    ref.x.push_back({x});
    ref.y.push_back(std::sin(x));
    if (ref.x.size() > capacity) {
      const Eigen::VectorXd inv = ref.covariance().inverse().diagonal();
      Eigen::Index drop;
      inv.maxCoeff(&drop);
      ref.x.erase(ref.x.begin() + drop);
      ref.y.erase(ref.y.begin() + drop);
    }
    ASSERT_EQ(gp.size(), ref.x.size());
    for (std::size_t i = 0; i < ref.x.size(); ++i) ASSERT_EQ(gp.input(i)[0], ref.x[i][0]) << t;
  }
  double mean, variance;
  ref.predict({0.3}, mean, variance);
  EXPECT_NEAR(gp.predict(Vec{0.3}).mean, mean, 1e-12);
  EXPECT_NEAR(gp.predict(Vec{0.3}).latent_variance, variance, 1e-12);
  EXPECT_EQ(gp.diagnostics().evicted, 300u - capacity);
}

// A least-informative policy that keeps what the GP shows it, to compare the
// incrementally updated diag((K + sigma^2 I)^-1) with a fresh inverse.
class RecordingPolicy final : public WindowPolicy {
 public:
  std::string_view name() const noexcept override { return "recording"; }
  bool needs_inverse_diagonal() const noexcept override { return true; }
  std::size_t select_eviction(const WindowView& window) const noexcept override {
    seen.assign(window.inverse_diagonal.begin(), window.inverse_diagonal.end());
    return inner.select_eviction(window);
  }
  mutable std::vector<double> seen;
  LeastInformativePolicy inner;
};

TEST(OnlineGp, InverseDiagonalStaysAccurateOverManyEvictions) {
  GpHyperparameters hp;  // the paper's, on inputs like s: strongly correlated pairs
  auto owned = std::make_unique<RecordingPolicy>();
  const RecordingPolicy& policy = *owned;
  OnlineGp gp(1, 40, hp, std::move(owned));
  test::DenseGp ref{{}, {}, hp};
  for (int t = 0; t < 20000; ++t) {
    const double x = 20.0 * std::sin(0.02 * t) + 5.0 * std::sin(0.13 * t);
    if (t == 19999) {  // the window plus the new pair, as the policy sees it
      for (std::size_t i = 0; i < gp.size(); ++i) ref.x.push_back({gp.input(i)[0]});
      ref.x.push_back({x});
    }
    gp.add(Vec{x}, std::sin(x));
  }
  const Eigen::VectorXd expected = ref.covariance().inverse().diagonal();
  ASSERT_EQ(policy.seen.size(), static_cast<std::size_t>(expected.size()));
  double worst = 0.0;
  for (int i = 0; i < expected.size(); ++i)
    worst = std::max(worst, std::abs(policy.seen[i] - expected(i)) / expected(i));
  std::cout << "inverse diagonal relative error after 20000 evictions: " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

TEST(OnlineGp, ReusingThePredictSolveGivesTheSameModel) {
  OnlineGp with_predict(1, 20, GpHyperparameters{});
  OnlineGp without_predict(1, 20, GpHyperparameters{});
  for (int t = 0; t < 100; ++t) {
    const Vec x{20.0 * std::sin(0.1 * t)};
    with_predict.predict(x);
    with_predict.add(x, std::cos(0.3 * t));
    without_predict.predict(Vec{-7.0});  // a different query: no reuse
    without_predict.add(x, std::cos(0.3 * t));
  }
  for (std::size_t j = 0; j < 20; ++j)
    for (std::size_t i = j; i < 20; ++i)
      EXPECT_DOUBLE_EQ(with_predict.factor()(i, j), without_predict.factor()(i, j));
  EXPECT_DOUBLE_EQ(with_predict.predict(Vec{1.0}).mean, without_predict.predict(Vec{1.0}).mean);
}

TEST(OnlineGp, CallablePriorMeanShiftsTheTargets) {
  // GP with prior mu(s) = 2 s + 1 on y equals mu(s*) plus a zero-mean GP on y - mu(s).
  const auto mu = [](std::span<const double> s) { return 2.0 * s[0] + 1.0; };
  GpHyperparameters hp;
  hp.lengthscales = {3.0};
  OnlineGp gp(1, 30, hp, nullptr, PriorMean(mu));
  test::DenseGp ref{{}, {}, hp};
  for (int i = 0; i < 30; ++i) {
    const double x = -5.0 + 0.37 * i;
    const double y = std::sin(x) + 2.0 * x;
    gp.add(Vec{x}, y);
    ref.x.push_back({x});
    ref.y.push_back(y - (2.0 * x + 1.0));
  }
  for (double q : {-8.0, 0.1, 4.4, 30.0}) {
    double mean, variance;
    ref.predict({q}, mean, variance);
    const GpPrediction p = gp.predict(Vec{q});
    EXPECT_NEAR(p.mean, mean + 2.0 * q + 1.0, 1e-10 * (1.0 + std::abs(mean)));
    EXPECT_NEAR(p.latent_variance, variance, 1e-12);
  }
}

TEST(OnlineGp, ClearEmptiesTheWindowAndTheDiagnostics) {
  OnlineGp gp(1, 4, GpHyperparameters{});
  for (int i = 0; i < 6; ++i) gp.add(Vec{1.0 * i}, 1.0);
  gp.clear();
  EXPECT_EQ(gp.size(), 0u);
  EXPECT_EQ(gp.diagnostics().added, 0u);
  EXPECT_EQ(gp.predict(Vec{2.0}).mean, 0.0);
  EXPECT_EQ(gp.add(Vec{2.0}, 1.0), GpAddResult::kAdded);
  EXPECT_EQ(gp.size(), 1u);
}

TEST(OnlineGp, PeriodicConsistencyCheckReportsTinyDrift) {
  GpNumericalOptions options;
  options.consistency_check_interval = 50;
  OnlineGp gp(1, 30, GpHyperparameters{}, nullptr, {}, options);
  for (int t = 0; t < 500; ++t) gp.add(Vec{30.0 * std::sin(0.05 * t)}, std::sin(0.2 * t));
  EXPECT_EQ(gp.diagnostics().consistency_checks, 10u);
  EXPECT_GT(gp.diagnostics().max_consistency_drift, 0.0);  // rounding differs from a fresh factor
  EXPECT_LT(gp.diagnostics().max_consistency_drift, 1e-12);
  EXPECT_LT(gp.check_consistency(), 1e-12);
  EXPECT_EQ(gp.diagnostics().consistency_checks, 11u);
}

// The incremental factor after 100 000 window slides against a fresh Eigen
// factorization of the last window (which the test tracks itself).
void run_long_slide(std::size_t dim, std::size_t capacity, const GpHyperparameters& hp) {
  OnlineGp gp(dim, capacity, hp);
  test::DenseGp ref{{}, {}, hp};
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  const int slides = 100000;
  Vec x(dim);
  for (int t = 0; t < slides + static_cast<int>(capacity); ++t) {
    for (std::size_t d = 0; d < dim; ++d)
      x[d] = 20.0 * std::sin(0.02 * t + d) + 5.0 * std::sin(0.13 * t) + noise(rng);
    const double y = 4.0 * std::sin(x[0] / 15.0) + noise(rng);
    gp.predict(x);  // the control order: predict, then add the same input
    ASSERT_EQ(gp.add(x, y), GpAddResult::kAdded);
    ref.x.push_back(x);
    ref.y.push_back(y);
    if (ref.x.size() > capacity) {
      ref.x.erase(ref.x.begin());
      ref.y.erase(ref.y.begin());
    }
  }
  EXPECT_EQ(gp.diagnostics().evicted, static_cast<std::uint64_t>(slides));
  const Eigen::MatrixXd l = ref.factor();
  double max_diff = 0.0;
  for (std::size_t j = 0; j < capacity; ++j)
    for (std::size_t i = j; i < capacity; ++i)
      max_diff = std::max(max_diff, std::abs(gp.factor()(i, j) - l(i, j)));
  const double drift = max_diff / l.cwiseAbs().maxCoeff();
  std::cout << "factor drift after " << slides << " slides (N = " << capacity << ", D = " << dim
            << "): " << drift << "\n";
  EXPECT_LT(drift, 1e-9);
  EXPECT_LT(gp.check_consistency(), 1e-9);
  for (double q : {-30.0, 0.0, 12.5}) {
    Vec qq(dim, q);
    double mean, variance;
    ref.predict(qq, mean, variance);
    const GpPrediction p = gp.predict(qq);
    EXPECT_NEAR(p.mean, mean, 1e-9 * std::abs(mean));
    EXPECT_NEAR(p.latent_variance, variance, 1e-9 * variance);
  }
}

TEST(OnlineGp, HundredThousandSlidesMatchAFreshFactorization) {
  run_long_slide(1, 100, GpHyperparameters{});
}

TEST(OnlineGp, HundredThousandSlidesMatchAFreshFactorizationArd) {
  GpHyperparameters hp;
  hp.noise_std = 0.3;
  hp.signal_std = 2.0;
  hp.lengthscales = {5.0, 10.0, 20.0};
  run_long_slide(3, 30, hp);
}

}  // namespace
}  // namespace ehagp
