#include "connection/link.hpp"

#include <malloc.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <zmq.hpp>

#include "connection/endpoint.hpp"
#include "message/packed.hpp"
#include "trace/recorder.hpp"

namespace kiln::bridge::detail {

namespace {

constexpr const char* monitor_address = "inproc://kiln-bridge-monitor";
constexpr const char* zap_address = "inproc://zeromq.zap.01";
constexpr int linger_ms = 1000;
constexpr int max_receives_per_turn = 64;
constexpr double service_interval_s = 0.1;  // the I/O thread drains the socket at least this often
constexpr std::size_t copy_payload_below = 4096;  // smaller payloads are copied into the frame, not lent
constexpr std::size_t packed_frame_max = 65536;    // a packed frame (version 2) holds at most this many bytes

int ms(double seconds) { return static_cast<int>(std::lround(seconds * 1000.0)); }

std::span<const std::byte> bytes_of(const zmq::message_t& m) {
  return {static_cast<const std::byte*>(m.data()), m.size()};
}

/// A received frame as a Payload that keeps the zmq message alive.
wire::Payload hold(zmq::message_t&& m) {
  auto owned = std::make_shared<zmq::message_t>(std::move(m));
  return wire::Payload{bytes_of(*owned), owned};
}

void release_payload(void*, void* hint) noexcept { delete static_cast<std::shared_ptr<const void>*>(hint); }

/// A zero-copy frame over the payload; libzmq calls release_payload when it is done with it. A small
/// payload is copied instead: lending it costs two allocations and a release from libzmq's thread.
zmq::message_t frame_of(const wire::Payload& p) {
  if (p.empty()) return zmq::message_t();
  if (p.size() < copy_payload_below) return zmq::message_t(p.bytes.data(), p.size());
  auto* hint = new std::shared_ptr<const void>(p.owner);
  return zmq::message_t(const_cast<std::byte*>(p.bytes.data()), p.size(), release_payload, hint);
}

std::string routing_text(const std::string& rid) {
  std::string s;
  for (unsigned char c : rid) s += fmt::format("{:02x}", c);
  return s;
}

/// Every window frees the fields it received (tens of MiB) at once; glibc would hand that memory back
/// to the kernel (trim, munmap) and fault it in again for the next window, which costs as much as
/// the transfer. Raise the thresholds once per process so freed receive buffers are reused.
void keep_freed_memory() {
  static std::once_flag once;
  std::call_once(once, [] {
    // 32 MiB is the largest mmap threshold glibc accepts on 64-bit systems (HEAP_MAX_SIZE / 2);
    // frames are at most max_frame_bytes (4 MiB by default), so they come from the heap.
    const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
    const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 512 << 20) == 1;
    if (!mmap_ok || !trim_ok) spdlog::debug("bridge: glibc refused the malloc thresholds; receive buffers may be faulted in every window");
  });
}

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

}  // namespace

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
  std::unique_ptr<trace::Recorder> recorder;
  std::vector<std::array<std::uint8_t, 32>> allowed_keys;
  std::vector<zmq::message_t> rx_parts;  // receive()'s frames, reused
  bool delivered = false;                // deliver() ran since drain_until_event() began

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
  std::string peer_desc;
  std::string note;

  explicit Impl(LinkSettings settings) : s(std::move(settings)), live(s.liveness) {
    if (s.tune_malloc) keep_freed_memory();
    peer_desc = s.role == Role::controller ? "the fluid" : "the controller";
    open_socket();
    wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    app_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (wake_fd < 0 || app_fd < 0) throw BridgeError(ErrorCode::internal, "", "eventfd failed");
    if (!s.trace.empty()) {
      try {
        recorder = std::make_unique<trace::Recorder>(s.trace, s.role, s.code_name, endpoint);
      } catch (const std::exception& e) {
        throw BridgeError(ErrorCode::bad_settings, "", fmt::format("cannot record the trace: {}", e.what()));
      }
    }
    io = std::thread([this] { run(); });
  }

  ~Impl() { close(); }

  void close() noexcept {
    {
      std::lock_guard lock(m);
      stop = true;
    }
    if (wake_fd >= 0) signal(wake_fd);
    if (io.joinable()) io.join();
    for (int* fd : {&wake_fd, &app_fd})
      if (*fd >= 0) {
        ::close(*fd);
        *fd = -1;
      }
    std::lock_guard sl(sock_m);
    if (recorder) {
      try {
        recorder->flush();
      } catch (...) {
      }
    }
  }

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

  void open_socket() {
    const Endpoint ep = parse_endpoint(s.endpoint);
    const bool router = s.role == Role::controller;
    if (router) check_bind_endpoint(ep, s.endpoint, s.allow_remote);
    try {
      sock.emplace(ctx, router ? zmq::socket_type::router : zmq::socket_type::dealer);
      sock->set(zmq::sockopt::linger, linger_ms);
      sock->set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(s.max_frame_bytes + 65536));
      sock->set(zmq::sockopt::heartbeat_ivl, ms(s.liveness.heartbeat_s));
      sock->set(zmq::sockopt::heartbeat_timeout, ms(s.liveness.peer_timeout_s));
      sock->set(zmq::sockopt::heartbeat_ttl, std::min(ms(s.liveness.peer_timeout_s), 6553500));
      if (ep.ipv6()) sock->set(zmq::sockopt::ipv6, 1);
      if (router) sock->set(zmq::sockopt::router_mandatory, 1);
      if (s.curve) set_up_curve(router);
      zmq_socket_monitor(sock->handle(), monitor_address, ZMQ_EVENT_ALL);
      monitor.emplace(ctx, zmq::socket_type::pair);
      monitor->connect(monitor_address);
      if (router) {
        sock->bind(s.endpoint);
        endpoint = sock->get(zmq::sockopt::last_endpoint);
      } else {
        sock->connect(s.endpoint);
        endpoint = s.endpoint;
      }
      sock_fd = sock->get(zmq::sockopt::fd);
      monitor_fd = monitor->get(zmq::sockopt::fd);
      if (zap) zap_fd = zap->get(zmq::sockopt::fd);
    } catch (const zmq::error_t& e) {
      throw BridgeError(ErrorCode::bad_settings, "",
                        fmt::format("cannot {} '{}': {}", router ? "bind" : "connect to", s.endpoint, e.what()));
    }
  }

  void set_up_curve(bool router) {
    if (s.curve->public_key.size() != 40 || s.curve->secret_key.size() != 40)
      throw BridgeError(ErrorCode::bad_settings, "", "CURVE keys must be 40-character Z85 texts");
    if (router) {
      for (const auto& k : s.curve_allowed_clients) {
        std::array<std::uint8_t, 32> key{};
        if (k.size() != 40 || !zmq_z85_decode(key.data(), k.c_str()))
          throw BridgeError(ErrorCode::bad_settings, "", fmt::format("allowed client key '{}' is not 40-character Z85", k));
        allowed_keys.push_back(key);
      }
      zap.emplace(ctx, zmq::socket_type::rep);
      zap->bind(zap_address);
      sock->set(zmq::sockopt::curve_server, 1);
      sock->set(zmq::sockopt::curve_secretkey, s.curve->secret_key);
      sock->set(zmq::sockopt::zap_domain, "kiln");
    } else {
      if (s.curve_server_key.size() != 40)
        throw BridgeError(ErrorCode::bad_settings, "", "CURVE needs the controller's 40-character Z85 public key");
      sock->set(zmq::sockopt::curve_serverkey, s.curve_server_key);
      sock->set(zmq::sockopt::curve_publickey, s.curve->public_key);
      sock->set(zmq::sockopt::curve_secretkey, s.curve->secret_key);
    }
  }

  /// Closes every socket and terminates the context, which gives libzmq the linger time to deliver
  /// what is queued. Caller holds sock_m.
  void close_sockets() noexcept {
    if (sockets_closed) return;
    sockets_closed = true;
    try {
      // Stop the monitor while our end of it is open: libzmq sends MONITOR_STOPPED with a blocking send.
      if (sock) zmq_socket_monitor(sock->handle(), nullptr, 0);
      monitor.reset();
      zap.reset();
      sock.reset();
      ctx.close();
    } catch (...) {
    }
  }

  // ---- failure ---------------------------------------------------------------------------------

  /// Sets the failure once; returns false when there was one already.
  bool set_failure(const BridgeError& e, bool observed) {
    {
      std::lock_guard lock(m);
      if (failure) return false;
      failure = e;
      failure_at = Clock::now();
      failure_observed = observed;
      cv.notify_all();
    }
    signal(app_fd);
    return true;
  }

  /// Caller holds sock_m: fail, and tell the peer with ABORT.
  void fail_locked(ErrorCode code, const std::string& cause, bool tell_peer, bool observed = false) {
    const BridgeError e(code, peer_description(), cause);
    if (!set_failure(e, observed)) return;
    spdlog::debug("bridge: {}", e.what());
    if (tell_peer && (adopted || s.role == Role::fluid)) {
      queue_abort(code, cause);
      send_pending();
    }
  }

  void queue_abort(ErrorCode code, const std::string& reason) {
    wire::Abort a{s.role, s.code_name, code, reason};
    wire::Header h;
    h.type = wire::MessageType::abort;
    pending.push_back({true, peer_rid, h, wire::Payload::own(wire::encode(a)), false});
  }

  std::string peer_description() const {
    std::lock_guard lock(m);
    return peer_desc;
  }

  void set_note(std::string text) {
    std::lock_guard lock(m);
    note = std::move(text);
  }

  bool has_failed() const {
    std::lock_guard lock(m);
    return failure.has_value();
  }

  bool is_closing() const {
    std::lock_guard lock(m);
    return closing;
  }

  // ---- the I/O thread --------------------------------------------------------------------------

  void run() {
    io_id = std::this_thread::get_id();
    try {
      loop();
    } catch (const std::exception& e) {
      set_failure(BridgeError(ErrorCode::internal, peer_description(), fmt::format("I/O thread: {}", e.what())), false);
    }
    std::lock_guard sl(sock_m);
    if (!sockets_closed) send_pending();
    close_sockets();
  }

  void loop() {
    for (;;) {
      Clock::time_point due;
      {
        std::lock_guard sl(sock_m);
        {
          std::lock_guard lock(m);
          if (stop) return;
        }
        send_pending();
        drain();
        monitor_events();
        if (zap) answer_zap();
        timers();
        drain();  // a STATUS sent by timers() may have taken the socket's ZMQ_FD signal for new data
        due = next_due();
      }
      // Not the socket itself: data wakes only the solver thread (in next()); this thread services
      // the socket on its timer, which is enough for STATUS, ABORT and checks while the solver computes.
      std::array<pollfd, 3> fds{};
      nfds_t n = 0;
      fds[n++] = {wake_fd, POLLIN, 0};
      fds[n++] = {monitor_fd, POLLIN, 0};
      if (zap_fd >= 0) fds[n++] = {zap_fd, POLLIN, 0};
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now()).count() + 1;
      ::poll(fds.data(), n, static_cast<int>(std::max<long long>(0, wait)));
      if (fds[0].revents & POLLIN) reset(wake_fd);
    }
  }

  Clock::time_point next_due() const {
    auto due = Clock::now() + std::chrono::milliseconds(ms(std::min(live.heartbeat_s, service_interval_s)));
    if (!pending.empty()) due = std::min(due, next_retry);
    return due;
  }

  /// Caller holds sock_m.
  void adopt_now(Adoption a) {
    adopted = true;
    peer_rid = a.routing_id;
    if (auto it = fd_of.find(peer_rid); it != fd_of.end()) peer_fd = it->second;
    fd_of.clear();
    live = a.liveness;
    version = a.version;
    if (a.validation) inbound.emplace(std::move(*a.validation));
    last_heard = last_sent = Clock::now();
    if (a.first) pending.push_back(std::move(*a.first));
    std::deque<LinkEvent> earlier;
    {
      std::lock_guard lock(m);
      peer_desc = a.peer.describe();
      earlier.swap(inbox);
    }
    // Messages that arrived before the adoption: the peer's go through the checks now.
    for (auto& e : earlier) {
      if (auto* raw = std::get_if<RawFrames>(&e); raw && raw->routing_id == peer_rid)
        from_peer(raw->frames);
      else if (auto* other = std::get_if<RawFrames>(&e))
        from_stranger(other->routing_id, other->frames);
      else
        deliver(std::move(e));
    }
    send_pending();
  }

  void deliver(LinkEvent e) {
    delivered = true;
    {
      std::lock_guard lock(m);
      inbox.push_back(std::move(e));
    }
    if (!on_io_thread()) return;  // the solver thread delivered it to itself
    signal(app_fd);
  }

  // ---- sending (caller holds sock_m) -------------------------------------------------------------

  enum class Sent { yes, again, dropped };

  /// Session messages from now on go in packed frames when they are small (version 2, section 3.4).
  /// WELCOME never does: its layout is frozen so that any fluid can read it.
  bool packs(bool to_peer, const wire::Header& h, const wire::Payload& p) const noexcept {
    return to_peer && adopted && version >= wire::first_packing_version && h.type != wire::MessageType::welcome &&
           p.size() < copy_payload_below;
  }

  /// Puts the routing id (ROUTER) and `frames` on the wire as one message. `again`: the peer's queue
  /// is full (retry later); `dropped`: it will never go (failure recorded).
  Sent transmit(bool session, const std::string& rid, std::span<zmq::message_t> frames) {
    const auto flags = zmq::send_flags::dontwait;
    try {
      // ROUTER: EAGAIN (peer's queue full) can only come at the routing id; DEALER: at the first frame.
      const bool first_ok = s.role == Role::controller
                                ? sock->send(zmq::buffer(rid), flags | zmq::send_flags::sndmore).has_value()
                                : sock->send(frames[0], frames.size() > 1 ? flags | zmq::send_flags::sndmore : flags)
                                      .has_value();
      if (!first_ok) {
        next_retry = Clock::now() + std::chrono::milliseconds(2);
        if (!on_io_thread()) wake();
        return Sent::again;
      }
      for (std::size_t i = s.role == Role::controller ? 0 : 1; i < frames.size(); ++i)
        (void)sock->send(frames[i], i + 1 < frames.size() ? flags | zmq::send_flags::sndmore : flags);
    } catch (const zmq::error_t& e) {
      if (e.num() != EHOSTUNREACH) {
        fail_locked(ErrorCode::internal, fmt::format("send failed: {}", e.what()), false);
      } else if (session && !is_closing()) {
        drain();
        if (!has_failed())
          fail_locked(ErrorCode::peer_lost, "the connection closed: the process exited or was killed", false);
      }
      return Sent::dropped;
    }
    return Sent::yes;
  }

  /// Numbers the header (its version too once adopted). Returns whether it counts (not STATUS).
  bool stamp(bool session, wire::Header& h, std::uint64_t& seq, std::size_t payload_bytes) const noexcept {
    const bool numbered = session && h.type != wire::MessageType::status;
    h.sequence = session ? (numbered ? seq + 1 : seq) : 1;
    if (numbered) ++seq;
    if (adopted && session) h.version = version;
    h.payload_bytes = static_cast<std::uint32_t>(payload_bytes);
    return numbered;
  }

  /// What follows a message that went out: the receiving state, the trace, the STATUS timer.
  void sent(bool session, const wire::Header& h, const wire::Payload& payload) {
    if (session) after_sent(h);
    if (recorder) recorder->record(trace::Direction::sent, session, wire::encode(h), payload.bytes);
    last_sent = Clock::now();
  }

  /// Hands one message to libzmq (zero-copy for large payloads, packed when small in version 2).
  Sent send_one(bool to_peer, const std::string& routing_id, wire::Header& header_in, const wire::Payload& payload) {
    if (packs(to_peer, header_in, payload)) {
      std::pair<wire::Header, wire::Payload> one{header_in, payload};
      const Sent r = send_packed({&one, 1});
      header_in = one.first;
      return r;
    }
    const bool session = to_peer && (s.role == Role::fluid || adopted);
    std::uint64_t seq = out_seq;
    stamp(session, header_in, seq, payload.size());
    const auto header = wire::encode(header_in);
    std::array<zmq::message_t, 2> frames{zmq::message_t(header.data(), header.size()), frame_of(payload)};
    const Sent r = transmit(session, to_peer ? peer_rid : routing_id, std::span(frames.data(), payload.empty() ? 1 : 2));
    if (r != Sent::yes) return r;
    out_seq = seq;
    sent(session, header_in, payload);
    return r;
  }

  /// Hands consecutive small session messages to libzmq as one packed frame (all or none).
  Sent send_packed(std::span<std::pair<wire::Header, wire::Payload>> messages) {
    std::uint64_t seq = out_seq;
    std::size_t bytes = 0;
    for (auto& [h, p] : messages) {
      stamp(true, h, seq, p.size());
      bytes += wire::packed_record_bytes(p.size());
    }
    zmq::message_t frame(bytes);
    wire::pack_into(messages, {static_cast<std::byte*>(frame.data()), bytes});
    const Sent r = transmit(true, peer_rid, {&frame, 1});
    if (r != Sent::yes) return r;
    out_seq = seq;
    for (const auto& [h, p] : messages) sent(true, h, p);
    return r;
  }

  /// How many messages from `first` on go into one packed frame (0: batch[first] is not packable).
  std::size_t packable_run(const std::vector<std::pair<wire::Header, wire::Payload>>& batch, std::size_t first,
                           bool to_peer) const noexcept {
    std::size_t n = 0, bytes = 0;
    for (std::size_t i = first; i < batch.size() && packs(to_peer, batch[i].first, batch[i].second); ++i, ++n) {
      bytes += wire::packed_record_bytes(batch[i].second.size());
      if (bytes > packed_frame_max) break;
    }
    return n;
  }

  void send_pending() {
    if (sockets_closed) return;
    while (!pending.empty()) {
      Outgoing& o = pending.front();
      if (send_one(o.to_peer, o.routing_id, o.header, o.payload) == Sent::again) return;
      pop_sent();
    }
  }

  void pop_sent() {
    const bool counted = pending.front().counted;
    pending.pop_front();
    if (counted) {
      std::lock_guard lock(m);
      --unflushed;
      cv.notify_all();
    }
  }

  void after_sent(const wire::Header& h) {
    if (!inbound) return;
    if (h.type == wire::MessageType::window) inbound->sent_window(Window{h.window, h.t, h.dT, h.iteration});
    if (h.type == wire::MessageType::goodbye) inbound->sent_goodbye();
  }

  // ---- receiving (caller holds sock_m) -----------------------------------------------------------

  /// Reads everything the socket has: a receive that returns EAGAIN has processed libzmq's pending
  /// commands, so the socket's ZMQ_FD signals again when anything new arrives.
  void drain() {
    if (sockets_closed) return;
    while (!receive()) {
    }
  }

  /// Reads until a message gives the solver an event (true) or the socket is empty (false: EAGAIN,
  /// so waiting on ZMQ_FD is safe). Saves the EAGAIN receive (a poll in libzmq) when data is there.
  bool drain_until_event() {
    if (sockets_closed) return false;
    delivered = false;
    while (!receive(true)) {
      if (delivered) return true;
    }
    return delivered;
  }

  /// Up to max_receives_per_turn messages; true when the socket had no more (EAGAIN). With
  /// `until_event`, also stops (false) as soon as a message produced an event for the solver.
  bool receive(bool until_event = false) {
    for (int turn = 0; turn < max_receives_per_turn; ++turn) {
      if (until_event && delivered) return false;
      auto& parts = rx_parts;  // reused: no allocation per message
      parts.clear();
      zmq::message_t first;
      if (!sock->recv(first, zmq::recv_flags::dontwait)) return true;
      bool more = first.more();
      parts.push_back(std::move(first));
      while (more) {
        zmq::message_t part;
        (void)sock->recv(part, zmq::recv_flags::none);
        more = part.more();
        if (parts.size() < 8) parts.push_back(std::move(part));  // longer messages are invalid anyway
      }
      std::string rid;
      std::size_t begin = 0;
      if (s.role == Role::controller) {
        rid.assign(static_cast<const char*>(parts[0].data()), parts[0].size());
        begin = 1;
      }
      const int fd = parts.size() > begin ? parts[begin].get(ZMQ_SRCFD) : -1;
      std::vector<wire::Payload> frames;
      for (std::size_t i = begin; i < parts.size(); ++i) frames.push_back(hold(std::move(parts[i])));
      const bool from_session_peer = s.role == Role::fluid ? adopted : (adopted && rid == peer_rid);
      if (from_session_peer && version >= wire::first_packing_version && frames.size() == 1 &&
          wire::is_packed(frames[0].bytes))
        from_peer_packed(frames[0]);
      else
        route(rid, fd, from_session_peer, std::move(frames));
    }
    return false;
  }

  /// One message (the frames after the routing id): to the trace, then to whoever judges it.
  void route(const std::string& rid, int fd, bool from_session_peer, std::vector<wire::Payload> frames) {
    if (recorder && !frames.empty())
      recorder->record(trace::Direction::received, from_session_peer || !adopted, frames[0].bytes,
                       frames.size() > 1 ? frames[1].bytes : std::span<const std::byte>());
    if (from_session_peer) {
      from_peer(frames);
    } else if (adopted) {
      from_stranger(rid, frames);
    } else {
      if (s.role == Role::controller && fd >= 0) fd_of[rid] = fd;
      deliver(RawFrames{rid, std::move(frames)});
    }
  }

  /// A packed frame from the session peer: each record goes on as the message it stands for (header
  /// with PACKED cleared, payload a view into the frame), so the trace and the checks see no packing.
  void from_peer_packed(const wire::Payload& frame) {
    auto headers = std::make_shared<std::vector<std::byte>>();
    std::vector<wire::UnpackedMessage> messages;
    try {
      messages = wire::unpack(frame.bytes, *headers);
    } catch (const BridgeError& e) {
      last_heard = Clock::now();
      if (!has_failed()) fail_locked(e.code(), fmt::format("sent a message that breaks the protocol: {}", e.cause()), true);
      return;
    }
    for (const auto& message : messages) {
      std::vector<wire::Payload> logical{wire::Payload{message.header, headers}};
      if (!message.payload.empty()) logical.push_back(wire::Payload{message.payload, frame.owner});
      route(peer_rid, -1, true, std::move(logical));
    }
  }

  void from_stranger(const std::string& rid, const std::vector<wire::Payload>& frames) {
    // A second peer after the session started: answer a HELLO with REJECT, ignore the rest.
    const auto prefix = frames.empty() ? std::nullopt : wire::peek_prefix(frames[0].bytes);
    if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::hello)) {
      spdlog::warn("bridge: a second peer ({}) sent HELLO while {} is attached; rejected", routing_text(rid),
                   peer_description());
      wire::Reject r{ErrorCode::duplicate_role,
                     fmt::format("the fluid role is taken by {}", peer_description()), s.version_min, s.version_max};
      wire::Header h;
      h.type = wire::MessageType::reject;
      pending.push_back({false, rid, h, wire::Payload::own(wire::encode(r)), false});
      send_pending();
    } else {
      spdlog::warn("bridge: ignored a message from {}, which is not the session peer", routing_text(rid));
    }
  }

  void from_peer(const std::vector<wire::Payload>& frames) {
    last_heard = Clock::now();
    if (has_failed()) return;
    if (!inbound) {  // raw session (replay): pass everything on except STATUS
      const auto prefix = frames.empty() ? std::nullopt : wire::peek_prefix(frames[0].bytes);
      if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::status)) return;
      if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::abort) && frames.size() == 2) {
        try {
          const auto a = wire::decode_abort(frames[1].bytes);
          fail_locked(ErrorCode::peer_aborted, fmt::format("aborted the run: {} [{}]", a.reason, to_string(a.code)), false);
        } catch (const BridgeError&) {
        }
        return;
      }
      deliver(RawFrames{peer_rid, frames});
      return;
    }
    try {
      if (frames.empty() || frames.size() > 2)
        throw BridgeError(ErrorCode::malformed_message, "",
                          fmt::format("message of {} frames (a header and at most one payload)", frames.size()));
      const std::optional<std::size_t> payload_size =
          frames.size() == 2 ? std::optional<std::size_t>(frames[1].size()) : std::nullopt;
      const auto h = wire::decode_header(frames[0].bytes, payload_size, s.max_frame_bytes, s.version_min, s.version_max);
      const wire::Payload payload = frames.size() == 2 ? frames[1] : wire::Payload{};
      auto event = inbound->accept(h, payload);
      if (!event) return;
      if (auto* st = std::get_if<wire::PeerStatus>(&*event)) {
        std::lock_guard lock(m);
        peer_status = st->status;
        peer_status_at = Clock::now();
        return;
      }
      if (auto* a = std::get_if<wire::PeerAbort>(&*event)) {
        fail_locked(ErrorCode::peer_aborted,
                    fmt::format("aborted the run: {} [{}]", a->abort.reason, to_string(a->abort.code)), false);
        return;
      }
      if (std::holds_alternative<wire::PeerGoodbye>(*event)) {
        std::lock_guard lock(m);
        closing = true;
      }
      deliver(std::move(*event));
    } catch (const BridgeError& e) {
      fail_locked(e.code(), fmt::format("sent a message that breaks the protocol: {}", e.cause()), true);
    }
  }

  // ---- monitor and ZAP (I/O thread, holding sock_m) ------------------------------------------------

  void monitor_events() {
    for (;;) {
      zmq::message_t ev;
      if (!monitor->recv(ev, zmq::recv_flags::dontwait)) return;
      zmq::message_t addr;
      if (ev.more()) (void)monitor->recv(addr, zmq::recv_flags::none);
      if (ev.size() < 6) continue;
      std::uint16_t event = 0;
      std::uint32_t value = 0;
      std::memcpy(&event, ev.data(), 2);
      std::memcpy(&value, static_cast<const char*>(ev.data()) + 2, 4);
      const std::string where(static_cast<const char*>(addr.data()), addr.size());
      on_event(event, static_cast<int>(value), where);
    }
  }

  void on_event(std::uint16_t event, int value, const std::string& where) {
    const bool router = s.role == Role::controller;
    switch (event) {
      case ZMQ_EVENT_ACCEPTED: set_note(fmt::format("a peer connected to {} but sent no valid HELLO", where)); break;
      case ZMQ_EVENT_CONNECTED: set_note(fmt::format("connected to {}, but no answer to HELLO", where)); break;
      case ZMQ_EVENT_CONNECT_RETRIED:
        if (!adopted) set_note(fmt::format("nothing listens at {} (connection refused; retrying)", where));
        break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_AUTH:
        if (router)
          set_note("a peer failed CURVE authentication (its public key is not allowed)");
        else
          fail_locked(ErrorCode::auth_failed,
                      "CURVE authentication refused by the controller (is this client's public key allowed?)", false);
        break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL:
      case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL:
        if (router)
          set_note(fmt::format("a connection to {} failed the ZMTP handshake (not a ZeroMQ peer, or CURVE settings differ)", where));
        else
          set_note(fmt::format("the ZMTP handshake with {} failed (not a kiln bridge, or CURVE settings differ: "
                               "check the server key)", where));
        break;
      case ZMQ_EVENT_DISCONNECTED:
        drain();  // an ABORT or GOODBYE that arrived just before the close explains it
        if (adopted && !is_closing() && !has_failed() && (!router || value == peer_fd))
          fail_locked(ErrorCode::peer_lost,
                      "the connection closed: the process exited or was killed, or heartbeats stopped", false);
        break;
      default: break;
    }
  }

  void answer_zap() {
    for (;;) {
      std::vector<zmq::message_t> req;
      for (;;) {
        zmq::message_t part;
        if (!zap->recv(part, zmq::recv_flags::dontwait)) break;
        const bool more = part.more();
        req.push_back(std::move(part));
        if (!more) break;
      }
      if (req.empty()) return;
      if (req.size() < 6) continue;
      bool ok = true;
      if (!allowed_keys.empty()) {
        ok = req.size() >= 7 && req[6].size() == 32 &&
             std::ranges::any_of(allowed_keys, [&](const auto& k) { return std::memcmp(k.data(), req[6].data(), 32) == 0; });
      }
      const std::array<std::string, 6> reply{"1.0", req[1].to_string(), ok ? "200" : "400",
                                             ok ? "OK" : "client key not allowed", "", ""};
      for (std::size_t i = 0; i < reply.size(); ++i)
        (void)zap->send(zmq::buffer(reply[i]), i + 1 < reply.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
    }
  }

  // ---- timers (I/O thread, holding sock_m) ----------------------------------------------------------

  void timers() {
    const auto now = Clock::now();
    std::optional<BridgeError> failed;
    bool observed;
    Clock::time_point failed_at;
    bool is_close;
    {
      std::lock_guard lock(m);
      failed = failure;
      observed = failure_observed;
      failed_at = failure_at;
      is_close = closing;
    }
    if (failed) {
      if (!observed && s.exit_grace_s >= 0 && now - failed_at > std::chrono::duration<double>(s.exit_grace_s)) {
        const BridgeError& e = *failed;
        spdlog::error("{} (the solver did not stop within {} s; exiting)", e.what(), s.exit_grace_s);
        std::fflush(nullptr);
        send_pending();
        close_sockets();  // the ABORT still goes out
        std::_Exit(e.exit_status());
      }
      return;
    }
    if (!adopted || is_close) return;
    if (now - last_heard > std::chrono::duration<double>(live.peer_timeout_s)) {
      fail_locked(ErrorCode::peer_lost,
                  fmt::format("nothing heard for {:.1f} s (no data, no STATUS): the process is frozen or its host or "
                              "network is down", live.peer_timeout_s),
                  true);
      return;
    }
    if (now - last_sent > std::chrono::duration<double>(live.heartbeat_s) && pending.empty()) {
      wire::Status st;
      {
        std::lock_guard lock(m);
        st = wire::Status{state, window, progress};
      }
      wire::Header h;
      h.type = wire::MessageType::status;
      pending.push_back({true, peer_rid, h, wire::Payload::own(wire::encode(st)), false});
      send_pending();
    }
  }

  // ---- solver-thread entry points --------------------------------------------------------------------

  /// Hands `batch` to libzmq right away from the calling thread; what the peer's full queue does not
  /// take yet is queued (pending) for the I/O thread to retry.
  void submit(std::vector<std::pair<wire::Header, wire::Payload>>& batch, bool to_peer, const std::string& routing_id) {
    std::lock_guard sl(sock_m);
    if (sockets_closed) {
      std::lock_guard lock(m);
      unflushed = 0;  // nothing will ever be sent; do not let flush() wait for it
      pending.clear();
      cv.notify_all();
      return;
    }
    std::size_t i = 0;
    while (pending.empty() && i < batch.size()) {  // keep the order: nothing may overtake what is queued
      const std::size_t run = packable_run(batch, i, to_peer);
      const Sent r = run > 0 ? send_packed(std::span(batch).subspan(i, run))
                             : send_one(to_peer, routing_id, batch[i].first, batch[i].second);
      if (r == Sent::again) break;
      i += std::max<std::size_t>(run, 1);
    }
    if (i == batch.size()) return;
    {
      std::lock_guard lock(m);
      unflushed += batch.size() - i;
    }
    for (; i < batch.size(); ++i) pending.push_back({to_peer, routing_id, batch[i].first, std::move(batch[i].second), true});
    // No drain here: the solver thread drains in next(), and while it computes the I/O thread does
    // at its next timer (a send may have consumed the socket's ZMQ_FD signal).
    send_pending();
  }

  std::optional<LinkEvent> next(Clock::time_point deadline) {
    for (;;) {
      {
        std::lock_guard lock(m);
        if (failure) {
          failure_observed = true;
          throw *failure;
        }
        if (!inbox.empty()) {
          LinkEvent e = std::move(inbox.front());
          inbox.pop_front();
          return e;
        }
      }
      {
        std::lock_guard sl(sock_m);
        if (sockets_closed) return std::nullopt;  // closed: nothing will come any more
        if (drain_until_event()) continue;        // else the socket is empty: ZMQ_FD will signal
      }
      {
        std::lock_guard lock(m);
        if (!inbox.empty() || failure) continue;
      }
      const auto now = Clock::now();
      if (now >= deadline) return std::nullopt;
      std::array<pollfd, 2> fds{{{app_fd, POLLIN, 0}, {sock_fd, POLLIN, 0}}};
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
      ::poll(fds.data(), 2, static_cast<int>(std::min<long long>(wait, 1000)));
      if (fds[0].revents & POLLIN) reset(app_fd);
    }
  }
};

