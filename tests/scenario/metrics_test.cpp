// compute_metrics on a hand-built record (every expected value worked out by
// hand below), metrics_json never writes NaN/inf, and log.csv's layout.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include "ehagp/scenario/metrics.hpp"
#include "ehagp/io/run_output.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

constexpr double kEta = 0.5;  // the law's eta: the bound its kappa carries is kappa - eta

TickRecord tick(double t, double x, double xd, double u, double d_hat, double d_true, double sigma_d, double kappa) {
  TickRecord r;
  r.t = t;
  r.x = State(x, 0.0, 0.0);
  r.control.ref.position = xd;
  r.control.u = u;
  r.control.smc.d_hat = d_hat;
  r.control.smc.sigma_d = sigma_d;
  r.control.smc.kappa = kappa;
  r.control.smc.bound = kappa - kEta;
  r.d_true = d_true;
  return r;
}

// Five ticks 2 s apart:
//   t      0     2     4     6     8
//   x      0.1   0.3   0.2   0.5   0.4
//   xd     0.0   0.1   0.4   0.5   0.1
//   e      0.1   0.2  -0.2   0.0   0.3
//   u      1    -1     2     2     0
//   d_hat  0.5   1     0     3    -1
//   d      0     1.5   0.1   1    -1
//   dd     0.5  -0.5  -0.1   2     0      (d_hat - d)
//   sigma  0.3   0.25  0     1     0      2 sigma = 0.6, 0.5, 0, 2, 0
//   kappa  1     5     2     3     4
//   label  0     2     3.5   2.8   0
RunRecord hand_record() {
  RunRecord rec;
  rec.ticks = {tick(0, 0.1, 0.0, 1, 0.5, 0.0, 0.3, 1), tick(2, 0.3, 0.1, -1, 1.0, 1.5, 0.25, 5),
               tick(4, 0.2, 0.4, 2, 0.0, 0.1, 0.0, 2), tick(6, 0.5, 0.5, 2, 3.0, 1.0, 1.0, 3),
               tick(8, 0.4, 0.1, 0, -1.0, -1.0, 0.0, 4)};
  const double labels[] = {0.0, 2.0, 3.5, 2.8, 0.0};
  for (std::size_t i = 0; i < rec.ticks.size(); ++i) rec.ticks[i].control.smc.label = labels[i];
  rec.status.sqrt_clamps = 7;
  rec.status.gp_repairs = 2;
  rec.status.saturations = 3;
  rec.status.diverged = true;
  rec.status.diverged_time_s = 8.0;
  rec.status.diverged_reason = "|x| = 3 m > divergence.max_abs_position_m = 2";
  rec.status.wall_time_s = 1.25;
  return rec;
}

TEST(ComputeMetrics, HandBuiltRecord) {
  const Metrics m = compute_metrics(hand_record(), "hand", "smc-gp");
  constexpr double kTol = 1e-14;
  EXPECT_EQ(m.scenario, "hand");
  EXPECT_EQ(m.controller, "smc-gp");
  EXPECT_EQ(m.ticks, 5U);
  // RMS e = sqrt((0.01 + 0.04 + 0.04 + 0 + 0.09) / 5) = sqrt(0.036)
  EXPECT_NEAR(m.rms_error_m, std::sqrt(0.036), kTol);
  EXPECT_NEAR(m.max_abs_error_m, 0.3, kTol);
  // After 5 s: t = 6, 8 -> e = 0, 0.3 -> sqrt(0.09 / 2)
  EXPECT_NEAR(m.rms_error_after_5s_m, std::sqrt(0.045), kTol);
  // ITAE = integral of t |e| dt sampled at the ticks, right-endpoint rule
  // (the value at the end of each interval times its length):
  //   2*0.2*2 + 4*0.2*2 + 6*0*2 + 8*0.3*2 = 0.8 + 1.6 + 0 + 4.8 = 7.2
  EXPECT_NEAR(m.itae, 7.2, 1e-13);
  // RMS u = sqrt((1 + 1 + 4 + 4 + 0) / 5) = sqrt(2); TV = 2 + 3 + 0 + 2 = 7
  EXPECT_NEAR(m.rms_u_V, std::sqrt(2.0), kTol);
  EXPECT_EQ(m.max_abs_u_V, 2.0);
  EXPECT_EQ(m.total_variation_u_V, 7.0);
  // RMS (d_hat - d) = sqrt((0.25 + 0.25 + 0.01 + 4 + 0) / 5)
  EXPECT_NEAR(m.rms_disturbance_error, std::sqrt(4.51 / 5.0), kTol);
  // |dd| <= 2 sigma: 0.5<=0.6 yes, 0.5<=0.5 yes (inclusive), 0.1<=0 no, 2<=2 yes, 0<=0 yes -> 4/5
  EXPECT_EQ(m.two_sigma_coverage, 0.8);
  EXPECT_EQ(m.max_kappa, 5.0);
  // The second half is t >= 4 (half the last tick's time): mean kappa (2 + 3 + 4) / 3 = 3. Its residuals
  // label_k - d_hat_(k-1) against the bound (kappa - eta)_(k-1), eta = 0.5: t = 4: 3.5 - 1 = 2.5 <= 4.5 yes;
  // t = 6: 2.8 - 0 = 2.8 <= 1.5 no; t = 8: |0 - 3| = 3 <= 2.5 no (it would be <= kappa = 3) -> 1 / 3.
  EXPECT_EQ(m.steady_mean_kappa, 3.0);
  EXPECT_EQ(m.kappa_coverage, 1.0 / 3.0);
  EXPECT_EQ(m.sqrt_clamps, 7U);
  EXPECT_EQ(m.gp_repairs, 2U);
  EXPECT_EQ(m.saturations, 3U);
  EXPECT_TRUE(m.diverged);
  EXPECT_EQ(m.diverged_time_s, 8.0);
  EXPECT_EQ(m.diverged_reason, "|x| = 3 m > divergence.max_abs_position_m = 2");
  EXPECT_FALSE(m.interrupted);
  EXPECT_EQ(m.wall_time_s, 1.25);
}

