#include "ehagp/sweep/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include "ehagp/io/atomic_file.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/sweep/csv.hpp"
#include "ehagp/sweep/resume.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

// The run's axis settings as --set arguments, section.key=value.
std::vector<std::string> settings_of(const PlannedRun& run) {
  std::vector<std::string> out;
  for (const AxisSetting& s : run.settings) out.push_back(s.key + "=" + s.value.toml);
  return out;
}

// The row of one run, or nothing when the stop flag cut it short.
std::vector<std::string> execute(const SweepSpec& spec, const PlannedRun& run, const SweepOptions& options,
                                 const std::atomic<bool>* stop) {
  const std::size_t metric_count = metric_columns().size();
  const fs::path dir = fs::path(options.out_dir) / "runs" / run.id;
  Metrics metrics;
  try {
    const Scenario scenario = scenario_for(spec, run);
    if (!options.keep_logs) {
      metrics = stream_scenario(scenario, nullptr, stop);
    } else {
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

unsigned job_count(unsigned requested, std::size_t runs) {
  const unsigned hw = std::max(1U, std::thread::hardware_concurrency());
  const unsigned jobs = requested > 0 ? requested : hw;
  return static_cast<unsigned>(std::clamp<std::size_t>(runs, 1, jobs));
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& options, const std::atomic<bool>* stop,
                      const ProgressCallback& on_progress) {
  const std::vector<PlannedRun> plan = plan_runs(spec, options.shard);
  fs::create_directories(options.out_dir);
  const std::string csv_path = (fs::path(options.out_dir) / "runs.csv").string();

  SweepReport report;
  report.planned = plan.size();
  report.table.header = runs_header(spec);
  if (fs::exists(csv_path)) {
    ResumedRuns resumed = resume_runs(csv_path, report.table.header, plan);
    report.table.rows = std::move(resumed.rows);
    report.dropped_torn_line = resumed.dropped_torn_line;
  }
  report.resumed = report.table.rows.size();
  report.table.sort_by_index();
  write_file_atomically(csv_path, runs_csv_text(report.table));

  std::set<std::string> done;
  const std::size_t id_col = report.table.column("id");
  for (const auto& row : report.table.rows) done.insert(row[id_col]);
  std::vector<const PlannedRun*> todo;
  for (const PlannedRun& r : plan) {
    if (done.count(r.id) == 0) todo.push_back(&r);
  }
  report.jobs = job_count(options.jobs, todo.size());

  std::ofstream append(csv_path, std::ios::binary | std::ios::app);
  if (!append) throw std::runtime_error(csv_path + ": cannot open the file to append runs");
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> aborted{false};
  std::exception_ptr error;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const auto stopping = [&] { return aborted.load() || (stop != nullptr && stop->load()); };

  const auto worker = [&] {
    while (!stopping()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      try {
        const std::vector<std::string> row = execute(spec, *todo[k], options, stop);
        if (row.empty()) continue;
        const std::lock_guard lock(mutex);
        append << csv_line(row);
        append.flush();
        if (!append) throw std::runtime_error(csv_path + ": writing a run failed (disk full?)");
        report.table.rows.push_back(row);
        ++report.ran;
        if (on_progress) on_progress({report.ran, todo.size(), elapsed()});
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        aborted = true;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned i = 0; i < report.jobs; ++i) pool.emplace_back(worker);
  }
  append.close();
  report.elapsed_s = elapsed();
  if (error) std::rethrow_exception(error);

  report.interrupted = report.resumed + report.ran < report.planned;
  report.table.sort_by_index();
  write_file_atomically(csv_path, runs_csv_text(report.table));
  report.summary = summarize(report.table);
  write_file_atomically((fs::path(options.out_dir) / "summary.json").string(), summary_json(report.summary));
  return report;
}

}  // namespace ehagp
