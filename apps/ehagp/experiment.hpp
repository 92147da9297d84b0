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

// Runs every controller (smc, smc-gp, smc-oracle) on the scenario into DIR/<controller>/,
// then draws the figures into DIR when asked and possible.
std::vector<Metrics> compare_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                                    bool figures, std::ostream& log, const std::vector<std::string>& overrides = {});

// A Markdown table of the main metrics, one row per run.
std::string metrics_table(const std::vector<Metrics>& runs);

// Runs tools/plot_figures.py with Debian's python3 + matplotlib on a compare
// folder. Returns false (and says how to get matplotlib) when it cannot.
bool draw_figures(const std::string& dir, std::ostream& log);

}  // namespace ehagp::cli
