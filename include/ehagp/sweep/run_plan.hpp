#pragma once
// The runs of a sweep, in a fixed order: grid point (first axis slowest), then
// sample, then controller. Each grid point and sample has its own seed, mixed
// from the sweep seed, the grid values and the sample number, and draws its
// random values from its own generator, so a run never depends on --jobs, on
// the shard or on the other runs. A run's id hashes the base, every override,
// the controller and that seed: rerunning the same spec finds the same ids.

#include <cstdint>
#include <string>
#include <vector>

#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sweep/sweep_spec.hpp"

namespace ehagp {

struct AxisSetting {
  std::string key;
  AxisValue value;
};

struct PlannedRun {
  std::size_t index = 0;  // place in the whole sweep (before sharding)
  std::string id;         // 16 hex digits
  std::string controller;
  std::uint64_t seed = 0;             // seed of the grid point and sample
  std::vector<AxisSetting> settings;  // grid axes, then random axes, in spec order
};

// --shard K/N: the runs whose index % N == K - 1.
struct Shard {
  std::size_t index = 1;
  std::size_t count = 1;
};
Shard parse_shard(const std::string& text);  // "K/N" with 1 <= K <= N; ConfigError otherwise

std::vector<PlannedRun> plan_runs(const SweepSpec& spec, const Shard& shard = {});

// 16 hex digits identifying the whole (unsharded) plan: the hash of the base
// scenario as dumped and of every run id in order. Shards of one plan share it.
std::string plan_fingerprint(const SweepSpec& spec);

// 16 hex digits hashing any text the same way (FNV-1a 64), e.g. to name a folder by its contents.
std::string text_fingerprint(const std::string& text);

// The base with the run's settings applied and its controller selected;
// ConfigError when a drawn or combined value is not valid.
Scenario scenario_for(const SweepSpec& spec, const PlannedRun& run);

}  // namespace ehagp
