#pragma once
// What one closed-loop run leaves behind: one row per controller tick (streamed
// to a TickSink as it is made, tick_sink.hpp) and how the run ended.

#include <cstdint>
#include <string>
#include <vector>

#include "ehagp/control/controller.hpp"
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

struct RunStatus {
  bool diverged = false;
  double diverged_time_s = 0.0;
  std::string diverged_reason;  // e.g. "|x| = 3.2 m > divergence.max_abs_position_m = 2"
  bool interrupted = false;     // stopped by a signal; the record holds every tick done
  std::uint64_t sqrt_clamps = 0;
  std::uint64_t gp_repairs = 0;  // ticks whose GP pair was repaired or rejected
  std::uint64_t saturations = 0;
  double wall_time_s = 0.0;
};

// A run kept whole in memory.
struct RunRecord {
  std::vector<TickRecord> ticks;
  RunStatus status;
};

}  // namespace ehagp
