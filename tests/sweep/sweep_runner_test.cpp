// Running sweeps: results independent of --jobs, resume, shards merged equal
// to the unsharded sweep, interruption keeps every finished row, failed and
// diverged runs recorded with their reasons. Runs are 2 s long to stay fast.

#include "ehagp/sweep/sweep_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>

#include "ehagp/io/errors.hpp"
#include "ehagp/sweep/csv.hpp"
#include "ehagp/sweep/merge.hpp"
#include "sweep_test_support.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

const char* kSpec = R"([sweep]
name = "runner"
base = "cobem2019-tuned"
controllers = ["smc", "smc-gp"]
seed = 3
samples = 3

[set]
simulation.duration_s = 2.0

[grid]
sensor.noise_std_m = [0.0, 1e-5]
gp.window = [10, 20]

[random]
plant.load_mass_kg = { dist = "uniform", low = 0.8, high = 1.2, relative = true }
sensor.seed = { dist = "integer", low = 1, high = 100000 }
)";

SweepSpec spec(const std::vector<std::string>& sets = {}) { return parse_sweep_spec(kSpec, "runner.toml", ".", sets); }

SweepReport sweep_into(const fs::path& dir, unsigned jobs, Shard shard = {}, const std::atomic<bool>* stop = nullptr,
                       const ProgressCallback& cb = {}) {
  SweepOptions o;
  o.out_dir = dir.string();
  o.jobs = jobs;
  o.shard = shard;
  return run_sweep(spec(), o, stop, cb);
}

// The table without the wall-time column, the one field that varies between equal runs.
RunsTable without_wall_time(RunsTable t) {
  const std::size_t c = t.column("wall_time_s");
  t.header.erase(t.header.begin() + static_cast<std::ptrdiff_t>(c));
  for (auto& row : t.rows) row.erase(row.begin() + static_cast<std::ptrdiff_t>(c));
  return t;
}

RunsTable table_of(const fs::path& dir) { return without_wall_time(read_runs_csv((dir / "runs.csv").string()).table); }

void expect_same(const RunsTable& a, const RunsTable& b) {
  EXPECT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) EXPECT_EQ(a.rows[i], b.rows[i]) << "row " << i;
}

TEST(SweepRunner, WritesEveryRunSortedWithItsSummary) {
  const auto dir = test::scratch_dir();
  const SweepReport r = sweep_into(dir / "out", 2);
  EXPECT_EQ(r.planned, 24U);
  EXPECT_EQ(r.ran, 24U);
  EXPECT_EQ(r.resumed, 0U);
  EXPECT_FALSE(r.interrupted);
  const RunsTable t = read_runs_csv((dir / "out" / "runs.csv").string()).table;
  ASSERT_EQ(t.rows.size(), 24U);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.rows[i][0], std::to_string(i));
    EXPECT_EQ(t.rows[i][t.column("status")], "ok");
  }
  EXPECT_EQ(t.header[6], "grid:sensor.noise_std_m");
  EXPECT_EQ(t.header[9], "random:sensor.seed");
  const std::string summary = test::read_text(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"runs\": 24"), std::string::npos);
  EXPECT_NE(summary.find("\"by_grid_point\""), std::string::npos);
  EXPECT_EQ(r.summary.by_controller.size(), 2U);
  EXPECT_EQ(r.summary.by_grid_point.size(), 8U);
  EXPECT_FALSE(fs::exists(dir / "out" / "runs"));  // no logs unless asked
}

TEST(SweepRunner, ResultsDoNotDependOnJobs) {
  const auto dir = test::scratch_dir();
  sweep_into(dir / "j1", 1);
  sweep_into(dir / "j2", 2);
  sweep_into(dir / "j3", 3);
  expect_same(table_of(dir / "j1"), table_of(dir / "j2"));
  expect_same(table_of(dir / "j1"), table_of(dir / "j3"));
}

TEST(SweepRunner, ResumeSkipsFinishedRunsAndDropsATornLine) {
  const auto dir = test::scratch_dir();
  sweep_into(dir / "full", 2);
  const RunsTable full = read_runs_csv((dir / "full" / "runs.csv").string()).table;

  // A folder holding 5 finished runs (out of order) and a line cut short by a kill.
  fs::create_directories(dir / "part");
  RunsTable part{full.header, {full.rows[7], full.rows[0], full.rows[3], full.rows[12], full.rows[20]}};
  const std::string torn = csv_line(full.rows[1]).substr(0, 40);
  test::write_text(dir / "part" / "runs.csv", runs_csv_text(part) + torn);

  const SweepReport r = sweep_into(dir / "part", 2);
  EXPECT_EQ(r.resumed, 5U);
  EXPECT_EQ(r.ran, 19U);
  EXPECT_TRUE(r.dropped_torn_line);
  expect_same(table_of(dir / "part"), table_of(dir / "full"));
  // The resumed rows were kept, not rerun: their wall times are the old ones.
  const RunsTable after = read_runs_csv((dir / "part" / "runs.csv").string()).table;
  EXPECT_EQ(after.rows[7], full.rows[7]);
  EXPECT_EQ(after.rows[20], full.rows[20]);

  const SweepReport again = sweep_into(dir / "part", 2);
  EXPECT_EQ(again.resumed, 24U);
  EXPECT_EQ(again.ran, 0U);
}

