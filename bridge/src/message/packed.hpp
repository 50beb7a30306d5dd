#pragma once
// Packed frames (protocol version 2, PROTOCOL.md section 3.4): several small messages in one
// ZeroMQ frame, each an 80-byte header with the PACKED flag followed by its payload, padded to a
// multiple of 8 bytes. Packing is framing only: every record is the message it would be in
// version 1 (same sequence numbers, same checks), so traces and the session state machine never
// see it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "message/header.hpp"
#include "message/payload.hpp"

namespace kiln::bridge::wire {

inline constexpr std::uint32_t flag_packed = 0x1u;
inline constexpr std::uint16_t first_packing_version = 2;

/// Bytes one record takes in a packed frame: header, payload, zero padding to a multiple of 8.
[[nodiscard]] constexpr std::size_t packed_record_bytes(std::size_t payload_bytes) noexcept {
  return (header_bytes + payload_bytes + 7) / 8 * 8;
}

/// True when `frame` starts with a header whose flags carry PACKED (nothing else is checked).
[[nodiscard]] bool is_packed(std::span<const std::byte> frame) noexcept;

/// Writes `messages` (headers complete: sequence, version and payload_bytes as they go on the wire)
/// into one packed frame at `out`, PACKED set in every header. `out` must hold the sum of
/// packed_record_bytes() of the payload sizes.
void pack_into(std::span<const std::pair<Header, Payload>> messages, std::span<std::byte> out) noexcept;

/// One message of a packed frame seen as the version-1 message it stands for: its header bytes
/// with the PACKED flag cleared (so decode_header, the trace and replay treat it as any message)
/// and its payload, a view into the frame.
struct UnpackedMessage {
  std::span<const std::byte> header;
  std::span<const std::byte> payload;
};

/// Splits a packed frame into its messages, checking the record structure before anything is
/// copied: every header has PACKED set and the magic, every payload lies inside the frame, the
/// padding is there and the last record ends exactly at the frame's end. The cleared headers are
/// written to `headers` (resized to 80 bytes per record). The headers' other fields are checked
/// later by decode_header. Throws BridgeError(malformed_message).
std::vector<UnpackedMessage> unpack(std::span<const std::byte> frame, std::vector<std::byte>& headers);

}  // namespace kiln::bridge::wire
