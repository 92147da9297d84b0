#include "ehagp/sweep/merge.hpp"

#include <filesystem>
#include <set>

#include "ehagp/io/errors.hpp"
#include "ehagp/sweep/plan_record.hpp"

namespace ehagp {
namespace {

std::string shard_text(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

// The plan.txt beside each runs.csv: one plan, every shard of it present.
void check_one_complete_plan(const std::vector<std::string>& csv_paths, const std::vector<std::size_t>& rows) {
  std::vector<PlanRecord> plans;
  plans.reserve(csv_paths.size());
  for (const std::string& p : csv_paths) {
    plans.push_back(read_plan_record((std::filesystem::path(p).parent_path() / kPlanRecordFile).string()));
  }
  std::set<std::size_t> present;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const PlanRecord& r = plans[i];
    if (r.fingerprint != plans[0].fingerprint || r.shard.count != plans[0].shard.count) {
      throw InputError(csv_paths[i] + " is shard " + shard_text(r.shard) + " of plan " + r.fingerprint + ", but " +
                       csv_paths[0] + " is shard " + shard_text(plans[0].shard) + " of plan " + plans[0].fingerprint +
                       ": only the shards of one sweep (same spec, base and --set, same N) can be merged");
    }
    if (rows[i] != r.shard_runs) {
      throw InputError(csv_paths[i] + " holds " + std::to_string(rows[i]) + " of the " + std::to_string(r.shard_runs) +
                       " runs of shard " + shard_text(r.shard) +
                       ": it is unfinished; rerun its `ehagp sweep ... --shard " + shard_text(r.shard) +
                       "` command to complete it, then merge");
    }
    present.insert(r.shard.index);
  }
  std::string missing;
  for (std::size_t k = 1; k <= plans[0].shard.count; ++k) {
    if (present.count(k) == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(plans[0].shard.count);
  }
  if (!missing.empty()) {
    throw InputError("sweep-merge: the set of shards is incomplete: shard(s) " + missing +
                     " missing; give the output folder of every shard");
  }
}

}  // namespace

MergedRuns merge_runs(const std::vector<std::string>& csv_paths) {
  if (csv_paths.empty()) throw InputError("sweep-merge needs at least one input runs.csv");
  MergedRuns out;
  std::set<std::string> ids;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < csv_paths.size(); ++i) {
    LoadedRuns in = read_runs_csv(csv_paths[i]);
    out.torn_lines += in.dropped_torn_line;
    if (i == 0) {
      out.table.header = in.table.header;
    } else if (in.table.header != out.table.header) {
      throw InputError(csv_paths[i] + " has other columns than " + csv_paths[0] +
                       ": only shards of the same sweep spec can be merged");
    }
    rows.push_back(in.table.rows.size());
    const std::size_t id_col = out.table.column("id");
    for (auto& row : in.table.rows) {
      if (ids.insert(row[id_col]).second) {
        out.table.rows.push_back(std::move(row));
      } else {
        ++out.duplicates;
      }
    }
  }
  check_one_complete_plan(csv_paths, rows);
  out.table.sort_by_index();
  return out;
}

}  // namespace ehagp
