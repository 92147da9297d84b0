// EhaParams: validate() rejects every bad field by name; the derived numbers
// (eqs. 2a-2c, eq. 3 at rest) against the paper's formulas written again here.
#include "ehagp/plant/eha_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/plant/eha_plant.hpp"

namespace ehagp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct FieldCase {
  const char* name;
  double EhaParams::*field;
  std::vector<double> rejected;
  std::vector<double> accepted;  // edge values that must pass
};

const std::vector<FieldCase> kFields = {
    {"supply_pressure_Pa", &EhaParams::supply_pressure_Pa, {0.0, -7e6, kNaN, kInf}, {1.0}},
    {"fluid_density_kg_m3", &EhaParams::fluid_density_kg_m3, {0.0, -850.0, kNaN, kInf}, {1.0}},
    {"discharge_coefficient", &EhaParams::discharge_coefficient, {0.0, -0.6, kNaN, kInf}, {1.0}},
    {"orifice_width_m", &EhaParams::orifice_width_m, {0.0, -1e-2, kNaN, kInf}, {1e-3}},
    {"piston_area_m2", &EhaParams::piston_area_m2, {0.0, -1e-3, kNaN, kInf}, {1e-4}},
    {"leakage_coefficient_m3_sPa", &EhaParams::leakage_coefficient_m3_sPa, {-1e-12, kNaN, kInf}, {0.0}},
    {"bulk_modulus_Pa", &EhaParams::bulk_modulus_Pa, {0.0, -700e6, kNaN, kInf}, {1e6}},
    {"total_volume_m3", &EhaParams::total_volume_m3, {0.0, -4.4e-4, kNaN, kInf}, {1e-5}},
    {"load_mass_kg", &EhaParams::load_mass_kg, {0.0, -50.0, kNaN, kInf}, {1.0}},
    {"load_damping_Ns_m", &EhaParams::load_damping_Ns_m, {-100.0, kNaN, kInf}, {0.0}},
    {"load_stiffness_N_m", &EhaParams::load_stiffness_N_m, {-75.0, kNaN, kInf}, {0.0}},
    {"valve_gain_left_m_V", &EhaParams::valve_gain_left_m_V, {0.0, -1.8e-6, kNaN, kInf}, {1e-7}},
    {"valve_gain_right_m_V", &EhaParams::valve_gain_right_m_V, {0.0, -2.2e-6, kNaN, kInf}, {1e-7}},
    {"deadzone_left_V", &EhaParams::deadzone_left_V, {kNaN, -kInf, 0.9, 2.0}, {-5.0, 0.0, 0.8}},
    {"deadzone_right_V", &EhaParams::deadzone_right_V, {kNaN, kInf, -1.1, -2.0}, {-1.0, 0.0, 5.0}},
    {"valve_bandwidth_hz", &EhaParams::valve_bandwidth_hz, {-1.0, kNaN, kInf}, {0.0, 200.0}},
};

// The message of validate(), or "" if it accepts.
std::string rejection(const EhaParams& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EhaParamsValidate, AcceptsThePaperValues) { EXPECT_EQ(rejection(EhaParams{}), ""); }

TEST(EhaParamsValidate, CoversEveryField) {
  // 16 doubles in the struct; a new field must get a row in the table.
  EXPECT_EQ(sizeof(EhaParams), 16 * sizeof(double));
  EXPECT_EQ(kFields.size(), 16u);
}

TEST(EhaParamsValidate, RejectsEachBadFieldByName) {
  for (const FieldCase& c : kFields) {
    for (double bad : c.rejected) {
      EhaParams p;
      p.*c.field = bad;
      const std::string msg = rejection(p);
      EXPECT_NE(msg.find(std::string("plant.") + c.name), std::string::npos)
          << c.name << " = " << bad << " gave \"" << msg << "\"";
    }
    for (double ok : c.accepted) {
      EhaParams p;
      p.*c.field = ok;
      EXPECT_EQ(rejection(p), "") << c.name << " = " << ok;
    }
  }
}