TEST(SweepRunner, ResumeRefusesTheOutputOfAnotherSweep) {
  const auto dir = test::scratch_dir();
  sweep_into(dir / "out", 2);
  SweepOptions o;
  o.out_dir = (dir / "out").string();
  try {
    run_sweep(spec({"controller.lambda=30"}), o, nullptr);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not in this sweep"), std::string::npos) << e.what();
  }
}

TEST(SweepRunner, ShardsMergedEqualTheUnshardedSweep) {
  const auto dir = test::scratch_dir();
  const SweepReport whole = sweep_into(dir / "whole", 2);
  std::vector<std::string> inputs;
  std::size_t planned = 0;
  for (std::size_t k = 1; k <= 3; ++k) {
    const auto d = dir / ("shard" + std::to_string(k));
    planned += sweep_into(d, 1, Shard{k, 3}).planned;
    inputs.push_back((d / "runs.csv").string());
  }
  EXPECT_EQ(planned, 24U);
  const MergedRuns merged = merge_runs(inputs);
  EXPECT_EQ(merged.duplicates, 0U);
  expect_same(without_wall_time(merged.table), table_of(dir / "whole"));
  EXPECT_EQ(summary_markdown(summarize(merged.table)), summary_markdown(whole.summary));

  // The same shard twice is counted once.
  inputs.push_back(inputs.front());
  EXPECT_EQ(merge_runs(inputs).duplicates, 8U);
}

TEST(SweepRunner, MergeRefusesTablesOfDifferentSweeps) {
  const auto dir = test::scratch_dir();
  sweep_into(dir / "a", 2, Shard{1, 4});
  fs::create_directories(dir / "b");
  test::write_text(dir / "b" / "runs.csv", "index,id,controller\n");
  EXPECT_THROW(merge_runs({(dir / "a" / "runs.csv").string(), (dir / "b" / "runs.csv").string()}), InputError);
}

TEST(SweepRunner, MergeRefusesAMissingShardAndShardsOfDifferentPlans) {
  const auto dir = test::scratch_dir();
  for (std::size_t k = 1; k <= 3; ++k) sweep_into(dir / ("s" + std::to_string(k)), 1, Shard{k, 3});
  const auto csv = [&](const std::string& name) { return (dir / name / "runs.csv").string(); };
  try {
    merge_runs({csv("s1"), csv("s3")});
    FAIL() << "no InputError for a missing shard";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard(s) 2/3 missing"), std::string::npos) << e.what();
  }
  // Shard 2 of a sweep with another seed: the same indices under other ids, and
  // its plan.txt names another plan.
  fs::create_directories(dir / "other");
  std::string text = test::read_text(dir / "s2" / "runs.csv");
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 1)) {
    const std::size_t id = text.find(',', at + 1);
    if (id != std::string::npos && id + 1 < text.size()) text[id + 1] = text[id + 1] == 'f' ? '0' : 'f';
  }
  test::write_text(dir / "other" / "runs.csv", text);
  std::string plan = test::read_text(dir / "s2" / "plan.txt");
  const std::size_t fingerprint = plan.find("fingerprint = ");
  ASSERT_NE(fingerprint, std::string::npos) << plan;
  char& digit = plan[fingerprint + std::string("fingerprint = ").size()];
  digit = digit == 'f' ? '0' : 'f';
  test::write_text(dir / "other" / "plan.txt", plan);
  try {
    merge_runs({csv("s1"), csv("other"), csv("s3")});
    FAIL() << "no InputError for shards of two plans";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("only the shards of one sweep"), std::string::npos) << e.what();
  }
}

