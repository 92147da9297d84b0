// refuse_outputs_over_inputs (issue 24, item 5): an output is refused when it is
// an input by device and inode -- the same path, a symbolic link, a hard link, a
// folder under another name -- or when two outputs are one file; distinct files,
// outputs that do not exist yet and empty paths pass.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ehagp/io/errors.hpp"
#include "ehagp/io/file_roles.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

class FileRoles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "ehagp_roles_XXXXXX").string();
    dir_ = mkdtemp(tmpl.data());
    std::ofstream(dir_ / "in.csv") << "t,u\n";
    std::ofstream(dir_ / "other.csv") << "t,u\n";  // the same bytes, another file
    fs::create_directory(dir_ / "shard");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string p(const char* name) const { return (dir_ / name).string(); }
  // The message, or "" when accepted.
  static std::string refusal(const std::vector<RolePath>& outputs, const std::vector<RolePath>& inputs) {
    try {
      refuse_outputs_over_inputs(outputs, inputs);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(FileRoles, TheInputUnderAnyNameIsRefused) {
  fs::create_symlink("in.csv", dir_ / "soft.csv");
  ASSERT_EQ(link(p("in.csv").c_str(), p("hard.csv").c_str()), 0);
  fs::create_directory_symlink("shard", dir_ / "alias");
  for (const char* out : {"in.csv", "soft.csv", "hard.csv"}) {
    const std::string m = refusal({{p(out), "--out"}}, {{p("other.csv"), "a"}, {p("in.csv"), "the log"}});
    EXPECT_NE(m.find("--out " + p(out) + " is the input file " + p("in.csv") + " (the log: the same file by device and inode)"), std::string::npos) << m;
  }
  const std::string m = refusal({{p("alias"), "the output folder"}}, {{p("shard"), "a shard"}});
  EXPECT_NE(m.find("is the input folder"), std::string::npos) << m;
  EXPECT_NE(refusal({{(dir_ / "alias" / ".." / "in.csv").string(), "--out"}}, {{p("in.csv"), "x"}}), "");
}

TEST_F(FileRoles, TwoOutputsThatAreOneFileAreRefused) {
  const std::string existing = refusal({{p("other.csv"), "--out"}, {p("other.csv"), "the figure data"}}, {});
  EXPECT_NE(existing.find("are the same file"), std::string::npos) << existing;
  const std::string fresh = refusal({{p("new.csv"), "--out"}, {(dir_ / "." / "new.csv").string(), "the data"}}, {});
  EXPECT_NE(fresh.find("are the same file"), std::string::npos) << fresh;
}

TEST_F(FileRoles, DistinctNewAndEmptyPathsPass) {
  EXPECT_EQ(refusal({{p("other.csv"), "--out"}, {p("new.png"), "fig"}, {"", "none"}},
                    {{p("in.csv"), "log"}, {"", "none"}, {p("missing.toml"), "--config"}}),
            "");
}

}  // namespace
}  // namespace ehagp
