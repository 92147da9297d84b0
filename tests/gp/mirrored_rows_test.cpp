// MirroredRows against a std::deque of rows: pushes, drops of the oldest (the
// sliding window, many times around the slots) and of rows inside, with
// rows 0..size()-1 read from data() as one range.

#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <random>

#include "ehagp/gp/mirrored_rows.hpp"

namespace ehagp {
namespace {

using Row = std::array<double, 2>;

void expect_same(const MirroredRows& rows, const std::deque<Row>& reference, int step) {
  ASSERT_EQ(rows.size(), reference.size()) << step;
  const double* data = rows.data();
  for (std::size_t i = 0; i < reference.size(); ++i) {
    EXPECT_EQ(data[2 * i], reference[i][0]) << step << ", row " << i;
    EXPECT_EQ(data[2 * i + 1], reference[i][1]) << step << ", row " << i;
  }
}

TEST(MirroredRows, SlidingWindowReadsInOrderAroundTheSlots) {
  const std::size_t capacity = 5;
  MirroredRows rows(capacity, 2);
  std::deque<Row> reference;
  for (int t = 0; t < 40; ++t) {  // eight times around the five slots
    const Row row{double(t), -0.5 * t};
    rows.push_back(row);
    reference.push_back(row);
    if (reference.size() == capacity) {
      rows.erase(0);
      reference.pop_front();
    }
    expect_same(rows, reference, t);
  }
}

TEST(MirroredRows, DropsAnyRowAndClears) {
  const std::size_t capacity = 7;
  MirroredRows rows(capacity, 2);
  std::deque<Row> reference;
  std::mt19937 rng(3);
  for (int t = 0; t < 500; ++t) {
    if (reference.size() < capacity && (reference.empty() || rng() % 3 != 0)) {
      const Row row{double(t), double(rng() % 100)};
      rows.push_back(row);
      reference.push_back(row);
    } else {
      const std::size_t i = rng() % reference.size();
      rows.erase(i);
      reference.erase(reference.begin() + static_cast<std::ptrdiff_t>(i));
    }
    expect_same(rows, reference, t);
  }
  rows.clear();
  EXPECT_EQ(rows.size(), 0u);
  rows.push_back(Row{1.0, 2.0});
  expect_same(rows, {Row{1.0, 2.0}}, -1);
}

}  // namespace
}  // namespace ehagp
