#pragma once
// Resuming a sweep: the rows of an existing DIR/runs.csv that belong to this
// sweep's plan. A torn last line (the process was killed mid-write) is dropped;
// columns of another spec, or runs that are not in the plan, are a ConfigError
// rather than a silent mix of two studies.

#include <string>
#include <vector>

#include "ehagp/sweep/run_plan.hpp"

namespace ehagp {

struct ResumedRuns {
  std::vector<std::vector<std::string>> rows;  // with the index refreshed from the plan
  bool dropped_torn_line = false;
  std::size_t complete_bytes = 0;  // of the file, up to the end of its last whole line
};

ResumedRuns resume_runs(const std::string& csv_path, const std::vector<std::string>& header,
                        const std::vector<PlannedRun>& plan);

}  // namespace ehagp
