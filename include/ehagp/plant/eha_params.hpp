#pragma once
// Physical parameters of the electrohydraulic actuator (paper, section 5) and
// the coefficients derived from them (paper, eqs. 2a-2c).

#include <string_view>

namespace ehagp {

struct EhaParams {
  double supply_pressure_Pa = 7.0e6;        // Ps
  double fluid_density_kg_m3 = 850.0;       // rho
  double discharge_coefficient = 0.6;       // Cd, dimensionless
  double orifice_width_m = 2.5e-2;          // omega, area gradient of the spool
  double piston_area_m2 = 1.1e-3;           // Ap
  double leakage_coefficient_m3_sPa = 2e-12;  // Ctp, total leakage
  double bulk_modulus_Pa = 700.0e6;         // beta_e
  double total_volume_m3 = 4.4e-4;          // Vt
  double load_mass_kg = 50.0;               // M (Mt in the paper)
  double load_damping_Ns_m = 100.0;         // B
  double load_stiffness_N_m = 75.0;         // K
  double valve_gain_left_m_V = 1.8e-6;      // kl, spool slope for u <= delta_l
  double valve_gain_right_m_V = 2.2e-6;     // kr, spool slope for u >= delta_r
  double deadzone_left_V = -1.1;            // delta_l
  double deadzone_right_V = 0.9;            // delta_r
  // First-order spool lag: the valve follows u through 1/(1 + s/(2 pi f_v)) before
  // the dead zone. 0 = off: the plant is exactly the third-order model of eq. (1).
  double valve_bandwidth_hz = 0.0;          // f_v, Hz

  // Throws std::invalid_argument naming the field (as section.field), its value
  // and the allowed range; section is "plant" for the true plant, "nominal" for a model.
  void validate(std::string_view section = "plant") const;
};

// Linear coefficients of x''' = -a0 x - a1 x' - a2 x'' + ... (eqs. 2a-2c).
struct LinearCoefficients {
  double a0 = 0.0;  // 1/s^3
  double a1 = 0.0;  // 1/s^2
  double a2 = 0.0;  // 1/s
};

LinearCoefficients linear_coefficients(const EhaParams& p);

// 4 beta_e Ap Cd omega / (Vt M): the factor of xv sqrt(...) in eqs. (1), (3), 1/(s^3 m) per m of spool.
double flow_gain(const EhaParams& p);

// Quantities a user wants before tuning (`ehagp params`).
struct DerivedQuantities {
  LinearCoefficients a;
  double omega_h_hz = 0.0;         // natural frequency of the linear part, sqrt(a1)/(2 pi)
  double b_at_rest_left = 0.0;     // d x'''/d u at x = 0, left of the dead zone, m/(s^3 V)
  double b_at_rest_right = 0.0;    // same, right of the dead zone
};

DerivedQuantities derived_quantities(const EhaParams& p);

// The one list of DerivedQuantities' names and units (the CLI's `params` and the
// Python module's params() both print from it): visit(name, value, unit) per field.
template <class Visit>
void visit_derived_quantities(const DerivedQuantities& q, Visit&& visit) {
  visit("a0", q.a.a0, "1/s^3");
  visit("a1", q.a.a1, "1/s^2");
  visit("a2", q.a.a2, "1/s");
  visit("omega_h_hz", q.omega_h_hz, "Hz");
  visit("b_at_rest_left", q.b_at_rest_left, "m/(s^3 V)");
  visit("b_at_rest_right", q.b_at_rest_right, "m/(s^3 V)");
}

}  // namespace ehagp
