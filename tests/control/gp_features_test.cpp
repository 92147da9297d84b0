// The GP input map: parsing errors and the scaled feature vector.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/control/gp_features.hpp"

namespace ehagp {
namespace {

std::vector<GpFeature> parse_all(const std::vector<std::string>& names) {
  std::vector<GpFeature> out;
  for (const std::string& n : names) out.push_back(parse_mode<GpFeature>("gp.features", n));
  return out;
}

std::string map_error(const std::vector<std::string>& names, const std::vector<double>& scales) {
  try {
    FeatureMap m(parse_all(names), scales);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FeatureMap, ParsingErrors) {
  struct Row {
    std::vector<std::string> names;
    std::vector<double> scales;
    std::vector<std::string> fragments;
  };
  const std::vector<std::string> nine{"s", "x", "xdot", "xddot", "u_prev", "xd", "xd_dot", "xd_ddot", "s"};
  const Row rows[] = {
      {{}, {}, {"gp.features", "0 entries", "1 to 8"}},
      {nine, std::vector<double>(9, 1.0), {"gp.features", "9 entries"}},
      {{"s", "x"}, {1.0}, {"gp.feature_scales", "1 entries", "(2)"}},
      {{"s"}, {1.0, 1.0}, {"gp.feature_scales"}},
      {{"q"}, {1.0}, {"gp.features = \"q\"", "not allowed", "one of s, x, xdot, xddot, u_prev, xd, xd_dot, xd_ddot"}},
      {{"S"}, {1.0}, {"\"S\"", "not allowed", "did you mean \"s\""}},  // names are case-sensitive
      {{""}, {1.0}, {"not allowed"}},
      {{"x", "x"}, {1.0, 2.0}, {"\"x\"", "twice"}},
      {{"s", "x"}, {1.0, 0.0}, {"gp.feature_scales[1]", "> 0"}},
      {{"s"}, {-2.0}, {"gp.feature_scales[0]", "> 0"}},
      {{"s"}, {std::numeric_limits<double>::quiet_NaN()}, {"gp.feature_scales[0]"}},
      {{"s"}, {std::numeric_limits<double>::infinity()}, {"gp.feature_scales[0]"}},
  };
  for (const Row& r : rows) {
    const std::string msg = map_error(r.names, r.scales);
    for (const std::string& f : r.fragments) {
      EXPECT_NE(msg.find(f), std::string::npos) << "missing \"" << f << "\" in: " << msg;
    }
  }
}

TEST(FeatureMap, ParseAndNameRoundTrip) {
  for (const char* n : {"s", "x", "xdot", "xddot", "u_prev", "xd", "xd_dot", "xd_ddot"}) {
    EXPECT_EQ(mode_name(parse_mode<GpFeature>("gp.features", n)), n);
  }
  EXPECT_THROW(parse_mode<GpFeature>("gp.features", "jerk"), std::invalid_argument);
}

TEST(FeatureMap, ScaledVectorInTheGivenOrder) {
  const FeatureMap m(parse_all({"xd_ddot", "s", "u_prev", "x", "xdot", "xddot", "xd", "xd_dot"}),
                     {2.0, 3.0, 0.5, 10.0, 100.0, 1000.0, -1.0 * -1.0, 4.0});
  ASSERT_EQ(m.dim(), 8U);
  FeatureSignals sig;
  sig.s = 1.25;
  sig.x_hat = {0.1, 0.2, 0.3};
  sig.u_prev = -4.0;
  sig.ref = {0.7, 0.8, 0.9, 1.1};
  std::array<double, kMaxGpFeatures> buf{};
  const auto f = m(sig, buf);
  ASSERT_EQ(f.size(), 8U);
  EXPECT_EQ(f.data(), buf.data());
  EXPECT_EQ(f[0], 2.0 * 0.9);
  EXPECT_EQ(f[1], 3.0 * 1.25);
  EXPECT_EQ(f[2], 0.5 * -4.0);
  EXPECT_EQ(f[3], 10.0 * 0.1);
  EXPECT_EQ(f[4], 100.0 * 0.2);
  EXPECT_EQ(f[5], 1000.0 * 0.3);
  EXPECT_EQ(f[6], 0.7);
  EXPECT_EQ(f[7], 4.0 * 0.8);
}

TEST(FeatureMap, PaperDefaultIsSAlone) {
  const FeatureMap m({GpFeature::kS}, {1.0});
  FeatureSignals sig;
  sig.s = -0.37;
  sig.x_hat = {9.0, 9.0, 9.0};
  std::array<double, kMaxGpFeatures> buf{};
  const auto f = m(sig, buf);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0], -0.37);
}

}  // namespace
}  // namespace ehagp
