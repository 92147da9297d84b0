// trajectory.kind = "csv" through the scenario loader: the file found beside
// the scenario file, the samples of a known function reproduced, the dump
// loading back, and an InputError naming file:line for each malformed file.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include "ehagp/control/trajectory.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/reference_csv.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

class ReferenceCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ehagp_reference_csv_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "scenarios");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string error_of(const std::string& text) const {
    try {
      read_reference_csv(write("bad.csv", text).string(), 0.05);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir_;
};

// The paper's cosine 0.2 [1 - cos(pi t / 15)] with its derivatives, at 10 Hz for 30 s.
std::string cosine_csv() {
  const double w = std::numbers::pi / 15.0;
  std::string s = "t,xd,xd_dot,xd_ddot,xd_dddot\n";
  for (int i = 0; i <= 300; ++i) {
    const double t = 0.1 * i;
    char row[200];
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g,%.17g\n", t, 0.2 * (1 - std::cos(w * t)),
                  0.2 * w * std::sin(w * t), 0.2 * w * w * std::cos(w * t), -0.2 * w * w * w * std::sin(w * t));
    s += row;
  }
  return s;
}

TEST_F(ReferenceCsv, FileBesideTheScenarioReproducesTheFunction) {
  write("scenarios/cosine.csv", cosine_csv());
  const fs::path toml = write("scenarios/ref.toml", "[trajectory]\nkind = \"csv\"\nfile = \"cosine.csv\"\n");
  const Scenario s = load_scenario_file(toml.string(), Scenario{});  // from a working directory elsewhere
  EXPECT_EQ(s.trajectory.file, (dir_ / "scenarios" / "cosine.csv").lexically_normal().string());
  ASSERT_TRUE(s.trajectory.samples);
  EXPECT_TRUE(s.trajectory.samples->derivatives_given());
  EXPECT_NEAR(s.trajectory.max_abs_position_m(), 0.4, 1e-9);
  EXPECT_NEAR(s.trajectory.range_m(), 0.4, 1e-9);
  const Trajectory tr(s.trajectory);
  const double w = std::numbers::pi / 15.0;
  for (const double t : {0.05, 1.234, 7.5, 15.0, 22.22, 29.95}) {
    EXPECT_NEAR(tr(t).position, 0.2 * (1 - std::cos(w * t)), 1e-12) << t;
    EXPECT_NEAR(tr(t).jerk, -0.2 * w * w * w * std::sin(w * t), 1e-9) << t;
  }
  // The dump names the file absolutely, so a run folder's config.toml loads from anywhere.
  Scenario again;
  apply_toml(again, dump_scenario_toml(s), "dump.toml");
  ASSERT_TRUE(again.trajectory.samples);
  EXPECT_EQ(Trajectory(again.trajectory)(3.3).position, tr(3.3).position);
  // A new smoothing_s re-reads a file without derivatives; with them the samples are kept.
  Scenario changed = s;
  apply_override(changed, "trajectory.smoothing_s=0.2");
  EXPECT_EQ(changed.trajectory.samples, s.trajectory.samples);
}

TEST_F(ReferenceCsv, MalformedFilesNameTheLine) {
  EXPECT_NE(error_of("").find("bad.csv:1: the file is empty"), std::string::npos) << error_of("");
  EXPECT_NE(error_of("t,x\n0,0\n").find(":1: the header (2 cell(s)) is not the expected one: cell 2 should be \"xd\""),
            std::string::npos)
      << error_of("t,x\n0,0\n");
  const std::string backwards = "t,xd\n0,0\n0.1,0\n0.1,0\n0.3,0\n";
  EXPECT_NE(error_of(backwards).find(":4: t is not after the row before"), std::string::npos) << error_of(backwards);
  const std::string inf = "t,xd\n0,0\n0.1,inf\n";
  EXPECT_NE(error_of(inf).find(":3: cell 2 (xd) is not a finite number"), std::string::npos) << error_of(inf);
  const std::string wide = "t,xd\n0,0,1\n";
  EXPECT_NE(error_of(wide).find(":2: the row does not have 2 cells"), std::string::npos) << error_of(wide);
  const std::string short_file = "t,xd\n0,0\n0.1,0\n";
  EXPECT_NE(error_of(short_file).find("2 sample(s): a reference needs at least 4"), std::string::npos)
      << error_of(short_file);
  EXPECT_NE(error_of(std::string("t,xd\n0,\0", 9)).find(":2: contains a NUL byte"), std::string::npos);
  try {
    read_reference_csv(dir_.string(), 0.05);
    ADD_FAILURE() << "a directory was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a regular file"), std::string::npos) << e.what();
  }
}

TEST_F(ReferenceCsv, TheLoaderLocatesTheFileField) {
  const fs::path toml = write("scenarios/missing.toml", "[trajectory]\nkind = \"csv\"\nfile = \"nope.csv\"\n");
  try {
    load_scenario_file(toml.string(), Scenario{});
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.toml:3: trajectory.file: "), std::string::npos) << e.what();
  }
  write("scenarios/sparse.csv", "t,xd\n0,0\n1,0\n2,0\n3,0\n4,0\n");
  const fs::path narrow =
      write("scenarios/narrow.toml", "[trajectory]\nkind = \"csv\"\nfile = \"sparse.csv\"\nsmoothing_s = 0.5\n");
  try {
    load_scenario_file(narrow.string(), Scenario{});
    ADD_FAILURE() << "a window without samples was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("narrow.toml:4: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("holds only 1 sample(s)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ehagp
