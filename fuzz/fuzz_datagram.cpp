// libFuzzer target (issue 24): bytes as rig datagrams (decode, encode, the
// session binding and the hardware protection). See fuzz_entry.hpp.
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ehagp::fuzz::fuzz_datagram(data, size);
  return 0;
}
