#include "ehagp/plant/eha_params.hpp"

#include <algorithm>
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

Envelope actuator_envelope(const EhaParams& p, double u_max_V) {
  require_positive("amplifier limit u_max_V", u_max_V);
  Envelope e;
  e.u_max_V = u_max_V;
  // Eq. (4): the spool outside the dead zone; eq. (3) at PL = 0: Q = Cd w xv sqrt(Ps / rho); x' = Q / Ap.
  const double speed_per_spool_m = p.discharge_coefficient * p.orifice_width_m *
                                   std::sqrt(p.supply_pressure_Pa / p.fluid_density_kg_m3) / p.piston_area_m2;
  e.v_max_extend_m_s = speed_per_spool_m * p.valve_gain_right_m_V * std::max(0.0, u_max_V - p.deadzone_right_V);
  e.v_max_retract_m_s = speed_per_spool_m * p.valve_gain_left_m_V * std::max(0.0, u_max_V + p.deadzone_left_V);
  e.a_max_m_s2 = p.supply_pressure_Pa * p.piston_area_m2 / p.load_mass_kg;
  for (std::size_t i = 0; i < kEnvelopeFrequencies.size(); ++i) {
    e.cosine_amplitude_max_m[i] = cosine_amplitude_max_m(e, kEnvelopeFrequencies[i].hz);
  }
  return e;
}

double cosine_amplitude_max_m(const Envelope& e, double frequency_hz) {
  require_positive("cosine frequency", frequency_hz);
  return std::min(e.v_max_extend_m_s, e.v_max_retract_m_s) / (2.0 * std::numbers::pi * frequency_hz);
}

DerivedQuantities derived_quantities(const EhaParams& p, double u_max_V) {
  DerivedQuantities q;
  q.a = linear_coefficients(p);
  q.omega_h_hz = std::sqrt(q.a.a1) / (2.0 * std::numbers::pi);
  q.zeta_h = q.a.a2 / (2.0 * std::sqrt(q.a.a1));
  q.envelope = actuator_envelope(p, u_max_V);
  const double gain = flow_gain(p);
  const double root_at_rest = std::sqrt(p.supply_pressure_Pa / p.fluid_density_kg_m3);  // PL = 0
  q.b_at_rest_left = gain * p.valve_gain_left_m_V * root_at_rest;    // eq. (3), u < delta_l
  q.b_at_rest_right = gain * p.valve_gain_right_m_V * root_at_rest;  // eq. (3), u > delta_r
  return q;
}

}  // namespace ehagp
