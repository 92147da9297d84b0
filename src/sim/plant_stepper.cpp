#include "ehagp/sim/plant_stepper.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "ehagp/integrate/cvode_integrator.hpp"
#include "ehagp/integrate/rk4.hpp"

namespace ehagp {
namespace {

using LaggedState = Eigen::Vector4d;  // [x, x', x'', v]

// Largest 2 pi f_v h for RK4 on the lag: its error per step is (2 pi f_v h)^5 / 120, 3e-4 here.
constexpr double kMaxLagStep = 0.5;

}  // namespace

PlantStepper::PlantStepper(const EhaPlant& plant, const SimulationParams& sim)
    : plant_(plant), h_(sim.plant_step_s()), valve_rate_(2.0 * std::numbers::pi * plant.params().valve_bandwidth_hz) {
  if (lagged() && sim.integrator == PlantIntegrator::kRk4 && valve_rate_ * h_ > kMaxLagStep) {
    std::ostringstream os;
    os << "plant.valve_bandwidth_hz = " << plant.params().valve_bandwidth_hz << " needs simulation.sim_rate_hz >= "
       << std::ceil(valve_rate_ / kMaxLagStep) << " (2 pi f_v h <= " << kMaxLagStep
       << " keeps RK4 accurate on the spool lag); it is " << sim.sim_rate_hz;
    throw std::invalid_argument(os.str());
  }
  if (sim.integrator == PlantIntegrator::kCvode) {
    CvodeOptions opts;
    opts.rtol = sim.cvode_rtol;
    opts.atol = {1e-12, 1e-12, 1e-10};  // m, m/s, m/s^2: far below the RK4 error at 500 Hz
    if (lagged()) opts.atol.push_back(1e-12);  // V
    cvode_ = std::make_unique<CvodeIntegrator>(
        lagged() ? 4 : 3,
        [this](double /*t*/, const double* x, double* dx) {
          const double v = lagged() ? x[3] : held_u_;
          const State d = plant_.derivatives(State(x[0], x[1], x[2]), v, diag_);
          dx[0] = d[0];
          dx[1] = d[1];
          dx[2] = d[2];
          if (lagged()) dx[3] = valve_rate_ * (held_u_ - x[3]);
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
    std::array<double, 4> y{x[0], x[1], x[2], valve_v_};
    const std::size_t n = lagged() ? 4 : 3;
    cvode_->reset(t, {y.data(), n});
    cvode_->advance_to(t + duration, {y.data(), n});
    x = State(y[0], y[1], y[2]);
    valve_v_ = y[3];
    return;
  }
  const int whole = static_cast<int>(std::floor(duration / h_ * (1.0 + 1e-12)));
  const double rest_of = t + duration;
  if (!lagged()) {
    const auto f = [this, u, &diag](double, const State& s) { return plant_.derivatives(s, u, &diag); };
    double tau = t;
    for (int i = 0; i < whole; ++i, tau += h_) x = rk4_step(f, tau, x, h_);
    const double rest = rest_of - tau;
    if (rest > 1e-12 * h_) x = rk4_step(f, tau, x, rest);
    return;
  }
  const auto f = [this, u, &diag](double, const LaggedState& s) {
    const State d = plant_.derivatives(s.head<3>(), s[3], &diag);
    return LaggedState(d[0], d[1], d[2], valve_rate_ * (u - s[3]));
  };
  LaggedState s(x[0], x[1], x[2], valve_v_);
  double tau = t;
  for (int i = 0; i < whole; ++i, tau += h_) s = rk4_step(f, tau, s, h_);
  const double rest = rest_of - tau;
  if (rest > 1e-12 * h_) s = rk4_step(f, tau, s, rest);
  x = s.head<3>();
  valve_v_ = s[3];
}

}  // namespace ehagp