TEST(SweepRunner, InterruptionKeepsEveryFinishedRowAndResumes) {
  const auto dir = test::scratch_dir();
  std::atomic<bool> stop{false};
  const SweepReport r = sweep_into(dir / "cut", 2, {}, &stop, [&](const SweepProgress& p) {
    if (p.done == 5) stop = true;
  });
  EXPECT_TRUE(r.interrupted);
  EXPECT_GE(r.ran, 5U);
  EXPECT_LT(r.ran, 24U);
  const RunsTable cut = table_of(dir / "cut");
  EXPECT_EQ(cut.rows.size(), r.ran);
  EXPECT_TRUE(fs::exists(dir / "cut" / "summary.json"));

  sweep_into(dir / "full", 2);
  const RunsTable full = table_of(dir / "full");
  for (const auto& row : cut.rows) {
    EXPECT_EQ(row, full.rows[std::stoul(row[0])]);  // a kept row is a whole, correct run
  }
  const SweepReport rest = sweep_into(dir / "cut", 2);
  EXPECT_EQ(rest.resumed, r.ran);
  EXPECT_FALSE(rest.interrupted);
  expect_same(table_of(dir / "cut"), full);
}

// With --keep-logs, the runs the stop cut short leave nothing behind: every
// runs/<id>/ folder is a finished run (a row of runs.csv) with both files.
TEST(SweepRunner, InterruptedRunsLeaveNoPartialLogs) {
  const auto dir = test::scratch_dir();
  std::atomic<bool> stop{false};
  SweepOptions o;
  o.out_dir = (dir / "cut").string();
  o.jobs = 2;
  o.keep_logs = true;
  const SweepReport r = run_sweep(spec(), o, &stop, [&](const SweepProgress& p) {
    if (p.done == 3) stop = true;
  });
  EXPECT_TRUE(r.interrupted);
  std::set<std::string> ids;
  for (const auto& row : table_of(dir / "cut").rows) ids.insert(row[1]);
  std::size_t folders = 0;
  for (const auto& entry : fs::directory_iterator(dir / "cut" / "runs")) {
    ++folders;
    const std::string id = entry.path().filename().string();
    EXPECT_EQ(ids.count(id), 1U) << "runs/" << id << " is not a finished run";
    EXPECT_TRUE(fs::exists(entry.path() / "log.csv")) << id;
    EXPECT_TRUE(fs::exists(entry.path() / "metrics.json")) << id;
    for (const auto& file : fs::directory_iterator(entry.path())) {
      EXPECT_NE(file.path().extension(), ".partial") << file.path();
    }
  }
  EXPECT_EQ(folders, ids.size());
}

TEST(SweepRunner, FailedAndDivergedRunsAreRowsWithTheirReason) {
  const auto dir = test::scratch_dir();
  const SweepSpec s = parse_sweep_spec(R"([sweep]
base = "cobem2019-tuned"
controllers = ["smc"]
samples = 6
seed = 1
[set]
simulation.duration_s = 2.0
[grid]
divergence.max_abs_u_V = [1e-3, 1e3]
[random]
plant.load_mass_kg = { dist = "normal", mean = 0.0, std = 1.0 }
)", "bad.toml", ".");
  SweepOptions o;
  o.out_dir = (dir / "out").string();
  o.jobs = 2;
  o.keep_logs = true;
  const SweepReport r = run_sweep(s, o, nullptr);
  EXPECT_EQ(r.ran, 12U);
  const RunsTable& t = r.table;
  const std::size_t status = t.column("status");
  const std::size_t reason = t.column("reason");
  std::size_t failed = 0, diverged = 0;
  for (const auto& row : t.rows) {
    const std::string& m = row[t.column("random:plant.load_mass_kg")];
    if (std::stod(m) <= 0.0) {
      ++failed;
      EXPECT_EQ(row[status], "failed");
      EXPECT_NE(row[reason].find("load_mass_kg"), std::string::npos) << row[reason];
      EXPECT_TRUE(row[t.column("rms_error_m")].empty());
    } else if (row[t.column("grid:divergence.max_abs_u_V")] == "0.001") {
      ++diverged;
      EXPECT_EQ(row[status], "diverged");
      EXPECT_NE(row[reason].find("max_abs_u_V"), std::string::npos) << row[reason];
      EXPECT_FALSE(row[t.column("diverged_time_s")].empty());
      EXPECT_TRUE(fs::exists(dir / "out" / "runs" / row[1] / "log.csv"));
      EXPECT_TRUE(fs::exists(dir / "out" / "runs" / row[1] / "metrics.json"));
    } else {
      EXPECT_NE(row[status], "failed");  // a light random mass may still diverge
    }
  }
  EXPECT_GT(failed, 0U);
  EXPECT_GT(diverged, 0U);
  EXPECT_EQ(r.summary.failed, failed);
  EXPECT_GE(r.summary.diverged, diverged);
}

}  // namespace
}  // namespace ehagp
