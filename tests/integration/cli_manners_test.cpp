// Issue 17 item 4, CLI manners: a mistyped command, section or --set key gets
// the closest allowed name as "did you mean"; --help shows the defaults a
// command runs with; `make clean` removes build outputs and keeps out/.
// Each test runs the built CLI (without a shell) in a fresh temporary folder.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "cli_folder_test.hpp"

namespace ehagp::test {
namespace {

using CliManners = CliFolderTest;

TEST_F(CliManners, MistypedCommandSuggestsTheClosest) {
  const CliResult r = cli({"comapre"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command \"comapre\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(did you mean \"compare\"?)"), std::string::npos) << r.err;
  const CliResult far = cli({"xyzzy"});
  EXPECT_EQ(far.code, 2);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;  // no guess for a word close to nothing
}

TEST_F(CliManners, MistypedSetKeyAndSectionSuggestTheClosest) {
  CliResult r = cli({"config", "--dump", "--set", "simulation.durationn=1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("simulation.durationn is not a known key"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(did you mean \"duration_s\"?)"), std::string::npos) << r.err;
  r = cli({"config", "--dump", "--set", "simulaton.duration_s=1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("(did you mean \"simulation\"?)"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(CliManners, HelpShowsTheDefaults) {
  for (const auto& [command, shown] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"compare", {"--scenario TEXT=cobem2019-tuned", "--out TEXT=out/compare"}},
           {"run", {"--scenario TEXT=cobem2019-tuned", "--out TEXT=out/run"}},
           {"params", {"--scenario TEXT=cobem2019"}},
           {"reproduce", {"--out TEXT=out/reproduce"}}}) {
    const CliResult r = cli({command, "--help"});
    EXPECT_EQ(r.code, 0) << command;
    for (const std::string& s : shown) EXPECT_NE(r.out.find(s), std::string::npos) << command << ": " << r.out;
  }
}

// `make clean` in a folder holding a copy of the Makefile, build/ and out/: build/ goes, out/ (the user's
// runs) stays; `make clean-out` removes out/. The paths are mkdtemp's, no user text reaches the shell.
TEST_F(CliManners, MakeCleanKeepsOut) {
  fs::copy_file(fs::path(EHAGP_SOURCE_DIR) / "Makefile", work_ / "Makefile");
  for (const char* d : {"build/release", "out/run"}) fs::create_directories(work_ / d);
  write_text(work_ / "out" / "run" / "log.csv", "t\n0\n");
  const std::string make = "make -s -C '" + work_.string() + "' ";
  ASSERT_EQ(std::system((make + "clean").c_str()), 0);
  EXPECT_FALSE(fs::exists(work_ / "build"));
  EXPECT_TRUE(fs::exists(work_ / "out" / "run" / "log.csv"));
  ASSERT_EQ(std::system((make + "clean-out").c_str()), 0);
  EXPECT_FALSE(fs::exists(work_ / "out"));
  EXPECT_TRUE(fs::exists(work_ / "Makefile"));
}

}  // namespace
}  // namespace ehagp::test
