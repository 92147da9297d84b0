#pragma once
// One closed-loop run of a scenario: builds the plant, the controller and the
// loop from the structs, runs, and computes the metrics. The building block of
// `run`, `compare`, `reproduce` and sweeps.

#include <atomic>

#include "ehagp/scenario/metrics.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sim/run_record.hpp"
#include "ehagp/sim/tick_sink.hpp"

namespace ehagp {

// Validates the scenario (std::invalid_argument) and runs it, sending every
// row to `rows` (a LogCsvWriter, or nullptr) and keeping only the metrics in
// memory: constant memory for a run of any length.
Metrics stream_scenario(const Scenario& scenario, TickSink* rows, const std::atomic<bool>* stop = nullptr);

struct ScenarioRun {
  RunRecord record;
  Metrics metrics;
};

// The same, keeping every row in memory.
ScenarioRun run_scenario(const Scenario& scenario, const std::atomic<bool>* stop = nullptr);

}  // namespace ehagp
