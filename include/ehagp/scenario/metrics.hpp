#pragma once
// Metrics of one run, accumulated from its rows as they stream out of the loop
// (constant memory, whatever the run's length), their schema (visit_metrics:
// the one list of names, units and formats that metrics.json, runs.csv,
// summary.json, the Markdown tables, `ehagp schema` and the tools/ scripts
// walk), and their JSON form (metrics.json; SI units).

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "ehagp/common/field_spec.hpp"
#include "ehagp/scenario/reference_demand.hpp"

#include "ehagp/sim/run_record.hpp"
#include "ehagp/sim/tick_sink.hpp"

namespace ehagp {

struct Metrics {
  std::string scenario;
  std::string controller;
  double rms_error_m = 0.0;            // e = x - x_d, true position
  double max_abs_error_m = 0.0;
  double rms_error_after_5s_m = 0.0;   // after the initial transient; NaN if the run ended before 5 s
  double rms_error_second_half_m = 0.0;  // the steady state: t >= duration / 2; NaN if the run ended before
  double steady_error_share = 0.0;     // rms_error_second_half_m / the reference's range; NaN without a range
  double itae = 0.0;                   // integral of t |e| dt, m s^2
  double rms_u_V = 0.0;
  double max_abs_u_V = 0.0;
  double total_variation_u_V = 0.0;    // sum |u_k - u_{k-1}|
  double tv_u_V_per_s = 0.0;           // total_variation_u_V over the time run
  double chatter_bound_V_per_s = 0.0;  // the TV rate above which u chatters (run_status.hpp)
  double rms_disturbance_error = 0.0;  // d_hat - d_true, m/s^3
  double two_sigma_coverage = 0.0;     // share of ticks with |d_true - d_hat| <= 2 sigma_d
  double max_kappa = 0.0;              // m/s^3
  double steady_mean_kappa = 0.0;      // mean kappa_k over the second half, m/s^3
  double kappa_coverage = 0.0;         // second half: share of ticks with |label_k - d_hat_(k-1)| <= (kappa - eta)_(k-1)
  double reference_envelope_ratio = 0.0;  // the reference's demand over the envelope (envelope_check.hpp)
  std::uint64_t sqrt_clamps = 0;
  std::uint64_t gp_repairs = 0;
  std::uint64_t saturations = 0;
  double saturated_share = 0.0;        // saturations / ticks
  bool diverged = false;
  double diverged_time_s = 0.0;        // NaN unless diverged
  std::string diverged_reason;
  bool interrupted = false;
  std::string status;                  // run_status(): completed[, flags] | diverged at t = ... s | interrupted
  std::uint64_t ticks = 0;
  double wall_time_s = 0.0;
};

// The schema of Metrics: v(const FieldSpec&, member&) for every field, in the
// order of metrics.json and of runs.csv's metric columns. M is Metrics or
// const Metrics. Adding a metric: a member above, one line here, and its sum in
// MetricsAccumulator.
template <class M, class Visitor>
  requires std::is_same_v<std::remove_const_t<M>, Metrics>
void visit_metrics(M& m, Visitor&& v) {
  using F = FieldFormat;
  v(FieldSpec{.name = "scenario", .format = F::kText, .doc = "name of the scenario run"}, m.scenario);
  v(FieldSpec{.name = "controller", .format = F::kText, .doc = "the controller kind (ehagp schema --json: controller_kinds)"}, m.controller);
  v(FieldSpec{.name = "rms_error_m", .unit = "m", .doc = "RMS of e = x - x_d (true position)", .label = "RMS e",
              .shown_unit = "mm", .shown_scale = 1e3},
    m.rms_error_m);
  v(FieldSpec{.name = "max_abs_error_m", .unit = "m", .doc = "max |e|", .label = "max abs e", .shown_unit = "mm",
              .shown_scale = 1e3},
    m.max_abs_error_m);
  v(FieldSpec{.name = "rms_error_after_5s_m", .unit = "m", .doc = "RMS of e after t = 5 s; null if the run ended before",
              .label = "RMS e after 5 s", .shown_unit = "mm", .shown_scale = 1e3},
    m.rms_error_after_5s_m);
  v(FieldSpec{.name = "rms_error_second_half_m", .unit = "m",
              .doc = "RMS of e over the second half of the planned run (the steady state); null if it ended before",
              .label = "RMS e 2nd half", .shown_unit = "mm", .shown_scale = 1e3},
    m.rms_error_second_half_m);
  v(FieldSpec{.name = "steady_error_share", .unit = "1",
              .doc = "rms_error_second_half_m over the reference's range (max x_d - min x_d); null without a range",
              .label = "steady e / range"},
    m.steady_error_share);
  v(FieldSpec{.name = "itae", .unit = "m s^2", .doc = "integral of t |e| dt"}, m.itae);
  v(FieldSpec{.name = "rms_u_V", .unit = "V", .doc = "RMS of the control voltage u", .label = "RMS u", .shown_unit = "V"},
    m.rms_u_V);
  v(FieldSpec{.name = "max_abs_u_V", .unit = "V", .doc = "max |u|", .label = "max abs u", .shown_unit = "V"},
    m.max_abs_u_V);
  v(FieldSpec{.name = "total_variation_u_V", .unit = "V",
              .doc = "total variation of u: the sum over the ticks of |u_k - u_(k-1)|", .label = "TV u", .shown_unit = "V"},
    m.total_variation_u_V);
  v(FieldSpec{.name = "tv_u_V_per_s", .unit = "V/s", .doc = "total_variation_u_V per second of run",
              .label = "TV u per s", .shown_unit = "V/s"},
    m.tv_u_V_per_s);
  v(FieldSpec{.name = "chatter_bound_V_per_s", .unit = "V/s",
              .doc = "the TV u per second above which the run chatters: 20 V/s + 10 x the reference's feed-forward "
                     "rate (docs/reliability.md)"},
    m.chatter_bound_V_per_s);
  v(FieldSpec{.name = "rms_disturbance_error", .unit = "m/s^3",
              .doc = "RMS over the ticks of d_hat - d_true: the compensator's estimate minus the true lumped disturbance; "
                     "null for a law without one",
              .label = "RMS d_hat - d", .shown_unit = "m/s^3"},
    m.rms_disturbance_error);
  v(FieldSpec{.name = "two_sigma_coverage", .unit = "1", .doc = "share of ticks with |d_true - d_hat| <= 2 sigma_d; null for a law without a compensator",
              .label = "2 sigma coverage"},
    m.two_sigma_coverage);
  v(FieldSpec{.name = "max_kappa", .unit = "m/s^3", .doc = "max of the switching gain kappa_k; null for a law without one"}, m.max_kappa);
  v(FieldSpec{.name = "steady_mean_kappa", .unit = "m/s^3",
              .doc = "mean of the switching gain kappa_k over the second half of the planned run; null for a law without "
                     "one or a run that ended before",
              .label = "mean kappa 2nd half", .shown_unit = "m/s^3"},
    m.steady_mean_kappa);
  v(FieldSpec{.name = "kappa_coverage", .unit = "1",
              .doc = "over the second half, the share of ticks whose observed residual |label_k - d_hat_(k-1)| the "
                     "previous tick's bound kappa_(k-1) - eta covered (beta sigma under gain_rule = conformal, what it "
                     "calibrates; eta, the sliding condition's margin, left out; docs/envelope.md); null for a law "
                     "without one",
              .label = "kappa coverage"},
    m.kappa_coverage);
  v(FieldSpec{.name = "reference_envelope_ratio", .unit = "1",
              .doc = "the reference's peak speed per direction and peak acceleration over the envelope's v_max and "
                     "a_max, the largest (> 1: outside; docs/envelope.md); null for an external reference",
              .label = "ref / envelope"},
    m.reference_envelope_ratio);
  v(FieldSpec{.name = "sqrt_clamps", .unit = "1", .format = F::kCount, .doc = "ticks the plant clamped sqrt(Ps - sgn PL)"},
    m.sqrt_clamps);
  v(FieldSpec{.name = "gp_repairs", .unit = "1", .format = F::kCount, .doc = "ticks whose GP pair was repaired or rejected"},
    m.gp_repairs);
  v(FieldSpec{.name = "saturations", .unit = "1", .format = F::kCount, .doc = "ticks u was saturated at u_max_V"},
    m.saturations);
  v(FieldSpec{.name = "saturated_share", .unit = "1", .doc = "share of the ticks u was saturated at u_max_V",
              .label = "saturated",
              .shown_unit = "%", .shown_scale = 100.0},
    m.saturated_share);
  v(FieldSpec{.name = "diverged", .format = F::kFlag, .doc = "the run crossed a divergence bound"}, m.diverged);
  v(FieldSpec{.name = "diverged_time_s", .unit = "s", .doc = "time of the divergence; null unless diverged",
              .summarized = false},
    m.diverged_time_s);
  v(FieldSpec{.name = "diverged_reason", .format = F::kText, .doc = "the bound crossed; empty unless diverged"},
    m.diverged_reason);
  v(FieldSpec{.name = "interrupted", .format = F::kFlag, .doc = "stopped by a signal; the metrics cover the ticks done"},
    m.interrupted);
  v(FieldSpec{.name = "status", .format = F::kText,
              .doc = "completed, completed with flags (inaccurate, chatters, saturates), diverged at t = ... s, or "
                     "interrupted (docs/reliability.md)"},
    m.status);
  v(FieldSpec{.name = "ticks", .unit = "1", .format = F::kCount, .doc = "controller ticks run"}, m.ticks);
  v(FieldSpec{.name = "wall_time_s", .unit = "s", .doc = "wall-clock time of the run"}, m.wall_time_s);
}

// The spec of the metric named name; throws std::out_of_range naming it.
const FieldSpec& metric_spec(const std::string& name);
// The value of the number or count named name; throws std::out_of_range if no
// such number or count exists.
double metric_number(const Metrics& m, const std::string& name);

// Sums over the rows of one run, fed one tick at a time.
class MetricsAccumulator final : public TickSink {
 public:
  // second_half_from_s: where the steady state starts (half the planned duration); +inf: no steady state.
  explicit MetricsAccumulator(double second_half_from_s = std::numeric_limits<double>::infinity())
      : second_half_from_s_(second_half_from_s) {}
  void on_tick(const TickRecord& row) override;
  // The metrics of the rows seen so far, with how the run ended.
  Metrics finish(const RunStatus& status, const std::string& scenario, const std::string& controller) const;
  // What the rows' reference x_d asked of the actuator.
  const ReferenceDemand& demand() const noexcept { return demand_; }

