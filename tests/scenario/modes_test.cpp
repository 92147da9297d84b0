// The name tables of the modes: every scenario field of a mode type reads back
// through its table, its documentation names every allowed value, and an
// unknown name is rejected with the field, the value and the allowed names.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/scenario_fields.hpp"

namespace ehagp {
namespace {

template <class T>
struct ElementOf {
  using type = T;
};
template <class T>
struct ElementOf<std::vector<T>> {
  using type = T;
};

TEST(ModeTables, EveryModeFieldRoundTripsAndIsDocumented) {
  Scenario s;
  int mode_fields = 0;
  visit_scenario_fields(s, [&](const char* section, const char* key, auto& member, const char* doc) {
    using E = typename ElementOf<std::remove_cvref_t<decltype(member)>>::type;
    if constexpr (Mode<E>) {
      ++mode_fields;
      const std::string field = std::string(section) + "." + key;
      std::set<std::string_view> names;
      std::set<E> values;
      for (const Named<E>& entry : mode_table<E>()) {
        EXPECT_TRUE(names.insert(entry.name).second) << field << ": " << entry.name << " twice";
        EXPECT_TRUE(values.insert(entry.value).second) << field << ": a value named twice";
        EXPECT_EQ(parse_mode<E>(field, entry.name), entry.value) << field;
        EXPECT_EQ(mode_name(entry.value), entry.name) << field;
        EXPECT_NE(std::string(doc).find(entry.name), std::string::npos)
            << field << ": the doc \"" << doc << "\" does not name " << entry.name;
      }
    }
  });
  // label, boundary_layer, integrator, trajectory.kind, gp.policy, gp.features, gp.prior_mean,
  // kind + discretization of both differentiators, p_ff / pid_ff.feedforward, controller.feedforward,
  // controller.differentiate, controller.gain_rule, controller.residual and gp.basis (controller.kind is a
  // string checked against the controller-kind table, not an enum).
  EXPECT_EQ(mode_fields, 18);
}

TEST(ModeTables, UnknownNameNamesFieldValueAndAllowed) {
  try {
    parse_mode<PlantIntegrator>("simulation.integrator", "euler");
    FAIL() << "no exception";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "simulation.integrator");
    EXPECT_EQ(e.value(), "\"euler\"");
    EXPECT_EQ(e.allowed(), "one of rk4, cvode");
    EXPECT_STREQ(e.what(), "simulation.integrator = \"euler\" is not allowed: it must be one of rk4, cvode");
  }
}

TEST(ModeTables, NearMissGetsADidYouMean) {
  const std::string msg = [] {
    try {
      parse_mode<WindowPolicyKind>("gp.policy", "keep_first");
    } catch (const FieldError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  }();
  EXPECT_NE(msg.find("one of fifo, keep-first, least-informative (did you mean \"keep-first\"?)"), std::string::npos)
      << msg;
}

TEST(ClosestName, OnlyForLikelyTypos) {
  const std::string_view names[] = {"none", "gp", "oracle"};
  EXPECT_EQ(closest_name("orcale", names), "oracle");  // two edits in six letters
  EXPECT_EQ(closest_name("gpp", names), "gp");
  EXPECT_EQ(closest_name("magic", names), "");
  EXPECT_EQ(closest_name("", names), "");  // "gp" is 2 edits away, more than 1
}

TEST(ControllerTable, CliNamesSelectTheKindAndItsCompensator) {
  Scenario s;
  select_controller(s, "smc");
  EXPECT_EQ(s.controller.kind, "smc");
  EXPECT_EQ(controller_kind(s.controller.kind).compensator, CompensatorKind::kNone);
  EXPECT_EQ(controller_name(s), "smc");
  select_controller(s, "smc-oracle");
  EXPECT_EQ(controller_kind(s.controller.kind).compensator, CompensatorKind::kOracle);
  EXPECT_EQ(controller_name(s), "smc-oracle");
  EXPECT_EQ(controller_names(), (std::vector<std::string>{"smc", "smc-gp", "smc-oracle", "p-ff", "pid-ff"}));
  try {
    select_controller(s, "pid");
    FAIL() << "no throw";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "controller.kind");
    EXPECT_NE(std::string(e.what()).find("pid-ff"), std::string::npos) << e.what();  // listed (or suggested)
  }
}

// Files written before controller.kind keep loading: compensator = X reads as the kind.
TEST(ControllerTable, LegacyCompensatorKeyReadsAsTheKind) {
  for (const auto& [legacy, kind] : {std::pair{"none", "smc"}, {"gp", "smc-gp"}, {"oracle", "smc-oracle"}}) {
    Scenario s;
    apply_toml(s, std::string("[controller]\ncompensator = \"") + legacy + "\"\n", "old.toml");
    EXPECT_EQ(s.controller.kind, kind);
  }
  Scenario s;
  EXPECT_THROW(apply_toml(s, "[controller]\ncompensator = \"gp\"\nkind = \"p-ff\"\n", "both.toml"), ConfigError);
}

// The TOML loader locates a mode error at its line, through the table's message.
TEST(ModeTables, LoaderLocatesTheLine) {
  Scenario s;
  try {
    apply_toml(s, "[controller]\nlambda = 30.0\nlabel = \"orcale\"\n", "a.toml");
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "a.toml:3: controller.label = \"orcale\" is not allowed: it must be one of estimate-difference, "
                 "jerk-differentiator, oracle, feedback-error, reference-residual (did you mean \"oracle\"?)");
  }
}

}  // namespace
}  // namespace ehagp
