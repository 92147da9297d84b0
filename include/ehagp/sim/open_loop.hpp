#pragma once
// Open-loop replay of a recorded voltage: u(t) held from each sample's time to
// the next, the plant integrated on the sim_rate grid (steps split at the
// voltage's change points so the hold is exact), one row per plant step.
// Streams both ways: memory does not grow with the length of the recording.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/sensor.hpp"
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
  double y = 0.0;              // m, the sensor's measurement of x at t
};

// What the replay adds to the recorded voltage. By default nothing: u is the
// recording and y = x. A position hold is the weak P loop a rig runs during an
// identification experiment so the rod stays in its stroke:
//   u(t) = u_recorded(t) - hold_gain_V_m (y(t_j) - hold_position_m), updated every plant step t_j.
struct OpenLoopOptions {
  SensorParams sensor;          // y of every row; its delay counts controller ticks (sim.substeps() rows each)
  double hold_gain_V_m = 0.0;   // P gain, V/m, >= 0; 0 = open loop
  double hold_position_m = 0.0;  // the position held, m
};

struct OpenLoopSummary {
  std::uint64_t rows = 0;
  std::uint64_t sqrt_clamps = 0;
  bool interrupted = false;  // *stop became true; the rows sent so far are every step done
  bool diverged = false;     // a [divergence] bound was crossed (sim/divergence.hpp); that row was the last
  double diverged_time_s = 0.0;
  std::string diverged_reason;
};

// Starts from x = 0 at the first sample's time and ends at the last sample's
// time, when a state is non-finite or beyond the [divergence] bounds (like the
// closed loop), or when *stop becomes true (checked before every plant step).
// A change point within 1e-9 h of a grid time is taken at that grid time, so
// times one ulp off the grid (decimal text) never make a step of 1e-18 s.
// Throws std::runtime_error for an empty source, a time that does not increase,
// or a time beyond +-1e9 s (where t + h would round back to t); std::invalid_argument
// for bad options (a negative or non-finite gain, a bad sensor).
OpenLoopSummary replay_open_loop(const EhaPlant& plant, const SimulationParams& sim, VoltageSource& source,
                                 const std::function<void(const OpenLoopRow&)>& sink,
                                 const std::atomic<bool>* stop = nullptr, const OpenLoopOptions& options = {});

}  // namespace ehagp
