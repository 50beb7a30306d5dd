#pragma once
// The one error type of the bridge: every failure names the peer, the cause and a code that the
// applications turn into an exit status (exit_status). PROTOCOL.md section "Error codes" is the table.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kiln::bridge {

/// Codes shared by REJECT and ABORT messages on the wire and by BridgeError (PROTOCOL.md, section 8).
enum class ErrorCode : std::uint16_t {
  none = 0,
  version_mismatch = 1,    // no common protocol version
  missing_field = 2,       // a required field that the other side does not write
  duplicate_role = 3,      // a second peer asked for a role that is taken
  schema_mismatch = 4,     // same field name, different location, components or unit
  malformed_message = 5,   // bad magic, truncated or oversized header, undecodable body, sequence gap
  bad_array = 6,           // array length, chunk order or offsets do not match the schema
  frame_too_large = 7,     // a payload frame above the announced max_frame_bytes
  unexpected_message = 8,  // a message type that the state machine does not allow now
  peer_lost = 9,           // connection closed, heartbeat lost or peer silent
  stall_timeout = 10,      // the peer is alive but did not deliver within stall_timeout_s
  connect_timeout = 11,    // no peer or no answer within connect_timeout_s
  peer_aborted = 12,       // the peer sent ABORT
  local_failure = 13,      // this side gave up (solver error): sent in ABORT
  bad_cells = 14,          // cell layout that cannot be used
  unsupported = 15,        // scheme, capability or message type this version does not offer
  bad_settings = 16,       // local configuration error (endpoint, timeouts, keys)
  trace_mismatch = 17,     // replay: the tested side sent something else than the recording
  internal = 18,           // a bug in the bridge
  auth_failed = 19,        // CURVE authentication refused
  bad_value = 20,          // a field value that is not finite or outside its range (fields.hpp ValueRange)
};

[[nodiscard]] std::string_view to_string(ErrorCode code) noexcept;
/// A code this library knows (REJECT and ABORT may carry later versions' codes).
[[nodiscard]] bool is_known(ErrorCode code) noexcept;
/// to_string for a known code, "code 42" for another.
[[nodiscard]] std::string code_text(ErrorCode code);
/// Process exit status for a bridge failure: 64 + code (65..84), so scripts can tell causes apart.
[[nodiscard]] int exit_status(ErrorCode code) noexcept;

class BridgeError : public std::runtime_error {
 public:
  /// `peer` names the other side ("fluid 'toy-fluid' (pid 12 on host)"); `cause` says what happened.
  BridgeError(ErrorCode code, std::string peer, std::string cause);
  [[nodiscard]] ErrorCode code() const noexcept { return code_; }
  [[nodiscard]] const std::string& peer() const noexcept { return peer_; }
  [[nodiscard]] const std::string& cause() const noexcept { return cause_; }
  [[nodiscard]] int exit_status() const noexcept { return kiln::bridge::exit_status(code_); }

 private:
  ErrorCode code_;
  std::string peer_;
  std::string cause_;
};

}  // namespace kiln::bridge
