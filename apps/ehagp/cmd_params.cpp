// `ehagp params [--json]`: derived numbers a user wants before tuning.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/envelope_check.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace {

struct ParamsOptions {
  ScenarioOptions scenario;
  bool json = false;
};

int params(const ParamsOptions& o) {
  const Scenario s = o.scenario.resolve();
  const DerivedQuantities q = derived_quantities(s.plant, amplifier_limit_V(s.controller));
  const bool assumed = amplifier_limit_assumed(s.controller);
  if (o.json) {
    nlohmann::ordered_json j;  // a non-finite number is written as null
    nlohmann::ordered_json units;
    visit_derived_quantities(q, [&](const char* name, double value, const char* unit) {
      j[name] = value;
      units[name] = unit;
    });
    j["units"] = units;
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::cout << "plant of scenario " << s.name << " (eqs. 2a-2c, 3); the envelope at u_max_V = +-"
            << significant(q.envelope.u_max_V, 6) << " V"
            << (assumed ? " (controller.u_max_V = 0 sets no limit: a real amplifier's assumed, docs/envelope.md)" : "")
            << "\n";
  visit_derived_quantities(q, [](const char* name, double value, const char* unit) {
    std::cout << "  " << std::left << std::setw(16) << name << " " << std::right << std::setw(14)
              << significant(value, 6) << "  " << unit << "\n";
  });
  std::cout << "  control Nyquist  " << std::setw(14) << significant(s.simulation.control_rate_hz / 2.0, 6)
            << "  Hz (control_rate_hz / 2)\n";
  return kExitOk;
}

}  // namespace

void add_params_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ParamsOptions>();
  CLI::App* cmd = app.add_subcommand("params", "print a0, a1, a2, the hydraulic mode, the input gain at rest and the envelope (v_max, a_max, A_max per frequency)");
  opts->scenario.add_to(*cmd, "cobem2019");
  cmd->add_flag("--json", opts->json, "print one JSON object: the numbers, then \"units\": {name: unit}");
  cmd->callback([opts, &action] { action = [opts] { return params(*opts); }; });
}

}  // namespace ehagp::cli
