#include "ehagp/ident/excitation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "ehagp/common/random.hpp"

namespace ehagp {
namespace {

[[noreturn]] void reject(const char* option, double value, const std::string& allowed) {
  std::ostringstream os;
  os.precision(6);
  os << option << " = " << value << " is not allowed: " << allowed;
  throw std::invalid_argument(os.str());
}

constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr std::array<Named<ExcitationKind>, 2> kKindNames{{
    {"chirp", ExcitationKind::kChirp},
    {"multisine", ExcitationKind::kMultisine},
}};

}  // namespace

std::span<const Named<ExcitationKind>> mode_names(ExcitationKind) noexcept { return kKindNames; }

void ExcitationParams::validate() const {
  if (!(amplitude_V > 0.0 && std::isfinite(amplitude_V))) reject("--amplitude", amplitude_V, "it must be > 0 V");
  if (!(rate_hz > 0.0 && rate_hz <= 1e6)) reject("--rate", rate_hz, "it must be in (0, 1e6] Hz");
  if (!(duration_s > 0.0 && duration_s * rate_hz <= 1e8)) {
    reject("--duration", duration_s, "it must be > 0 s and give at most 1e8 samples at --rate");
  }
  if (!(f_min_hz > 0.0 && std::isfinite(f_min_hz))) reject("--f-min", f_min_hz, "it must be > 0 Hz");
  if (!(f_max_hz > f_min_hz && f_max_hz < 0.5 * rate_hz)) {
    reject("--f-max", f_max_hz, "it must be above --f-min and below half of --rate (Nyquist)");
  }
  if (!(u_max_V >= amplitude_V && std::isfinite(u_max_V))) reject("--u-max", u_max_V, "it must be >= --amplitude");
  if (!(fade_s >= 0.0 && 2.0 * fade_s <= duration_s)) reject("--fade", fade_s, "it must be in [0, duration / 2] s");
  if (lines < 1 || lines > 10000) reject("--lines", lines, "it must be an integer in [1, 10000]");
}

ExcitationCost excitation_cost(const ExcitationParams& p) {
  ExcitationCost c;
  c.samples = std::floor(p.duration_s * p.rate_hz + 1e-9) + 1.0;
  c.sines = c.samples * (p.kind == ExcitationKind::kMultisine ? static_cast<double>(p.lines) : 1.0);
  c.memory_bytes = c.samples * static_cast<double>(sizeof(VoltageSample));
  return c;
}

std::vector<VoltageSample> excitation(const ExcitationParams& p) {
  p.validate();
  const auto n = static_cast<std::size_t>(excitation_cost(p).samples);
  std::vector<VoltageSample> out(n);  // u holds the unscaled signal until the last pass
  for (std::size_t k = 0; k < n; ++k) out[k].t = static_cast<double>(k) / p.rate_hz;

  if (p.kind == ExcitationKind::kChirp) {
    // Log sweep: the instantaneous frequency f_min (f_max/f_min)^(t/T) spends equal time per octave.
    const double ratio = std::log(p.f_max_hz / p.f_min_hz);
    for (VoltageSample& s : out) {
      const double phase = kTwoPi * p.f_min_hz * p.duration_s / ratio * (std::exp(ratio * s.t / p.duration_s) - 1.0);
      s.u = std::sin(phase);
    }
  } else {
    // Log-spaced lines with uniform random phases: an amplitude spread close to Gaussian,
    // so the voltage crosses both dead-zone edges at every level.
    SplitMix64 rng(p.seed);  // common/random: the same phases with every standard library
    std::vector<double> f(static_cast<std::size_t>(p.lines)), ph(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double s = f.size() == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(f.size() - 1);
      f[i] = p.f_min_hz * std::pow(p.f_max_hz / p.f_min_hz, s);
      ph[i] = kTwoPi * rng.uniform_from_zero();
    }
    for (VoltageSample& s : out) {
      double sum = 0.0;
      for (std::size_t i = 0; i < f.size(); ++i) sum += std::sin(kTwoPi * f[i] * s.t + ph[i]);
      s.u = sum;
    }
  }
  double peak = 0.0;
  for (const VoltageSample& s : out) peak = std::max(peak, std::abs(s.u));
  const double scale = peak > 0.0 ? p.amplitude_V / peak : 0.0;
  for (VoltageSample& s : out) {
    double fade = 1.0;
    if (p.fade_s > 0.0) {
      const double edge = std::min(s.t, p.duration_s - s.t) / p.fade_s;
      if (edge < 1.0) fade = 0.5 * (1.0 - std::cos(std::numbers::pi * std::max(edge, 0.0)));
    }
    s.u = std::clamp(scale * fade * s.u, -p.u_max_V, p.u_max_V);
  }
  return out;
}

}  // namespace ehagp
