// libFuzzer entry point for the bridge decoder (see run_fuzz.sh).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kiln::bridge::fuzz::decode_everything(data, size);
  return 0;
}
