#pragma once
// The square-root-free Cholesky factorization A = U D U^T of an SPD matrix of
// bounded order (U unit lower triangular, D diagonal with the pivots d_j > 0;
// the Cholesky factor is L = U D^1/2), with the O(n^2) updates an online GP
// needs: append a row and column; remove any row and column by a rank-one
// update of the trailing block (Bennett's recurrence in the form of Gill,
// Golub, Murray and Saunders, Math. Comp. 28 (1974), method C1, which costs
// two multiply-adds per entry where a Givens rotation costs four, and no
// square root). Column j of U (rows j..n-1) lives in a slot of S + 1
// doubles, S >= capacity a multiple of kLine; the slots are used circularly,
// so that removing row and column 0 (the sliding window) updates every column
// in place and moves nothing. With that stride and cache-line-aligned
// storage, row i starts a cache line in every column at once (entry (i, j) is
// at (head + i) mod kLine within a line), so the update's loops over rows
// read and write whole lines of every column and its vectors.
// All storage is allocated by the constructor; no other member allocates.

#include <cmath>
#include <cstddef>
#include <new>
#include <span>
#include <vector>

namespace ehagp {

// Asks the kernel for huge pages under [p, p + bytes) (Linux; elsewhere nothing).
void advise_huge_pages(void* p, std::size_t bytes) noexcept;

// std::allocator on cache lines (64 bytes); from 2 MiB on, on huge pages (2 MiB
// aligned, madvise'd), so that a pass over a large factor does not walk the
// page tables once per column.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::align_val_t alignment(std::size_t bytes) noexcept {
    return bytes >= kHugePage ? std::align_val_t{kHugePage} : std::align_val_t{64};
  }
  CacheLineAllocator() = default;
  template <class U>
  explicit CacheLineAllocator(const CacheLineAllocator<U>& /*other*/) noexcept {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    void* p = ::operator new(bytes, alignment(bytes));
    if (bytes >= kHugePage) advise_huge_pages(p, bytes);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, alignment(n * sizeof(T))); }
  friend bool operator==(const CacheLineAllocator& /*a*/, const CacheLineAllocator& /*b*/) noexcept {
    return true;
  }
};

class SlidingCholesky {
 public:
  static constexpr std::size_t kLine = 8;  // doubles per cache line
  // From this order on, remove()'s pass runs in 512-bit vectors on AVX-512
  // CPUs, below it in 256-bit ones: on Zen 4 the 256-bit loop is faster while
  // the factor comes from the caches (1.11x at N = 1000, 1.03x at 1600), the
  // 512-bit one once it comes from memory (1.10x at N = 2000); the same bits.
  static constexpr std::size_t kWidePassFrom = 1792;

  explicit SlidingCholesky(std::size_t capacity);

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }

  // Column j of U, rows j..size()-1 (entry 0 is the unit diagonal).
  double* column(std::size_t col) noexcept { return data_.data() + slot(col) * (slots_ + 1); }
  const double* column(std::size_t col) const noexcept {
    return data_.data() + slot(col) * (slots_ + 1);
  }
  // 1 / d_j, j < size().
  std::span<const double> inverse_pivots() const noexcept { return {inverse_pivots_.data(), size_}; }
  // The Cholesky factor L = U D^1/2, row >= col (for checks; not on the hot path).
  double operator()(std::size_t row, std::size_t col) const noexcept {
    return column(col)[row - col] / std::sqrt(inverse_pivots_[col]);
  }

  // b <- U^-1 b (forward substitution, unit diagonal); b.size() >= size(), first size() entries used.
  void forward_solve(std::span<double> b) const noexcept;
  // b <- U^-T b (back substitution, unit diagonal).
  void backward_solve(std::span<double> b) const noexcept;

  // Grows A by one row and column a (a_nn its last entry): solved = U^-1 a
  // (size() entries, the column above the diagonal, as forward_solve() gives
  // it) and pivot = a_nn - solved^T D^-1 solved > 0. The new row of U is
  // D^-1 solved; its entries in columns written_from.. are already in place
  // when the factor's last change was remove(written_from, weights, solved)
  // (which writes them; kNoneWritten: none). Requires size() < capacity().
  static constexpr std::size_t kNoneWritten = static_cast<std::size_t>(-1);
  void append(std::span<const double> solved, double pivot, std::size_t written_from = kNoneWritten) noexcept;

  // v^T D^-1 v and v.weights for v = U^-1 b (a GP's latent variance and
  // mean take them), each summed in order of the entries.
  struct SolveProducts {
    double vv = 0.0;
    double v_weights = 0.0;
  };
  SolveProducts products(std::span<const double> v, std::span<const double> weights) const noexcept;

  // Removes row and column `index` of A. The update that restores the
  // triangle is also applied to `weights` = D^-1 U^-1 y (size() entries: the
  // row of y in the factor of [A y; y^T *]), which becomes D'^-1 U'^-1 y' for
  // y without entry `index` (its first size() - 1 entries). If b is given,
  // b <- U'^-1 b (size() - 1 entries) in the same pass over the factor, as
  // forward_solve() would after the removal, and the result is
  // products(b, weights) after it, the same bits (zeros without b); the
  // entries of the row that append(b, pivot) adds next are then written for
  // columns index.. (see append()).
  SolveProducts remove(std::size_t index, std::span<double> weights, std::span<double> b = {}) noexcept;
  // remove() solves b where it is, without copying it, when b.data() is this
  // many doubles past a 64-byte boundary (then b's entries start a cache
  // line where the factor's rows do); elsewhere it copies b there and back.
  std::size_t rhs_line_offset() const noexcept { return (head_ + 1) % kLine; }

  // Reads the lower triangle of an SPD matrix of order n (written through
  // column() after resize()) and overwrites it with U and D. Returns false,
  // leaving the contents undefined, at a non-positive pivot.
  void resize(std::size_t n) noexcept { size_ = n; }
  bool factorize() noexcept;

  void clear() noexcept { size_ = 0; }

 private:
  using AlignedVector = std::vector<double, CacheLineAllocator<double>>;

  std::size_t slot(std::size_t col) const noexcept {
    const std::size_t s = head_ + col;
    return s >= slots_ ? s - slots_ : s;
  }

  std::size_t capacity_;
  std::size_t slots_;                   // S: capacity rounded up to whole lines
  std::size_t size_ = 0;
  std::size_t head_ = 0;                // slot of column 0
  AlignedVector data_;                  // S slots of S + 1 doubles
  std::vector<double> inverse_pivots_;  // 1 / d_j by column
  AlignedVector update_;                // remove(): the removed column below the diagonal (index > 0)
  AlignedVector solve_;                 // remove(): its right-hand side
  std::vector<double> scratch_;         // factorize(): the pivots
};

}  // namespace ehagp
