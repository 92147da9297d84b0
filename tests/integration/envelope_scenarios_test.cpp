// Issue 22 item 4: the envelope design (docs/envelope.md) on the mismatched plant of the
// issue (valve gains -20 %, dead zone +20 % wider, Ps -10 %, beta_e -20 %, controller
// unchanged) and on the nominal plant. The bounds are the targets (2 % of A up to
// 1 Hz), and learning must pay: the GP at least 5x better than the same law without it.
// Steady-state RMS: the second half of the run, computed here from the ticks.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/run_scenario.hpp"

namespace ehagp {
namespace {

const std::vector<std::string> kMismatch{
    "plant.valve_gain_left_m_V=1.44e-6", "plant.valve_gain_right_m_V=1.76e-6", "plant.deadzone_left_V=-1.32",
    "plant.deadzone_right_V=1.08",       "plant.supply_pressure_Pa=6.3e6",     "plant.bulk_modulus_Pa=5.6e8"};

// A cosine A (1 - cos 2 pi f t) at share of the envelope amplitude v_max / (2 pi f), v_max = 19.8 mm/s.
std::vector<std::string> cosine(double f_hz, double share) {
  const double a = share * 19.8e-3 / (2.0 * std::numbers::pi * f_hz);
  const double duration = std::max(5.0, std::min(30.0, 10.0 / f_hz));
  return {"trajectory.kind=cosine", "trajectory.amplitude_m=" + std::to_string(a),
          "trajectory.period_s=" + std::to_string(1.0 / f_hz), "simulation.duration_s=" + std::to_string(duration)};
}

// The grid's 10 mm step: smoothed over 2.5 s from t = 1 s, held to 6 s.
const std::vector<std::string> kStep10mm{"trajectory.kind=step",      "trajectory.amplitude_m=0.01",
                                         "trajectory.offset_m=0",     "trajectory.start_time_s=1",
                                         "trajectory.rise_time_s=2.5", "simulation.duration_s=6"};

struct Result {
  bool diverged;
  double steady_rms_m;
};

Result run(const std::string& scenario, const std::string& controller, std::vector<std::string> sets) {
  Scenario s = builtin_scenario(scenario);
  select_controller(s, controller);
  apply_overrides(s, sets);
  const ScenarioRun r = run_scenario(s);
  const double half = 0.5 * s.simulation.duration_s;
  double sum = 0.0;
  int n = 0;
  for (const TickRecord& t : r.record.ticks) {
    if (t.t < half) continue;
    const double e = t.x[0] - t.control.ref.position;
    sum += e * e;
    ++n;
  }
  return {r.metrics.diverged, n > 0 ? std::sqrt(sum / n) : NAN};
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The 1 kHz envelope design's smc-gp at a grid point (its --set's), and the same with one more field changed.
struct ShippedAndChanged {
  Result shipped;
  Result changed;
};
ShippedAndChanged shipped_and_changed(const std::vector<std::string>& point, const std::string& change) {
  return {run("cobem2019-1khz-envelope", "smc-gp", point), run("cobem2019-1khz-envelope", "smc-gp", join(point, {change}))};
}

TEST(EnvelopeScenario, LearnsTheMismatchedValveAt1Hz) {
  const double amplitude = 0.5 * 19.8e-3 / (2.0 * std::numbers::pi);
  const Result gp = run("cobem2019-1khz-envelope", "smc-gp", join(cosine(1.0, 0.5), kMismatch));
  const Result smc = run("cobem2019-1khz-envelope", "smc", join(cosine(1.0, 0.5), kMismatch));
  ASSERT_FALSE(gp.diverged);
  EXPECT_LT(gp.steady_rms_m, 0.02 * amplitude);
  EXPECT_LT(5.0 * gp.steady_rms_m, smc.steady_rms_m) << "smc " << smc.steady_rms_m << " m, smc-gp " << gp.steady_rms_m;
}

// At 3 Hz the observer's lag on the reference is what limited the law (57 um RMS at 3 Hz / 50 % on the
// nominal plant when it differentiated the position, session 7); on the tracking error it tracks to the
// sensor's noise floor (docs/envelope.md, "The observer on the tracking error").
TEST(EnvelopeScenario, TheObserverOnTheTrackingErrorTracksAt3Hz) {
  const double amplitude = 0.5 * 19.8e-3 / (2.0 * std::numbers::pi * 3.0);
  const Result on_error = run("cobem2019-1khz-envelope", "smc-gp", cosine(3.0, 0.5));
  const Result on_position =
      run("cobem2019-1khz-envelope", "smc-gp", join(cosine(3.0, 0.5), {"controller.differentiate=position"}));
  ASSERT_FALSE(on_error.diverged);
  EXPECT_LT(on_error.steady_rms_m, 0.005 * amplitude);
  EXPECT_GT(on_position.steady_rms_m, 5.0 * on_error.steady_rms_m) << on_position.steady_rms_m << " m";
}

// Issue 22: the oracle (the same law fed d*) must bound the learned law. d* alone lacks what the sampled loop
// adds through the true dead zone, which the learned law learns: on the grid's 10 mm step (2.5 s rise), mismatched,
// d* alone is 6x worse than the learned law (session 9; with the feed-forward half a tick ahead the cosines'
// hold is no longer part of it). With its GP on what d* leaves (controller.oracle_learns, the envelope
// scenario's default) it is within 1.1x, on the step and on the cosines.
TEST(EnvelopeScenario, TheOracleBoundsTheLearnedLaw) {
  const std::vector<std::vector<std::string>> references{join(kStep10mm, kMismatch), join(cosine(1.0, 0.5), kMismatch),
                                                         cosine(0.3, 0.5)};
  for (std::size_t i = 0; i < references.size(); ++i) {
    const std::vector<std::string>& sets = references[i];
    const Result learned = run("cobem2019-1khz-envelope", "smc-gp", sets);
    const Result oracle = run("cobem2019-1khz-envelope", "smc-oracle", sets);
    ASSERT_FALSE(oracle.diverged) << "reference " << i;
    EXPECT_LE(oracle.steady_rms_m, 1.1 * learned.steady_rms_m) << "reference " << i << ", learned " << learned.steady_rms_m;
  }
  const Result learned = run("cobem2019-1khz-envelope", "smc-gp", references[0]);
  const Result truth_alone =
      run("cobem2019-1khz-envelope", "smc-oracle", join(references[0], {"controller.oracle_learns=false"}));
  EXPECT_GT(truth_alone.steady_rms_m, 2.0 * learned.steady_rms_m) << "the step, learned " << learned.steady_rms_m;
}

// At 500 Hz the feedback's observer (omega_o = 49 rad/s) passes a 10 Hz error's e'' 156 degrees late: a label
// made from it has the wrong sign there and the learners integrate it (26.7 um, 17 % of A, at 10 Hz / 50 %,
// session 8's "10 Hz does not track"). The label's own observer at 3 omega_h / 8 keeps its phase (session 9).
TEST(EnvelopeScenario, TheLabelsObserverLetsThe500HzLawLearnAt10Hz) {
  const double amplitude = 0.5 * 19.8e-3 / (2.0 * std::numbers::pi * 10.0);
  const Result own = run("cobem2019-500hz-envelope", "smc-gp", cosine(10.0, 0.5));
  const Result late = run("cobem2019-500hz-envelope", "smc-gp",
                          join(cosine(10.0, 0.5), {"controller.label_observer_bandwidth_rad_s=0"}));
  ASSERT_FALSE(own.diverged);
  EXPECT_LT(own.steady_rms_m, 0.01 * amplitude);
  EXPECT_GT(late.steady_rms_m, 0.1 * amplitude) << "the feedback's observer for the label: " << late.steady_rms_m << " m";
}

// Where the model tracks within the sensor's noise, the loop's gain on that noise sets the error: the gains
// scheduled on the error (controller.gain_floor = 0.3) halve it on the nominal plant (0.39 -> 0.14 um at
// 0.3 Hz, session 10), and return in full where the model is wrong and the reference fast (the mismatched
// plant at 3 Hz: within 1.1x of the fixed gains).
TEST(EnvelopeScenario, TheErrorScheduledGainsHalveTheNoiseFloor) {
  const auto [scheduled, fixed] = shipped_and_changed(cosine(0.3, 0.1), "controller.gain_floor=1");
  ASSERT_FALSE(scheduled.diverged);
  EXPECT_LT(scheduled.steady_rms_m, 0.5 * fixed.steady_rms_m) << "fixed gains " << fixed.steady_rms_m << " m";
  const auto [fast, fast_fixed] = shipped_and_changed(join(cosine(3.0, 0.1), kMismatch), "controller.gain_floor=1");
  ASSERT_FALSE(fast.diverged);
  EXPECT_LT(fast.steady_rms_m, 1.1 * fast_fixed.steady_rms_m) << "fixed gains " << fast_fixed.steady_rms_m << " m";
}

// The mismatched plant's slowest cosine (30 s, 0.9 period) first moves left at 16.7 s, in the scored half: the
// left edge, 20 % wider, never seen. With the spool's share of the prior (gp.basis_spool_share, valve_basis.hpp;
// an option, docs/envelope.md design item 7) the basis predicts it from the right branch's wider edge and lower
// gain: the error 0.35 -> 0.20 um at 1 kHz.
TEST(EnvelopeScenario, TheSpoolsShareOfThePriorPredictsABranchNotYetVisited) {
  const auto [independent, shared] = shipped_and_changed(join(cosine(0.03, 0.5), kMismatch), "gp.basis_spool_share=0.5");
  ASSERT_FALSE(shared.diverged);
  EXPECT_LT(shared.steady_rms_m, 0.75 * independent.steady_rms_m) << "independent edges " << independent.steady_rms_m;
}

// A dead zone 20 % narrower than the model's: the exact inverse's jump across the model's dead zone lands past
// the true edges, a relay inside the loop (docs/envelope.md design item 8). With each branch's learned edge in the
// inverse the 1 Hz/10 % cosine is 2.61 -> 0.48 um at 1 kHz.
TEST(EnvelopeScenario, TheLearnedEdgesInTheInverseTrackADeadZoneNarrowerThanTheModels) {
  const std::vector<std::string> narrow{"plant.deadzone_left_V=-0.88", "plant.deadzone_right_V=0.72"};
  const auto [learned, model] = shipped_and_changed(join(cosine(1.0, 0.1), narrow), "gp.basis_edges_in_inverse=false");
  ASSERT_FALSE(learned.diverged);
  EXPECT_LT(learned.steady_rms_m, 0.4 * model.steady_rms_m) << "the model's edges " << model.steady_rms_m << " m";
}

// The same narrower dead zone at a hold: the sensor's noise turns the demand's sign, and each jump to the other
// branch's edge lands past its true edge, a relay (the 10 mm step's hold 3.1 um, behind the tuned baseline's 2.0).
// The hold margin keeps the reference's branch through the edge instead (docs/envelope.md design item 9): 0.21 um.
TEST(EnvelopeScenario, TheHoldMarginStopsTheRelayOfADeadZoneNarrowerThanTheModels) {
  const std::vector<std::string> narrow_step =
      join(kStep10mm, {"plant.deadzone_left_V=-0.88", "plant.deadzone_right_V=0.72"});
  const auto [held, jumping] = shipped_and_changed(narrow_step, "controller.deadzone_hold_margin_V=0");
  ASSERT_FALSE(held.diverged);
  EXPECT_LT(held.steady_rms_m, 0.25 * jumping.steady_rms_m) << "without the margin " << jumping.steady_rms_m << " m";
}

TEST(EnvelopeScenario, TracksTheNominalPlantWithinTwoPercent) {
  for (double f : {0.03, 0.3, 1.0}) {
    const double amplitude = 0.1 * 19.8e-3 / (2.0 * std::numbers::pi * f);
    const Result gp = run("cobem2019-1khz-envelope", "smc-gp", cosine(f, 0.1));
    ASSERT_FALSE(gp.diverged) << f << " Hz";
    EXPECT_LT(gp.steady_rms_m, 0.02 * amplitude) << f << " Hz";
  }
}

TEST(EnvelopeScenario, EveryRateStaysBoundedOnTheMismatchedPlant) {
  for (const char* name : {"cobem2019-100hz-envelope", "cobem2019-500hz-envelope", "cobem2019-1khz-envelope"}) {
    const Scenario s = builtin_scenario(name);
    EXPECT_EQ(s.controller.smc.u_max_V, 10.0) << name;
    const Result gp = run(name, "smc-gp", join(cosine(0.3, 0.5), kMismatch));
    EXPECT_FALSE(gp.diverged) << name;
  }
}

}  // namespace
}  // namespace ehagp
