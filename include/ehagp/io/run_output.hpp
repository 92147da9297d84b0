#pragma once
// The files of one run: DIR/log.csv (one row per controller tick, streamed
// while the run goes, columns from visit_log_row), DIR/log.schema.json (the
// columns' units) and DIR/metrics.json, each written atomically.

#include <array>
#include <cstddef>
#include <string>

#include "ehagp/io/atomic_file.hpp"
#include "ehagp/scenario/metrics.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sim/run_record.hpp"
#include "ehagp/sim/tick_sink.hpp"

namespace ehagp {

// Header of log.csv, in column order: kLogValueColumns numbers, then flags.
const std::string& log_csv_header();

// The numbers of one log row in header order (every column but the last, flags);
// the first row's label is NaN (an empty cell in log.csv).
inline constexpr std::size_t kLogValueColumns = 20;
std::array<double, kLogValueColumns> log_row_values(const TickRecord& row) noexcept;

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
void write_metrics_json(const std::string& path, const Metrics& metrics,
                        const RunProvenance& provenance = run_provenance());
// The units of log.csv's columns: a sidecar file, so log.csv stays a one-header CSV.
void write_log_schema_json(const std::string& path);

// What a run folder holds before its rows: DIR/config.toml (the full effective
// configuration, loadable with --config to repeat the run bit for bit) and
// DIR/log.schema.json. Creates DIR; throws std::runtime_error if a file cannot be written.
void write_run_inputs(const std::string& dir, const Scenario& scenario);

}  // namespace ehagp
