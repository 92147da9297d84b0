// ehagp excite's signals: grid, peak, clip, fade, band (counted zero crossings), seeds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ehagp/ident/excitation.hpp"

namespace ehagp {
namespace {

double peak(const std::vector<VoltageSample>& s) {
  double p = 0.0;
  for (const auto& v : s) p = std::max(p, std::abs(v.u));
  return p;
}

int zero_crossings(const std::vector<VoltageSample>& s, double t0, double t1) {
  int n = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (s[k].t > t0 && s[k].t <= t1 && (s[k - 1].u < 0.0) != (s[k].u < 0.0)) ++n;
  }
  return n;
}

TEST(Excitation, GridAndPeak) {
  ExcitationParams p;
  p.duration_s = 10.0;
  p.rate_hz = 200.0;
  p.f_max_hz = 50.0;
  const auto s = excitation(p);
  ASSERT_EQ(s.size(), 2001U);
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_DOUBLE_EQ(s[k].t, static_cast<double>(k) / 200.0);
  EXPECT_NEAR(peak(s), p.amplitude_V, 1e-12);
  EXPECT_EQ(s.front().u, 0.0);  // faded in from zero
  EXPECT_NEAR(s.back().u, 0.0, 1e-12);
}

TEST(Excitation, ChirpSweepsTheBand) {
  ExcitationParams p;
  p.kind = ExcitationKind::kChirp;
  p.f_min_hz = 1.0;
  p.f_max_hz = 16.0;
  p.duration_s = 40.0;
  p.rate_hz = 2000.0;
  p.fade_s = 0.0;
  const auto s = excitation(p);
  // Instantaneous frequency f_min 16^(t/T): 2 crossings per cycle; over the first and last second
  // about 2 f(0) and 2 f(T) crossings.
  EXPECT_NEAR(zero_crossings(s, 0.0, 1.0), 2.0 * 1.0, 1.0);
  EXPECT_NEAR(zero_crossings(s, 39.0, 40.0), 2.0 * 15.6, 2.0);
}

TEST(Excitation, MultisineSeedsAndClip) {
  ExcitationParams p;
  p.duration_s = 5.0;
  const auto a = excitation(p);
  const auto b = excitation(p);
  p.seed = 2;
  const auto c = excitation(p);
  ASSERT_EQ(a.size(), c.size());
  EXPECT_EQ(a[1234].u, b[1234].u);
  EXPECT_NE(a[1234].u, c[1234].u);
  p.u_max_V = p.amplitude_V;
  EXPECT_LE(peak(excitation(p)), p.amplitude_V);
}

TEST(Excitation, RejectsBadOptions) {
  ExcitationParams p;
  p.f_max_hz = 300.0;  // above Nyquist at 500 Hz
  EXPECT_THROW(excitation(p), std::invalid_argument);
  p = {};
  p.f_max_hz = p.f_min_hz;
  EXPECT_THROW(excitation(p), std::invalid_argument);
  p = {};
  p.u_max_V = 1.0;  // below the amplitude
  EXPECT_THROW(excitation(p), std::invalid_argument);
  p = {};
  p.amplitude_V = 0.0;
  EXPECT_THROW(excitation(p), std::invalid_argument);
  EXPECT_THROW(parse_mode<ExcitationKind>("--kind", "square"), std::invalid_argument);
  EXPECT_EQ(parse_mode<ExcitationKind>("--kind", "chirp"), ExcitationKind::kChirp);
}

}  // namespace
}  // namespace ehagp
