#include "ehagp/io/run_output.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <type_traits>

#include "ehagp/common/text.hpp"
#include "ehagp/io/atomic_file.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/io/record_schema.hpp"

namespace ehagp {
namespace {

// The cells of one log row, appended to line with a comma after each.
struct LogCells {
  std::string& line;
  // The label of the first tick does not exist yet: an empty cell, not "nan".
  void operator()(const FieldSpec&, double v) const {
    if (std::isfinite(v)) append_shortest_double(line, v);
    line += ',';
  }
  void operator()(const FieldSpec&, std::uint32_t flags) const {
    line += std::to_string(flags);
    line += ',';
  }
};

}  // namespace

const std::string& log_csv_header() {
  static const std::string header = [] {
    std::string h;
    for (const std::string& name : log_column_names()) h += (h.empty() ? "" : ",") + name;
    return h;
  }();
  return header;
}

LogCsvWriter::LogCsvWriter(const std::string& path) : file_(path) {
  file_.stream() << log_csv_header() << '\n';
}

std::array<double, kLogValueColumns> log_row_values(const TickRecord& r) noexcept {
  std::array<double, kLogValueColumns> values{};
  std::size_t i = 0;
  visit_log_row(r, [&](const FieldSpec&, const auto& v) {
    // Every column but the last (flags); kLogValueColumns is checked against the schema by record_schema_test.
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) {
      if (i < values.size()) values[i++] = v;
    }
  });
  return values;
}

void LogCsvWriter::on_tick(const TickRecord& r) {
  line_.clear();
  visit_log_row(r, LogCells{line_});
  line_.back() = '\n';
  std::ostream& os = file_.stream();
  os << line_;
  if (!os) throw std::runtime_error(file_.path() + ": writing the log failed (disk full?)");
}

void LogCsvWriter::commit() { file_.commit(); }

void write_log_csv(const std::string& path, const RunRecord& record) {
  LogCsvWriter log(path);
  for (const TickRecord& r : record.ticks) log.on_tick(r);
  log.commit();
}

void write_metrics_json(const std::string& path, const Metrics& metrics, const RunProvenance& provenance) {
  write_file_atomically(path, metrics_json(metrics, provenance));
}

void write_log_schema_json(const std::string& path) { write_file_atomically(path, log_schema_json()); }

void write_run_inputs(const std::string& dir, const Scenario& scenario) {
  std::filesystem::create_directories(dir);
  write_file_atomically((std::filesystem::path(dir) / "config.toml").string(), dump_scenario_toml(scenario));
  write_log_schema_json((std::filesystem::path(dir) / "log.schema.json").string());
}

}  // namespace ehagp
