#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ehagp/estimate/differentiator.hpp"

namespace ehagp {
namespace {

std::string message_of(const DifferentiatorParams& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DifferentiatorParams, DefaultsAreValid) { EXPECT_NO_THROW(DifferentiatorParams{}.validate()); }

TEST(DifferentiatorParams, MessagesNameFieldAndValue) {
  DifferentiatorParams p;
  p.order = 6;
  EXPECT_NE(message_of(p).find("differentiator.order = 6"), std::string::npos);
  p.order = 0;
  EXPECT_NE(message_of(p).find("differentiator.order = 0"), std::string::npos);
  p = {};
  p.lipschitz = -1.0;
  EXPECT_NE(message_of(p).find("differentiator.lipschitz = -1"), std::string::npos);
  p = {};
  p.substeps = 0;
  EXPECT_NE(message_of(p).find("differentiator.substeps = 0"), std::string::npos);
  p = {};
  p.discretization = LevantDiscretization::kImplicit;
  p.substeps = 4;
  EXPECT_NE(message_of(p).find("differentiator.substeps = 4"), std::string::npos);
  p = {};
  p.kind = DifferentiatorKind::kHighGain;
  p.high_gain_bandwidth_rad_s = 0.0;
  EXPECT_NE(message_of(p).find("differentiator.high_gain_bandwidth_rad_s = 0"), std::string::npos);
  p.high_gain_bandwidth_rad_s = 10.0;
  p.lipschitz = -1.0;  // not used by this kind
  EXPECT_NO_THROW(p.validate());
}

TEST(DifferentiatorParams, FactoryValidates) {
  DifferentiatorParams p;
  p.order = 9;
  EXPECT_THROW(make_differentiator(p), std::invalid_argument);
}

TEST(LevantDiscretizationNames, RoundTripAndListAllowedNames) {
  for (auto d : {LevantDiscretization::kExplicitEuler, LevantDiscretization::kProper, LevantDiscretization::kImplicit}) {
    EXPECT_EQ(parse_mode<LevantDiscretization>("d", mode_name(d)), d);
  }
  EXPECT_EQ(parse_mode<LevantDiscretization>("d", "euler"), LevantDiscretization::kExplicitEuler);
  try {
    parse_mode<LevantDiscretization>("differentiator.discretization", "rk4");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("differentiator.discretization = \"rk4\""), std::string::npos);
    EXPECT_NE(m.find("one of euler, proper, implicit"), std::string::npos) << m;
  }
}

class EveryKind : public ::testing::TestWithParam<std::pair<DifferentiatorKind, LevantDiscretization>> {
 protected:
  std::unique_ptr<Differentiator> make(int order) const {
    DifferentiatorParams p;
    p.kind = GetParam().first;
    p.discretization = GetParam().second;
    p.order = order;
    return make_differentiator(p);
  }
};

TEST_P(EveryKind, FirstSampleInitializes) {
  auto d = make(3);
  EXPECT_EQ(d->order(), 3);
  EXPECT_TRUE(std::isnan(d->estimate(0)));
  d->update(0.7, 123.0);  // tau of the first call is ignored
  EXPECT_EQ(d->estimate(0), 0.7);
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(d->estimate(i), 0.0);
  EXPECT_TRUE(std::isnan(d->estimate(4)));
  EXPECT_TRUE(std::isnan(d->estimate(-1)));
}

TEST_P(EveryKind, RejectsBadSamplesAndResets) {
  auto d = make(2);
  d->update(std::numeric_limits<double>::quiet_NaN(), 0.01);
  EXPECT_EQ(d->rejected_samples(), 1u);
  EXPECT_TRUE(std::isnan(d->estimate(0)));
  d->update(1.0, 0.01);
  d->update(1.1, 0.01);
  const double z1 = d->estimate(1);
  d->update(1.2, 0.0);
  d->update(1.2, -0.01);
  d->update(1.2, std::numeric_limits<double>::infinity());
  d->update(std::numeric_limits<double>::infinity(), 0.01);
  EXPECT_EQ(d->rejected_samples(), 5u);
  EXPECT_EQ(d->estimate(1), z1);
  d->reset();
  EXPECT_TRUE(std::isnan(d->estimate(0)));
  d->update(-2.0, 0.01);
  EXPECT_EQ(d->estimate(0), -2.0);
  EXPECT_EQ(d->estimate(1), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, EveryKind,
    ::testing::Values(std::pair{DifferentiatorKind::kLevant, LevantDiscretization::kExplicitEuler},
                      std::pair{DifferentiatorKind::kLevant, LevantDiscretization::kProper},
                      std::pair{DifferentiatorKind::kLevant, LevantDiscretization::kImplicit},
                      std::pair{DifferentiatorKind::kBackwardDifference, LevantDiscretization::kProper},
                      std::pair{DifferentiatorKind::kHighGain, LevantDiscretization::kProper}));

}  // namespace
}  // namespace ehagp
