// ControllerParams{} are the values of cobem2019-tuned (they work on the plant),
// ControllerParams::paper() those of cobem2019 (as printed, plus the Levant L the
// scenario sets), and Scenario{} keeps the printed ones: compared field by field
// through the one field list (the TOML dump).

#include <gtest/gtest.h>

#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {
namespace {

TEST(ControllerDefaults, DefaultsAreTheTunedScenario) {
  const Scenario tuned = builtin_scenario("cobem2019-tuned");
  Scenario with_defaults = tuned;
  with_defaults.controller = ControllerParams{};
  EXPECT_EQ(dump_scenario_toml(with_defaults), dump_scenario_toml(tuned));
}

TEST(ControllerDefaults, PaperIsThePrintedScenario) {
  const Scenario paper = builtin_scenario("cobem2019");
  Scenario printed = paper;
  printed.controller = ControllerParams::paper();
  printed.controller.differentiator.lipschitz = 1.0;  // not printed; cobem2019 chooses it
  EXPECT_EQ(dump_scenario_toml(printed), dump_scenario_toml(paper));
}

TEST(ControllerDefaults, ScenarioDefaultControllerIsThePaperOne) {
  Scenario custom;
  Scenario explicit_paper;
  explicit_paper.controller = ControllerParams::paper();
  EXPECT_EQ(dump_scenario_toml(custom), dump_scenario_toml(explicit_paper));
}

}  // namespace
}  // namespace ehagp
