// Sweep specs: what they parse to, the plan they expand into, and every error
// naming the file, the line, the key, the value and what is allowed.

#include "ehagp/sweep/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <set>

#include "ehagp/io/errors.hpp"
#include "ehagp/sweep/run_plan.hpp"
#include "sweep_test_support.hpp"

namespace ehagp {
namespace {

const char* kSpec = R"(# a spec
[sweep]
name = "demo"
base = "cobem2019-tuned"
controllers = ["smc", "smc-gp"]
seed = 11
samples = 4

[set]
simulation.duration_s = 2.0

[grid]
"sensor.noise_std_m" = [0.0, 1e-5, 2e-5]
gp.policy = ["fifo", "keep-first"]

[random]
plant.load_mass_kg = { dist = "uniform", low = 0.8, high = 1.2, relative = true }
plant.bulk_modulus_Pa = { dist = "log-normal", mu = 0.0, sigma = 0.1, relative = true }
sensor.seed = { dist = "integer", low = 1, high = 1000 }
)";

SweepSpec parse(const std::string& text) { return parse_sweep_spec(text, "spec.toml", "."); }

// The message of the ConfigError that parsing text throws.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return "";
}

const std::string kHead = "[sweep]\nbase = \"cobem2019-tuned\"\n";

TEST(SweepSpec, ParsesEveryPart) {
  const SweepSpec s = parse(kSpec);
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.base_label, "cobem2019-tuned");
  EXPECT_EQ(s.controllers, (std::vector<std::string>{"smc", "smc-gp"}));
  EXPECT_EQ(s.seed, 11U);
  EXPECT_EQ(s.samples, 4U);
  EXPECT_EQ(s.fixed, (std::vector<std::string>{"simulation.duration_s=2.0"}));
  EXPECT_DOUBLE_EQ(s.base.simulation.duration_s, 2.0);
  ASSERT_EQ(s.grid.size(), 2U);
  EXPECT_EQ(s.grid[0].key, "sensor.noise_std_m");  // file order, not alphabetical
  EXPECT_EQ(s.grid[0].values[1].toml, "1e-05");
  EXPECT_EQ(s.grid[1].values[1].toml, "\"keep-first\"");
  EXPECT_EQ(s.grid[1].values[1].text, "keep-first");
  ASSERT_EQ(s.random.size(), 3U);
  EXPECT_EQ(s.random[0].key, "plant.load_mass_kg");
  EXPECT_EQ(s.random[1].distribution.kind, DistributionKind::kLogNormal);
  EXPECT_TRUE(s.random[2].integer_field);
  EXPECT_DOUBLE_EQ(s.random[0].base_value, builtin_scenario("cobem2019-tuned").plant.load_mass_kg);
  EXPECT_EQ(s.grid_points(), 6U);
  EXPECT_EQ(s.run_count(), 48U);
}

TEST(SweepSpec, DefaultsToTheBaseControllerAndOneSample) {
  const SweepSpec s = parse(kHead);
  EXPECT_EQ(s.controllers, (std::vector<std::string>{"smc-gp"}));
  EXPECT_EQ(s.run_count(), 1U);
  EXPECT_EQ(s.name, "spec");
}

TEST(SweepSpec, BaseConfigIsRelativeToTheSpec) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "base.toml", "[plant]\nload_mass_kg = 12.5\n");
  test::write_text(dir / "s.toml", "[sweep]\nbase_config = \"base.toml\"\n");
  const SweepSpec s = load_sweep_spec((dir / "s.toml").string(), {"controller.lambda=30"});
  EXPECT_DOUBLE_EQ(s.base.plant.load_mass_kg, 12.5);
  EXPECT_DOUBLE_EQ(s.base.controller.smc.lambda, 30.0);
  EXPECT_EQ(s.fixed.back(), "controller.lambda=30");
}

TEST(SweepSpec, PlanIsDeterministicWithUniqueIdsAndDrawsInRange) {
  const SweepSpec s = parse(kSpec);
  const auto a = plan_runs(s);
  const auto b = plan_runs(s);
  ASSERT_EQ(a.size(), s.run_count());
  std::set<std::string> ids;
  const double m0 = s.random[0].base_value;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, i);
    EXPECT_EQ(a[i].id, b[i].id);
    ids.insert(a[i].id);
    ASSERT_EQ(a[i].settings.size(), 5U);
    const double m = std::stod(a[i].settings[2].value.toml);
    EXPECT_GE(m, 0.8 * m0);
    EXPECT_LE(m, 1.2 * m0);
    const int seed = std::stoi(a[i].settings[4].value.toml);
    EXPECT_GE(seed, 1);
    EXPECT_LE(seed, 1000);
  }
  EXPECT_EQ(ids.size(), a.size());
  // The controllers of one grid point and sample share its draws.
  EXPECT_EQ(a[0].seed, a[1].seed);
  EXPECT_EQ(a[0].settings[2].value.toml, a[1].settings[2].value.toml);
  EXPECT_NE(a[0].settings[2].value.toml, a[2].settings[2].value.toml);
}

