#pragma once
// runs.csv: one row per finished run. Columns: index, id, controller, status
// (ok | diverged | failed), reason, seed, one column per axis named
// "grid:section.key" or "random:section.key", then every metric of metrics.json.
// The table is plain text fields so that merge and resume need no spec.

#include <optional>
#include <string>
#include <vector>

#include "ehagp/scenario/metrics.hpp"
#include "ehagp/sweep/run_plan.hpp"
#include "ehagp/sweep/sweep_spec.hpp"

namespace ehagp {

inline constexpr const char* kGridPrefix = "grid:";
inline constexpr const char* kRandomPrefix = "random:";

// The metric columns, in order (counts and numbers; diverged_time_s is empty unless diverged).
const std::vector<std::string>& metric_columns();

struct RunsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const;  // throws std::out_of_range naming the column
  void sort_by_index();
};

std::vector<std::string> runs_header(const SweepSpec& spec);

// The row of a finished run: metrics when it ran (ok or diverged), or the reason it could not.
std::vector<std::string> run_row(const PlannedRun& run, const Metrics& metrics);
std::vector<std::string> failed_row(const PlannedRun& run, const std::string& reason, std::size_t metric_count);

std::string runs_csv_text(const RunsTable& table);

struct LoadedRuns {
  RunsTable table;
  bool dropped_torn_line = false;  // the last line was cut short (the process was killed mid-write)
  std::size_t complete_bytes = 0;  // bytes of the file up to the end of its last whole line
};
// Reads runs.csv, rows sorted by run index; a broken last line is dropped, a
// broken line elsewhere is an InputError.
LoadedRuns read_runs_csv(const std::string& path);

}  // namespace ehagp
