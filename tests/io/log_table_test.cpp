// The log reader of `ehagp fit-gp` (include/ehagp/io/log_table.hpp): only the
// requested columns kept, empty cells as NaN, every malformed input an
// InputError naming file:line and what is wrong; the GP pairs it builds (label
// of row k with the features of row k-1); and a real log.csv written by the
// streaming writer read back bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "ehagp/io/errors.hpp"
#include "ehagp/io/log_table.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

LogTable read_text(const std::string& text, const std::vector<std::string>& columns,
                   std::size_t max_rows = kMaxLogRows) {
  std::istringstream in(text);
  return LogTable::read(in, "log.csv", columns, max_rows);
}

TEST(LogTable, KeepsOnlyTheRequestedColumnsAndReadsEmptyCellsAsNaN) {
  const LogTable t = read_text("a,b,c\n1,2,3\n4,,6e-3\n", {"c", "b"});
  EXPECT_EQ(t.rows(), 2U);
  EXPECT_EQ(t.column("c"), (std::vector<double>{3.0, 6e-3}));
  ASSERT_EQ(t.column("b").size(), 2U);
  EXPECT_EQ(t.column("b")[0], 2.0);
  EXPECT_TRUE(std::isnan(t.column("b")[1]));
  EXPECT_THROW(t.column("a"), std::out_of_range) << "a was not requested";
}

