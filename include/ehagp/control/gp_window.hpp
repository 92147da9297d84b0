#pragma once
// A saved GP window: the compensator's training pairs (features, target), oldest
// first, to warm-start a controller (SmcController::warm_start) in a later session.
// The targets are the GP's own (with gp.prior_mean = "held-input" they include the
// prior), so a window is loaded into a controller of the same configuration.
//
// Text format (write_gp_window / read_gp_window), one pair per line, numbers with
// 17 significant digits so a window reads back bit for bit:
//   ehagp-gp-window 1
//   input_dim D
//   pairs N
//   x_1 ... x_D target        (N lines)

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace ehagp {

struct GpWindow {
  std::size_t input_dim = 0;
  std::vector<double> inputs;   // row-major, input_dim values per pair
  std::vector<double> targets;  // one per pair

  std::size_t size() const noexcept { return targets.size(); }
  std::span<const double> input(std::size_t i) const noexcept { return {inputs.data() + i * input_dim, input_dim}; }
};

// Writes the window in the format above. Allocates (the stream's buffers); throws
// std::runtime_error when the stream fails.
void write_gp_window(std::ostream& os, const GpWindow& window);
// Reads a window written by write_gp_window. Throws std::invalid_argument naming
// source, the line and what was expected (a wrong header or version, a count out
// of range, a missing or non-finite number, trailing text). Allocates.
GpWindow read_gp_window(std::istream& is, const std::string& source);

}  // namespace ehagp
