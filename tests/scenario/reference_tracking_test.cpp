// Issue 17: cobem2019-tuned's controller (SMC+GP) tracks each new reference
// kind in closed loop: it does not diverge, its RMS error stays within twice
// the value measured when the kind was added, and it beats plain SMC by at
// least 2x. csv: the paper's cosine read from a file of positions only (the
// derivatives estimated) tracks as well as the analytic cosine.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>

#include "ehagp/io/config_file.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

Metrics run_with(Scenario s, const char* controller) {
  select_controller(s, controller);
  return run_scenario(s).metrics;
}

// Measured RMS e of SMC+GP when the kind was added (mm): the bound is twice that.
void expect_tracks(const Scenario& s, double measured_mm, const std::string& what) {
  const Metrics gp = run_with(s, "smc-gp");
  const Metrics smc = run_with(s, "smc");
  ASSERT_FALSE(gp.diverged) << what << ": " << gp.diverged_reason;
  EXPECT_LT(gp.rms_error_m, 2.0 * measured_mm * 1e-3) << what;
  EXPECT_LT(gp.rms_error_m, 0.5 * smc.rms_error_m) << what;
  EXPECT_LT(gp.rms_error_m, 0.1 * s.trajectory.range_m()) << what;
}

TEST(ReferenceTracking, Step) { expect_tracks(builtin_scenario("cobem2019-step"), 2.89, "step"); }

TEST(ReferenceTracking, Chirp) { expect_tracks(builtin_scenario("cobem2019-chirp"), 1.18, "chirp"); }

TEST(ReferenceTracking, Square) {
  Scenario s = builtin_scenario("cobem2019-tuned");
  apply_overrides(s, {"trajectory.kind=square", "trajectory.amplitude_m=0.05", "trajectory.rise_time_s=3",
                      "trajectory.period_s=20", "simulation.duration_s=60"});
  expect_tracks(s, 4.42, "square");
}

TEST(ReferenceTracking, Multisine) {
  Scenario s = builtin_scenario("cobem2019-tuned");
  apply_overrides(s, {"trajectory.kind=multisine", "trajectory.amplitudes_m=[0.03, 0.01]",
                      "trajectory.frequencies_hz=[0.03, 0.11]", "trajectory.phases_rad=[0, 0]",
                      "simulation.duration_s=60"});
  expect_tracks(s, 5.13, "multisine");
}

TEST(ReferenceTracking, CsvOfTheCosineTracksAsTheCosine) {
  const fs::path dir = fs::temp_directory_path() / ("ehagp_reference_tracking_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "cosine.csv");
    csv << "t,xd\n";
    for (int i = 0; i <= 3000; ++i) {  // 100 Hz, positions only
      char row[80];
      std::snprintf(row, sizeof row, "%.17g,%.17g\n", 0.01 * i, 0.2 * (1.0 - std::cos(std::numbers::pi * 0.01 * i / 15.0)));
      csv << row;
    }
    std::ofstream(dir / "ref.toml") << "[scenario]\nbase = \"cobem2019-tuned\"\n[simulation]\nduration_s = 30.0\n"
                                       "[trajectory]\nkind = \"csv\"\nfile = \"cosine.csv\"\n";
  }
  const Scenario from_file = load_scenario_file((dir / "ref.toml").string(), Scenario{});
  Scenario analytic = builtin_scenario("cobem2019-tuned");
  analytic.simulation.duration_s = 30.0;
  const Metrics a = run_with(analytic, "smc-gp");
  const Metrics f = run_with(from_file, "smc-gp");
  fs::remove_all(dir);
  ASSERT_FALSE(f.diverged) << f.diverged_reason;
  EXPECT_NEAR(f.rms_error_m, a.rms_error_m, 0.2 * a.rms_error_m);
  expect_tracks(from_file, a.rms_error_m * 1e3, "csv");
}

}  // namespace
}  // namespace ehagp
