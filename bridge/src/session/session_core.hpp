#pragma once
// What the controller and the fluid peer share once the handshake is done: field sending in
// chunks, waiting for the peer with the stall timeout, window bookkeeping and the ways to end.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "connection/link.hpp"
#include "kiln/bridge/data.hpp"
#include "kiln/bridge/settings.hpp"
#include "session/buffer_pool.hpp"

namespace kiln::bridge::detail {

struct SessionCore {
  SessionCore(Role role, LinkSettings link_settings);
  ~SessionCore();

  Role role;
  std::string code_name;  // this side, as named in its own bad-value messages
  std::size_t max_frame_bytes;
  std::unique_ptr<Link> link;
  Schema schema;
  PeerInfo peer;
  std::uint64_t cells = 0;
  wire::CellSummary cell_summary;  // as in HELLO: names cells (i, j, k) in messages
  std::size_t chunk_bytes = default_max_frame_bytes;  // min of both sides' max_frame_bytes
  double progress_timeout_s = default_progress_timeout_s;
  std::shared_ptr<BufferPool> pool = BufferPool::create();
  std::shared_ptr<const std::vector<FieldSpec>> outbox_specs;  // writes(), shared by every Outbox
  bool connected = false;
  bool finished = false;

  // Window bookkeeping: each open window needs one send() and one receive().
  std::optional<Window> window;
  bool sent = true;
  bool received = true;
  /// The controller's WINDOW, staged until the next send(), receive() or finish() so that WINDOW and
  /// the fields that follow it reach libzmq in one batch (one wake-up of its I/O thread, not two).
  std::optional<wire::Header> staged_window;
  void submit_staged_window();

  [[nodiscard]] const std::vector<FieldSpec>& writes() const;
  [[nodiscard]] const std::vector<FieldSpec>& reads() const;
  [[nodiscard]] Outbox outbox(Outbox::Init init);
  void send(Outbox&& out);
  [[nodiscard]] Fields receive();
  void open_window(const Window& w);

  using Batch = std::vector<std::pair<wire::Header, wire::Payload>>;
  /// Appends `whole` as chunks of at most chunk_bytes (FIELD or CELLS) to `batch`.
  void chunk_array(Batch& batch, wire::Header h, const wire::Payload& whole, std::size_t element_bytes) const;

  /// Waits for the first message from a peer before the handshake. At the deadline throws
  /// connect_timeout naming `who`, with `missing` and the last connection note.
  RawFrames await_handshake(Clock::time_point deadline, const std::string& who, const std::string& missing);
  /// Waits for the next session event. At the deadline: tells the peer (ABORT) and throws `code`,
  /// naming `what` (followed by ` window` when given; formatted only then, not on every call).
  wire::InboundEvent await(std::string_view what, double timeout_s, ErrorCode code,
                           std::optional<std::uint64_t> window_index = std::nullopt);
  /// Waits up to timeout_s for the next session event and keeps it for the next await(): true when
  /// one is there. stall_timeout_s counts from the first of consecutive waits that found nothing.
  bool wait_ready(double timeout_s);
  std::optional<wire::InboundEvent> held_event;
  std::optional<Clock::time_point> waiting_since;
  /// Throws a failure of this side (and ABORTs the peer).
  [[noreturn]] void fail(ErrorCode code, const std::string& cause);
  /// The same for `e`, an error of this side that names no peer (a value this side computed).
  [[noreturn]] void fail_here(const BridgeError& e);
  void abort(std::string_view reason, ErrorCode code) noexcept;
  void require_connected(std::string_view call) const;
  /// "(it last reported: computing window 3, 40 % done, 0.2 s ago)" or "(no STATUS received)".
  [[nodiscard]] std::string peer_state_note() const;
  /// A peer that reports a measured progress which has not moved for progress_timeout_s: why, else "".
  [[nodiscard]] std::string no_progress() const;
};

/// WINDOW header for window w.
wire::Header window_header(wire::MessageType type, const Window& w);

}  // namespace kiln::bridge::detail
