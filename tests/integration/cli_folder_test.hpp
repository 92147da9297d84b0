#pragma once
// A test fixture that runs the built CLI (cli_process.hpp, no shell) in a
// fresh temporary working folder, removed after the test.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "cli_process.hpp"

namespace ehagp::test {

class CliFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = scratch("cli");
    work_ = root_ / "work";
    fs::create_directory(work_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  CliResult cli(std::vector<std::string> args) { return run_cli({std::move(args), work_, {}, RLIM_INFINITY, 0}); }
  static bool python_with_matplotlib() {
    return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
  }

  fs::path root_;
  fs::path work_;
};

}  // namespace ehagp::test
