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

// The knobs of the kind (controller.kind of the scenario tuned). The sliding-mode kinds, in
// this order: observer (omega_o and omega_s together: the bandwidth rule's ratio kept),
// sliding (omega_s alone: the sliding-gain factor), lambda, GP window, GP length scale,
// GP noise. The servo loops (p-ff, pid-ff): the rule's sensitivity peak, the lag corner,
// the integral ratio, the dead-zone blend (a knob whose range is [0, 0] does not move).
// Throws FieldError for an unknown kind.
const std::array<Knob, kKnobCount>& tuning_knobs(const std::string& kind);

using KnobPositions = std::array<int, kKnobCount>;

// 2^(position / 4).
double knob_factor(int position) noexcept;

// first with every knob of its kind's factor applied (the GP window rounded, at least 2;
// the servo lag relative to the rule's corner on first). Allocates (the scenario's vectors).
Scenario apply_knobs(const Scenario& first, const KnobPositions& positions);

}  // namespace ehagp
