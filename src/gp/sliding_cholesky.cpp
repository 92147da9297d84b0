#include "ehagp/gp/sliding_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "simd_clones.hpp"  // the O(n^2) loops below, for several x86-64 levels

// The loops over the rows of B columns carry no dependence from row to row
// (the columns are distinct slots, w and b other arrays): vectorize them.
#if defined(__clang__)
#define EHAGP_INDEPENDENT_ROWS _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define EHAGP_INDEPENDENT_ROWS _Pragma("GCC ivdep")
#else
#define EHAGP_INDEPENDENT_ROWS
#endif

namespace ehagp {
namespace {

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

ColumnUpdate column_update(double p, double inverse_pivot, double& gamma) noexcept {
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

// b <- U^-1 b over columns 0..columns-1 of a unit factor of order n, four
// columns per pass over b (then two, then one), as update_and_solve() does.
EHAGP_SIMD_CLONES
void forward_substitution(Slots u, std::size_t columns, std::size_t n,
                          double* __restrict b) noexcept {
  std::size_t j = 0;
  for (; j + 4 <= columns; j += 4) {
    const double* const cols[4] = {u[j], u[j + 1], u[j + 2], u[j + 3]};
    forward_columns<4>(cols, n - j, b + j);
  }
  if (j + 2 <= columns) {
    const double* const cols[2] = {u[j], u[j + 1]};
    forward_columns<2>(cols, n - j, b + j);
    j += 2;
  }
  if (j < columns) {
    const double* const cols[1] = {u[j]};
    forward_columns<1>(cols, n - j, b + j);
  }
}

EHAGP_SIMD_CLONES
void back_substitution(Slots u, std::size_t n, double* __restrict b) noexcept {
  for (std::size_t j = n; j-- > 0;) {
    const double* __restrict c = u[j];
    double s = b[j];
    for (std::size_t t = 1; t < n - j; ++t) s -= c[t] * b[j + t];
    b[j] = s;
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
  ColumnUpdate c[B];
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
EHAGP_SIMD_CLONES
void update_and_solve(Slots old_u, std::size_t first, std::size_t n, double* __restrict w,
                      double* __restrict inverse_pivots, double gamma, double* __restrict weights,
                      double z, double* __restrict b, SlidingCholesky::SolveProducts& products) noexcept {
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

// Left-looking U D U^T; pivots[j] = d_j as they come.
EHAGP_SIMD_CLONES
bool left_looking_factorization(Slots u, std::size_t n, double* __restrict inverse_pivots,
                                double* __restrict pivots) noexcept {
  for (std::size_t j = 0; j < n; ++j) {
    double* __restrict cj = u[j];
    const std::size_t m = n - j;
    for (std::size_t k = 0; k < j; ++k) {
      const double* __restrict ck = u[k] + (j - k);  // rows j.. of column k
      const double f = ck[0] * pivots[k];            // U_jk d_k
      for (std::size_t t = 0; t < m; ++t) cj[t] -= f * ck[t];
    }
    const double d = cj[0];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    pivots[j] = d;
    inverse_pivots[j] = 1.0 / d;
    cj[0] = 1.0;
    for (std::size_t t = 1; t < m; ++t) cj[t] /= d;
  }
  return true;
}

}  // namespace

namespace {

std::size_t whole_lines(std::size_t n) noexcept { return (n + kLine - 1) / kLine * kLine; }

}  // namespace

void advise_huge_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
  (void)madvise(p, bytes, MADV_HUGEPAGE);  // advice only: without huge pages the factor works the same
#else
  (void)p;
  (void)bytes;
#endif
}

SlidingCholesky::SlidingCholesky(std::size_t capacity)
    : capacity_(capacity),
      slots_(whole_lines(capacity)),
      data_(slots_ * (slots_ + 1)),
      inverse_pivots_(capacity),
      update_(capacity + kLine),
      solve_(capacity + kLine),
      scratch_(capacity) {}

void SlidingCholesky::forward_solve(std::span<double> b) const noexcept {
  forward_substitution(Slots{const_cast<double*>(data_.data()), slots_, head_}, size_, size_, b.data());
}

void SlidingCholesky::backward_solve(std::span<double> b) const noexcept {
  back_substitution(Slots{const_cast<double*>(data_.data()), slots_, head_}, size_, b.data());
}

void SlidingCholesky::append(std::span<const double> solved, double pivot, std::size_t written_from) noexcept {
  const std::size_t n = size_;
  for (std::size_t j = 0; j < std::min(written_from, n); ++j) column(j)[n - j] = solved[j] * inverse_pivots_[j];
  column(n)[0] = 1.0;
  inverse_pivots_[n] = 1.0 / pivot;
  size_ = n + 1;
}

SlidingCholesky::SolveProducts SlidingCholesky::remove(std::size_t index, std::span<double> weights,
                                                       std::span<double> b) noexcept {
  const std::size_t n = size_;
  const std::size_t r = index;
  const Slots old_u{data_.data(), slots_, head_};
  // The trailing block must become U33' D3' U33'^T = U33 D3 U33^T + d_r u u^T,
  // u the removed column below row r; u[i - r - 1] and b'[i - 1] (old row i)
  // are placed to start a cache line where the factor's row i does. Column 0
  // is so placed in its slot, which no column uses after the removal: u is
  // updated there in place; a column r > 0 is copied out first (its slot
  // takes column r - 1).
  double* u = r == 0 ? old_u[0] + 1 : update_.data() + (head_ + r + 1) % kLine;
  const bool in_place = !b.empty() && reinterpret_cast<std::uintptr_t>(b.data()) % (kLine * sizeof(double)) ==
                                          rhs_line_offset() * sizeof(double);
  double* rhs = in_place ? b.data() : solve_.data() + rhs_line_offset();
  if (r != 0) std::copy(old_u[r] + 1, old_u[r] + (n - r), u);
  const double gamma = inverse_pivots_[r];
  const double z = weights[r];
  // Columns left of r lose row r and move one slot on, into the freed slot
  // of column r, so that after head_ + 1 every column is in its slot.
  for (std::size_t k = r; k-- > 0;) {
    const double* src = old_u[k];
    double* dst = old_u[k + 1];
    std::copy(src, src + (r - k), dst);
    std::copy(src + (r - k + 1), src + (n - k), dst + (r - k));
  }
  if (b.empty()) {
    std::fill(rhs, rhs + (n - 1), 0.0);
  } else if (!in_place) {
    std::copy(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n - 1), rhs);
  }
  head_ = head_ + 1 == slots_ ? 0 : head_ + 1;
  size_ = n - 1;
  forward_substitution(Slots{data_.data(), slots_, head_}, r, size_, rhs);  // the columns left of r
  SolveProducts p;
  for (std::size_t i = 0; i < r; ++i) add_products(p, rhs[i], inverse_pivots_[i], weights[i]);  // unchanged there
  // Old column j > r is in the slot of new column j - 1.
  update_and_solve(old_u, r + 1, n, u, inverse_pivots_.data(), gamma, weights.data(), z, rhs, p);
  if (b.empty()) return {};
  if (!in_place) std::copy(rhs, rhs + (n - 1), b.begin());
  return p;
}

SlidingCholesky::SolveProducts SlidingCholesky::products(std::span<const double> v,
                                                         std::span<const double> weights) const noexcept {
  SolveProducts p;
  for (std::size_t i = 0; i < size_; ++i) add_products(p, v[i], inverse_pivots_[i], weights[i]);
  return p;
}

bool SlidingCholesky::factorize() noexcept {
  return left_looking_factorization(Slots{data_.data(), slots_, head_}, size_, inverse_pivots_.data(),
                                    scratch_.data());
}

}  // namespace ehagp
