#pragma once
// TOML scenario files and `--set section.key=value` overrides, walked through
// the one field list of scenario_fields.hpp. Every error names the source
// (file or --set), the line, the key, the value and what is allowed.

#include <string>
#include <string_view>
#include <vector>

#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

// Applies the keys of a TOML document onto scenario (absent keys keep their
// values), then validates the whole scenario. source_name prefixes messages.
void apply_toml(Scenario& scenario, std::string_view text, const std::string& source_name);

// Reads and applies a scenario file onto base, or onto the built-in scenario
// named by its `[scenario] base = "NAME"`; rejects missing, empty or binary files.
// An [identified] table (written by `ehagp identify`) is skipped.
Scenario load_scenario_file(const std::string& path, const Scenario& base);

// Applies "section.key=value" assignments (value in TOML syntax; a bare word is
// a string) together, then validates once: related fields (gp.features and
// gp.feature_scales) can change in one go. A key given twice keeps the last value.
// Messages start with "SOURCE: " (no line: each value is one line of its own),
// or with the field itself for an empty source.
void apply_overrides(Scenario& scenario, const std::vector<std::string>& assignments,
                     const std::string& source = "--set");
void apply_override(Scenario& scenario, const std::string& assignment, const std::string& source = "--set");

// The full scenario as TOML, one commented line per field; loads back to the same values.
std::string dump_scenario_toml(const Scenario& scenario);

// The fields whose TOML value differs between `from` and `to`, as "section.key=value"
// assignments for apply_overrides (in the order of scenario_fields.hpp).
std::vector<std::string> changed_fields(const Scenario& from, const Scenario& to);

// A scenario file holding `[scenario] base = "base_name"` and only the fields of
// `scenario` that differ from `base` (the built-in scenario of that name), one
// commented line each: load_scenario_file gives `scenario` back.
std::string dump_changed_toml(const std::string& base_name, const Scenario& base, const Scenario& scenario);

}  // namespace ehagp
