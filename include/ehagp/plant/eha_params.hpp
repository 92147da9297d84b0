#pragma once
// Physical parameters of the electrohydraulic actuator (paper, section 5) and
// the coefficients derived from them (paper, eqs. 2a-2c).

#include <array>
#include <cstddef>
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

// The amplifier limit the envelope assumes when a scenario sets none (controller.u_max_V = 0):
// the +-10 V of a real valve amplifier (docs/rig.md, docs/envelope.md).
inline constexpr double kAssumedAmplifierLimitV = 10.0;

// The frequencies at which `ehagp params` gives the feasible cosine amplitude, with their
// names in its list (visit_derived_quantities); the envelope study's grid (docs/envelope.md).
struct EnvelopeFrequency {
  double hz;
  const char* name;
};
inline constexpr std::array<EnvelopeFrequency, 6> kEnvelopeFrequencies{{
    {0.03, "A_max_0.03hz"},
    {0.1, "A_max_0.1hz"},
    {0.3, "A_max_0.3hz"},
    {1.0, "A_max_1hz"},
    {3.0, "A_max_3hz"},
    {10.0, "A_max_10hz"},
}};

// What the actuator can do with its amplifier at +-u_max_V (docs/envelope.md).
struct Envelope {
  double u_max_V = 0.0;  // the amplifier limit assumed
  // Steady no-load velocity at u = +u_max (extending) and u = -u_max (retracting): at PL = 0 the
  // flow of eq. (3) through the spool of eq. (4), Cd w k (|u| - |delta|) sqrt(Ps / rho), moves the
  // piston at flow / Ap (leakage and B x' / Ap << Ps neglected: 1e-3 relative on the paper's plant);
  // 0 when u_max does not leave the dead zone. m/s.
  double v_max_extend_m_s = 0.0;
  double v_max_retract_m_s = 0.0;
  double a_max_m_s2 = 0.0;  // Ps Ap / M: the whole supply pressure on the piston, against the mass alone
  // x_d = A (1 - cos 2 pi f t) peaks at the speed 2 pi f A both ways: A <= min(v_max) / (2 pi f), m,
  // at each of kEnvelopeFrequencies.
  std::array<double, kEnvelopeFrequencies.size()> cosine_amplitude_max_m{};
};

// The envelope of plant p with the amplifier at +-u_max_V; throws std::invalid_argument unless u_max_V > 0.
Envelope actuator_envelope(const EhaParams& p, double u_max_V);

// The feasible amplitude A of x_d = A (1 - cos 2 pi f t) at frequency_hz (> 0, else std::invalid_argument):
// min(v_max) / (2 pi f), m.
double cosine_amplitude_max_m(const Envelope& e, double frequency_hz);

// Quantities a user wants before tuning (`ehagp params`).
struct DerivedQuantities {
  LinearCoefficients a;
  double omega_h_hz = 0.0;         // natural frequency of the linear part, sqrt(a1)/(2 pi)
  // Damping ratio of the hydraulic mode, a2 / (2 sqrt(a1)): the pair of s^2 + a2 s + a1, exact for
  // a0 = 0; with a0 << a1 a2 (s^3 + a2 s^2 + a1 s + a0) the pair moves by a relative O(a0 / (a1 a2)).
  double zeta_h = 0.0;
  double b_at_rest_left = 0.0;     // d x'''/d u at x = 0, left of the dead zone, m/(s^3 V)
  double b_at_rest_right = 0.0;    // same, right of the dead zone
  Envelope envelope;               // at the amplifier limit asked for
};

// u_max_V: the amplifier limit of the envelope (> 0; a scenario's u_max_V = 0, no limit, means
// kAssumedAmplifierLimitV: amplifier_limit_V() in scenario/envelope_check.hpp).
DerivedQuantities derived_quantities(const EhaParams& p, double u_max_V = kAssumedAmplifierLimitV);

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
  visit("zeta_h", q.zeta_h, "1");
  visit("u_max_V", q.envelope.u_max_V, "V");
  visit("v_max_extend", q.envelope.v_max_extend_m_s, "m/s");
  visit("v_max_retract", q.envelope.v_max_retract_m_s, "m/s");
  visit("a_max", q.envelope.a_max_m_s2, "m/s^2");
  for (std::size_t i = 0; i < kEnvelopeFrequencies.size(); ++i) {
    visit(kEnvelopeFrequencies[i].name, q.envelope.cosine_amplitude_max_m[i], "m");
  }
}

}  // namespace ehagp
