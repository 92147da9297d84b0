// SharedOnlineGp from several threads (the access pattern of the Python module's
// OnlineGp, issue 24 item 1): concurrent predicts return what one thread computes,
// and an add() racing with predicts leaves the GP equal to one fed from one thread.
// Run under ThreadSanitizer by `make test-threads`.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <random>
#include <thread>
#include <vector>

#include "ehagp/gp/shared_online_gp.hpp"

namespace ehagp {
namespace {

using Vec = std::vector<double>;
constexpr std::size_t kDim = 2;
const GpHyperparameters kHyper{0.2, 1.5, {0.7, 1.3}};

Vec uniform_points(std::size_t n, double half_width, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half_width, half_width);
  Vec v(n * kDim);
  for (double& x : v) x = u(rng);
  return v;
}

double target(std::span<const double> x) { return std::sin(x[0]) + std::sin(x[1]); }

struct Batch {
  Vec mean, std_dev;
};

Batch predict_all(SharedOnlineGp& gp, const Vec& queries) {
  Batch b{Vec(queries.size() / kDim), Vec(queries.size() / kDim)};
  EXPECT_EQ(gp.predict(queries, b.mean, b.std_dev), b.mean.size());
  return b;
}

TEST(SharedOnlineGp, ConcurrentPredictsEqualTheSingleThreadOnes) {
  SharedOnlineGp gp(kDim, 60, kHyper);
  const Vec inputs = uniform_points(60, 2.0, 3);
  for (std::size_t i = 0; i < 60; ++i) {
    const std::span<const double> x(inputs.data() + i * kDim, kDim);
    ASSERT_EQ(gp.add(x, target(x)), GpAddResult::kAdded);
  }
  std::vector<Vec> queries;
  std::vector<Batch> expected;
  for (unsigned q = 0; q < 4; ++q) {
    queries.push_back(uniform_points(100, 2.5, 10 + q));
    expected.push_back(predict_all(gp, queries.back()));
  }
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (std::size_t j = 0; j < 4; ++j) {
    threads.emplace_back([&, j] {
      for (std::size_t k = 0; k < 40; ++k) {
        const std::size_t i = (j + k) % queries.size();
        Batch b{Vec(expected[i].mean.size()), Vec(expected[i].mean.size())};
        gp.predict(queries[i], b.mean, b.std_dev);
        if (b.mean != expected[i].mean || b.std_dev != expected[i].std_dev) ++wrong;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_LT(gp.with([](OnlineGp& g) { return g.check_consistency(); }), 1e-10);
}

TEST(SharedOnlineGp, AddRacingWithPredictsKeepsTheModelExact) {
  constexpr std::size_t kWindow = 40;
  SharedOnlineGp gp(kDim, kWindow, kHyper);
  const Vec inputs = uniform_points(400, 2.0, 9);
  const Vec queries = uniform_points(200, 2.5, 11);
  std::atomic<int> predicting{2};
  std::atomic<int> non_finite{0};
  std::size_t added = 0;
  std::thread adder([&] {
    while (predicting.load() > 0 || added < 100) {
      const std::span<const double> x(inputs.data() + (added % 400) * kDim, kDim);
      if (gp.add(x, target(x)) != GpAddResult::kAdded) ++non_finite;
      ++added;
    }
  });
  std::vector<std::thread> predictors;
  for (int j = 0; j < 2; ++j) {
    predictors.emplace_back([&] {
      for (int k = 0; k < 30; ++k) {
        Batch b{Vec(200), Vec(200)};
        gp.predict(queries, b.mean, b.std_dev);
        for (std::size_t i = 0; i < 200; ++i) {
          if (!std::isfinite(b.mean[i]) || !std::isfinite(b.std_dev[i])) ++non_finite;
        }
        (void)gp.with([](OnlineGp& g) { return g.size(); });
      }
      --predicting;
    });
  }
  for (std::thread& t : predictors) t.join();
  adder.join();
  EXPECT_EQ(non_finite.load(), 0);
  EXPECT_LT(gp.with([](OnlineGp& g) { return g.check_consistency(); }), 1e-9);

  // The oracle: the last kWindow pairs fed to a fresh GP from one thread.
  SharedOnlineGp fresh(kDim, kWindow, kHyper);
  for (std::size_t k = added - kWindow; k < added; ++k) {
    const std::span<const double> x(inputs.data() + (k % 400) * kDim, kDim);
    fresh.add(x, target(x));
  }
  const Batch got = predict_all(gp, queries);
  const Batch want = predict_all(fresh, queries);
  for (std::size_t i = 0; i < 200; ++i) {
    EXPECT_NEAR(got.mean[i], want.mean[i], 1e-9);
    EXPECT_NEAR(got.std_dev[i], want.std_dev[i], 1e-9);
  }
}

TEST(SharedOnlineGp, PredictStopsWhenAsked) {
  SharedOnlineGp gp(kDim, 10, kHyper);
  const Vec queries = uniform_points(1000, 1.0, 5);
  Vec mean(1000), std_dev(1000);
  const std::atomic<bool> stop{true};
  EXPECT_EQ(gp.predict(queries, mean, std_dev, &stop), 0u);
  const std::atomic<bool> go{false};
  EXPECT_EQ(gp.predict(queries, mean, std_dev, &go), 1000u);
}

}  // namespace
}  // namespace ehagp
