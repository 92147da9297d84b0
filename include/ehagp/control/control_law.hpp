#pragma once
// The one interface every control law of ehagp has at the tick boundary (issue 21),
// as ros2_control's update() and Drake's discrete update: constructed from its
// parameters (the only call that allocates), then step() once per sample
// (the real-time call: noexcept, allocation-free, deterministic) and reset().
// The laws are the rows of the controller-kind table (controller_kinds.hpp);
// the simulator's oracle reaches a law only through TickInput::oracle_jerk,
// which SimulatedController (ehagp/sim/simulated_controller.hpp) fills for a
// law that asks for it (needs_oracle()); on a rig it stays NaN.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include "ehagp/control/reference_sample.hpp"

namespace ehagp {

// What a law leaves in a diagnostic it does not compute (and TickInput::oracle_jerk off the simulator).
inline constexpr double kNoDiagnostic = std::numeric_limits<double>::quiet_NaN();

// Jitter tolerance of step(), a fraction of Tc. A measured period t_k - t_{k-1}
// within (1 +- kJitterTolerance) Tc is taken as Tc; any other is flagged kFlagJitter
// and, when positive, used as it is (otherwise Tc is used; a non-finite time is
// flagged and taken as t_{k-1} + Tc).
// Why: the differentiator (its Taylor step) and the GP label ((x''_k - x''_{k-1}) / dt)
// integrate over the step, so a late or missed sample (2 Tc) must use its real period;
// but a loop woken by an absolute-time timer samples on the k Tc grid and its time stamps
// carry only the wake-up latency (tens of microseconds, well inside 25% of 1 ms or
// 10 ms), which must not enter the estimates as noise. The simulator's t = k Tc is always
// within the tolerance, so simulated runs integrate over exactly Tc.
inline constexpr double kJitterTolerance = 0.25;

struct TickInput {
  double t = 0.0;  // measured time of the sample, s (any origin; increasing from tick to tick)
  double y = 0.0;  // measured position, m
  // The reference at t streamed by the rig (x_d and its derivatives), or nullopt for the
  // controller's own trajectory. With trajectory.kind = "external" it is needed every
  // tick: a tick without one holds the last sample (zero at first) and is flagged kFlagNoReference.
  std::optional<ReferenceSample> reference = std::nullopt;
  // The simulator's true x''' at the current state with the held input: set only by
  // SimulatedController, and only for a law whose needs_oracle() is true. NaN otherwise.
  double oracle_jerk = kNoDiagnostic;
  // The simulator's d* at the reference (controller.residual = "reference"): the correction with
  // B_hat^-1(x_d''' - f_hat(x_d) - d*) = the true plant's inverse at x_d. Set only by
  // SimulatedController, for a law whose needs_oracle() is true. NaN otherwise.
  double oracle_residual = kNoDiagnostic;
};

// Bits of ControlOutput::flags.
inline constexpr std::uint32_t kFlagSaturated = 1U << 0;    // |u| clipped to u_max_V
inline constexpr std::uint32_t kFlagGpRepair = 1U << 1;     // the GP repaired or rejected a pair
inline constexpr std::uint32_t kFlagNoOracle = 1U << 2;     // oracle requested but not supplied
inline constexpr std::uint32_t kFlagJitter = 1U << 3;       // period outside (1 +- kJitterTolerance) Tc
inline constexpr std::uint32_t kFlagNoReference = 1U << 4;  // external trajectory, no reference this tick
inline constexpr std::uint32_t kFlagBadSample = 1U << 5;    // y not finite: the previous u is held

// What only the sliding-mode laws compute (Algorithm 1). Every other law leaves
// these NaN: log.csv writes them as empty cells, metrics.json as null.
struct SmcDiagnostics {
  double s = kNoDiagnostic;        // sliding variable, eq. (10), m/s^2
  double f_hat = kNoDiagnostic;    // f_hat used in eq. (12) this tick, m/s^3
  double b_hat = kNoDiagnostic;    // b_hat of eq. (12), m/(s^3 V)
  double d_hat = kNoDiagnostic;    // compensator mean, m/s^3
  double sigma_d = kNoDiagnostic;  // compensator std, m/s^3
  double kappa = kNoDiagnostic;    // Algorithm 1 line 12, m/s^3
  double bound = kNoDiagnostic;    // kappa - eta: the bound on |d - d_hat| kappa carries (beta sigma, gain_rule = conformal)
  double phi = kNoDiagnostic;      // boundary layer used this tick, m/s^2
  double label = kNoDiagnostic;    // d observed for the previous tick (line 16), m/s^3
};

struct ControlOutput {
  double u = 0.0;                 // V, applied (after saturation)
  std::array<double, 3> x_hat{};  // the law's estimates of x, x', x'' (its differentiator or observer)
  ReferenceSample ref;            // x_d and its derivatives
  double dt = 0.0;                // period integrated over this tick, s (Tc unless kFlagJitter)
  std::uint32_t flags = 0;
  SmcDiagnostics smc;             // NaN unless the law is a sliding-mode law
};

class Controller {
 public:
  virtual ~Controller() = default;

  // THE REAL-TIME CALL: one tick on the sample. Never throws, never allocates, and
  // the same inputs from the same state give the same output bit for bit.
  // A non-finite y holds the previous u and sets kFlagBadSample.
  virtual ControlOutput step(const TickInput& in) noexcept = 0;
  // Back to the state after construction. Never throws, never allocates.
  virtual void reset() noexcept = 0;
  // True for a law that reads TickInput::oracle_jerk (the simulator-only comparisons).
  virtual bool needs_oracle() const noexcept { return false; }
  virtual double control_period_s() const noexcept = 0;

 protected:  // a law may be moved as itself, never sliced through the interface
  Controller() = default;
  Controller(const Controller&) = default;
  Controller& operator=(const Controller&) = default;
  Controller(Controller&&) = default;
  Controller& operator=(Controller&&) = default;
};

}  // namespace ehagp