Link::Link(LinkSettings settings) : impl_(std::make_unique<Impl>(std::move(settings))) {}
Link::~Link() = default;

const std::string& Link::endpoint() const noexcept { return impl_->endpoint; }

void Link::send(wire::Header h, wire::Payload payload) {
  std::vector<std::pair<wire::Header, wire::Payload>> batch;
  batch.emplace_back(h, std::move(payload));
  impl_->submit(batch, true, {});
}

void Link::send(std::vector<std::pair<wire::Header, wire::Payload>> messages) { impl_->submit(messages, true, {}); }

void Link::send_to(std::string routing_id, wire::Header h, wire::Payload payload) {
  std::vector<std::pair<wire::Header, wire::Payload>> batch;
  batch.emplace_back(h, std::move(payload));
  impl_->submit(batch, false, routing_id);
}

void Link::adopt(std::string routing_id, PeerInfo peer, std::optional<wire::Inbound::Config> validation,
                 Liveness liveness, std::uint16_t version) {
  std::lock_guard sl(impl_->sock_m);
  impl_->adopt_now(Adoption{std::move(routing_id), std::move(peer), std::move(validation), liveness, version, {}});
  impl_->drain();
}

void Link::adopt(std::string routing_id, PeerInfo peer, std::optional<wire::Inbound::Config> validation,
                 Liveness liveness, std::uint16_t version, wire::Header first, wire::Payload first_payload) {
  {
    std::lock_guard lock(impl_->m);
    ++impl_->unflushed;
  }
  std::lock_guard sl(impl_->sock_m);
  impl_->adopt_now(Adoption{std::move(routing_id), std::move(peer), std::move(validation), liveness, version,
                            Outgoing{true, "", first, std::move(first_payload), true}});
  impl_->drain();
}

