#pragma once
// The voltage of an identification experiment (`ehagp excite`): a log chirp or
// a random-phase multisine over [f_min, f_max], faded in and out, clipped to
// u_max. It carries no position-holding part of its own: open loop, any
// imbalance of the valve (dead-zone and gain asymmetry) integrates into a
// drift, so it is played through the weak P loop of `simulate --hold-gain`
// (docs/identify.md), as a rig runs it inside its position loop.

#include <cstdint>
#include <span>
#include <vector>

#include "ehagp/common/name_table.hpp"
#include "ehagp/sim/open_loop.hpp"

namespace ehagp {

// excite --kind.
enum class ExcitationKind {
  kChirp,      // "chirp": logarithmic sweep f_min -> f_max
  kMultisine,  // "multisine": log-spaced lines with random phases
};
std::span<const Named<ExcitationKind>> mode_names(ExcitationKind) noexcept;

struct ExcitationParams {
  ExcitationKind kind = ExcitationKind::kMultisine;
  double amplitude_V = 3.0;    // peak of the signal, V, > 0 (beyond the dead zone, to see its edges)
  double f_min_hz = 0.5;       // lowest frequency, Hz, > 0
  double f_max_hz = 80.0;      // highest frequency, Hz, > f_min, < rate / 2
  double duration_s = 60.0;    // s, > 0
  double rate_hz = 500.0;      // samples per second, > 0
  double u_max_V = 10.0;       // clip, V, >= amplitude
  double fade_s = 0.5;         // cosine fade in and out, s, >= 0
  int lines = 40;              // multisine: number of log-spaced frequency lines, >= 1
  std::uint64_t seed = 1;      // multisine phases

  // Throws std::invalid_argument naming the option (as --kebab-case), its value and what is allowed.
  void validate() const;
};

// What excitation(p) costs: its samples (duration * rate + 1), the sines it
// evaluates (samples x lines for a multisine, samples for a chirp) and the bytes
// it holds (the result, sizeof(VoltageSample) per sample). Does not validate.
struct ExcitationCost {
  double samples = 0.0;
  double sines = 0.0;
  double memory_bytes = 0.0;
};
ExcitationCost excitation_cost(const ExcitationParams& p);

// Samples at t = k / rate, k = 0 .. duration * rate. Validates. Allocates the
// result and nothing else (excitation_cost(p).memory_bytes).
std::vector<VoltageSample> excitation(const ExcitationParams& p);

}  // namespace ehagp
