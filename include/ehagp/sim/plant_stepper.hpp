#pragma once
// Advances the true plant state with a held input: fixed-step RK4 (the
// paper's integrator) or the SUNDIALS CVODE reference. With a spool lag
// (plant.valve_bandwidth_hz > 0) the stepper also carries the valve's own
// state, the lagged voltage v' = 2 pi f_v (u - v) that enters the dead zone,
// and integrates the four states together; without it, exactly the
// third-order model.

#include <memory>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/simulation_params.hpp"

namespace ehagp {

class CvodeIntegrator;

class PlantStepper {
 public:
  // Throws std::invalid_argument when rk4's step is too long for the spool lag (2 pi f_v h > 0.5).
  PlantStepper(const EhaPlant& plant, const SimulationParams& sim);
  ~PlantStepper();
  PlantStepper(const PlantStepper&) = delete;
  PlantStepper& operator=(const PlantStepper&) = delete;

  // Integrates x from t over duration with u held (rk4: whole steps of h, the
  // last one shortened if needed). Clamps of the square root go to diag.
  void advance(State& x, double t, double duration, double u, PlantDiagnostics& diag);

  // The voltage the dead zone sees now: the lagged v, or u itself without a lag.
  double valve_voltage(double u) const { return lagged() ? valve_v_ : u; }

 private:
  bool lagged() const { return valve_rate_ > 0.0; }

  const EhaPlant& plant_;
  double h_;
  double valve_rate_;  // 2 pi f_v, 1/s; 0 = no lag
  double valve_v_ = 0.0;  // the lagged voltage, V (starts at rest)
  double held_u_ = 0.0;
  PlantDiagnostics* diag_ = nullptr;  // where the cvode right-hand side counts clamps
  std::unique_ptr<CvodeIntegrator> cvode_;  // only for integrator = kCvode
};

}  // namespace ehagp
