#pragma once
// The options every command that needs a scenario shares:
// --scenario NAME | --config FILE, then --set section.key=value (in order).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "ehagp/io/file_roles.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp::cli {

struct ScenarioOptions {
  std::string scenario;
  std::string config;
  std::vector<std::string> sets;

  void add_to(CLI::App& cmd, const std::string& default_scenario);
  // Built-in or file scenario with the overrides applied; throws ConfigError.
  Scenario resolve() const;
  // The files the resolved scenario was read from: --config and trajectory.file.
  std::vector<RolePath> inputs(const Scenario& resolved) const;
};

}  // namespace ehagp::cli
