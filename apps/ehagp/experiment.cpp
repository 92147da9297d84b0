#include "experiment.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string_view>

#include "ehagp/common/text.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/scenario/run_scenario.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;

Metrics run_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                   const std::vector<std::string>& overrides) {
  scenario.validate();  // before anything is created on disk
  write_run_inputs(dir, scenario);
  // Rows stream to log.csv.partial as the run goes; a stopped or diverged run
  // keeps every finished tick, renamed to log.csv.
  LogCsvWriter log((fs::path(dir) / "log.csv").string());
  Metrics metrics = stream_scenario(scenario, &log, &stop);
  log.commit();
  write_metrics_json((fs::path(dir) / "metrics.json").string(), metrics, run_provenance(overrides));
  return metrics;
}

std::vector<Metrics> compare_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                                    bool figures, std::ostream& log, const std::vector<std::string>& overrides) {
  std::vector<Metrics> out;
  for (const std::string& name : controller_names()) {
    if (stop.load()) break;
    Scenario s = scenario;
    select_controller(s, name);
    out.push_back(run_to_dir(s, (fs::path(dir) / name).string(), stop, overrides));
  }
  if (figures && !stop.load()) draw_figures(dir, log);
  return out;
}

namespace {

// The metrics the table shows, in its order; heads, units and scales from visit_metrics.
constexpr const char* kTableMetrics[] = {"rms_error_m",         "rms_error_after_5s_m",  "max_abs_error_m",
                                         "rms_u_V",             "total_variation_u_V",   "rms_disturbance_error",
                                         "two_sigma_coverage"};

// Four significant digits in the metric's shown unit; "n/a" for a value the run does not have.
std::string cell(const Metrics& m, const char* name) {
  const double value = metric_number(m, name);
  return std::isfinite(value) ? significant(value * metric_spec(name).shown_scale, 4) : "n/a";
}

}  // namespace

std::string metrics_table(const std::vector<Metrics>& runs) {
  std::ostringstream os;
  os << "| scenario | controller |";
  for (const char* name : kTableMetrics) os << " " << shown_head(metric_spec(name)) << " |";
  os << " status |\n|---|---|";
  for (std::size_t i = 0; i < std::size(kTableMetrics); ++i) os << "---:|";
  os << "---|\n";
  for (const Metrics& m : runs) {
    std::string status = "completed";
    if (m.diverged) {
      status = "diverged at t = " + fixed(m.diverged_time_s, 2) + " s";
    } else if (m.interrupted) {
      status = "interrupted";
    }
    os << "| " << m.scenario << " | " << m.controller << " |";
    for (const char* name : kTableMetrics) os << " " << cell(m, name) << " |";
    os << " " << status << " |\n";
  }
  return os.str();
}

namespace {

// $EHAGP_TOOLS_DIR, else an installed CLI's <prefix>/share/ehagp/tools, else the source tree's tools/.
fs::path tools_dir() {
  if (const char* env = std::getenv("EHAGP_TOOLS_DIR")) return env;
  std::error_code ec;
  fs::path installed = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / "share/ehagp/tools";
  if (!ec && fs::exists(installed / "plot_figures.py", ec)) return installed;
  return EHAGP_TOOLS_DIR;
}

}  // namespace

bool draw_figures(const std::string& dir, std::ostream& log) {
  const fs::path script = tools_dir() / "plot_figures.py";
  const std::string python = "/usr/bin/python3";
  if (!fs::exists(script)) {
    log << "figures: " << script.string() << " not found; set EHAGP_TOOLS_DIR to the repository's tools/\n";
    return false;
  }
  if (std::system((python + " -c 'import matplotlib' > /dev/null 2>&1").c_str()) != 0) {
    log << "figures: skipped: " << python
        << " has no matplotlib; install it with `apt-get install python3-matplotlib` (or run `make deps`)\n";
    return false;
  }
  const std::string cmd = python + " '" + script.string() + "' '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) {
    log << "figures: " << cmd << " failed\n";
    return false;
  }
  log << "figures: written to " << dir << "\n";
  return true;
}

}  // namespace ehagp::cli
