// The optional spool lag (plant.valve_bandwidth_hz): off by default; on, the
// valve voltage follows u through 1/(1 + s/omega_v), checked against the
// closed form u (1 - exp(-omega_v t)) and against SUNDIALS CVODE.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/open_loop.hpp"
#include "ehagp/sim/plant_stepper.hpp"

namespace ehagp {
namespace {

class ConstantSource final : public VoltageSource {
 public:
  ConstantSource(double u, double t_end) : u_(u), t_end_(t_end) {}
  bool next(VoltageSample& out) override {
    if (i_ == 2) return false;
    out = VoltageSample{i_ == 0 ? 0.0 : t_end_, u_};
    ++i_;
    return true;
  }

 private:
  double u_, t_end_;
  int i_ = 0;
};

// The paper's plant with a 200 Hz spool lag.
EhaParams lagged_plant() {
  EhaParams p;
  p.valve_bandwidth_hz = 200.0;
  return p;
}

TEST(ValveLag, IsOffByDefault) { EXPECT_EQ(EhaParams{}.valve_bandwidth_hz, 0.0); }

TEST(ValveLag, SpoolFollowsTheFirstOrderLagInClosedForm) {
  const EhaParams p = lagged_plant();
  const EhaPlant plant(p);
  SimulationParams sim;
  sim.sim_rate_hz = 20000.0;
  sim.control_rate_hz = 100.0;
  ConstantSource src(3.0, 0.02);
  const double omega = 2.0 * std::numbers::pi * 200.0;
  int checked = 0;
  replay_open_loop(plant, sim, src, [&](const OpenLoopRow& r) {
    const double v = 3.0 * (1.0 - std::exp(-omega * r.t));  // the lagged voltage from rest
    const double expected = v >= p.deadzone_right_V ? p.valve_gain_right_m_V * (v - p.deadzone_right_V) : 0.0;
    // RK4's global error on the exponential at omega_v h = 0.063: about 3 V (omega_v h)^4 / 120 = 4e-7 V.
    EXPECT_NEAR(r.spool, expected, 1e-6 * p.valve_gain_right_m_V) << "t = " << r.t;
    ++checked;
  });
  EXPECT_EQ(checked, 401);
}

TEST(ValveLag, Rk4AgreesWithCvode) {
  const EhaParams p = lagged_plant();
  const EhaPlant plant(p);
  SimulationParams rk4;
  rk4.sim_rate_hz = 20000.0;
  SimulationParams cvode = rk4;
  cvode.integrator = PlantIntegrator::kCvode;
  cvode.cvode_rtol = 1e-11;
  PlantStepper a(plant, rk4), b(plant, cvode);
  PlantDiagnostics da, db;
  State xa = State::Zero(), xb = State::Zero();
  double worst = 0.0, scale = 0.0;
  const double tc = 0.002;
  for (int k = 0; k < 2500; ++k) {  // 5 s of a +-3 V chirp 0.5 .. 20 Hz, held over 2 ms
    const double t = k * tc;
    const double u = 3.0 * std::sin(2.0 * std::numbers::pi * (0.5 * t + 1.95 * t * t));
    a.advance(xa, t, tc, u, da);
    b.advance(xb, t, tc, u, db);
    worst = std::max(worst, std::abs(xa[0] - xb[0]));
    scale = std::max(scale, std::abs(xb[0]));
    EXPECT_NEAR(a.valve_voltage(u), b.valve_voltage(u), 1e-7) << "t = " << t;
  }
  EXPECT_GT(scale, 1e-3);  // the rod moved
  EXPECT_LT(worst, 1e-6 * scale) << "max |x_rk4 - x_cvode| = " << worst;
}

TEST(ValveLag, TooCoarseRk4StepIsRejected) {
  const EhaParams p = lagged_plant();
  const EhaPlant plant(p);
  const SimulationParams sim;  // 500 Hz: 2 pi 200 / 500 = 2.5
  EXPECT_THROW(PlantStepper(plant, sim), std::invalid_argument);
}

}  // namespace
}  // namespace ehagp