TEST(EhaParamsValidate, DeadZoneEdgesMustBeOrdered) {
  EhaParams p;
  p.deadzone_left_V = 0.5;
  p.deadzone_right_V = 0.5;  // delta_l == delta_r
  const std::string msg = rejection(p);
  EXPECT_NE(msg.find("plant.deadzone_left_V"), std::string::npos) << msg;
  EXPECT_NE(msg.find("plant.deadzone_right_V"), std::string::npos) << msg;
  p.deadzone_left_V = 1.0;  // delta_l > delta_r
  EXPECT_NE(rejection(p), "");
  p.deadzone_left_V = 0.4999;
  EXPECT_EQ(rejection(p), "");
}

TEST(EhaParamsValidate, MessageNamesTheValue) {
  EhaParams p;
  p.load_mass_kg = -3.25;
  EXPECT_NE(rejection(p).find("-3.25"), std::string::npos) << rejection(p);
}

TEST(EhaPlant, ConstructorValidates) {
  EhaParams p;
  p.piston_area_m2 = 0.0;
  EXPECT_THROW(EhaPlant{p}, std::invalid_argument);
}

TEST(DerivedQuantities, MatchEquations2aTo2cAndThreeAtRest) {
  // Paper, section 5.
  const double Ps = 7e6, rho = 850.0, Cd = 0.6, w = 2.5e-2, Ap = 1.1e-3, Ctp = 2e-12;
  const double beta = 700e6, Vt = 4.4e-4, M = 50.0, B = 100.0, K = 75.0, kl = 1.8e-6, kr = 2.2e-6;
  const double a0 = 4 * beta * Ctp * K / (Vt * M);                                           // eq. (2a)
  const double a1 = K / M + 4 * beta * Ap * Ap / (Vt * M) + 4 * beta * Ctp * B / (Vt * M);  // eq. (2b)
  const double a2 = B / M + 4 * beta * Ctp / Vt;                                             // eq. (2c)
  const double b_left = 4 * beta * Ap / (Vt * M) * Cd * w * kl * std::sqrt(Ps / rho);        // eq. (3), x = 0
  const double b_right = 4 * beta * Ap / (Vt * M) * Cd * w * kr * std::sqrt(Ps / rho);
  // Hand-computed magnitudes, so that a wrong formula above cannot pass unnoticed.
  EXPECT_NEAR(a0, 19.09, 0.01);
  EXPECT_NEAR(a1, 154027.0, 1.0);
  EXPECT_NEAR(a2, 14.727, 0.001);

  const DerivedQuantities q = derived_quantities(EhaParams{});
  EXPECT_NEAR(q.a.a0, a0, 1e-12 * a0);
  EXPECT_NEAR(q.a.a1, a1, 1e-12 * a1);
  EXPECT_NEAR(q.a.a2, a2, 1e-12 * a2);
  EXPECT_NEAR(q.b_at_rest_left, b_left, 1e-12 * b_left);
  EXPECT_NEAR(q.b_at_rest_right, b_right, 1e-12 * b_right);
  EXPECT_NEAR(q.b_at_rest_left, 343.0, 0.5);
  EXPECT_NEAR(q.b_at_rest_right, 419.3, 0.5);
  EXPECT_NEAR(q.omega_h_hz, std::sqrt(a1) / (2 * std::numbers::pi), 1e-12 * q.omega_h_hz);
  EXPECT_NEAR(q.omega_h_hz, 62.5, 0.1);

  const LinearCoefficients c = EhaPlant{EhaParams{}}.coefficients();
  EXPECT_EQ(c.a0, q.a.a0);
  EXPECT_EQ(c.a1, q.a.a1);
  EXPECT_EQ(c.a2, q.a.a2);
}

TEST(DerivedQuantities, FollowTheParameters) {
  EhaParams p;
  p.load_mass_kg = 100.0;  // a heavier load without a spring
  p.load_stiffness_N_m = 0.0;
  const DerivedQuantities q = derived_quantities(p);
  EXPECT_EQ(q.a.a0, 0.0);
  EXPECT_NEAR(q.a.a1, 4 * 700e6 * (1.1e-3 * 1.1e-3 + 2e-12 * 100.0) / (4.4e-4 * 100.0), 1e-6);
  EXPECT_NEAR(q.a.a2, 1.0 + 4 * 700e6 * 2e-12 / 4.4e-4, 1e-12);
  EXPECT_NEAR(q.b_at_rest_right, 419.3 / 2.0, 0.3);
}

}  // namespace
}  // namespace ehagp
