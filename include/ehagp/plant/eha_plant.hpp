#pragma once
// Third-order EHA model, paper eq. (1) with eq. (3), and the asymmetric valve
// dead zone of Bessa et al. (2010). The paper's eq. (1) lost a dot: the model is
//   x''' = -a^T x + (4 beta_e Ap / (Vt M)) Cd omega xv(u) sqrt((Ps - sgn(xv) PL) / rho).
// Allocation-free and exception-free: safe inside integrator stages. The
// derivative is defined here, inline, so that an integrator's stages (rk4_step)
// inline it; the constant divisions by Ap and rho are done once, at construction.

#include <cmath>
#include <cstdint>

#include "ehagp/plant/eha_params.hpp"
#include "ehagp/plant/state.hpp"

namespace ehagp {

// Run-time events of the plant model, counted rather than hidden.
struct PlantDiagnostics {
  std::uint64_t sqrt_clamps = 0;  // evaluations where Ps - sgn(xv) PL < 0 was clamped to 0
};

class EhaPlant {
 public:
  explicit EhaPlant(const EhaParams& params);  // validates

  const EhaParams& params() const { return params_; }
  const LinearCoefficients& coefficients() const { return a_; }

  // Spool displacement through the asymmetric dead zone, m.
  double spool_position(double u_V) const {
    // Asymmetric dead zone (Bessa et al. 2010).
    if (u_V <= params_.deadzone_left_V) return params_.valve_gain_left_m_V * (u_V - params_.deadzone_left_V);
    if (u_V >= params_.deadzone_right_V) return params_.valve_gain_right_m_V * (u_V - params_.deadzone_right_V);
    return 0.0;
  }

  // Load pressure PL = (M x'' + B x' + K x) / Ap, Pa.
  double load_pressure(const State& x) const;

  // State derivative [x', x'', x''']; counts a clamped square root in diag (if given).
  State derivatives(const State& x, double u_V, PlantDiagnostics* diag = nullptr) const {
    return State(x[1], x[2], jerk(x, u_V, diag));
  }

  // Jerk x''' alone (third component of derivatives).
  double jerk(const State& x, double u_V, PlantDiagnostics* diag = nullptr) const {
    const double xv = spool_position(u_V);
    double flow_term = 0.0;
    if (xv != 0.0) {
      bool clamped = false;
      flow_term = flow_gain_ * xv * flow_root(x, xv, &clamped);  // b(x,u) [u - d(u)], eqs. (1), (3)
      if (clamped && diag != nullptr) ++diag->sqrt_clamps;
    }
    return -a_.a0 * x[0] - a_.a1 * x[1] - a_.a2 * x[2] + flow_term;  // eq. (1)
  }

  // True input gain d x'''/d u (eq. 3 times the dead-zone slope); 0 inside the dead zone.
  double input_gain(const State& x, double u_V) const;

  // Lumped disturbance of eq. (11): d = x''' - f_hat - b_hat u.
  double disturbance(const State& x, double u_V, double f_hat, double b_hat, PlantDiagnostics* diag = nullptr) const;

 private:
  // The bracket of eq. (3) divided by rho, (Ps - sgn(xv) PL) / rho, as
  //   supply - sgn(xv) (stiffness x + damping x' + mass x''),
  // with PL = (M x'' + B x' + K x) / Ap: supply = Ps / rho, mass = M / (Ap rho), ...
  struct FlowRootCoefficients {
    double supply = 0.0;     // Ps / rho, m^2/s^2
    double mass = 0.0;       // M / (Ap rho), m
    double damping = 0.0;    // B / (Ap rho), m/s
    double stiffness = 0.0;  // K / (Ap rho), m/s^2
  };

  // sqrt((Ps - sgn(xv) PL) / rho) with the clamp at zero; sets *clamped.
  double flow_root(const State& x, double xv, bool* clamped) const {
    const double sign = (xv > 0.0) ? 1.0 : ((xv < 0.0) ? -1.0 : 0.0);
    const FlowRootCoefficients& c = root_;
    // Off the critical path of an integrator's stage: the sign (its products are exact, it is +-1)
    // and x, x' (x'' is the component that the previous stage has just changed) come first.
    const double drop = c.supply - ((sign * c.stiffness) * x[0] + (sign * c.damping) * x[1] + (sign * c.mass) * x[2]);
    *clamped = !(drop >= 0.0);  // also catches a NaN drop
    return *clamped ? 0.0 : std::sqrt(drop);
  }

  EhaParams params_;
  LinearCoefficients a_;
  double flow_gain_;  // 4 beta_e Ap Cd omega / (Vt M)
  FlowRootCoefficients root_;
};

}  // namespace ehagp
