// check_identifiable: every kind of log that cannot identify is rejected with its reason.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ehagp/ident/experiment.hpp"

namespace ehagp {
namespace {

Experiment good(std::size_t n = 2000, double dt = 0.005) {
  Experiment e;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    e.t.push_back(t);
    e.u.push_back(3.0 * std::sin(7.0 * t) * std::cos(1.3 * t));
    e.y.push_back(1e-3 * std::sin(0.5 * t));
  }
  return e;
}

std::string reason(const Experiment& e) {
  try {
    check_identifiable(e, "log.csv");
  } catch (const IdentificationError& err) {
    return err.what();
  }
  return "accepted";
}

TEST(CheckIdentifiable, AcceptsAnExcitedLog) { EXPECT_EQ(reason(good()), "accepted"); }

TEST(CheckIdentifiable, RejectsTooShort) {
  EXPECT_NE(reason(good(500)).find("too short: 500 rows"), std::string::npos) << reason(good(500));
  EXPECT_NE(reason(good(1500, 0.001)).find("too short"), std::string::npos);  // 1.5 s
}

TEST(CheckIdentifiable, RejectsNoExcitation) {
  Experiment e = good();
  for (double& u : e.u) u = 0.2;
  EXPECT_NE(reason(e).find("no excitation"), std::string::npos) << reason(e);
  e = good();
  for (double& y : e.y) y = 0.01;
  EXPECT_NE(reason(e).find("y moves by less than"), std::string::npos) << reason(e);
}

TEST(CheckIdentifiable, RejectsSaturated) {
  Experiment e = good();
  for (double& u : e.u) u = std::clamp(u, -1.0, 1.0);
  EXPECT_NE(reason(e).find("saturated"), std::string::npos) << reason(e);
}

TEST(CheckIdentifiable, RejectsTimeThatDoesNotIncrease) {
  Experiment e = good();
  e.t[700] = e.t[699];
  EXPECT_NE(reason(e).find("time must increase: row 701"), std::string::npos) << reason(e);
  e = good();
  e.t[700] += 0.002;  // a step that is not the log's
  EXPECT_NE(reason(e).find("sample interval must be constant"), std::string::npos) << reason(e);
}

// Issue 24, item 6: a voltage in mV or DAC counts is named as a unit error (and never reaches the edge grid).
TEST(CheckIdentifiable, RejectsVoltsInAnotherUnit) {
  for (const double scale : {1000.0, 1e4, 1e300}) {
    Experiment e = good();
    for (double& u : e.u) u *= scale;
    const std::string r = reason(e);
    EXPECT_NE(r.find("which is not allowed: |u| must be at most 20 V"), std::string::npos) << r;
    EXPECT_NE(r.find(scale <= 1000.0 ? "logged in mV" : "logged in DAC counts"), std::string::npos) << r;
  }
  Experiment e = good();
  for (double& u : e.u) u *= 19.0 / 3.0;  // 19 V: allowed
  EXPECT_EQ(reason(e), "accepted");
}

TEST(CheckIdentifiable, RejectsNonFinite) {
  Experiment e = good();
  e.y[5] = std::nan("");
  EXPECT_NE(reason(e).find("row 6 has a non-finite"), std::string::npos) << reason(e);
}

}  // namespace
}  // namespace ehagp
