// `ehagp config --dump`: the full effective configuration as TOML.

#include <iostream>

#include "command.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/simulation_check.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace {

struct ConfigOptions {
  ScenarioOptions scenario;
  bool dump = false;
};

int config(const ConfigOptions& o) {
  const Scenario s = o.scenario.resolve();
  validate_for_simulation(s);  // what run refuses, config refuses: an invalid override is reported, not dumped
  if (o.dump) {
    std::cout << dump_scenario_toml(s);
  } else {
    std::cout << "scenario " << s.name << " is valid; use --dump to print it as TOML\n";
  }
  return kExitOk;
}

}  // namespace

void add_config_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ConfigOptions>();
  CLI::App* cmd = app.add_subcommand("config", "check a configuration, or print it in full as TOML");
  opts->scenario.add_to(*cmd, "cobem2019");
  cmd->add_flag("--dump", opts->dump, "print the full effective configuration as TOML");
  cmd->callback([opts, &action] { action = [opts] { return config(*opts); }; });
}

}  // namespace ehagp::cli
