#pragma once
// The decoder fuzz harness (run_fuzz.sh builds it with libFuzzer; fuzz_corpus_test.cpp replays the
// corpus in every build). Input layout:
//   byte 0   flags: bit 0 fix sequence numbers, bit 1 fix payload sizes, bit 2 cloud cells,
//            bit 3 feed the fluid side (else the controller side), bit 4 a version-2 session
//            (a one-frame message with the PACKED flag is split into its records)
//   then records: u8 n (1 + n % 2 frames), then n times (u16 length, bytes)
// Every body decoder also runs on the whole input after the flags byte.
#include <cstddef>
#include <cstdint>

namespace kiln::bridge::fuzz {

/// Decodes and checks everything in `data`; any failure must be a BridgeError, never a crash,
/// a sanitizer report or an allocation the input sizes did not pay for.
void decode_everything(const std::uint8_t* data, std::size_t size);

}  // namespace kiln::bridge::fuzz
