// `ehagp reproduce`: compare on the paper's literal scenario and on the tuned
// one, and write DIR/report.md saying what reproduces and what does not.

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "ehagp/common/markdown_cell.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/envelope_check.hpp"
#include "experiment.hpp"
#include "figure_flags.hpp"
#include "interrupt.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;
namespace {

struct ReproduceOptions {
  std::string out = "out/reproduce";
  bool no_figures = false;
  bool pdf = false;
};

// The paper's comparison: the sliding-mode kinds of the controller table (smc, smc-gp, smc-oracle).
std::vector<std::string> paper_kinds() {
  std::vector<std::string> out;
  for (const ControllerKind& k : controller_kinds()) {
    if (k.sliding_mode) out.emplace_back(k.name);
  }
  return out;
}

// The run of the sliding-mode kind with that compensator (Metrics::controller holds the kind's name).
const Metrics& find(const std::vector<Metrics>& runs, CompensatorKind compensator) {
  for (const ControllerKind& k : controller_kinds()) {
    if (!k.sliding_mode || k.compensator != compensator) continue;
    for (const Metrics& m : runs) {
      if (m.controller == k.name) return m;
    }
  }
  throw std::logic_error("no run of the sliding-mode kind with compensator " + std::string(mode_name(compensator)));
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

// One warning per run whose plant left the valid range of the orifice law
// (eq. 2: Ps - sgn(xv) PL < 0, the square root clamped at 0): its numbers
// hold for the clamped model, not for a real valve. Each line is
// prefix + "scenario / controller: " + the warning; empty when no run clamped.
std::string sqrt_clamp_warnings(const std::vector<Metrics>& runs, const std::string& prefix, bool markdown) {
  std::string out;
  for (const Metrics& m : runs) {
    if (m.sqrt_clamps == 0) continue;
    out += prefix + (markdown ? markdown_cell(m.scenario) + " / " + markdown_cell(m.controller)
                              : m.scenario + " / " + m.controller) +
           ": " + std::to_string(m.sqrt_clamps) +
           " plant evaluations had Ps - sgn(xv) PL < 0, where the square root of eq. (2) was clamped at 0; "
           "this run's numbers hold for the clamped model only.\n";
  }
  return out;
}

std::string literal_section(const Scenario& s, const std::vector<Metrics>& runs) {
  const DerivedQuantities q = derived_quantities(s.plant);
  std::ostringstream os;
  os << "## The literal scenario `" << s.name << "`\n\n";
  for (const Metrics& m : runs) {
    os << "- " << m.controller << ": ";
    if (m.diverged) {
      os << "**diverged** at t = " << fixed(m.diverged_time_s, 2) << " s (" << m.diverged_reason << ")";
    } else {
      os << "completed, RMS error " << significant(1e3 * m.rms_error_m, 4) << " mm, max |u| "
         << significant(m.max_abs_u_V, 4) << " V, total variation of u " << significant(m.total_variation_u_V, 4) << " V";
    }
    os << "\n";
  }
  os << "\nWhy: the true input gain of this plant at rest is b = " << fixed(q.b_at_rest_left, 0)
     << " m/(s^3 V) left of the dead zone and " << fixed(q.b_at_rest_right, 0)
     << " right of it (eq. 3), while the printed controller uses b_hat = " << significant(s.controller.smc.b_hat, 6)
     << ". Every feedback term of eq. (12) is divided by b_hat, so the loop gain is about "
     << fixed(0.5 * (q.b_at_rest_left + q.b_at_rest_right) / s.controller.smc.b_hat, 0)
     << " times what the gains suggest; sampled at " << significant(s.simulation.control_rate_hz, 6)
     << " Hz, the boundary-layer gain kappa/phi and the lambda terms are far beyond 1/Tc, and the loop "
        "chatters or diverges. The hydraulic mode sits at "
     << fixed(q.omega_h_hz, 1) << " Hz, above the " << significant(s.simulation.control_rate_hz / 2.0, 6)
     << " Hz Nyquist limit of the controller, so it cannot be damped by feedback at this rate.\n\n";
  return os.str();
}

// The actuator's envelope (docs/envelope.md) and the paper's reference against it.
std::string envelope_section(const Scenario& s) {
  const EnvelopeCheck c = check_reference(s);
  const Envelope& e = c.envelope;
  const DerivedQuantities q = derived_quantities(s.plant, e.u_max_V);
  std::ostringstream os;
  os << "## The actuator's envelope\n\n"
     << "What the plant can do with a +-" << significant(e.u_max_V, 3) << " V amplifier"
     << (c.limit_assumed ? " (the scenario sets no limit, `controller.u_max_V = 0`: a real amplifier's is assumed)" : "")
     << ", from eqs. (2)-(4) (`ehagp params`): v_max = " << significant(1e3 * e.v_max_extend_m_s, 3)
     << " mm/s extending, " << significant(1e3 * e.v_max_retract_m_s, 3) << " mm/s retracting (steady no-load "
     << "velocity at +-u_max), a_max = Ps Ap / M = " << significant(e.a_max_m_s2, 3) << " m/s^2, omega_h = "
     << fixed(q.omega_h_hz, 1) << " Hz, zeta_h = " << significant(q.zeta_h, 3)
     << ". A cosine x_d = A (1 - cos 2 pi f t) is feasible for A <= min v_max / (2 pi f):\n\n| f (Hz) |";
  for (const EnvelopeFrequency& f : kEnvelopeFrequencies) os << " " << significant(f.hz, 3) << " |";
  os << "\n|---|";
  for (std::size_t i = 0; i < kEnvelopeFrequencies.size(); ++i) os << "---:|";
  os << "\n| A_max (mm) |";
  for (const double a : e.cosine_amplitude_max_m) os << " " << significant(1e3 * a, 3) << " |";
  os << "\n\nThe paper's reference asks " << significant(1e3 * c.demand.peak_speed_extend_m_s, 3) << " mm/s: "
     << significant(c.ratio, 3) << "x the envelope"
     << (c.ratio > 1.0 ? "; a real rig would saturate (`reference_envelope_ratio` in metrics.json)" : "")
     << ".\n\n";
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
     << significant(1e3 * gp.rms_error_m, 4) << " mm with the GP against " << significant(1e3 * smc.rms_error_m, 4)
     << " mm without (" << fixed(smc.rms_error_m / gp.rms_error_m, 2) << "× lower).\n";
  const bool more_effort = gp.rms_u_V > smc.rms_u_V;
  os << "2. *The GP increases the control effort* (Fig. 2b): " << (more_effort ? "**reproduced**" : "**not reproduced**")
     << " — RMS u " << significant(gp.rms_u_V, 4) << " V with the GP against " << significant(smc.rms_u_V, 4)
     << " V; total variation " << significant(gp.total_variation_u_V, 4) << " V against "
     << significant(smc.total_variation_u_V, 4) << " V.\n";
  os << "3. *An excellent estimate of the disturbance* (Fig. 3b): RMS of d_hat - d = "
     << significant(gp.rms_disturbance_error, 4) << " m/s^3 (plain SMC's d_hat = 0 gives "
     << significant(smc.rms_disturbance_error, 4) << ", the RMS of d itself); the ±2 sigma_d band holds the true d on "
     << fixed(100.0 * gp.two_sigma_coverage, 1) << "% of the ticks (a calibrated band would give about 95%).\n";
  os << "4. Headroom: the oracle compensator (true d at the current state with the held input) reaches "
     << significant(1e3 * oracle.rms_error_m, 4) << " mm RMS, "
     << fixed(gp.rms_error_m / oracle.rms_error_m, 2) << "× better than the s-input GP.\n\n";
  return os.str();
}

int reproduce(const ReproduceOptions& o) {
  const auto& stop = install_interrupt_handler();
  const Scenario literal = builtin_scenario("cobem2019");
  const Scenario tuned = builtin_scenario("cobem2019-tuned");
  std::vector<Metrics> all;
  std::vector<Metrics> literal_runs;
  std::vector<Metrics> tuned_runs;
  std::error_code ignored;
  fs::remove(fs::path(o.out) / "report.md", ignored);  // never left beside the results of another run
  const std::vector<std::string> dirs{(fs::path(o.out) / literal.name).string(), (fs::path(o.out) / tuned.name).string()};
  // Both scenarios' figures by one Python process (one start of matplotlib), started before the runs so that it loads
  // while they compute; a run that fails or is stopped ends it unasked, drawing nothing (experiment.hpp).
  const std::unique_ptr<StartedFigureScript> script = start_figures(dirs, figure_formats(o.no_figures, o.pdf), stop);
  for (const Scenario* s : {&literal, &tuned}) {
    warn_outside_envelope(*s, std::cerr);
    const std::size_t dir = s == &literal ? 0 : 1;
    CompareResult r =
        compare_to_dir(*s, dirs[dir], stop, Figures::kNone, std::cerr, {}, paper_kinds(), {script.get(), dir});
    (s == &literal ? literal_runs : tuned_runs) = r.runs;
    all.insert(all.end(), r.runs.begin(), r.runs.end());
  }
  const FigureResult figures =
      !script || stop.load() ? FigureResult::kNotAsked : draw_started_figures(*script, dirs, std::cerr);
  const bool figures_failed = figures == FigureResult::kFailed;
  if (stop.load()) {
    std::cerr << "reproduce: interrupted; the runs finished so far are in " << o.out << "\n";
    return kExitInterrupted;
  }
  const std::string table = metrics_table(all);
  std::string report_warnings = sqrt_clamp_warnings(all, "- **Warning**: ", true);
  if (!report_warnings.empty()) report_warnings += "\n";
  std::ostringstream report;
  report << "# Reproduction of Baumann, Lima, Bessa (COBEM 2019)\n\n"
         << "Written by `ehagp reproduce --out " << o.out << "`; every number below comes from the logs in this "
         << "folder (`<scenario>/<controller>/log.csv`, `metrics.json`).\n\n"
         << "## Results\n\n" << table << "\nThe columns, as `ehagp schema --json` lists them:\n\n"
         << metrics_table_legend() << "\n" << report_warnings
         << literal_section(literal, literal_runs) << tuned_section(literal, tuned, tuned_runs)
         << envelope_section(literal)
         << "## Figures (scenario `" << tuned.name << "`)\n\n";
  for (const std::string& f : figure_stems()) report << "![" << f << "](" << tuned.name << "/" << f << ".png)\n";
  report << "\nThe same figures for the literal scenario are in `" << literal.name << "/`.\n";
  fs::create_directories(o.out);
  write_file_atomically((fs::path(o.out) / "report.md").string(), report.str());
  std::cout << table;
  warn_flagged_runs(all, std::cerr);
  std::cerr << sqrt_clamp_warnings(all, "reproduce: warning: ", false) << "reproduce: wrote " << o.out << "/report.md\n";
  return figures_failed ? kExitFailure : kExitOk;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", "the paper's comparison on cobem2019 and cobem2019-tuned, with report.md");
  cmd->add_option("--out", opts->out, "output folder")->capture_default_str();
  add_figure_flags(*cmd, opts->no_figures, opts->pdf);
  cmd->callback([opts, &action] { action = [opts] { return reproduce(*opts); }; });
}

}  // namespace ehagp::cli
