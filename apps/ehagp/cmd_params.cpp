// `ehagp params [--json]`: derived numbers a user wants before tuning.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace {

struct ParamsOptions {
  ScenarioOptions scenario;
  bool json = false;
};

int params(const ParamsOptions& o) {
  const Scenario s = o.scenario.resolve();
  const DerivedQuantities q = derived_quantities(s.plant);
  const std::pair<const char*, double> rows[] = {
      {"a0", q.a.a0},
      {"a1", q.a.a1},
      {"a2", q.a.a2},
      {"omega_h_hz", q.omega_h_hz},
      {"b_at_rest_left", q.b_at_rest_left},
      {"b_at_rest_right", q.b_at_rest_right},
  };
  if (o.json) {
    nlohmann::ordered_json j;  // a non-finite number is written as null
    for (const auto& [name, value] : rows) j[name] = value;
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  const char* units[] = {"1/s^3", "1/s^2", "1/s", "Hz", "m/(s^3 V)", "m/(s^3 V)"};
  std::cout << "plant of scenario " << s.name << " (eqs. 2a-2c, 3)\n";
  for (std::size_t i = 0; i < std::size(rows); ++i) {
    std::cout << "  " << std::left << std::setw(16) << rows[i].first << " " << std::right << std::setw(14)
              << significant(rows[i].second, 6) << "  " << units[i] << "\n";
  }
  std::cout << "  control Nyquist  " << std::setw(14) << significant(s.simulation.control_rate_hz / 2.0, 6)
            << "  Hz (control_rate_hz / 2)\n";
  return kExitOk;
}

}  // namespace

void add_params_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ParamsOptions>();
  CLI::App* cmd = app.add_subcommand("params", "print a0, a1, a2, the hydraulic frequency and the input gain at rest");
  opts->scenario.add_to(*cmd, "cobem2019");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([opts, &action] { action = [opts] { return params(*opts); }; });
}

}  // namespace ehagp::cli
