#pragma once
// The one table of controller kinds: each row's name (controller.kind, --controller,
// compare's columns, sweeps' controllers = [...], tune --controller, Python,
// `ehagp schema --json`, the figure scripts), what it is, which fields it reads, and
// how it is made. Adding a kind: its law (a Controller: one header, one source in
// src/control), its section in ControllerParams (controller_params.hpp), its row in
// src/control/controller_kinds.cpp; docs/architecture.md lists the files.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "ehagp/control/control_law.hpp"
#include "ehagp/control/controller_modes.hpp"
#include "ehagp/control/controller_params.hpp"
#include "ehagp/control/trajectory.hpp"

namespace ehagp {

// Whether the law may read the simulator's true jerk (TickInput::oracle_jerk).
enum class OracleAccess {
  kNone,       // a rig: a kind or setting that needs the oracle is refused
  kSimulator,  // the simulator (SimulatedController)
};

struct ControllerKind {
  std::string_view name;
  std::string_view label;  // in tables and figure legends
  std::string_view color;  // in figures (a matplotlib color)
  std::string_view description;
  std::string_view reads;  // the scenario sections and fields the law reads
  bool simulator_only;     // needs the simulator's oracle
  bool sliding_mode;       // a row of SmcController (Algorithm 1)
  CompensatorKind compensator;  // the d_hat of eq. (12) (none for laws without one)
  ServoParams ControllerParams::*servo;  // the servo loops' section (nullptr for the other laws)
  std::unique_ptr<Controller> (*make)(const ControllerParams&, const TrajectoryParams&, double control_period_s,
                                      OracleAccess);
};

// The rows, in the order of compare's default and the reports.
std::span<const ControllerKind> controller_kinds() noexcept;
// The rows' names, in order.
std::vector<std::string_view> controller_kind_names();
// The row named name; throws FieldError("controller.kind", ...) listing the names (did you mean).
const ControllerKind& controller_kind(std::string_view name);
// The compare default: every kind that is not simulator-only, in table order.
std::vector<std::string_view> default_compare_kinds();

// The law of params.kind. Throws std::invalid_argument (FieldError) for invalid parameters,
// a non-positive period, or (access = kNone) a kind or setting that needs the oracle.
std::unique_ptr<Controller> make_controller(const ControllerParams& params, const TrajectoryParams& trajectory,
                                            double control_period_s, OracleAccess access = OracleAccess::kNone);

}  // namespace ehagp
