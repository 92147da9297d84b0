#pragma once
// What one closed-loop run leaves behind: one row per controller tick (streamed
// to a TickSink as it is made, tick_sink.hpp; the row and its schema are
// record/tick_record.hpp) and how the run ended.

#include <cstdint>
#include <string>
#include <vector>

#include "ehagp/record/tick_record.hpp"

namespace ehagp {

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
