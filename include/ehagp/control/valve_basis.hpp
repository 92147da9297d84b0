#pragma once
// The explicit basis of the valve's mismatch (gp.basis = "valve", docs/envelope.md "A GP with
// explicit basis functions"): known functions of the reference in which d*, the correction that
// makes the model-inverse feed-forward the true plant's inverse (sim/reference_residual.hpp), is
// linear in a few coefficients that are the plant's parameter errors.
//
// With r_hat = x_d''' + a_hat^T x_d (what the nominal model asks of the valve, eq. 1 at the
// reference), b_hat_{r,l}(x_d) the nominal input gains (eq. 3), and the true plant's
// r = x_d''' + a^T x_d, u* = delta_r + r / b_r on the right branch (r > 0), so that
//
//   d* = r_hat - b_hat_r (u* - delta_hat_r) = (1 - rho_r) r_hat - b_hat_r (delta_r - delta_hat_r) - rho_r (a - a_hat)^T x_d,
//   rho_r = b_hat_r / b_r = (beta_hat / beta) (k_hat_r / k_r) sqrt((Ps_hat - PL) / (Ps - PL)),
//
// the left branch alike. The bulk modulus enters a (eqs. 2a-2c) only through 4 beta_e / (Vt M):
// (a - a_hat)^T x_d = (beta / beta_hat - 1) h_beta, h_beta = a_hat0 x_d + (a_hat1 - K/M) x_d' + (a_hat2 - B/M) x_d''.
// So, with 1R = [r_hat > 0], 1L = [r_hat < 0],
//
//   h = (r_hat 1R, -b_hat_r 1R, r_hat 1L, -b_hat_l 1L, h_beta 1R, h_beta 1L),
//   beta = (1 - rho_r, delta_r - delta_hat_r, 1 - rho_l, delta_l - delta_hat_l, -rho_r eps, -rho_l eps),  eps = beta/beta_hat - 1,
//
// gives d* = h^T beta exactly up to rho's dependence on PL (PL/Ps < 1e-3 on the envelope grid) and
// where sign(r_hat) != sign(r) (a few ticks at each reversal); a mass error adds (M_hat/M - 1) (K x_d + B x_d')/M,
// left out (K/M, B/M are 1e-5 of a1). Checked against d* (tests/control/valve_basis_test.cpp).
// Plain values; noexcept and allocation-free after construction.

#include <array>
#include <cstddef>

#include "ehagp/control/model_feedforward.hpp"
#include "ehagp/control/reference_sample.hpp"
#include "ehagp/plant/eha_params.hpp"

namespace ehagp {

inline constexpr std::size_t kValveBasisSize = 6;

class ValveBasis {
 public:
  // nominal validated by the caller.
  explicit ValveBasis(const EhaParams& nominal);

  // h at the reference: r_hat = x_d''' - f_hat(x_d) (ModelFeedforward::drift), gains = ModelFeedforward::gains(ref).
  std::array<double, kValveBasisSize> operator()(const ReferenceSample& ref, double r_hat,
                                                 const ModelFeedforward::Gains& gains) const noexcept;

 private:
  double c0_;  // a_hat0: the beta_e part of a_hat, eq. (2a)
  double c1_;  // a_hat1 - K/M, eq. (2b)
  double c2_;  // a_hat2 - B/M, eq. (2c)
};

// The prior covariance of beta, row by row: the two branches share beta_e and Ps, so their coefficients
// are correlated. To first order in the relative errors e_beta, e_kr, e_kl, e_Ps (each of variance v),
// 1 - rho_r = e_beta + e_kr + e_Ps / 2, 1 - rho_l = e_beta + e_kl + e_Ps / 2, -rho eps = -e_beta on both branches:
// the gain coefficients have variance 2.25 v and correlation 1.25 / 2.25 = 0.56 with each other, the bulk-modulus
// ones variance v, correlation -1 / 1.5 = -0.67 with each gain one and 1 with each other (0.95 here, to keep B
// positive definite). gain_std is the gain coefficients' std (gp.basis_prior_std), the bulk-modulus ones' is
// gain_std / 1.5; the edges' (V) is gain_std.
//
// The spool (gp.basis_spool_share = s): the drive moves the spool c metres per volt, the flow follows the spool's
// travel past each land's lap, so k = K_q c and delta = lap / c on each side. A relative error e_c of c is common
// to both sides: e_k = e_c + e_q, e_delta = e_lap - e_c (e_q, e_lap per side), with s v of each relative
// variance v from e_c and (1 - s) v per side. Then, besides the above, the gain coefficients' correlation is
// (1.25 + s) / 2.25, the edges' sign(delta_r delta_l) s (both edges widen or narrow together), and each edge's
// with each gain coefficient -sign(delta) s / 1.5 (a weaker drive: lower gains, wider edges). s = 0: the edges
// independent (the Monte Carlo set's draws, ThePriorCorrelationsAreThoseOfTheMonteCarloPlants checks both).
// nominal: the model's dead-zone edges (their signs); spool_share in [0, 1), validated by the caller.
std::array<double, kValveBasisSize * kValveBasisSize> valve_prior_covariance(const EhaParams& nominal, double gain_std,
                                                                             double spool_share) noexcept;

}  // namespace ehagp
