#pragma once
// The first guess of `ehagp tune` (docs/tune.md): the rate-aware design of
// docs/rates.md applied to a base scenario whose plant is the identified one.
//   - [plant] and the controller's [nominal] = the identified plant (tune never
//     sees a true plant: the search simulates the identified one and its mismatch set);
//   - b_hat = (b_left + b_right) / 2, the identified input gains at rest (eq. 3);
//   - then rate_aware_scenario: plant at sim_rate_hz, observer omega_o = omega_h / 6
//     with omega_h = sqrt(a1) of the identified plant, lowered to the sensor's noise
//     budget, held-input GP prior, sliding bandwidth 4 omega_h omega_o Tc;
//   - for a family of references (--references envelope) envelope_scenario instead:
//     the design of docs/envelope.md built on those rules (rate_design.hpp), but with the
//     valve prior's edges independent of its gains (gp.basis_spool_share = 0): the identified
//     plant's errors are the fit's, and the mismatch set tune scores on draws them independently.

#include <string>

#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sim/sensor.hpp"
#include "ehagp/tune/plant_file.hpp"
#include "ehagp/tune/robust_cost.hpp"

namespace ehagp {

struct TuneTarget {
  double control_rate_hz = 100.0;
  double sim_rate_hz = 0.0;  // 0: kSimRatePerControlRate x control_rate_hz
  SensorParams sensor;
  ReferenceFamily references = ReferenceFamily::kScenario;
};

// The first guess for `plant` from `base`. Throws std::invalid_argument (a bad
// input) for a control rate <= 0, a plant rate below 5x the control rate or not
// an integer multiple of it, and whatever Scenario::validate rejects. Allocates.
Scenario first_guess(const Scenario& base, const IdentifiedPlant& plant, const TuneTarget& target);

}  // namespace ehagp
