// libFuzzer target (issue 16): bytes as a sweep spec (ehagp::parse_sweep_spec, then the plan).
// See fuzz_entry.hpp for what counts as a bug.
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ehagp::fuzz::fuzz_sweep_spec(data, size);
  return 0;
}
