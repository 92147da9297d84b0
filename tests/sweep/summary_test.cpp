// Sweep statistics: numpy's percentiles, groups per controller and grid
// point, and only completed runs in the metric statistics.

#include "ehagp/sweep/summary.hpp"

#include <gtest/gtest.h>

namespace ehagp {
namespace {

TEST(Describe, MatchesNumpy) {
  const MetricStats s = describe("m", {10, 2, 9, 1, 3, 4, 5, 6, 7, 8});
  EXPECT_EQ(s.n, 10U);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_NEAR(s.std, 3.0276503540974917, 1e-12);  // numpy.std(ddof=1)
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_NEAR(s.p5, 1.45, 1e-12);   // numpy.percentile(x, 5)
  EXPECT_NEAR(s.p95, 9.55, 1e-12);  // numpy.percentile(x, 95)
  const MetricStats one = describe("m", {4.0});
  EXPECT_DOUBLE_EQ(one.std, 0.0);
  EXPECT_DOUBLE_EQ(one.p95, 4.0);
  EXPECT_EQ(describe("m", {}).n, 0U);
}

RunsTable table() {
  RunsTable t;
  t.header = {"index", "id", "controller", "status", "reason", "seed", "grid:gp.window"};
  for (const std::string& m : metric_columns()) t.header.push_back(m);
  const auto row = [&](int index, const std::string& c, const std::string& status, const std::string& window, double e) {
    std::vector<std::string> r{std::to_string(index), "id" + std::to_string(index), c, status, "", "0", window};
    for (const std::string& m : metric_columns()) r.push_back(m == "rms_error_m" ? std::to_string(e) : "0");
    t.rows.push_back(r);
  };
  row(3, "smc-gp", "ok", "20", 3.0);
  row(0, "smc", "ok", "10", 10.0);
  row(1, "smc-gp", "ok", "10", 1.0);
  row(2, "smc", "diverged", "20", 1000.0);
  row(4, "smc-gp", "failed", "20", 0.0);
  return t;
}

TEST(Summarize, GroupsByControllerAndGridPointOverCompletedRuns) {
  const SweepSummary s = summarize(table());
  EXPECT_EQ(s.runs, 5U);
  EXPECT_EQ(s.ok, 3U);
  EXPECT_EQ(s.diverged, 1U);
  EXPECT_EQ(s.failed, 1U);
  EXPECT_EQ(s.grid_axes, (std::vector<std::string>{"gp.window"}));
  ASSERT_EQ(s.by_controller.size(), 2U);
  EXPECT_EQ(s.by_controller[0].controller, "smc");  // order of the run index
  EXPECT_EQ(s.by_controller[0].runs, 2U);
  EXPECT_EQ(s.by_controller[0].diverged, 1U);
  EXPECT_EQ(s.by_controller[0].metrics[0].metric, "rms_error_m");
  EXPECT_EQ(s.by_controller[0].metrics[0].n, 1U);  // the diverged run is not in the statistics
  EXPECT_DOUBLE_EQ(s.by_controller[1].metrics[0].mean, 2.0);
  ASSERT_EQ(s.by_grid_point.size(), 4U);
  EXPECT_EQ(s.by_grid_point[2].grid[0].second, "20");
  EXPECT_EQ(s.by_grid_point[3].failed, 1U);
  const std::string md = summary_markdown(s);
  EXPECT_NE(md.find("| smc | 2 | 50.0% | 0 | 0 | 1e+04 |"), std::string::npos) << md;  // 0 flagged
  const std::string json = summary_json(s);
  EXPECT_NE(json.find("\"share_diverged\": 0.2"), std::string::npos) << json;
}

// Issue 22: the completed runs whose metric columns raise a run flag (run_status.hpp) are counted.
TEST(Summarize, CountsTheFlaggedCompletedRuns) {
  RunsTable t = table();
  const auto set = [&](std::size_t row, const char* metric, const char* value) {
    t.rows[row][t.column(metric)] = value;
  };
  set(0, "steady_error_share", "0.3");   // smc-gp, index 3: inaccurate
  set(0, "saturated_share", "0.2");      // and saturates
  set(1, "tv_u_V_per_s", "500");         // smc, index 0: chatters (bound 48)
  set(1, "chatter_bound_V_per_s", "48");
  set(2, "steady_error_share", "0.05");  // smc-gp, index 1: clean
  set(3, "steady_error_share", "0.9");   // diverged: not counted
  const SweepSummary s = summarize(t);
  EXPECT_EQ(s.flagged, 2U);
  EXPECT_EQ(s.by_controller[0].flagged, 1U);
  EXPECT_EQ(s.by_controller[0].flag_counts, (std::vector<std::size_t>{0, 1, 0}));
  EXPECT_EQ(s.by_controller[1].flag_counts, (std::vector<std::size_t>{1, 0, 1}));
  const std::string md = summary_markdown(s);
  EXPECT_NE(md.find("| smc-gp | 3 | 0.0% | 1 | 1 (1 inaccurate, 1 saturates) |"), std::string::npos) << md;
  const std::string json = summary_json(s);
  EXPECT_NE(json.find("\"flags\": {\n        \"inaccurate\": 1,\n        \"chatters\": 0,\n        \"saturates\": 1"), std::string::npos) << json;
}

}  // namespace
}  // namespace ehagp
