// AtomicFile: nothing under the final name before commit(); the partial file
// is removed when the object dies uncommitted; an older file survives.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "ehagp/record/atomic_file.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "ehagp_atomic_XXXXXX").string();
    dir_ = mkdtemp(tmpl.data());
    path_ = (dir_ / "out.txt").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(AtomicFileTest, NothingUnderTheFinalNameBeforeCommit) {
  AtomicFile f(path_);
  f.stream() << "hello\n";
  f.stream().flush();
  EXPECT_FALSE(fs::exists(path_));
  EXPECT_TRUE(fs::exists(path_ + ".partial"));
  f.commit();
  EXPECT_TRUE(fs::exists(path_));
  EXPECT_FALSE(fs::exists(path_ + ".partial"));
  EXPECT_EQ(slurp(path_), "hello\n");
}

TEST_F(AtomicFileTest, PartialRemovedWithoutCommit) {
  {
    AtomicFile f(path_);
    f.stream() << std::string(100000, 'x');
  }
  EXPECT_FALSE(fs::exists(path_));
  EXPECT_FALSE(fs::exists(path_ + ".partial"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFileTest, PartialRemovedWhenAnExceptionUnwinds) {
  try {
    AtomicFile f(path_);
    f.stream() << "half";
    throw std::runtime_error("fault during the run");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFileTest, AnOlderFileSurvivesAnUncommittedWrite) {
  write_file_atomically(path_, "old\n");
  {
    AtomicFile f(path_);
    f.stream() << "new but incomplete";
  }
  EXPECT_EQ(slurp(path_), "old\n");
  write_file_atomically(path_, "new\n");
  EXPECT_EQ(slurp(path_), "new\n");
  EXPECT_FALSE(fs::exists(path_ + ".partial"));
}

TEST_F(AtomicFileTest, CannotCreateThrows) {
  EXPECT_THROW(AtomicFile((dir_ / "missing_dir" / "x.txt").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFileTest, FullDiskIsReportedAndNothingIsRenamed) {
  // /dev/full accepts the open and fails every write with ENOSPC. The partial
  // name is "<path>.partial", so the test needs a directory holding a
  // "x.partial" that is /dev/full: a symlink.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string p = (dir_ / "x").string();
  fs::create_symlink("/dev/full", p + ".partial");
  {
    AtomicFile f(p);
    f.stream() << std::string(1 << 20, 'y');
    EXPECT_THROW(f.commit(), std::runtime_error);
  }
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace ehagp
