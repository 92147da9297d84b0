#include "experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>

#include "ehagp/common/text.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/common/field_error.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/common/markdown_cell.hpp"
#include "ehagp/scenario/envelope_check.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/run_status.hpp"
#include "ehagp/scenario/simulation_check.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;

namespace {

// tools/plot_figures.py's arguments for the figures of these compare folders.
std::vector<std::string> figure_args(const std::vector<std::string>& dirs, Figures formats) {
  std::vector<std::string> args = dirs;
  if (formats == Figures::kPngPdf) args.emplace_back("--pdf");
  return args;
}

// r, with where the figures went said on log when they were drawn.
FigureResult figures_written(const std::vector<std::string>& dirs, FigureResult r, std::ostream& log) {
  if (r == FigureResult::kDrawn) {
    for (const std::string& dir : dirs) log << "figures: written to " << dir << "\n";
  }
  return r;
}

}  // namespace

std::vector<RolePath> run_folder_files(const std::string& dir) {
  std::vector<RolePath> out;
  for (const char* file : {"config.toml", "log.schema.json", "log.csv", "metrics.json"}) {
    out.push_back({(fs::path(dir) / file).string(), "the run's"});
  }
  return out;
}

std::vector<RolePath> compare_folder_files(const std::string& dir) {
  std::vector<RolePath> out;
  for (const std::string& name : controller_names()) {
    const std::vector<RolePath> run = run_folder_files((fs::path(dir) / name).string());
    out.insert(out.end(), run.begin(), run.end());
  }
  for (const std::string& stem : figure_stems()) {
    for (const char* ext : {".png", ".pdf"}) out.push_back({(fs::path(dir) / (stem + ext)).string(), "the figure"});
  }
  return out;
}

Metrics run_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                   const std::vector<std::string>& overrides, std::vector<double>* values) {
  validate_for_simulation(scenario);  // before anything is created on disk
  if (dir.empty()) throw InputError("--out is empty: give the folder to write");
  write_run_inputs(dir, scenario);
  remove_stale_partials(dir);
  // Rows stream to log.csv.partial as the run goes; a stopped or diverged run
  // keeps every finished tick, renamed to log.csv.
  LogCsvWriter log((fs::path(dir) / "log.csv").string());
  std::optional<ColumnKeeper> keeper;
  std::optional<TickTee> both;
  if (values != nullptr) both.emplace(log, keeper.emplace(*values));
  Metrics metrics = stream_scenario(scenario, both ? static_cast<TickSink*>(&*both) : &log, &stop);
  log.commit();
  write_metrics_json((fs::path(dir) / "metrics.json").string(), metrics, run_provenance(overrides));
  return metrics;
}

CompareResult compare_to_dir(const Scenario& scenario, const std::string& dir, const std::atomic<bool>& stop,
                             Figures figures, std::ostream& log, const std::vector<std::string>& overrides,
                             const std::vector<std::string>& controllers, FigureFeed feed) {
  validate_for_simulation(scenario);
  for (auto it = controllers.begin(); it != controllers.end(); ++it) {
    try {
      controller_kind(*it);
    } catch (const FieldError& e) {
      throw ConfigError(std::string("--controllers: ") + e.what());
    }
    if (std::find(controllers.begin(), it, *it) != it) {
      throw ConfigError("--controllers: \"" + *it + "\" is named twice: name each controller once");
    }
  }
  std::vector<std::string> chosen = controllers;
  if (chosen.empty()) {
    for (const std::string_view k : default_compare_kinds()) chosen.emplace_back(k);
  }
  std::error_code ec;
  for (const std::string& name : controller_names()) {
    for (const char* file : {"log.csv", "metrics.json"}) fs::remove(fs::path(dir) / name / file, ec);
    remove_stale_partials((fs::path(dir) / name).string());
  }
  for (const std::string& stem : figure_stems()) {
    for (const char* ext : {".png", ".pdf"}) fs::remove(fs::path(dir) / (stem + ext), ec);
  }
  remove_stale_partials(dir);
  const std::unique_ptr<StartedFigureScript> script = start_figures({dir}, figures, stop);
  if (script) feed = {script.get(), 0};
  CompareResult out;
  for (const std::string& name : chosen) {
    if (stop.load()) break;
    Scenario s = scenario;
    select_controller(s, name);
    RunColumns columns{feed.dir, name, {}};
    const bool keep = feed.script != nullptr && feed.script->wants_columns();
    out.runs.push_back(
        run_to_dir(s, (fs::path(dir) / name).string(), stop, overrides, keep ? &columns.values : nullptr));
    if (keep && !columns.values.empty()) feed.script->keep_columns(std::move(columns));  // none: its log.csv
  }
  if (script && !stop.load()) out.figures = draw_started_figures(*script, {dir}, log);
  return out;
}

