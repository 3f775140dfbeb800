// libFuzzer entry point for the telos packet parsers (built by the `fuzz` preset):
//   build/fuzz/tests/hardware/fuzz/telos_packet_fuzz -runs=N build/fuzz/corpus \
//       tests/hardware/fuzz/corpus
#include <cstddef>
#include <cstdint>

#include "packet_fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  telos::hardware::fuzz::check_with_resigned(std::span<const std::uint8_t>(data, size));
  return 0;
}
