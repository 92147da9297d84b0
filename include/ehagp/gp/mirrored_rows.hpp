#pragma once
// Up to `capacity` rows of `width` doubles, oldest first, that read as one
// contiguous range in order however many of the oldest have been dropped:
// each row is stored twice, capacity rows apart, in storage for twice the
// capacity, so that rows 0..size()-1 are the range from the oldest row on,
// and dropping the oldest row (a sliding window) moves nothing. The online
// GP's inputs, targets and jitters (OnlineGp). All storage is allocated by
// the constructor; no other member allocates.

#include <cstddef>
#include <span>
#include <vector>

namespace ehagp {

class MirroredRows {
 public:
  MirroredRows(std::size_t capacity, std::size_t width);

  std::size_t size() const noexcept { return size_; }
  // Rows 0..size()-1, oldest first, width() doubles each.
  const double* data() const noexcept { return storage_.data() + head_ * width_; }
  std::size_t width() const noexcept { return width_; }

  // Requires size() < capacity and row.size() == width().
  void push_back(std::span<const double> row) noexcept;
  // Drops row i: nothing moves for i = 0, rows i + 1.. move up one otherwise.
  void erase(std::size_t i) noexcept;
  void clear() noexcept { head_ = size_ = 0; }

 private:
  void store(std::size_t slot, const double* row) noexcept;  // both copies of slot < capacity

  std::size_t capacity_;
  std::size_t width_;
  std::size_t head_ = 0;  // slot of row 0
  std::size_t size_ = 0;
  std::vector<double> storage_;  // 2 capacity rows: slot s at rows s and s + capacity
};

}  // namespace ehagp
