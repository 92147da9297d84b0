// Replays every committed fuzzing input -- the seed corpora (fuzz/corpus/<target>/)
// and the inputs that once crashed a fuzzer (fuzz/regressions/<target>/) --
// through the same entry points as the libFuzzer targets (fuzz/fuzz_entry.hpp),
// so every `make test` (and the sanitizer run) exercises them without libFuzzer.
// A bug aborts the test with "ehagp fuzz: BUG: ..." (see fuzz_entry.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/fuzz_entry.hpp"

namespace {

namespace fs = std::filesystem;

struct FuzzInput {
  std::string target;  // "config", "voltage_csv", "sweep_spec", "run_log" or "datagram"
  fs::path path;
  std::string test_name;
};

std::vector<FuzzInput> inputs_of(const std::string& target) {
  std::vector<FuzzInput> out;
  for (const char* kind : {"regressions", "corpus"}) {
    const fs::path dir = fs::path(EHAGP_SOURCE_DIR) / "fuzz" / kind / target;
    if (!fs::is_directory(dir)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::string name = std::string(kind) + "_" + f.filename().string();
      for (char& c : name) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
      }
      out.push_back({target, f, name});
    }
  }
  return out;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzReplay : public ::testing::TestWithParam<FuzzInput> {};

TEST_P(FuzzReplay, InputIsHandledCleanly) {
  const FuzzInput& input = GetParam();
  const std::string bytes = read_bytes(input.path);
  SCOPED_TRACE(input.path.string());
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  if (input.target == "config") {
    EXPECT_NO_THROW(ehagp::fuzz::fuzz_config(data, bytes.size()));
  } else if (input.target == "sweep_spec") {
    EXPECT_NO_THROW(ehagp::fuzz::fuzz_sweep_spec(data, bytes.size()));
  } else if (input.target == "run_log") {
    EXPECT_NO_THROW(ehagp::fuzz::fuzz_run_log(data, bytes.size()));
  } else if (input.target == "datagram") {
    EXPECT_NO_THROW(ehagp::fuzz::fuzz_datagram(data, bytes.size()));
  } else {
    EXPECT_NO_THROW(ehagp::fuzz::fuzz_voltage_csv(data, bytes.size()));
  }
}

std::string input_name(const ::testing::TestParamInfo<FuzzInput>& info) { return info.param.test_name; }

INSTANTIATE_TEST_SUITE_P(Config, FuzzReplay, ::testing::ValuesIn(inputs_of("config")), input_name);
INSTANTIATE_TEST_SUITE_P(VoltageCsv, FuzzReplay, ::testing::ValuesIn(inputs_of("voltage_csv")), input_name);
INSTANTIATE_TEST_SUITE_P(SweepSpec, FuzzReplay, ::testing::ValuesIn(inputs_of("sweep_spec")), input_name);
INSTANTIATE_TEST_SUITE_P(RunLog, FuzzReplay, ::testing::ValuesIn(inputs_of("run_log")), input_name);
INSTANTIATE_TEST_SUITE_P(Datagram, FuzzReplay, ::testing::ValuesIn(inputs_of("datagram")), input_name);

// The committed corpora must not silently vanish (a wrong EHAGP_SOURCE_DIR, a moved folder).
TEST(FuzzCorpus, SeedCorporaArePresent) {
  EXPECT_GE(inputs_of("config").size(), 10U);
  EXPECT_GE(inputs_of("voltage_csv").size(), 10U);
  EXPECT_GE(inputs_of("sweep_spec").size(), 10U);
  EXPECT_GE(inputs_of("run_log").size(), 10U);
  EXPECT_GE(inputs_of("datagram").size(), 10U);
}

}  // namespace
