// Nearest-rank percentiles against values counted by hand.

#include "ehagp/rig/latency_stats.hpp"

#include <gtest/gtest.h>

namespace ehagp::rig {
namespace {

TEST(Percentiles, NearestRankOfOneToAThousand) {
  std::vector<double> v;
  for (int i = 1000; i >= 1; --i) v.push_back(i);  // unsorted on purpose
  const Percentiles p = percentiles(v);
  EXPECT_EQ(p.count, 1000U);
  EXPECT_EQ(p.p50, 500.0);   // ceil(0.5 * 1000) = 500th value
  EXPECT_EQ(p.p99, 990.0);
  EXPECT_EQ(p.p999, 999.0);
  EXPECT_EQ(p.max, 1000.0);
}

TEST(Percentiles, SmallAndEmptySeries) {
  EXPECT_EQ(percentiles({}).count, 0U);
  const Percentiles one = percentiles({7.0});
  EXPECT_EQ(one.p50, 7.0);
  EXPECT_EQ(one.p999, 7.0);
  const Percentiles three = percentiles({3.0, 1.0, 2.0});
  EXPECT_EQ(three.p50, 2.0);  // ceil(1.5) = 2nd
  EXPECT_EQ(three.p99, 3.0);
}

}  // namespace
}  // namespace ehagp::rig
