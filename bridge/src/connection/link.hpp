#pragma once
// One connection of a session: the socket, an I/O thread, and everything that keeps the session
// alive or declares it dead (PROTOCOL.md section 9). The socket is guarded by a mutex: the solver
// thread sends and receives on it itself inside send() and next() (no thread hand-off per message),
// and the I/O thread services it whenever the solver is elsewhere, at least every 100 ms:
//  - ZMTP heartbeats (ZMQ_HEARTBEAT_IVL / TIMEOUT / TTL),
//  - STATUS to the peer whenever nothing else was sent for heartbeat_s,
//  - "peer lost" when the connection closes (monitor, EHOSTUNREACH) or nothing is heard for
//    peer_timeout_s, ABORT received, or a message that breaks the protocol (checked by wire::Inbound
//    on whichever thread reads it, so a bad message is answered with ABORT even while the solver
//    computes),
//  - exit after exit_grace_s when the solver thread does not pick a failure up.
// Sends are zero-copy for payloads of 4 KiB and more (a Payload's owner stays alive until libzmq
// releases the frame); smaller payloads are copied into the frame, which is cheaper than lending,
// and from protocol version 2 on, consecutive small messages share one packed frame.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "kiln/bridge/error.hpp"
#include "kiln/bridge/settings.hpp"
#include "message/bodies.hpp"
#include "message/header.hpp"
#include "message/inbound.hpp"
#include "message/payload.hpp"

namespace kiln::bridge::detail {

using Clock = std::chrono::steady_clock;

inline Clock::time_point deadline_in(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

/// ZMQ_HEARTBEAT_TTL for a peer timeout: the timeout itself, or 0 (no TTL) above libzmq's cap of
/// 6553.5 s (the TTL travels in deciseconds in a u16): a capped TTL would make the peer drop this side
/// after 6553.5 s of silence whatever peer_timeout_s says, while ZMQ_HEARTBEAT_TIMEOUT (no cap) and
/// the silence timer already hold it to peer_timeout_s (PROTOCOL.md section 1).
inline int zmtp_heartbeat_ttl_ms(double peer_timeout_s) {
  const double ms = peer_timeout_s * 1000.0;
  return ms <= 6553500.0 ? static_cast<int>(std::lround(ms)) : 0;
}

struct LinkSettings {
  Role role = Role::controller;  // controller: ROUTER that binds; fluid: DEALER that connects
  std::string endpoint;
  std::string code_name;         // origin named in ABORT
  bool allow_remote = false;
  bool insecure = false;  // plain-text tcp beyond this machine was asked for (with a warning)
  std::size_t max_frame_bytes = default_max_frame_bytes;
  Liveness liveness;             // ZMTP heartbeats; app-level timeouts until adopt() brings the session's
  double exit_grace_s = 5.0;
  std::optional<CurveKeyPair> curve;
  std::vector<std::string> curve_allowed_clients;
  std::string curve_server_key;
  std::filesystem::path trace;
  std::uint16_t version_min = protocol_version_min;
  std::uint16_t version_max = protocol_version_max;
  bool tune_malloc = true;
  LogSink log;
  TraceOpener trace_opener;
};

/// A message from a peer that is not (yet) the session peer: the session judges it itself.
struct RawFrames {
  std::string routing_id;
  std::vector<wire::Payload> frames;  // without the routing id
};
using LinkEvent = std::variant<RawFrames, wire::InboundEvent>;

class Link {
 public:
  explicit Link(LinkSettings settings);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  [[nodiscard]] const std::string& endpoint() const noexcept;
  /// The session's log sink (LinkSettings::log).
  [[nodiscard]] const LogSink& log_sink() const noexcept;

  /// Queues a message to the session peer (the only peer of a DEALER). The I/O thread numbers it.
  void send(wire::Header h, wire::Payload payload = {});
  /// Queues several messages to the session peer at once (one wake of the I/O thread).
  void send(std::vector<std::pair<wire::Header, wire::Payload>> batch);
  /// Queues a message to a peer that is not the session peer (REJECT before or after adoption).
  void send_to(std::string routing_id, wire::Header h, wire::Payload payload = {});

  /// Makes `routing_id` the session peer: from now on its messages are checked with `validation`
  /// (nullopt: passed on raw, for the replay peer), STATUS is sent, liveness is watched with the
  /// session's `liveness`, and messages carry the negotiated `version` (2 and later: small ones
  /// travel in packed frames, PROTOCOL.md section 3.4).
  void adopt(std::string routing_id, PeerInfo peer, std::optional<wire::Inbound::Config> validation,
             Liveness liveness, std::uint16_t version);
  /// adopt(), and `first` (WELCOME) is the first message the peer gets: no STATUS can come before it.
  void adopt(std::string routing_id, PeerInfo peer, std::optional<wire::Inbound::Config> validation,
             Liveness liveness, std::uint16_t version, wire::Header first, wire::Payload first_payload);

  /// The largest payload frame the session peer said it accepts (for messages about lost connections).
  void set_peer_max_frame_bytes(std::size_t bytes) noexcept;

  /// The next event, or nullopt at the deadline. Throws the pending failure.
  std::optional<LinkEvent> next(Clock::time_point deadline);

  /// What STATUS tells the peer about this side.
  void set_state(wire::PeerState state, std::uint64_t window) noexcept;
  /// The fraction of the window done, in [0, 1]; a negative or non-finite value: not measured (-1).
  void set_progress(double fraction) noexcept;

  struct PeerStatusAge {
    wire::Status status;
    double age_s;           // since this STATUS arrived
    double progress_age_s;  // since the peer last showed progress (PROTOCOL.md section 9)
  };
  [[nodiscard]] std::optional<PeerStatusAge> peer_status() const;

  /// Records a local failure (sends ABORT to the session peer when `tell_peer`); later calls throw it.
  void fail(const BridgeError& error, bool tell_peer) noexcept;
  /// Throws the pending failure, if any.
  void check();
  /// GOODBYE was exchanged (or is being): a closing connection is no longer a failure.
  void closing() noexcept;
  /// Waits until every queued message was handed to libzmq; false at the deadline.
  bool flush(Clock::time_point deadline);
  /// Stops the I/O thread and closes the socket, giving libzmq up to 1 s to put queued messages
  /// (ABORT, GOODBYE) on the wire. Idempotent; afterwards nothing is sent or received.
  void close() noexcept;

  /// The session peer ("fluid 'x' (pid 1 on h)"), or a placeholder before adoption.
  [[nodiscard]] std::string peer_description() const;
  /// The latest connection event worth mentioning in a timeout message (may be empty).
  [[nodiscard]] std::string connection_note() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kiln::bridge::detail
