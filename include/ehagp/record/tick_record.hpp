#pragma once
// One row per controller tick, and its schema (a column of log.csv each): what
// the closed loop (sim/) streams to its sinks and what a rig controller process
// logs (examples/rig_loop.cpp), so it lives below both, beside the log writer.

#include <cstdint>

#include "ehagp/common/field_spec.hpp"
#include "ehagp/control/control_law.hpp"
#include "ehagp/plant/state.hpp"

namespace ehagp {

inline constexpr std::uint32_t kFlagSqrtClamp = 1U << 8;  // the plant clamped sqrt(Ps - sgn PL) this tick
inline constexpr std::uint32_t kFlagDiverged = 1U << 9;   // this tick crossed a divergence bound

struct TickRecord {
  double t = 0.0;       // s
  State x{0.0, 0.0, 0.0};  // true state at t
  ControlOutput control;   // the controller's output and internals at t
  double d_true = 0.0;     // true d of eq. (11) at (x, u) with the controller's f_hat, b_hat
  std::uint32_t flags = 0;  // controller flags | plant flags
};

// The schema of one log row (a column of log.csv each): v(const FieldSpec&,
// value) for every column in order, value a double, or the flags as
// std::uint32_t last. The log writer, its header, log.schema.json, the log
// reader's checks and tools/plot_figures.py all walk this list. Allocation-free
// (the per-tick writer calls it). Adding a column: one line here.
template <class Visitor>
void visit_log_row(const TickRecord& r, Visitor&& v) {
  const ControlOutput& c = r.control;
  v(FieldSpec{.name = "t", .unit = "s", .doc = "time of the tick"}, r.t);
  v(FieldSpec{.name = "x", .unit = "m", .doc = "true position"}, r.x[0]);
  v(FieldSpec{.name = "xdot", .unit = "m/s", .doc = "true velocity"}, r.x[1]);
  v(FieldSpec{.name = "xddot", .unit = "m/s^2", .doc = "true acceleration"}, r.x[2]);
  v(FieldSpec{.name = "x_hat", .unit = "m", .doc = "differentiator estimate of x"}, c.x_hat[0]);
  v(FieldSpec{.name = "xdot_hat", .unit = "m/s", .doc = "differentiator estimate of x'"}, c.x_hat[1]);
  v(FieldSpec{.name = "xddot_hat", .unit = "m/s^2", .doc = "differentiator estimate of x''"}, c.x_hat[2]);
  v(FieldSpec{.name = "xd", .unit = "m", .doc = "reference position x_d"}, c.ref.position);
  v(FieldSpec{.name = "xd_dot", .unit = "m/s", .doc = "reference velocity x_d'"}, c.ref.velocity);
  v(FieldSpec{.name = "xd_ddot", .unit = "m/s^2", .doc = "reference acceleration x_d''"}, c.ref.acceleration);
  v(FieldSpec{.name = "xd_dddot", .unit = "m/s^3", .doc = "reference jerk x_d'''"}, c.ref.jerk);
  v(FieldSpec{.name = "e", .unit = "m", .doc = "tracking error x - x_d (true position)"}, r.x[0] - c.ref.position);
  v(FieldSpec{.name = "s", .unit = "m/s^2", .doc = "sliding variable, eq. (10); empty for a law without one"}, c.smc.s);
  v(FieldSpec{.name = "u", .unit = "V", .doc = "control voltage applied (after saturation)"}, c.u);
  v(FieldSpec{.name = "d_hat", .unit = "m/s^3", .doc = "compensator mean; empty for a law without one"}, c.smc.d_hat);
  v(FieldSpec{.name = "sigma_d", .unit = "m/s^3", .doc = "compensator standard deviation; empty for a law without one"}, c.smc.sigma_d);
  v(FieldSpec{.name = "d_true", .unit = "m/s^3", .doc = "true d of eq. (11) at (x, u); empty for a law without f_hat, b_hat"}, r.d_true);
  v(FieldSpec{.name = "label", .unit = "m/s^3",
              .doc = "d observed over the previous period (Algorithm 1 line 16); empty on row 0"},
    c.smc.label);
  v(FieldSpec{.name = "kappa", .unit = "m/s^3", .doc = "switching gain, Algorithm 1 line 12; empty for a law without one"}, c.smc.kappa);
  v(FieldSpec{.name = "phi", .unit = "m/s^2", .doc = "boundary layer used this tick; empty for a law without one"}, c.smc.phi);
  v(FieldSpec{.name = "flags", .unit = "1", .format = FieldFormat::kCount,
              .doc = "bits: 1 saturated, 2 GP repair, 4 no oracle, 8 jitter, 16 no reference, 32 bad sample, 256 sqrt clamp, 512 diverged"},
    r.flags);
}

}  // namespace ehagp
