// changed_fields / dump_changed_toml (config_file.hpp): the file tune writes loads
// back to the same scenario and holds only what changed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ehagp/io/config_file.hpp"

namespace ehagp {
namespace {

TEST(TuneScenarioDiff, ChangedFieldsOnlyAndLoadsBack) {
  const Scenario base = builtin_scenario("cobem2019");
  Scenario s = base;
  s.name = "tuned";
  s.controller.smc.lambda = 31.5;
  s.controller.gp.hyper.lengthscales = {12.0};
  s.controller.differentiator.kind = DifferentiatorKind::kHighGain;
  s.simulation.sim_rate_hz = 1000.0;
  const std::vector<std::string> changed = changed_fields(base, s);
  const std::vector<std::string> expected{"scenario.name=\"tuned\"", "simulation.sim_rate_hz=1000.0",
                                          "controller.lambda=31.5", "differentiator.kind=\"high-gain\"",
                                          "gp.lengthscales=[12.0]"};
  EXPECT_EQ(changed, expected);
  EXPECT_TRUE(changed_fields(base, base).empty());

  const std::string text = dump_changed_toml("cobem2019", base, s);
  EXPECT_EQ(text.rfind("[scenario]\nbase = \"cobem2019\"\n", 0), 0U) << text;
  EXPECT_EQ(text.find("bulk_modulus"), std::string::npos) << text;
  const auto path = std::filesystem::temp_directory_path() / ("ehagp_diff_" + std::to_string(getpid()) + ".toml");
  std::ofstream(path) << text;
  const Scenario loaded = load_scenario_file(path.string(), Scenario{});
  std::filesystem::remove(path);
  EXPECT_EQ(dump_scenario_toml(loaded), dump_scenario_toml(s));
}

}  // namespace
}  // namespace ehagp
