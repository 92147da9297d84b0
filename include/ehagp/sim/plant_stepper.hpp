#pragma once
// Advances the true plant state with a held input: fixed-step RK4 (the
// paper's integrator) or the SUNDIALS CVODE reference.

#include <memory>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/simulation_params.hpp"

namespace ehagp {

class CvodeIntegrator;

class PlantStepper {
 public:
  PlantStepper(const EhaPlant& plant, const SimulationParams& sim);
  ~PlantStepper();
  PlantStepper(const PlantStepper&) = delete;
  PlantStepper& operator=(const PlantStepper&) = delete;

  // Integrates x from t over duration with u held (rk4: whole steps of h, the
  // last one shortened if needed). Clamps of the square root go to diag.
  void advance(State& x, double t, double duration, double u, PlantDiagnostics& diag);

 private:
  const EhaPlant& plant_;
  double h_;
  double held_u_ = 0.0;
  PlantDiagnostics* diag_ = nullptr;  // where the cvode right-hand side counts clamps
  std::unique_ptr<CvodeIntegrator> cvode_;  // only for integrator = kCvode
};

}  // namespace ehagp