TEST(SweepSpec, ExtendingASweepKeepsTheIdsOfItsRuns) {
  std::string more = kSpec;
  more.replace(more.find("samples = 4"), 11, "samples = 6");
  more.replace(more.find("2e-5]"), 5, "2e-5, 5e-5]");
  std::set<std::string> extended;
  for (const auto& r : plan_runs(parse(more))) extended.insert(r.id);
  for (const auto& r : plan_runs(parse(kSpec))) EXPECT_EQ(extended.count(r.id), 1U) << r.index;
}

TEST(SweepSpec, ShardsPartitionThePlan) {
  const SweepSpec s = parse(kSpec);
  std::multiset<std::string> ids;
  for (std::size_t k = 1; k <= 3; ++k) {
    for (const auto& r : plan_runs(s, Shard{k, 3})) {
      EXPECT_EQ(r.index % 3, k - 1);
      ids.insert(r.id);
    }
  }
  std::multiset<std::string> all;
  for (const auto& r : plan_runs(s)) all.insert(r.id);
  EXPECT_EQ(ids, all);
}

TEST(SweepSpec, ShardTextIsChecked) {
  EXPECT_EQ(parse_shard("2/8").index, 2U);
  EXPECT_EQ(parse_shard("2/8").count, 8U);
  for (const char* bad : {"0/2", "3/2", "2", "a/b", "1/0", "1/2x", ""}) {
    EXPECT_THROW(parse_shard(bad), ConfigError) << bad;
  }
}

TEST(SweepSpec, ScenarioForAppliesSettingsAndController) {
  const SweepSpec s = parse(kSpec);
  const auto plan = plan_runs(s);
  const Scenario sc = scenario_for(s, plan[9]);
  EXPECT_EQ(controller_name(sc), "smc-gp");
  EXPECT_EQ(sc.controller.gp.policy, WindowPolicyKind::kKeepFirst);
  EXPECT_DOUBLE_EQ(sc.plant.load_mass_kg, std::stod(plan[9].settings[2].value.toml));
  EXPECT_EQ(sc.sensor.seed, std::stoull(plan[9].settings[4].value.toml));
}

struct ErrorCase {
  const char* name;
  std::string text;
  std::vector<std::string> parts;  // each must appear in the message
};

