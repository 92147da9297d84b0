#include "ehagp/scenario/simulation_check.hpp"

#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/plant_stepper.hpp"

namespace ehagp {

void validate_for_simulation(const Scenario& scenario) {
  scenario.validate();
  if (scenario.trajectory.kind == TrajectoryKind::kExternal) {
    std::string simulable;
    for (const auto& entry : mode_names(TrajectoryKind{})) {
      if (entry.value != TrajectoryKind::kExternal) simulable += (simulable.empty() ? "" : ", ") + std::string(entry.name);
    }
    throw FieldError("trajectory.kind", "external", simulable,
                     "trajectory.kind = \"external\" is not allowed in a simulation (run, compare, sweep, tune): "
                     "a rig streams that reference; it must be one of " + simulable);
  }
  const EhaPlant plant(scenario.plant);
  const PlantStepper stepper(plant, scenario.simulation);  // throws for a valve lag too fast for the plant rate
}

}  // namespace ehagp
