// `ehagp excite --out U.csv`: the voltage of an identification experiment (t,u),
// for `simulate --input` or a rig.

#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/ident/excitation.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/errors.hpp"

namespace ehagp::cli {
namespace {

// Without --force, excite holds at most this much and evaluates at most this many sines
// (1e8 sines took 1.7 s of CPU: `excite --duration 100 --rate 1000 --lines 1000`).
constexpr double kExciteMemoryLimitBytes = 1e9;
constexpr double kExciteSineLimit = 1e9;

struct ExciteOptions {
  ExcitationParams params;
  std::string kind = "multisine";
  std::string out;
  double stroke_m = 0.2;
  bool force = false;
};

// ConfigError, before any work, when the excitation would hold or compute more than the limits.
void check_excitation_cost(const ExcitationParams& p, bool force) {
  const ExcitationCost c = excitation_cost(p);
  if (force) return;
  char buf[320];
  if (c.memory_bytes > kExciteMemoryLimitBytes) {
    std::snprintf(buf, sizeof buf, "excite: %.3g samples (--duration x --rate) would hold about %.3g GB in memory, "
                  "above the %.3g GB limit", c.samples, c.memory_bytes / 1e9, kExciteMemoryLimitBytes / 1e9);
  } else if (c.sines > kExciteSineLimit) {
    std::snprintf(buf, sizeof buf, "excite: %.3g samples x %d lines would evaluate %.3g sines, above the limit of "
                  "%.3g (about 17 s of CPU)", c.samples, p.lines, c.sines, kExciteSineLimit);
  } else {
    return;
  }
  throw ConfigError(std::string(buf) + ": shorten --duration, lower --rate or --lines, or pass --force");
}

int excite(ExciteOptions o) {
  o.params.kind = parse_mode<ExcitationKind>("--kind", o.kind);
  if (!(o.stroke_m > 0.0)) throw std::invalid_argument("--stroke must be > 0 m");
  o.params.validate();
  check_excitation_cost(o.params, o.force);
  const std::vector<VoltageSample> u = excitation(o.params);
  AtomicFile out(o.out);
  std::ostream& os = out.stream();
  os << "t,u\n";
  for (const VoltageSample& s : u) os << shortest_double(s.t) << ',' << shortest_double(s.u) << '\n';
  out.commit();
  // The hold that reaches the excitation's amplitude a quarter stroke from the held position.
  const double hold = o.params.amplitude_V / (0.25 * o.stroke_m);
  std::cerr << "excite: wrote " << u.size() << " rows to " << o.out << "; play it inside a weak position loop, e.g. "
            << "`ehagp simulate --input " << o.out << " --hold-gain " << shortest_double(hold) << " ...`\n";
  return kExitOk;
}

}  // namespace

void add_excite_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ExciteOptions>();
  ExcitationParams& p = opts->params;
  CLI::App* cmd = app.add_subcommand("excite", "write the voltage of an identification experiment (t,u CSV)");
  cmd->add_option("--out", opts->out, "CSV to write: t,u (s, V)")->required();
  cmd->add_option("--kind", opts->kind, mode_list<ExcitationKind>() + ": log sweep, or random-phase log-spaced lines")
      ->capture_default_str();
  cmd->add_option("--amplitude", p.amplitude_V, "peak voltage, V (beyond the dead zone)")->capture_default_str();
  cmd->add_option("--f-min", p.f_min_hz, "lowest frequency, Hz")->capture_default_str();
  cmd->add_option("--f-max", p.f_max_hz, "highest frequency, Hz (above the hydraulic mode)")->capture_default_str();
  cmd->add_option("--duration", p.duration_s, "length, s")->capture_default_str();
  cmd->add_option("--rate", p.rate_hz, "samples per second, Hz")->capture_default_str();
  cmd->add_option("--u-max", p.u_max_V, "voltage limit, V: the signal is clipped to +-u-max")->capture_default_str();
  cmd->add_option("--fade", p.fade_s, "cosine fade in and out, s")->capture_default_str();
  cmd->add_option("--lines", p.lines, "multisine: number of frequency lines")->capture_default_str();
  cmd->add_option("--seed", p.seed, "multisine: phase seed")->capture_default_str();
  cmd->add_option("--stroke", opts->stroke_m, "usable stroke, m: sets the --hold-gain suggested for simulate")
      ->capture_default_str();
  cmd->add_flag("--force", opts->force, "run even when estimated above 1 GB of memory or 1e9 sine evaluations");
  cmd->callback([opts, &action] { action = [opts] { return excite(*opts); }; });
}

}  // namespace ehagp::cli
