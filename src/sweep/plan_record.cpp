#include "ehagp/sweep/plan_record.hpp"

#include <fstream>
#include <map>

#include "ehagp/io/csv_cells.hpp"
#include "ehagp/io/errors.hpp"

namespace ehagp {

PlanRecord plan_record(const SweepSpec& spec, const Shard& shard) {
  return {plan_fingerprint(spec), shard, spec.run_count(), plan_runs(spec, shard).size()};
}

std::string plan_record_text(const PlanRecord& r) {
  return "# ehagp sweep: the plan of this folder's runs.csv (sweep-merge checks it)\n"
         "fingerprint = " + r.fingerprint + "\n"
         "shard = " + std::to_string(r.shard.index) + "/" + std::to_string(r.shard.count) + "\n"
         "runs = " + std::to_string(r.total_runs) + "\n"
         "shard_runs = " + std::to_string(r.shard_runs) + "\n";
}

PlanRecord read_plan_record(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open it: every folder written by `ehagp sweep` has one (folders written "
                     "before it existed cannot be merged; rerun their sweep)");
  }
  std::map<std::string, std::string> fields;
  std::string line;
  for (int n = 1; std::getline(in, line) && n <= 16; ++n) {
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw InputError(path + ":" + std::to_string(n) + ": expected key = value");
    fields[std::string(trim_cell(line.substr(0, eq)))] = std::string(trim_cell(line.substr(eq + 1)));
  }
  const auto count = [&](const std::string& key) {
    const auto it = fields.find(key);
    double v = 0.0;
    if (it == fields.end() || !parse_number(it->second, v) || v < 0.0 || v != static_cast<double>(static_cast<std::size_t>(v))) {
      throw InputError(path + ": " + key + " is missing or not a whole number: the file is damaged; rerun the sweep");
    }
    return static_cast<std::size_t>(v);
  };
  PlanRecord r;
  const auto fp = fields.find("fingerprint");
  if (fp == fields.end() || fp->second.size() != 16) throw InputError(path + ": has no 16-digit fingerprint: rerun the sweep");
  r.fingerprint = fp->second;
  const auto shard = fields.find("shard");
  try {
    r.shard = parse_shard(shard == fields.end() ? "" : shard->second);
  } catch (const ConfigError& e) {
    throw InputError(path + ": " + e.what());
  }
  r.total_runs = count("runs");
  r.shard_runs = count("shard_runs");
  return r;
}

}  // namespace ehagp
