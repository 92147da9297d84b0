#include "ehagp/sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "ehagp/common/text.hpp"
#include "ehagp/scenario/run_status.hpp"

namespace ehagp {
namespace {

double percentile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

double number_cell(const std::string& field) {
  return field.empty() ? std::numeric_limits<double>::quiet_NaN() : std::strtod(field.c_str(), nullptr);
}

// The run flags of an ok row, from the metric columns run_flags reads.
class RowFlags {
 public:
  explicit RowFlags(const RunsTable& table)
      : steady_(table.column("steady_error_share")),
        tv_(table.column("tv_u_V_per_s")),
        bound_(table.column("chatter_bound_V_per_s")),
        saturated_(table.column("saturated_share")) {}
  unsigned operator()(const std::vector<std::string>& row) const {
    Metrics m;
    m.steady_error_share = number_cell(row[steady_]);
    m.tv_u_V_per_s = number_cell(row[tv_]);
    m.chatter_bound_V_per_s = number_cell(row[bound_]);
    m.saturated_share = number_cell(row[saturated_]);
    return run_flags(m);
  }

 private:
  std::size_t steady_, tv_, bound_, saturated_;
};

// Collects one group's rows, then reduces them to a GroupSummary.
class GroupBuilder {
 public:
  GroupBuilder(std::string controller, std::vector<std::pair<std::string, std::string>> grid,
               const std::vector<std::pair<std::string, std::size_t>>& metrics)
      : metrics_(metrics), values_(metrics.size()) {
    group_.controller = std::move(controller);
    group_.grid = std::move(grid);
    group_.flag_counts.assign(mode_names(RunFlag{}).size(), 0);
  }

  void add(const std::vector<std::string>& row, const std::string& status, unsigned flags) {
    ++group_.runs;
    if (status == "diverged") ++group_.diverged;
    if (status == "failed") ++group_.failed;
    if (status != "ok") return;
    ++group_.ok;
    if (flags != 0U) ++group_.flagged;
    for (std::size_t i = 0; i < group_.flag_counts.size(); ++i) {
      if ((flags & static_cast<unsigned>(mode_names(RunFlag{})[i].value)) != 0U) ++group_.flag_counts[i];
    }
    for (std::size_t i = 0; i < metrics_.size(); ++i) {
      const std::string& field = row[metrics_[i].second];
      if (field.empty()) continue;
      const double v = std::strtod(field.c_str(), nullptr);
      if (std::isfinite(v)) values_[i].push_back(v);
    }
  }

  GroupSummary finish() const {
    GroupSummary g = group_;
    for (std::size_t i = 0; i < metrics_.size(); ++i) g.metrics.push_back(describe(metrics_[i].first, values_[i]));
    return g;
  }

