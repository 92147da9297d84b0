#pragma once
// Runs a sweep on a pool of threads into DIR (the files, the lock and plan.txt:
// sweep_journal.hpp): each finished run is appended to DIR/runs.csv and flushed
// at once (an interruption keeps every finished row), runs already in
// DIR/runs.csv are skipped, and at the end DIR/summary.json is written atomically.
// A run that diverges or cannot be built is a row with its reason; a run cut
// short by the stop flag is not recorded, so the next invocation reruns it.

#include <atomic>
#include <functional>
#include <string>

#include "ehagp/sweep/progress.hpp"
#include "ehagp/sweep/run_plan.hpp"
#include "ehagp/sweep/runs_table.hpp"
#include "ehagp/sweep/summary.hpp"
#include "ehagp/sweep/sweep_spec.hpp"

namespace ehagp {

struct SweepOptions {
  std::string out_dir;
  unsigned jobs = 0;  // 0: std::thread::hardware_concurrency()
  Shard shard;
  bool keep_logs = false;  // DIR/runs/<id>/{log.csv,metrics.json} for every run
};

struct SweepReport {
  std::size_t planned = 0;  // runs of this shard
  std::size_t resumed = 0;  // found in DIR/runs.csv
  std::size_t ran = 0;      // finished by this call
  unsigned jobs = 0;
  double elapsed_s = 0.0;
  bool interrupted = false;
  bool dropped_torn_line = false;
  RunsTable table;  // every finished run, sorted by index
  SweepSummary summary;
};

// Called under a lock after every finished run.
using ProgressCallback = std::function<void(const SweepProgress&)>;

SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& options, const std::atomic<bool>* stop,
                      const ProgressCallback& on_progress = {});

}  // namespace ehagp
