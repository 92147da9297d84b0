#include "ehagp/scenario/scenario.hpp"

#include <array>
#include <sstream>
#include <stdexcept>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/scenario/rate_design.hpp"

namespace ehagp {
namespace {

Scenario paper_scenario() {
  Scenario s;  // every default is the paper's printed value
  s.controller = ControllerParams::paper();  // (already Scenario's default; ControllerParams{} is tuned)
  s.name = "cobem2019";
  s.description =
      "Baumann, Lima, Bessa (COBEM 2019) exactly as printed: b_hat = 1, f_hat = 0, lambda = 25, phi = 0.8, "
      "eta = 0.5, GP on s with sigma_eps = 0.6, sigma_f = 3, gamma = 50; 500/100 Hz, RK4, 90 s. Not printed, "
      "chosen here: Levant L = 1 m/s^3 (about the 99th percentile of |jerk| in closed loop), GP window 100.";
  s.controller.differentiator.lipschitz = 1.0;
  return s;
}

// The smallest changes that make the paper's claim hold at its own rates; see docs/reproduction.md.
Scenario tuned_scenario() {
  Scenario s = paper_scenario();
  s.name = "cobem2019-tuned";
  s.description =
      "cobem2019 with b_hat near the true input gain (343..419 at rest), the sampled boundary-layer rule "
      "phi_k = max(phi, kappa_k Tc), a short GP window (10 pairs) and, for plain SMC, the best constant kappa; "
      "everything else as printed.";
  s.controller.smc.b_hat = 380.0;
  s.controller.smc.boundary_layer = BoundaryLayer::kSampled;
  s.controller.smc.kappa = 1.0e4;
  s.controller.gp.window = 10;
  return s;
}

Scenario noise_scenario() {
  Scenario s = tuned_scenario();
  s.name = "cobem2019-noise";
  s.description = "cobem2019-tuned with Gaussian position noise of 10 micrometres std and 1 micrometre resolution.";
  s.sensor.noise_std_m = 10e-6;
  s.sensor.quantization_m = 1e-6;
  return s;
}

Scenario mismatch_scenario() {
  Scenario s = tuned_scenario();
  s.name = "cobem2019-mismatch";
  s.description =
      "cobem2019-tuned on a plant whose beta_e is 20% lower, M 20% higher and Ps 20% lower than the "
      "controller assumes (the controller keeps the tuned b_hat).";
  s.plant.bulk_modulus_Pa *= 0.8;
  s.plant.load_mass_kg *= 1.2;
  s.plant.supply_pressure_Pa *= 0.8;
  return s;
}

// cobem2019-tuned's controller on a smoothed step (issue 17): 0.1 m over a 4 s rise from t = 1 s.
Scenario step_scenario() {
  Scenario s = tuned_scenario();
  s.name = "cobem2019-step";
  s.description =
      "cobem2019-tuned on a smoothed step of 0.1 m from t = 1 s over a 4 s rise (the 7th-order polynomial of "
      "point-to-point: speed <= 0.055 m/s, jerk <= 0.082 m/s^3), 20 s.";
  s.trajectory.kind = TrajectoryKind::kStep;
  s.trajectory.amplitude_m = 0.1;
  s.trajectory.start_time_s = 1.0;
  s.trajectory.rise_time_s = 4.0;
  s.simulation.duration_s = 20.0;
  return s;
}

// cobem2019-tuned's controller on a chirp (issue 17): 0.05 [1 - cos phi], 0.01 -> 0.1 Hz over 60 s.
Scenario chirp_scenario() {
  Scenario s = tuned_scenario();
  s.name = "cobem2019-chirp";
  s.description =
      "cobem2019-tuned on a chirp 0.05 [1 - cos phi(t)] m whose frequency sweeps linearly from 0.01 Hz to 0.1 Hz "
      "over the 60 s of the run (the paper's cosine is 0.033 Hz).";
  s.trajectory.kind = TrajectoryKind::kChirp;
  s.trajectory.amplitude_m = 0.05;
  s.trajectory.chirp_start_hz = 0.01;
  s.trajectory.chirp_end_hz = 0.1;
  s.trajectory.chirp_time_s = 60.0;
  s.simulation.duration_s = 60.0;
  return s;
}

// cobem2019-tuned at another rate and sensor, with the rate-aware design (docs/rates.md).
struct RateScenario {
  const char* name;
  double control_rate_hz;
  bool noisy;
};

constexpr RateScenario kRateScenarios[] = {
    {"cobem2019-100hz", 100.0, false}, {"cobem2019-100hz-noisy", 100.0, true},
    {"cobem2019-500hz", 500.0, false}, {"cobem2019-500hz-noisy", 500.0, true},
    {"cobem2019-1khz", 1000.0, false}, {"cobem2019-1khz-noisy", 1000.0, true},
};

// The realistic position transducer of issue 13: 2 um resolution, 1 um Gaussian noise.
SensorParams realistic_sensor() {
  SensorParams s;
  s.quantization_m = 2e-6;
  s.noise_std_m = 1e-6;
  return s;
}

Scenario rate_scenario(const RateScenario& r) {
  Scenario s = rate_aware_scenario(tuned_scenario(), r.name, r.control_rate_hz,
                                   r.noisy ? realistic_sensor() : SensorParams{});
  std::ostringstream os;
  os << "cobem2019-tuned at " << r.control_rate_hz << " Hz (plant at " << s.simulation.sim_rate_hz << " Hz)"
     << (r.noisy ? " with 2 um quantization and 1 um noise" : ", ideal sensor")
     << "; the rate-aware design (docs/rates.md): held-input GP prior, high-gain observer at omega_h/6 "
        "lowered until sensor noise adds at most 1 V/s of total variation to u ("
     << s.controller.differentiator.high_gain_bandwidth_rad_s
     << " rad/s), sliding bandwidth 4 omega_h omega_o Tc (" << s.controller.smc.sliding_bandwidth_rad_s << " rad/s).";
  s.description = os.str();
  return s;
}

// The envelope design (docs/envelope.md) at 100 Hz, 500 Hz and 1 kHz, realistic sensor, +-10 V.
constexpr RateScenario kEnvelopeScenarios[] = {
    {"cobem2019-100hz-envelope", 100.0, true},
    {"cobem2019-500hz-envelope", 500.0, true},
    {"cobem2019-1khz-envelope", 1000.0, true},
};

Scenario envelope_rate_scenario(const RateScenario& r) {
  Scenario s = envelope_scenario(tuned_scenario(), r.name, r.control_rate_hz, realistic_sensor());
  std::ostringstream os;
  os << "The envelope design at " << r.control_rate_hz
     << " Hz with 2 um quantization and 1 um noise on a +-10 V amplifier (docs/envelope.md): model-inverse "
        "feed-forward of the reference from [nominal] with its dead-zone inverse, the SMC as feedback on the "
        "differentiated tracking error (lambda = "
     << s.controller.smc.lambda << " 1/s, observer " << s.controller.differentiator.high_gain_bandwidth_rad_s
     << " rad/s, sliding bandwidth " << s.controller.smc.sliding_bandwidth_rad_s
     << " rad/s), the valve basis learning the feedback-error label and the GP on s what it misses, kappa = eta + beta sigma calibrated to 95 %; d_true is d*, the residual at the reference, and the oracle is the law fed d* with its GP on what d* leaves.";
  s.description = os.str();
  return s;
}

}  // namespace

void Scenario::validate() const {
  plant.validate();
  simulation.validate();
  sensor.validate();
  trajectory.validate();
  controller.validate();
  if (trajectory.max_abs_position_m() >= simulation.divergence.max_abs_position_m) {
    std::ostringstream os;
    os << "trajectory reaches |x_d| = " << trajectory.max_abs_position_m()
       << " m, which is not allowed: it must stay below divergence.max_abs_position_m = "
       << simulation.divergence.max_abs_position_m << " m (the stroke)";
    // Across pieces, so no one line of a file holds it: the loader names only the file.
    throw FieldError("trajectory", shortest_double(trajectory.max_abs_position_m()),
                     "below divergence.max_abs_position_m", os.str());
  }
}

std::vector<std::string> builtin_scenario_names() {
  std::vector<std::string> names{"cobem2019",          "cobem2019-tuned", "cobem2019-noise",
                                 "cobem2019-mismatch", "cobem2019-step",  "cobem2019-chirp"};
  for (const RateScenario& r : kRateScenarios) names.emplace_back(r.name);
  for (const RateScenario& r : kEnvelopeScenarios) names.emplace_back(r.name);
  return names;
}

Scenario builtin_scenario(const std::string& name) {
  if (name == "cobem2019") return paper_scenario();
  if (name == "cobem2019-tuned") return tuned_scenario();
  if (name == "cobem2019-noise") return noise_scenario();
  if (name == "cobem2019-mismatch") return mismatch_scenario();
  if (name == "cobem2019-step") return step_scenario();
  if (name == "cobem2019-chirp") return chirp_scenario();
  for (const RateScenario& r : kRateScenarios) {
    if (name == r.name) return rate_scenario(r);
  }
  for (const RateScenario& r : kEnvelopeScenarios) {
    if (name == r.name) return envelope_rate_scenario(r);
  }
  std::string list;
  for (const auto& n : builtin_scenario_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("scenario \"" + name + "\" is not built in: allowed are " + list);
}

std::vector<std::string> controller_names() {
  std::vector<std::string> out;
  out.reserve(controller_kinds().size());
  for (const ControllerKind& k : controller_kinds()) out.emplace_back(k.name);
  return out;
}

void select_controller(Scenario& scenario, const std::string& controller_name) {
  scenario.controller.kind = std::string(controller_kind(controller_name).name);
}

std::string controller_name(const Scenario& scenario) { return scenario.controller.kind; }

}  // namespace ehagp
