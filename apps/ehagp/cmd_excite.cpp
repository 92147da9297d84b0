// `ehagp excite --out U.csv`: the voltage of an identification experiment (t,u),
// for `simulate --input` or a rig.

#include <iostream>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/ident/excitation.hpp"
#include "ehagp/record/atomic_file.hpp"

namespace ehagp::cli {
namespace {

struct ExciteOptions {
  ExcitationParams params;
  std::string kind = "multisine";
  std::string out;
  double stroke_m = 0.2;
};

int excite(ExciteOptions o) {
  o.params.kind = parse_mode<ExcitationKind>("--kind", o.kind);
  if (!(o.stroke_m > 0.0)) throw std::invalid_argument("--stroke must be > 0 m");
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
  cmd->callback([opts, &action] { action = [opts] { return excite(*opts); }; });
}

}  // namespace ehagp::cli
