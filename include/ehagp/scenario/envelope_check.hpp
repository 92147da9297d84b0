#pragma once
// A scenario's reference against the actuator's envelope (plant/eha_params.hpp,
// actuator_envelope; docs/envelope.md): before a run starts, the reference's
// peak speed each way and its peak acceleration, sampled at every controller
// tick of the run, over v_max and a_max of the true plant with the amplifier
// limit of the controller.

#include <string>

#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

// The controller's amplifier limit controller.u_max_V, or kAssumedAmplifierLimitV (10 V)
// when it sets none (0: the paper's scenarios): the envelope of a real rig.
double amplifier_limit_V(const ControllerParams& controller) noexcept;

// What the reference asks of the actuator over the run (x_d', x_d'' at the controller ticks).
struct ReferenceDemand {
  double peak_speed_extend_m_s = 0.0;      // max x_d' (0 if it never extends)
  double peak_speed_retract_m_s = 0.0;     // max -x_d'
  double peak_abs_acceleration_m_s2 = 0.0;
  double mean_abs_acceleration_m_s2 = 0.0;  // over the ticks: the chatter bound's feed-forward rate
};

struct EnvelopeCheck {
  Envelope envelope;             // of the scenario's plant at amplifier_limit_V
  bool limit_assumed = false;    // the scenario sets no amplifier limit: kAssumedAmplifierLimitV
  bool known = false;            // false for trajectory.kind = "external" (streamed by a rig): nothing to check
  ReferenceDemand demand;
  double speed_ratio_extend = 0.0;   // peak_speed_extend / v_max_extend (0 when the reference does not extend)
  double speed_ratio_retract = 0.0;  // peak_speed_retract / v_max_retract
  double acceleration_ratio = 0.0;   // peak |x_d''| / a_max
  double ratio = 0.0;                // the largest of the three; > 1: outside the envelope; NaN unless known
};

// Validates the scenario (std::invalid_argument) and checks its reference. Allocates (the trajectory).
EnvelopeCheck check_reference(const Scenario& scenario);

// One line naming what exceeds the envelope and by which factor, the limits and the
// amplifier limit assumed; empty when the reference is inside (ratio <= 1) or unknown.
std::string envelope_warning(const EnvelopeCheck& check);

}  // namespace ehagp
