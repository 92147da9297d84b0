// Open-loop replay against a hand-rolled RK4 loop: on an aligned grid (u
// changing only on grid points) and with a change point inside a step (the
// step split by hand at the change point).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/open_loop.hpp"
#include "support/vector_source.hpp"

namespace ehagp {
namespace {

using test::VectorSource;

// Classic RK4, written here rather than taken from integrate/rk4.hpp.
State rk4(const EhaPlant& plant, const State& x, double u, double h) {
  const State k1 = plant.derivatives(x, u);
  const State k2 = plant.derivatives(State(x + 0.5 * h * k1), u);
  const State k3 = plant.derivatives(State(x + 0.5 * h * k2), u);
  const State k4 = plant.derivatives(State(x + h * k3), u);
  return State(x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

SimulationParams grid_params() {
  SimulationParams sim;
  sim.sim_rate_hz = 512.0;  // h = 2^-9 s: grid times are exact in binary
  sim.control_rate_hz = 128.0;
  return sim;
}

std::vector<OpenLoopRow> replay(const EhaPlant& plant, const SimulationParams& sim,
                                std::vector<VoltageSample> samples) {
  VectorSource src(std::move(samples));
  std::vector<OpenLoopRow> rows;
  const OpenLoopSummary summary = replay_open_loop(plant, sim, src, [&](const OpenLoopRow& r) { rows.push_back(r); });
  EXPECT_EQ(summary.rows, rows.size());
  return rows;
}

void expect_state_near(const State& expected, const State& actual, const std::string& where) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i]))) << where << " component " << i;
  }
}

TEST(OpenLoopReplay, AlignedGridEqualsHandRolledRk4) {
  const EhaPlant plant{EhaParams{}};
  const SimulationParams sim = grid_params();
  const double h = 1.0 / 512.0;
  // u changes every 4 steps, on grid points only; crosses the dead zone both ways.
  std::vector<VoltageSample> samples;
  const double levels[] = {2.0, 0.0, -3.0, 1.0, 5.0, -0.5, -2.0, 0.95};
  for (int k = 0; k < 8; ++k) samples.push_back({4 * k * h, levels[k]});
  samples.push_back({32 * h, 0.0});  // the end
  const auto rows = replay(plant, sim, samples);

  ASSERT_EQ(rows.size(), 33U);  // t = 0 .. 32 h, both ends
  State x = State::Zero();
  for (int j = 0; j <= 32; ++j) {
    const double u = levels[std::min(j / 4, 7)];
    if (j < 32) {
      EXPECT_EQ(rows[j].u, u) << "row " << j;
    }
    EXPECT_EQ(rows[j].t, j * h);
    expect_state_near(x, rows[j].x, "row " + std::to_string(j));
    EXPECT_NEAR(rows[j].load_pressure, plant.load_pressure(x), 1e-9 * (1 + std::abs(plant.load_pressure(x))));
    EXPECT_EQ(rows[j].spool, plant.spool_position(rows[j].u));
    x = rk4(plant, x, u, h);  // u of the interval [j h, (j + 1) h]
  }
  EXPECT_GT(std::abs(rows.back().x[0]), 1e-7);  // the input moved the piston
}

