#pragma once
// A scenario: everything one closed-loop run needs, as plain structs whose
// defaults are the paper's values. Built-in scenarios are compiled in and also
// shipped as files in configs/ (`ehagp config --dump --scenario NAME`).

#include <string>
#include <vector>

#include "ehagp/control/controller.hpp"
#include "ehagp/control/trajectory.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "ehagp/sim/sensor.hpp"
#include "ehagp/sim/simulation_params.hpp"

namespace ehagp {

struct Scenario {
  std::string name = "custom";
  std::string description;
  EhaParams plant;              // the true plant
  SimulationParams simulation;
  SensorParams sensor;
  TrajectoryParams trajectory;
  ControllerParams controller;

  // Every piece's validate(), plus the checks across pieces (the trajectory within the stroke).
  void validate() const;
};

// The built-in scenarios, by name; throws std::invalid_argument listing the names.
Scenario builtin_scenario(const std::string& name);
std::vector<std::string> builtin_scenario_names();

// The controller names of the CLI: "smc" (none), "smc-gp" (gp), "smc-oracle" (oracle).
std::vector<std::string> controller_names();
// Sets scenario.controller.compensator (and the label rule the name implies); throws on an unknown name.
void select_controller(Scenario& scenario, const std::string& controller_name);
std::string controller_name(const Scenario& scenario);

}  // namespace ehagp
