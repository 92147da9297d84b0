#include "ehagp/scenario/envelope_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ehagp/common/text.hpp"

namespace ehagp {
namespace {

// demand / limit, 0 when nothing is demanded (even of a zero limit), +inf for a demand on a zero limit.
double share(double demand, double limit) {
  if (demand <= 0.0) return 0.0;
  return limit > 0.0 ? demand / limit : std::numeric_limits<double>::infinity();
}

}  // namespace

bool amplifier_limit_assumed(const ControllerParams& controller) noexcept { return !(controller.smc.u_max_V > 0.0); }

double amplifier_limit_V(const ControllerParams& controller) noexcept {
  return amplifier_limit_assumed(controller) ? kAssumedAmplifierLimitV : controller.smc.u_max_V;
}

Envelope scenario_envelope(const Scenario& scenario) {
  return actuator_envelope(scenario.plant, amplifier_limit_V(scenario.controller));
}

EnvelopeCheck check_reference(const Scenario& scenario) {
  scenario.validate();
  ReferenceDemand demand;
  const double tc = scenario.simulation.control_period_s();
  const std::uint64_t ticks = std::min<std::uint64_t>(scenario.simulation.tick_count(), kEnvelopeCheckTicks);
  if (scenario.trajectory.kind != TrajectoryKind::kExternal) {
    const Trajectory reference(scenario.trajectory);
    for (std::uint64_t k = 0; k < ticks; ++k) demand.add(reference(static_cast<double>(k) * tc));
  }
  const double span = demand.samples > 0 ? static_cast<double>(demand.samples - 1) * tc : 0.0;
  return compare_to_envelope(scenario_envelope(scenario), amplifier_limit_assumed(scenario.controller), demand, span);
}

EnvelopeCheck compare_to_envelope(const Envelope& e, bool limit_assumed, const ReferenceDemand& demand,
                                  double checked_s) {
  EnvelopeCheck c;
  c.envelope = e;
  c.limit_assumed = limit_assumed;
  c.known = demand.samples > 0;
  c.checked_s = checked_s;
  c.demand = demand;
  if (!c.known) {
    c.ratio = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  c.speed_ratio_extend = share(c.demand.peak_speed_extend_m_s, c.envelope.v_max_extend_m_s);
  c.speed_ratio_retract = share(c.demand.peak_speed_retract_m_s, c.envelope.v_max_retract_m_s);
  c.acceleration_ratio = share(c.demand.peak_abs_acceleration_m_s2, c.envelope.a_max_m_s2);
  c.ratio = std::max({c.speed_ratio_extend, c.speed_ratio_retract, c.acceleration_ratio});
  return c;
}

std::string envelope_warning(const EnvelopeCheck& c) {
  if (!c.known || !(c.ratio > 1.0)) return {};
  std::string parts;
  const auto add = [&](double ratio, const std::string& what) {
    if (ratio > 1.0) parts += (parts.empty() ? "" : "; ") + what + " (" + significant(ratio, 3) + "x)";
  };
  add(c.speed_ratio_extend, "peak speed extending " + significant(1e3 * c.demand.peak_speed_extend_m_s, 3) +
                                " mm/s > v_max " + significant(1e3 * c.envelope.v_max_extend_m_s, 3) + " mm/s");
  add(c.speed_ratio_retract, "peak speed retracting " + significant(1e3 * c.demand.peak_speed_retract_m_s, 3) +
                                 " mm/s > v_max " + significant(1e3 * c.envelope.v_max_retract_m_s, 3) + " mm/s");
  add(c.acceleration_ratio, "peak acceleration " + significant(c.demand.peak_abs_acceleration_m_s2, 3) +
                                " m/s^2 > a_max " + significant(c.envelope.a_max_m_s2, 3) + " m/s^2");
  return "the reference is " + significant(c.ratio, 3) + "x outside the actuator's envelope at +-" +
         significant(c.envelope.u_max_V, 3) + " V" +
         (c.limit_assumed ? " (controller.u_max_V = 0: no limit set, a real amplifier's assumed)" : "") + ": " + parts +
         (c.demand.samples >= kEnvelopeCheckTicks ? " (in the first " + significant(c.checked_s, 4) + " s checked)" : "");
}

}  // namespace ehagp
