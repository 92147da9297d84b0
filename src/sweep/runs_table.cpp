#include "ehagp/sweep/runs_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ehagp/common/text.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/run_status.hpp"
#include "ehagp/sweep/csv.hpp"

namespace ehagp {
namespace {

constexpr std::size_t kIndexColumn = 0;

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

std::vector<std::string> row_start(const PlannedRun& run, const std::string& status, const std::string& reason) {
  std::vector<std::string> row{std::to_string(run.index), run.id, run.controller, status, one_line(reason),
                               std::to_string(run.seed)};
  for (const AxisSetting& s : run.settings) row.push_back(s.value.text);
  return row;
}

}  // namespace

// The runs.csv cells of the metric columns; a non-finite number is an empty cell.
struct MetricCells {
  std::vector<std::string>& row;
  void operator()(const FieldSpec&, const double& v) const { row.push_back(std::isfinite(v) ? shortest_double(v) : ""); }
  void operator()(const FieldSpec&, const std::uint64_t& v) const { row.push_back(std::to_string(v)); }
  void operator()(const FieldSpec&, const auto&) const {}  // flags and text are not columns
};

bool is_column(const FieldSpec& f) { return f.format == FieldFormat::kNumber || f.format == FieldFormat::kCount; }

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> out;
    const Metrics m;
    visit_metrics(m, [&](const FieldSpec& f, const auto&) {
      if (is_column(f)) out.emplace_back(f.name);
    });
    return out;
  }();
  return kColumns;
}

std::size_t RunsTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::out_of_range("runs.csv has no column " + name);
  return static_cast<std::size_t>(it - header.begin());
}

void RunsTable::sort_by_index() {
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::stoull(a[kIndexColumn]) < std::stoull(b[kIndexColumn]);
  });
}

std::vector<std::string> runs_header(const SweepSpec& spec) {
  std::vector<std::string> h{"index", "id", "controller", "status", "reason", "seed"};
  for (const GridAxis& a : spec.grid) h.push_back(kGridPrefix + a.key);
  for (const RandomAxis& a : spec.random) h.push_back(kRandomPrefix + a.key);
  for (const std::string& m : metric_columns()) h.push_back(m);
  return h;
}

std::vector<std::string> run_row(const PlannedRun& run, const Metrics& m) {
  std::string reason;
  if (m.diverged) reason = "diverged at t = " + shortest_double(m.diverged_time_s) + " s: " + m.diverged_reason;
  if (!m.diverged && run_flags(m) != 0U) reason = m.status;  // "completed, chatters" (run_status.hpp)
  std::vector<std::string> row = row_start(run, m.diverged ? "diverged" : "ok", reason);
  visit_metrics(m, MetricCells{row});
  return row;
}

std::vector<std::string> failed_row(const PlannedRun& run, const std::string& reason, std::size_t metric_count) {
  std::vector<std::string> row = row_start(run, "failed", reason);
  row.resize(row.size() + metric_count);
  return row;
}

std::string runs_csv_text(const RunsTable& table) {
  std::string text = csv_line(table.header);
  for (const auto& row : table.rows) text += csv_line(row);
  return text;
}

LoadedRuns read_runs_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  LoadedRuns out;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  while (pos < text.size()) {
    const std::size_t line_start = pos;
    const std::size_t end = text.find('\n', pos);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(pos, complete ? end - pos : std::string::npos);
    pos = complete ? end + 1 : text.size();
    ++line_no;
    const bool last = pos >= text.size();
    auto fields = split_csv_line(line);
    if (line_no == 1) {
      if (!complete || !fields || fields->empty() || (*fields)[0] != "index") {
        throw InputError(path + ":1: is not a sweep runs.csv: its first line must be the header index,id,...");
      }
      out.table.header = *fields;
      continue;
    }
    const bool whole = complete && fields && fields->size() == out.table.header.size() && !(*fields)[0].empty() &&
                       std::all_of((*fields)[0].begin(), (*fields)[0].end(), [](char c) { return c >= '0' && c <= '9'; });
    if (whole) {
      out.table.rows.push_back(std::move(*fields));
    } else if (last) {
      out.dropped_torn_line = true;
      out.complete_bytes = line_start;
    } else {
      throw InputError(path + ":" + std::to_string(line_no) + ": has " + std::to_string(fields ? fields->size() : 0) +
                       " fields, broken quoting or no run index: every row must have the header's " +
                       std::to_string(out.table.header.size()) + " fields, the first a run index");
    }
  }
  if (out.table.header.empty()) throw InputError(path + ": is empty: a sweep runs.csv starts with its header line");
  if (!out.dropped_torn_line) out.complete_bytes = text.size();
  out.table.sort_by_index();  // the file holds them in the order they finished
  return out;
}

}  // namespace ehagp
