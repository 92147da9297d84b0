#include "ehagp/gp/sliding_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

// The O(n^2) loops are compiled for several x86-64 levels (AVX-512, AVX2+FMA,
// baseline); the best one for the CPU is chosen when the program loads, by an
// ifunc resolver that runs before a sanitizer's runtime starts, so sanitized
// builds (ASan, TSan) use the baseline only.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__SANITIZE_THREAD__)
#define EHAGP_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define EHAGP_SIMD_CLONES
#endif

namespace ehagp {
namespace {

// Column slots of a SlidingCholesky, for the loops below.
struct Slots {
  double* data;
  std::size_t capacity;
  std::size_t head;
  double* operator[](std::size_t col) const noexcept {
    const std::size_t s = head + col;
    return data + (s >= capacity ? s - capacity : s) * capacity;
  }
};

struct Rotation {
  double c, s;
};

// The Givens rotation that maps (a, x) to (sqrt(a^2 + x^2), 0).
Rotation givens(double a, double x) noexcept {
  const double inv = 1.0 / std::sqrt(a * a + x * x);
  return {a * inv, x * inv};
}

// Columns are processed two at a time: one pass over the right-hand side for
// both, which halves its loads and stores and the store-to-load stalls of a
// vector shifted by one element from column to column.
// b <- L^-1 b over columns 0..columns-1 of a factor of order n.
EHAGP_SIMD_CLONES
void forward_substitution(Slots l, std::size_t columns, std::size_t n,
                          double* __restrict b) noexcept {
  std::size_t j = 0;
  for (; j + 1 < columns; j += 2) {
    const double* __restrict p0 = l[j];
    const double* __restrict p1 = l[j + 1];
    const double b0 = b[j] / p0[0];
    const double b1 = (b[j + 1] - b0 * p0[1]) / p1[0];
    b[j] = b0;
    b[j + 1] = b1;
    for (std::size_t t = 2; t < n - j; ++t) b[j + t] -= b0 * p0[t] + b1 * p1[t - 1];
  }
  if (j < columns) {
    const double* __restrict p0 = l[j];
    const double b0 = b[j] / p0[0];
    b[j] = b0;
    for (std::size_t t = 1; t < n - j; ++t) b[j + t] -= b0 * p0[t];
  }
}

EHAGP_SIMD_CLONES
void back_substitution(Slots l, std::size_t n, double* __restrict b) noexcept {
  for (std::size_t j = n; j-- > 0;) {
    const double* __restrict c = l[j];
    double s = b[j];
    for (std::size_t t = 1; t < n - j; ++t) s -= c[t] * b[j + t];
    b[j] = s / c[0];
  }
}

// Old columns j = first.. of the factor, each rotated in place against x (the
// removed column below the removed row, x[i] for old row first + i) so that x
// becomes zero; old column j, rows shifted up by one, is new column j - 1.
// `solved` (entries j) gets the same rotations against z; b is forward-solved
// with the new columns (entries j - 1) as they come.
EHAGP_SIMD_CLONES
void rotate_and_solve(Slots old_l, std::size_t first, std::size_t n, double* __restrict x,
                      double* __restrict solved, double z, double* __restrict b) noexcept {
  std::size_t j = first;
  for (; j + 1 < n; j += 2) {
    double* __restrict p0 = old_l[j];
    double* __restrict p1 = old_l[j + 1];
    double* __restrict xr = x + (j - first);
    double* __restrict br = b + (j - 1);
    const Rotation g0 = givens(p0[0], xr[0]);
    p0[0] = g0.c * p0[0] + g0.s * xr[0];
    const double a01 = p0[1];
    p0[1] = g0.c * a01 + g0.s * xr[1];
    const double x1 = g0.c * xr[1] - g0.s * a01;
    const Rotation g1 = givens(p1[0], x1);
    p1[0] = g1.c * p1[0] + g1.s * x1;
    const double b0 = br[0] / p0[0];
    const double b1 = (br[1] - b0 * p0[1]) / p1[0];
    br[0] = b0;
    br[1] = b1;
    for (std::size_t t = 2; t < n - j; ++t) {
      const double a0 = p0[t];
      const double xi = xr[t];
      const double d0 = g0.c * a0 + g0.s * xi;
      const double xi1 = g0.c * xi - g0.s * a0;
      const double a1 = p1[t - 1];
      const double d1 = g1.c * a1 + g1.s * xi1;
      p0[t] = d0;
      p1[t - 1] = d1;
      xr[t] = g1.c * xi1 - g1.s * a1;
      br[t] -= b0 * d0 + b1 * d1;
    }
    for (const auto& [g, k] : {std::pair{g0, j}, std::pair{g1, j + 1}}) {
      const double yk = solved[k];
      solved[k - 1] = g.c * yk + g.s * z;
      z = g.c * z - g.s * yk;
    }
  }
  if (j < n) {  // the last column: a single entry
    double* p0 = old_l[j];
    const Rotation g = givens(p0[0], x[j - first]);
    p0[0] = g.c * p0[0] + g.s * x[j - first];
    b[j - 1] /= p0[0];
    solved[j - 1] = g.c * solved[j] + g.s * z;
  }
}

EHAGP_SIMD_CLONES
bool left_looking_cholesky(Slots l, std::size_t n) noexcept {
  for (std::size_t j = 0; j < n; ++j) {
    double* __restrict cj = l[j];
    const std::size_t m = n - j;
    for (std::size_t k = 0; k < j; ++k) {
      const double* __restrict ck = l[k] + (j - k);  // rows j.. of column k
      const double ljk = ck[0];
      for (std::size_t t = 0; t < m; ++t) cj[t] -= ljk * ck[t];
    }
    if (!(cj[0] > 0.0) || !std::isfinite(cj[0])) return false;
    const double d = std::sqrt(cj[0]);
    cj[0] = d;
    for (std::size_t t = 1; t < m; ++t) cj[t] /= d;
  }
  return true;
}

}  // namespace

SlidingCholesky::SlidingCholesky(std::size_t capacity)
    : capacity_(capacity), data_(capacity * capacity), rotated_(capacity), scratch_(capacity) {}

void SlidingCholesky::forward_solve(std::span<double> b) const noexcept {
  const Slots l{const_cast<double*>(data_.data()), capacity_, head_};
  forward_substitution(l, size_, size_, b.data());
}

void SlidingCholesky::backward_solve(std::span<double> b) const noexcept {
  const Slots l{const_cast<double*>(data_.data()), capacity_, head_};
  back_substitution(l, size_, b.data());
}

void SlidingCholesky::append(std::span<const double> row, double diagonal) noexcept {
  const std::size_t n = size_;
  for (std::size_t j = 0; j < n; ++j) column(j)[n - j] = row[j];
  column(n)[0] = diagonal;
  size_ = n + 1;
}

void SlidingCholesky::remove(std::size_t index, std::span<double> solved,
                             std::span<double> b) noexcept {
  const std::size_t n = size_;
  const std::size_t r = index;
  const Slots old_l{data_.data(), capacity_, head_};
  // The trailing block must become L33' with L33' L33'^T = L33 L33^T + l l^T,
  // l the removed column below row r: rotations of [L33 | l] that zero l.
  std::copy(old_l[r] + 1, old_l[r] + (n - r), rotated_.begin());
  // Columns left of r lose row r and move one slot on, into the freed slot
  // of column r, so that after head_ + 1 every column is in its slot.
  for (std::size_t k = r; k-- > 0;) {
    const double* src = old_l[k];
    double* dst = old_l[k + 1];
    std::copy(src, src + (r - k), dst);
    std::copy(src + (r - k + 1), src + (n - k), dst + (r - k));
  }
  if (b.empty()) {
    std::fill(scratch_.begin(), scratch_.end(), 0.0);
    b = scratch_;
  }
  head_ = head_ + 1 == capacity_ ? 0 : head_ + 1;
  size_ = n - 1;
  const Slots new_l{data_.data(), capacity_, head_};
  forward_substitution(new_l, r, size_, b.data());  // the columns left of r
  // Old column j > r is in the slot of new column j - 1.
  rotate_and_solve(old_l, r + 1, n, rotated_.data(), solved.data(), solved[r], b.data());
}

bool SlidingCholesky::factorize() noexcept {
  return left_looking_cholesky(Slots{data_.data(), capacity_, head_}, size_);
}

}  // namespace ehagp
