// `ehagp sweep` and `ehagp sweep-merge`: parameter sweeps and Monte Carlo
// studies on every core, resumable and shardable (docs/experiments.md).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/file_roles.hpp"
#include "ehagp/sweep/merge.hpp"
#include "ehagp/sweep/sweep_runner.hpp"
#include "interrupt.hpp"
#include "output_size.hpp"
#include "progress_throttle.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;
namespace {

struct SweepCliOptions {
  std::string spec;
  std::string out;
  unsigned jobs = 0;
  std::string shard;
  std::vector<std::string> sets;
  bool keep_logs = false;
  bool quiet = false;
  bool force = false;
};

struct MergeOptions {
  std::string out;
  std::vector<std::string> inputs;
};

// Redraws the progress line at most ten times a second, and at the end.
class ProgressPrinter {
 public:
  void operator()(const SweepProgress& p) {
    if (!throttle_.due(p.done >= p.total)) return;
    std::cerr << "\r" << progress_line(p) << "\033[K" << std::flush;
    drawn_ = true;
  }
  void finish() const {
    if (drawn_) std::cerr << "\n";
  }

 private:
  ProgressThrottle throttle_{std::chrono::milliseconds(100)};
  bool drawn_ = false;
};

// What `sweep` and `sweep-merge` write into a sweep folder.
std::vector<RolePath> sweep_folder_outputs(const std::string& dir) {
  return {{dir, "the output folder"},
          {(fs::path(dir) / "runs.csv").string(), "the output runs.csv"},
          {(fs::path(dir) / "summary.json").string(), "the output summary.json"}};
}

int sweep(const SweepCliOptions& o) {
  const SweepSpec spec = load_sweep_spec(o.spec, o.sets);
  SweepOptions options;
  options.out_dir = o.out.empty() ? "out/sweeps/" + spec.name : o.out;
  options.jobs = o.jobs;
  options.keep_logs = o.keep_logs;
  if (!o.shard.empty()) options.shard = parse_shard(o.shard);
  refuse_outputs_over_inputs(sweep_folder_outputs(options.out_dir), {{o.spec, "the sweep spec"}});
  if (o.keep_logs) {
    check_output_size(static_cast<double>(spec.run_count()) / static_cast<double>(options.shard.count) *
                          static_cast<double>(spec.base.simulation.tick_count()),
                      kLogRowBytes, o.force, options.out_dir + "/runs/<id>/log.csv (--keep-logs)");
  }
  if (!o.quiet) {
    std::cerr << "sweep " << spec.name << ": " << spec.run_count() << " runs (" << spec.grid_points()
              << " grid points x " << spec.samples << " samples x " << spec.controllers.size() << " controllers)";
    if (options.shard.count > 1) std::cerr << ", shard " << options.shard.index << "/" << options.shard.count;
    std::cerr << " into " << options.out_dir << "\n";
  }
  const auto& stop = install_interrupt_handler();
  ProgressPrinter printer;
  ProgressCallback on_progress;
  if (!o.quiet && isatty(STDERR_FILENO) != 0) on_progress = [&printer](const SweepProgress& p) { printer(p); };
  const SweepReport r = run_sweep(spec, options, &stop, on_progress);
  printer.finish();

  std::cout << summary_markdown(r.summary);
  if (r.dropped_torn_line) std::cerr << "sweep: dropped the cut-short last line of runs.csv (that run ran again)\n";
  const double rate = r.elapsed_s > 0.0 ? static_cast<double>(r.ran) / r.elapsed_s : 0.0;
  std::cerr << "sweep: ran " << r.ran << " runs in " << fixed(r.elapsed_s, 2) << " s on " << r.jobs << " jobs ("
            << fixed(rate, 1) << " runs/s)";
  if (r.resumed > 0) std::cerr << "; " << r.resumed << " were already done";
  std::cerr << "; " << r.summary.diverged << " diverged, " << r.summary.failed << " failed (see the reason column)\n";
  if (r.interrupted) {
    std::cerr << "sweep: interrupted with " << r.resumed + r.ran << " of " << r.planned << " runs done; every finished run is in "
              << options.out_dir << "/runs.csv: rerun the same command to resume\n";
    return kExitInterrupted;
  }
  std::cerr << "sweep: wrote " << options.out_dir << "/runs.csv and " << options.out_dir << "/summary.json\n";
  return kExitOk;
}

int merge(const MergeOptions& o) {
  if (o.out.empty()) throw InputError("sweep-merge: OUT is empty: give the folder to write");
  std::vector<std::string> paths;
  std::vector<RolePath> inputs;
  for (const std::string& in : o.inputs) {
    paths.push_back(fs::is_directory(in) ? (fs::path(in) / "runs.csv").string() : in);
    inputs.push_back({in, "a shard"});
    inputs.push_back({paths.back(), "a shard's runs.csv"});
  }
  refuse_outputs_over_inputs(sweep_folder_outputs(o.out), inputs);
  const MergedRuns merged = merge_runs(paths);
  fs::create_directories(o.out);
  write_file_atomically((fs::path(o.out) / "runs.csv").string(), runs_csv_text(merged.table));
  const SweepSummary summary = summarize(merged.table);
  write_file_atomically((fs::path(o.out) / "summary.json").string(), summary_json(summary));
  std::cout << summary_markdown(summary);
  std::cerr << "sweep-merge: " << merged.table.rows.size() << " runs from " << paths.size() << " inputs";
  if (merged.duplicates > 0) std::cerr << " (" << merged.duplicates << " duplicates dropped)";
  if (merged.torn_lines > 0) std::cerr << " (" << merged.torn_lines << " cut-short last lines dropped)";
  std::cerr << "; wrote " << o.out << "/runs.csv and " << o.out << "/summary.json\n";
  return kExitOk;
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SweepCliOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "a parameter sweep or Monte Carlo study: DIR/runs.csv, DIR/summary.json");
  cmd->add_option("spec", opts->spec, "sweep spec (TOML), e.g. configs/sweeps/noise.toml")->required();
  cmd->add_option("--out", opts->out, "output folder (default: out/sweeps/<spec name>); rerun into it to resume");
  cmd->add_option("--jobs,-j", opts->jobs, "parallel runs (default 0: every core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", opts->shard, "run only the K-th of N slices, K/N (join them with sweep-merge)");
  cmd->add_option("--set", opts->sets, "fix one more field for every run, section.key=value (repeatable)");
  cmd->add_flag("--keep-logs", opts->keep_logs, "also write DIR/runs/<id>/{log.csv,metrics.json}");
  cmd->add_flag("--quiet,-q", opts->quiet, "no progress bar");
  add_force_flag(*cmd, opts->force);
  cmd->callback([opts, &action] { action = [opts] { return sweep(*opts); }; });
}

void add_sweep_merge_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand("sweep-merge", "join the outputs of sweep --shard K/N into one folder");
  cmd->add_option("out", opts->out, "output folder: OUT/runs.csv, OUT/summary.json")->required();
  cmd->add_option("inputs", opts->inputs, "shard folders (or their runs.csv files)")->required();
  cmd->callback([opts, &action] { action = [opts] { return merge(*opts); }; });
}

}  // namespace ehagp::cli
