// `ehagp simulate --input U.csv --out X.csv`: open-loop replay of a recorded voltage.

#include <sys/stat.h>

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/file_roles.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/voltage_csv.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/open_loop.hpp"
#include "interrupt.hpp"
#include "output_size.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;
namespace {

struct SimulateOptions {
  ScenarioOptions scenario;
  std::string input;
  std::string out;
  double hold_gain_V_m = 0.0;
  double hold_position_m = 0.0;
  bool force = false;
};

// Reads a regular voltage file through once, so that a bad row is reported
// (exit 2) before any output exists; returns its time span in s, 0 for a FIFO
// or device, which cannot be read twice (its rows are checked as they stream).
double checked_time_span(const std::string& input) {
  struct stat st {};
  if (::stat(input.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return 0.0;
  CsvVoltageSource scan(input);
  VoltageSample first;
  VoltageSample s;
  if (!scan.next(first)) return 0.0;  // replay_open_loop says "no data rows"
  double last = first.t;
  while (scan.next(s)) last = s.t;
  return last - first.t;
}

int simulate(const SimulateOptions& o) {
  const Scenario s = o.scenario.resolve();
  s.simulation.validate();
  const EhaPlant plant(s.plant);
  if (o.out.empty()) throw InputError("--out is empty: give the CSV file to write");
  std::vector<RolePath> inputs = o.scenario.inputs(s);
  inputs.push_back({o.input, "--input"});
  refuse_outputs_over_inputs({{o.out, "--out"}}, inputs);
  const double span = checked_time_span(o.input);
  check_output_size(span * s.simulation.sim_rate_hz + 1.0, kSimulateRowBytes, o.force,
                    "--out " + o.out + " (" + o.input + " at simulation.sim_rate_hz)");
  CsvVoltageSource source(o.input);
  const fs::path parent = fs::path(o.out).parent_path();
  if (!parent.empty()) fs::create_directories(parent);  // like `run --out DIR`
  AtomicFile out(o.out);
  std::ostream& os = out.stream();
  os << "t,x,xdot,xddot,u,PL,xv,y\n";
  OpenLoopOptions options;
  options.sensor = s.sensor;
  options.hold_gain_V_m = o.hold_gain_V_m;
  options.hold_position_m = o.hold_position_m;
  std::string line;
  OpenLoopSummary summary;
  const auto& stop = install_interrupt_handler();
  try {
    summary = replay_open_loop(plant, s.simulation, source, [&](const OpenLoopRow& r) {
      line.clear();
      for (const double v : {r.t, r.x[0], r.x[1], r.x[2], r.u, r.load_pressure, r.spool, r.y}) {
        line += shortest_double(v);
        line += ',';
      }
      line.back() = '\n';
      os << line;
    }, &stop, options);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(o.input + ": " + e.what());
  }
  out.commit();  // interrupted or diverged too: every row written is a finished plant step
  std::cerr << "simulate: " << (summary.interrupted ? "interrupted; " : "") << "wrote " << summary.rows
            << " rows to " << o.out;
  if (summary.sqrt_clamps > 0) {
    std::cerr << " (" << summary.sqrt_clamps
              << " evaluations had Ps - sgn(xv) PL < 0: the square root was clamped at 0)";
  }
  std::cerr << "\n";
  if (summary.diverged) {
    std::cerr << "simulate: diverged at t = " << summary.diverged_time_s << " s: " << summary.diverged_reason
              << " (the last row written is that step)\n";
    return kExitDiverged;
  }
  return summary.interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "open-loop replay of a recorded voltage through the plant");
  opts->scenario.add_to(*cmd, "cobem2019");
  cmd->add_option("--input", opts->input, "CSV with header t,u (s, V); u held from each row to the next")->required();
  cmd->add_option("--out", opts->out,
                  "CSV to write: t,x,xdot,xddot,u,PL,xv,y, one row per plant step (y: the [sensor]'s measurement; "
                  "its folder is created)")
      ->required();
  cmd->add_option("--hold-gain", opts->hold_gain_V_m,
                  "V/m, >= 0: add the weak P loop u -= gain (y - hold-position) that keeps the rod in its stroke "
                  "during an identification experiment (docs/identify.md); 0 = open loop")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--hold-position", opts->hold_position_m, "m, the position the hold keeps (default 0)");
  add_force_flag(*cmd, opts->force);
  cmd->callback([opts, &action] { action = [opts] { return simulate(*opts); }; });
}

}  // namespace ehagp::cli
