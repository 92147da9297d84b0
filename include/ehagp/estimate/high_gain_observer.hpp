#pragma once
// Baseline: linear high-gain observer of order n, z' = A z + l (f - z_0) with
// all n+1 error poles at -omega, discretized by pole matching in the
// predictor-corrector ("current") form
//   z^- = Phi(tau) z,   z = z^- + K(tau) (y - z^-_0),
// K placing every eigenvalue of (I - K C) Phi(tau) at theta = exp(-omega tau).
// Stable for every omega tau > 0 and exact (after its transient) for
// polynomials of degree <= n. In the scaled state D z, D = diag(tau^i), Phi
// becomes Phi(1), so K_i = Khat_i(theta) / tau^i with Khat by Ackermann's formula
//   Khat = (Phi(1) - theta I)^(n+1) O^-1 e_n,  O_{mj} = (m+1)^j / j!  (rows C Phi(1)^(m+1)).
// For n = 1 this is the critically damped alpha-beta filter
// alpha = 1 - theta^2, beta = (1 - theta)^2.

#include "ehagp/estimate/differentiator_base.hpp"

namespace ehagp {

class HighGainObserver final : public DifferentiatorBase {
 public:
  HighGainObserver(int order, double bandwidth_rad_s);

  // Correction gains K(tau) (K_i has units 1/s^i); exposed for tests.
  Vector gains(double tau) const noexcept;

 private:
  void advance(double y, double tau) noexcept override;

  double bandwidth_;
  Vector ackermann_{};  // O^-1 e_n, independent of tau
  Vector gain_{};
  double gain_tau_ = -1.0;  // tau for which gain_ was computed
};

}  // namespace ehagp
