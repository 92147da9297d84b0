#pragma once
// A controller kind as the simulator runs it: the law of params.kind
// (controller_kinds.hpp) with the simulator's oracle, the true x''' at the current
// state with the held input, which only a simulation has. It supplies that jerk to a
// law that asks for it (Controller::needs_oracle: the oracle compensator or label),
// so the oracle comparisons are the same law fed the truth; a rig makes its law with
// make_controller, which refuses them.

#include <memory>

#include "ehagp/control/controller_kinds.hpp"

namespace ehagp {

class SimulatedController final {
 public:
  // The law of params.kind, the oracle allowed. Throws std::invalid_argument as
  // make_controller, and for trajectory.kind = "external" (a simulation has no rig
  // streaming the reference).
  SimulatedController(const ControllerParams& params, const TrajectoryParams& trajectory, double control_period_s);

  // One tick with the true jerk (NaN if unknown: an oracle then flags kFlagNoOracle).
  // Never throws, never allocates.
  ControlOutput step(const TickInput& in, double oracle_jerk) noexcept {
    TickInput with = in;
    if (law_->needs_oracle()) with.oracle_jerk = oracle_jerk;
    return law_->step(with);
  }
  void reset() noexcept { law_->reset(); }
  Controller& law() noexcept { return *law_; }
  const Controller& law() const noexcept { return *law_; }

 private:
  std::unique_ptr<Controller> law_;
};

}  // namespace ehagp
