// The plant derivative with its constant divisions hoisted into coefficients
// (issue 17) against the formula as it was evaluated before, with the divisions
// by Ap and rho at every call, written again here: equal to 1e-12 relative at
// each point, and a 10 s RK4 run through the dead zone equal to 1e-12 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ehagp/integrate/rk4.hpp"
#include "ehagp/plant/eha_plant.hpp"

namespace ehagp {
namespace {

// x''' of eqs. (1)-(3) with PL = (M x'' + B x' + K x) / Ap and sqrt((Ps - sgn(xv) PL) / rho)
// divided out at every evaluation (the pre-issue-17 evaluation order).
double divided_jerk(const EhaParams& p, const State& x, double u) {
  double xv = 0.0;
  if (u <= p.deadzone_left_V) xv = p.valve_gain_left_m_V * (u - p.deadzone_left_V);
  if (u >= p.deadzone_right_V) xv = p.valve_gain_right_m_V * (u - p.deadzone_right_V);
  const double c = 4.0 * p.bulk_modulus_Pa / (p.total_volume_m3 * p.load_mass_kg);
  const double a0 = c * p.leakage_coefficient_m3_sPa * p.load_stiffness_N_m;
  const double a1 = p.load_stiffness_N_m / p.load_mass_kg + c * p.piston_area_m2 * p.piston_area_m2 +
                    c * p.leakage_coefficient_m3_sPa * p.load_damping_Ns_m;
  const double a2 = p.load_damping_Ns_m / p.load_mass_kg + 4.0 * p.bulk_modulus_Pa * p.leakage_coefficient_m3_sPa /
                                                             p.total_volume_m3;
  double flow = 0.0;
  if (xv != 0.0) {
    const double load = (p.load_mass_kg * x[2] + p.load_damping_Ns_m * x[1] + p.load_stiffness_N_m * x[0]) /
                        p.piston_area_m2;
    const double drop = p.supply_pressure_Pa - (xv > 0.0 ? 1.0 : -1.0) * load;
    flow = c * p.piston_area_m2 * p.discharge_coefficient * p.orifice_width_m * xv *
           std::sqrt(std::max(drop, 0.0) / p.fluid_density_kg_m3);
  }
  return -a0 * x[0] - a1 * x[1] - a2 * x[2] + flow;
}

// Each term of the jerk sets the scale of its rounding: relative to the largest of them.
double jerk_scale(const EhaParams& p, const State& x, double u) {
  const LinearCoefficients a = linear_coefficients(p);
  const double flow_max = flow_gain(p) * std::max(p.valve_gain_left_m_V, p.valve_gain_right_m_V) *
                          (std::abs(u) + 2.0) * std::sqrt(3.0 * p.supply_pressure_Pa / p.fluid_density_kg_m3);
  return std::max({std::abs(a.a0 * x[0]), std::abs(a.a1 * x[1]), std::abs(a.a2 * x[2]), flow_max});
}

TEST(HoistedDivisions, JerkEqualsTheDividedFormulaTo1e12Relative) {
  EhaParams mismatched;  // a second plant, so that no coefficient is special
  mismatched.piston_area_m2 = 1.3e-3;
  mismatched.fluid_density_kg_m3 = 870.0;
  mismatched.load_mass_kg = 41.0;
  for (const EhaParams& p : {EhaParams{}, mismatched}) {
    const EhaPlant plant(p);
    for (double x0 : {-0.3, 0.0, 0.05, 0.4}) {
      for (double x1 : {-0.5, -0.02, 0.0, 0.3}) {
        for (double x2 : {-20.0, -1.0, 0.0, 1.5, 30.0}) {
          for (double u : {-10.0, -2.0, -1.1, 0.0, 0.9, 1.7, 10.0}) {
            const State x(x0, x1, x2);
            const double want = divided_jerk(p, x, u);
            EXPECT_NEAR(plant.jerk(x, u), want, 1e-12 * jerk_scale(p, x, u)) << x.transpose() << ", u = " << u;
            EXPECT_EQ(plant.derivatives(x, u)[2], plant.jerk(x, u));
          }
        }
      }
    }
  }
}

TEST(HoistedDivisions, Rk4RunThroughTheDeadZoneEqualsTheDividedFormulaTo1e12Metres) {
  const EhaParams p;
  const EhaPlant plant(p);
  constexpr double kStep = 1.0 / 500.0;
  constexpr int kSteps = 5000;  // 10 s
  State hoisted = State::Zero();
  State divided = State::Zero();
  double worst = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kStep;
    const double u = 3.0 * std::sin(2.0 * std::numbers::pi * (0.2 * t + 0.24 * t * t));  // 0.2 -> 5 Hz chirp, +-3 V
    hoisted = rk4_step([&](double, const State& s) { return plant.derivatives(s, u); }, t, hoisted, kStep);
    divided = rk4_step([&](double, const State& s) { return State(s[1], s[2], divided_jerk(p, s, u)); }, t, divided,
                       kStep);
    worst = std::max(worst, std::abs(hoisted[0] - divided[0]));
  }
  EXPECT_LE(worst, 1e-12) << "largest position difference over the run, m";
  EXPECT_GT(std::abs(hoisted[0]), 1e-3) << "the run moved the load";
}

}  // namespace
}  // namespace ehagp
