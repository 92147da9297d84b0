#include "ehagp/plant/eha_plant.hpp"

namespace ehagp {

EhaPlant::EhaPlant(const EhaParams& params) : params_(params) {
  params_.validate();
  a_ = linear_coefficients(params_);
  flow_gain_ = flow_gain(params_);
  // The divisions of eq. (3) by Ap (in PL) and by rho, once here instead of at every evaluation.
  const double area_density = params_.piston_area_m2 * params_.fluid_density_kg_m3;
  root_.supply = params_.supply_pressure_Pa / params_.fluid_density_kg_m3;
  root_.mass = params_.load_mass_kg / area_density;
  root_.damping = params_.load_damping_Ns_m / area_density;
  root_.stiffness = params_.load_stiffness_N_m / area_density;
}

double EhaPlant::load_pressure(const State& x) const {
  return (params_.load_mass_kg * x[2] + params_.load_damping_Ns_m * x[1] + params_.load_stiffness_N_m * x[0]) /
         params_.piston_area_m2;
}

double EhaPlant::input_gain(const State& x, double u_V) const {
  const double xv = spool_position(u_V);
  double slope = 0.0;
  if (u_V <= params_.deadzone_left_V) slope = params_.valve_gain_left_m_V;
  if (u_V >= params_.deadzone_right_V) slope = params_.valve_gain_right_m_V;
  if (slope == 0.0) return 0.0;
  // At xv = 0 on the edge of the dead zone, take the side's own sign of the flow.
  const double side = (xv != 0.0) ? xv : (u_V >= params_.deadzone_right_V ? 1.0 : -1.0);
  bool clamped = false;
  return flow_gain_ * slope * flow_root(x, side, &clamped);
}

double EhaPlant::disturbance(const State& x, double u_V, double f_hat, double b_hat, PlantDiagnostics* diag) const {
  return jerk(x, u_V, diag) - f_hat - b_hat * u_V;  // eq. (11)
}

}  // namespace ehagp
