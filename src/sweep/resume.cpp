#include "ehagp/sweep/resume.hpp"

#include <map>
#include <set>

#include "ehagp/io/errors.hpp"
#include "ehagp/sweep/runs_table.hpp"

namespace ehagp {

ResumedRuns resume_runs(const std::string& csv_path, const std::vector<std::string>& header,
                        const std::vector<PlannedRun>& plan) {
  const std::string fix = ": use another --out, or delete the folder to start again";
  LoadedRuns loaded = read_runs_csv(csv_path);
  if (loaded.table.header != header) {
    throw ConfigError(csv_path + " has other columns than this sweep (another spec wrote it)" + fix);
  }
  std::map<std::string, std::size_t> index_of;
  for (const PlannedRun& r : plan) index_of.emplace(r.id, r.index);
  const std::size_t id_col = loaded.table.column("id");
  ResumedRuns out;
  out.dropped_torn_line = loaded.dropped_torn_line;
  out.complete_bytes = loaded.complete_bytes;
  std::set<std::string> seen;
  std::size_t foreign = 0;
  std::string example;
  for (auto& row : loaded.table.rows) {
    const auto it = index_of.find(row[id_col]);
    if (it == index_of.end()) {
      if (foreign++ == 0) example = row[id_col];
      continue;
    }
    if (!seen.insert(it->first).second) continue;
    row[0] = std::to_string(it->second);
    out.rows.push_back(std::move(row));
  }
  if (foreign > 0) {
    throw ConfigError(csv_path + " holds " + std::to_string(foreign) + " runs that are not in this sweep (e.g. id " +
                      example + "): the spec, its base, --set or --shard changed since they ran" + fix);
  }
  return out;
}

}  // namespace ehagp
