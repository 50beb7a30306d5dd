#pragma once
// The fixed 80-byte little-endian header that starts every message (PROTOCOL.md section 3).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace kiln::bridge::wire {

inline constexpr std::uint32_t magic = 0x424E4C4Bu;  // bytes "KLNB"
inline constexpr std::size_t header_bytes = 80;

enum class MessageType : std::uint16_t {
  hello = 1,
  welcome = 2,
  reject = 3,
  cells = 4,
  window = 5,
  field = 6,
  status = 7,
  abort = 8,
  goodbye = 9,
  verdict = 10,  // reserved for the implicit scheme (converged / roll back); refused in version 1
};
inline constexpr std::uint16_t last_message_type = 10;

[[nodiscard]] std::string_view to_string(MessageType t) noexcept;

struct Header {
  std::uint16_t version = 1;
  MessageType type = MessageType::status;
  std::uint64_t sequence = 0;     // per sender, +1 for every message except STATUS
  std::uint64_t window = 0;
  std::uint32_t iteration = 0;
  std::uint32_t array = 0;        // FIELD: field id (position in the schema list); CELLS: array id
  double t = 0.0;                 // s, window start
  double dT = 0.0;                // s, window length
  std::uint64_t total = 0;        // elements in the whole array
  std::uint64_t offset = 0;       // first element carried by this chunk
  std::uint32_t chunk_index = 0;
  std::uint32_t chunk_count = 0;
  std::uint32_t payload_bytes = 0;  // size of the payload frame (0: no payload frame)
  std::uint32_t flags = 0;          // 0; PACKED (0x1) only in a packed frame's records (message/packed.hpp)
  friend bool operator==(const Header&, const Header&) = default;
};

[[nodiscard]] std::array<std::byte, header_bytes> encode(const Header& h) noexcept;

/// Decodes and checks a header frame against the frame that follows it (payload_frame: its size,
/// or nullopt when there is none). Throws BridgeError{malformed_message | frame_too_large |
/// unsupported | version_mismatch}. The version check accepts [version_min, version_max]; REJECT
/// is accepted in any version (its layout is frozen).
Header decode_header(std::span<const std::byte> frame, std::optional<std::size_t> payload_frame,
                     std::size_t max_frame_bytes, std::uint16_t version_min, std::uint16_t version_max);

/// The frozen first 8 bytes (magic, version, type) of any version's header, or nullopt when the
/// frame is shorter or the magic is wrong. Used to answer a HELLO from another version.
struct Prefix {
  std::uint16_t version;
  std::uint16_t type;
};
[[nodiscard]] std::optional<Prefix> peek_prefix(std::span<const std::byte> frame) noexcept;

}  // namespace kiln::bridge::wire
