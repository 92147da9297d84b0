#pragma once
// Open-loop replay of a recorded voltage: u(t) held from each sample's time to
// the next, the plant integrated on the sim_rate grid (steps split at the
// voltage's change points so the hold is exact), one row per plant step.
// Streams both ways: memory does not grow with the length of the recording.

#include <atomic>
#include <cstdint>
#include <functional>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/simulation_params.hpp"

namespace ehagp {

struct VoltageSample {
  double t = 0.0;  // s
  double u = 0.0;  // V
};

class VoltageSource {
 public:
  virtual ~VoltageSource() = default;
  // Next sample in time order; false at the end. Throws std::runtime_error on a bad row.
  virtual bool next(VoltageSample& out) = 0;
};

struct OpenLoopRow {
  double t = 0.0;
  State x{0.0, 0.0, 0.0};
  double u = 0.0;              // V, held input at t
  double load_pressure = 0.0;  // Pa
  double spool = 0.0;          // m
};

struct OpenLoopSummary {
  std::uint64_t rows = 0;
  std::uint64_t sqrt_clamps = 0;
  bool interrupted = false;  // *stop became true; the rows sent so far are every step done
};

// Starts from x = 0 at the first sample's time and ends at the last sample's
// time, or when *stop becomes true (checked before every plant step).
// Throws std::runtime_error for an empty source, a time that does not increase,
// or a time beyond +-1e9 s (where t + h would round back to t).
OpenLoopSummary replay_open_loop(const EhaPlant& plant, const SimulationParams& sim, VoltageSource& source,
                                 const std::function<void(const OpenLoopRow&)>& sink,
                                 const std::atomic<bool>* stop = nullptr);

}  // namespace ehagp
