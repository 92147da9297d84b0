#pragma once
// DIR/plan.txt: which plan and which shard a sweep folder holds, written by
// `ehagp sweep` before its first run, so that sweep-merge can refuse shards of
// different plans (another spec, --set or base) and an incomplete set.

#include <cstddef>
#include <string>

#include "ehagp/sweep/run_plan.hpp"

namespace ehagp {

inline constexpr const char* kPlanRecordFile = "plan.txt";

struct PlanRecord {
  std::string fingerprint;     // plan_fingerprint(spec)
  Shard shard;                 // 1/1 when not sharded
  std::size_t total_runs = 0;  // runs of the whole plan
  std::size_t shard_runs = 0;  // runs of this shard
};

PlanRecord plan_record(const SweepSpec& spec, const Shard& shard);

// "key = value" lines, one per field, after a comment line.
std::string plan_record_text(const PlanRecord& record);

// InputError naming the file and the line when it is missing or malformed.
PlanRecord read_plan_record(const std::string& path);

}  // namespace ehagp
