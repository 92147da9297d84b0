#include "ehagp/sim/open_loop.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ehagp/sim/divergence.hpp"
#include "ehagp/sim/plant_stepper.hpp"

namespace ehagp {
namespace {

// Beyond this the plant step is lost in the rounding of t (t + h == t) and the
// time grid cannot advance; 1e9 s keeps h = 1e-6 s resolvable.
constexpr double kMaxAbsTime_s = 1e9;

void check_time(double t) {
  if (!(std::abs(t) <= kMaxAbsTime_s)) {
    std::ostringstream os;
    os.precision(17);
    os << "t = " << t << " s is not allowed: times must be within +-" << kMaxAbsTime_s
       << " s, where the plant step stays resolvable";
    throw std::runtime_error(os.str());
  }
}

}  // namespace

OpenLoopSummary replay_open_loop(const EhaPlant& plant, const SimulationParams& sim, VoltageSource& source,
                                 const std::function<void(const OpenLoopRow&)>& sink,
                                 const std::atomic<bool>* stop, const OpenLoopOptions& options) {
  sim.validate();
  if (!(options.hold_gain_V_m >= 0.0 && std::isfinite(options.hold_gain_V_m))) {
    throw std::invalid_argument("hold gain = " + std::to_string(options.hold_gain_V_m) +
                                " V/m is not allowed: it must be finite and >= 0 (0 = open loop)");
  }
  if (!std::isfinite(options.hold_position_m)) throw std::invalid_argument("hold position must be finite");
  PositionSensor sensor(options.sensor, sim.substeps());
  VoltageSample current;
  if (!source.next(current)) throw std::runtime_error("the voltage input has no data rows: it needs at least one");
  check_time(current.t);
  VoltageSample next;
  bool has_next = source.next(next);
  double t_end = current.t;

  PlantStepper stepper(plant, sim);
  PlantDiagnostics diag;
  OpenLoopSummary summary;
  State x = State::Zero();
  const double t0 = current.t;
  const double h = sim.plant_step_s();
  if (!(t0 + h > t0)) throw std::runtime_error("t = " + std::to_string(t0) + " s is too large: t + h rounds to t");
  double hold = 0.0;  // the P loop's share of u over the coming step, V
  const auto applied = [&] { return options.hold_gain_V_m > 0.0 ? current.u + hold : current.u; };
  const auto emit = [&](double t) {
    const double y = sensor.measure(x[0]);
    if (options.hold_gain_V_m > 0.0) hold = -options.hold_gain_V_m * (y - options.hold_position_m);
    sink(OpenLoopRow{t, x, applied(), plant.load_pressure(x), plant.spool_position(stepper.valve_voltage(applied())), y});
    ++summary.rows;
  };
  const auto take_next = [&]() {
    if (!(next.t > current.t)) {
      std::ostringstream os;
      os.precision(17);
      os << "time must increase: t = " << next.t << " s follows t = " << current.t << " s";
      throw std::runtime_error(os.str());
    }
    check_time(next.t);
    current = next;
    t_end = current.t;
    has_next = source.next(next);
  };
  if (has_next) {
    check_time(next.t);
    t_end = next.t;
  }

  emit(t0);
  double t = t0;
  for (std::uint64_t j = 1;; ++j) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      summary.interrupted = true;
      break;
    }
    const double t_step_end = t0 + static_cast<double>(j) * h;
    // Take in every change point before the end of this step (reading ahead as needed), each
    // snapped to the grid time or to t when within snap of it: a change point on the grid end is
    // taken in also when the text of its time rounds a few ulps past t0 + j h (8.0045 s vs
    // 16009 x 5e-4 s), else its row would show the old u, and no ulp-long step is integrated.
    const double snap = 1e-9 * h + 8.0 * std::numeric_limits<double>::epsilon() * std::abs(t_step_end);
    while (has_next && next.t < t_step_end + snap) {
      const double t_change = next.t > t_step_end - snap ? t_step_end : next.t;
      if (t_change > t + snap) {
        stepper.advance(x, t, t_change - t, applied(), diag);
        t = t_change;
      }
      take_next();
      if (has_next) t_end = std::max(t_end, next.t);
    }
    if (t_step_end > t_end + snap) break;
    if (t_step_end > t) stepper.advance(x, t, t_step_end - t, applied(), diag);
    t = t_step_end;
    emit(t);
    summary.diverged_reason = divergence_reason(x, applied(), sim.divergence);
    if (!summary.diverged_reason.empty()) {
      summary.diverged = true;
      summary.diverged_time_s = t;
      break;
    }
  }
  summary.sqrt_clamps = diag.sqrt_clamps;
  return summary;
}

}  // namespace ehagp
