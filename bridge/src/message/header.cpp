#include "message/header.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "kiln/bridge/error.hpp"

namespace kiln::bridge::wire {

namespace {

template <class T>
void put(std::array<std::byte, header_bytes>& out, std::size_t at, T v) noexcept {
  std::memcpy(out.data() + at, &v, sizeof(T));
}

template <class T>
T get(std::span<const std::byte> in, std::size_t at) noexcept {
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  return v;
}

[[noreturn]] void malformed(const std::string& what) { throw BridgeError(ErrorCode::malformed_message, "", what); }

// Which header fields a type uses (PROTOCOL.md section 3.1); the others must be 0. REJECT is frozen
// across versions (a later version may use more of its header), so it is not held to this.
struct Uses {
  bool window = false, array = false, chunks = false;  // window: window, t, dT (and iteration)
};
Uses uses(MessageType t) noexcept {
  switch (t) {
    case MessageType::window: return {true, false, false};
    case MessageType::field: return {true, true, true};
    case MessageType::cells: return {false, true, true};
    default: return {};
  }
}

void check_unused_fields(const Header& h) {
  if (h.type == MessageType::reject) return;
  const Uses u = uses(h.type);
  // iteration is reserved (the implicit scheme): where a type may carry it, it is unsupported, not malformed
  if (h.iteration != 0)
    throw BridgeError(u.window ? ErrorCode::unsupported : ErrorCode::malformed_message, "",
                      fmt::format("{} with iteration {}: the iteration field is reserved for the implicit scheme and "
                                  "0 in protocol versions 1 and 2",
                                  to_string(h.type), h.iteration));
  std::string extra;
  auto unused = [&](bool used, std::string_view name, bool non_zero) {
    if (!used && non_zero) extra += fmt::format("{}{}", extra.empty() ? "" : ", ", name);
  };
  unused(u.window, "window", h.window != 0);
  unused(u.window, "t", h.t != 0.0);
  unused(u.window, "dT", h.dT != 0.0);
  unused(u.array, "array", h.array != 0);
  unused(u.chunks, "total", h.total != 0);
  unused(u.chunks, "offset", h.offset != 0);
  unused(u.chunks, "chunk_index", h.chunk_index != 0);
  unused(u.chunks, "chunk_count", h.chunk_count != 0);
  if (!extra.empty())
    malformed(fmt::format("{} with non-zero header fields it does not use ({}): they must be 0", to_string(h.type), extra));
}

}  // namespace

std::string_view to_string(MessageType t) noexcept {
  switch (t) {
    case MessageType::hello: return "HELLO";
    case MessageType::welcome: return "WELCOME";
    case MessageType::reject: return "REJECT";
    case MessageType::cells: return "CELLS";
    case MessageType::window: return "WINDOW";
    case MessageType::field: return "FIELD";
    case MessageType::status: return "STATUS";
    case MessageType::abort: return "ABORT";
    case MessageType::goodbye: return "GOODBYE";
    case MessageType::verdict: return "VERDICT";
  }
  return "UNKNOWN";
}

std::array<std::byte, header_bytes> encode(const Header& h) noexcept {
  std::array<std::byte, header_bytes> out{};
  put(out, 0, magic);
  put(out, 4, h.version);
  put(out, 6, static_cast<std::uint16_t>(h.type));
  put(out, 8, h.sequence);
  put(out, 16, h.window);
  put(out, 24, h.iteration);
  put(out, 28, h.array);
  put(out, 32, h.t);
  put(out, 40, h.dT);
  put(out, 48, h.total);
  put(out, 56, h.offset);
  put(out, 64, h.chunk_index);
  put(out, 68, h.chunk_count);
  put(out, 72, h.payload_bytes);
  put(out, 76, h.flags);
  return out;
}

std::optional<Prefix> peek_prefix(std::span<const std::byte> frame) noexcept {
  if (frame.size() < 8 || get<std::uint32_t>(frame, 0) != magic) return std::nullopt;
  return Prefix{get<std::uint16_t>(frame, 4), get<std::uint16_t>(frame, 6)};
}

Header decode_header(std::span<const std::byte> frame, std::optional<std::size_t> payload_frame,
                     std::size_t max_frame_bytes, std::uint16_t version_min, std::uint16_t version_max) {
  if (frame.size() < 8) malformed(fmt::format("truncated header: {} bytes, a header has {}", frame.size(), header_bytes));
  if (get<std::uint32_t>(frame, 0) != magic)
    malformed(fmt::format("bad magic 0x{:08x} (expected 0x{:08x}, \"KLNB\"): not a kiln bridge message",
                          get<std::uint32_t>(frame, 0), magic));
  const auto version = get<std::uint16_t>(frame, 4);
  const auto type = get<std::uint16_t>(frame, 6);
  const bool frozen = type == static_cast<std::uint16_t>(MessageType::reject);
  if (!frozen && (version < version_min || version > version_max))
    throw BridgeError(ErrorCode::version_mismatch, "",
                      fmt::format("message in protocol version {}, this side speaks {}..{}", version, version_min,
                                  version_max));
  if (frame.size() != header_bytes)
    malformed(fmt::format("{} header: {} bytes, a version-1 header has {}", frame.size() < header_bytes ? "truncated" : "oversized",
                          frame.size(), header_bytes));
  if (type == 0 || type > last_message_type) malformed(fmt::format("unknown message type {}", type));
  Header h;
  h.version = version;
  h.type = static_cast<MessageType>(type);
  h.sequence = get<std::uint64_t>(frame, 8);
  h.window = get<std::uint64_t>(frame, 16);
  h.iteration = get<std::uint32_t>(frame, 24);
  h.array = get<std::uint32_t>(frame, 28);
  h.t = get<double>(frame, 32);
  h.dT = get<double>(frame, 40);
  h.total = get<std::uint64_t>(frame, 48);
  h.offset = get<std::uint64_t>(frame, 56);
  h.chunk_index = get<std::uint32_t>(frame, 64);
  h.chunk_count = get<std::uint32_t>(frame, 68);
  h.payload_bytes = get<std::uint32_t>(frame, 72);
  h.flags = get<std::uint32_t>(frame, 76);
  if (h.type == MessageType::verdict)
    throw BridgeError(ErrorCode::unsupported, "", "VERDICT (implicit scheme) is reserved and not part of protocol version 1");
  // PACKED (0x1) is valid only inside a packed frame, whose records reach this check with it cleared.
  if (h.flags != 0)
    malformed(fmt::format("{} with flags 0x{:x}: the only flag, PACKED (0x1), belongs to the records of a packed frame "
                          "in protocol version 2 and later", to_string(h.type), h.flags));
  if (!std::isfinite(h.t) || !std::isfinite(h.dT))
    malformed(fmt::format("{} with non-finite t = {} or dT = {}", to_string(h.type), h.t, h.dT));
  check_unused_fields(h);
  if (h.payload_bytes > max_frame_bytes)
    throw BridgeError(ErrorCode::frame_too_large, "",
                      fmt::format("{} announces a payload of {} bytes, above the limit of {} bytes", to_string(h.type),
                                  h.payload_bytes, max_frame_bytes));
  if (!payload_frame) {
    if (h.payload_bytes != 0)
      malformed(fmt::format("truncated message: {} announces {} payload bytes but has no payload frame",
                            to_string(h.type), h.payload_bytes));
  } else if (*payload_frame > max_frame_bytes) {
    throw BridgeError(ErrorCode::frame_too_large, "",
                      fmt::format("oversized frame: {} payload of {} bytes, above the limit of {} bytes",
                                  to_string(h.type), *payload_frame, max_frame_bytes));
  } else if (*payload_frame != h.payload_bytes) {
    malformed(fmt::format("{} {} frame: header announces {} payload bytes, frame has {}", to_string(h.type),
                          *payload_frame < h.payload_bytes ? "truncated" : "oversized", h.payload_bytes, *payload_frame));
  }
  return h;
}

}  // namespace kiln::bridge::wire
