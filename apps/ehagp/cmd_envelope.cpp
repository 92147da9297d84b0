// `ehagp envelope`: the envelope study (issue 22, docs/envelope.md). A sweep
// spec's grid is a Cartesian product of fixed values; this grid's amplitudes
// follow the plant's envelope A_max(f) and its durations the frequency, so it
// is a command: every point of envelope_grid() for every controller of the
// controller table, in parallel, into DIR/envelope.csv and DIR/envelope.md,
// and the tracking Bode plot DIR/envelope.png (tools/plot_envelope.py).
//
// --controller-config KIND=FILE runs KIND with FILE's controller (e.g. what
// `ehagp tune --controller KIND --references envelope` wrote) on the same plant,
// sensor and grid as the others: only the [controller]-side sections come from
// FILE. --draws N adds the Monte Carlo check of each point: N plants drawn within
// +-20 % (robust_cost.hpp's mismatch set, the seed's common draws) per point and
// controller, counted in envelope.csv's mc_* columns and a second table.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <map>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "ehagp/common/field_error.hpp"
#include "ehagp/common/markdown_cell.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/control/controller_kinds.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/envelope_check.hpp"
#include "ehagp/scenario/envelope_grid.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/run_status.hpp"
#include "ehagp/sweep/csv.hpp"
#include "ehagp/sweep/summary.hpp"
#include "ehagp/tune/robust_cost.hpp"
#include "figure_script.hpp"
#include "interrupt.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;
namespace {

struct EnvelopeOptions {
  ScenarioOptions scenario;
  std::vector<std::string> controllers;  // empty: every controller
  std::vector<std::string> controller_configs;  // KIND=FILE
  std::size_t draws = 0;
  std::uint64_t seed = 2019;
  unsigned jobs = 0;
  std::string out = "out/envelope";
  bool no_figure = false;
};

struct Cell {
  const EnvelopePoint* point = nullptr;
  std::string controller;
  Metrics metrics;
  bool done = false;
  CandidateCost montecarlo;  // --draws: the point's runs over the drawn plants
};

constexpr std::size_t kMaxDraws = 10000;

// The completed Monte Carlo runs' steady RMS over A, described as a sweep summary describes a metric.
MetricStats mc_stats(const Cell& c) {
  std::vector<double> v;
  for (const RunOutcome& r : c.montecarlo.runs) {
    if (r.ok) v.push_back(r.rms_error_second_half_m / c.point->amplitude_m);
  }
  return describe("relative_error", std::move(v));
}

std::size_t mc_diverged(const Cell& c) { return c.montecarlo.bad - c.montecarlo.failed; }

// The scenario each controller runs: the base, or the base with FILE's controller (KIND=FILE).
std::map<std::string, Scenario> controller_scenarios(const Scenario& base, const std::vector<std::string>& specs) {
  std::map<std::string, Scenario> out;
  for (const std::string& spec : specs) {
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
      throw ConfigError("--controller-config " + spec + " is not allowed: it must be KIND=FILE, e.g. "
                        "pid-ff=tuned_pid.toml");
    }
    const std::string kind = spec.substr(0, eq);
    const std::string file = spec.substr(eq + 1);
    try {
      controller_kind(kind);
    } catch (const FieldError& e) {
      throw ConfigError(std::string("--controller-config: ") + e.what());
    }
    Scenario s;
    try {
      s = with_controller_of(base, load_scenario_file(file, Scenario{}), kind);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("--controller-config " + spec + ": " + e.what());
    }
    if (!out.emplace(kind, s).second) {
      throw ConfigError("--controller-config names " + kind + " twice: give each kind one file");
    }
  }
  return out;
}

// The steady-state RMS error over the point's amplitude (A of the cosine, the step's height).
double relative_error(const Cell& c) { return c.metrics.rms_error_second_half_m / c.point->amplitude_m; }

std::string number(double v) { return std::isfinite(v) ? shortest_double(v) : ""; }

// 3 significant digits in µm below 1 mm, else in mm.
std::string length(double m) {
  return std::abs(m) < 1e-3 ? significant(1e6 * m, 3) + " µm" : significant(1e3 * m, 3) + " mm";
}

// Two significant digits below 10 %, else whole percent.
std::string percent(double share) {
  const double p = 100.0 * share;
  return (p < 10.0 ? significant(p, 2) : fixed(p, 0)) + " %";
}

