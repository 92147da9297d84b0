#include "ehagp/control/model_feedforward.hpp"

#include <algorithm>
#include <cmath>

namespace ehagp {

ModelFeedforward::ModelFeedforward(const EhaParams& nominal, double blend_width_m_s3, double hold_margin_V)
    : a_(linear_coefficients(nominal)),
      flow_gain_(flow_gain(nominal)),
      k_left_(nominal.valve_gain_left_m_V),
      k_right_(nominal.valve_gain_right_m_V),
      delta_left_(nominal.deadzone_left_V),
      delta_right_(nominal.deadzone_right_V),
      supply_(nominal.supply_pressure_Pa / nominal.fluid_density_kg_m3),
      mass_(nominal.load_mass_kg / (nominal.piston_area_m2 * nominal.fluid_density_kg_m3)),
      damping_(nominal.load_damping_Ns_m / (nominal.piston_area_m2 * nominal.fluid_density_kg_m3)),
      stiffness_(nominal.load_stiffness_N_m / (nominal.piston_area_m2 * nominal.fluid_density_kg_m3)),
      blend_(blend_width_m_s3),
      hold_margin_(hold_margin_V) {}

ModelFeedforward::Gains ModelFeedforward::gains(const ReferenceSample& ref) const noexcept {
  // PL / rho at the reference; eq. (3)'s bracket for each sign of the spool, clamped at 0 as the plant does.
  const double load = mass_ * ref.acceleration + damping_ * ref.velocity + stiffness_ * ref.position;
  return {flow_gain_ * k_left_ * std::sqrt(std::max(supply_ + load, 0.0)),
          flow_gain_ * k_right_ * std::sqrt(std::max(supply_ - load, 0.0))};
}

double ModelFeedforward::drift(const ReferenceSample& ref) const noexcept {
  return -(a_.a0 * ref.position + a_.a1 * ref.velocity + a_.a2 * ref.acceleration);  // -a^T x_d, eq. (1)
}

double ModelFeedforward::input_term(double u, const Gains& g) const noexcept {
  if (u >= delta_right_) return g.right * (u - delta_right_);
  if (u <= delta_left_) return g.left * (u - delta_left_);
  return 0.0;
}

double ModelFeedforward::inverse(double w, const Gains& g) const noexcept { return inverse(w, g, EdgeShift{}); }

double ModelFeedforward::inverse(double w, const Gains& g, EdgeShift shift, int reference_branch) const noexcept {
  const double left = delta_left_ + shift.left;  // + 0.0: the model's edges to the bit
  const double right = delta_right_ + shift.right;
  if (blend_ <= 0.0) {  // the exact inverse; w = 0 (or no gain left) closes the spool in the dead zone's middle
    // The hold margin: on the reference's branch down to m inside its edge (a margin of 0 changes nothing).
    if (reference_branch > 0 && g.right > 0.0 && w > -hold_margin_ * g.right) return right + w / g.right;
    if (reference_branch < 0 && g.left > 0.0 && w < hold_margin_ * g.left) return left + w / g.left;
    if (w > 0.0 && g.right > 0.0) return right + w / g.right;
    if (w < 0.0 && g.left > 0.0) return left + w / g.left;
    return 0.5 * (left + right);
  }
  if (w >= blend_ && g.right > 0.0) return right + w / g.right;
  if (w <= -blend_ && g.left > 0.0) return left + w / g.left;
  // Linear between the two edges of the blend: continuous, monotone in w.
  const double lo = g.left > 0.0 ? left - blend_ / g.left : left;
  const double hi = g.right > 0.0 ? right + blend_ / g.right : right;
  return lo + (hi - lo) * (w + blend_) / (2.0 * blend_);
}

}  // namespace ehagp
