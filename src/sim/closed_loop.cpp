#include "ehagp/sim/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "ehagp/sim/plant_stepper.hpp"

namespace ehagp {
namespace {

// The parts streamed into one message, numbers with 6 significant digits.
template <class... Parts>
std::string message(const Parts&... parts) {
  std::ostringstream os;
  os.precision(6);
  (os << ... << parts);
  return os.str();
}

// Returns an empty string while the run is inside the bounds, else why not.
// Called twice per tick: nothing is formatted (no stream built) unless a bound is crossed.
std::string divergence_reason(const State& x, double u, const DivergenceBounds& b) {
  if (!x.allFinite()) return message("non-finite state [", x[0], ", ", x[1], ", ", x[2], "]");
  if (!std::isfinite(u)) return message("non-finite control u = ", u);
  if (std::abs(x[0]) > b.max_abs_position_m) {
    return message("|x| = ", std::abs(x[0]), " m > divergence.max_abs_position_m = ", b.max_abs_position_m);
  }
  if (std::abs(x[1]) > b.max_abs_velocity_m_s) {
    return message("|x'| = ", std::abs(x[1]), " m/s > divergence.max_abs_velocity_m_s = ", b.max_abs_velocity_m_s);
  }
  if (std::abs(u) > b.max_abs_u_V) return message("|u| = ", std::abs(u), " V > divergence.max_abs_u_V = ", b.max_abs_u_V);
  return {};
}

}  // namespace

RunStatus run_closed_loop(const EhaPlant& plant, const SimulationParams& sim, const SensorParams& sensor_params,
                          SimulatedController& controller, TickSink& sink, const std::atomic<bool>* stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  sim.validate();
  const double tc = sim.control_period_s();
  const std::size_t ticks = sim.tick_count();
  const double b_hat = controller.b_hat();

  RunStatus status;
  PositionSensor sensor(sensor_params);
  PlantStepper stepper(plant, sim);
  PlantDiagnostics diag;
  State x = State::Zero();
  double u_held = 0.0;

  for (std::size_t k = 0; k < ticks; ++k) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      status.interrupted = true;
      break;
    }
    const double t = static_cast<double>(k) * tc;
    TickRecord row;
    row.t = t;
    row.x = x;
    // 1-5: sample, controller tick (differentiator, s, GP, control law).
    row.control = controller.step({t, sensor.measure(x[0])}, plant.jerk(x, stepper.valve_voltage(u_held)));
    const double u = row.control.u;
    // eq. (11) at the applied u (at the lagged valve voltage when the spool lags)
    row.d_true = plant.disturbance(x, stepper.valve_voltage(u), row.control.f_hat, b_hat);
    row.flags = row.control.flags;
    if ((row.flags & kFlagGpRepair) != 0U) ++status.gp_repairs;
    if ((row.flags & kFlagSaturated) != 0U) ++status.saturations;

    std::string reason = divergence_reason(x, u, sim.divergence);
    if (reason.empty() && k + 1 < ticks) {
      // 6: hold u over m plant steps.
      const std::uint64_t clamps_before = diag.sqrt_clamps;
      stepper.advance(x, t, tc, u, diag);
      if (diag.sqrt_clamps != clamps_before) row.flags |= kFlagSqrtClamp;
      reason = divergence_reason(x, u, sim.divergence);
      if (!reason.empty()) {
        status.diverged_time_s = t + tc;
      }
    } else if (!reason.empty()) {
      status.diverged_time_s = t;
    }
    u_held = u;
    if (!reason.empty()) {
      row.flags |= kFlagDiverged;
      status.diverged = true;
      status.diverged_reason = reason;
      sink.on_tick(row);  // 7: the last row is kept
      break;
    }
    sink.on_tick(row);  // 7: record
  }
  status.sqrt_clamps = diag.sqrt_clamps;
  status.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return status;
}

RunRecord run_closed_loop(const EhaPlant& plant, const SimulationParams& sim, const SensorParams& sensor,
                          SimulatedController& controller, const std::atomic<bool>* stop) {
  sim.validate();
  RunRecord rec;
  TickRecorder recorder(rec.ticks, sim.tick_count());
  rec.status = run_closed_loop(plant, sim, sensor, controller, recorder, stop);
  return rec;
}

}  // namespace ehagp