TEST(OpenLoopReplay, MidStepChangePointSplitsTheStep) {
  const EhaPlant plant{EhaParams{}};
  const SimulationParams sim = grid_params();
  const double h = 1.0 / 512.0;
  // Change points at 1.6 h and 5.3 h (inside steps 2 and 6), end at 8 h.
  const std::vector<VoltageSample> samples{{0.0, 3.0}, {1.6 * h, -2.5}, {5.3 * h, 1.5}, {8 * h, 0.0}};
  const auto rows = replay(plant, sim, samples);
  ASSERT_EQ(rows.size(), 9U);

  // By hand: whole steps, except the two split at the change points.
  std::vector<State> expected(9);
  State x = State::Zero();
  expected[0] = x;
  x = rk4(plant, x, 3.0, h);  // [0, h]
  expected[1] = x;
  x = rk4(plant, x, 3.0, 0.6 * h);   // [h, 1.6 h]
  x = rk4(plant, x, -2.5, 0.4 * h);  // [1.6 h, 2 h]
  expected[2] = x;
  for (int j = 3; j <= 5; ++j) {
    x = rk4(plant, x, -2.5, h);
    expected[j] = x;
  }
  x = rk4(plant, x, -2.5, 0.3 * h);  // [5 h, 5.3 h]
  x = rk4(plant, x, 1.5, 0.7 * h);   // [5.3 h, 6 h]
  expected[6] = x;
  for (int j = 7; j <= 8; ++j) {
    x = rk4(plant, x, 1.5, h);
    expected[j] = x;
  }
  const double u_at_row[] = {3.0, 3.0, -2.5, -2.5, -2.5, -2.5, 1.5, 1.5};
  for (int j = 0; j <= 8; ++j) {
    EXPECT_NEAR(rows[j].t, j * h, 1e-15);
    expect_state_near(expected[j], rows[j].x, "row " + std::to_string(j));
    if (j < 8) {
      EXPECT_EQ(rows[j].u, u_at_row[j]) << "row " << j;
    }
  }
  // Not splitting would give a visibly different state (the test can tell).
  State unsplit = State::Zero();
  unsplit = rk4(plant, unsplit, 3.0, h);
  unsplit = rk4(plant, unsplit, 3.0, h);
  EXPECT_GT(std::abs(unsplit[2] - expected[2][2]), 1e-6);
}

TEST(OpenLoopReplay, StartsAtTheFirstSampleTime) {
  const EhaPlant plant{EhaParams{}};
  const SimulationParams sim = grid_params();
  const double h = 1.0 / 512.0;
  const auto rows = replay(plant, sim, {{10.0, 2.0}, {10.0 + 3 * h, 0.0}});
  ASSERT_EQ(rows.size(), 4U);
  EXPECT_EQ(rows[0].t, 10.0);
  EXPECT_EQ(rows[0].x, State::Zero());
  EXPECT_EQ(rows[3].t, 10.0 + 3 * h);
}

TEST(OpenLoopReplay, SingleSampleGivesOneRow) {
  const EhaPlant plant{EhaParams{}};
  const auto rows = replay(plant, grid_params(), {{0.5, 2.0}});
  ASSERT_EQ(rows.size(), 1U);
  EXPECT_EQ(rows[0].t, 0.5);
  EXPECT_EQ(rows[0].u, 2.0);
}

TEST(OpenLoopReplay, RejectsAnEmptySource) {
  const EhaPlant plant{EhaParams{}};
  VectorSource empty({});
  try {
    replay_open_loop(plant, grid_params(), empty, [](const OpenLoopRow&) {});
    FAIL() << "empty source accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no data rows"), std::string::npos) << e.what();
  }
}

TEST(OpenLoopReplay, RejectsTimeThatDoesNotIncrease) {
  const EhaPlant plant{EhaParams{}};
  for (const double bad_t : {0.01, 0.005}) {
    VectorSource src({{0.0, 1.0}, {0.01, 2.0}, {bad_t, 3.0}, {0.05, 0.0}});
    int rows = 0;
    try {
      replay_open_loop(plant, grid_params(), src, [&](const OpenLoopRow&) { ++rows; });
      FAIL() << "time " << bad_t << " after 0.01 accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("increase"), std::string::npos) << e.what();
    }
  }
}

TEST(OpenLoopReplay, RejectsInvalidSimulationParams) {
  const EhaPlant plant{EhaParams{}};
  SimulationParams sim = grid_params();
  sim.control_rate_hz = 100.0;  // 512 / 100 is not an integer
  VectorSource src({{0.0, 1.0}, {1.0, 0.0}});
  EXPECT_THROW(replay_open_loop(plant, sim, src, [](const OpenLoopRow&) {}), std::invalid_argument);
}

}  // namespace
}  // namespace ehagp
