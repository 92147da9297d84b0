#pragma once
// Levant's robust exact differentiator of order n (1..5) in three
// discretizations (docs/differentiator.md has the update equations):
//   kExplicitEuler  z <- z + h (A z - k(e))                   (forward Euler)
//   kProper         z <- Phi(h) z - h k(e)                     (Livne & Levant 2014)
//   kImplicit       z <- Phi(tau) z - tau k_c(s) - b(tau) k_n u,
//                   s = z_0(new) - y solved exactly, u in sgn(s)  (set-valued)
// with Phi(h)_{i,i+j} = h^j / j! the exact flow of the integrator chain and
// k_i(e) = lt_{n-i} L^((i+1)/(n+1)) |e|^((n-i)/(n+1)) sgn(e).

#include "ehagp/estimate/differentiator_base.hpp"

namespace ehagp {

class LevantDifferentiator final : public DifferentiatorBase {
 public:
  // Arguments as in DifferentiatorParams (validated there).
  LevantDifferentiator(int order, double lipschitz, LevantDiscretization discretization, int substeps);

 private:
  void advance(double y, double tau) noexcept override;
  void restart(double y) noexcept override { last_y_ = y; }

  // Explicit schemes: one error e = z_0 - y_{k-1}, substeps_ steps with the injection held.
  void step_explicit(double tau) noexcept;
  // Implicit scheme: Taylor prediction, then the exact solution of the injection.
  void step_implicit(double y, double tau) noexcept;

  LevantDiscretization discretization_;
  int substeps_;
  Vector gain_{};            // gain_[i] = lt_{n-i} L^((i+1)/(n+1))
  Vector sliding_weight_{};  // gamma_i: b_i(tau) = gamma_i tau^(n+1-i), implicit scheme
  double last_y_ = 0.0;  // the sample before this one
};

}  // namespace ehagp
