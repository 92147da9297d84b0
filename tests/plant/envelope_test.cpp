// The actuator's envelope (actuator_envelope, docs/envelope.md) against two
// independent oracles: the numbers of issue 22 worked by hand from section 5's
// parameters, and the velocity the plant ODE (eq. 1, RK4) settles at under a
// constant +-u_max.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ehagp/integrate/rk4.hpp"
#include "ehagp/plant/eha_plant.hpp"

namespace ehagp {
namespace {

// The velocity of the plant after `seconds` at the constant input u_V from rest (RK4, h = 20 us).
double settled_velocity(const EhaParams& p, double u_V, double seconds) {
  const EhaPlant plant(p);
  const double h = 2e-5;
  State x = State::Zero();
  const auto f = [&](double, const State& s) { return plant.derivatives(s, u_V); };
  const auto steps = static_cast<int>(std::lround(seconds / h));
  for (int k = 0; k < steps; ++k) x = rk4_step(f, k * h, x, h);
  return x[1];
}

TEST(Envelope, ThePapersPlantAtTenVoltsAsWorkedByHand) {
  const DerivedQuantities q = derived_quantities(EhaParams{}, 10.0);
  const Envelope& e = q.envelope;
  // Cd w k (10 - |delta|) sqrt(Ps / rho) / Ap with the section 5 values.
  EXPECT_NEAR(e.v_max_extend_m_s, 0.6 * 0.025 * 2.2e-6 * 9.1 * std::sqrt(7e6 / 850.0) / 1.1e-3, 1e-12);
  EXPECT_NEAR(e.v_max_retract_m_s, 0.6 * 0.025 * 1.8e-6 * 8.9 * std::sqrt(7e6 / 850.0) / 1.1e-3, 1e-12);
  EXPECT_NEAR(1e3 * e.v_max_extend_m_s, 24.8, 0.05);   // issue 22
  EXPECT_NEAR(1e3 * e.v_max_retract_m_s, 19.8, 0.05);
  EXPECT_NEAR(e.a_max_m_s2, 154.0, 0.5);
  EXPECT_NEAR(q.omega_h_hz, 62.5, 0.05);
  // A_max = 105, 31.6, 10.5, 3.16, 1.05, 0.316 mm at 0.03, 0.1, 0.3, 1, 3, 10 Hz (issue 22).
  const double expected_mm[] = {105.0, 31.6, 10.5, 3.16, 1.05, 0.316};
  for (std::size_t i = 0; i < kEnvelopeFrequencies.size(); ++i) {
    EXPECT_NEAR(1e3 * e.cosine_amplitude_max_m[i], expected_mm[i], 0.006 * expected_mm[i]) << kEnvelopeFrequencies[i].name;
  }
}

TEST(Envelope, ZetaIsTheDampingOfTheHydraulicPoles) {
  // By hand: a2 = B/M + 4 beta Ctp / Vt over 2 omega_h (the poles themselves: linearized_poles_test.cpp).
  const DerivedQuantities q = derived_quantities(EhaParams{});
  const double a2 = 100.0 / 50.0 + 4 * 700e6 * 2e-12 / 4.4e-4;
  EXPECT_NEAR(q.zeta_h, a2 / (2.0 * 2.0 * std::numbers::pi * q.omega_h_hz), 1e-12);
  EXPECT_NEAR(q.zeta_h, 0.01875, 0.0001);
}

TEST(Envelope, IsTheVelocityThePlantSettlesAtUnderFullDrive) {
  // 2 s at +-u_max: the hydraulic mode (zeta 0.019 at 393 rad/s) has decayed by e^-15; what stays
  // between the settled velocity and the no-load formula is the load pressure (B x' + K x) / Ap
  // and the leakage it drives, 1e-3 relative on these plants.
  EhaParams other;  // a plant far from the paper's: other gains, dead zone, pressure
  other.valve_gain_left_m_V = 3.0e-6;
  other.valve_gain_right_m_V = 1.2e-6;
  other.deadzone_left_V = -0.4;
  other.deadzone_right_V = 1.7;
  other.supply_pressure_Pa = 12e6;
  for (const EhaParams& p : {EhaParams{}, other}) {
    for (const double u_max : {10.0, 5.0}) {
      const Envelope e = actuator_envelope(p, u_max);
      EXPECT_NEAR(settled_velocity(p, u_max, 2.0), e.v_max_extend_m_s, 2e-3 * e.v_max_extend_m_s) << u_max;
      EXPECT_NEAR(-settled_velocity(p, -u_max, 2.0), e.v_max_retract_m_s, 2e-3 * e.v_max_retract_m_s) << u_max;
    }
  }
}

TEST(Envelope, AnAmplifierInsideTheDeadZoneMovesNothing) {
  const Envelope e = actuator_envelope(EhaParams{}, 0.5);  // delta = -1.1, +0.9
  EXPECT_EQ(e.v_max_extend_m_s, 0.0);
  EXPECT_EQ(e.v_max_retract_m_s, 0.0);
  EXPECT_EQ(e.cosine_amplitude_max_m[0], 0.0);
}

TEST(Envelope, RejectsANonPositiveLimitNamingIt) {
  try {
    (void)actuator_envelope(EhaParams{}, 0.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("u_max_V"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace ehagp
