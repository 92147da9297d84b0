#include "ehagp/sweep/merge.hpp"

#include <set>

#include "ehagp/io/errors.hpp"

namespace ehagp {

MergedRuns merge_runs(const std::vector<std::string>& csv_paths) {
  if (csv_paths.empty()) throw InputError("sweep-merge needs at least one input runs.csv");
  MergedRuns out;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < csv_paths.size(); ++i) {
    LoadedRuns in = read_runs_csv(csv_paths[i]);
    out.torn_lines += in.dropped_torn_line;
    if (i == 0) {
      out.table.header = in.table.header;
    } else if (in.table.header != out.table.header) {
      throw InputError(csv_paths[i] + " has other columns than " + csv_paths[0] +
                       ": only shards of the same sweep spec can be merged");
    }
    const std::size_t id_col = out.table.column("id");
    for (auto& row : in.table.rows) {
      if (ids.insert(row[id_col]).second) {
        out.table.rows.push_back(std::move(row));
      } else {
        ++out.duplicates;
      }
    }
  }
  out.table.sort_by_index();
  // Every index 0..n-1 once: the same index under two ids is two plans; a gap is a missing
  // (or unfinished) shard. Without a gap the last shard could still be missing only if it
  // held the highest indices alone, which a K/N split never does with more than N runs.
  const std::size_t id_col = out.table.column("id");
  for (std::size_t i = 0; i < out.table.rows.size(); ++i) {
    const std::size_t index = std::stoull(out.table.rows[i][0]);
    if (index < i) {
      throw InputError("run " + std::to_string(index) + " has two ids (" + out.table.rows[i - 1][id_col] + ", " +
                       out.table.rows[i][id_col] + "): the inputs are shards of different sweep plans (spec, seed or --set)");
    }
    if (index > i) {
      throw InputError("run " + std::to_string(i) + " is in none of the inputs: a shard is missing or unfinished "
                       "(rerun its `ehagp sweep --shard K/N` into the same folder to finish it, then merge every shard)");
    }
  }
  return out;
}

}  // namespace ehagp
