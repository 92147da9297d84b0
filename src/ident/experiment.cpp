#include "ehagp/ident/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ehagp {
namespace {

template <class... Parts>
[[noreturn]] void reject(const std::string& source, const Parts&... parts) {
  std::ostringstream os;
  os.precision(9);
  os << source << ": ";
  (os << ... << parts);
  throw IdentificationError(os.str());
}

double standard_deviation(const std::vector<double>& v) {
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size()));
}

// Share of the rows within 1e-9 (relative) of the column's extreme values.
double share_at_extremes(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double tol = 1e-9 * std::max({std::abs(*lo), std::abs(*hi), 1.0});
  std::size_t at = 0;
  for (const double x : v) at += (x >= *hi - tol || x <= *lo + tol) ? 1 : 0;
  return static_cast<double>(at) / static_cast<double>(v.size());
}

}  // namespace

void check_identifiable(const Experiment& e, const std::string& source) {
  if (e.u.size() != e.t.size() || e.y.size() != e.t.size()) reject(source, "the columns t, u, y differ in length");
  const std::size_t n = e.rows();
  if (n < kMinExperimentRows) {
    reject(source, "too short: ", n, " rows; identification needs at least ", kMinExperimentRows,
           " rows of t,u,y (run `ehagp excite` for longer)");
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(e.t[k]) || !std::isfinite(e.u[k]) || !std::isfinite(e.y[k])) {
      reject(source, "row ", k + 1, " has a non-finite t, u or y: every value must be a finite number");
    }
    if (k > 0 && !(e.t[k] > e.t[k - 1])) {
      reject(source, "time must increase: row ", k + 1, " has t = ", e.t[k], " s after t = ", e.t[k - 1], " s");
    }
  }
  const double duration = e.t.back() - e.t.front();
  if (duration < kMinExperimentDuration_s) {
    reject(source, "too short: ", duration, " s; identification needs at least ", kMinExperimentDuration_s, " s");
  }
  const auto [ulo, uhi] = std::minmax_element(e.u.begin(), e.u.end());
  const double u_peak = std::max(std::abs(*ulo), std::abs(*uhi));
  if (u_peak > kMaxExperimentVoltage_V) {
    reject(source, "u reaches ", u_peak, " V, which is not allowed: |u| must be at most ", kMaxExperimentVoltage_V,
           " V (a servo-valve amplifier takes about +-10 V); ",
           u_peak <= 1000.0 * kMaxExperimentVoltage_V ? "was u logged in mV (divide by 1000)"
                                                      : "was u logged in DAC counts or another unit",
           "? Convert u to volts (mV: divide by 1000; DAC counts: multiply by the converter's volts per count)");
  }
  const double dt = e.sample_interval();
  for (std::size_t k = 1; k < n; ++k) {
    if (std::abs(e.t[k] - e.t[k - 1] - dt) > 1e-3 * dt) {
      reject(source, "the sample interval must be constant (within 0.1%): row ", k + 1, " is ", e.t[k] - e.t[k - 1],
             " s after the previous, the mean is ", dt, " s");
    }
  }
  if (standard_deviation(e.u) < 1e-3) {
    reject(source, "no excitation: u varies by less than 1 mV (std); the log must record a voltage that moves "
                   "the valve across its dead zone, e.g. from `ehagp excite`");
  }
  const auto [ylo, yhi] = std::minmax_element(e.y.begin(), e.y.end());
  if (*yhi - *ylo < 1e-6) {
    reject(source, "no excitation: y moves by less than 1 um; the voltage never opened the valve");
  }
  const double saturated = share_at_extremes(e.u);
  if (saturated > 0.02) {
    reject(source, "saturated: u sits at its extreme values in ", 100.0 * saturated,
           "% of the rows (at most 2% allowed); lower the amplitude or raise the voltage limit");
  }
}

}  // namespace ehagp
