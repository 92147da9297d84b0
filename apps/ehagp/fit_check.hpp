#pragma once
// `ehagp fit-gp --check`: whether fitted GP values help, measured in closed loop.

#include <string>
#include <vector>

namespace ehagp::cli {

// Runs the log's scenario (config.toml beside the log, else `scenario`: a built-in
// name or a scenario file) with SMC+GP twice, with its own [gp] and with the
// `fitted` assignments (section.key=value) applied, keeping only the metrics, and
// returns the report of the two RMS errors. ConfigError when no scenario can be
// found or the fitted values are invalid for it. Allocates the two runs' metrics.
std::string check_fit(const std::string& log, const std::string& scenario, const std::vector<std::string>& fitted);

}  // namespace ehagp::cli
