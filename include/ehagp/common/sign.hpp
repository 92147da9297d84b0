#pragma once
// sgn(x) of eq. (3): +1, -1, or 0 at 0 (and for NaN). The one definition used by Levant's differentiator
// (Levant 2003), the valve prior's edge signs and the dead-zone inverse's reference branch.

namespace ehagp {

constexpr double sign_of(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace ehagp
