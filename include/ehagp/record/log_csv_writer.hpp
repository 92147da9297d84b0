#pragma once
// log.csv: one row per controller tick, columns from visit_log_row
// (tick_record.hpp), streamed while the run (or the rig session) goes.

#include <array>
#include <cstddef>
#include <string>

#include "ehagp/record/csv_writer.hpp"
#include "ehagp/record/tick_record.hpp"
#include "ehagp/record/tick_sink.hpp"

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
  CsvWriter file_;
  std::string line_;
};

}  // namespace ehagp