std::string csv_text(const std::vector<Cell>& cells) {
  std::string out = csv_line({"point", "kind", "frequency_hz", "fraction", "amplitude_m", "amplitude_max_m",
                              "duration_s", "controller", "status", "rms_error_second_half_m", "relative_error",
                              "rms_error_m", "max_abs_u_V", "tv_u_V_per_s", "saturated_share",
                              "reference_envelope_ratio", "mc_draws", "mc_diverged", "mc_failed",
                              "mc_median_relative_error", "mc_p95_relative_error", "kappa_coverage",
                              "steady_mean_kappa"});
  for (const Cell& c : cells) {
    if (!c.done) continue;
    const EnvelopePoint& p = *c.point;
    const Metrics& m = c.metrics;
    const MetricStats mc = mc_stats(c);
    out += csv_line({p.label, p.step ? "step" : "cosine", number(p.frequency_hz), number(p.fraction),
                     number(p.amplitude_m), number(p.amplitude_max_m), number(p.duration_s), c.controller, m.status,
                     number(m.rms_error_second_half_m), number(relative_error(c)), number(m.rms_error_m),
                     number(m.max_abs_u_V), number(m.tv_u_V_per_s), number(m.saturated_share),
                     number(m.reference_envelope_ratio), std::to_string(c.montecarlo.runs.size()),
                     std::to_string(mc_diverged(c)), std::to_string(c.montecarlo.failed),
                     mc.n > 0 ? number(mc.median) : "", mc.n > 0 ? number(mc.p95) : "", number(m.kappa_coverage),
                     number(m.steady_mean_kappa)});
  }
  return out;
}

// One row per point, one column per controller: "RMS (share of A)", or the status when not completed clean.
std::string markdown(const std::vector<Cell>& cells, const std::vector<std::string>& controllers) {
  std::ostringstream os;
  os << "| reference | A (mm) | duration (s) |";
  for (const std::string& c : controllers) os << " " << markdown_cell(c) << " |";
  os << "\n|---|---:|---:|";
  for (std::size_t i = 0; i < controllers.size(); ++i) os << "---|";
  os << "\n";
  for (std::size_t i = 0; i < cells.size(); i += controllers.size()) {
    const EnvelopePoint& p = *cells[i].point;
    os << "| " << p.label << " | " << significant(1e3 * p.amplitude_m, 3) << " | " << significant(p.duration_s, 3)
       << " |";
    for (std::size_t k = 0; k < controllers.size(); ++k) {
      const Cell& c = cells[i + k];
      const Metrics& m = c.metrics;
      os << " ";
      if (!c.done) {
        os << "—";
      } else if (m.diverged) {
        os << "**diverged** (" << fixed(m.diverged_time_s, 2) << " s)";
      } else {
        os << length(m.rms_error_second_half_m) << " (" << percent(relative_error(c)) << ")";
        if (run_flags(m) != 0U) os << " " << markdown_cell(m.status.substr(std::string("completed, ").size()));
      }
      os << " |";
    }
    os << "\n";
  }
  return os.str();
}

// --draws: per point and controller, "diverged of N, median (p95) of RMS / A".
std::string montecarlo_markdown(const std::vector<Cell>& cells, const std::vector<std::string>& controllers,
                                std::size_t draws) {
  std::ostringstream os;
  os << "\nMonte Carlo: " << draws << " plants per point (+-20 % in beta_e, M, Ps, k_l, k_r, delta_l, delta_r); "
     << "diverged, then the median (p95) of the steady RMS error over A\n\n| reference |";
  for (const std::string& c : controllers) os << " " << markdown_cell(c) << " |";
  os << "\n|---|";
  for (std::size_t i = 0; i < controllers.size(); ++i) os << "---|";
  os << "\n";
  for (std::size_t i = 0; i < cells.size(); i += controllers.size()) {
    os << "| " << cells[i].point->label << " |";
    for (std::size_t k = 0; k < controllers.size(); ++k) {
      const Cell& c = cells[i + k];
      os << " " << mc_diverged(c) << " of " << c.montecarlo.runs.size();
      if (c.montecarlo.failed > 0) os << " (" << c.montecarlo.failed << " failed)";
      const MetricStats m = mc_stats(c);
      if (m.n > 0) os << ", " << percent(m.median) << " (" << percent(m.p95) << ")";
      os << " |";
    }
    os << "\n";
  }
  return os.str();
}

