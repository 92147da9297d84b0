#pragma once
// What `run`, `compare` and `reproduce` share: one run into a folder, the
// controllers side by side, the table, and the figures.

#include <atomic>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ehagp/io/file_roles.hpp"
#include "ehagp/scenario/metrics.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "figure_script.hpp"

namespace ehagp::cli {

// The files of a run folder DIR, as run_to_dir writes them (config.toml, log.schema.json, log.csv,
// metrics.json), and those compare_to_dir writes into DIR (each controller's,
// the figures), for refuse_outputs_over_inputs.
std::vector<RolePath> run_folder_files(const std::string& dir);
std::vector<RolePath> compare_folder_files(const std::string& dir);

// Runs the scenario and writes DIR/config.toml, log.schema.json, log.csv and
// metrics.json (which lists the --set overrides the scenario was made with).
// values non-null: also every row's values, as a figure script's column file holds them (figure_columns.hpp; none
// for a run longer than kMaxKeptValues).
Metrics run_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                   const std::vector<std::string>& overrides = {}, std::vector<double>* values = nullptr);

struct CompareResult {
  std::vector<Metrics> runs;
  FigureResult figures = FigureResult::kNotAsked;
};

// The started figure script a compare hands its runs' values to (StartedFigureScript::keep_columns), and the place of
// its folder among the script's folders: reproduce's one script for two compares. A compare with figures of its own
// feeds its own script.
struct FigureFeed {
  StartedFigureScript* script = nullptr;
  std::size_t dir = 0;
};

// Runs the controllers (smc, smc-gp, smc-oracle, or only those named in
// controllers when it is not empty) on the scenario into DIR/<controller>/,
// then draws the figures into DIR when asked (PNG, and PDF too with kPngPdf) and possible. First removes what
// an earlier compare left in DIR (every controller's log.csv and metrics.json,
// the figures, stale *.partial files), so a failed or interrupted compare never
// leaves a mix of new and old results. Throws ConfigError for a name in
// controllers that is not a controller.
CompareResult compare_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                             Figures figures, std::ostream& log, const std::vector<std::string>& overrides = {},
                             const std::vector<std::string>& controllers = {}, FigureFeed feed = {});

// "warning: " + envelope_warning (scenario/envelope_check.hpp) on log, when the reference
// exceeds the actuator's envelope. Before a run starts.
void warn_outside_envelope(const Scenario& scenario, std::ostream& log);
// "warning: <scenario> / <controller>: " + each line of run_warnings (scenario/run_status.hpp) on log.
void warn_flagged_runs(const std::vector<Metrics>& runs, std::ostream& log);

// A Markdown table of the main metrics, one row per run; a diverged run's metric cells are "—" and its
// status "diverged at t = ... s" (its metrics.json keeps the numbers up to the divergence).
std::string metrics_table(const std::vector<Metrics>& runs);
// What each column of metrics_table means, with its unit (from the metrics schema): a Markdown list.
std::string metrics_table_legend();

// tools/plot_figures.py on every compare folder of dirs (one Python process for all of them; figure_script.hpp),
// with --pdf for kPngPdf, started before their runs (StartedFigureScript: matplotlib loads while they compute; the
// folders are created first, as a script may write into them); nullptr for Figures::kNone.
// draw_started_figures tells it the runs are done and waits for the figures: the script's result, with where the
// figures went or how to get matplotlib when it is missing (kSkipped) said on log.
// Destroyed untold (a run failed or was stopped), it ends the script, which draws nothing.
std::unique_ptr<StartedFigureScript> start_figures(const std::vector<std::string>& dirs, Figures formats,
                                                   const std::atomic<bool>& stop);
FigureResult draw_started_figures(StartedFigureScript& script, const std::vector<std::string>& dirs,
                                  std::ostream& log);

// The figures tools/plot_figures.py draws (each as .png, and .pdf when asked).
const std::vector<std::string>& figure_stems();

// Removes DIR's regular files named *.partial (left by a killed run); returns how many.
std::size_t remove_stale_partials(const std::string& dir);

}  // namespace ehagp::cli
