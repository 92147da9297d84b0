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

// InputError when the inputs do not share one header, or their plan.txt
// (plan_record.hpp) says they are shards of different plans, an unfinished
// shard, or not every shard 1..N of the plan: the one check that the union is
// the whole plan, each run index once.
MergedRuns merge_runs(const std::vector<std::string>& csv_paths);

}  // namespace ehagp
