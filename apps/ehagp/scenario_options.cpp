#include "scenario_options.hpp"

#include "ehagp/io/config_file.hpp"

namespace ehagp::cli {

void ScenarioOptions::add_to(CLI::App& cmd, const std::string& default_scenario) {
  scenario = default_scenario;
  std::string names;
  for (const auto& n : builtin_scenario_names()) names += (names.empty() ? "" : ", ") + n;
  auto* s = cmd.add_option("--scenario", scenario, "built-in scenario: " + names)->capture_default_str();
  auto* c = cmd.add_option("--config", config, "scenario file (TOML), applied over the paper's defaults");
  s->excludes(c);
  c->excludes(s);
  cmd.add_option("--set", sets, "override one field, section.key=value (repeatable)");
}

Scenario ScenarioOptions::resolve() const {
  Scenario s;
  if (!config.empty()) {
    s = load_scenario_file(config, Scenario{});
  } else {
    try {
      s = builtin_scenario(scenario);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("--scenario: ") + e.what());
    }
  }
  apply_overrides(s, sets);
  return s;
}

std::vector<RolePath> ScenarioOptions::inputs(const Scenario& resolved) const {
  return {{config, "--config"}, {resolved.trajectory.file, "trajectory.file"}};
}

}  // namespace ehagp::cli
