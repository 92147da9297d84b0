#include "ehagp/ident/identified_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace ehagp {

KnownParams parse_known(const std::string& list) {
  KnownParams k;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const std::size_t eq = item.find('=');
    const std::string key(item.substr(0, eq));
    const std::string text = eq == std::string_view::npos ? std::string{} : std::string(item.substr(eq + 1));
    std::optional<double>* slot = nullptr;
    if (key == "A_p") slot = &k.piston_area_m2;
    if (key == "M") slot = &k.load_mass_kg;
    if (key == "V_t") slot = &k.total_volume_m3;
    if (key == "P_s") slot = &k.supply_pressure_Pa;
    if (slot == nullptr) {
      throw std::invalid_argument("--known: \"" + key + "\" is not a known parameter: allowed are A_p (m^2), M (kg), "
                                  "V_t (m^3), P_s (Pa), as KEY=VALUE,...");
    }
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument("--known: " + key + " = \"" + text + "\" is not allowed: it must be a number > 0");
    }
    *slot = v;
  }
  return k;
}

EhaParams plant_from_identified(const IdentifiedModel& m, const KnownParams& known) {
  EhaParams p;
  p.piston_area_m2 = known.piston_area_m2.value_or(p.piston_area_m2);
  p.load_mass_kg = known.load_mass_kg.value_or(p.load_mass_kg);
  p.total_volume_m3 = known.total_volume_m3.value_or(p.total_volume_m3);
  p.supply_pressure_Pa = known.supply_pressure_Pa.value_or(p.supply_pressure_Pa);
  const double M = p.load_mass_kg, Ap = p.piston_area_m2, Vt = p.total_volume_m3, K = p.load_stiffness_N_m;
  const double spring = m.a1 - K / M;  // the hydraulic part of a1
  if (!(spring > 0.0) || !(m.a2 >= 0.0) || !(m.b_left > 0.0) || !(m.b_right > 0.0) ||
      !(m.deadzone_left_V < m.deadzone_right_V)) {
    std::ostringstream os;
    os << "no physical plant has a1 = " << m.a1 << " (must exceed K/M = " << K / M << "), a2 = " << m.a2
       << " (>= 0), b_left = " << m.b_left << ", b_right = " << m.b_right << " (> 0), dead zone [" << m.deadzone_left_V
       << ", " << m.deadzone_right_V << "] V (left < right)";
    throw std::invalid_argument(os.str());
  }
  // Eqs. (2b), (2c) with B = M (a2 - 4 beta Ctp / Vt) substituted: alpha beta^2 - gamma beta + spring = 0.
  double ctp = p.leakage_coefficient_m3_sPa;
  const double c1 = 4.0 / (Vt * M);
  const double alpha = c1 * 4.0 * ctp * ctp * M / Vt;
  const double gamma = c1 * (Ap * Ap + ctp * M * m.a2);
  const double disc = gamma * gamma - 4.0 * alpha * spring;
  double beta = disc >= 0.0 ? 2.0 * spring / (gamma + std::sqrt(disc)) : 0.0;  // the small, physical root
  double damping = M * (m.a2 - 4.0 * beta * ctp / Vt);
  if (disc < 0.0 || damping < 0.0) {
    // The leakage alone would damp more than a2: no load damping, and the leakage that gives a2.
    damping = 0.0;
    beta = spring / (c1 * Ap * Ap);
    ctp = m.a2 * Vt / (4.0 * beta);
  }
  p.bulk_modulus_Pa = beta;
  p.leakage_coefficient_m3_sPa = ctp;
  p.load_damping_Ns_m = damping;
  const double per_slope = flow_gain(p) * std::sqrt(p.supply_pressure_Pa / p.fluid_density_kg_m3);  // eq. (3) at rest
  p.valve_gain_left_m_V = m.b_left / per_slope;
  p.valve_gain_right_m_V = m.b_right / per_slope;
  p.deadzone_left_V = m.deadzone_left_V;
  p.deadzone_right_V = m.deadzone_right_V;
  return p;
}

IdentifiedModel identified_of(const EhaParams& p) {
  const DerivedQuantities q = derived_quantities(p);
  return IdentifiedModel{q.a.a1, q.a.a2, q.b_at_rest_left, q.b_at_rest_right, p.deadzone_left_V, p.deadzone_right_V};
}

}  // namespace ehagp