int envelope(const EnvelopeOptions& o) {
  const Scenario base = o.scenario.resolve();
  base.validate();
  for (const std::string& c : o.controllers) {
    try {
      controller_kind(c);
    } catch (const FieldError& e) {
      throw ConfigError(std::string("--controllers: ") + e.what());
    }
  }
  if (o.draws > kMaxDraws) {
    throw ConfigError("--draws = " + std::to_string(o.draws) + " is not allowed: it must be in [0, " +
                      std::to_string(kMaxDraws) + "]");
  }
  const std::map<std::string, Scenario> tuned = controller_scenarios(base, o.controller_configs);
  std::vector<std::string> controllers = o.controllers.empty() ? controller_names() : o.controllers;
  for (const auto& [kind, scenario] : tuned) {
    if (std::find(controllers.begin(), controllers.end(), kind) == controllers.end()) controllers.push_back(kind);
  }
  const auto scenario_for = [&](const std::string& kind) {
    const auto it = tuned.find(kind);
    Scenario s = it != tuned.end() ? it->second : base;
    select_controller(s, kind);
    return s;
  };
  const EnvelopeCheck check = check_reference(base);
  const std::vector<EnvelopePoint> grid = envelope_grid(check.envelope);
  std::vector<Cell> cells;
  for (const EnvelopePoint& p : grid) {
    for (const std::string& c : controllers) cells.push_back({&p, c, {}, false, {}});
  }
  std::cerr << "envelope: " << grid.size() << " references x " << controllers.size() << " controllers on "
            << base.name << " (+-" << significant(check.envelope.u_max_V, 3) << " V"
            << (check.limit_assumed ? ", assumed: the scenario sets no limit" : "") << ", v_max "
            << significant(1e3 * check.envelope.v_max_extend_m_s, 3) << " / "
            << significant(1e3 * check.envelope.v_max_retract_m_s, 3) << " mm/s) into " << o.out << "\n";
  const auto& stop = install_interrupt_handler();
  std::atomic<std::size_t> next{0};
  std::mutex failure_lock;
  std::string failure;
  const auto work = [&] {
    for (std::size_t i = next++; i < cells.size() && !stop.load(); i = next++) {
      Cell& c = cells[i];
      const Scenario s = at_envelope_point(scenario_for(c.controller), *c.point);
      try {
        c.metrics = stream_scenario(s, nullptr, &stop);
        c.done = !c.metrics.interrupted;
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(failure_lock);
        failure = s.name + " / " + c.controller + ": " + e.what();
      }
    }
  };
  const unsigned jobs = o.jobs > 0 ? o.jobs : std::max(1U, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();
  if (!failure.empty()) throw InputError("envelope: " + failure);
  fs::create_directories(o.out);
  if (o.draws > 0) {
    MismatchSet set;
    set.base_name = "cobem2019";  // the runs' scenario.toml files name it as their base
    set.draws = o.draws;
    set.seed = o.seed;
    set.jobs = jobs;
    set.work_dir = (fs::path(o.out) / "montecarlo").string();
    for (std::size_t i = 0; i < cells.size() && !stop.load(); ++i) {
      Cell& c = cells[i];
      std::cerr << "envelope: Monte Carlo " << i + 1 << "/" << cells.size() << ": " << c.point->label << ", "
                << c.controller << "\n";
      c.montecarlo = evaluate_candidate(at_envelope_point(scenario_for(c.controller), *c.point), c.controller, set, &stop);
    }
  }
  write_file_atomically((fs::path(o.out) / "envelope.csv").string(), csv_text(cells));
  const std::string table =
      markdown(cells, controllers) + (o.draws > 0 ? montecarlo_markdown(cells, controllers, o.draws) : "");
  write_file_atomically((fs::path(o.out) / "envelope.md").string(), table);
  std::cout << table;
  if (stop.load()) {
    std::cerr << "envelope: interrupted; " << o.out << "/envelope.csv holds the runs finished so far\n";
    return kExitInterrupted;
  }
  const FigureResult figure =
      o.no_figure ? FigureResult::kNotAsked
                  : run_figure_script("plot_envelope.py", {(fs::path(o.out) / "envelope.csv").string(),
                                                           (fs::path(o.out) / "envelope.png").string()},
                                      stop, std::cerr, "figure");
  std::cerr << "envelope: wrote " << o.out << "/envelope.csv, envelope.md"
            << (figure == FigureResult::kDrawn ? ", envelope.png" : "") << "\n";
  return figure == FigureResult::kFailed ? kExitFailure : kExitOk;
}

}  // namespace

void add_envelope_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<EnvelopeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "envelope", "the envelope study: cosines at 10 % and 50 % of A_max(f) and two steps, every controller");
  opts->scenario.add_to(*cmd, "cobem2019-1khz-noisy");
  const std::vector<std::string> kinds = controller_names();
  cmd->add_option("--controllers", opts->controllers,
                  "comma-separated, of " + join_names(std::vector<std::string_view>(kinds.begin(), kinds.end())) +
                      " (default: all of them)")
      ->delimiter(',');
  cmd->add_option("--controller-config", opts->controller_configs,
                  "KIND=FILE: run KIND with FILE's controller (e.g. tune's output), on the study's plant (repeatable)");
  cmd->add_option("--draws", opts->draws,
                  "Monte Carlo plants per point and controller (+-20 %, as tune's mismatch set; 0: none)")
      ->capture_default_str();
  cmd->add_option("--seed", opts->seed, "seed of the Monte Carlo draws")->capture_default_str();
  cmd->add_option("--jobs", opts->jobs, "threads (default: one per core)");
  cmd->add_option("--out", opts->out, "output folder: envelope.csv, envelope.md, envelope.png")->capture_default_str();
  cmd->add_flag("--no-figure", opts->no_figure, "skip the figure");
  cmd->callback([opts, &action] { action = [opts] { return envelope(*opts); }; });
}

}  // namespace ehagp::cli
