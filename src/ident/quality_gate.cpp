#include "ehagp/ident/quality_gate.hpp"

#include <algorithm>
#include <cmath>

#include "ehagp/common/text.hpp"

namespace ehagp {
namespace {

constexpr double kVelocityWindow_s = 5e-3;  // half-width of the central difference of y

// Pearson correlation of u[k] with (y[k + w] - y[k - w]), k in [w, n - w). 0 when either does not vary.
double u_velocity_correlation(const Experiment& e) {
  const std::size_t n = e.rows();
  const auto w = static_cast<std::size_t>(std::max(1.0, std::round(kVelocityWindow_s / e.sample_interval())));
  if (n <= 2 * w + 2) return 0.0;
  double su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0, suv = 0.0;
  const auto m = static_cast<double>(n - 2 * w);
  for (std::size_t k = w; k + w < n; ++k) {
    const double u = e.u[k];
    const double v = e.y[k + w] - e.y[k - w];
    su += u;
    sv += v;
    suu += u * u;
    svv += v * v;
    suv += u * v;
  }
  const double cuu = suu - su * su / m;
  const double cvv = svv - sv * sv / m;
  if (!(cuu > 0.0 && cvv > 0.0)) return 0.0;
  return (suv - su * sv / m) / std::sqrt(cuu * cvv);
}

}  // namespace

QualityFigures quality_figures(const Experiment& e, const OutputErrorFit& fit) {
  QualityFigures f{};
  const bool validated = fit.estimation_rows + 1 < e.rows();
  f[0] = validated ? fit.validation.vaf_percent : fit.estimation.vaf_percent;
  const IdentifiedModel& m = fit.model;
  const double values[] = {m.a1, m.a2, m.b_left, m.b_right};
  f[1] = 0.0;
  for (std::size_t i = 0; i < 4; ++i) f[1] = std::max(f[1], fit.ci95[i] / std::abs(values[i]));
  f[2] = std::max(fit.ci95[4], fit.ci95[5]);
  f[3] = (1.0 / e.sample_interval()) / fit.omega_h_hz;
  std::size_t left = 0, right = 0;
  for (const double u : e.u) {
    left += u < m.deadzone_left_V ? 1 : 0;
    right += u > m.deadzone_right_V ? 1 : 0;
  }
  f[4] = static_cast<double>(std::min(left, right)) / static_cast<double>(e.rows());
  f[5] = u_velocity_correlation(e);
  return f;
}

std::vector<std::string> quality_failures(const QualityFigures& figures) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < kQualityCheckCount; ++i) {
    const QualityCheck& c = kQualityChecks[i];
    const double v = figures[i];
    const bool pass = std::isfinite(v) && (c.at_least ? v >= c.threshold : v <= c.threshold);
    if (pass) continue;
    out.push_back(std::string(c.key) + " = " + significant(v, 4) + (c.at_least ? ", below " : ", above ") +
                  shortest_double(c.threshold) + " (" + c.what + "): " + c.remedy);
  }
  return out;
}

}  // namespace ehagp
