// Issue 22 item 5: `ehagp envelope` runs the grid of envelope_grid.hpp for each
// controller named, into envelope.csv and envelope.md, and draws the tracking
// Bode plot (tools/plot_envelope.py). The built CLI without a shell, in a fresh folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_folder_test.hpp"
#include "ehagp/sweep/csv.hpp"

namespace ehagp::test {
namespace {

using EnvelopeCommand = CliFolderTest;

TEST_F(EnvelopeCommand, RunsTheGridForEachControllerNamed) {
  const CliResult r = cli({"envelope", "--controllers", "smc-gp,smc", "--jobs", "2", "--out", "env"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream csv(slurp(work_ / "env" / "envelope.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const std::vector<std::string> header = *split_csv_line(line);
  const auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(*split_csv_line(line));
  ASSERT_EQ(rows.size(), 14U * 2U);  // 12 cosines and 2 steps, each controller
  EXPECT_EQ(rows[0][col("point")], "cosine 0.03 Hz 10%");
  EXPECT_EQ(rows[0][col("controller")], "smc-gp");
  EXPECT_EQ(rows[1][col("controller")], "smc");
  for (const auto& row : rows) {
    const double a = std::stod(row[col("amplitude_m")]);
    const double rms = std::stod(row[col("rms_error_second_half_m")]);
    EXPECT_NEAR(std::stod(row[col("relative_error")]), rms / a, 1e-12 * rms / a) << row[0];
    EXPECT_LE(std::stod(row[col("reference_envelope_ratio")]), 0.51) << row[0];  // inside the envelope
  }
  const std::string table = slurp(work_ / "env" / "envelope.md");
  EXPECT_EQ(r.out, table);
  EXPECT_NE(table.find("| reference | A (mm) | duration (s) | smc-gp | smc |"), std::string::npos) << table;
  EXPECT_NE(table.find("| step 50 mm / 12 s | 50 | 25 |"), std::string::npos) << table;
  if (python_with_matplotlib()) {
    EXPECT_GT(slurp(work_ / "env" / "envelope.png").size(), 10000U) << r.err;
  }
}

TEST_F(EnvelopeCommand, AnUnknownControllerIsABadCommandLine) {
  const CliResult r = cli({"envelope", "--controllers", "smc-gpp", "--out", "env"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean \"smc-gp\""), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ehagp::test
