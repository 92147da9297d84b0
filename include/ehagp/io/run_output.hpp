#pragma once
// The files of one run: DIR/log.csv (one row per controller tick, streamed
// while the run goes) and DIR/metrics.json, each written atomically.

#include <string>

#include "ehagp/io/atomic_file.hpp"
#include "ehagp/scenario/metrics.hpp"
#include "ehagp/sim/run_record.hpp"
#include "ehagp/sim/tick_sink.hpp"

namespace ehagp {

// Header of log.csv, in column order.
const std::string& log_csv_header();

// log.csv written row by row as the run streams its ticks: the rows go to
// "<path>.partial", which commit() renames to path. Destroyed uncommitted (an
// exception, a failed run), it removes the partial file.
class LogCsvWriter final : public TickSink {
 public:
  explicit LogCsvWriter(const std::string& path);  // throws std::runtime_error if it cannot be created
  // Throws std::runtime_error as soon as a write fails (a full disk).
  void on_tick(const TickRecord& row) override;
  void commit();

 private:
  AtomicFile file_;
  std::string line_;
};

void write_log_csv(const std::string& path, const RunRecord& record);
void write_metrics_json(const std::string& path, const Metrics& metrics);

}  // namespace ehagp
