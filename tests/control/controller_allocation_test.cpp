// SmcController::step() allocates nothing (issue 5): this binary replaces the
// global operator new and counts every allocation made while counting is on,
// across 1000 ticks after construction, for each compensator.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <string>

#include "ehagp/control/controller.hpp"
#include "ehagp/sim/simulated_controller.hpp"
#include "support/counting_new.hpp"

namespace ehagp {
namespace {

struct Case {
  const char* name;
  const char* kind;
  const char* label;
  const char* policy;
  std::vector<std::string> features;
  bool envelope = false;  // the envelope design's options: model-inverse feed-forward, conformal kappa
  const char* basis = "none";  // gp.basis
  bool residual_gp = true;     // gp.basis_residual_gp
  double label_observer = 0.0;  // controller.label_observer_bandwidth_rad_s (> 0: the high-gain differentiator)
  double gain_floor = 1.0;      // controller.gain_floor (< 1: the gains scheduled on the error)
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ControllerAllocation : public ::testing::TestWithParam<Case> {};

TEST_P(ControllerAllocation, StepAllocatesNothing) {
  const Case& c = GetParam();
  ControllerParams p = ControllerParams::paper();
  p.kind = c.kind;
  p.label = parse_mode<LabelSource>("controller.label", c.label);
  p.smc.b_hat = 380.0;
  p.smc.boundary_layer = BoundaryLayer::kSampled;
  p.smc.u_max_V = 10.0;
  p.gp.window = 30;  // fills after 31 ticks: most of the 1000 run with a full window
  p.gp.policy = parse_mode<WindowPolicyKind>("gp.policy", c.policy);
  p.gp.features.clear();
  for (const std::string& f : c.features) p.gp.features.push_back(parse_mode<GpFeature>("gp.features", f));
  p.gp.feature_scales.assign(c.features.size(), 1.0);
  if (c.envelope) {
    p.smc.feedforward = FeedforwardKind::kModelInverse;
    p.smc.gain_rule = GainRule::kConformal;
    p.smc.deadzone_blend_m_s3 = 5.0;
  }
  p.gp.basis = parse_mode<GpBasis>("gp.basis", c.basis);
  p.gp.basis_residual_gp = c.residual_gp;
  p.gp.basis_drift = 0.1;
  if (c.label_observer > 0.0) {
    p.differentiator.kind = DifferentiatorKind::kHighGain;
    p.smc.label_observer_bandwidth_rad_s = c.label_observer;
  }
  p.smc.gain_floor = c.gain_floor;
  SimulatedController ctrl(p, TrajectoryParams{}, 0.01, EhaParams{});

  double checksum = 0.0;
  long allocations = 0;
  {
    test::CountAllocations counter;
    for (int k = 0; k < 1000; ++k) {
      const double t = 0.01 * k;
      const double y = 0.2 * (1 - std::cos(std::numbers::pi * t / 15.0)) + 1e-3 * std::sin(5.0 * t);
      const ControlOutput out = ctrl.step({t, y}, std::sin(t));
      checksum += out.u;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0) << c.name;
  EXPECT_TRUE(std::isfinite(checksum));  // the loop is not optimized away
}

INSTANTIATE_TEST_SUITE_P(
    Compensators, ControllerAllocation,
    ::testing::Values(Case{"none", "smc", "estimate-difference", "fifo", {"s"}},
                      Case{"gp", "smc-gp", "estimate-difference", "fifo", {"s"}},
                      Case{"oracle", "smc-oracle", "estimate-difference", "fifo", {"s"}},
                      Case{"gp_jerk_label", "smc-gp", "jerk-differentiator", "fifo", {"s"}},
                      Case{"gp_oracle_label_least_informative", "smc-gp", "oracle", "least-informative", {"s"}},
                      Case{"gp_three_features", "smc-gp", "estimate-difference", "fifo", {"s", "xdot", "u_prev"}},
                      Case{"p_ff", "p-ff", "estimate-difference", "fifo", {"s"}},
                      Case{"pid_ff", "pid-ff", "estimate-difference", "fifo", {"s"}},
                      Case{"envelope_feedback_error", "smc-gp", "feedback-error", "fifo", {"s"}, true},
                      Case{"envelope_oracle", "smc-oracle", "estimate-difference", "fifo", {"s"}, true},
                      Case{"envelope_valve_basis", "smc-gp", "feedback-error", "fifo", {"s"}, true, "valve"},
                      Case{"envelope_valve_basis_alone", "smc-gp", "feedback-error", "fifo", {"s"}, true, "valve", false},
                      Case{"envelope_label_observer", "smc-gp", "feedback-error", "fifo", {"s"}, true, "valve", true, 150.0},
                      Case{"envelope_gain_schedule", "smc-gp", "feedback-error", "fifo", {"s"}, true, "valve", true, 150.0, 0.3}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// The rig's path: a streamed reference, late and missed samples, and a warm start.
TEST(ControllerAllocation, RigStepAndWarmStartAllocateNothing) {
  TrajectoryParams external;
  external.kind = TrajectoryKind::kExternal;
  SmcController ctrl(ControllerParams{}, external, 0.01);
  for (int k = 0; k < 50; ++k) ctrl.step({0.01 * k, 1e-3 * k, ReferenceSample{1e-3 * k, 0.1, 0.0, 0.0}});
  const GpWindow saved = ctrl.gp_window();
  ASSERT_GT(saved.size(), 0U);

  double checksum = 0.0;
  long allocations = 0;
  {
    test::CountAllocations counter;
    ctrl.warm_start(saved);
    double t = 0.0;
    for (int k = 0; k < 1000; ++k) {
      t += (k % 10 == 9) ? 0.02 : 0.01 + 1e-4 * std::sin(k);  // jitter, and every tenth tick missed
      const ReferenceSample r{0.2 * std::sin(t), 0.2 * std::cos(t), -0.2 * std::sin(t), -0.2 * std::cos(t)};
      const ControlOutput out = ctrl.step({t, r.position + 1e-4 * std::sin(9.0 * t), r});
      checksum += out.u;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(std::isfinite(checksum));
}

// The counter itself works (so a zero above means something).
TEST(ControllerAllocation, CounterSeesAnAllocation) {
  long allocations = 0;
  {
    test::CountAllocations counter;
    auto* v = new std::vector<double>(100);
    allocations = counter.count();
    delete v;
  }
  EXPECT_GE(allocations, 1);
}

}  // namespace
}  // namespace ehagp
