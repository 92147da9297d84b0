#pragma once
// What identification can see of the EHA, and a physical plant that has it.
//
// Seen from (u, y), the model of eqs. (1)-(3) at rest is
//   x''' = -a0 x - a1 x' - a2 x'' + b_r (u - delta_r)   (u >= delta_r)
//                                 + b_l (u - delta_l)   (u <= delta_l),  0 in the dead zone,
// times sqrt(1 - sgn(xv) PL / Ps) away from rest (eq. 3), PL = (M x'' + B x' + K x) / Ap.
// A physical EhaParams with those quantities is not unique: plant_from_identified
// takes Ap, M, Vt, Ps (known, or the paper's values), keeps rho, Cd, omega,
// K and Ctp at the paper's values, and solves eqs. (2b), (2c) for beta_e and B
// and eq. (3) for kl, kr. a0 = 4 beta_e Ctp K / (Vt M) then follows (eq. 2a):
// it is not identifiable (on the paper's plant a0 / a1 = 1.2e-4 1/s: a pole with an
// 8000 s time constant, invisible in an experiment of minutes).

#include <optional>
#include <string>

#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

struct IdentifiedModel {
  double a1 = 0.0;               // 1/s^2
  double a2 = 0.0;               // 1/s
  double b_left = 0.0;           // m/(s^3 V), input gain at rest left of the dead zone
  double b_right = 0.0;          // m/(s^3 V), right of it
  double deadzone_left_V = 0.0;  // delta_l
  double deadzone_right_V = 0.0;  // delta_r
};

// Physical parameters a rig engineer measures (drawings, scales, the supply gauge).
struct KnownParams {
  std::optional<double> piston_area_m2;    // A_p
  std::optional<double> load_mass_kg;      // M
  std::optional<double> total_volume_m3;   // V_t
  std::optional<double> supply_pressure_Pa;  // P_s
};

// "A_p=1.1e-3,M=50,V_t=4.4e-4,P_s=7e6" (any subset, any order); throws
// std::invalid_argument naming a bad key or value and the keys allowed.
KnownParams parse_known(const std::string& list);

// The paper's plant with the known values, beta_e, B, kl, kr and the dead zone
// chosen so that derived_quantities() gives back m (see above). Throws
// std::invalid_argument when no such plant exists (a1 <= K/M, a gain <= 0,
// delta_l >= delta_r). Allocation-free.
EhaParams plant_from_identified(const IdentifiedModel& m, const KnownParams& known);

// The identifiable quantities of a plant (the inverse of the above).
IdentifiedModel identified_of(const EhaParams& p);

}  // namespace ehagp
