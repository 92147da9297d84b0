#include "ehagp/sim/plant_stepper.hpp"

#include <algorithm>
#include <cmath>

#include "ehagp/integrate/cvode_integrator.hpp"
#include "ehagp/integrate/rk4.hpp"

namespace ehagp {

PlantStepper::PlantStepper(const EhaPlant& plant, const SimulationParams& sim)
    : plant_(plant), h_(sim.plant_step_s()) {
  if (sim.integrator == PlantIntegrator::kCvode) {
    CvodeOptions opts;
    opts.rtol = sim.cvode_rtol;
    opts.atol = {1e-12, 1e-12, 1e-10};  // m, m/s, m/s^2: far below the RK4 error at 500 Hz
    cvode_ = std::make_unique<CvodeIntegrator>(
        3,
        [this](double /*t*/, const double* x, double* dx) {
          const State d = plant_.derivatives(State(x[0], x[1], x[2]), held_u_, diag_);
          dx[0] = d[0];
          dx[1] = d[1];
          dx[2] = d[2];
        },
        opts);
  }
}

PlantStepper::~PlantStepper() = default;

void PlantStepper::advance(State& x, double t, double duration, double u, PlantDiagnostics& diag) {
  held_u_ = u;
  diag_ = &diag;
  if (cvode_) {
    // u jumps at every call: restart the multistep method from the current state.
    cvode_->reset(t, {x.data(), 3});
    cvode_->advance_to(t + duration, {x.data(), 3});
    return;
  }
  const auto f = [this, u, &diag](double, const State& s) { return plant_.derivatives(s, u, &diag); };
  const int whole = static_cast<int>(std::floor(duration / h_ * (1.0 + 1e-12)));
  double tau = t;
  for (int i = 0; i < whole; ++i, tau += h_) x = rk4_step(f, tau, x, h_);
  const double rest = t + duration - tau;
  if (rest > 1e-12 * h_) x = rk4_step(f, tau, x, rest);
}

}  // namespace ehagp
