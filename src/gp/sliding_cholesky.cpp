#include "ehagp/gp/sliding_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "factor_pass.hpp"  // the loops, and the removal's pass
#include "simd_clones.hpp"  // the O(n^2) loops below, for several x86-64 levels

namespace ehagp {

namespace factor_pass {

EHAGP_SIMD_CLONES
void update_and_solve(const Slots& old_u, std::size_t first, std::size_t n, double* w, double* inverse_pivots,
                      double gamma, double* weights, double z, double* b,
                      SlidingCholesky::SolveProducts& products) noexcept {
  update_and_solve_body(old_u, first, n, w, inverse_pivots, gamma, weights, z, b, products);
}

}  // namespace factor_pass

using factor_pass::add_products;
using factor_pass::forward_columns;
using factor_pass::kLine;
using factor_pass::Slots;

namespace {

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
  const auto pass = n >= kWidePassFrom ? factor_pass::update_and_solve_wide : factor_pass::update_and_solve;
  pass(old_u, r + 1, n, u, inverse_pivots_.data(), gamma, weights.data(), z, rhs, p);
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
