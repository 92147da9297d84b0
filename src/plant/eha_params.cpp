#include "ehagp/plant/eha_params.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "ehagp/common/validate.hpp"

namespace ehagp {

void EhaParams::validate(std::string_view section) const {
  const auto key = [section](const char* name) { return std::string(section) + "." + name; };
  require_positive(key("supply_pressure_Pa"), supply_pressure_Pa);
  require_positive(key("fluid_density_kg_m3"), fluid_density_kg_m3);
  require_positive(key("discharge_coefficient"), discharge_coefficient);
  require_positive(key("orifice_width_m"), orifice_width_m);
  require_positive(key("piston_area_m2"), piston_area_m2);
  require_non_negative(key("leakage_coefficient_m3_sPa"), leakage_coefficient_m3_sPa);
  require_positive(key("bulk_modulus_Pa"), bulk_modulus_Pa);
  require_positive(key("total_volume_m3"), total_volume_m3);
  require_positive(key("load_mass_kg"), load_mass_kg);
  require_non_negative(key("load_damping_Ns_m"), load_damping_Ns_m);
  require_non_negative(key("load_stiffness_N_m"), load_stiffness_N_m);
  require_positive(key("valve_gain_left_m_V"), valve_gain_left_m_V);
  require_positive(key("valve_gain_right_m_V"), valve_gain_right_m_V);
  require_finite(key("deadzone_left_V"), deadzone_left_V);
  require_finite(key("deadzone_right_V"), deadzone_right_V);
  require_non_negative(key("valve_bandwidth_hz"), valve_bandwidth_hz);
  require_less(key("deadzone_left_V"), deadzone_left_V, key("deadzone_right_V"), deadzone_right_V);
}

LinearCoefficients linear_coefficients(const EhaParams& p) {
  const double c = 4.0 * p.bulk_modulus_Pa / (p.total_volume_m3 * p.load_mass_kg);  // 4 beta_e / (Vt M)
  LinearCoefficients a;
  a.a0 = c * p.leakage_coefficient_m3_sPa * p.load_stiffness_N_m;  // eq. (2a)
  a.a1 = p.load_stiffness_N_m / p.load_mass_kg + c * p.piston_area_m2 * p.piston_area_m2 +
         c * p.leakage_coefficient_m3_sPa * p.load_damping_Ns_m;  // eq. (2b)
  a.a2 = p.load_damping_Ns_m / p.load_mass_kg +
         4.0 * p.bulk_modulus_Pa * p.leakage_coefficient_m3_sPa / p.total_volume_m3;  // eq. (2c)
  return a;
}

double flow_gain(const EhaParams& p) {
  return 4.0 * p.bulk_modulus_Pa * p.piston_area_m2 * p.discharge_coefficient * p.orifice_width_m /
         (p.total_volume_m3 * p.load_mass_kg);
}

DerivedQuantities derived_quantities(const EhaParams& p) {
  DerivedQuantities q;
  q.a = linear_coefficients(p);
  q.omega_h_hz = std::sqrt(q.a.a1) / (2.0 * std::numbers::pi);
  const double gain = flow_gain(p);
  const double root_at_rest = std::sqrt(p.supply_pressure_Pa / p.fluid_density_kg_m3);  // PL = 0
  q.b_at_rest_left = gain * p.valve_gain_left_m_V * root_at_rest;    // eq. (3), u < delta_l
  q.b_at_rest_right = gain * p.valve_gain_right_m_V * root_at_rest;  // eq. (3), u > delta_r
  return q;
}

}  // namespace ehagp
