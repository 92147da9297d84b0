#pragma once
// The constant kappa of plain SMC (compensator = none) in a tuned scenario, so
// that `--controller smc` on the tuned file is a fair baseline (cobem2019-tuned's
// fourth hand change, "the best constant kappa", done by measurement): on the
// identified plant, the lowest RMS error among kPlainKappas whose total variation
// of u is at most tv_limit_V (a plain SMC that tracks by chattering is not a
// baseline); if none is, the one with the least total variation.

#include <array>
#include <atomic>

#include "ehagp/tune/robust_cost.hpp"

namespace ehagp {

inline constexpr std::array<double, 7> kPlainKappas{1e2, 3e2, 1e3, 3e3, 1e4, 3e4, 1e5};

struct PlainGain {
  double kappa = 0.0;
  CandidateCost cost;  // its run on the identified plant
};

// set.draws is ignored (one run each on the candidate's plant). Throws as evaluate_candidate.
PlainGain choose_plain_kappa(const Scenario& tuned, const MismatchSet& set, double tv_limit_V,
                             const std::atomic<bool>* stop);

}  // namespace ehagp
