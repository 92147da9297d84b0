// Issue 24 (reliability, round three), items 5, 6, 7, 8, 12, 13, 15, 16, 17:
// outputs over inputs by inode for every command, identify's bounded work and
// its quality gate, tune's exit codes, plot's bad inputs, a run refused before
// it replaces config.toml, trajectory files that are never echoed, FIFOs and
// tiny smoothing windows, tune's seed range, excite's memory and time. Each
// test runs the built CLI (no shell) in a fresh temporary folder.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_folder_test.hpp"

namespace ehagp::test {
namespace {

using Reliability24 = CliFolderTest;

bool mentions(const CliResult& r, const std::string& text) { return r.err.find(text) != std::string::npos; }

// A t,u,y log of n rows at rate_hz whose u peaks at u_peak (any unit) and whose y integrates u.
std::string log_text(std::size_t n, double rate_hz, double u_peak) {
  std::string s = "t,u,y\n";
  double y = 0.0;
  char line[128];
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    const double u = u_peak * std::sin(2.0 * 3.141592653589793 * 1.3 * t) * std::cos(0.7 * t);
    y += 1e-5 * u / rate_hz;
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g\n", t, u, y);
    s += line;
  }
  return s;
}

// Item 5: every derived output of identify, tune, sweep-merge, plot, run, simulate and
// fit-gp is checked against every input by inode (links too) before anything is written.
TEST_F(Reliability24, OutputsNeverReplaceInputs) {
  const std::string log = log_text(1200, 200.0, 3.0);
  write_text(work_ / "g.csv", log);
  ASSERT_EQ(link((work_ / "g.csv").c_str(), (work_ / "hard.csv").c_str()), 0);
  fs::create_directory(work_ / "sub");
  fs::create_symlink("../g.csv", work_ / "sub" / "g_fit.csv");
  const std::vector<std::vector<std::string>> identify_cases{
      {"identify", "g.csv", "--out", "p.toml", "--plot", "g.png"},  // the figure data g.csv is the log
      {"identify", "g.csv", "--out", "g.csv"},
      {"identify", "g.csv", "--out", "hard.csv"},                    // a hard link to the log
      {"identify", "g.csv", "--out", "sub/g.toml"},                  // sub/g_fit.csv links to the log
  };
  for (const auto& args : identify_cases) {
    const CliResult r = cli(args);
    EXPECT_EQ(r.code, 2) << args[3] << ": " << r.err;
    EXPECT_TRUE(mentions(r, "is the input file")) << r.err;
    EXPECT_EQ(slurp(work_ / "g.csv"), log);
  }
  // identify p_fit.csv --out p.toml: the default figure data of p.toml is the log.
  write_text(work_ / "p_fit.csv", log);
  CliResult r = cli({"identify", "p_fit.csv", "--out", "p.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(work_ / "p_fit.csv"), log);

  const std::string plant = "[plant]\nload_mass_kg = 60.0\n[identified]\na1 = 1e5\nb_left = 300.0\nb_right = 400.0\n";
  write_text(work_ / "p.toml", plant);
  r = cli({"tune", "--plant", "p.toml", "--rate", "100", "--out", "p.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "is the input file")) << r.err;
  EXPECT_EQ(slurp(work_ / "p.toml"), plant);
  fs::copy_file(work_ / "p.toml", work_ / "q_report.md");
  r = cli({"tune", "--plant", "q_report.md", "--rate", "100", "--out", "q.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(work_ / "q_report.md"), plant);

  // sweep-merge OUT IN...: OUT is a shard (by name or through a link to its folder).
  for (const char* shard : {"s1", "s2"}) {
    fs::create_directory(work_ / shard);
    write_text(work_ / shard / "runs.csv", std::string("shard ") + shard + "\n");
  }
  fs::create_directory_symlink("s1", work_ / "alias");
  for (const char* out : {"s1", "alias"}) {
    r = cli({"sweep-merge", out, "s1", "s2"});
    EXPECT_EQ(r.code, 2) << out << ": " << r.err;
    EXPECT_TRUE(mentions(r, "is the input folder")) << r.err;
    EXPECT_EQ(slurp(work_ / "s1" / "runs.csv"), "shard s1\n");
  }

  // run --config c.toml --out d where d/config.toml is a hard link to c.toml; plot --out over a log.
  r = cli({"run", "--set", "simulation.duration_s=0.05", "--out", "d"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string config = slurp(work_ / "d" / "config.toml");
  ASSERT_EQ(link((work_ / "d" / "config.toml").c_str(), (work_ / "c.toml").c_str()), 0);
  r = cli({"run", "--config", "c.toml", "--set", "simulation.duration_s=0.1", "--out", "d"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(work_ / "d" / "config.toml"), config);
  const std::string run_log = slurp(work_ / "d" / "log.csv");
  fs::create_symlink("d/log.csv", work_ / "fig.png");
  r = cli({"plot", "d", "--out", "fig.png"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(work_ / "d" / "log.csv"), run_log);
  // fit-gp --out over the config.toml beside the log.
  r = cli({"fit-gp", "d/log.csv", "--out", "c.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(slurp(work_ / "d" / "config.toml"), config);
}

// Item 6: u in mV or DAC counts is refused (exit 2 naming the unit error), never a bad_alloc.
TEST_F(Reliability24, IdentifyRefusesVoltsInTheWrongUnit) {
  for (const double peak : {3000.0, 3e4, 3e300}) {
    write_text(work_ / "g.csv", log_text(1200, 200.0, peak));
    const CliResult r = cli({"identify", "g.csv", "--out", "p.toml"});
    EXPECT_EQ(r.code, 2) << peak << ": " << r.err;
    EXPECT_TRUE(mentions(r, "at most 20 V")) << r.err;
    EXPECT_TRUE(mentions(r, "mV") && mentions(r, "DAC counts")) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "p.toml"));
  }
}

// Item 7: identify's quality gate in plant.toml; tune refuses a plant that fails it unless --force.
TEST_F(Reliability24, QualityGateBetweenIdentifyAndTune) {
  CliResult r = cli({"excite", "--out", "u.csv", "--duration", "12", "--rate", "1000", "--seed", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli({"simulate", "--input", "u.csv", "--out", "x.csv", "--hold-gain", "60", "--set",
           "simulation.sim_rate_hz=1000", "--set", "sensor.quantization_m=2e-6", "--set", "sensor.noise_std_m=1e-6"});
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli({"identify", "x.csv", "--out", "good.toml", "--plot", "good.png"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("quality gate: passed"), std::string::npos) << r.out;
  EXPECT_FALSE(mentions(r, "warning")) << r.err;
  const std::string good = slurp(work_ / "good.toml");
  for (const char* key : {"gate_vaf_percent", "gate_ci95_relative", "gate_edge_ci95_V", "gate_rate_per_omega_h",
                          "gate_excitation_share", "gate_u_velocity_correlation"}) {
    EXPECT_NE(good.find(std::string(key) + " = "), std::string::npos) << key << "\n" << good;
  }

  // A wrong supply pressure: the simulated model does not explain the log.
  r = cli({"identify", "x.csv", "--out", "bad.toml", "--plot", "bad.png", "--known", "P_s=1"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("quality gate: FAILED"), std::string::npos) << r.out;
  EXPECT_TRUE(mentions(r, "warning: quality gate: gate_vaf_percent = ")) << r.err;
  EXPECT_TRUE(mentions(r, "tune` refuses it unless --force")) << r.err;

  r = cli({"tune", "--plant", "bad.toml", "--rate", "100", "--out", "t.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "fails identify's quality gate")) << r.err;
  EXPECT_TRUE(mentions(r, "gate_vaf_percent = ")) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "t.toml"));
  // --force passes the gate (with a warning); the zero duration then stops it before any run.
  r = cli({"tune", "--plant", "bad.toml", "--rate", "100", "--force", "--set", "simulation.duration_s=0", "--out",
           "t.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "--force: tuning bad.toml, which fails the quality gate")) << r.err;
  EXPECT_TRUE(mentions(r, "simulation.duration_s = 0 is not allowed for tune")) << r.err;
  r = cli({"tune", "--plant", "good.toml", "--rate", "100", "--set", "simulation.duration_s=0", "--out", "t.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(mentions(r, "quality gate")) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "t.toml"));
}

const std::string kPlant = "[plant]\nload_mass_kg = 60.0\n[identified]\na1 = 1.5e5\nb_left = 340.0\nb_right = 420.0\n";

// Item 8: tune writes no scenario and exits non-zero when no run can complete.
TEST_F(Reliability24, TuneWritesNothingWhenNoRunCompletes) {
  write_text(work_ / "p.toml", kPlant + "");
  write_text(work_ / "lag.toml", "[plant]\nvalve_bandwidth_hz = 40.0\n[identified]\na1 = 1.5e5\nb_left = 340.0\n"
                                 "b_right = 420.0\n");
  CliResult r = cli({"tune", "--plant", "lag.toml", "--rate", "100", "--out", "t.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "plant.valve_bandwidth_hz = 40 needs simulation.sim_rate_hz >=")) << r.err;
  r = cli({"tune", "--plant", "p.toml", "--rate", "100", "--set", "simulation.duration_s=0", "--out", "t.toml"});
  EXPECT_EQ(r.code, 2) << r.err;
  // Every run diverges (|u| above a 1 mV bound at once): exit 3, no scenario.
  r = cli({"tune", "--plant", "p.toml", "--rate", "100", "--set", "simulation.duration_s=0.5", "--set",
           "divergence.max_abs_u_V=0.001", "--draws", "1", "--candidates", "2", "--jobs", "1", "--out", "t.toml"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(mentions(r, "no candidate completed a run")) << r.err;
  EXPECT_TRUE(mentions(r, "1 run(s), 1 diverged")) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "t.toml"));
}

// Item 8: runs that fail to run (a mismatch draw crosses the dead-zone edges: an invalid plant) are
// reported as failed, not as diverged.
TEST_F(Reliability24, TuneReportsFailedRunsApartFromDivergences) {
  write_text(work_ / "dz.toml", "[plant]\ndeadzone_left_V = 0.5\ndeadzone_right_V = 0.55\n[identified]\na1 = 1.5e5\n"
                                "b_left = 340.0\nb_right = 420.0\n");
  const CliResult r = cli({"tune", "--plant", "dz.toml", "--rate", "100", "--set", "simulation.duration_s=1", "--draws",
                           "6", "--candidates", "1", "--jobs", "1", "--out", "t.toml"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| 0 of 6, 2 failed to run |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("| 2 of 6 |"), std::string::npos) << r.out;
  EXPECT_NE(slurp(work_ / "t_report.md").find("0 diverged, 2 failed to run"), std::string::npos);
}

// Item 12: plot exits 2 with a message on bad run folders; a folder named -h is a folder.
TEST_F(Reliability24, PlotRefusesBadRunsWithExitTwo) {
  if (!python_with_matplotlib()) GTEST_SKIP() << "no /usr/bin/python3 with matplotlib";
  CliResult r = cli({"run", "--set", "simulation.duration_s=0.2", "--out", "r"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string header = slurp(work_ / "r" / "log.csv").substr(0, slurp(work_ / "r" / "log.csv").find('\n') + 1);
  const auto folder = [&](const std::string& name, const std::string& log, const std::string& metrics) {
    fs::create_directory(work_ / name);
    write_text(work_ / name / "log.csv", log);
    write_text(work_ / name / "metrics.json", metrics);
  };
  const std::string good_metrics = slurp(work_ / "r" / "metrics.json");
  folder("empty", header, good_metrics);
  folder("badjson", slurp(work_ / "r" / "log.csv"), "{\"controller\": ");
  folder("badutf", header + "0,\xff\xfe,1\n", good_metrics);
  folder("-h", slurp(work_ / "r" / "log.csv"), "{\"controller\": ");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"plot", "empty", "--out", "a.png"}, "no data rows"},
      {{"plot", "badjson", "--out", "a.png"}, "not JSON"},
      {{"plot", "badutf", "--out", "a.png"}, "not UTF-8"},
      {{"plot", "--out", "a.png", "--", "-h"}, "not JSON"},
      {{"plot", "r", "r", "r", "r", "r", "r", "r", "r", "r", "r", "r", "r", "r", "r", "r", "--stacked", "--out",
        "a.png"},
       "at most 48 are allowed"},
  };
  for (const auto& [args, message] : cases) {
    r = cli(args);
    EXPECT_EQ(r.code, 2) << args[1] << ": " << r.err;
    EXPECT_TRUE(mentions(r, message)) << r.err;
    EXPECT_FALSE(mentions(r, "Traceback")) << r.err;
    EXPECT_FALSE(mentions(r, "wrote a.png")) << r.err;
    EXPECT_FALSE(fs::exists(work_ / "a.png"));
  }
}

// Item 13: a run refused for a setting only the simulation rejected replaces nothing; config refuses it too.
TEST_F(Reliability24, LateRefusalsComeBeforeAnyWrite) {
  CliResult r = cli({"run", "--set", "simulation.duration_s=0.05", "--out", "d"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string config = slurp(work_ / "d" / "config.toml");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"trajectory.kind=external", "trajectory.kind = \"external\" is not allowed in a simulation"},
      {"plant.valve_bandwidth_hz=200", "plant.valve_bandwidth_hz = 200 needs simulation.sim_rate_hz >="},
  };
  for (const auto& [set, message] : cases) {
    r = cli({"run", "--set", set, "--out", "d"});
    EXPECT_EQ(r.code, 2) << set << ": " << r.err;
    EXPECT_TRUE(mentions(r, message)) << r.err;
    EXPECT_EQ(slurp(work_ / "d" / "config.toml"), config);
    r = cli({"compare", "--set", set, "--no-figures", "--out", "c"});
    EXPECT_EQ(r.code, 2) << set << ": " << r.err;
    EXPECT_FALSE(fs::exists(work_ / "c"));
    r = cli({"config", "--set", set});
    EXPECT_EQ(r.code, 2) << set << ": " << r.err << r.out;
    EXPECT_TRUE(mentions(r, message)) << r.err;
  }
}

// Item 15: a trajectory.file error names the line and what was expected, never the file's text;
// a FIFO is refused before it is opened; a tiny smoothing_s is a bad input, not a bad_alloc.
TEST_F(Reliability24, TrajectoryFileIsNeverEchoedNorBlocks) {
  const auto scenario = [&](const std::string& file, const std::string& extra) {
    write_text(work_ / "s.toml", "[scenario]\nbase = \"cobem2019-tuned\"\n[trajectory]\nkind = \"csv\"\nfile = \"" +
                                     file + "\"\n" + extra);
  };
  const std::string secret = "SECRET-TOKEN-4711";
  const std::vector<std::pair<std::string, std::string>> files{
      {"root:x:0:0:" + secret + ":/root:/bin/bash\n", ":1: the header (1 cell(s)) is not the expected one"},
      {"t,xd\n0,0\n0.01," + secret + "\n", ":3: cell 2 (xd) is not a finite number"},
      {"t,xd\n0,0\n" + secret + ",0\n", ":3: cell 1 (t) is not a finite number"},
  };
  for (const auto& [text, message] : files) {
    write_text(work_ / "ref.csv", text);
    scenario("ref.csv", "");
    const CliResult r = cli({"run", "--config", "s.toml", "--out", "d"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(mentions(r, message)) << r.err;
    EXPECT_FALSE(mentions(r, secret)) << r.err;
    EXPECT_FALSE(mentions(r, "root:x")) << r.err;
  }
  ASSERT_EQ(mkfifo((work_ / "fifo.csv").c_str(), 0644), 0);
  scenario("fifo.csv", "");
  const auto start = std::chrono::steady_clock::now();
  const CliRun run{{"run", "--config", "s.toml", "--out", "d"}, work_, {}, RLIM_INFINITY, 0};
  const int code = wait_cli(start_cli(run), std::chrono::seconds(20));
  EXPECT_EQ(code, 2) << collect(run, code).err;
  EXPECT_TRUE(mentions(collect(run, code), "is not a regular file")) << collect(run, code).err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));

  std::string ref = "t,xd\n";
  for (int i = 0; i <= 3000; ++i) ref += std::to_string(i / 100.0) + ",0\n";
  write_text(work_ / "ref.csv", ref);
  scenario("ref.csv", "smoothing_s = 1e-9\n");
  const CliResult r = cli({"run", "--config", "s.toml", "--out", "d"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "trajectory.smoothing_s = 1e-09 s over the file's 30 s needs")) << r.err;
  EXPECT_TRUE(mentions(r, "it must be >= 6e-05 s")) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "d"));
}

// Item 16: tune --seed outside [0, 2^63 - 1] is refused naming the range.
TEST_F(Reliability24, TuneSeedOutOfRange) {
  write_text(work_ / "p.toml", kPlant);
  for (const char* seed : {"9223372036854775808", "18446744073709551615", "-1", "1e3", "x"}) {
    const CliResult r = cli({"tune", "--plant", "p.toml", "--rate", "100", "--seed", seed, "--out", "t.toml"});
    EXPECT_EQ(r.code, 2) << seed << ": " << r.err;
    EXPECT_TRUE(mentions(r, "it must be an integer in [0, 9223372036854775807]")) << seed << ": " << r.err;
    EXPECT_FALSE(fs::exists(work_ / "t.toml"));
  }
}

// Item 17: excite refuses, before any work, what would hold more than 1 GB or evaluate more than 1e9 sines.
TEST_F(Reliability24, ExciteWorkIsBounded) {
  const auto start = std::chrono::steady_clock::now();
  CliResult r = cli({"excite", "--out", "u.csv", "--duration", "1e5", "--rate", "1000"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "would hold about 1.6 GB in memory")) << r.err;
  r = cli({"excite", "--out", "u.csv", "--duration", "1000", "--rate", "1000", "--lines", "10000"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(mentions(r, "would evaluate 1e+10 sines")) << r.err;
  EXPECT_TRUE(mentions(r, "--force")) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_FALSE(fs::exists(work_ / "u.csv"));
  r = cli({"excite", "--out", "u.csv", "--duration", "2", "--rate", "1000"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(work_ / "u.csv"));
}

}  // namespace
}  // namespace ehagp::test
