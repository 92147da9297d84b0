#include "ehagp/tune/knobs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ehagp/control/controller.hpp"
#include "ehagp/control/servo_tuning.hpp"

namespace ehagp {

namespace {

const std::array<Knob, kKnobCount>& servo_knobs() noexcept {
  static const std::array<Knob, kKnobCount> knobs{{
      {"sensitivity", "max_sensitivity - 1 of the servo rule: the loop gain it allows (Ms 1.6: GM 2.67, PM 36 deg)", -8,
       8},
      {"lag", "lag_hz, relative to the rule's corner: the resonance's attenuation against phase at crossover", -8, 8},
      {"integral", "integral_ratio (pid-ff): omega_i / Kv, how fast the integral removes a gain mismatch", -8, 8},
      {"blend", "deadzone_blend_V: the ramp of the dead-zone inverse (a wider one forgives a wrong edge)", -8, 8},
      {"unused", "(no fifth servo knob)", 0, 0},
      {"unused", "(no sixth servo knob)", 0, 0},
  }};
  return knobs;
}

const std::array<Knob, kKnobCount>& sliding_mode_knobs() noexcept {
  static const std::array<Knob, kKnobCount> knobs{{
      {"observer", "differentiator.high_gain_bandwidth_rad_s and controller.sliding_bandwidth_rad_s together: "
                   "the observer fraction of omega_h (measured edge omega_h / 3.3, docs/rates.md)", -12, 4},
      {"sliding", "controller.sliding_bandwidth_rad_s: the sliding-gain factor (error ~ 1 / omega_s, "
                  "stable up to about twice the rule)", -8, 8},
      {"lambda", "controller.lambda of eq. (10): the error dynamics and the noise gain of eq. (12)", -8, 8},
      {"gp_window", "gp.window: the label filter (the mean of N one-tick differences telescopes)", -8, 12},
      {"gp_lengthscale", "gp.lengthscales (gamma of eq. 14): how far in s one label reaches", -12, 12},
      {"gp_noise", "gp.noise_std (sigma_eps of eq. 6): how much the GP trusts one label", -12, 12},
  }};
  return knobs;
}

void apply_servo_knobs(ServoParams& sp, const Scenario& first, const KnobPositions& positions) {
  sp.max_sensitivity = 1.0 + (sp.max_sensitivity - 1.0) * knob_factor(positions[0]);
  if (positions[1] != 0) {
    const ServoModel model = servo_model(first.controller.nominal);
    const ServoGains rule = servo_rule(model, sp, false, first.simulation.control_period_s());
    const double base_hz = rule.lag_hz > 0.0 ? rule.lag_hz : model.omega_h_rad_s / (2.0 * std::numbers::pi);
    sp.lag_hz = base_hz * knob_factor(positions[1]);
  }
  sp.integral_ratio *= knob_factor(positions[2]);
  sp.deadzone_blend_V *= knob_factor(positions[3]);
}

}  // namespace

const std::array<Knob, kKnobCount>& tuning_knobs(const std::string& kind) {
  return controller_kind(kind).servo != nullptr ? servo_knobs() : sliding_mode_knobs();
}

double knob_factor(int position) noexcept {
  return std::exp2(static_cast<double>(position) / kKnobPositionsPerOctave);
}

Scenario apply_knobs(const Scenario& first, const KnobPositions& positions) {
  Scenario s = first;
  ControllerParams& c = s.controller;
  if (const auto servo = controller_kind(c.kind).servo; servo != nullptr) {
    apply_servo_knobs(c.*servo, first, positions);
    return s;
  }
  const double observer = knob_factor(positions[0]);
  c.differentiator.high_gain_bandwidth_rad_s *= observer;
  c.smc.sliding_bandwidth_rad_s *= observer * knob_factor(positions[1]);
  c.smc.lambda *= knob_factor(positions[2]);
  const double window = std::round(static_cast<double>(c.gp.window) * knob_factor(positions[3]));
  c.gp.window = static_cast<std::size_t>(std::clamp(window, 2.0, static_cast<double>(kMaxGpWindow)));
  for (double& l : c.gp.hyper.lengthscales) l *= knob_factor(positions[4]);
  c.gp.hyper.noise_std *= knob_factor(positions[5]);
  return s;
}

}  // namespace ehagp