TEST(LogTable, ToleratesByteOrderMarkCrlfSpacesAndBlankLines) {
  const LogTable t = read_text("\xEF\xBB\xBFt, u\r\n0, 1.5\r\n\r\n0.01,-2\r\n\n", {"t", "u"});
  EXPECT_EQ(t.rows(), 2U);
  EXPECT_EQ(t.column("u"), (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(t.column("t"), (std::vector<double>{0.0, 0.01}));
}

TEST(LogTable, ReadsNanAndInfCellsAsNumbers) {
  const LogTable t = read_text("x\nnan\ninf\n-inf\n", {"x"});
  ASSERT_EQ(t.rows(), 3U);
  EXPECT_TRUE(std::isnan(t.column("x")[0]));
  EXPECT_EQ(t.column("x")[1], HUGE_VAL);
  EXPECT_EQ(t.column("x")[2], -HUGE_VAL);
}

struct BadLog {
  const char* name;
  std::string text;
  std::vector<std::string> columns;
  std::size_t max_rows;
  std::vector<std::string> fragments;  // each must appear in the message
};

class LogTableRejects : public ::testing::TestWithParam<BadLog> {};

TEST_P(LogTableRejects, WithFileLineAndReason) {
  const BadLog& c = GetParam();
  try {
    read_text(c.text, c.columns, c.max_rows);
    FAIL() << "accepted: " << c.text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("log.csv:", 0), 0U) << what;
    for (const auto& f : c.fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' not in: " << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, LogTableRejects,
    ::testing::Values(
        BadLog{"empty", "", {"a"}, kMaxLogRows, {"log.csv:1:", "empty"}},
        BadLog{"missing_column", "a,b\n1,2\n", {"a", "label"}, kMaxLogRows, {":1:", "missing column(s) label", "a,b"}},
        BadLog{"duplicate_name", "a,b,a\n", {"a"}, kMaxLogRows, {":1:", "\"a\" twice"}},
        BadLog{"empty_name", "a,,b\n", {"a"}, kMaxLogRows, {":1:", "empty column name"}},
        BadLog{"short_row", "a,b\n1,2\n3\n", {"a"}, kMaxLogRows, {":3:", "row has 1 cells", "header has 2"}},
        BadLog{"long_row", "a,b\n1,2,3\n", {"a"}, kMaxLogRows, {":2:", "row has 3 cells"}},
        BadLog{"non_numeric", "a,b\n1,x1\n", {"a"}, kMaxLogRows, {":2:", "column b", "\"x1\"", "not a number"}},
        BadLog{"trailing_garbage", "a\n1.5V\n", {"a"}, kMaxLogRows, {":2:", "\"1.5V\""}},
        BadLog{"nul_byte", std::string("a\n1\n2\0\n", 7), {"a"}, kMaxLogRows, {":3:", "NUL"}},
        BadLog{"too_many_rows", "a\n1\n2\n3\n", {"a"}, 2, {":4:", "more than 2 data rows", "head -n 3"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(LogTable, MissingFileIsAnInputError) {
  try {
    LogTable::read_file("/nonexistent/log.csv", {"a"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

// Pair j = (features of row k-1, label of row k); u_prev is u of the row
// before the feature row (0 for row 0, as the controller starts); a pair with
// a non-finite label or feature is dropped. Expected values read off the text.
TEST(LoggedGpPairs, PairTheLabelWithTheFeaturesOfTheTickBefore) {
  const std::string text =
      "t,s,u,label,d_true,xdot_hat\n"
      "0,0.5,10,,100,7\n"    // row 0: no label yet
      "1,0.25,20,1,101,8\n"  // row 1
      "2,0.125,30,,102,9\n"  // row 2: missing label -> pair (row 1, row 2) dropped
      "3,0.0625,40,3,103,nan\n"  // row 3
      "4,1,50,4,104,11\n";   // row 4: its features are row 3's, xdot_hat NaN -> dropped when xdot is a feature
  const std::vector<GpFeature> features{GpFeature::kS, GpFeature::kUPrev};
  const LogTable t = read_text(text, log_columns_for_pairs(features));
  const LoggedGpPairs p = logged_gp_pairs(t, features, "log.csv");
  EXPECT_EQ(p.ticks, 5U);
  ASSERT_EQ(p.labels.size(), 3);  // k = 1, 3, 4
  EXPECT_EQ(p.labels(0), 1.0);
  EXPECT_EQ(p.features(0, 0), 0.5);  // s of row 0
  EXPECT_EQ(p.features(0, 1), 0.0);  // u before row 0
  EXPECT_EQ(p.held_u(0), 10.0);
  EXPECT_EQ(p.d_true(0), 101.0);
  EXPECT_EQ(p.labels(1), 3.0);
  EXPECT_EQ(p.features(1, 0), 0.125);  // s of row 2
  EXPECT_EQ(p.features(1, 1), 20.0);   // u of row 1
  EXPECT_EQ(p.held_u(1), 30.0);
  EXPECT_EQ(p.labels(2), 4.0);
  EXPECT_EQ(p.features(2, 0), 0.0625);
  EXPECT_EQ(p.features(2, 1), 30.0);
  EXPECT_EQ(p.d_true(2), 104.0);

  const std::vector<GpFeature> with_velocity{GpFeature::kXdot};
  const LogTable tv = read_text(text, log_columns_for_pairs(with_velocity));
  const LoggedGpPairs pv = logged_gp_pairs(tv, with_velocity, "log.csv");
  ASSERT_EQ(pv.labels.size(), 2) << "the pair whose feature row has xdot_hat = nan is dropped";
  EXPECT_EQ(pv.features(0, 0), 7.0);
  EXPECT_EQ(pv.features(1, 0), 9.0);
}

TEST(LoggedGpPairs, NoCompletePairIsAnInputError) {
  const std::vector<GpFeature> features{GpFeature::kS};
  const LogTable t = read_text("t,s,u,label,d_true\n0,1,2,,4\n1,1,2,,4\n", log_columns_for_pairs(features));
  EXPECT_THROW(logged_gp_pairs(t, features, "log.csv"), InputError);
}

// Issue 16 item 17: a log whose times repeat or go backwards is not one run in order.
TEST(LoggedGpPairs, TimesThatDoNotIncreaseAreAnInputError) {
  const std::vector<GpFeature> features{GpFeature::kS};
  for (const char* text : {"t,s,u,label,d_true\n0,1,2,,4\n0.01,1,2,3,4\n0.01,1,2,3,4\n",
                           "t,s,u,label,d_true\n0,1,2,,4\n0.02,1,2,3,4\n0.01,1,2,3,4\n"}) {
    const LogTable t = read_text(text, log_columns_for_pairs(features));
    try {
      logged_gp_pairs(t, features, "log.csv");
      FAIL() << "no InputError for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("data row 3: t = 0.01 s does not increase"), std::string::npos) << e.what();
    }
  }
}

// A real run streamed to log.csv and read back: every feature, label and
// d_true equal to the record's value, bit for bit (shortest round-trip numbers).
TEST(LoggedGpPairs, ReadBackARealLogExactly) {
  Scenario s = builtin_scenario("cobem2019-tuned");
  select_controller(s, "smc-gp");
  s.simulation.duration_s = 2.0;
  const ScenarioRun run = run_scenario(s);
  std::string tmpl = (fs::temp_directory_path() / "ehagp_log_table_XXXXXX").string();
  const fs::path dir = mkdtemp(tmpl.data());
  const std::string path = (dir / "log.csv").string();
  write_log_csv(path, run.record);

  const std::vector<GpFeature> features{GpFeature::kS, GpFeature::kXdot, GpFeature::kUPrev};
  const LogTable t = LogTable::read_file(path, log_columns_for_pairs(features));
  const LoggedGpPairs p = logged_gp_pairs(t, features, path);
  const auto& rows = run.record.ticks;
  ASSERT_EQ(p.ticks, rows.size());
  ASSERT_EQ(static_cast<std::size_t>(p.labels.size()), rows.size() - 1) << "every tick after the first has a label";
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(k - 1);
    EXPECT_EQ(p.labels(j), rows[k].control.smc.label) << k;
    EXPECT_EQ(p.d_true(j), rows[k].d_true) << k;
    EXPECT_EQ(p.features(j, 0), rows[k - 1].control.smc.s) << k;
    EXPECT_EQ(p.features(j, 1), rows[k - 1].control.x_hat[1]) << k;
    EXPECT_EQ(p.features(j, 2), k >= 2 ? rows[k - 2].control.u : 0.0) << k;
    EXPECT_EQ(p.held_u(j), rows[k - 1].control.u) << k;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ehagp