class SweepSpecError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SweepSpecError, NamesFileLineKeyValueAndWhatIsAllowed) {
  const std::string msg = error_of(GetParam().text);
  for (const std::string& part : GetParam().parts) EXPECT_NE(msg.find(part), std::string::npos) << msg << "\nlacks: " << part;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepSpecError,
    ::testing::Values(
        ErrorCase{"syntax", kHead + "[grid\n", {"spec.toml:3:"}},
        ErrorCase{"no_sweep_table", "[grid]\n\"gp.window\" = [1]\n", {"spec.toml", "no [sweep] table", "base"}},
        ErrorCase{"unknown_table", kHead + "[sweeps]\n", {"spec.toml:3:", "sweeps", "[sweep], [set], [grid], [random]"}},
        ErrorCase{"unknown_sweep_key", kHead + "bse = 1\n", {"spec.toml:3:", "sweep.bse", "allowed keys in [sweep] are"}},
        ErrorCase{"unknown_base", "[sweep]\nbase = \"nope\"\n", {"spec.toml:2:", "sweep.base = \"nope\"", "cobem2019-tuned"}},
        ErrorCase{"no_base", "[sweep]\nseed = 1\n", {"spec.toml", "exactly one of base", "base_config"}},
        ErrorCase{"two_bases", kHead + "base_config = \"x.toml\"\n", {"spec.toml:3:", "exactly one of base"}},
        ErrorCase{"missing_base_config", "[sweep]\nbase_config = \"missing.toml\"\n",
                  {"spec.toml:2:", "sweep.base_config = \"missing.toml\"", "cannot open"}},
        ErrorCase{"unknown_controller", kHead + "controllers = [\"smc\", \"pid\"]\n",
                  {"spec.toml:3:", "sweep.controllers[1] = \"pid\"", "smc, smc-gp, smc-oracle"}},
        ErrorCase{"bad_samples", kHead + "samples = 0\n", {"spec.toml:3:", "sweep.samples = 0", ">= 1"}},
        ErrorCase{"samples_without_random", kHead + "samples = 3\n", {"spec.toml:3:", "sweep.samples = 3", "[random]"}},
        ErrorCase{"negative_seed", kHead + "seed = -1\n", {"spec.toml:3:", "sweep.seed = -1", ">= 0"}},
        ErrorCase{"unknown_field", kHead + "[grid]\nplant.mass = [1.0]\n",
                  {"spec.toml:4:", "grid.plant.mass", "not a scenario field", "plant.load_mass_kg"}},
        ErrorCase{"unknown_section", kHead + "[grid]\n\"plnt.mass\" = [1.0]\n", {"spec.toml:4:", "plnt.mass", "known sections are"}},
        ErrorCase{"bare_key", kHead + "[grid]\nmass = [1.0]\n", {"spec.toml:4:", "grid.mass", "section.key"}},
        ErrorCase{"grid_not_list", kHead + "[grid]\ngp.window = 5\n", {"spec.toml:4:", "grid.gp.window", "non-empty list"}},
        ErrorCase{"grid_empty", kHead + "[grid]\ngp.window = []\n", {"spec.toml:4:", "grid.gp.window", "non-empty list"}},
        ErrorCase{"grid_bad_value", kHead + "[grid]\nplant.load_mass_kg = [10.0,\n  -1.0]\n",
                  {"spec.toml:5:", "[grid]", "plant.load_mass_kg", "-1", "> 0"}},
        ErrorCase{"grid_wrong_type", kHead + "[grid]\ngp.window = [\"ten\"]\n", {"spec.toml:4:", "gp.window", "integer"}},
        ErrorCase{"grid_duplicate", kHead + "[grid]\ngp.window = [10, 10]\n", {"spec.toml:4:", "grid.gp.window[1] = 10", "twice"}},
        ErrorCase{"axis_twice", kHead + "[grid]\n\"gp.window\" = [10]\ngp.window = [20]\n", {"gp.window", "twice"}},
        ErrorCase{"axis_and_fixed", kHead + "[set]\ngp.window = 10\n[grid]\ngp.window = [20]\n",
                  {"spec.toml:6:", "grid.gp.window", "fixed in [set]"}},
        ErrorCase{"compensator_axis", kHead + "[grid]\ncontroller.compensator = [\"gp\"]\n",
                  {"spec.toml:4:", "controller.compensator", "controllers = [...]"}},
        ErrorCase{"set_bad_value", kHead + "[set]\nsimulation.integrator = \"euler\"\n",
                  {"spec.toml:4:", "[set]", "simulation.integrator", "euler", "rk4"}},
        ErrorCase{"random_not_table", kHead + "[random]\nplant.load_mass_kg = 3.0\n",
                  {"spec.toml:4:", "random.plant.load_mass_kg", "distribution"}},
        ErrorCase{"random_unknown_dist", kHead + "[random]\nplant.load_mass_kg = { dist = \"gauss\", mean = 1, std = 1 }\n",
                  {"spec.toml:4:", "random.plant.load_mass_kg.dist = \"gauss\"", "uniform, normal, log-normal, integer"}},
        ErrorCase{"random_missing_parameter", kHead + "[random]\nplant.load_mass_kg = { dist = \"uniform\", low = 1.0 }\n",
                  {"spec.toml:4:", "random.plant.load_mass_kg", "has no high", "low and high"}},
        ErrorCase{"random_unknown_parameter",
                  kHead + "[random]\nplant.load_mass_kg = { dist = \"uniform\", low = 1.0, high = 2.0, std = 1.0 }\n",
                  {"spec.toml:4:", "random.plant.load_mass_kg.std", "dist, low, high, relative"}},
        ErrorCase{"random_empty_range", kHead + "[random]\nplant.load_mass_kg = { dist = \"uniform\", low = 2.0, high = 1.0 }\n",
                  {"spec.toml:4:", "low = 2, high = 1", "low must be < high"}},
        ErrorCase{"random_bad_std", kHead + "[random]\nplant.load_mass_kg = { dist = \"normal\", mean = 1.0, std = 0.0 }\n",
                  {"spec.toml:4:", "std = 0", "> 0"}},
        ErrorCase{"random_string_field", kHead + "[random]\ngp.policy = { dist = \"uniform\", low = 0.0, high = 1.0 }\n",
                  {"spec.toml:4:", "random.gp.policy", "not a number field", "[grid]"}},
        ErrorCase{"random_integer_field", kHead + "[random]\ngp.window = { dist = \"uniform\", low = 5.0, high = 50.0 }\n",
                  {"spec.toml:4:", "random.gp.window", "dist = \"integer\""}},
        ErrorCase{"random_relative_zero", kHead + "[random]\nsensor.noise_std_m = { dist = \"uniform\", low = 0.5, high = 2.0, relative = true }\n",
                  {"spec.toml:4:", "random.sensor.noise_std_m", "base value is 0"}},
        ErrorCase{"random_relative_not_bool",
                  kHead + "[random]\nplant.load_mass_kg = { dist = \"uniform\", low = 0.5, high = 2.0, relative = 1 }\n",
                  {"spec.toml:4:", "random.plant.load_mass_kg.relative", "true"}}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ehagp
