#include "ehagp/sweep/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include "ehagp/sweep/sweep_journal.hpp"

namespace ehagp {
namespace {

unsigned job_count(unsigned requested, std::size_t runs) {
  const unsigned hw = std::max(1U, std::thread::hardware_concurrency());
  const unsigned jobs = requested > 0 ? requested : hw;
  return static_cast<unsigned>(std::clamp<std::size_t>(runs, 1, jobs));
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& options, const std::atomic<bool>* stop,
                      const ProgressCallback& on_progress) {
  SweepJournal journal(spec, options.shard, plan_runs(spec, options.shard), options.out_dir);
  const std::vector<const PlannedRun*>& todo = journal.pending();
  const std::string logs_dir = options.keep_logs ? options.out_dir : std::string();

  SweepReport report;
  report.planned = journal.plan().size();
  report.resumed = journal.resumed();
  report.dropped_torn_line = journal.dropped_torn_line();
  report.jobs = job_count(options.jobs, todo.size());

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
        const std::vector<std::string> row = run_planned(spec, *todo[k], logs_dir, stop);
        if (row.empty()) continue;
        const std::lock_guard lock(mutex);
        journal.record(row);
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
  report.elapsed_s = elapsed();
  if (error) std::rethrow_exception(error);

  report.interrupted = report.resumed + report.ran < report.planned;
  report.table = journal.finish();
  report.summary = journal.summary();
  return report;
}

}  // namespace ehagp
