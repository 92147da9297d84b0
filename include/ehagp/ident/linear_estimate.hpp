#pragma once
// The initial estimate of an identification: linear least squares on
// state-variable-filtered derivatives. Every signal goes through the same
// F(s) = lambda^4 / (s + lambda)^4 (exact zero-order-hold discretization), so
// F s^i y, i <= 3, exist without differentiating noise, and the model
//   F s^3 y = -a2 F s^2 y - a1 F s y + b_r F[max(u - delta_r, 0)] + b_l F[min(u - delta_l, 0)]
// is linear in (a1, a2, b_r, b_l) for given edges; the edges are the best pair on a
// 0.05 V grid (the least residual), coarser when u spans more than max_edges steps
// (bounded work: at most max_edges^2 / 2 pairs). The square-root factor of eq. (3) and a0
// are left out: the output-error fit (output_error_fit.hpp) refines this.

#include "ehagp/ident/experiment.hpp"
#include "ehagp/ident/identified_model.hpp"

namespace ehagp {

struct LinearEstimateOptions {
  double filter_bandwidth_hz = 100.0;  // lambda / (2 pi): above the hydraulic mode, below the noise
  double edge_step_V = 0.05;           // grid of the dead-zone edges (finest)
  std::size_t max_edges = 401;         // grid points at most over the range of u (+-10 V at 0.05 V)
  std::size_t max_rows = 20000;        // the regression uses every k-th filtered row, at most this many
};

// Rows [0, rows) of e. Throws IdentificationError when no grid pair gives a
// physical model (a1 > 0, gains > 0). Allocates O(rows x grid).
IdentifiedModel linear_estimate(const Experiment& e, std::size_t rows, const LinearEstimateOptions& options = {});

}  // namespace ehagp
