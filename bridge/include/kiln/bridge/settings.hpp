#pragma once
// Configuration structs for both roles (no long argument lists) and the small value types of a
// session: windows, schemes, the negotiated schema and who the peer is.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kiln/bridge/fields.hpp"
#include "kiln/bridge/log.hpp"
#include "kiln/bridge/trace_sink.hpp"

namespace kiln::bridge {

/// Protocol versions this library speaks (PROTOCOL.md section 2).
inline constexpr std::uint16_t protocol_version_min = 1;
inline constexpr std::uint16_t protocol_version_max = 2;  // 2: packed frames (section 3.4)

/// Coupling schemes (PROTOCOL.md section 7). Value 3 is reserved for the implicit scheme.
enum class Scheme : std::uint8_t { serial = 1, parallel = 2 };

enum class Role : std::uint8_t { controller = 1, fluid = 2 };

/// A coupling window [t, t + dT]. `iteration` stays 0 until the implicit scheme exists.
struct Window {
  std::uint64_t index = 0;
  double t = 0.0;   // s
  double dT = 0.0;  // s, > 0
  std::uint32_t iteration = 0;
  friend bool operator==(const Window&, const Window&) = default;
};

/// While this side waits for the peer's data, a peer whose STATUS says it is computing with a
/// measured progress (>= 0) that has not moved for this long has stalled (PROTOCOL.md section 9).
/// Local to each side, like connect_timeout_s.
inline constexpr double default_progress_timeout_s = 120.0;

/// Timeouts of a session. The controller's values are sent in WELCOME and both sides use them.
struct Liveness {
  double heartbeat_s = 1.0;        // ZMTP heartbeat interval and STATUS interval
  double peer_timeout_s = 10.0;    // nothing at all heard from the peer for this long: peer lost
  double stall_timeout_s = 600.0;  // waiting for the peer's next data longer than this: stalled
};

/// CURVE keys in Z85 text (40 characters each), as made by zmq_curve_keypair or kiln-bridge-keygen.
struct CurveKeyPair {
  std::string public_key{};
  std::string secret_key{};
};

/// What one side writes and reads; the exchanged schema is derived from both sides' offers.
struct FieldOffer {
  std::vector<FieldSpec> writes{};
  std::vector<FieldRead> reads{};
};
/// The offer of the fields a side's models use, in the order they name them.
[[nodiscard]] FieldOffer field_offer(const FieldUse& use);

/// The negotiated exchange, identical on both sides after WELCOME. Field ids on the wire are the
/// positions in these lists.
struct Schema {
  std::uint16_t version = 0;
  Scheme scheme = Scheme::serial;
  std::vector<FieldSpec> controller_writes{};  // particles -> fluid
  std::vector<FieldSpec> fluid_writes{};       // fluid -> particles
  Liveness liveness{};
  friend bool operator==(const Schema&, const Schema&) = default;
};

/// The other side as it introduced itself.
struct PeerInfo {
  Role role = Role::fluid;
  std::string code_name{};
  std::string code_version{};
  std::string host{};
  std::uint32_t pid = 0;
  /// "fluid 'kiln-fluid' 0.1.0 (pid 4242 on box)".
  [[nodiscard]] std::string describe() const;
};

inline constexpr std::size_t default_max_frame_bytes = std::size_t{4} << 20;

struct ControllerSettings {
  /// Where to bind: "ipc://<run folder>/kiln-bridge.sock" (default transport) or
  /// "tcp://127.0.0.1:<port>" ("tcp://127.0.0.1:*" picks a free port; see Controller::endpoint()).
  std::string endpoint{};
  std::string code_name = "kiln-particles";
  std::string code_version{};
  Scheme scheme = Scheme::serial;
  double connect_timeout_s = 60.0;  // wait this long for the fluid's HELLO and its cells
  Liveness liveness{};
  double progress_timeout_s = default_progress_timeout_s;
  /// If the solver thread has not picked up a failure (by calling into the bridge) this long after
  /// it happened, the I/O thread prints it and ends the process with exit_status(code). < 0: never.
  double exit_grace_s = 5.0;
  std::size_t max_frame_bytes = default_max_frame_bytes;  // largest payload frame accepted and sent
  std::uint64_t max_cells = std::uint64_t{1} << 31;       // refuse larger layouts before allocating
  bool allow_remote = false;  // tcp: bind beyond loopback only when the scene asks for it
  /// Beyond loopback the controller needs CURVE keys, unless this says plain text is wanted (a warning
  /// is logged then). PROTOCOL.md section 1.
  bool insecure = false;
  std::optional<CurveKeyPair> curve{};                // CURVE server keys (tcp only)
  std::vector<std::string> curve_allowed_clients{};   // Z85 public keys; empty: any key
  std::filesystem::path trace{};                      // record every message to this file (needs trace_opener)
  /// With a tcp endpoint whose port is "*": the endpoint bound (port filled in) is written here, one
  /// line, for the fluid to read (FluidSettings::endpoint_file); removed when the controller closes.
  std::filesystem::path endpoint_file{};
  /// Raise glibc's mmap and trim thresholds once per process (M_MMAP_THRESHOLD 32 MiB,
  /// M_TRIM_THRESHOLD 512 MiB), so the receive buffers freed every window are reused instead of
  /// being returned to the kernel and faulted in again. Off: leave the process's malloc alone.
  bool tune_malloc = true;
  /// Where the library's messages go (default: stderr, info and above).
  LogSink log{};
  /// Opens the recorder of `trace` (kiln::bridge::hdf5_trace_opener() from kiln_bridge_trace).
  TraceOpener trace_opener{};
};

struct FluidSettings {
  std::string endpoint{};  // the controller's endpoint
  std::string code_name = "kiln-fluid";
  std::string code_version{};
  double connect_timeout_s = 60.0;  // wait this long for WELCOME
  /// ZMTP heartbeats of this side; the app-level timeouts come from the controller's WELCOME.
  Liveness liveness{};
  double progress_timeout_s = default_progress_timeout_s;
  double exit_grace_s = 5.0;        // as in ControllerSettings
  std::size_t max_frame_bytes = default_max_frame_bytes;
  std::vector<Scheme> schemes{Scheme::serial, Scheme::parallel};
  std::uint16_t version_min = protocol_version_min;  // tests only: offer another range
  std::uint16_t version_max = protocol_version_max;
  std::optional<CurveKeyPair> curve{};  // own keys, with curve_server_key
  std::string curve_server_key{};       // the controller's public key (Z85)
  bool insecure = false;                // connect beyond loopback without CURVE (a warning is logged)
  std::filesystem::path trace{};
  /// With a tcp endpoint whose port is "*" (the controller let the OS pick one): the port is read from
  /// this file, which the controller writes (ControllerSettings::endpoint_file), waiting for it up to
  /// connect_timeout_s. PROTOCOL.md section 1.
  std::filesystem::path endpoint_file{};
  bool tune_malloc = true;              // as in ControllerSettings
  LogSink log{};                        // as in ControllerSettings
  TraceOpener trace_opener{};           // as in ControllerSettings
};

}  // namespace kiln::bridge
