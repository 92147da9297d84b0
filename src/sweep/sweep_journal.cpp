#include "ehagp/sweep/sweep_journal.hpp"

#include <filesystem>
#include <set>
#include <stdexcept>

#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/sweep/csv.hpp"
#include "ehagp/sweep/plan_record.hpp"
#include "ehagp/sweep/resume.hpp"

namespace ehagp {

namespace fs = std::filesystem;
namespace {

// out_dir, created: the lock file goes inside it.
const std::string& created(const std::string& out_dir) {
  fs::create_directories(out_dir);
  return out_dir;
}

}  // namespace

namespace {

// The run's axis settings as --set arguments, section.key=value (its provenance).
std::vector<std::string> settings_of(const PlannedRun& run) {
  std::vector<std::string> out;
  for (const AxisSetting& s : run.settings) out.push_back(s.key + "=" + s.value.toml);
  return out;
}

}  // namespace

std::vector<std::string> run_planned(const SweepSpec& spec, const PlannedRun& run, const std::string& keep_logs_dir,
                                     const std::atomic<bool>* stop) {
  const std::size_t metric_count = metric_columns().size();
  Metrics metrics;
  try {
    const Scenario scenario = scenario_for(spec, run);
    if (keep_logs_dir.empty()) {
      metrics = stream_scenario(scenario, nullptr, stop);
    } else {
      const fs::path dir = fs::path(keep_logs_dir) / "runs" / run.id;
      scenario.validate();
      fs::create_directories(dir);
      {
        LogCsvWriter log((dir / "log.csv").string());  // removed again if the run is cut short
        metrics = stream_scenario(scenario, &log, stop);
        if (!metrics.interrupted) {
          log.commit();
          write_run_inputs(dir.string(), scenario);  // after the run: a cut-short run leaves an empty folder
          write_metrics_json((dir / "metrics.json").string(), metrics, run_provenance(settings_of(run)));
        }
      }
      std::error_code ignored;
      if (metrics.interrupted) fs::remove(dir, ignored);  // the folder was created for this run only
    }
  } catch (const std::exception& e) {
    return failed_row(run, e.what(), metric_count);
  }
  if (metrics.interrupted) return {};
  return run_row(run, metrics);
}

SweepJournal::SweepJournal(const SweepSpec& spec, const Shard& shard, std::vector<PlannedRun> plan,
                           const std::string& out_dir)
    : lock_(created(out_dir)),
      plan_(std::move(plan)),
      csv_path_((fs::path(out_dir) / "runs.csv").string()),
      summary_path_((fs::path(out_dir) / "summary.json").string()) {
  table_.header = runs_header(spec);
  if (fs::exists(csv_path_)) {
    ResumedRuns resumed = resume_runs(csv_path_, table_.header, plan_);
    table_.rows = std::move(resumed.rows);
    dropped_torn_line_ = resumed.dropped_torn_line;
    // runs.csv is only appended to: the one repair is cutting a torn last line.
    if (resumed.dropped_torn_line) fs::resize_file(csv_path_, resumed.complete_bytes);
  } else {
    write_file_atomically(csv_path_, csv_line(table_.header));
  }
  resumed_ = table_.rows.size();
  table_.sort_by_index();
  write_file_atomically((fs::path(out_dir) / kPlanRecordFile).string(), plan_record_text(plan_record(spec, shard)));

  std::set<std::string> done;
  const std::size_t id_col = table_.column("id");
  for (const auto& row : table_.rows) done.insert(row[id_col]);
  for (const PlannedRun& r : plan_) {
    if (done.count(r.id) == 0) pending_.push_back(&r);
  }
  append_.open(csv_path_, std::ios::binary | std::ios::app);
  if (!append_) throw std::runtime_error(csv_path_ + ": cannot open the file to append runs");
}

void SweepJournal::record(const std::vector<std::string>& row) {
  append_ << csv_line(row);
  append_.flush();
  if (!append_) throw std::runtime_error(csv_path_ + ": writing a run failed (disk full?)");
  table_.rows.push_back(row);
  ++recorded_;
}

const RunsTable& SweepJournal::finish() {
  append_.close();
  table_.sort_by_index();
  summary_ = summarize(table_);
  write_file_atomically(summary_path_, summary_json(summary_));
  return table_;
}

}  // namespace ehagp
