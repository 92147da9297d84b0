#pragma once
// A scenario's reference against the actuator's envelope (plant/eha_params.hpp,
// actuator_envelope; docs/envelope.md): the reference's peak speed each way and
// its peak acceleration over v_max and a_max of the true plant with the
// amplifier limit of the controller. Before a run (check_reference) from the
// trajectory at the controller ticks; during it (run_scenario.hpp) from every
// tick's x_d, so metrics.json's reference_envelope_ratio covers the whole run.

#include <cstdint>
#include <string>

#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/reference_demand.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

// The controller's amplifier limit controller.u_max_V, or kAssumedAmplifierLimitV (10 V)
// when it sets none (0: the paper's scenarios): the envelope of a real rig.
double amplifier_limit_V(const ControllerParams& controller) noexcept;
// True when the controller sets no limit (u_max_V = 0) and amplifier_limit_V assumes one.
bool amplifier_limit_assumed(const ControllerParams& controller) noexcept;

// The ticks check_reference samples at most (the first ones): 1000 s at 1 kHz, so the check
// before a run of any length takes at most about 0.1 s; the run itself records the whole.
inline constexpr std::uint64_t kEnvelopeCheckTicks = 1000000;

// The envelope of the scenario's plant at amplifier_limit_V of its controller.
Envelope scenario_envelope(const Scenario& scenario);

struct EnvelopeCheck {
  Envelope envelope;             // of the scenario's plant at amplifier_limit_V
  bool limit_assumed = false;    // the scenario sets no amplifier limit: kAssumedAmplifierLimitV
  bool known = false;            // false without samples (trajectory.kind = "external" before a run)
  double checked_s = 0.0;        // the span of the reference checked, s
  ReferenceDemand demand;
  double speed_ratio_extend = 0.0;   // peak_speed_extend / v_max_extend (0 when the reference does not extend)
  double speed_ratio_retract = 0.0;  // peak_speed_retract / v_max_retract
  double acceleration_ratio = 0.0;   // peak |x_d''| / a_max
  double ratio = 0.0;                // the largest of the three; > 1: outside the envelope; NaN unless known
};

// demand against envelope e (checked_s: the span it covers).
EnvelopeCheck compare_to_envelope(const Envelope& e, bool limit_assumed, const ReferenceDemand& demand,
                                  double checked_s);

// Validates the scenario (std::invalid_argument) and checks its reference at its first
// min(ticks, kEnvelopeCheckTicks) controller ticks. Allocates (the trajectory).
EnvelopeCheck check_reference(const Scenario& scenario);

// One line naming what exceeds the envelope and by which factor, the limits, the
// amplifier limit assumed and the span checked; empty when inside (ratio <= 1) or unknown.
std::string envelope_warning(const EnvelopeCheck& check);

}  // namespace ehagp
