#include <gtest/gtest.h>

#include <cstring>

#include "connection/link.hpp"
#include "message/header.hpp"
#include "support/error_code.hpp"

namespace kiln::bridge::wire {
namespace {

using testing::code_of;

Header sample() {
  Header h;
  h.type = MessageType::field;
  h.sequence = 7;
  h.window = 3;
  h.array = 2;
  h.t = 0.25;
  h.dT = 0.125;
  h.total = 100;
  h.offset = 40;
  h.chunk_index = 1;
  h.chunk_count = 3;
  h.payload_bytes = 320;
  return h;
}

std::span<const std::byte> as_span(const std::array<std::byte, header_bytes>& a) { return a; }

TEST(Header, RoundTripsEveryFieldAtTheDocumentedOffsets) {
  const Header h = sample();
  const auto bytes = encode(h);
  // PROTOCOL.md section 3.1: magic "KLNB" at 0, type at 6, window at 16, t at 32, payload_bytes at 72.
  EXPECT_EQ(std::memcmp(bytes.data(), "KLNB", 4), 0);
  std::uint16_t type = 0;
  std::memcpy(&type, bytes.data() + 6, 2);
  EXPECT_EQ(type, 6);
  std::uint64_t window = 0;
  std::memcpy(&window, bytes.data() + 16, 8);
  EXPECT_EQ(window, 3u);
  double t = 0;
  std::memcpy(&t, bytes.data() + 32, 8);
  EXPECT_EQ(t, 0.25);
  std::uint32_t payload = 0;
  std::memcpy(&payload, bytes.data() + 72, 4);
  EXPECT_EQ(payload, 320u);
  EXPECT_EQ(decode_header(as_span(bytes), 320, 1 << 20, 1, 1), h);
}

TEST(Header, RejectsTruncatedOversizedAndForeignFrames) {
  const auto bytes = encode(sample());
  const std::span<const std::byte> all(bytes);
  EXPECT_EQ(code_of([&] { (void)decode_header(all.first(40), 320, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  std::vector<std::byte> longer(bytes.begin(), bytes.end());
  longer.resize(96);
  EXPECT_EQ(code_of([&] { (void)decode_header(longer, 320, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  std::vector<std::byte> garbage(80, std::byte{0x5a});
  EXPECT_EQ(code_of([&] { (void)decode_header(garbage, 320, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  // The payload frame must have exactly the announced size, and no more than the limit.
  EXPECT_EQ(code_of([&] { (void)decode_header(all, 319, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  EXPECT_EQ(code_of([&] { (void)decode_header(all, 321, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  EXPECT_EQ(code_of([&] { (void)decode_header(all, std::nullopt, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  EXPECT_EQ(code_of([&] { (void)decode_header(all, 320, 256, 1, 1); }), ErrorCode::frame_too_large);
}

TEST(Header, ChecksVersionFlagsAndReservedTypes) {
  Header h = sample();
  h.version = 2;
  auto b = encode(h);
  EXPECT_EQ(code_of([&] { (void)decode_header(as_span(b), 320, 1 << 20, 1, 1); }), ErrorCode::version_mismatch);
  h = sample();
  h.flags = 1;
  b = encode(h);
  EXPECT_EQ(code_of([&] { (void)decode_header(as_span(b), 320, 1 << 20, 1, 1); }), ErrorCode::malformed_message);
  h = sample();
  h.type = MessageType::verdict;
  b = encode(h);
  EXPECT_EQ(code_of([&] { (void)decode_header(as_span(b), 320, 1 << 20, 1, 1); }), ErrorCode::unsupported);
  // REJECT keeps its layout in every version, so a version-1 side reads a REJECT of version 9.
  h = sample();
  h.type = MessageType::reject;
  h.version = 9;
  b = encode(h);
  EXPECT_EQ(decode_header(as_span(b), 320, 1 << 20, 1, 1).version, 9);
}

TEST(Header, FieldsATypeDoesNotUseMustBeZero) {
  // PROTOCOL.md section 3.1 (issue 13 item 12: a HELLO with iteration 3 was accepted).
  auto code = [](Header h) {
    const auto b = encode(h);
    return code_of([&] { (void)decode_header(as_span(b), std::nullopt, 1 << 20, 1, 2); });
  };
  Header hello;
  hello.type = MessageType::hello;
  EXPECT_EQ(code(hello), ErrorCode::none);
  hello.iteration = 3;
  EXPECT_EQ(code(hello), ErrorCode::malformed_message);
  hello.iteration = 0;
  hello.window = 4;
  EXPECT_EQ(code(hello), ErrorCode::malformed_message);
  Header window;
  window.type = MessageType::window;
  window.window = 4;
  window.t = 2.0;
  window.dT = 0.5;
  EXPECT_EQ(code(window), ErrorCode::none);
  window.iteration = 1;  // reserved for the implicit scheme: unsupported, not malformed
  EXPECT_EQ(code(window), ErrorCode::unsupported);
  window.iteration = 0;
  window.total = 9;
  EXPECT_EQ(code(window), ErrorCode::malformed_message);
  Header cells;
  cells.type = MessageType::cells;
  cells.total = 6;
  cells.chunk_count = 1;
  EXPECT_EQ(code(cells), ErrorCode::none);
  cells.t = 1.0;
  EXPECT_EQ(code(cells), ErrorCode::malformed_message);
  Header status;
  status.type = MessageType::status;
  status.array = 1;
  EXPECT_EQ(code(status), ErrorCode::malformed_message);
}

TEST(Header, TheHeartbeatTtlIsThePeerTimeoutOrNoneAboveLibzmqsCap) {
  // ZMQ_HEARTBEAT_TTL travels in deciseconds in a u16: at most 6553.5 s. Above it no TTL, so that the
  // peer does not drop this side after 6553.5 s whatever peer_timeout_s says (PROTOCOL.md section 1).
  EXPECT_EQ(detail::zmtp_heartbeat_ttl_ms(10.0), 10000);
  EXPECT_EQ(detail::zmtp_heartbeat_ttl_ms(6553.5), 6553500);
  EXPECT_EQ(detail::zmtp_heartbeat_ttl_ms(6553.6), 0);
  EXPECT_EQ(detail::zmtp_heartbeat_ttl_ms(86400.0), 0);
}

}  // namespace
}  // namespace kiln::bridge::wire
