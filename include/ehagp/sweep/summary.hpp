#pragma once
// Statistics of a sweep from its runs.csv table: per controller, and per
// controller and grid point, the mean, standard deviation, median and 5th/95th
// percentiles of every metric over the runs that completed (status ok), and
// the shares of diverged and failed runs, and how many completed runs were
// flagged (run_status.hpp: inaccurate, chatters, saturates; from their metric columns). Percentiles interpolate linearly
// between order statistics (numpy's default), so tools/ scripts agree.

#include <string>
#include <utility>
#include <vector>

#include "ehagp/sweep/runs_table.hpp"

namespace ehagp {

struct MetricStats {
  std::string metric;
  std::size_t n = 0;  // finite values
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1); 0 for n < 2
  double median = 0.0;
  double p5 = 0.0;
  double p95 = 0.0;
};

MetricStats describe(const std::string& metric, std::vector<double> values);

struct GroupSummary {
  std::string controller;
  std::vector<std::pair<std::string, std::string>> grid;  // axis key -> value; empty for a whole controller
  std::size_t runs = 0;
  std::size_t ok = 0;
  std::size_t diverged = 0;
  std::size_t failed = 0;
  std::size_t flagged = 0;                      // ok runs with any run flag
  std::vector<std::size_t> flag_counts;         // per flag, in mode_names(RunFlag) order
  std::vector<MetricStats> metrics;  // over the ok runs, in metric_columns() order
};

struct SweepSummary {
  std::size_t runs = 0;
  std::size_t ok = 0;
  std::size_t diverged = 0;
  std::size_t failed = 0;
  std::size_t flagged = 0;
  std::vector<std::string> grid_axes;
  std::vector<std::string> random_axes;
  std::vector<GroupSummary> by_controller;
  std::vector<GroupSummary> by_grid_point;  // empty without grid axes
};

SweepSummary summarize(const RunsTable& table);
std::string summary_json(const SweepSummary& summary);
// Markdown tables of the main metrics (errors in mm): per controller, then per grid point.
std::string summary_markdown(const SweepSummary& summary);

}  // namespace ehagp
