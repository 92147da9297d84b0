#include "ehagp/tune/knobs.hpp"

#include <algorithm>
#include <cmath>

#include "ehagp/control/controller.hpp"

namespace ehagp {

const std::array<Knob, kKnobCount>& tuning_knobs() noexcept {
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

double knob_factor(int position) noexcept {
  return std::exp2(static_cast<double>(position) / kKnobPositionsPerOctave);
}

Scenario apply_knobs(const Scenario& first, const KnobPositions& positions) {
  Scenario s = first;
  ControllerParams& c = s.controller;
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
