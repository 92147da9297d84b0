#pragma once
// Model-inverse feed-forward of the reference (controller.feedforward = "model-inverse",
// docs/envelope.md): the nominal third-order model of eq. (1) evaluated on the
// reference instead of the noisy estimates, and its asymmetric dead zone inverted.
//
//   f_hat(x_d) = -a^T x_d                                   (eq. 1, eqs. 2a-2c, at the reference)
//   B(u; x_d)  = b_r(x_d) (u - delta_r)   u >= delta_r      (eq. 3 with the dead zone,
//              = 0                        inside               Bessa et al. 2010)
//              = b_l(x_d) (u - delta_l)   u <= delta_l
//   b_{r,l}(x_d) = G k_{r,l} sqrt((Ps -+ PL(x_d)) / rho),  PL(x_d) = (M x_d'' + B x_d' + K x_d) / Ap
//
// The law asks for a jerk w (the numerator of eq. 12) and applies u = B^-1(w); inside
// |w| < w_0 the inverse blends linearly from delta_l to delta_r (a continuous inverse:
// the exact one jumps by delta_r - delta_l at w = 0 and chatters on sensor noise). Or, with a
// hold margin m > 0, the exact inverse stays on the branch of the reference's own demand
// x_d''' - f_hat(x_d) while u = delta + w / b is no more than m inside that branch's edge: at a
// hold the feedback's noise then moves u through the edge the reference needs instead of across
// the dead zone to the other one, where an edge the model puts wrong makes a relay of the valve.
// Plain values; allocation-free and noexcept after construction.

#include "ehagp/control/reference_sample.hpp"
#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

class ModelFeedforward {
 public:
  // nominal validated by the caller; blend_width_m_s3 = w_0 >= 0 (0: the exact, discontinuous inverse);
  // hold_margin_V = m >= 0, for the exact inverse only (0: the jump at w = 0).
  ModelFeedforward(const EhaParams& nominal, double blend_width_m_s3, double hold_margin_V = 0.0);

  // The input gains b_l, b_r at the reference's load pressure, m/(s^3 V).
  struct Gains {
    double left = 0.0;
    double right = 0.0;
  };
  Gains gains(const ReferenceSample& ref) const noexcept;

  // -a^T x_d: the model's drift at the reference, m/s^3 (eq. 1).
  double drift(const ReferenceSample& ref) const noexcept;
  // B(u; x_d), m/s^3: the model's input term.
  double input_term(double u, const Gains& g) const noexcept;
  // Shifts of the dead zone's edges, V (the valve basis's learned edge errors; zero: the model's edges).
  struct EdgeShift {
    double left = 0.0;
    double right = 0.0;
  };
  // u with B(u; x_d) = w outside the blend, continuous inside it, V; with the edges at delta_l + shift.left and
  // delta_r + shift.right; reference_branch: the sign of x_d''' - f_hat(x_d) (+1, -1; 0: none), which the hold
  // margin keeps.
  double inverse(double w, const Gains& g) const noexcept;
  double inverse(double w, const Gains& g, EdgeShift shift, int reference_branch = 0) const noexcept;

 private:
  LinearCoefficients a_;
  double flow_gain_;        // G = 4 beta_e Ap Cd omega / (Vt M)
  double k_left_;           // m/V
  double k_right_;
  double delta_left_;       // V
  double delta_right_;
  double supply_;           // Ps / rho
  double mass_;             // M / (Ap rho)
  double damping_;          // B / (Ap rho)
  double stiffness_;        // K / (Ap rho)
  double blend_;            // w_0, m/s^3
  double hold_margin_;      // m, V
};

}  // namespace ehagp
