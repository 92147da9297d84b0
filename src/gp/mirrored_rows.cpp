#include "ehagp/gp/mirrored_rows.hpp"

#include <algorithm>

namespace ehagp {

MirroredRows::MirroredRows(std::size_t capacity, std::size_t width)
    : capacity_(capacity), width_(width), storage_(2 * capacity * width) {}

void MirroredRows::store(std::size_t slot, const double* row) noexcept {
  std::copy(row, row + width_, storage_.begin() + static_cast<std::ptrdiff_t>(slot * width_));
  std::copy(row, row + width_, storage_.begin() + static_cast<std::ptrdiff_t>((slot + capacity_) * width_));
}

void MirroredRows::push_back(std::span<const double> row) noexcept {
  const std::size_t slot = head_ + size_;
  store(slot < capacity_ ? slot : slot - capacity_, row.data());
  ++size_;
}

void MirroredRows::erase(std::size_t i) noexcept {
  if (i == 0) {
    head_ = head_ + 1 == capacity_ ? 0 : head_ + 1;
  } else {
    for (std::size_t k = i; k + 1 < size_; ++k) {
      const std::size_t slot = head_ + k;
      store(slot < capacity_ ? slot : slot - capacity_, data() + (k + 1) * width_);
    }
  }
  --size_;
}

}  // namespace ehagp
