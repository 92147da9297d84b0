#pragma once
// sweep-merge: the runs.csv files of the shards of one sweep joined into one
// table, sorted by run index, each run once; equal to the unsharded result.

#include <string>
#include <vector>

#include "ehagp/sweep/runs_table.hpp"

namespace ehagp {

struct MergedRuns {
  RunsTable table;
  std::size_t duplicates = 0;   // runs found in more than one input (the first is kept)
  std::size_t torn_lines = 0;   // inputs whose cut-short last line was dropped
};

// InputError when the inputs do not share one header, or give one run index two
// ids (they are not one sweep), or when a run index is missing (a shard is).
MergedRuns merge_runs(const std::vector<std::string>& csv_paths);

}  // namespace ehagp
