// The servo loops p-ff and pid-ff (servo_controller.hpp) and their tuning rule
// (servo_tuning.hpp), against oracles that do not share their code: the Routh-Hurwitz
// conditions of the closed loop's characteristic polynomial, the model inverse written
// again from eqs. (1)-(3), and the real plant in closed loop.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ehagp/control/controller_kinds.hpp"
#include "ehagp/control/servo_controller.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {
namespace {

// Hurwitz conditions of c4 s^4 + c3 s^3 + c2 s^2 + c1 s + c0 (all roots in the left half-plane).
bool quartic_is_hurwitz(double c4, double c3, double c2, double c1, double c0) {
  if (!(c4 > 0 && c3 > 0 && c2 > 0 && c1 > 0 && c0 > 0)) return false;
  return c3 * c2 - c4 * c1 > 0 && c3 * c2 * c1 - c4 * c1 * c1 - c3 * c3 * c0 > 0;
}

TEST(ServoRule, PureProportionalLoopStaysBelowTheRouthLimit) {
  // No lag allowed in effect (a corner far above omega_h) and a tiny period: the P loop's
  // characteristic polynomial is s^3 + a2 s^2 + a1 s + a0 + Kp b, stable iff Kv < a2 (a0 ~ 0).
  const ServoModel m = servo_model(EhaParams{});
  ServoParams p;
  p.lag_hz = 1e5;
  const ServoGains g = servo_rule(m, p, false, 1e-6);
  EXPECT_LT(g.velocity_gain_1_s, m.a.a2);
  EXPECT_GT(g.velocity_gain_1_s, 0.2 * m.a.a2);  // not a timid gain either
}

TEST(ServoRule, ChosenLagLoopIsHurwitzStableAndBeatsThePureLimit) {
  const ServoModel m = servo_model(EhaParams{});
  const ServoGains g = servo_rule(m, ServoParams{}, false, 1e-5);  // delay negligible
  ASSERT_GT(g.lag_hz, 0.0);
  const double wf = 2.0 * std::numbers::pi * g.lag_hz;
  // (s/wf + 1)(s^3 + a2 s^2 + a1 s + a0) + Kp b = 0
  const LinearCoefficients& a = m.a;
  const double kb = g.kp_V_m * m.b_mean;
  EXPECT_TRUE(quartic_is_hurwitz(1.0 / wf, 1.0 + a.a2 / wf, a.a2 + a.a1 / wf, a.a1 + a.a0 / wf, a.a0 + kb));
  EXPECT_GT(g.velocity_gain_1_s, m.a.a2);  // the lag got past Kv < a2 (docs/baselines.md)
  EXPECT_LE(g.max_sensitivity, ServoParams{}.max_sensitivity * (1 + 1e-9));
}

TEST(ServoRule, TooSlowARateIsRefusedWithTheReason) {
  ServoParams p;
  p.max_sensitivity = 1.0001;
  try {
    servo_rule(servo_model(EhaParams{}), p, true, 0.05);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_sensitivity"), std::string::npos) << e.what();
  }
}

// y = x_d exactly: no feedback acts, u is the model inverse with the pressure factor and the
// dead-zone inverse, written here again from eqs. (1)-(3).
TEST(ServoController, FeedforwardIsTheModelInverse) {
  ControllerParams params;
  params.kind = "p-ff";
  TrajectoryParams tr;
  tr.amplitude_m = 0.01;
  tr.period_s = 2.0;
  const EhaParams& n = params.nominal;
  const double root = std::sqrt(n.supply_pressure_Pa / n.fluid_density_kg_m3);
  const double flow = 4.0 * n.bulk_modulus_Pa * n.piston_area_m2 * n.discharge_coefficient * n.orifice_width_m /
                      (n.total_volume_m3 * n.load_mass_kg);
  const double bl = flow * n.valve_gain_left_m_V * root, br = flow * n.valve_gain_right_m_V * root;
  const double b = 0.5 * (bl + br);
  const LinearCoefficients a = linear_coefficients(n);
  const std::unique_ptr<Controller> c = make_controller(params, tr, 1e-3);
  const Trajectory ref(tr);
  for (int k = 0; k < 2000; ++k) {
    const double t = 1e-3 * k;
    const ReferenceSample r = ref(t);
    const ControlOutput out = c->step({t, r.position});
    const double w = (r.jerk + a.a2 * r.acceleration + a.a1 * r.velocity + a.a0 * r.position) / b;
    const double pl = (n.load_mass_kg * r.acceleration + n.load_damping_Ns_m * r.velocity +
                       n.load_stiffness_N_m * r.position) / n.piston_area_m2;
    const double wp = w / std::sqrt(std::max(1.0 - std::copysign(1.0, w) * pl / n.supply_pressure_Pa, 0.05));
    const double ramp = std::min(1.0, std::abs(wp) / params.p_ff.deadzone_blend_V);
    const double expected = wp >= 0 ? n.deadzone_right_V * ramp + wp * b / br : n.deadzone_left_V * ramp + wp * b / bl;
    ASSERT_NEAR(out.u, expected, 1e-9 * (1.0 + std::abs(expected))) << "t = " << t;
    EXPECT_TRUE(std::isnan(out.smc.s) && std::isnan(out.smc.d_hat) && std::isnan(out.smc.kappa));
  }
}

TEST(ServoController, BadSampleClosesTheValve) {
  ControllerParams params;
  params.kind = "pid-ff";
  const std::unique_ptr<Controller> c = make_controller(params, TrajectoryParams{}, 1e-3);
  c->step({0.0, 0.0});
  const ControlOutput out = c->step({1e-3, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(out.u, 0.0);
  EXPECT_NE(out.flags & kFlagBadSample, 0U);
  EXPECT_TRUE(std::isfinite(c->step({2e-3, 0.0}).u));  // and the next good sample goes on
}

TEST(ServoController, AntiWindupBoundsTheIntegralInSaturation) {
  ControllerParams params;
  params.kind = "pid-ff";
  params.smc.u_max_V = 2.0;
  TrajectoryParams hold;  // x_d = 0.2 (1 - cos) ... at t = 0 it is 0; hold a 0.1 m error instead
  hold.kind = TrajectoryKind::kStep;
  hold.amplitude_m = 0.1;
  hold.start_time_s = 0.0;
  hold.rise_time_s = 1e-3;
  const std::unique_ptr<Controller> c = make_controller(params, hold, 1e-3);
  for (int k = 0; k < 5000; ++k) {
    EXPECT_LE(std::abs(c->step({1e-3 * k, 0.0}).u), 2.0);  // the plant never moves: saturated throughout
  }
  // Error reversed: without anti-windup the integral of 5 s of 0.1 m would hold u at +2 V for seconds.
  int ticks_to_reverse = 0;
  while (c->step({5.0 + 1e-3 * ticks_to_reverse, 0.2}).u > 0.0 && ticks_to_reverse < 5000) ++ticks_to_reverse;
  EXPECT_LT(ticks_to_reverse, 50);
}

// RMS of x - x_d over the ticks from t0 on.
double rms_error_from(const ScenarioRun& run, double t0) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const TickRecord& r : run.record.ticks) {
    if (r.t < t0) continue;
    sum += std::pow(r.x[0] - r.control.ref.position, 2);
    ++n;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

// The figures: on the paper's plant at 1 kHz with the 2 um + 1 um sensor and a +-10 V
// amplifier, a 1.58 mm cosine at 1 Hz is tracked to <= 3 um RMS in steady state.
TEST(ServoController, TracksAFastCosineOnTheNominalPlant) {
  for (const char* kind : {"p-ff", "pid-ff"}) {
    Scenario s = builtin_scenario("cobem2019-1khz-noisy");
    select_controller(s, kind);
    s.controller.smc.u_max_V = 10.0;
    s.trajectory.amplitude_m = 1.58e-3;
    s.trajectory.period_s = 1.0;
    s.simulation.duration_s = 10.0;
    const ScenarioRun run = run_scenario(s);
    EXPECT_LT(rms_error_from(run, 5.0), 3e-6) << kind;
    EXPECT_FALSE(run.metrics.diverged);
    EXPECT_TRUE(std::isnan(run.metrics.max_kappa)) << "no switching gain: null in metrics.json";
  }
}

// The zero-order hold applies each u for a tick: a feed-forward of the reference at the tick lags it by Tc / 2 on
// average. Taken half a tick ahead (controller.feedforward_lead_ticks = 0.5) it does not: at 100 Hz on a 3 Hz
// cosine the servo loops' steady error falls by far more than 3x (the lag alone is 2 pi f A x Tc / 2 = 2 mm/s x 5 ms).
TEST(ServoController, FeedforwardHalfATickAheadMakesUpForTheHold) {
  const auto steady_rms = [](const char* kind, double lead_ticks) {
    Scenario s = builtin_scenario("cobem2019-100hz");
    select_controller(s, kind);
    s.controller.smc.feedforward_lead_ticks = lead_ticks;
    s.trajectory.amplitude_m = 0.1 * 19.8e-3 / (2.0 * std::numbers::pi * 3.0);
    s.trajectory.period_s = 1.0 / 3.0;
    s.simulation.duration_s = 5.0;
    const ScenarioRun run = run_scenario(s);
    EXPECT_FALSE(run.metrics.diverged) << kind;
    return rms_error_from(run, 2.5);
  };
  for (const char* kind : {"p-ff", "pid-ff"}) {
    const double at_the_tick = steady_rms(kind, 0.0);
    const double mid_hold = steady_rms(kind, 0.5);
    EXPECT_LT(mid_hold, at_the_tick / 3.0) << kind << ": " << at_the_tick << " m at the tick, " << mid_hold << " m";
  }
}

}  // namespace
}  // namespace ehagp
