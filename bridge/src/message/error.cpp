#include "kiln/bridge/error.hpp"

#include <fmt/format.h>

namespace kiln::bridge {

std::string_view to_string(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::none: return "none";
    case ErrorCode::version_mismatch: return "version mismatch";
    case ErrorCode::missing_field: return "missing field";
    case ErrorCode::duplicate_role: return "duplicate role";
    case ErrorCode::schema_mismatch: return "schema mismatch";
    case ErrorCode::malformed_message: return "malformed message";
    case ErrorCode::bad_array: return "bad array";
    case ErrorCode::frame_too_large: return "frame too large";
    case ErrorCode::unexpected_message: return "unexpected message";
    case ErrorCode::peer_lost: return "peer lost";
    case ErrorCode::stall_timeout: return "stall timeout";
    case ErrorCode::connect_timeout: return "connect timeout";
    case ErrorCode::peer_aborted: return "peer aborted";
    case ErrorCode::local_failure: return "local failure";
    case ErrorCode::bad_cells: return "bad cells";
    case ErrorCode::unsupported: return "unsupported";
    case ErrorCode::bad_settings: return "bad settings";
    case ErrorCode::trace_mismatch: return "trace mismatch";
    case ErrorCode::internal: return "internal error";
    case ErrorCode::auth_failed: return "authentication failed";
    case ErrorCode::bad_value: return "bad value";
  }
  return "unknown";
}

bool is_known(ErrorCode code) noexcept { return static_cast<std::uint16_t>(code) <= static_cast<std::uint16_t>(ErrorCode::bad_value); }

std::string code_text(ErrorCode code) {
  return is_known(code) ? std::string(to_string(code)) : fmt::format("code {}", static_cast<std::uint16_t>(code));
}

int exit_status(ErrorCode code) noexcept { return 64 + static_cast<int>(code); }

BridgeError::BridgeError(ErrorCode code, std::string peer, std::string cause)
    : std::runtime_error(peer.empty() ? fmt::format("bridge: {} [{}]", cause, to_string(code))
                                      : fmt::format("bridge: {}: {} [{}]", peer, cause, to_string(code))),
      code_(code),
      peer_(std::move(peer)),
      cause_(std::move(cause)) {}

}  // namespace kiln::bridge
