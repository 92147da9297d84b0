// Every output of a run carries exactly the names of its record's schema, in
// the schema's order: metrics.json, log.csv, log.schema.json, runs.csv,
// summary.json and `ehagp schema --json` are written by a real sweep with
// --keep-logs (2 s runs) and read back as text here, and their names compared
// with the names visit_metrics / visit_log_row list. An output that writes a
// field by hand, drops one or reorders them fails.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "ehagp/io/record_schema.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/scenario/metrics.hpp"
#include "ehagp/sim/run_record.hpp"
#include "ehagp/sweep/csv.hpp"
#include "ehagp/sweep/sweep_runner.hpp"
#include "sweep_test_support.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The schemas, walked here as any output would.
std::vector<std::string> schema_metrics(bool (*keep)(const FieldSpec&)) {
  std::vector<std::string> out;
  const Metrics m;
  visit_metrics(m, [&](const FieldSpec& f, const auto&) {
    if (keep(f)) out.emplace_back(f.name);
  });
  return out;
}
bool any(const FieldSpec&) { return true; }
bool column(const FieldSpec& f) { return f.format == FieldFormat::kNumber || f.format == FieldFormat::kCount; }
bool summarized(const FieldSpec& f) { return column(f) && f.summarized; }

std::vector<std::string> schema_provenance() {
  std::vector<std::string> out;
  const RunProvenance p;
  visit_provenance(p, [&](const FieldSpec& f, const auto&) { out.emplace_back(f.name); });
  return out;
}

std::vector<std::string> schema_log() {
  std::vector<std::string> out;
  visit_log_row(TickRecord{}, [&](const FieldSpec& f, auto) { out.emplace_back(f.name); });
  return out;
}

std::vector<std::string> keys(const Json& object) {
  std::vector<std::string> out;
  for (const auto& [key, value] : object.items()) out.push_back(key);
  return out;
}

std::vector<std::string> names(const Json& fields) {
  std::vector<std::string> out;
  for (const Json& f : fields) out.push_back(f.at("name").get<std::string>());
  return out;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> csv_cells(const std::string& line) { return split_csv_line(line).value(); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

class RecordSchema : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "ehagp_record_schema_XXXXXX").string();
    dir_ = new fs::path(mkdtemp(tmpl.data()));  // one per process: CTest runs the tests in parallel
    const SweepSpec spec = parse_sweep_spec(R"([sweep]
name = "schema"
base = "cobem2019-tuned"
controllers = ["smc-gp"]

[set]
simulation.duration_s = 2.0

[grid]
gp.window = [10, 20]
)",
                                            "schema.toml", ".", {});
    SweepOptions o;
    o.out_dir = dir_->string();
    o.jobs = 1;
    o.keep_logs = true;
    report_ = new SweepReport(run_sweep(spec, o, nullptr));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete report_;
  }
  static fs::path run_dir() { return *dir_ / "runs" / report_->table.rows.at(0).at(1); }

  static fs::path* dir_;
  static SweepReport* report_;
};
fs::path* RecordSchema::dir_ = nullptr;
SweepReport* RecordSchema::report_ = nullptr;

TEST_F(RecordSchema, MetricsJsonHasTheMetricsThenTheProvenance) {
  const Json j = Json::parse(test::read_text(run_dir() / "metrics.json"));
  EXPECT_EQ(keys(j), concat(schema_metrics(any), schema_provenance()));
  EXPECT_EQ(j.at("overrides"), Json::array({"gp.window=10"}));
}

TEST_F(RecordSchema, LogCsvHeaderIsTheLogRowAndEveryRowHasEachCell) {
  const std::vector<std::string> log = lines(test::read_text(run_dir() / "log.csv"));
  ASSERT_GT(log.size(), 100U);  // 2 s at 100 Hz
  EXPECT_EQ(csv_cells(log[0]), schema_log());
  EXPECT_EQ(log_column_names(), schema_log());
  for (std::size_t r = 1; r < log.size(); ++r) ASSERT_EQ(csv_cells(log[r]).size(), schema_log().size()) << "row " << r;
}

