// Closed-loop regression of the reproduction (issue 5) and of the learning GP
// (issue 7), on the full 90 s scenarios. The margins are far below the
// measured ratios (docs/reproduction.md, docs/results.md), so the tests fail
// on a real regression, not on rounding.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "support/gtest_param_name.hpp"

namespace ehagp {
namespace {

Metrics run(const std::string& scenario, const std::string& controller, const std::vector<std::string>& sets = {}) {
  Scenario s = builtin_scenario(scenario);
  select_controller(s, controller);
  apply_overrides(s, sets);
  return run_scenario(s).metrics;
}

class TunedScenarios : public ::testing::TestWithParam<const char*> {};

// The paper's claim (Figs. 2a, 3a): SMC+GP tracks far better than plain SMC; measured 67x
// on cobem2019-tuned, 66x with noise, 66x with the parameter mismatch.
TEST_P(TunedScenarios, GpBeatsPlainSmcByAClearMarginWithoutDiverging) {
  const Metrics smc = run(GetParam(), "smc");
  const Metrics gp = run(GetParam(), "smc-gp");
  ASSERT_FALSE(smc.diverged) << smc.diverged_reason;
  ASSERT_FALSE(gp.diverged) << gp.diverged_reason;
  EXPECT_EQ(gp.ticks, 9001U);
  EXPECT_LT(gp.rms_error_m * 20.0, smc.rms_error_m) << "smc " << smc.rms_error_m << " m, smc-gp " << gp.rms_error_m;
  EXPECT_LT(gp.rms_error_m, 2e-3);  // "a few millimetres" at most
  // The 2 sigma coverage is reported as a share of the ticks (0.4% measured: the paper's band is not calibrated).
  EXPECT_GE(gp.two_sigma_coverage, 0.0);
  EXPECT_LE(gp.two_sigma_coverage, 1.0);
  std::cout << GetParam() << ": RMS e smc " << smc.rms_error_m << " m, smc-gp " << gp.rms_error_m
            << " m, 2-sigma coverage " << gp.two_sigma_coverage << "\n";
}

// The oracle bounds what a compensator can do: it beats the s-input GP (8.6x measured).
TEST_P(TunedScenarios, OracleBeatsTheGp) {
  const Metrics gp = run(GetParam(), "smc-gp");
  const Metrics oracle = run(GetParam(), "smc-oracle");
  ASSERT_FALSE(oracle.diverged) << oracle.diverged_reason;
  EXPECT_LT(oracle.rms_error_m * 3.0, gp.rms_error_m);
}

// Beyond the paper: the held-input prior mean leaves the GP only the jerk to learn
// (5.8x lower RMS error measured) without a larger control variation.
TEST_P(TunedScenarios, HeldInputPriorBeatsThePapersGp) {
  const Metrics paper = run(GetParam(), "smc-gp");
  const Metrics held = run(GetParam(), "smc-gp", {"gp.prior_mean=\"held-input\""});
  ASSERT_FALSE(held.diverged) << held.diverged_reason;
  EXPECT_LT(held.rms_error_m * 4.0, paper.rms_error_m);
  EXPECT_LT(held.total_variation_u_V, 1.1 * paper.total_variation_u_V);
}

INSTANTIATE_TEST_SUITE_P(Reproduction, TunedScenarios,
                         ::testing::Values("cobem2019-tuned", "cobem2019-noise", "cobem2019-mismatch"), test::ParamName{});

}  // namespace
}  // namespace ehagp
