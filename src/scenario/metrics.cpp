#include "ehagp/scenario/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ehagp/common/build_info.hpp"
#include "ehagp/scenario/run_status.hpp"

namespace ehagp {
namespace {

// Finds the number or count named name in visit_metrics.
struct FindNumber {
  const std::string& name;
  const double* number = nullptr;
  const std::uint64_t* count = nullptr;
  void operator()(const FieldSpec& f, const double& v) {
    if (f.name == name) number = &v;
  }
  void operator()(const FieldSpec& f, const std::uint64_t& v) {
    if (f.name == name) count = &v;
  }
  void operator()(const FieldSpec&, const auto&) {}  // flags and text
};

}  // namespace

void MetricsAccumulator::on_tick(const TickRecord& r) {
  const double e = r.x[0] - r.control.ref.position;
  const double u = r.control.u;
  sum_e2_ += e * e;
  max_abs_e_ = std::max(max_abs_e_, std::abs(e));
  if (r.t > 5.0) {
    sum_e2_late_ += e * e;
    ++late_;
  }
  if (r.t >= second_half_from_s_) {
    sum_e2_steady_ += e * e;
    ++steady_;
  }
  if (rows_ == 0) first_t_ = r.t;
  demand_.add(r.control.ref);
  if (rows_ > 0) {
    itae_ += r.t * std::abs(e) * (r.t - prev_t_);
    total_variation_u_ += std::abs(u - prev_u_);
  }
  sum_u2_ += u * u;
  max_abs_u_ = std::max(max_abs_u_, std::abs(u));
  // The compensator's columns: only rows of a law that has them (the sliding-mode laws).
  const SmcDiagnostics& smc = r.control.smc;
  const double dd = smc.d_hat - r.d_true;
  if (std::isfinite(dd)) {
    sum_dd2_ += dd * dd;
    if (std::abs(dd) <= 2.0 * smc.sigma_d) ++covered_;
    ++estimated_;
  }
  if (std::isfinite(smc.kappa)) {
    max_kappa_ = std::max(max_kappa_, smc.kappa);
    ++with_kappa_;
  }
  if (r.t >= second_half_from_s_ && std::isfinite(smc.kappa)) {
    sum_kappa_steady_ += smc.kappa;
    ++steady_kappa_;
    const double residual = smc.label - prev_d_hat_;  // what the previous tick's bound had to cover
    if (std::isfinite(residual) && std::isfinite(prev_bound_)) {
      if (std::abs(residual) <= prev_bound_) ++kappa_covered_;
      ++judged_;
    }
  }
  prev_d_hat_ = smc.d_hat;
  prev_bound_ = smc.bound;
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
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();  // written as null
  m.max_kappa = with_kappa_ > 0 || rows_ == 0 ? max_kappa_ : kNone;
  m.itae = itae_;
  m.total_variation_u_V = total_variation_u_;
  if (rows_ > 0) {
    const auto n = static_cast<double>(rows_);
    m.rms_error_m = std::sqrt(sum_e2_ / n);
    m.rms_u_V = std::sqrt(sum_u2_ / n);
    m.saturated_share = static_cast<double>(status.saturations) / n;
  }
  if (estimated_ > 0) {
    const auto n = static_cast<double>(estimated_);
    m.rms_disturbance_error = std::sqrt(sum_dd2_ / n);
    m.two_sigma_coverage = static_cast<double>(covered_) / n;
  } else if (rows_ > 0) {  // rows of a law without a compensator
    m.rms_disturbance_error = m.two_sigma_coverage = kNone;
  }
  m.steady_mean_kappa = steady_kappa_ > 0 ? sum_kappa_steady_ / static_cast<double>(steady_kappa_) : kNone;
  m.kappa_coverage = judged_ > 0 ? static_cast<double>(kappa_covered_) / static_cast<double>(judged_) : kNone;
  m.tv_u_V_per_s = prev_t_ > first_t_ ? total_variation_u_ / (prev_t_ - first_t_) : 0.0;
  // A run that stopped before 5 s has no such error: NaN, written as null.
  m.rms_error_after_5s_m =
      late_ > 0 ? std::sqrt(sum_e2_late_ / static_cast<double>(late_)) : std::numeric_limits<double>::quiet_NaN();
  m.rms_error_second_half_m = steady_ > 0 ? std::sqrt(sum_e2_steady_ / static_cast<double>(steady_))
                                          : std::numeric_limits<double>::quiet_NaN();
  // Known only with the reference and the envelope: judge_run (run_status.hpp) fills them in.
  m.steady_error_share = std::numeric_limits<double>::quiet_NaN();
  m.chatter_bound_V_per_s = std::numeric_limits<double>::quiet_NaN();
  m.reference_envelope_ratio = std::numeric_limits<double>::quiet_NaN();
  m.sqrt_clamps = status.sqrt_clamps;
  m.gp_repairs = status.gp_repairs;
  m.saturations = status.saturations;
  m.diverged = status.diverged;
  m.diverged_time_s = status.diverged ? status.diverged_time_s : std::numeric_limits<double>::quiet_NaN();
  m.diverged_reason = status.diverged_reason;
  m.interrupted = status.interrupted;
  m.wall_time_s = status.wall_time_s;
  m.status = run_status(m);
  return m;
}

Metrics compute_metrics(const RunRecord& record, const std::string& scenario, const std::string& controller) {
  MetricsAccumulator sums(record.ticks.empty() ? 0.0 : 0.5 * record.ticks.back().t);
  for (const TickRecord& r : record.ticks) sums.on_tick(r);
  return sums.finish(record.status, scenario, controller);
}

const FieldSpec& metric_spec(const std::string& name) {
  static const std::vector<FieldSpec> specs = [] {
    std::vector<FieldSpec> out;
    Metrics m;
    visit_metrics(m, [&](const FieldSpec& f, const auto&) { out.push_back(f); });
    return out;
  }();
  for (const FieldSpec& f : specs) {
    if (f.name == name) return f;
  }
  throw std::out_of_range("no metric is named " + name);
}

double metric_number(const Metrics& m, const std::string& name) {
  FindNumber find{name};
  visit_metrics(m, find);
  if (find.number != nullptr) return *find.number;
  if (find.count != nullptr) return static_cast<double>(*find.count);
  throw std::out_of_range("no metric number or count is named " + name);
}

RunProvenance run_provenance(std::vector<std::string> overrides) {
  return {build_version(), build_git_describe(), std::move(overrides)};
}

std::string metrics_json(const Metrics& m, const RunProvenance& provenance) {
  nlohmann::ordered_json j;
  visit_metrics(m, [&](const FieldSpec& f, const auto& value) { j[f.name] = value; });  // NaN is written as null
  visit_provenance(provenance, [&](const FieldSpec& f, const auto& value) { j[f.name] = value; });
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace ehagp
