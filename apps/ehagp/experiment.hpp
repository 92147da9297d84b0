#pragma once
// What `run`, `compare` and `reproduce` share: one run into a folder, the
// controllers side by side, the table, and the figures.

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

#include "ehagp/scenario/metrics.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp::cli {

// Runs the scenario and writes DIR/config.toml, log.schema.json, log.csv and
// metrics.json (which lists the --set overrides the scenario was made with).
Metrics run_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                   const std::vector<std::string>& overrides = {});

enum class FigureResult { kNotAsked, kDrawn, kSkipped, kFailed, kInterrupted };

struct CompareResult {
  std::vector<Metrics> runs;
  FigureResult figures = FigureResult::kNotAsked;
};

// Runs every controller (smc, smc-gp, smc-oracle) on the scenario into DIR/<controller>/,
// then draws the figures into DIR when asked and possible. First removes what
// an earlier compare left in DIR (the controllers' log.csv and metrics.json,
// the figures, stale *.partial files), so a failed or interrupted compare never
// leaves a mix of new and old results.
CompareResult compare_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                             bool figures, std::ostream& log, const std::vector<std::string>& overrides = {});

// A Markdown table of the main metrics, one row per run.
std::string metrics_table(const std::vector<Metrics>& runs);

// Runs tools/plot_figures.py with the Debian python3 + matplotlib on a compare
// folder (child_process.hpp: no shell; a signal is forwarded and ends it).
// Says on log how to get matplotlib when it is missing (kSkipped).
FigureResult draw_figures(const std::string& dir, const std::atomic<bool>& stop, std::ostream& log);

// The figures tools/plot_figures.py draws (each as .png and .pdf).
const std::vector<std::string>& figure_stems();

// Removes DIR's regular files named *.partial (left by a killed run); returns how many.
std::size_t remove_stale_partials(const std::string& dir);

}  // namespace ehagp::cli