std::unique_ptr<StartedFigureScript> start_figures(const std::vector<std::string>& dirs, Figures formats,
                                                   const std::atomic<bool>& stop) {
  if (formats == Figures::kNone) return nullptr;
  std::error_code ec;  // a folder that cannot be made is the runs' error to report
  for (const std::string& dir : dirs) fs::create_directories(dir, ec);
  return std::make_unique<StartedFigureScript>("plot_figures.py", figure_args(dirs, formats), stop, true);
}

FigureResult draw_started_figures(StartedFigureScript& script, const std::vector<std::string>& dirs,
                                  std::ostream& log) {
  return figures_written(dirs, script.go(log, "figures"), log);
}

const std::vector<std::string>& figure_stems() {
  static const std::vector<std::string> kStems{"fig2a_tracking", "fig2b_control", "fig3a_error", "fig3b_disturbance"};
  return kStems;
}

std::size_t remove_stale_partials(const std::string& dir) {
  std::error_code ec;
  std::size_t removed = 0;
  if (!fs::is_directory(dir, ec)) return 0;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == ".partial" && fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

namespace {

// The metrics the table shows, in its order; heads, units and scales from visit_metrics.
constexpr const char* kTableMetrics[] = {"rms_error_m",         "rms_error_after_5s_m",  "max_abs_error_m",
                                         "rms_u_V",             "total_variation_u_V",   "rms_disturbance_error",
                                         "two_sigma_coverage",  "saturated_share"};

// Four significant digits in the metric's shown unit; "n/a" for a value the run does not have.
std::string cell(const Metrics& m, const char* name) {
  const double value = metric_number(m, name);
  return std::isfinite(value) ? significant(value * metric_spec(name).shown_scale, 4) : "n/a";
}

}  // namespace

void warn_outside_envelope(const Scenario& scenario, std::ostream& log) {
  const std::string warning = envelope_warning(check_reference(scenario));
  if (!warning.empty()) log << "warning: " << warning << "\n";
}

void warn_flagged_runs(const std::vector<Metrics>& runs, std::ostream& log) {
  for (const Metrics& m : runs) {
    for (const std::string& w : run_warnings(m)) log << "warning: " << m.scenario << " / " << m.controller << ": " << w << "\n";
  }
}

std::string metrics_table(const std::vector<Metrics>& runs) {
  std::ostringstream os;
  os << "| scenario | controller |";
  for (const char* name : kTableMetrics) os << " " << shown_head(metric_spec(name)) << " |";
  os << " status |\n|---|---|";
  for (std::size_t i = 0; i < std::size(kTableMetrics); ++i) os << "---:|";
  os << "---|\n";
  for (const Metrics& m : runs) {
    os << "| " << markdown_cell(m.scenario) << " | " << markdown_cell(m.controller) << " |";
    // A diverged run's statistics cover its blow-up, not a result: "—" (its metrics.json keeps them).
    for (const char* name : kTableMetrics) os << " " << (m.diverged ? "—" : cell(m, name)) << " |";
    os << " " << markdown_cell(m.status) << " |\n";
  }
  return os.str();
}

std::string metrics_table_legend() {
  std::string out;
  for (const char* name : kTableMetrics) {
    const FieldSpec& f = metric_spec(name);
    const std::string si = std::string(f.unit) == "1" ? "a fraction" : f.unit;
    out += std::string("- **") + shown_head(f) + "**: " + f.doc + "; `" + f.name + "` in metrics.json, " + si + "\n";
  }
  out += std::string("- **status**: ") + metric_spec("status").doc + "; `status` in metrics.json\n";
  return out;
}

}  // namespace ehagp::cli
