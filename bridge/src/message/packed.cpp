#include "message/packed.hpp"

#include <cstring>

#include <fmt/format.h>

#include "kiln/bridge/error.hpp"

namespace kiln::bridge::wire {

namespace {

constexpr std::size_t flags_at = 76, payload_bytes_at = 72;

std::uint32_t u32_at(std::span<const std::byte> b, std::size_t at) noexcept {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

[[noreturn]] void malformed(const std::string& what) {
  throw BridgeError(ErrorCode::malformed_message, "", "packed frame: " + what);
}

}  // namespace

bool is_packed(std::span<const std::byte> frame) noexcept {
  return frame.size() >= header_bytes && (u32_at(frame, flags_at) & flag_packed) != 0;
}

void pack_into(std::span<const std::pair<Header, Payload>> messages, std::span<std::byte> out) noexcept {
  std::size_t at = 0;
  for (const auto& [header, payload] : messages) {
    Header h = header;
    h.flags |= flag_packed;
    const auto head = encode(h);
    std::memcpy(out.data() + at, head.data(), header_bytes);
    if (!payload.empty()) std::memcpy(out.data() + at + header_bytes, payload.bytes.data(), payload.size());
    const std::size_t used = header_bytes + payload.size(), whole = packed_record_bytes(payload.size());
    std::memset(out.data() + at + used, 0, whole - used);
    at += whole;
  }
}

std::vector<UnpackedMessage> unpack(std::span<const std::byte> frame, std::vector<std::byte>& headers) {
  // Count first (every check that needs no copy), then size `headers` once.
  std::size_t count = 0;
  for (std::size_t at = 0; at < frame.size(); ++count) {
    const auto rest = frame.subspan(at);
    if (rest.size() < header_bytes)
      malformed(fmt::format("record {} at byte {} has {} bytes, less than a header", count, at, rest.size()));
    if (u32_at(rest, 0) != magic) malformed(fmt::format("record {} at byte {} has a bad magic", count, at));
    if ((u32_at(rest, flags_at) & flag_packed) == 0)
      malformed(fmt::format("record {} at byte {} lacks the PACKED flag", count, at));
    const std::size_t payload = u32_at(rest, payload_bytes_at);
    if (payload > rest.size() - header_bytes || packed_record_bytes(payload) > rest.size())
      malformed(fmt::format("record {} announces {} payload bytes, the frame has {} left", count, payload,
                            rest.size() - header_bytes));
    at += packed_record_bytes(payload);
  }
  if (count == 0) malformed("empty frame");
  headers.resize(count * header_bytes);
  std::vector<UnpackedMessage> out;
  out.reserve(count);
  for (std::size_t at = 0, i = 0; i < count; ++i) {
    std::byte* head = headers.data() + i * header_bytes;
    std::memcpy(head, frame.data() + at, header_bytes);
    const std::uint32_t flags = u32_at(frame.subspan(at), flags_at) & ~flag_packed;
    std::memcpy(head + flags_at, &flags, 4);
    const std::size_t payload = u32_at(frame.subspan(at), payload_bytes_at);
    out.push_back({std::span<const std::byte>(head, header_bytes), frame.subspan(at + header_bytes, payload)});
    at += packed_record_bytes(payload);
  }
  return out;
}

}  // namespace kiln::bridge::wire
