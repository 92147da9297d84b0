#include "ehagp/sim/divergence.hpp"

#include <cmath>
#include <sstream>

namespace ehagp {
namespace {

// The parts streamed into one message, numbers with 6 significant digits.
template <class... Parts>
std::string message(const Parts&... parts) {
  std::ostringstream os;
  os.precision(6);
  (os << ... << parts);
  return os.str();
}

}  // namespace

std::string divergence_reason(const State& x, double u, const DivergenceBounds& b) {
  if (!x.allFinite()) return message("non-finite state [", x[0], ", ", x[1], ", ", x[2], "]");
  if (!std::isfinite(u)) return message("non-finite control u = ", u);
  if (std::abs(x[0]) > b.max_abs_position_m) {
    return message("|x| = ", std::abs(x[0]), " m > divergence.max_abs_position_m = ", b.max_abs_position_m);
  }
  if (std::abs(x[1]) > b.max_abs_velocity_m_s) {
    return message("|x'| = ", std::abs(x[1]), " m/s > divergence.max_abs_velocity_m_s = ", b.max_abs_velocity_m_s);
  }
  if (std::abs(u) > b.max_abs_u_V) return message("|u| = ", std::abs(u), " V > divergence.max_abs_u_V = ", b.max_abs_u_V);
  return {};
}

std::string tracking_error_reason(double e, double bound_m, const DivergenceBounds& b) {
  if (!(std::abs(e) > bound_m)) return {};
  return message("|e| = ", std::abs(e), " m > divergence.max_error_per_range = ", b.max_error_per_range,
                 " x the trajectory's range = ", bound_m, " m");
}

}  // namespace ehagp
