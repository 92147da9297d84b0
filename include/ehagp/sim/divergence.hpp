#pragma once
// The divergence bounds ([divergence]) checked on a state, a control and a
// tracking error: shared by the closed loop and the open-loop replay, so
// `simulate` stops where `run` would.

#include <string>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/sim/simulation_params.hpp"

namespace ehagp {

// Empty while x and u are finite and inside the bounds, else why not
// (e.g. "|x| = 3.2 m > divergence.max_abs_position_m = 2"). Formats nothing
// (allocates nothing) unless a bound is crossed.
std::string divergence_reason(const State& x, double u, const DivergenceBounds& b);

// Empty while |e| <= bound (the tracking bound of DivergenceBounds::error_bound_m), else why not.
std::string tracking_error_reason(double e, double bound_m, const DivergenceBounds& b);

}  // namespace ehagp
