// The envelope study's grid (scenario/envelope_grid.hpp) against issue 22's
// words: cosines at 0.03 ... 10 Hz with A at 10 % and 50 % of A_max(f), for
// 30 s or 10 periods, whichever is shorter, at least 5 s; steps of 10 mm in
// 2.5 s and 50 mm in 12 s. And a point's scenario checks inside the envelope.

#include <gtest/gtest.h>

#include "ehagp/scenario/envelope_check.hpp"
#include "ehagp/scenario/envelope_grid.hpp"

namespace ehagp {
namespace {

TEST(EnvelopeGrid, IsTheIssuesGrid) {
  const Envelope e = actuator_envelope(EhaParams{}, 10.0);
  const std::vector<EnvelopePoint> g = envelope_grid(e);
  ASSERT_EQ(g.size(), 6U * 2U + 2U);
  const double f[] = {0.03, 0.1, 0.3, 1.0, 3.0, 10.0};
  const double duration[] = {30.0, 30.0, 30.0, 10.0, 5.0, 5.0};
  const double a_max_mm[] = {105.2, 31.55, 10.52, 3.155, 1.052, 0.3155};  // issue 22: 105, 31.6, ... mm
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t k = 0; k < 2; ++k) {
      const EnvelopePoint& p = g[2 * i + k];
      EXPECT_FALSE(p.step);
      EXPECT_EQ(p.frequency_hz, f[i]);
      EXPECT_EQ(p.fraction, k == 0 ? 0.1 : 0.5);
      EXPECT_NEAR(1e3 * p.amplitude_max_m, a_max_mm[i], 1e-3 * a_max_mm[i]);
      EXPECT_NEAR(p.amplitude_m, p.fraction * p.amplitude_max_m, 1e-15);
      EXPECT_EQ(p.duration_s, duration[i]) << p.label;
    }
  }
  EXPECT_EQ(g[7].label, "cosine 1 Hz 50%");
  EXPECT_TRUE(g[12].step);
  EXPECT_EQ(g[12].amplitude_m, 0.010);
  EXPECT_EQ(g[12].rise_time_s, 2.5);
  EXPECT_EQ(g[13].amplitude_m, 0.050);
  EXPECT_EQ(g[13].rise_time_s, 12.0);
  EXPECT_EQ(g[13].label, "step 50 mm / 12 s");
}

TEST(EnvelopeGrid, EveryPointIsInsideTheEnvelope) {
  const Scenario base = builtin_scenario("cobem2019-1khz-noisy");
  for (const EnvelopePoint& p : envelope_grid(check_reference(base).envelope)) {
    const Scenario s = at_envelope_point(base, p);
    EXPECT_EQ(s.simulation.duration_s, p.duration_s);
    const EnvelopeCheck c = check_reference(s);
    // A cosine at fraction r of A_max peaks at r v_max (the slower side); a step at 35/16 h / rise.
    const double expected = p.step ? 2.1875 * p.amplitude_m / p.rise_time_s / c.envelope.v_max_extend_m_s : p.fraction;
    EXPECT_NEAR(c.ratio, expected, 2e-3 * expected) << p.label;
  }
}

}  // namespace
}  // namespace ehagp