 private:
  const std::vector<std::pair<std::string, std::size_t>>& metrics_;
  GroupSummary group_;
  std::vector<std::vector<double>> values_;
};

using Json = nlohmann::ordered_json;

Json group_json(const GroupSummary& g) {
  const double share = g.runs > 0 ? static_cast<double>(g.diverged) / static_cast<double>(g.runs) : 0.0;
  Json grid = Json::object();
  for (const auto& [axis, value] : g.grid) grid[axis] = value;
  Json flags = Json::object();
  for (std::size_t i = 0; i < g.flag_counts.size(); ++i) flags[std::string(mode_names(RunFlag{})[i].name)] = g.flag_counts[i];
  Json metrics = Json::object();
  for (const MetricStats& m : g.metrics) {
    Json s{{"n", m.n}};
    if (m.n > 0) {
      s["mean"] = m.mean;
      s["std"] = m.std;
      s["median"] = m.median;
      s["p5"] = m.p5;
      s["p95"] = m.p95;
    }
    metrics[m.metric] = std::move(s);
  }
  return Json{{"controller", g.controller}, {"grid", std::move(grid)}, {"runs", g.runs}, {"ok", g.ok},
              {"diverged", g.diverged}, {"failed", g.failed}, {"share_diverged", share},
              {"flagged", g.flagged}, {"flags", std::move(flags)}, {"metrics", std::move(metrics)}};
}

Json groups_json(const std::vector<GroupSummary>& groups) {
  Json out = Json::array();
  for (const GroupSummary& g : groups) out.push_back(group_json(g));
  return out;
}

// One statistic of a metric in the Markdown table: "label stat (unit)", the
// value in the metric's shown unit to 4 significant digits.
struct StatColumn {
  const char* metric;
  const char* stat;
  bool with_unit;
};
constexpr StatColumn kStatColumns[] = {
    {"rms_error_m", "mean", true},     {"rms_error_m", "std", false}, {"rms_error_m", "median", false},
    {"rms_error_m", "p5", false},      {"rms_error_m", "p95", false}, {"max_abs_error_m", "p95", true},
    {"rms_u_V", "mean", true},
};

double stat_value(const MetricStats& m, std::string_view stat) {
  if (stat == "mean") return m.mean;
  if (stat == "std") return m.std;
  if (stat == "median") return m.median;
  if (stat == "p5") return m.p5;
  return m.p95;
}

const MetricStats& stats_of(const GroupSummary& g, const std::string& metric) {
  return *std::find_if(g.metrics.begin(), g.metrics.end(), [&](const MetricStats& m) { return m.metric == metric; });
}

// "0", or "3 (2 inaccurate, 1 chatters)": the flagged ok runs and each flag's count.
std::string flagged_cell(const GroupSummary& g) {
  std::string out = std::to_string(g.flagged);
  std::string parts;
  for (std::size_t i = 0; i < g.flag_counts.size(); ++i) {
    if (g.flag_counts[i] == 0) continue;
    parts += (parts.empty() ? "" : ", ") + std::to_string(g.flag_counts[i]) + " " +
             std::string(mode_names(RunFlag{})[i].name);
  }
  return parts.empty() ? out : out + " (" + parts + ")";
}

std::string markdown_table(const std::vector<GroupSummary>& groups, const std::vector<std::string>& grid_axes) {
  std::ostringstream os;
  os << "|";
  for (const std::string& a : grid_axes) os << " " << a << " |";
  os << " controller | runs | diverged | failed | flagged |";
  for (const StatColumn& c : kStatColumns) {
    const FieldSpec& f = metric_spec(c.metric);
    os << " " << f.label << " " << c.stat << (c.with_unit ? std::string(" (") + f.shown_unit + ")" : "") << " |";
  }
  os << "\n|";
  for (std::size_t i = 0; i < grid_axes.size(); ++i) os << "---:|";
  os << "---|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < std::size(kStatColumns); ++i) os << "---:|";
  os << "\n";
  for (const GroupSummary& g : groups) {
    os << "|";
    for (const auto& kv : g.grid) os << " " << kv.second << " |";
    const double share = g.runs > 0 ? 100.0 * static_cast<double>(g.diverged) / static_cast<double>(g.runs) : 0.0;
    os << " " << g.controller << " | " << g.runs << " | " << fixed(share, 1) << "% | " << g.failed << " | "
       << flagged_cell(g) << " |";
    if (stats_of(g, "rms_error_m").n == 0) {
      for (std::size_t i = 0; i < std::size(kStatColumns); ++i) os << " - |";
      os << "\n";
      continue;
    }
    for (const StatColumn& c : kStatColumns) {
      const MetricStats& m = stats_of(g, c.metric);
      os << " " << significant(stat_value(m, c.stat) * metric_spec(c.metric).shown_scale, 4) << " |";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace

MetricStats describe(const std::string& metric, std::vector<double> values) {
  MetricStats s;
  s.metric = metric;
  s.n = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0.0;
  for (const double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : 0.0;
  s.median = percentile(values, 0.5);
  s.p5 = percentile(values, 0.05);
  s.p95 = percentile(values, 0.95);
  return s;
}

SweepSummary summarize(const RunsTable& input) {
  RunsTable table = input;
  table.sort_by_index();
  SweepSummary out;
  std::vector<std::size_t> grid_columns;
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    const std::string& h = table.header[i];
    if (starts_with(h, kGridPrefix)) {
      out.grid_axes.push_back(h.substr(std::string(kGridPrefix).size()));
      grid_columns.push_back(i);
    } else if (starts_with(h, kRandomPrefix)) {
      out.random_axes.push_back(h.substr(std::string(kRandomPrefix).size()));
    }
  }
  std::vector<std::pair<std::string, std::size_t>> metrics;
  for (const std::string& m : metric_columns()) {
    if (metric_spec(m).summarized) metrics.emplace_back(m, table.column(m));
  }
  const std::size_t controller_col = table.column("controller");
  const std::size_t status_col = table.column("status");
  const RowFlags row_flags(table);
  std::vector<GroupBuilder> controllers, points;
  std::map<std::string, std::size_t> controller_at, point_at;
  for (const auto& row : table.rows) {
    const std::string& c = row[controller_col];
    const std::string& status = row[status_col];
    ++out.runs;
    out.ok += status == "ok";
    out.diverged += status == "diverged";
    out.failed += status == "failed";
    const unsigned flags = status == "ok" ? row_flags(row) : 0U;
    out.flagged += flags != 0U;
    if (controller_at.emplace(c, controllers.size()).second) controllers.emplace_back(c, decltype(GroupSummary::grid){}, metrics);
    controllers[controller_at[c]].add(row, status, flags);
    if (grid_columns.empty()) continue;
    std::vector<std::pair<std::string, std::string>> grid;
    std::string key = c;
    for (std::size_t i = 0; i < grid_columns.size(); ++i) {
      grid.emplace_back(out.grid_axes[i], row[grid_columns[i]]);
      key += '\n';
      key += row[grid_columns[i]];
    }
    if (point_at.emplace(key, points.size()).second) points.emplace_back(c, grid, metrics);
    points[point_at[key]].add(row, status, flags);
  }
  for (const GroupBuilder& b : controllers) out.by_controller.push_back(b.finish());
  for (const GroupBuilder& b : points) out.by_grid_point.push_back(b.finish());
  return out;
}

std::string summary_json(const SweepSummary& s) {
  const double share = s.runs > 0 ? static_cast<double>(s.diverged) / static_cast<double>(s.runs) : 0.0;
  const Json j{{"runs", s.runs},
               {"ok", s.ok},
               {"diverged", s.diverged},
               {"failed", s.failed},
               {"share_diverged", share},
               {"flagged", s.flagged},
               {"grid_axes", s.grid_axes},
               {"random_axes", s.random_axes},
               {"by_controller", groups_json(s.by_controller)},
               {"by_grid_point", groups_json(s.by_grid_point)}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string summary_markdown(const SweepSummary& s) {
  std::string out = markdown_table(s.by_controller, {});
  if (!s.by_grid_point.empty()) {
    out += "\n";
    out += markdown_table(s.by_grid_point, s.grid_axes);
  }
  return out;
}

}  // namespace ehagp
