// `ehagp simulate --input U.csv --out X.csv`: open-loop replay of a recorded voltage.

#include <iostream>

#include "command.hpp"
#include "ehagp/io/atomic_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/io/voltage_csv.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/open_loop.hpp"
#include "interrupt.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace {

struct SimulateOptions {
  ScenarioOptions scenario;
  std::string input;
  std::string out;
};

int simulate(const SimulateOptions& o) {
  const Scenario s = o.scenario.resolve();
  const EhaPlant plant(s.plant);
  CsvVoltageSource source(o.input);
  AtomicFile out(o.out);
  std::ostream& os = out.stream();
  os << "t,x,xdot,xddot,u,PL,xv\n";
  std::string line;
  OpenLoopSummary summary;
  const auto& stop = install_interrupt_handler();
  try {
    summary = replay_open_loop(plant, s.simulation, source, [&](const OpenLoopRow& r) {
      line.clear();
      for (const double v : {r.t, r.x[0], r.x[1], r.x[2], r.u, r.load_pressure, r.spool}) {
        line += shortest_double(v);
        line += ',';
      }
      line.back() = '\n';
      os << line;
    }, &stop);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(o.input + ": " + e.what());
  }
  out.commit();  // interrupted too: every row written is a finished plant step
  std::cerr << "simulate: " << (summary.interrupted ? "interrupted; " : "") << "wrote " << summary.rows
            << " rows to " << o.out;
  if (summary.sqrt_clamps > 0) {
    std::cerr << " (" << summary.sqrt_clamps
              << " evaluations had Ps - sgn(xv) PL < 0: the square root was clamped at 0)";
  }
  std::cerr << "\n";
  return summary.interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "open-loop replay of a recorded voltage through the plant");
  opts->scenario.add_to(*cmd, "cobem2019");
  cmd->add_option("--input", opts->input, "CSV with header t,u (s, V); u held from each row to the next")->required();
  cmd->add_option("--out", opts->out, "CSV to write: t,x,xdot,xddot,u,PL,xv, one row per plant step")->required();
  cmd->callback([opts, &action] { action = [opts] { return simulate(*opts); }; });
}

}  // namespace ehagp::cli
