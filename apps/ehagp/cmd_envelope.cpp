// `ehagp envelope`: the envelope study (issue 22, docs/envelope.md). A sweep
// spec's grid is a Cartesian product of fixed values; this grid's amplitudes
// follow the plant's envelope A_max(f) and its durations the frequency, so it
// is a command: every point of envelope_grid() for every controller of the
// controller table, in parallel, into DIR/envelope.csv and DIR/envelope.md,
// and the tracking Bode plot DIR/envelope.png (tools/plot_envelope.py).

#include <atomic>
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
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/envelope_check.hpp"
#include "ehagp/scenario/envelope_grid.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/run_status.hpp"
#include "ehagp/sweep/csv.hpp"
#include "figure_script.hpp"
#include "interrupt.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;
namespace {

struct EnvelopeOptions {
  ScenarioOptions scenario;
  std::vector<std::string> controllers;  // empty: every controller
  unsigned jobs = 0;
  std::string out = "out/envelope";
  bool no_figure = false;
};

struct Cell {
  const EnvelopePoint* point = nullptr;
  std::string controller;
  Metrics metrics;
  bool done = false;
};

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
                              "reference_envelope_ratio"});
  for (const Cell& c : cells) {
    if (!c.done) continue;
    const EnvelopePoint& p = *c.point;
    const Metrics& m = c.metrics;
    out += csv_line({p.label, p.step ? "step" : "cosine", number(p.frequency_hz), number(p.fraction),
                     number(p.amplitude_m), number(p.amplitude_max_m), number(p.duration_s), c.controller, m.status,
                     number(m.rms_error_second_half_m), number(relative_error(c)), number(m.rms_error_m),
                     number(m.max_abs_u_V), number(m.tv_u_V_per_s), number(m.saturated_share),
                     number(m.reference_envelope_ratio)});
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
  const std::vector<std::string> controllers = o.controllers.empty() ? controller_names() : o.controllers;
  const EnvelopeCheck check = check_reference(base);
  const std::vector<EnvelopePoint> grid = envelope_grid(check.envelope);
  std::vector<Cell> cells;
  for (const EnvelopePoint& p : grid) {
    for (const std::string& c : controllers) cells.push_back({&p, c, {}, false});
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
      Scenario s = at_envelope_point(base, *c.point);
      select_controller(s, c.controller);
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
  write_file_atomically((fs::path(o.out) / "envelope.csv").string(), csv_text(cells));
  const std::string table = markdown(cells, controllers);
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
  cmd->add_option("--jobs", opts->jobs, "threads (default: one per core)");
  cmd->add_option("--out", opts->out, "output folder: envelope.csv, envelope.md, envelope.png")->capture_default_str();
  cmd->add_flag("--no-figure", opts->no_figure, "skip the figure");
  cmd->callback([opts, &action] { action = [opts] { return envelope(*opts); }; });
}

}  // namespace ehagp::cli
