#pragma once
// A scenario: everything one closed-loop run needs, as plain structs whose
// defaults are the paper's values. Built-in scenarios are compiled in and also
// shipped as files in configs/ (`ehagp config --dump --scenario NAME`).

#include <span>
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
  ControllerParams controller = ControllerParams::paper();  // not ControllerParams{}: the tuned values

  // Every piece's validate(), plus the checks across pieces (the trajectory within the stroke).
  void validate() const;
};

// The built-in scenarios, by name; throws std::invalid_argument listing the names.
Scenario builtin_scenario(const std::string& name);
std::vector<std::string> builtin_scenario_names();

// The controller kinds' names (control/controller_kinds.hpp), in the table's order.
std::vector<std::string> controller_names();
// Sets scenario.controller.kind; throws FieldError (field "controller.kind") on an unknown name.
void select_controller(Scenario& scenario, const std::string& controller_name);
std::string controller_name(const Scenario& scenario);

}  // namespace ehagp
