#pragma once
// The inside of a Link (link.hpp), shared by the files that implement it along its roles:
//   link.cpp           construction, the I/O thread's loop, the public Link API
//   link_sockets.cpp   the socket, CURVE and its ZAP handler, the connection monitor
//   link_send.cpp      numbering, packing (version 2) and handing messages to libzmq
//   link_receive.cpp   reading the socket, unpacking, checking, delivering events to the solver
//   link_liveness.cpp  failures, ABORT, the peer timeout and STATUS timers
#include <unistd.h>

#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <span>
#include <thread>

#include <zmq.hpp>

#include "connection/link.hpp"

namespace kiln::bridge::detail {

inline constexpr double service_interval_s = 0.1;  // the I/O thread drains the socket at least this often

inline int ms(double seconds) { return static_cast<int>(std::lround(seconds * 1000.0)); }

struct Outgoing {
  bool to_peer = true;
  std::string routing_id;
  wire::Header header;
  wire::Payload payload;
  bool counted = true;  // counts towards flush()
};

struct Adoption {
  std::string routing_id;
  PeerInfo peer;
  std::optional<wire::Inbound::Config> validation;
  Liveness liveness;
  std::uint16_t version;
  std::optional<Outgoing> first;
};

struct Link::Impl {
  LinkSettings s;
  zmq::context_t ctx{1};
  std::string endpoint;
  int wake_fd = -1;  // wakes the I/O thread
  int app_fd = -1;   // wakes the solver thread waiting in next()
  std::thread io;

  // ---- Guarded by sock_m: the socket and the protocol state around it. Whoever holds sock_m may
  // use the socket (the I/O thread, or the solver thread inside send() and next()); a full memory
  // barrier comes with the mutex, as libzmq asks for sockets that move between threads. Only the
  // solver thread waits on the socket's ZMQ_FD (in next(), after draining it: ZMQ_FD only signals
  // changes); the I/O thread drains it on every turn, at least every service_interval_s.
  std::mutex sock_m;
  std::optional<zmq::socket_t> sock, monitor, zap;
  int sock_fd = -1, monitor_fd = -1, zap_fd = -1;
  bool sockets_closed = false;
  std::deque<Outgoing> pending;
  bool adopted = false;
  std::uint16_t version = 1;  // negotiated; every message after the handshake carries it
  std::string peer_rid;
  int peer_fd = -1;
  std::map<std::string, int> fd_of;  // connection of each peer seen before adoption
  std::optional<wire::Inbound> inbound;
  Liveness live;
  std::uint64_t out_seq = 0;
  Clock::time_point last_sent = Clock::now();
  Clock::time_point last_heard = Clock::now();
  Clock::time_point next_retry = Clock::now();
  std::unique_ptr<TraceSink> recorder;
  std::vector<std::array<std::uint8_t, 32>> allowed_keys;
  std::vector<zmq::message_t> rx_parts;  // receive()'s frames, reused
  bool delivered = false;                // deliver() ran since drain_until_event() began
  bool hello_delivered = false;          // fluid: a ZMTP handshake succeeded before adoption
  PeerInfo peer_info;                    // the session peer, for the lost-connection diagnosis
  std::size_t largest_frame_sent = 0;    // payload bytes of the largest frame sent to the session peer
  std::size_t peer_max_frame_bytes = 0;  // what the session peer announced (HELLO or WELCOME)

  // ---- Guarded by m (taken after sock_m, never before): what the solver thread reads.
  mutable std::mutex m;
  std::condition_variable cv;  // flush()
  std::deque<LinkEvent> inbox;
  std::optional<BridgeError> failure;
  Clock::time_point failure_at;
  bool failure_observed = false;
  bool stop = false;
  bool closing = false;
  std::size_t unflushed = 0;
  wire::PeerState state = wire::PeerState::handshaking;
  std::uint64_t window = 0;
  double progress = -1.0;
  std::optional<wire::Status> peer_status;
  Clock::time_point peer_status_at;
  Clock::time_point peer_progress_at = Clock::now();  // a message other than STATUS, or a STATUS that changed
  std::string peer_desc;
  std::string note;

  explicit Impl(LinkSettings settings);

  ~Impl() { close(); }

  void close() noexcept;

  static void signal(int fd) noexcept {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto n = ::write(fd, &one, sizeof one);
  }
  static void reset(int fd) noexcept {
    std::uint64_t v;
    [[maybe_unused]] const auto n = ::read(fd, &v, sizeof v);
  }
  void wake() const noexcept { signal(wake_fd); }

  std::atomic<std::thread::id> io_id{};
  bool on_io_thread() const noexcept { return std::this_thread::get_id() == io_id.load(); }

  void open_socket();
  void set_up_curve(bool router);

  /// Closes every socket and terminates the context, which gives libzmq the linger time to deliver
  /// what is queued. Caller holds sock_m.
  void close_sockets() noexcept;

  // ---- failure ---------------------------------------------------------------------------------

