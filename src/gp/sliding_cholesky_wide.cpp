// SlidingCholesky's removal pass in 512-bit vectors in its AVX-512 copy (this
// file has no -mprefer-vector-width=256; see factor_pass.hpp).
#include "factor_pass.hpp"
#include "simd_clones.hpp"

namespace ehagp::factor_pass {

EHAGP_SIMD_CLONES
void update_and_solve_wide(const Slots& old_u, std::size_t first, std::size_t n, double* w, double* inverse_pivots,
                           double gamma, double* weights, double z, double* b,
                           SlidingCholesky::SolveProducts& products) noexcept {
  update_and_solve_body(old_u, first, n, w, inverse_pivots, gamma, weights, z, b, products);
}

}  // namespace ehagp::factor_pass
