// `ehagp run` and `ehagp compare`: one controller, or all side by side.

#include <iostream>

#include "command.hpp"
#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/file_roles.hpp"
#include "ehagp/scenario/simulation_check.hpp"
#include "experiment.hpp"
#include "figure_flags.hpp"
#include "interrupt.hpp"
#include "output_size.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace {

struct RunOptions {
  ScenarioOptions scenario;
  std::string controller;
  std::string out = "out/run";
  bool force = false;
};

struct CompareOptions {
  ScenarioOptions scenario;
  std::string out = "out/compare";
  std::vector<std::string> controllers;  // empty: every controller
  bool no_figures = false;
  bool pdf = false;
  bool force = false;
};

int exit_code(const std::vector<Metrics>& runs) {
  for (const Metrics& m : runs) {
    if (m.interrupted) return kExitInterrupted;
  }
  for (const Metrics& m : runs) {
    if (m.diverged) return kExitDiverged;
  }
  return kExitOk;
}

// out is the folder of the run, or with per_controller the parent of one folder per controller.
void report_stops(const std::vector<Metrics>& runs, const std::string& out, bool per_controller) {
  for (const Metrics& m : runs) {
    if (m.diverged) {
      std::cerr << m.controller << ": diverged at t = " << shortest_double(m.diverged_time_s) << " s: " << m.diverged_reason << "\n";
    }
    if (m.interrupted) {
      std::cerr << m.controller << ": interrupted after " << m.ticks << " ticks; the log so far is in " << out
                << (per_controller ? "/" + m.controller : std::string()) << "/log.csv\n";
    }
  }
}

int run(const RunOptions& o) {
  Scenario s = o.scenario.resolve();
  if (!o.controller.empty()) {
    try {
      select_controller(s, o.controller);
    } catch (const FieldError& e) {
      throw ConfigError(std::string("--controller: ") + e.what());
    }
  }
  validate_for_simulation(s);
  refuse_outputs_over_inputs(run_folder_files(o.out), o.scenario.inputs(s));
  check_output_size(static_cast<double>(s.simulation.tick_count()), kLogRowBytes, o.force, o.out + "/log.csv");
  const auto& stop = install_interrupt_handler();
  warn_outside_envelope(s, std::cerr);
  const std::vector<Metrics> runs{run_to_dir(s, o.out, stop, o.scenario.sets)};
  std::cout << metrics_table(runs);
  report_stops(runs, o.out, false);
  warn_flagged_runs(runs, std::cerr);
  std::cerr << "run: wrote " << o.out << "/log.csv, metrics.json and config.toml\n";
  return exit_code(runs);
}

int compare(const CompareOptions& o) {
  const Scenario s = o.scenario.resolve();
  validate_for_simulation(s);
  refuse_outputs_over_inputs(compare_folder_files(o.out), o.scenario.inputs(s));
  const std::size_t runs = o.controllers.empty() ? default_compare_kinds().size() : o.controllers.size();
  check_output_size(static_cast<double>(runs * s.simulation.tick_count()), kLogRowBytes, o.force,
                    o.out + "/<controller>/log.csv");
  const auto& stop = install_interrupt_handler();
  warn_outside_envelope(s, std::cerr);
  const CompareResult r = compare_to_dir(s, o.out, stop, figure_formats(o.no_figures, o.pdf), std::cerr, o.scenario.sets, o.controllers);
  std::cout << metrics_table(r.runs);
  report_stops(r.runs, o.out, true);
  warn_flagged_runs(r.runs, std::cerr);
  if (stop.load() || r.figures == FigureResult::kInterrupted) {
    std::cerr << "compare: interrupted; " << o.out << " holds only the runs finished so far\n";
    return kExitInterrupted;
  }
  if (r.figures == FigureResult::kFailed) return kExitFailure;
  return exit_code(r.runs);
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "one closed-loop run: DIR/log.csv and DIR/metrics.json");
  opts->scenario.add_to(*cmd, "cobem2019-tuned");
  cmd->add_option("--controller", opts->controller, "one of " + join_names(controller_kind_names()) + " (default: the scenario's)");
  cmd->add_option("--out", opts->out, "output folder")->capture_default_str();
  add_force_flag(*cmd, opts->force);
  cmd->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

void add_compare_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "the controller kinds (or --controllers) side by side, with the paper's figures");
  opts->scenario.add_to(*cmd, "cobem2019-tuned");
  cmd->add_option("--out", opts->out, "output folder: DIR/<controller>/{log.csv,metrics.json}, figures")
      ->capture_default_str();
  cmd->add_option("--controllers", opts->controllers,
                  "comma-separated, of " + join_names(controller_kind_names()) + " (default: " + join_names(default_compare_kinds()) +
                      "; the simulator-only oracle on request)")
      ->delimiter(',');
  add_figure_flags(*cmd, opts->no_figures, opts->pdf);
  add_force_flag(*cmd, opts->force);
  cmd->callback([opts, &action] { action = [opts] { return compare(*opts); }; });
}

}  // namespace ehagp::cli
