// Issue 6: a table of bad inputs given to the built CLI (config files from
// tests/data/bad_inputs/, --set values, CSV voltage files, CLI usage), each
// asserting the exit code and a fragment of stderr, and that nothing was
// written to the output folder. Every row runs in a fresh working directory.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kData = EHAGP_TEST_DATA_DIR "/bad_inputs/";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

struct BadInput {
  const char* name;
  std::string args;  // after the program name; "@" is replaced by the fixture folder
  int exit_code;
  std::vector<std::string> fragments;  // each must appear in stderr; "@" as above
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

std::string expand(std::string s) {
  for (std::size_t i = s.find('@'); i != std::string::npos; i = s.find('@', i + kData.size())) {
    s.replace(i, 1, kData);
  }
  return s;
}

// Config files, through `run` so that "nothing written to --out" is checked too.
std::vector<BadInput> config_rows() {
  const auto row = [](const char* name, const char* file, std::vector<std::string> frags) {
    std::vector<std::string> f{std::string("@") + file};  // the message names the file
    f.insert(f.end(), frags.begin(), frags.end());
    return BadInput{name, std::string("run --config @") + file + " --out out", 2, f};
  };
  return {
      row("cfg_unknown_key", "unknown_key.toml", {"unknown_key.toml:4: plant.load_mas_kg", "not a known key"}),
      row("cfg_unknown_section", "unknown_section.toml", {":1: [plnt]", "not a known section"}),
      row("cfg_top_level_value", "top_level_value.toml", {":1: lambda", "top level"}),
      row("cfg_string_for_number", "string_for_number.toml", {":2: controller.lambda", "must be a number"}),
      row("cfg_float_for_integer", "float_for_integer.toml", {":2: gp.window", "must be an integer"}),
      row("cfg_array_for_scalar", "array_for_scalar.toml", {":2: controller.phi", "an array"}),
      row("cfg_nan", "nan_value.toml", {":2: controller.lambda", "finite"}),
      row("cfg_inf", "inf_value.toml", {":2: plant.supply_pressure_Pa", "finite"}),
      row("cfg_negative_mass", "negative_mass.toml", {":2: plant.load_mass_kg", "-50", "> 0"}),
      row("cfg_zero_density", "zero_density.toml", {":2: plant.fluid_density_kg_m3", "> 0"}),
      row("cfg_deadzone_crossed", "deadzone_crossed.toml", {":2: plant.deadzone_left_V", "less than"}),
      row("cfg_phi_zero", "phi_zero.toml", {":2: controller.phi", "> 0"}),
      row("cfg_lambda_negative", "lambda_negative.toml", {":2: controller.lambda", "> 0"}),
      row("cfg_gp_window_zero", "gp_window_zero.toml", {":2: gp.window = 0", ">= 1"}),
      row("cfg_gp_window_negative", "gp_window_negative.toml", {":2: gp.window", "out of range"}),
      row("cfg_rate_ratio", "rate_ratio.toml", {":2: simulation.sim_rate_hz", "integer"}),
      row("cfg_trajectory_stroke", "trajectory_beyond_stroke.toml", {"divergence.max_abs_position_m"}),
      row("cfg_unknown_kind", "unknown_trajectory_kind.toml", {":2: trajectory.kind", "triangle", "point-to-point"}),
      // Issue 17: the reference file of trajectory.kind = "csv", found beside the scenario file.
      row("cfg_reference_non_monotonic", "reference_non_monotonic.toml",
          {"reference_non_monotonic.csv:4: ", "increase strictly"}),
      row("cfg_reference_too_short", "reference_too_short.toml", {"reference_too_short.csv", "3 sample(s)", "at least 4"}),
      // Issue 24, item 15: the messages name the line and the cell, never the file's text.
      row("cfg_reference_non_finite", "reference_non_finite.toml", {"reference_non_finite.csv:3: ", "cell 2 (xd)", "finite"}),
      row("cfg_reference_header", "reference_header.toml",
          {"reference_header.csv:1: ", "cell 1 should be \"t\"", "t,xd"}),
      row("cfg_reference_missing", "reference_missing.toml", {":3: trajectory.file", "does_not_exist.csv", "not a regular file"}),
      row("cfg_reference_no_file", "reference_no_file.toml", {"trajectory.file is empty"}),
      row("cfg_unknown_compensator", "unknown_compensator.toml", {":2: controller.compensator", "magic"}),
      row("cfg_unknown_integrator", "unknown_integrator.toml", {":2: simulation.integrator", "rk4, cvode"}),
      row("cfg_unknown_discretization", "unknown_discretization.toml", {":2: differentiator.discretization", "rk"}),
      row("cfg_differentiator_order", "differentiator_order.toml", {":2: differentiator.order", "[1, 5]"}),
      row("cfg_unknown_feature", "unknown_feature.toml", {":2: gp.features", "\"q\""}),
      row("cfg_feature_scales", "feature_scales_mismatch.toml", {":2: gp.feature_scales", "one per"}),
      row("cfg_sensor_noise", "sensor_noise_negative.toml", {":2: sensor.noise_std_m", ">= 0"}),
      row("cfg_duration_negative", "duration_negative.toml", {":2: simulation.duration_s"}),
      row("cfg_duplicate_key", "duplicate_key.toml", {":3: ", "lambda"}),
      row("cfg_duplicate_section", "duplicate_section.toml", {":4: ", "plant"}),
      row("cfg_syntax_error", "syntax_error.toml", {":1: "}),
      row("cfg_empty", "empty.toml", {"empty"}),
      row("cfg_whitespace_only", "whitespace_only.toml", {"empty"}),
      row("cfg_binary", "binary.toml", {"NUL"}),
      row("cfg_missing_file", "does_not_exist.toml", {"cannot open"}),
      // Issue 16, item 15: the quoted key named plainly.
      row("cfg_duplicate_quoted_key", "duplicate_quoted_key.toml", {":3: lambda is given twice"}),
      row("cfg_number_out_of_range", "number_out_of_range.toml", {":2: lambda = 1e400 is out of range"}),
  };
}

std::vector<BadInput> set_rows() {
  const auto row = [](const char* name, const char* assignment, std::vector<std::string> frags) {
    frags.insert(frags.begin(), "--set");
    return BadInput{name, std::string("run --scenario cobem2019-tuned --out out --set '") + assignment + "'", 2, frags};
  };
  return {
      row("set_lambda_zero", "controller.lambda=0", {"controller.lambda", "> 0"}),
      row("set_malformed", "foo", {"expected section.key=value"}),
      row("set_no_value_separator", "controller.lambda", {"expected section.key=value"}),
      row("set_unknown_section", "a.b=1", {"[a]", "not a known section"}),
      row("set_unknown_key", "controller.nope=1", {"controller.nope", "not a known key"}),
      row("set_string_for_number", "controller.lambda=abc", {"controller.lambda", "must be a number"}),
      row("set_nan", "controller.phi=nan", {"controller.phi", "finite"}),
      row("set_unknown_kind", "trajectory.kind=triangle", {"trajectory.kind", "triangle"}),
      row("set_lengthscales_count", "gp.lengthscales=[1.0, 2.0]", {"lengthscales", "2 entries"}),
      row("set_rate_ratio", "simulation.control_rate_hz=300", {"integer"}),
      row("set_window_float", "gp.window=2.5", {"gp.window", "must be an integer"}),
      row("set_window_huge", "gp.window=100000000", {"gp.window = 100000000", "<= 5000"}),
      row("set_stroke", "divergence.max_abs_position_m=0.1", {"divergence.max_abs_position_m"}),
      // Issue 16, item 15: a number beyond double is out of range, not "not a number".
      row("set_number_out_of_range", "controller.lambda=1e400", {"controller.lambda", "out of range"}),
      // Issue 16, item 18: one --set is one line.
      row("set_newline", "gp.window=3\n[plant]\nload_mass_kg = -1", {"gp.window=3...", "line break"}),
      row("set_tracking_bound_negative", "divergence.max_error_per_range=-1", {"divergence.max_error_per_range"}),
  };
}

// CSV voltage inputs through `simulate`; the output file must not appear.
std::vector<BadInput> csv_rows() {
  const auto row = [](const char* name, const char* file, std::vector<std::string> frags) {
    std::vector<std::string> f{std::string("@") + file};
    f.insert(f.end(), frags.begin(), frags.end());
    return BadInput{name, std::string("simulate --input @") + file + " --out x.csv", 2, f};
  };
  return {
      row("csv_missing_header", "csv_missing_header.csv", {":1: ", "t,u"}),
      row("csv_wrong_header", "csv_wrong_header.csv", {":1: ", "time,volt"}),
      row("csv_three_columns", "csv_three_columns.csv", {":3: ", "two columns"}),
      row("csv_non_numeric", "csv_non_numeric.csv", {":3: ", "high", "not a number"}),
      row("csv_nan", "csv_nan.csv", {":3: ", "finite"}),
      row("csv_inf", "csv_inf.csv", {":3: ", "finite"}),
      row("csv_non_increasing", "csv_non_increasing.csv", {":4: ", "does not increase"}),
      row("csv_zero_rows", "csv_zero_rows.csv", {"no data rows"}),
      row("csv_empty", "csv_empty.csv", {":1: ", "empty"}),
      row("csv_long_line", "csv_long_line.csv", {":2: ", "longer than"}),
      row("csv_nul_byte", "csv_nul_byte.csv", {":3: ", "NUL"}),
      row("csv_missing_file", "does_not_exist.csv", {"cannot open"}),
      // Issue 16, item 19: 1e6 s at 500 Hz is about 75 GB of CSV.
      row("csv_output_too_large", "csv_long_span.csv", {"--out x.csv (", "would write about 68 GB", "--force"}),
  };
}

// Logs read by `fit-gp` (io/log_table.hpp), and its options on a valid log.
std::vector<BadInput> log_rows() {
  const auto row = [](const char* name, const std::string& args, std::vector<std::string> frags) {
    return BadInput{name, "fit-gp " + args, 2, std::move(frags)};
  };
  return {
      row("log_not_a_log", "@csv_non_numeric.csv", {"@csv_non_numeric.csv:1: ", "missing column(s)", "ehagp run"}),
      row("log_empty", "@empty.toml", {"@empty.toml:1: ", "empty"}),
      row("log_bad_cell", "@log_bad_cell.csv", {"@log_bad_cell.csv:4: ", "column u", "\"high\"", "not a number"}),
      row("log_missing_file", "@does_not_exist.csv", {"cannot open the log"}),
      row("log_unknown_feature", "@log_short.csv --features s,pressure", {"--features", "pressure", "u_prev"}),
      row("log_unknown_prior_mean", "@log_short.csv --prior-mean magic", {"--prior-mean", "\"magic\"", "one of zero, held-input"}),
      row("log_max_points", "@log_short.csv --max-points 0", {"--max-points", ">= 2"}),
      // Issue 16, item 17: times that go backwards are not one run's log.
      row("log_time_backwards", "@log_backwards_time.csv", {"@log_backwards_time.csv: data row 3", "does not increase"}),
      // Issue 16, item 15: a directory is named as one, not as an empty file.
      row("log_directory", "@", {"is a directory"}),
  };
}

std::vector<BadInput> usage_rows() {
  return {
      {"cli_no_subcommand", "", 2, {"subcommand", "Usage"}},
      {"cli_unknown_subcommand", "frobnicate", 2, {"Usage"}},
      {"cli_unknown_option", "run --bogus", 2, {"--bogus", "Usage"}},
      {"cli_missing_required_option", "simulate --out out/x.csv", 2, {"--input", "required"}},
      {"cli_option_without_value", "run --out", 2, {"--out"}},
      {"cli_scenario_and_config", "run --scenario cobem2019 --config @empty.toml --out out", 2, {"excludes"}},
      {"cli_unknown_controller", "run --controller pid --out out", 2, {"--controller", "pid", "smc-gp"}},
      {"cli_unknown_scenario", "run --scenario nope --out out", 2, {"--scenario", "nope", "cobem2019-tuned"}},
      {"cli_two_subcommands", "params config", 2, {"Usage"}},
      {"rig_sim_missing_listen", "rig-sim --out out", 2, {"--listen", "required"}},
      {"rig_sim_host_name", "rig-sim --listen localhost:5600 --out out", 2, {"--listen", "localhost", "A.B.C.D:PORT"}},
      {"rig_sim_bad_port", "rig-sim --listen 127.0.0.1:70000 --out out", 2, {"70000", "1..65535"}},
      {"rig_sim_watchdog_zero", "rig-sim --listen 127.0.0.1:5600 --watchdog 0 --out out", 2, {"--watchdog", ">= 1"}},
      {"rig_sim_u_max_zero", "rig-sim --listen 127.0.0.1:5600 --u-max 0 --out out", 2, {"--u-max", "> 0 V"}},
      {"rig_sim_wait_overflow", "rig-sim --listen 127.0.0.1:5600 --wait 1e10 --out out", 2, {"--wait", "(0, 1e6] s"}},
      {"rig_sim_sensor_fault_unknown", "rig-sim --listen 127.0.0.1:5600 --sensor-fault stuck --out out", 2,
       {"--sensor-fault", "none, nan, stale"}},
      // Issue 16 (items 12, 13, 15, 19, 20).
      {"cli_config_directory", "run --config @ --out out", 2, {"is a directory"}},
      {"cli_spec_directory", "sweep @", 2, {"is a directory", "sweep spec"}},
      {"cli_voltage_directory", "simulate --input @ --out x.csv", 2, {"is a directory"}},
      {"cli_sweep_name_dotdot", "sweep @sweep_name_dotdot.toml", 2, {"sweep.name", "../../escaped", "no '..'"}},
      {"cli_run_out_empty", "run --set simulation.duration_s=0.1 --out ''", 2, {"--out is empty"}},
      {"cli_simulate_out_empty", "simulate --input @csv_long_span.csv --out ''", 2, {"--out is empty"}},
      {"cli_run_output_too_large",
       "run --set simulation.duration_s=1e6 --set simulation.sim_rate_hz=1000 --out out", 2,
       {"out/log.csv would write about 39 GB", "--force"}},
      {"cli_compare_output_too_large", "compare --set simulation.duration_s=5e5 --out out", 2,
       {"out/<controller>/log.csv would write about", "--force"}},
      // An input error is reported even when --out's folder does not exist (nothing is created).
      {"cli_input_error_before_output_folder", "simulate --input @csv_nan.csv --out nodir/x.csv", 2, {":3: ", "finite"}},
  };
}

std::vector<BadInput> all_rows() {
  std::vector<BadInput> rows;
  for (auto part : {config_rows(), set_rows(), csv_rows(), log_rows(), usage_rows()}) rows.insert(rows.end(), part.begin(), part.end());
  return rows;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitCodeAndMessage) {
  const BadInput& b = GetParam();
  std::string tmpl = (fs::temp_directory_path() / "ehagp_bad_input_XXXXXX").string();
  const fs::path root = mkdtemp(tmpl.data());
  const fs::path work = root / "work";
  fs::create_directory(work);
  const std::string cmd = "cd '" + work.string() + "' && '" EHAGP_CLI_PATH "' " + expand(b.args) + " > '" +
                          (root / "out.txt").string() + "' 2> '" + (root / "err.txt").string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  const std::string err = slurp(root / "err.txt");
  ASSERT_TRUE(WIFEXITED(status)) << cmd;
  EXPECT_EQ(WEXITSTATUS(status), b.exit_code) << cmd << "\nstderr:\n" << err;
  for (const std::string& f : b.fragments) {
    EXPECT_NE(err.find(expand(f)), std::string::npos) << "missing \"" << expand(f) << "\" in stderr:\n" << err;
  }
  // One line of diagnosis at least, never a crash trace, and nothing written.
  EXPECT_EQ(err.rfind("ehagp: ", 0), 0U) << err;
  EXPECT_TRUE(fs::is_empty(work)) << "the working directory is not empty after: " << cmd;
  std::error_code ec;
  fs::remove_all(root, ec);
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputTest, ::testing::ValuesIn(all_rows()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(BadInputTable, HasAtLeastFortyRows) { EXPECT_GE(all_rows().size(), 40U); }

// Issue 16 added 17 rows to the 74 of issue 6.
TEST(BadInputTable, HoldsTheRowsOfIssue16) { EXPECT_GE(all_rows().size(), 91U); }

// BUG (apps/ehagp/main.cpp, CLI11 with require_subcommand(1, 1)): an unknown
// subcommand is reported as "A subcommand is required", which does not name
// the word the user typed. Expected the message to name "frobnicate" (e.g.
// CLI11's "The following argument was not expected: frobnicate").
// Expected to fail until fixed.
TEST(BadInputMessages, UnknownSubcommandIsNamed) {
  std::string tmpl = (fs::temp_directory_path() / "ehagp_bad_input_XXXXXX").string();
  const fs::path root = mkdtemp(tmpl.data());
  const std::string cmd = "cd '" + root.string() + "' && '" EHAGP_CLI_PATH "' frobnicate > /dev/null 2> err.txt";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = slurp(root / "err.txt");
  EXPECT_NE(err.find("frobnicate"), std::string::npos) << err;
  std::error_code ec;
  fs::remove_all(root, ec);
}

}  // namespace
