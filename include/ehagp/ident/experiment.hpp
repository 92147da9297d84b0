#pragma once
// A recorded identification experiment: t, u, y at a constant sample interval
// (the controller rate or faster), open loop or inside a loop, and the checks
// that it can identify anything.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ehagp {

// A log that cannot identify the plant (the CLI exits with 2).
class IdentificationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Experiment {
  std::vector<double> t;  // s, strictly increasing, constant step
  std::vector<double> u;  // V, the applied voltage, held from each row to the next
  std::vector<double> y;  // m, the measured position

  std::size_t rows() const { return t.size(); }
  double sample_interval() const { return (t.back() - t.front()) / static_cast<double>(rows() - 1); }
};

inline constexpr std::size_t kMinExperimentRows = 1000;
inline constexpr double kMinExperimentDuration_s = 5.0;
// Largest |u| of a log, V: servo-valve amplifiers take about +-10 V; a log in mV or
// DAC counts is far above (and would make the dead-zone grid unbounded).
inline constexpr double kMaxExperimentVoltage_V = 20.0;

// Throws IdentificationError naming what is wrong and what is needed: columns
// of different lengths, a non-finite value, fewer than kMinExperimentRows rows
// or kMinExperimentDuration_s seconds (too short), a time that does not
// increase or a step that is not constant (within 1e-3), u without variation
// (no excitation), |u| above kMaxExperimentVoltage_V (the message names the
// likely unit error: mV, DAC counts), y that does not move, u sitting at its extreme values in
// more than 2% of the rows (saturated). Source names the log in messages.
void check_identifiable(const Experiment& e, const std::string& source);

}  // namespace ehagp