TEST(ComputeMetrics, EmptyRecordIsAllZero) {
  const Metrics m = compute_metrics(RunRecord{}, "s", "smc");
  EXPECT_EQ(m.ticks, 0U);
  EXPECT_EQ(m.rms_error_m, 0.0);
  EXPECT_EQ(m.itae, 0.0);
  EXPECT_EQ(m.two_sigma_coverage, 0.0);
  EXPECT_FALSE(m.diverged);
}

// The JSON text with every string literal removed (a reason may say "nan").
std::string outside_strings(const std::string& json) {
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
      out += "\"\"";
    } else {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return out;
}

TEST(MetricsJson, HasEveryKeyOfIssue5) {
  const std::string json = metrics_json(compute_metrics(hand_record(), "hand", "smc-gp"));
  for (const char* key : {"scenario", "controller", "rms_error_m", "max_abs_error_m", "rms_error_after_5s_m", "itae",
                          "rms_u_V", "max_abs_u_V", "total_variation_u_V", "rms_disturbance_error",
                          "two_sigma_coverage", "sqrt_clamps", "diverged", "ticks", "wall_time_s",
                          "diverged_time_s", "diverged_reason"}) {
    EXPECT_NE(json.find("\"" + std::string(key) + "\": "), std::string::npos) << key << " missing in\n" << json;
  }
  EXPECT_NE(json.find("\"diverged\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"ticks\": 5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"scenario\": \"hand\""), std::string::npos) << json;
}

TEST(MetricsJson, NonFiniteNumbersAreNull) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Metrics m;
  m.scenario = "nan \"inf\"\n";
  m.controller = "smc";
  m.rms_error_m = nan;
  m.max_abs_error_m = inf;
  m.rms_error_after_5s_m = -inf;
  m.itae = nan;
  m.rms_u_V = inf;
  m.max_abs_u_V = inf;
  m.total_variation_u_V = nan;
  m.rms_disturbance_error = nan;
  m.two_sigma_coverage = nan;
  m.max_kappa = inf;
  m.diverged = true;
  m.diverged_time_s = nan;
  m.diverged_reason = "non-finite control u = nan";
  m.wall_time_s = -inf;
  const std::string json = metrics_json(m);
  const std::string bare = outside_strings(json);
  EXPECT_EQ(bare.find("nan"), std::string::npos) << json;
  EXPECT_EQ(bare.find("inf"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rms_error_m\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"wall_time_s\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"diverged_time_s\": null"), std::string::npos) << json;
  // Strings are escaped (nlohmann-json writes a newline as \n): no raw newline inside the scenario name.
  EXPECT_NE(json.find("\"scenario\": \"nan \\\"inf\\\"\\n\""), std::string::npos) << json;
}

TEST(MetricsJson, FromARecordWithNonFiniteSignals) {
  RunRecord rec = hand_record();
  rec.ticks[2].control.u = std::numeric_limits<double>::quiet_NaN();
  rec.ticks[3].x[0] = std::numeric_limits<double>::infinity();
  rec.ticks[4].d_true = -std::numeric_limits<double>::infinity();
  const std::string json = metrics_json(compute_metrics(rec, "s", "smc"));
  const std::string bare = outside_strings(json);
  EXPECT_EQ(bare.find("nan"), std::string::npos) << json;
  EXPECT_EQ(bare.find("inf"), std::string::npos) << json;
}

TEST(LogCsv, HeaderRowsAndEmptyFirstLabel) {
  std::string tmpl = (fs::temp_directory_path() / "ehagp_log_XXXXXX").string();
  const fs::path dir = mkdtemp(tmpl.data());
  const std::string path = (dir / "log.csv").string();
  RunRecord rec = hand_record();
  rec.ticks[0].control.smc.label = std::numeric_limits<double>::quiet_NaN();
  rec.ticks[1].control.smc.label = 0.5;
  rec.ticks[1].flags = 3;
  write_log_csv(path, rec);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, log_csv_header());
  EXPECT_EQ(line.rfind("t,x,xdot,xddot,", 0), 0U);
  const auto columns = std::count(line.begin(), line.end(), ',') + 1;
  int rows = 0;
  std::vector<std::string> lines;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ',') + 1, columns) << line;
    lines.push_back(line);
  }
  EXPECT_EQ(rows, 5);
  ASSERT_EQ(lines.size(), 5U);
  EXPECT_EQ(lines[0].rfind("0,0.1,0,0,", 0), 0U) << lines[0];
  EXPECT_EQ(lines[1].substr(lines[1].size() - 2), ",3") << lines[1];
  EXPECT_EQ(outside_strings(lines[0]).find("nan"), std::string::npos) << lines[0];
  EXPECT_FALSE(fs::exists(path + ".partial"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ehagp