  /// Sets the failure once; returns false when there was one already.
  bool set_failure(const BridgeError& e, bool observed);

  /// Caller holds sock_m: fail, and tell the peer with ABORT.
  void fail_locked(ErrorCode code, const std::string& cause, bool tell_peer, bool observed = false);
  void queue_abort(ErrorCode code, const std::string& reason);
  std::string peer_description() const;
  void set_note(std::string text);
  bool has_failed() const;
  bool is_closing() const;

  // ---- the I/O thread --------------------------------------------------------------------------

  void run();
  void loop();
  Clock::time_point next_due() const;

  /// Caller holds sock_m.
  void adopt_now(Adoption a);
  void deliver(LinkEvent e);

  // ---- sending (caller holds sock_m) -------------------------------------------------------------

  enum class Sent { yes, again, dropped };

  /// Session messages from now on go in packed frames when they are small (version 2, section 3.4).
  /// WELCOME never does: its layout is frozen so that any fluid can read it.
  bool packs(bool to_peer, const wire::Header& h, const wire::Payload& p) const noexcept;

  /// Puts the routing id (ROUTER) and `frames` on the wire as one message. `again`: the peer's queue
  /// is full (retry later); `dropped`: it will never go (failure recorded).
  Sent transmit(bool session, const std::string& rid, std::span<zmq::message_t> frames);

  /// Numbers the header from `seq` (advancing it unless STATUS), sets its version once adopted and
  /// its payload size; the caller commits `seq` to out_seq only when the message went out.
  void stamp(bool session, wire::Header& h, std::uint64_t& seq, std::size_t payload_bytes) const noexcept;

  /// What follows a message that went out: the receiving state, the trace, the STATUS timer.
  void sent(bool session, const wire::Header& h, const wire::Payload& payload);

  /// Hands one message to libzmq (zero-copy for large payloads, packed when small in version 2).
  Sent send_one(bool to_peer, const std::string& routing_id, wire::Header& header_in, const wire::Payload& payload);

  /// Hands consecutive small session messages to libzmq as one packed frame (all or none).
  Sent send_packed(std::span<std::pair<wire::Header, wire::Payload>> messages);

  /// How many messages from `first` on go into one packed frame (0: batch[first] is not packable).
  std::size_t packable_run(const std::vector<std::pair<wire::Header, wire::Payload>>& batch, std::size_t first,
                           bool to_peer) const noexcept;
  void send_pending();
  void pop_sent();
  void after_sent(const wire::Header& h);

  // ---- receiving (caller holds sock_m) -----------------------------------------------------------

  /// Reads everything the socket has: a receive that returns EAGAIN has processed libzmq's pending
  /// commands, so the socket's ZMQ_FD signals again when anything new arrives.
  void drain();

  /// Reads until a message gives the solver an event (true) or the socket is empty (false: EAGAIN,
  /// so waiting on ZMQ_FD is safe). Saves the EAGAIN receive (a poll in libzmq) when data is there.
  bool drain_until_event();

  /// Up to max_receives_per_turn messages; true when the socket had no more (EAGAIN). With
  /// `until_event`, also stops (false) as soon as a message produced an event for the solver.
  bool receive(bool until_event = false);

  /// One message (the frames after the routing id): to the trace, then to whoever judges it.
  void route(const std::string& rid, int fd, bool from_session_peer, std::vector<wire::Payload> frames);

  /// A packed frame from the session peer: each record goes on as the message it stands for (header
  /// with PACKED cleared, payload a view into the frame), so the trace and the checks see no packing.
  void from_peer_packed(const wire::Payload& frame);
  void from_stranger(const std::string& rid, const std::vector<wire::Payload>& frames);
  void from_peer(const std::vector<wire::Payload>& frames);

  // ---- monitor and ZAP (I/O thread, holding sock_m) ------------------------------------------------

  void monitor_events();
  void on_event(std::uint16_t event, int value, const std::string& where);
  void on_failed_handshake(std::uint16_t event, int value, const std::string& where);
  /// The answer to HELLO (or anything) reached the solver's inbox before adoption.
  bool delivered_answer() const;

  struct Lost {
    ErrorCode code;
    std::string cause;
  };
  /// Why the session peer's connection closed, as far as this side can tell (PROTOCOL.md section 9):
  /// its process gone, stopped, or alive (then libzmq closed it: a frame above ZMQ_MAXMSGSIZE).
  Lost lost_connection();
  void answer_zap();

  // ---- timers (I/O thread, holding sock_m) ----------------------------------------------------------

  void timers();

  // ---- solver-thread entry points --------------------------------------------------------------------

  /// Hands `batch` to libzmq right away from the calling thread; what the peer's full queue does not
  /// take yet is queued (pending) for the I/O thread to retry.
  void submit(std::vector<std::pair<wire::Header, wire::Payload>>& batch, bool to_peer, const std::string& routing_id);
  std::optional<LinkEvent> next(Clock::time_point deadline);
};

}  // namespace kiln::bridge::detail