 private:
  std::uint64_t rows_ = 0;
  double second_half_from_s_;
  std::uint64_t late_ = 0;     // rows after t = 5 s
  std::uint64_t steady_ = 0;   // rows at t >= second_half_from_s_
  std::uint64_t covered_ = 0;  // rows with |d_hat - d_true| <= 2 sigma_d
  std::uint64_t estimated_ = 0;   // rows with a finite d_hat - d_true (a law with a compensator)
  std::uint64_t with_kappa_ = 0;  // rows with a switching gain
  std::uint64_t steady_kappa_ = 0;   // second-half rows with a switching gain
  std::uint64_t judged_ = 0;         // second-half rows with a label and a previous bound
  std::uint64_t kappa_covered_ = 0;  // of those, |label - previous d_hat| <= previous bound (kappa - eta)
  double sum_kappa_steady_ = 0.0;
  double prev_d_hat_ = std::numeric_limits<double>::quiet_NaN(), prev_bound_ = std::numeric_limits<double>::quiet_NaN();
  double sum_e2_ = 0.0, sum_e2_late_ = 0.0, sum_e2_steady_ = 0.0, sum_u2_ = 0.0, sum_dd2_ = 0.0;
  double max_abs_e_ = 0.0, max_abs_u_ = 0.0, max_kappa_ = 0.0;
  double itae_ = 0.0, total_variation_u_ = 0.0;
  double first_t_ = 0.0, prev_t_ = 0.0, prev_u_ = 0.0;
  ReferenceDemand demand_;
};

// The metrics of a run kept in memory; its second half starts at half its last tick's time.
Metrics compute_metrics(const RunRecord& record, const std::string& scenario, const std::string& controller);

// What a run folder records beside the metrics: the build and the --set overrides.
struct RunProvenance {
  std::string version;                 // the project's version (CMake)
  std::string git;                     // `git describe` of the build at configure time, or "unknown"
  std::vector<std::string> overrides;  // the --set arguments, in order
};

// The schema of RunProvenance (the keys metrics.json ends with), as visit_metrics.
template <class P, class Visitor>
  requires std::is_same_v<std::remove_const_t<P>, RunProvenance>
void visit_provenance(P& p, Visitor&& v) {
  v(FieldSpec{.name = "version", .format = FieldFormat::kText, .doc = "the project's version"}, p.version);
  v(FieldSpec{.name = "git", .format = FieldFormat::kText, .doc = "git describe of the build, or unknown"}, p.git);
  v(FieldSpec{.name = "overrides", .format = FieldFormat::kTextList, .doc = "the --set arguments, in order"},
    p.overrides);
}

// The provenance of this build with these overrides.
RunProvenance run_provenance(std::vector<std::string> overrides = {});

// metrics.json: one JSON object, the fields of visit_metrics in its order, then
// version, git and overrides; a non-finite number is written as null, never as
// NaN; numbers in their shortest round-trip form.
std::string metrics_json(const Metrics& m, const RunProvenance& provenance = run_provenance());

}  // namespace ehagp
