// libFuzzer target (issue 16): bytes as a run log read by fit-gp (LogTable::read, logged_gp_pairs).
// See fuzz_entry.hpp for what counts as a bug.
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ehagp::fuzz::fuzz_run_log(data, size);
  return 0;
}
