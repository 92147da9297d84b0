// Issue 22 item 3: runs that completed without doing their job are flagged
// (scenario/run_status.hpp). The cases are the issue's: the oracle's
// kilovolt oscillation on a 50 mm step, errors of 35-300 % of the amplitude
// at 3 and 10 Hz, and the paper's cosine on a +-10 V amplifier; the literal
// plain SMC of the README chatters. And runs that do their job are not flagged.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/run_scenario.hpp"

namespace ehagp {
namespace {

Metrics run(const std::string& scenario, const std::string& controller, const std::vector<std::string>& sets) {
  Scenario s = builtin_scenario(scenario);
  select_controller(s, controller);
  apply_overrides(s, sets);
  return run_scenario(s).metrics;
}

// x_d = A (1 - cos 2 pi f t) at the fraction of the envelope's A_max(f) = 3.155 mm / f Hz (issue 22).
std::vector<std::string> cosine(double f_hz, double fraction, double duration_s) {
  return {"trajectory.kind=\"cosine\"", "trajectory.period_s=" + std::to_string(1.0 / f_hz),
          "trajectory.amplitude_m=" + std::to_string(fraction * 3.155e-3 / f_hz),
          "simulation.duration_s=" + std::to_string(duration_s)};
}

bool has(const Metrics& m, const char* flag) { return m.status.find(flag) != std::string::npos; }

TEST(HonestStatus, TheOraclesKilovoltOscillationOnAStepIsInaccurateAndChatters) {
  // 50 mm in 12 s at 1 kHz with no amplifier limit: u in kV, |e| beyond the step itself.
  const Metrics m = run("cobem2019-1khz-noisy", "smc-oracle",
                        {"trajectory.kind=\"step\"", "trajectory.amplitude_m=0.05", "trajectory.rise_time_s=12",
                         "trajectory.start_time_s=1", "simulation.duration_s=30", "controller.u_max_V=0"});
  ASSERT_FALSE(m.diverged) << m.diverged_reason;  // it "completed"
  EXPECT_GT(m.max_abs_u_V, 1000.0);
  EXPECT_GT(m.rms_error_second_half_m, 0.05);
  EXPECT_TRUE(has(m, "inaccurate")) << m.status;
  EXPECT_TRUE(has(m, "chatters")) << m.status;
  EXPECT_EQ(m.status.rfind("completed, ", 0), 0U) << m.status;
}

TEST(HonestStatus, ErrorsOfAThirdOfTheAmplitudeAndMoreAreInaccurate) {
  const Metrics gp3 = run("cobem2019-1khz-noisy", "smc-gp", cosine(3.0, 0.5, 5.0));
  const Metrics oracle10 = run("cobem2019-1khz-noisy", "smc-oracle", cosine(10.0, 0.5, 5.0));
  for (const Metrics* m : {&gp3, &oracle10}) {
    ASSERT_FALSE(m->diverged) << m->diverged_reason;
    EXPECT_GT(m->steady_error_share, 0.15) << m->controller;  // > 30 % of A (range 2A)
    EXPECT_TRUE(has(*m, "inaccurate")) << m->controller << ": " << m->status;
  }
}

TEST(HonestStatus, ThePapersCosineOnATenVoltAmplifierSaturates) {
  // 2.1x outside the envelope: u sits at +-10 V most of the run and the error is ~90 mm.
  const Metrics m = run("cobem2019-1khz-noisy", "smc-gp", {"simulation.duration_s=45"});
  ASSERT_FALSE(m.diverged) << m.diverged_reason;
  EXPECT_GT(m.reference_envelope_ratio, 2.0);
  EXPECT_GT(m.saturated_share, 0.5);
  EXPECT_EQ(m.status, "completed, inaccurate, saturates");
}

TEST(HonestStatus, TheLiteralPlainSmcChatters) {
  const Metrics m = run("cobem2019", "smc", {});
  EXPECT_EQ(m.status, "completed, inaccurate, chatters");  // README's table
}

TEST(HonestStatus, RunsThatTrackAreNotFlagged) {
  // Inside the envelope, where SMC+GP tracks to a few % of A (docs/envelope.md).
  EXPECT_EQ(run("cobem2019-1khz-noisy", "smc-gp", cosine(0.3, 0.5, 30.0)).status, "completed");
  EXPECT_EQ(run("cobem2019-tuned", "smc-gp", {}).status, "completed");
}

}  // namespace
}  // namespace ehagp
