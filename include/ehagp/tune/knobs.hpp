#pragma once
// What `ehagp tune` searches over (docs/tune.md): a few scale factors on the
// first guess, each a power of 2^(1/4) (an integer "position" per knob), so the
// search moves on a lattice in log space and a revisited point is the same point.

#include <array>
#include <string>

#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

struct Knob {
  const char* name;  // as in the report
  const char* what;  // the fields it scales, and why it is there
  int min_position;  // factor 2^(min_position / 4)
  int max_position;
};

inline constexpr int kKnobPositionsPerOctave = 4;
inline constexpr std::size_t kKnobCount = 6;

// In this order: observer (omega_o and omega_s together: the bandwidth rule's ratio
// kept), sliding (omega_s alone: the sliding-gain factor), lambda, GP window,
// GP length scale, GP noise.
const std::array<Knob, kKnobCount>& tuning_knobs() noexcept;

using KnobPositions = std::array<int, kKnobCount>;

// 2^(position / 4).
double knob_factor(int position) noexcept;

// first with every knob's factor applied (the GP window rounded, at least 2).
// Allocates (the scenario's vectors).
Scenario apply_knobs(const Scenario& first, const KnobPositions& positions);

}  // namespace ehagp
