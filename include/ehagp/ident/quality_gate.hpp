#pragma once
// The quality gate between `ehagp identify` and `ehagp tune` (docs/identify.md,
// "The quality gate"): six figures of an identification, each with a
// documented threshold. identify prints them, warns about each one that fails
// and writes them into plant.toml's [identified] (under the keys below); tune
// reads them back and refuses a plant that fails unless --force.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "ehagp/ident/experiment.hpp"
#include "ehagp/ident/output_error_fit.hpp"

namespace ehagp {

struct QualityCheck {
  const char* key;    // in plant.toml's [identified]
  const char* what;   // the figure, with its unit
  bool at_least;      // passes when figure >= threshold (else when figure <= threshold)
  double threshold;
  const char* remedy;  // what usually helps
};

// The one list of checks (docs/identify.md's table is this list).
inline constexpr std::array<QualityCheck, 6> kQualityChecks{{
    {"gate_vaf_percent", "VAF of the simulated position on the validation part, %", true, 90.0,
     "the model does not explain the log: check --known, the units of u and y, and the y column"},
    {"gate_ci95_relative", "largest 95% CI half-width of a1, a2, b_left, b_right relative to the estimate", false, 0.25,
     "the log does not determine the model: a longer log, more excitation or a faster sample rate"},
    {"gate_edge_ci95_V", "largest 95% CI half-width of the dead-zone edges, V", false, 0.05,
     "the dead zone is not seen: an amplitude well beyond both edges"},
    {"gate_rate_per_omega_h", "sample rate / hydraulic natural frequency (omega_h_hz)", true, 4.0,
     "sample at least 4x the hydraulic mode (2x is Nyquist): record at 500 Hz or more"},
    {"gate_excitation_share", "smaller share of the rows with u beyond a dead-zone edge (left or right)", true, 0.01,
     "u must open the valve to both sides: a larger or more symmetric excitation"},
    {"gate_u_velocity_correlation", "correlation of u with the velocity of y (5 ms central difference)", true, 0.1,
     "y does not follow u: check that u and y belong to the same experiment (the y column, the sign)"},
}};
inline constexpr std::size_t kQualityCheckCount = kQualityChecks.size();

using QualityFigures = std::array<double, kQualityCheckCount>;  // in the order of kQualityChecks

// The figures of a finished fit of e (non-finite figures fail their check). Allocation-free.
QualityFigures quality_figures(const Experiment& e, const OutputErrorFit& fit);

// One line per failed check: "gate_vaf_percent = -9351, below 90 (VAF ...): remedy". Empty when all pass.
std::vector<std::string> quality_failures(const QualityFigures& figures);

}  // namespace ehagp
