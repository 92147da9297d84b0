// The online GP against scikit-learn (tools/gp_reference.py, tests/data/gp/):
// every posterior mean and latent variance to 1e-9 relative.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <unistd.h>

#include "ehagp/gp/online_gp.hpp"
#include "reference_data.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1e-9;

const fs::path kDataDir = fs::path(EHAGP_TEST_DATA_DIR) / "gp";

double relative_error(double value, double reference) {
  const double diff = std::abs(value - reference);
  return diff == 0.0 ? 0.0 : diff / std::abs(reference);
}

TEST(OnlineGpOracle, ReferenceDataIsPresent) {
  const auto files = test::reference_files(kDataDir);
  EXPECT_GE(files.size(), 10u);
  bool d3 = false, slide = false;
  for (const auto& f : files) {
    const auto set = test::load_reference_set(f);
    d3 = d3 || set.dim == 3;
    slide = slide || std::count_if(set.ops.begin(), set.ops.end(),
                                   [](const auto& op) { return op.is_add; }) >
                         static_cast<long>(set.capacity);
  }
  EXPECT_TRUE(d3);
  EXPECT_TRUE(slide);
}

TEST(OnlineGpOracle, MatchesScikitLearn) {
  double worst_mean = 0.0, worst_variance = 0.0;
  std::size_t predictions = 0;
  for (const auto& file : test::reference_files(kDataDir)) {
    const auto set = test::load_reference_set(file);
    SCOPED_TRACE(set.name);
    OnlineGp gp(set.dim, set.capacity, set.hyperparameters, make_window_policy(set.policy),
                PriorMean::constant(set.prior_mean));
    std::size_t offered = 0;
    for (std::size_t k = 0; k < set.ops.size(); ++k) {
      const auto& op = set.ops[k];
      if (op.is_add) {
        const auto expected = set.policy == WindowPolicyKind::kKeepFirst && offered >= set.capacity
                                  ? GpAddResult::kRejectedFull
                                  : GpAddResult::kAdded;
        ASSERT_EQ(gp.add(op.x, op.y), expected) << "operation " << k;
        ++offered;
        ASSERT_EQ(gp.size(), std::min(offered, set.capacity));
        continue;
      }
      const GpPrediction p = gp.predict(op.x);
      const double em = relative_error(p.mean, op.mean);
      const double ev = relative_error(p.latent_variance, op.variance);
      EXPECT_LE(em, kTolerance) << "mean at operation " << k << ": " << p.mean << " vs " << op.mean;
      EXPECT_LE(ev, kTolerance) << "variance at operation " << k << ": " << p.latent_variance
                                << " vs " << op.variance;
      worst_mean = std::max(worst_mean, em);
      worst_variance = std::max(worst_variance, ev);
      ++predictions;
    }
    EXPECT_EQ(gp.diagnostics().jitter_repairs, 0u);
  }
  std::cout << "compared " << predictions << " predictions with scikit-learn; max relative "
            << "deviation: mean " << worst_mean << ", latent variance " << worst_variance << "\n";
  EXPECT_GT(predictions, 1000u);
}

// The committed data must be what the script produces with the installed
// scikit-learn: regenerate into a temporary folder and compare.
TEST(OnlineGpOracle, CommittedDataEqualsLiveScikitLearn) {
  if (std::system("/usr/bin/python3 -c 'import sklearn' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with scikit-learn (Debian python3-sklearn) not available";
  }
  const fs::path out = fs::temp_directory_path() / ("ehagp_gp_reference_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = "/usr/bin/python3 '" + std::string(EHAGP_SOURCE_DIR) +
                              "/tools/gp_reference.py' --out '" + out.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const auto committed = test::reference_files(kDataDir);
  const auto live = test::reference_files(out);
  ASSERT_EQ(committed.size(), live.size());
  for (std::size_t f = 0; f < committed.size(); ++f) {
    ASSERT_EQ(committed[f].filename(), live[f].filename());
    const auto a = test::load_reference_set(committed[f]);
    const auto b = test::load_reference_set(live[f]);
    SCOPED_TRACE(a.name);
    ASSERT_EQ(a.ops.size(), b.ops.size());
    EXPECT_EQ(a.capacity, b.capacity);
    EXPECT_EQ(a.policy, b.policy);
    EXPECT_EQ(a.hyperparameters.lengthscales, b.hyperparameters.lengthscales);
    for (std::size_t k = 0; k < a.ops.size(); ++k) {
      ASSERT_EQ(a.ops[k].is_add, b.ops[k].is_add);
      ASSERT_EQ(a.ops[k].x, b.ops[k].x);
      EXPECT_EQ(a.ops[k].y, b.ops[k].y);
      // 1e-10, not 1e-12: scikit-learn's result depends on the BLAS numpy picks through Debian's
      // libblas.so.3 alternative (reference BLAS, OpenBLAS, or ATLAS, which libceres-dev pulls in
      // and which then becomes the default): measured up to 1.2e-11 between them.
      EXPECT_LE(relative_error(b.ops[k].mean, a.ops[k].mean), 1e-10) << "operation " << k;
      EXPECT_LE(relative_error(b.ops[k].variance, a.ops[k].variance), 1e-10) << "operation " << k;
    }
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace ehagp
