#pragma once
// The multi-rate loop, the only place where plant and controller meet
// (DESIGN.md, "One controller tick"): sample y, controller step, hold u for
// m plant steps, record. The controller is never called inside integrator stages.

#include <atomic>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/run_record.hpp"
#include "ehagp/sim/sensor.hpp"
#include "ehagp/sim/simulated_controller.hpp"
#include "ehagp/sim/simulation_params.hpp"
#include "ehagp/sim/tick_sink.hpp"

namespace ehagp {

// Runs from x = 0 at t = 0 to duration_s (both ends recorded), or until a
// divergence bound is crossed (that tick is the last row), or until *stop
// becomes true (checked before every tick), sending each row to sink.
RunStatus run_closed_loop(const EhaPlant& plant, const SimulationParams& sim, const SensorParams& sensor,
                          SimulatedController& controller, TickSink& sink, const std::atomic<bool>* stop = nullptr);

// The same run kept whole in memory.
RunRecord run_closed_loop(const EhaPlant& plant, const SimulationParams& sim, const SensorParams& sensor,
                          SimulatedController& controller, const std::atomic<bool>* stop = nullptr);

}  // namespace ehagp
