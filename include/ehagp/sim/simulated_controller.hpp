#pragma once
// The controller as the simulator runs it: SmcController plus the simulator's
// oracle, the true x''' at the current state with the held input, which only a
// simulation has. It allows the oracle compensator and the oracle GP label
// (comparisons only); a rig uses SmcController, which rejects both.

#include "ehagp/control/controller.hpp"

namespace ehagp {

class SimulatedController final : public SmcController {
 public:
  // As SmcController's constructor, the oracle allowed. Throws std::invalid_argument
  // also for trajectory.kind = "external" (a simulation has no rig streaming the reference).
  SimulatedController(const ControllerParams& params, const TrajectoryParams& trajectory, double control_period_s);

  // One tick with the true jerk (NaN if unknown: an oracle then flags kFlagNoOracle).
  // Never throws, never allocates.
  ControlOutput step(const TickInput& in, double oracle_jerk) noexcept { return step_with_oracle(in, oracle_jerk); }
};

}  // namespace ehagp
