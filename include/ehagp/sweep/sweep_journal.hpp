#pragma once
// The files of a sweep in DIR, apart from who runs the runs (the thread pool of
// sweep_runner.hpp, or a Dask cluster from Python). The journal holds DIR/.lock
// (folder_lock.hpp) for its life, writes DIR/plan.txt (plan_record.hpp, what
// sweep-merge checks), resumes from an existing DIR/runs.csv (rows of this plan
// only) and lists the runs still to do; record() appends one finished row to
// DIR/runs.csv and flushes it at once (an interruption keeps every finished
// row). runs.csv is never rewritten, only a torn last line cut off: its rows are
// in the order they finished (read_runs_csv sorts them). finish() writes
// DIR/summary.json atomically.
// run_planned() is one run: the same row whoever calls it, wherever.

#include <atomic>
#include <fstream>
#include <string>
#include <vector>

#include "ehagp/sweep/folder_lock.hpp"
#include "ehagp/sweep/run_plan.hpp"
#include "ehagp/sweep/runs_table.hpp"
#include "ehagp/sweep/summary.hpp"
#include "ehagp/sweep/sweep_spec.hpp"

namespace ehagp {

// The row of one run: its metrics, or "failed" with the reason when it cannot be
// built; empty when *stop cut it short (not recorded, so a rerun redoes it).
// keep_logs_dir non-empty: also DIR/runs/<id>/{log.csv,metrics.json}.
std::vector<std::string> run_planned(const SweepSpec& spec, const PlannedRun& run, const std::string& keep_logs_dir,
                                     const std::atomic<bool>* stop);

class SweepJournal {
 public:
  // Creates out_dir and locks it (SweepFolderBusy when another sweep holds it), resumes from
  // out_dir/runs.csv (ConfigError if it holds another plan's runs), writes out_dir/plan.txt for
  // `shard` and opens runs.csv for appending; throws std::runtime_error if it cannot.
  SweepJournal(const SweepSpec& spec, const Shard& shard, std::vector<PlannedRun> plan, const std::string& out_dir);

  const std::vector<PlannedRun>& plan() const noexcept { return plan_; }
  // The runs of the plan not yet in runs.csv, in plan order.
  const std::vector<const PlannedRun*>& pending() const noexcept { return pending_; }
  std::size_t resumed() const noexcept { return resumed_; }
  bool dropped_torn_line() const noexcept { return dropped_torn_line_; }

  // Appends and flushes one row; throws std::runtime_error when the write fails. Not thread-safe.
  void record(const std::vector<std::string>& row);
  std::size_t recorded() const noexcept { return recorded_; }

  // Writes summary.json; returns the table (sorted by run index) and its summary.
  const RunsTable& finish();
  const SweepSummary& summary() const noexcept { return summary_; }

 private:
  FolderLock lock_;  // first: taken before any file of the folder is touched
  std::vector<PlannedRun> plan_;
  std::string csv_path_;
  std::string summary_path_;
  RunsTable table_;
  SweepSummary summary_;
  std::vector<const PlannedRun*> pending_;
  std::ofstream append_;
  std::size_t resumed_ = 0;
  std::size_t recorded_ = 0;
  bool dropped_torn_line_ = false;
};

}  // namespace ehagp
