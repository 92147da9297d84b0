#pragma once
// Everything a closed-loop simulation of a scenario will refuse, checked
// before anything runs or is written: Scenario::validate(), then what only the
// simulation rejects -- trajectory.kind = "external" (a rig streams that
// reference) and a valve lag too fast for RK4 at simulation.sim_rate_hz (the
// plant stepper's own check, run by building the stepper). `ehagp config`,
// `run`, `compare` and `tune` call it, so a setting that config calls valid
// runs, and a run refused late never replaces the previous run's config.toml.

#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

// Throws std::invalid_argument (a FieldError for trajectory.kind) naming the field and what is allowed.
void validate_for_simulation(const Scenario& scenario);

}  // namespace ehagp
