// predict() and add() allocate nothing: this binary replaces the global
// operator new and counts every allocation made while counting is on.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "ehagp/gp/online_gp.hpp"
#include "support/counting_new.hpp"


namespace ehagp {
namespace {

using test::CountAllocations;

TEST(OnlineGpAllocation, CounterSeesAllocations) {  // the probe itself works
  long seen;
  {
    CountAllocations counter;
    auto* p = new std::vector<double>(100);
    seen = counter.count();
    delete p;
  }
  EXPECT_EQ(seen, 2);
}

void expect_no_allocation(const char* policy, std::size_t dim, PriorMean mean) {
  SCOPED_TRACE(policy);
  GpHyperparameters hp;
  hp.lengthscales.assign(dim, 5.0);
  GpNumericalOptions options;
  options.consistency_check_interval = 10;  // the periodic check too
  OnlineGp gp(dim, 32, hp, make_window_policy(parse_mode<WindowPolicyKind>("policy", policy)), std::move(mean), options);
  std::vector<double> x(dim), bad(dim, std::nan(""));
  long count;
  {
    CountAllocations counter;
    for (int t = 0; t < 200; ++t) {  // fills the window, then slides
      for (std::size_t d = 0; d < dim; ++d) x[d] = 10.0 * std::sin(0.07 * t + d);
      const GpPrediction p = gp.predict(x);
      gp.add(x, std::cos(0.1 * t) + 0.0 * p.mean);
      gp.add(x, std::cos(0.1 * t));  // a duplicate: no reusable solve
      gp.predictive_variance(x);
      gp.add(bad, 1.0);
      gp.predict(bad);
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0);
  EXPECT_GT(gp.diagnostics().consistency_checks, 0u);
  EXPECT_EQ(gp.size(), 32u);
}

TEST(OnlineGpAllocation, PredictAndAddAllocateNothing) {
  expect_no_allocation("fifo", 1, {});
  expect_no_allocation("keep-first", 1, PriorMean::constant(2.0));
  expect_no_allocation("least-informative", 3,
                       PriorMean([](std::span<const double> s) { return 0.5 * s[0]; }));
}

}  // namespace
}  // namespace ehagp