void Link::close() noexcept { impl_->close(); }

std::optional<LinkEvent> Link::next(Clock::time_point deadline) { return impl_->next(deadline); }

void Link::set_state(wire::PeerState state, std::uint64_t window) noexcept {
  std::lock_guard lock(impl_->m);
  impl_->state = state;
  impl_->window = window;
  impl_->progress = -1.0;
}

void Link::set_progress(double fraction) noexcept {
  std::lock_guard lock(impl_->m);
  impl_->progress = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : -1.0;
}

std::optional<Link::PeerStatusAge> Link::peer_status() const {
  std::lock_guard lock(impl_->m);
  if (!impl_->peer_status) return std::nullopt;
  return PeerStatusAge{*impl_->peer_status,
                       std::chrono::duration<double>(Clock::now() - impl_->peer_status_at).count()};
}

void Link::fail(const BridgeError& error, bool tell_peer) noexcept {
  try {
    std::lock_guard sl(impl_->sock_m);
    if (!impl_->set_failure(error, true)) return;  // the solver thread knows: it is the one failing
    if (!tell_peer || impl_->sockets_closed) return;
    wire::Abort a{impl_->s.role, impl_->s.code_name, error.code(), error.cause()};
    wire::Header h;
    h.type = wire::MessageType::abort;
    {
      std::lock_guard lock(impl_->m);
      ++impl_->unflushed;
    }
    impl_->pending.push_back({true, impl_->peer_rid, h, wire::Payload::own(wire::encode(a)), true});
    impl_->send_pending();
  } catch (...) {
  }
}

void Link::check() {
  std::lock_guard lock(impl_->m);
  if (impl_->failure) {
    impl_->failure_observed = true;
    throw *impl_->failure;
  }
}

void Link::closing() noexcept {
  std::lock_guard lock(impl_->m);
  impl_->closing = true;
}

bool Link::flush(Clock::time_point deadline) {
  std::unique_lock lock(impl_->m);
  return impl_->cv.wait_until(lock, deadline, [&] { return impl_->unflushed == 0; });
}

std::string Link::peer_description() const { return impl_->peer_description(); }

std::string Link::connection_note() const {
  std::lock_guard lock(impl_->m);
  return impl_->note;
}

}  // namespace kiln::bridge::detail
