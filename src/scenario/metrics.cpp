#include "ehagp/scenario/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ehagp/common/number_format.hpp"

namespace ehagp {

void MetricsAccumulator::on_tick(const TickRecord& r) {
  const double e = r.x[0] - r.control.ref.position;
  const double u = r.control.u;
  sum_e2_ += e * e;
  max_abs_e_ = std::max(max_abs_e_, std::abs(e));
  if (r.t > 5.0) {
    sum_e2_late_ += e * e;
    ++late_;
  }
  if (rows_ > 0) {
    itae_ += r.t * std::abs(e) * (r.t - prev_t_);
    total_variation_u_ += std::abs(u - prev_u_);
  }
  sum_u2_ += u * u;
  max_abs_u_ = std::max(max_abs_u_, std::abs(u));
  const double dd = r.control.d_hat - r.d_true;
  sum_dd2_ += dd * dd;
  if (std::abs(dd) <= 2.0 * r.control.sigma_d) ++covered_;
  max_kappa_ = std::max(max_kappa_, r.control.kappa);
  prev_t_ = r.t;
  prev_u_ = u;
  ++rows_;
}

Metrics MetricsAccumulator::finish(const RunStatus& status, const std::string& scenario,
                                   const std::string& controller) const {
  Metrics m;
  m.scenario = scenario;
  m.controller = controller;
  m.ticks = rows_;
  m.max_abs_error_m = max_abs_e_;
  m.max_abs_u_V = max_abs_u_;
  m.max_kappa = max_kappa_;
  m.itae = itae_;
  m.total_variation_u_V = total_variation_u_;
  if (rows_ > 0) {
    const auto n = static_cast<double>(rows_);
    m.rms_error_m = std::sqrt(sum_e2_ / n);
    m.rms_u_V = std::sqrt(sum_u2_ / n);
    m.rms_disturbance_error = std::sqrt(sum_dd2_ / n);
    m.two_sigma_coverage = static_cast<double>(covered_) / n;
  }
  // A run that stopped before 5 s has no such error: NaN, written as null.
  m.rms_error_after_5s_m =
      late_ > 0 ? std::sqrt(sum_e2_late_ / static_cast<double>(late_)) : std::numeric_limits<double>::quiet_NaN();
  m.sqrt_clamps = status.sqrt_clamps;
  m.gp_repairs = status.gp_repairs;
  m.saturations = status.saturations;
  m.diverged = status.diverged;
  m.diverged_time_s = status.diverged_time_s;
  m.diverged_reason = status.diverged_reason;
  m.interrupted = status.interrupted;
  m.wall_time_s = status.wall_time_s;
  return m;
}

Metrics compute_metrics(const RunRecord& record, const std::string& scenario, const std::string& controller) {
  MetricsAccumulator sums;
  for (const TickRecord& r : record.ticks) sums.on_tick(r);
  return sums.finish(record.status, scenario, controller);
}

std::string metrics_json(const Metrics& m) {
  std::ostringstream os;
  const auto num = [&](const char* key, double v, bool last = false) {
    os << "  \"" << key << "\": " << json_number(v) << (last ? "\n" : ",\n");
  };
  const auto cnt = [&](const char* key, std::uint64_t v) { os << "  \"" << key << "\": " << v << ",\n"; };
  os << "{\n";
  os << "  \"scenario\": " << json_string(m.scenario) << ",\n";
  os << "  \"controller\": " << json_string(m.controller) << ",\n";
  num("rms_error_m", m.rms_error_m);
  num("max_abs_error_m", m.max_abs_error_m);
  num("rms_error_after_5s_m", m.rms_error_after_5s_m);
  num("itae", m.itae);
  num("rms_u_V", m.rms_u_V);
  num("max_abs_u_V", m.max_abs_u_V);
  num("total_variation_u_V", m.total_variation_u_V);
  num("rms_disturbance_error", m.rms_disturbance_error);
  num("two_sigma_coverage", m.two_sigma_coverage);
  num("max_kappa", m.max_kappa);
  cnt("sqrt_clamps", m.sqrt_clamps);
  cnt("gp_repairs", m.gp_repairs);
  cnt("saturations", m.saturations);
  os << "  \"diverged\": " << (m.diverged ? "true" : "false") << ",\n";
  if (m.diverged) {
    num("diverged_time_s", m.diverged_time_s);
    os << "  \"diverged_reason\": " << json_string(m.diverged_reason) << ",\n";
  }
  os << "  \"interrupted\": " << (m.interrupted ? "true" : "false") << ",\n";
  cnt("ticks", m.ticks);
  num("wall_time_s", m.wall_time_s, true);
  os << "}\n";
  return os.str();
}

}  // namespace ehagp
