// Packed frames (PROTOCOL.md section 3.4) against the byte layout the protocol page gives: records of
// an 80-byte header (PACKED set) and the payload, each padded to a multiple of 8 bytes.
#include <gtest/gtest.h>

#include <cstring>

#include "message/packed.hpp"
#include "support/error_code.hpp"

namespace kiln::bridge::wire {
namespace {

using testing::code_of;

std::uint32_t u32_at(const std::vector<std::byte>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

/// WINDOW 3 of a version-2 session, message 5.
Header window_3() {
  Header w;
  w.version = 2;
  w.type = MessageType::window;
  w.sequence = 5;
  w.window = 3;
  w.t = 1.5;
  w.dT = 0.5;
  return w;
}

/// WINDOW (no payload) then FIELD with a 12-byte payload: 80 + (80 + 12 + 4 padding) = 176 bytes.
std::vector<std::pair<Header, Payload>> window_and_field() {
  const Header w = window_3();
  Header f = w;
  f.type = MessageType::field;
  f.sequence = 6;
  f.total = 1;
  f.chunk_count = 1;
  f.payload_bytes = 12;
  std::vector<std::byte> values(12);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::byte(i + 1);
  return {{w, Payload{}}, {f, Payload::own(values)}};
}

std::vector<std::byte> packed(const std::vector<std::pair<Header, Payload>>& messages) {
  std::size_t bytes = 0;
  for (const auto& m : messages) bytes += packed_record_bytes(m.second.size());
  std::vector<std::byte> frame(bytes, std::byte{0xee});
  pack_into(messages, frame);
  return frame;
}

TEST(Packed, RecordsSitAtTheDocumentedOffsetsWithPaddingAndFlag) {
  const auto frame = packed(window_and_field());
  ASSERT_EQ(frame.size(), 176u);
  EXPECT_EQ(std::memcmp(frame.data(), "KLNB", 4), 0);
  EXPECT_EQ(std::memcmp(frame.data() + 80, "KLNB", 4), 0);  // second record right after the first header
  EXPECT_EQ(u32_at(frame, 76), flag_packed);
  EXPECT_EQ(u32_at(frame, 80 + 76), flag_packed);
  EXPECT_EQ(u32_at(frame, 80 + 72), 12u);  // payload_bytes excludes the padding
  EXPECT_EQ(frame[160], std::byte{1});     // payload starts after the second header
  for (std::size_t i = 172; i < 176; ++i) EXPECT_EQ(frame[i], std::byte{0}) << "padding byte " << i;
  EXPECT_TRUE(is_packed(frame));
}

TEST(Packed, UnpackGivesTheVersionOneMessagesBack) {
  const auto messages = window_and_field();
  const auto frame = packed(messages);
  std::vector<std::byte> heads;
  const auto out = unpack(frame, heads);
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& [header, payload] = messages[i];
    const auto size = payload.empty() ? std::nullopt : std::optional<std::size_t>(payload.size());
    EXPECT_EQ(decode_header(out[i].header, size, 1 << 20, 1, 2), header);  // PACKED cleared, all else kept
    ASSERT_EQ(out[i].payload.size(), payload.size());
    if (!payload.empty()) {
      EXPECT_EQ(std::memcmp(out[i].payload.data(), payload.bytes.data(), payload.size()), 0);
    }
  }
  EXPECT_EQ(out[1].payload.data(), frame.data() + 160);  // a view into the frame, not a copy
}

TEST(Packed, BrokenRecordStructureIsMalformed) {
  const auto frame = packed(window_and_field());
  std::vector<std::byte> heads;
  auto code = [&](std::vector<std::byte> f) { return code_of([&] { (void)unpack(f, heads); }); };
  EXPECT_EQ(code({}), ErrorCode::malformed_message);                                         // empty
  EXPECT_EQ(code({frame.begin(), frame.end() - 8}), ErrorCode::malformed_message);           // payload past the end
  EXPECT_EQ(code({frame.begin(), frame.end() - 2}), ErrorCode::malformed_message);           // padding missing
  auto trailing = frame;
  trailing.resize(frame.size() + 40);
  EXPECT_EQ(code(trailing), ErrorCode::malformed_message);                                   // bytes after the last record
  auto unflagged = frame;
  unflagged[80 + 76] = std::byte{0};
  EXPECT_EQ(code(unflagged), ErrorCode::malformed_message);                                  // second record lacks PACKED
  auto bad_magic = frame;
  bad_magic[80] = std::byte{'X'};
  EXPECT_EQ(code(bad_magic), ErrorCode::malformed_message);
  auto huge = frame;
  const std::uint32_t announced = 0xfffffff0u;
  std::memcpy(huge.data() + 80 + 72, &announced, 4);
  EXPECT_EQ(code(huge), ErrorCode::malformed_message);                                       // no overflow, no allocation
}

TEST(Packed, AOneFrameMessageIsPackedExactlyWhenItsFirstHeaderHasThePackedFlag) {
  // PROTOCOL.md 3.4: an 80-byte single record (payload 0) and an 80-byte header frame differ only in
  // bit 0 of the flags at byte 76; a single-record packed frame is a packed frame like any other.
  const Header w = window_3();
  std::vector<std::pair<Header, Payload>> one{{w, Payload{}}};
  std::vector<std::byte> frame(packed_record_bytes(0));
  pack_into(one, frame);
  ASSERT_EQ(frame.size(), header_bytes);
  EXPECT_TRUE(is_packed(frame));
  const auto plain = encode(w);
  EXPECT_FALSE(is_packed(plain));
  std::vector<std::byte> headers;
  const auto records = unpack(frame, headers);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(decode_header(records[0].header, std::nullopt, 1 << 20, 2, 2), w);
}

TEST(Packed, ARecordHeaderOutsideAPackedFrameIsMalformed) {
  const auto frame = packed(window_and_field());
  const std::span<const std::byte> first(frame.data(), header_bytes);
  EXPECT_EQ(code_of([&] { (void)decode_header(first, std::nullopt, 1 << 20, 1, 2); }), ErrorCode::malformed_message);
}

}  // namespace
}  // namespace kiln::bridge::wire
