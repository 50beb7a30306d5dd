#include "connection/link_impl.hpp"
#include "log/log.hpp"

#include <poll.h>

#include <fmt/format.h>

#include "message/packed.hpp"

namespace kiln::bridge::detail {

namespace {

constexpr int max_receives_per_turn = 64;

std::span<const std::byte> bytes_of(const zmq::message_t& m) {
  return {static_cast<const std::byte*>(m.data()), m.size()};
}

/// A received frame as a Payload that keeps the zmq message alive.
wire::Payload hold(zmq::message_t&& m) {
  auto owned = std::make_shared<zmq::message_t>(std::move(m));
  return wire::Payload{bytes_of(*owned), owned};
}

std::string routing_text(const std::string& rid) {
  std::string s;
  for (unsigned char c : rid) s += fmt::format("{:02x}", c);
  return s;
}

}  // namespace

void Link::Impl::adopt_now(Adoption a) {
  adopted = true;
  peer_rid = a.routing_id;
  if (auto it = fd_of.find(peer_rid); it != fd_of.end()) peer_fd = it->second;
  fd_of.clear();
  live = a.liveness;
  version = a.version;
  peer_info = a.peer;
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

void Link::Impl::deliver(LinkEvent e) {
  delivered = true;
  {
    std::lock_guard lock(m);
    inbox.push_back(std::move(e));
  }
  if (!on_io_thread()) return;  // the solver thread delivered it to itself
  signal(app_fd);
}

void Link::Impl::drain() {
  if (sockets_closed) return;
  while (!receive()) {
  }
}

bool Link::Impl::drain_until_event() {
  if (sockets_closed) return false;
  delivered = false;
  while (!receive(true)) {
    if (delivered) return true;
  }
  return delivered;
}

bool Link::Impl::receive(bool until_event) {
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

void Link::Impl::route(const std::string& rid, int fd, bool from_session_peer, std::vector<wire::Payload> frames) {
  if (recorder && !frames.empty())
    recorder->record(false, from_session_peer || !adopted, frames[0].bytes,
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

void Link::Impl::from_peer_packed(const wire::Payload& frame) {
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

void Link::Impl::from_stranger(const std::string& rid, const std::vector<wire::Payload>& frames) {
  // A second peer after the session started: answer a HELLO with REJECT, ignore the rest.
  const auto prefix = frames.empty() ? std::nullopt : wire::peek_prefix(frames[0].bytes);
  if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::hello)) {
    detail::log(s.log, LogLevel::warn, "bridge: a second peer ({}) sent HELLO while {} is attached; rejected", routing_text(rid),
                 peer_description());
    wire::Reject r{ErrorCode::duplicate_role,
                   fmt::format("the fluid role is taken by {}", peer_description()), s.version_min, s.version_max};
    wire::Header h;
    h.type = wire::MessageType::reject;
    h.version = s.version_max;  // REJECT carries the rejecting side's highest version (section 2)
    pending.push_back({false, rid, h, wire::Payload::own(wire::encode(r)), false});
    send_pending();
  } else {
    detail::log(s.log, LogLevel::warn, "bridge: ignored a message from {}, which is not the session peer", routing_text(rid));
  }
}

void Link::Impl::from_peer(const std::vector<wire::Payload>& frames) {
  last_heard = Clock::now();
  if (has_failed()) return;
  if (!inbound) {  // raw session (replay): pass everything on except STATUS
    const auto prefix = frames.empty() ? std::nullopt : wire::peek_prefix(frames[0].bytes);
    if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::status)) return;
    if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::abort) && frames.size() == 2) {
      try {
        const auto a = wire::decode_abort(frames[1].bytes);
        fail_locked(ErrorCode::peer_aborted, fmt::format("aborted the run: {} [{}]", a.reason, code_text(a.code)), false);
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
    // After WELCOME every message carries the negotiated version (section 2).
    const auto h = wire::decode_header(frames[0].bytes, payload_size, s.max_frame_bytes, version, version);
    const wire::Payload payload = frames.size() == 2 ? frames[1] : wire::Payload{};
    auto event = inbound->accept(h, payload);
    const auto now = Clock::now();
    if (h.type != wire::MessageType::status) {
      std::lock_guard lock(m);
      peer_progress_at = now;  // data (or any numbered message) is progress
    }
    if (!event) return;
    if (auto* st = std::get_if<wire::PeerStatus>(&*event)) {
      std::lock_guard lock(m);
      if (!peer_status || !(*peer_status == st->status)) peer_progress_at = now;  // its state, window or progress moved
      peer_status = st->status;
      peer_status_at = now;
      return;
    }
    if (auto* a = std::get_if<wire::PeerAbort>(&*event)) {
      fail_locked(ErrorCode::peer_aborted,
                  fmt::format("aborted the run: {} [{}]", a->abort.reason, code_text(a->abort.code)), false);
      return;
    }
    if (std::holds_alternative<wire::PeerGoodbye>(*event)) {
      std::lock_guard lock(m);
      closing = true;
    }
    deliver(std::move(*event));
  } catch (const BridgeError& e) {
    // A bad value is a well-formed message with an impossible number in it: its cause says so itself.
    fail_locked(e.code(),
                e.code() == ErrorCode::bad_value ? e.cause()
                                                 : fmt::format("sent a message that breaks the protocol: {}", e.cause()),
                true);
  }
}

std::optional<LinkEvent> Link::Impl::next(Clock::time_point deadline) {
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

}  // namespace kiln::bridge::detail
