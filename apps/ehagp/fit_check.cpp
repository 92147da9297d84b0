#include "fit_check.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "ehagp/common/text.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/run_scenario.hpp"

namespace ehagp::cli {
namespace {

namespace fs = std::filesystem;

// The scenario and where it came from.
Scenario log_scenario(const std::string& log, const std::string& scenario, std::string& source) {
  const fs::path config = fs::path(log).parent_path() / "config.toml";
  if (fs::is_regular_file(config)) {
    source = config.string();
    return load_scenario_file(source, Scenario{});
  }
  if (scenario.empty()) {
    throw ConfigError("--check: there is no config.toml beside " + log +
                      " to tell the run's scenario: give it with --scenario NAME (a built-in scenario or a file)");
  }
  source = scenario;
  if (fs::exists(scenario)) return load_scenario_file(scenario, Scenario{});
  try {
    return builtin_scenario(scenario);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("--scenario: ") + e.what());
  }
}

std::string rms_text(const Metrics& m) {
  if (m.diverged) return "diverged at t = " + significant(m.diverged_time_s, 4) + " s (" + m.diverged_reason + ")";
  return significant(m.rms_error_m * 1e3, 4) + " mm";
}

}  // namespace

std::string check_fit(const std::string& log, const std::string& scenario, const std::vector<std::string>& fitted) {
  std::string source;
  Scenario run = log_scenario(log, scenario, source);
  select_controller(run, "smc-gp");
  Scenario with_fit = run;
  apply_overrides(with_fit, fitted, "fit-gp --check");
  const Metrics before = stream_scenario(run, nullptr);
  const Metrics after = stream_scenario(with_fit, nullptr);
  std::ostringstream os;
  os << "check: the closed loop of " << run.name << " (from " << source << "), SMC+GP, "
     << shortest_double(run.simulation.duration_s) << " s:\n"
     << "  RMS e with the run's [gp]:  " << rms_text(before) << "\n"
     << "  RMS e with the fitted [gp]: " << rms_text(after);
  if (!before.diverged && !after.diverged && before.rms_error_m > 0.0) {
    const double ratio = after.rms_error_m / before.rms_error_m;
    os << " (" << (ratio > 1.0 ? significant(ratio, 3) + "x worse" : significant(1.0 / ratio, 3) + "x better") << ")";
  }
  os << "\n";
  if (after.diverged || (!before.diverged && after.rms_error_m > 1.1 * before.rms_error_m)) {
    os << "check: the fitted values track worse than the run's: keep the run's [gp]\n";
  }
  return os.str();
}

}  // namespace ehagp::cli
