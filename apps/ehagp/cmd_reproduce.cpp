// `ehagp reproduce`: compare on the paper's literal scenario and on the tuned
// one, and write DIR/report.md saying what reproduces and what does not.

#include <filesystem>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "ehagp/io/atomic_file.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "experiment.hpp"
#include "interrupt.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;
namespace {

struct ReproduceOptions {
  std::string out = "out/reproduce";
  bool no_figures = false;
};

// The run of the controller with that compensator (Metrics::controller holds its name in controller_table()).
const Metrics& find(const std::vector<Metrics>& runs, CompensatorKind compensator) {
  const std::string_view name = name_in(controller_table(), compensator);
  for (const Metrics& m : runs) {
    if (m.controller == name) return m;
  }
  throw std::logic_error("no run of controller " + std::string(name));
}

// The value text of a dumped line "key = value   # doc".
std::string dumped_value(const std::string& line) {
  const std::size_t b = line.find(" = ") + 3;
  const std::size_t e = line.find_last_not_of(' ', line.find(" # ") == std::string::npos ? line.size() : line.find(" # "));
  return line.substr(b, e + 1 - b);
}

// Fields of the tuned scenario whose dumped value differs from the literal one's.
std::string scenario_changes(const Scenario& literal, const Scenario& tuned) {
  std::istringstream a(dump_scenario_toml(literal));
  std::istringstream b(dump_scenario_toml(tuned));
  std::string la, lb, section, out;
  while (std::getline(a, la) && std::getline(b, lb)) {
    if (!lb.empty() && lb.front() == '[') section = lb.substr(1, lb.size() - 2);
    if (la == lb || section == "scenario") continue;
    out += "- `" + section + "." + lb.substr(0, lb.find(" = ")) + "`: " + dumped_value(la) + " → " +
           dumped_value(lb) + "\n";
  }
  return out;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string literal_section(const Scenario& s, const std::vector<Metrics>& runs) {
  const DerivedQuantities q = derived_quantities(s.plant);
  std::ostringstream os;
  os << "## The literal scenario `" << s.name << "`\n\n";
  for (const Metrics& m : runs) {
    os << "- " << m.controller << ": ";
    if (m.diverged) {
      os << "**diverged** at t = " << fmt("%.2f", m.diverged_time_s) << " s (" << m.diverged_reason << ")";
    } else {
      os << "completed, RMS error " << fmt("%.4g", 1e3 * m.rms_error_m) << " mm, max |u| "
         << fmt("%.4g", m.max_abs_u_V) << " V, total variation of u " << fmt("%.4g", m.total_variation_u_V) << " V";
    }
    os << "\n";
  }
  os << "\nWhy: the true input gain of this plant at rest is b = " << fmt("%.0f", q.b_at_rest_left)
     << " m/(s^3 V) left of the dead zone and " << fmt("%.0f", q.b_at_rest_right)
     << " right of it (eq. 3), while the printed controller uses b_hat = " << fmt("%g", s.controller.smc.b_hat)
     << ". Every feedback term of eq. (12) is divided by b_hat, so the loop gain is about "
     << fmt("%.0f", 0.5 * (q.b_at_rest_left + q.b_at_rest_right) / s.controller.smc.b_hat)
     << " times what the gains suggest; sampled at " << fmt("%g", s.simulation.control_rate_hz)
     << " Hz, the boundary-layer gain kappa/phi and the lambda terms are far beyond 1/Tc, and the loop "
        "chatters or diverges. The hydraulic mode sits at "
     << fmt("%.1f", q.omega_h_hz) << " Hz, above the " << fmt("%g", s.simulation.control_rate_hz / 2.0)
     << " Hz Nyquist limit of the controller, so it cannot be damped by feedback at this rate.\n\n";
  return os.str();
}

std::string tuned_section(const Scenario& literal, const Scenario& s, const std::vector<Metrics>& runs) {
  const Metrics& smc = find(runs, CompensatorKind::kNone);
  const Metrics& gp = find(runs, CompensatorKind::kGp);
  const Metrics& oracle = find(runs, CompensatorKind::kOracle);
  std::ostringstream os;
  os << "## The tuned scenario `" << s.name << "`\n\n";
  os << "Changes from the printed parameters (each justified in docs/reproduction.md):\n\n"
     << scenario_changes(literal, s) << "\n";
  os << "What the paper claims, checked on this run:\n\n";
  const bool tracks = !gp.diverged && !smc.diverged && gp.rms_error_m < smc.rms_error_m;
  os << "1. *SMC+GPR tracks better than SMC* (Figs. 2a, 3a): "
     << (tracks ? "**reproduced**" : "**not reproduced**") << " — RMS error "
     << fmt("%.4g", 1e3 * gp.rms_error_m) << " mm with the GP against " << fmt("%.4g", 1e3 * smc.rms_error_m)
     << " mm without (" << fmt("%.2f", smc.rms_error_m / gp.rms_error_m) << "× lower).\n";
  const bool more_effort = gp.rms_u_V > smc.rms_u_V;
  os << "2. *The GP increases the control effort* (Fig. 2b): " << (more_effort ? "**reproduced**" : "**not reproduced**")
     << " — RMS u " << fmt("%.4g", gp.rms_u_V) << " V with the GP against " << fmt("%.4g", smc.rms_u_V)
     << " V; total variation " << fmt("%.4g", gp.total_variation_u_V) << " V against "
     << fmt("%.4g", smc.total_variation_u_V) << " V.\n";
  os << "3. *An excellent estimate of the disturbance* (Fig. 3b): RMS of d_hat - d = "
     << fmt("%.4g", gp.rms_disturbance_error) << " m/s^3 (plain SMC's d_hat = 0 gives "
     << fmt("%.4g", smc.rms_disturbance_error) << ", the RMS of d itself); the ±2 sigma_d band holds the true d on "
     << fmt("%.1f", 100.0 * gp.two_sigma_coverage) << "% of the ticks (a calibrated band would give about 95%).\n";
  os << "4. Headroom: the oracle compensator (true d at the current state with the held input) reaches "
     << fmt("%.4g", 1e3 * oracle.rms_error_m) << " mm RMS, "
     << fmt("%.2f", gp.rms_error_m / oracle.rms_error_m) << "× better than the s-input GP.\n\n";
  return os.str();
}

int reproduce(const ReproduceOptions& o) {
  const auto& stop = install_interrupt_handler();
  const Scenario literal = builtin_scenario("cobem2019");
  const Scenario tuned = builtin_scenario("cobem2019-tuned");
  std::vector<Metrics> all;
  std::vector<Metrics> literal_runs;
  std::vector<Metrics> tuned_runs;
  for (const Scenario* s : {&literal, &tuned}) {
    std::vector<Metrics> runs = compare_to_dir(*s, (fs::path(o.out) / s->name).string(), stop, !o.no_figures, std::cerr);
    (s == &literal ? literal_runs : tuned_runs) = runs;
    all.insert(all.end(), runs.begin(), runs.end());
  }
  if (stop.load()) {
    std::cerr << "reproduce: interrupted; the runs finished so far are in " << o.out << "\n";
    return kExitInterrupted;
  }
  const std::string table = metrics_table(all);
  std::ostringstream report;
  report << "# Reproduction of Baumann, Lima, Bessa (COBEM 2019)\n\n"
         << "Written by `ehagp reproduce --out " << o.out << "`; every number below comes from the logs in this "
         << "folder (`<scenario>/<controller>/log.csv`, `metrics.json`).\n\n"
         << "## Results\n\n" << table << "\n"
         << literal_section(literal, literal_runs) << tuned_section(literal, tuned, tuned_runs)
         << "## Figures (scenario `" << tuned.name << "`)\n\n";
  for (const char* f : {"fig2a_tracking", "fig2b_control", "fig3a_error", "fig3b_disturbance"}) {
    report << "![" << f << "](" << tuned.name << "/" << f << ".png)\n";
  }
  report << "\nThe same figures for the literal scenario are in `" << literal.name << "/`.\n";
  fs::create_directories(o.out);
  write_file_atomically((fs::path(o.out) / "report.md").string(), report.str());
  std::cout << table;
  std::cerr << "reproduce: wrote " << o.out << "/report.md\n";
  return kExitOk;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", "the paper's comparison on cobem2019 and cobem2019-tuned, with report.md");
  cmd->add_option("--out", opts->out, "output folder")->capture_default_str();
  cmd->add_flag("--no-figures", opts->no_figures, "skip the figures");
  cmd->callback([opts, &action] { action = [opts] { return reproduce(*opts); }; });
}

}  // namespace ehagp::cli
