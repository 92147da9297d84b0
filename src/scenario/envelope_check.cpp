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

ReferenceDemand sample_demand(const Scenario& s) {
  const Trajectory reference(s.trajectory);
  const double tc = s.simulation.control_period_s();
  const std::size_t ticks = s.simulation.tick_count();
  ReferenceDemand d;
  double sum_abs_acceleration = 0.0;
  for (std::size_t k = 0; k < ticks; ++k) {
    const ReferenceSample r = reference(static_cast<double>(k) * tc);
    d.peak_speed_extend_m_s = std::max(d.peak_speed_extend_m_s, r.velocity);
    d.peak_speed_retract_m_s = std::max(d.peak_speed_retract_m_s, -r.velocity);
    d.peak_abs_acceleration_m_s2 = std::max(d.peak_abs_acceleration_m_s2, std::abs(r.acceleration));
    sum_abs_acceleration += std::abs(r.acceleration);
  }
  if (ticks > 0) d.mean_abs_acceleration_m_s2 = sum_abs_acceleration / static_cast<double>(ticks);
  return d;
}

}  // namespace

double amplifier_limit_V(const ControllerParams& controller) noexcept {
  return controller.smc.u_max_V > 0.0 ? controller.smc.u_max_V : kAssumedAmplifierLimitV;
}

EnvelopeCheck check_reference(const Scenario& scenario) {
  scenario.validate();
  EnvelopeCheck c;
  c.limit_assumed = !(scenario.controller.smc.u_max_V > 0.0);
  c.envelope = actuator_envelope(scenario.plant, amplifier_limit_V(scenario.controller));
  c.known = scenario.trajectory.kind != TrajectoryKind::kExternal;
  if (!c.known) {
    c.ratio = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  c.demand = sample_demand(scenario);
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
         (c.limit_assumed ? " (controller.u_max_V = 0: no limit set, a real amplifier's assumed)" : "") + ": " + parts;
}

}  // namespace ehagp