TEST_F(RecordSchema, LogSchemaJsonBesideTheLogNamesItsColumnsWithUnits) {
  const Json j = Json::parse(test::read_text(run_dir() / "log.schema.json"));
  EXPECT_EQ(names(j.at("fields")), schema_log());
  for (const Json& f : j.at("fields")) EXPECT_FALSE(f.at("unit").get<std::string>().empty()) << f.at("name");
}

TEST_F(RecordSchema, RunsCsvEndsWithTheNumberAndCountMetrics) {
  const std::vector<std::string> runs = lines(test::read_text(*dir_ / "runs.csv"));
  const std::vector<std::string> header = csv_cells(runs.at(0));
  const std::vector<std::string> metrics = schema_metrics(column);
  ASSERT_GE(header.size(), metrics.size());
  EXPECT_EQ(std::vector<std::string>(header.end() - static_cast<std::ptrdiff_t>(metrics.size()), header.end()), metrics);
  EXPECT_EQ(metric_columns(), metrics);
  for (std::size_t r = 1; r < runs.size(); ++r) EXPECT_EQ(csv_cells(runs[r]).size(), header.size());
}

TEST_F(RecordSchema, SummaryJsonHasTheSummarizedMetricsOfEveryGroup) {
  const Json j = Json::parse(test::read_text(*dir_ / "summary.json"));
  ASSERT_FALSE(j.at("by_controller").empty());
  ASSERT_FALSE(j.at("by_grid_point").empty());
  for (const char* groups : {"by_controller", "by_grid_point"}) {
    for (const Json& g : j.at(groups)) EXPECT_EQ(keys(g.at("metrics")), schema_metrics(summarized)) << groups;
  }
}

TEST_F(RecordSchema, ConfigTomlIsWrittenBesideTheLog) { EXPECT_TRUE(fs::is_regular_file(run_dir() / "config.toml")); }

TEST(RecordSchemaJson, SchemaCommandListsBothRecordsInOrder) {
  const Json j = Json::parse(schema_json());
  EXPECT_EQ(names(j.at("metrics")), schema_metrics(any));
  EXPECT_EQ(names(j.at("provenance")), schema_provenance());
  EXPECT_EQ(names(j.at("log")), schema_log());
  EXPECT_EQ(metric_names(), schema_metrics(any));
}

TEST(RecordSchemaJson, MetricSpecFindsEveryMetricAndRejectsOthers) {
  for (const std::string& n : schema_metrics(any)) EXPECT_EQ(metric_spec(n).name, n);
  EXPECT_THROW(metric_spec("rms_error_mm"), std::out_of_range);
  Metrics m;
  m.rms_u_V = 2.5;
  m.ticks = 7;
  EXPECT_EQ(metric_number(m, "rms_u_V"), 2.5);
  EXPECT_EQ(metric_number(m, "ticks"), 7.0);
  EXPECT_THROW(metric_number(m, "scenario"), std::out_of_range);  // text, not a number
}

// The numbers log_row_values gives (the Python module's columns) are the log row's
// columns but flags, in the schema's order: a row of distinct values comes back in place.
TEST(RecordSchemaValues, LogRowValuesAreTheLogColumnsButFlagsInOrder) {
  ASSERT_EQ(log_column_names().size(), kLogValueColumns + 1);
  EXPECT_EQ(log_column_names().back(), "flags");
  TickRecord r;
  r.t = 1.0;
  r.x = {2.0, 3.0, 4.0};
  const std::vector<double> values = [&] {
    const auto a = log_row_values(r);
    return std::vector<double>(a.begin(), a.end());
  }();
  EXPECT_EQ(values[0], 1.0);  // t
  EXPECT_EQ(values[1], 2.0);  // x
  EXPECT_EQ(values[2], 3.0);  // xdot
  EXPECT_EQ(values[3], 4.0);  // xddot
}

}  // namespace
}  // namespace ehagp
