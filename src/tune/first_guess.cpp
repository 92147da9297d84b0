#include "ehagp/tune/first_guess.hpp"

#include <cmath>
#include <stdexcept>

#include "ehagp/common/text.hpp"
#include "ehagp/common/validate.hpp"
#include "ehagp/scenario/rate_design.hpp"

namespace ehagp {

Scenario first_guess(const Scenario& base, const IdentifiedPlant& plant, const TuneTarget& target) {
  require_positive("--rate (control rate, Hz)", target.control_rate_hz);
  Scenario s = base;
  s.plant = plant.plant;
  s.controller.nominal = plant.plant;
  s.controller.smc.b_hat = 0.5 * (plant.b_left + plant.b_right);  // eq. (3) at rest, both sides
  s = target.references == ReferenceFamily::kEnvelope
          ? envelope_scenario(s, "tuned", target.control_rate_hz, target.sensor)
          : rate_aware_scenario(s, "tuned", target.control_rate_hz, target.sensor);
  s.controller.gp.basis_spool_share = 0.0;  // first_guess.hpp: an identified plant's errors are not a drive's
  if (target.sim_rate_hz != 0.0) {
    const double ratio = target.sim_rate_hz / target.control_rate_hz;
    if (!(ratio >= kSimRatePerControlRate) || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      throw std::invalid_argument("--sim-rate = " + shortest_double(target.sim_rate_hz) +
                                  " Hz is not allowed: the plant rate must be an integer multiple of the control rate "
                                  "and at least " + shortest_double(kSimRatePerControlRate) + "x it (>= " +
                                  shortest_double(kSimRatePerControlRate * target.control_rate_hz) + " Hz)");
    }
    s.simulation.sim_rate_hz = target.sim_rate_hz;
  }
  s.validate();
  return s;
}

}  // namespace ehagp
