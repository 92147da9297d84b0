#pragma once
// Metrics of one run, accumulated from its rows as they stream out of the loop
// (constant memory, whatever the run's length), and their JSON form
// (metrics.json; keys in SI units).

#include <cstdint>
#include <string>

#include "ehagp/sim/run_record.hpp"
#include "ehagp/sim/tick_sink.hpp"

namespace ehagp {

struct Metrics {
  std::string scenario;
  std::string controller;
  double rms_error_m = 0.0;            // e = x - x_d, true position
  double max_abs_error_m = 0.0;
  double rms_error_after_5s_m = 0.0;   // after the initial transient; NaN if the run ended before 5 s
  double itae = 0.0;                   // integral of t |e| dt, m s^2
  double rms_u_V = 0.0;
  double max_abs_u_V = 0.0;
  double total_variation_u_V = 0.0;    // sum |u_k - u_{k-1}|
  double rms_disturbance_error = 0.0;  // d_hat - d_true, m/s^3
  double two_sigma_coverage = 0.0;     // share of ticks with |d_true - d_hat| <= 2 sigma_d
  double max_kappa = 0.0;              // m/s^3
  std::uint64_t sqrt_clamps = 0;
  std::uint64_t gp_repairs = 0;
  std::uint64_t saturations = 0;
  bool diverged = false;
  double diverged_time_s = 0.0;
  std::string diverged_reason;
  bool interrupted = false;
  std::uint64_t ticks = 0;
  double wall_time_s = 0.0;
};

// Sums over the rows of one run, fed one tick at a time.
class MetricsAccumulator final : public TickSink {
 public:
  void on_tick(const TickRecord& row) override;
  // The metrics of the rows seen so far, with how the run ended.
  Metrics finish(const RunStatus& status, const std::string& scenario, const std::string& controller) const;

 private:
  std::uint64_t rows_ = 0;
  std::uint64_t late_ = 0;     // rows after t = 5 s
  std::uint64_t covered_ = 0;  // rows with |d_hat - d_true| <= 2 sigma_d
  double sum_e2_ = 0.0, sum_e2_late_ = 0.0, sum_u2_ = 0.0, sum_dd2_ = 0.0;
  double max_abs_e_ = 0.0, max_abs_u_ = 0.0, max_kappa_ = 0.0;
  double itae_ = 0.0, total_variation_u_ = 0.0;
  double prev_t_ = 0.0, prev_u_ = 0.0;
};

// The metrics of a run kept in memory.
Metrics compute_metrics(const RunRecord& record, const std::string& scenario, const std::string& controller);

// One JSON object; a non-finite number is written as null, never as NaN.
std::string metrics_json(const Metrics& m);

}  // namespace ehagp
