// Issue 13: the rate-aware design (docs/rates.md) tracks at 100 Hz, 500 Hz and
// 1 kHz, with an ideal sensor and with 2 um quantization + 1 um noise. The bounds
// are the requirements with margin (measured values in docs/rates.md are
// 2-3x below them), not copies of measured numbers. The paper's cosine is 2.1x
// outside the envelope of the scenarios' +-10 V amplifier (issue 22), so the
// design is checked, as docs/rates.md measures it, without the limit.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "support/gtest_param_name.hpp"

namespace ehagp {
namespace {

Metrics run(const std::string& scenario, const std::string& controller, const std::vector<std::string>& sets = {}) {
  Scenario s = builtin_scenario(scenario);
  select_controller(s, controller);
  apply_overrides(s, {"controller.u_max_V=0"});
  apply_overrides(s, sets);
  return run_scenario(s).metrics;
}

// Plain SMC as cobem2019-tuned runs it (sampled boundary layer, kappa = 1e4), at the scenario's rate and sensor.
const std::vector<std::string> kTunedPlainSmc{"controller.boundary_layer=\"sampled\""};

class RateScenarios : public ::testing::TestWithParam<const char*> {};

TEST_P(RateScenarios, GpTracksTenTimesBetterThanPlainSmcWithoutMoreControlVariation) {
  const Scenario s = builtin_scenario(GetParam());
  EXPECT_EQ(s.controller.smc.u_max_V, 10.0);  // a rig's amplifier by default
  const Metrics gp = run(GetParam(), "smc-gp");
  const Metrics smc = run(GetParam(), "smc", kTunedPlainSmc);
  ASSERT_FALSE(gp.diverged) << gp.diverged_reason;
  ASSERT_FALSE(smc.diverged) << smc.diverged_reason;
  EXPECT_EQ(gp.ticks, static_cast<std::uint64_t>(std::llround(s.simulation.duration_s * s.simulation.control_rate_hz)) + 1);
  EXPECT_LT(gp.rms_error_m, 0.2e-3);  // the aim at 100 Hz, at every rate
  EXPECT_LT(gp.rms_error_m * 10.0, smc.rms_error_m) << "smc " << smc.rms_error_m << " m, smc-gp " << gp.rms_error_m;
  EXPECT_LT(gp.total_variation_u_V, 2.0 * smc.total_variation_u_V)
      << "smc " << smc.total_variation_u_V << " V, smc-gp " << gp.total_variation_u_V;
  std::cout << GetParam() << ": RMS e smc " << smc.rms_error_m << " m, smc-gp " << gp.rms_error_m << " m; TV u smc "
            << smc.total_variation_u_V << " V, smc-gp " << gp.total_variation_u_V << " V\n";
}

// The plant of cobem2019-mismatch (beta_e -20%, M +20%, Ps -20%) and its opposite:
// the design rules use the nominal plant only, so they must keep a margin.
TEST_P(RateScenarios, GpStillTracksOnAMismatchedPlant) {
  for (const std::vector<std::string>& plant :
       {std::vector<std::string>{"plant.bulk_modulus_Pa=5.6e8", "plant.load_mass_kg=60.0", "plant.supply_pressure_Pa=5.6e6"},
        std::vector<std::string>{"plant.bulk_modulus_Pa=8.4e8", "plant.load_mass_kg=40.0",
                                 "plant.supply_pressure_Pa=8.4e6"}}) {
    const Metrics gp = run(GetParam(), "smc-gp", plant);
    ASSERT_FALSE(gp.diverged) << gp.diverged_reason;
    EXPECT_LT(gp.rms_error_m, 0.2e-3) << plant[0];
  }
}

INSTANTIATE_TEST_SUITE_P(Rates, RateScenarios,
                         ::testing::Values("cobem2019-100hz", "cobem2019-100hz-noisy", "cobem2019-500hz",
                                           "cobem2019-500hz-noisy", "cobem2019-1khz", "cobem2019-1khz-noisy"), test::ParamName{});

}  // namespace
}  // namespace ehagp
