#pragma once
// Bodies of the control messages (payload frame of HELLO, WELCOME, REJECT, ABORT, STATUS, GOODBYE),
// PROTOCOL.md section 4. decode_* throw BridgeError{malformed_message} on anything malformed.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kiln/bridge/error.hpp"
#include "kiln/bridge/fields.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::bridge::wire {

/// The fluid's cells as summarised in HELLO; the arrays follow as CELLS messages.
struct CellSummary {
  enum class Kind : std::uint8_t { block = 1, cloud = 2 };
  Kind kind = Kind::block;
  std::uint64_t cells = 0;
  double origin[3] = {0, 0, 0};
  double spacing[3] = {0, 0, 0};
  std::uint64_t counts[3] = {0, 0, 0};
};

/// CELLS array ids (header.array).
enum class CellArray : std::uint32_t { solid = 0, centroids = 1, volumes = 2 };

struct Hello {
  std::uint16_t version_min = 1;
  std::uint16_t version_max = 1;
  Role role = Role::fluid;
  std::string code_name, code_version, host;
  std::uint32_t pid = 0;
  std::uint32_t max_frame_bytes = 0;
  std::vector<std::string> capabilities;  // "scheme:serial", "scheme:parallel", "status"
  std::vector<FieldSpec> writes;
  std::vector<FieldRead> reads;
  CellSummary cells;
};

struct Welcome {
  std::uint16_t version = 1;
  std::string code_name, code_version, host;
  std::uint32_t pid = 0;
  std::uint32_t max_frame_bytes = 0;
  Scheme scheme = Scheme::serial;
  Liveness liveness;
  std::vector<FieldSpec> controller_writes;
  std::vector<FieldSpec> fluid_writes;
};

struct Reject {
  ErrorCode code = ErrorCode::none;
  std::string reason;
  std::uint16_t version_min = 1;
  std::uint16_t version_max = 1;
};

struct Abort {
  Role origin = Role::controller;
  std::string origin_code;
  ErrorCode code = ErrorCode::none;
  std::string reason;
};

enum class PeerState : std::uint8_t { handshaking = 1, computing = 2, waiting = 3, finishing = 4 };
struct Status {
  PeerState state = PeerState::computing;
  std::uint64_t window = 0;
  double progress = -1.0;  // [0, 1], or -1 when unknown
  friend bool operator==(const Status&, const Status&) = default;
};

struct Goodbye {
  std::uint64_t windows = 0;
  std::string note;
};

std::vector<std::byte> encode(const Hello& m);
std::vector<std::byte> encode(const Welcome& m);
std::vector<std::byte> encode(const Reject& m);
std::vector<std::byte> encode(const Abort& m);
std::vector<std::byte> encode(const Status& m);
std::vector<std::byte> encode(const Goodbye& m);

Hello decode_hello(std::span<const std::byte> body);
Welcome decode_welcome(std::span<const std::byte> body);
Reject decode_reject(std::span<const std::byte> body);
Abort decode_abort(std::span<const std::byte> body);
Status decode_status(std::span<const std::byte> body);
Goodbye decode_goodbye(std::span<const std::byte> body);

/// The version range at the start of any version's HELLO body (frozen), or nullopt if too short.
struct VersionRange {
  std::uint16_t min, max;
};
[[nodiscard]] std::optional<VersionRange> peek_hello_versions(std::span<const std::byte> body) noexcept;

[[nodiscard]] std::string_view to_string(PeerState s) noexcept;
[[nodiscard]] std::string_view to_string(Role r) noexcept;
[[nodiscard]] std::string_view to_string(Scheme s) noexcept;

}  // namespace kiln::bridge::wire
