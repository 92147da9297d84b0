#pragma once
// The loops of SlidingCholesky (sliding_cholesky.cpp): its solves and the
// removal's pass, which sliding_cholesky.cpp compiles in 256-bit vectors and
// sliding_cholesky_wide.cpp in 512-bit ones (both for several x86-64 levels,
// simd_clones.hpp); the same operations lane by lane, so the same bits.
// Internal to src/gp.

#include <algorithm>
#include <cstddef>

#include "ehagp/gp/sliding_cholesky.hpp"

// The loops over the rows of B columns carry no dependence from row to row
// (the columns are distinct slots, w and b other arrays): vectorize them.
#if defined(__clang__)
#define EHAGP_INDEPENDENT_ROWS _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define EHAGP_INDEPENDENT_ROWS _Pragma("GCC ivdep")
#else
#define EHAGP_INDEPENDENT_ROWS
#endif

namespace ehagp::factor_pass {

constexpr std::size_t kLine = SlidingCholesky::kLine;

// Column slots of a SlidingCholesky, for the loops below.
struct Slots {
  double* data;
  std::size_t slots;
  std::size_t head;
  double* operator[](std::size_t col) const noexcept {
    const std::size_t s = head + col;
    return data + (s >= slots ? s - slots : s) * (slots + 1);
  }
};

// One column of the rank-one update U~ D~ U~^T = U D U^T + w w^T / gamma
// (method C1 with gamma = 1 / alpha): p = w_j after the columns before it,
// gamma' = gamma + p^2 / d_j, beta = p / (d_j gamma'), 1 / d~_j = gamma / (d_j gamma').
// gamma only grows (a sum of positive terms), and it is the only quantity
// carried from column to column besides w: one multiply-add on the serial
// chain per column, the division off it.
struct ColumnUpdate {
  double p, beta, inverse_pivot;
};

inline ColumnUpdate column_update(double p, double inverse_pivot, double& gamma) noexcept {
  const double q = p * inverse_pivot;
  const double grown = gamma + q * p;
  const double r = 1.0 / grown;
  const ColumnUpdate c{p, q * r, inverse_pivot * gamma * r};
  gamma = grown;
  return c;
}

// x, rounded to a double where it stands: GCC may not fuse it into the
// addition or subtraction that takes it (its default -ffp-contract=fast
// fuses across statements; a fused multiply-add rounds once).
[[gnu::always_inline]] inline double rounded(double x) noexcept {
#if defined(__GNUC__) && defined(__x86_64__)
  asm("" : "+x"(x));  // x is in a register here: an empty instruction the compiler cannot see through
#endif
  return x;
}

// The B x B diagonal block of B columns of a unit factor (cols[k]: column
// j + k, entry t - k for row j + t): b[t], t < B, solved, into bk too.
// Inlined into both solves below, each product rounded before it is
// subtracted: so that they round alike, and as this block did out of line,
// compiled for baseline x86-64 (without FMA).
template <std::size_t B>
[[gnu::always_inline]] inline void forward_diagonal_block(const double* const* cols, double* __restrict b,
                                                          double* __restrict bk) noexcept {
  for (std::size_t t = 0; t < B; ++t) {
    double s = b[t];
    for (std::size_t k = 0; k < t; ++k) s -= rounded(bk[k] * cols[k][t - k]);
    bk[t] = s;
    b[t] = s;
  }
}

// One entry of SlidingCholesky::SolveProducts, each product rounded before
// it is added: the same bits in a loop compiled with FMA or without.
[[gnu::always_inline]] inline void add_products(SlidingCholesky::SolveProducts& p, double v, double inverse_pivot,
                                                double weight) noexcept {
  p.vv += rounded(v * v * inverse_pivot);
  p.v_weights += rounded(v * weight);
}

// b[t] (row j + t, t < m = n - j) <- the forward substitution with B such
// columns: the same operations in the same order as the solve in
// update_columns(), so that a solve fused with a removal gives the same bits
// as forward_solve() after it.
template <std::size_t B>
[[gnu::always_inline]] inline void forward_columns(const double* const* cols, std::size_t m,
                                                   double* __restrict b) noexcept {
  double bk[B];
  forward_diagonal_block<B>(cols, b, bk);
  EHAGP_INDEPENDENT_ROWS
  for (std::size_t t = B; t < m; ++t) {
    double s = 0.0;
    for (std::size_t k = 0; k < B; ++k) s += bk[k] * cols[k][t - k];
    b[t] -= s;
  }
}

// Rows t = begin..end-1 of update_columns(), below its diagonal block.
template <std::size_t B>
[[gnu::always_inline]] inline void update_rows(double* const* cols, const ColumnUpdate* c, const double* bk,
                                               std::size_t begin, std::size_t end, double* __restrict wr,
                                               double* __restrict br) noexcept {
  EHAGP_INDEPENDENT_ROWS
  for (std::size_t t = begin; t < end; ++t) {
    double x = wr[t];
    double s = 0.0;
    for (std::size_t k = 0; k < B; ++k) {
      const double a = cols[k][t - k];
      x -= c[k].p * a;
      const double d = a + c[k].beta * x;
      cols[k][t - k] = d;
      s += bk[k] * d;
    }
    wr[t] = x;
    br[t] -= s;
  }
}

// B old columns j.. of the factor (cols[k]: old column j + k, entry t - k
// for old row j + t; m = n - j rows), updated in place by the rank-one term
// w w^T / gamma (wr[t]: w at old row j + t). Per entry: w_i -= p U_ij,
// U_ij += beta w_i (method C1). `weights` (entries j + k to j + k - 1) is
// updated as one more row of the factor, z its entry of w; br[t] (old row
// j + t) is forward-solved with the new columns as they come. B columns per
// pass over w and b: one load and store of each per B entries of the factor.
// `aligned`: the first row t >= B whose entries start a cache line (the
// same t in every column, w and b; see SlidingCholesky's storage). The new
// entries of b, 1 / D and weights are final here: their products go into
// `products` as they come, and the new row D^-1 b that append() adds next
// is written below each new column (entry m - k), the storage after its end.
template <std::size_t B>
[[gnu::always_inline]] inline void update_columns(double* const* cols, std::size_t j, std::size_t m,
                                                  std::size_t aligned, double* __restrict wr,
                                                  double* __restrict inverse_pivots, double& gamma,
                                                  double* __restrict weights, double& z, double* __restrict br,
                                                  SlidingCholesky::SolveProducts& products) noexcept {
  ColumnUpdate c[B]{};  // each entry is set before it is read (row t reads entries k < t)
  for (std::size_t t = 0; t < B; ++t) {  // the B x B diagonal block, row by row
    double x = wr[t];
    for (std::size_t k = 0; k < t; ++k) {
      const double a = cols[k][t - k];
      x -= c[k].p * a;
      cols[k][t - k] = a + c[k].beta * x;
    }
    c[t] = column_update(x, inverse_pivots[j + t], gamma);
    inverse_pivots[j + t - 1] = c[t].inverse_pivot;  // entry j + t - 1 was read before
  }
  double bk[B];
  forward_diagonal_block<B>(cols, br, bk);
  const std::size_t lead = std::min(aligned, m);
  update_rows<B>(cols, c, bk, B, lead, wr, br);  // fewer than a line
  update_rows<B>(cols, c, bk, lead, m, wr, br);  // whole lines
  for (std::size_t k = 0; k < B; ++k) {
    z -= c[k].p * weights[j + k];
    weights[j + k - 1] = weights[j + k] + c[k].beta * z;
  }
  for (std::size_t k = 0; k < B; ++k) {
    add_products(products, bk[k], inverse_pivots[j + k - 1], weights[j + k - 1]);
    cols[k][m - k] = bk[k] * inverse_pivots[j + k - 1];
  }
}

// Old columns j = first.. of the factor, updated in place by the rank-one
// term w w^T / gamma (w: the removed column below the removed row, w[i] for
// old row first + i); old column j, rows shifted up by one, is new column
// j - 1, and its inverse pivot goes from entry j to entry j - 1; weights and
// b (entries j to j - 1) as in update_columns(). Old row i starts a cache
// line in every column where (old_u.head + i) % kLine == 0, and so do
// w[i - first] and b[i - 1] (the callers place them so).
[[gnu::always_inline]] inline void update_and_solve_body(const Slots& old_u, std::size_t first, std::size_t n,
                                                         double* __restrict w, double* __restrict inverse_pivots,
                                                         double gamma, double* __restrict weights, double z,
                                                         double* __restrict b,
                                                         SlidingCholesky::SolveProducts& products) noexcept {
  const auto aligned_row = [&](std::size_t j, std::size_t from) {  // relative to j
    return from + (kLine - (old_u.head + j + from) % kLine) % kLine;
  };
  std::size_t j = first;
  for (; j + 4 <= n; j += 4) {
    double* const cols[4] = {old_u[j], old_u[j + 1], old_u[j + 2], old_u[j + 3]};
    update_columns<4>(cols, j, n - j, aligned_row(j, 4), w + (j - first), inverse_pivots, gamma, weights, z,
                      b + (j - 1), products);
  }
  if (j + 2 <= n) {
    double* const cols[2] = {old_u[j], old_u[j + 1]};
    update_columns<2>(cols, j, n - j, aligned_row(j, 2), w + (j - first), inverse_pivots, gamma, weights, z,
                      b + (j - 1), products);
    j += 2;
  }
  if (j < n) {
    double* const cols[1] = {old_u[j]};
    update_columns<1>(cols, j, n - j, aligned_row(j, 1), w + (j - first), inverse_pivots, gamma, weights, z,
                      b + (j - 1), products);
  }
}

// update_and_solve_body() in 256-bit vectors (sliding_cholesky.cpp) and in
// 512-bit ones (sliding_cholesky_wide.cpp): the first is faster while the
// factor's lines come from the caches, the second once they come from memory
// (more of them requested at once; docs/benchmarks.md, issue 25 round four).
void update_and_solve(const Slots& old_u, std::size_t first, std::size_t n, double* w, double* inverse_pivots,
                      double gamma, double* weights, double z, double* b,
                      SlidingCholesky::SolveProducts& products) noexcept;
void update_and_solve_wide(const Slots& old_u, std::size_t first, std::size_t n, double* w, double* inverse_pivots,
                           double gamma, double* weights, double z, double* b,
                           SlidingCholesky::SolveProducts& products) noexcept;

}  // namespace ehagp::factor_pass
