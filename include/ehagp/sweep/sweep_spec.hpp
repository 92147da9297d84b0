#pragma once
// A sweep specification (TOML, docs/experiments.md): a base scenario, fixed
// overrides, the controllers, grid axes (a list of values per key) and random
// axes (a distribution per key) drawn `samples` times per grid point from
// `seed`. Every error is a ConfigError naming the file, the line, the key,
// the value and what is allowed.

#include <cstdint>
#include <string>
#include <vector>

#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sweep/random_draw.hpp"

namespace ehagp {

// One value of an axis: as TOML (for apply_override and the run identity) and as CSV text.
struct AxisValue {
  std::string toml;
  std::string text;
};

struct GridAxis {
  std::string key;  // section.key of scenario_fields.hpp
  std::vector<AxisValue> values;
};

struct RandomAxis {
  std::string key;
  Distribution distribution;
  double base_value = 0.0;     // the field's value in the base scenario (for relative draws)
  bool integer_field = false;  // the field takes integers (only the integer distribution)
};

struct SweepSpec {
  std::string source;  // the file, for messages
  std::string name;
  std::string description;
  std::string base_label;             // built-in name or the base_config path as written
  Scenario base;                      // with the fixed overrides applied
  std::vector<std::string> fixed;     // "section.key=value", in order
  std::vector<std::string> controllers;
  std::vector<GridAxis> grid;         // in file order; the first varies slowest
  std::vector<RandomAxis> random;     // in file order; drawn in this order
  std::size_t samples = 1;            // random draws per grid point
  std::uint64_t seed = 0;

  std::size_t grid_points() const;
  std::size_t run_count() const;  // grid points x samples x controllers
};

// Parses a spec. base_dir resolves a relative base_config; extra_sets are
// appended to [set] (the CLI's --set).
SweepSpec parse_sweep_spec(const std::string& text, const std::string& source, const std::string& base_dir,
                           const std::vector<std::string>& extra_sets = {});
SweepSpec load_sweep_spec(const std::string& path, const std::vector<std::string>& extra_sets = {});

}  // namespace ehagp
