#include "connection/link_impl.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "message/packed.hpp"

namespace kiln::bridge::detail {

namespace {

constexpr std::size_t copy_payload_below = 4096;  // smaller payloads are copied into the frame, not lent
constexpr std::size_t packed_frame_max = 65536;    // a packed frame (version 2) holds at most this many bytes

void release_payload(void*, void* hint) noexcept { delete static_cast<std::shared_ptr<const void>*>(hint); }

/// A zero-copy frame over the payload; libzmq calls release_payload when it is done with it. A small
/// payload is copied instead: lending it costs two allocations and a release from libzmq's thread.
zmq::message_t frame_of(const wire::Payload& p) {
  if (p.empty()) return zmq::message_t();
  if (p.size() < copy_payload_below) return zmq::message_t(p.bytes.data(), p.size());
  auto* hint = new std::shared_ptr<const void>(p.owner);
  return zmq::message_t(const_cast<std::byte*>(p.bytes.data()), p.size(), release_payload, hint);
}

}  // namespace

bool Link::Impl::packs(bool to_peer, const wire::Header& h, const wire::Payload& p) const noexcept {
  return to_peer && adopted && version >= wire::first_packing_version && h.type != wire::MessageType::welcome &&
         p.size() < copy_payload_below;
}

Link::Impl::Sent Link::Impl::transmit(bool session, const std::string& rid, std::span<zmq::message_t> frames) {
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
      if (!has_failed()) {
        const auto lost = lost_connection();
        fail_locked(lost.code, lost.cause, false);
      }
    }
    return Sent::dropped;
  }
  return Sent::yes;
}

void Link::Impl::stamp(bool session, wire::Header& h, std::uint64_t& seq, std::size_t payload_bytes) const noexcept {
  const bool numbered = session && h.type != wire::MessageType::status;
  h.sequence = session ? (numbered ? seq + 1 : seq) : 1;
  if (numbered) ++seq;
  if (adopted && session) h.version = version;
  h.payload_bytes = static_cast<std::uint32_t>(payload_bytes);
}

void Link::Impl::sent(bool session, const wire::Header& h, const wire::Payload& payload) {
  if (session) {
    after_sent(h);
    largest_frame_sent = std::max(largest_frame_sent, payload.size());
  }
  if (recorder) recorder->record(true, session, wire::encode(h), payload.bytes);
  last_sent = Clock::now();
}

Link::Impl::Sent Link::Impl::send_one(bool to_peer, const std::string& routing_id, wire::Header& header_in, const wire::Payload& payload) {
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

Link::Impl::Sent Link::Impl::send_packed(std::span<std::pair<wire::Header, wire::Payload>> messages) {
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

std::size_t Link::Impl::packable_run(const std::vector<std::pair<wire::Header, wire::Payload>>& batch,
                                     std::size_t first, bool to_peer) const noexcept {
  std::size_t n = 0, bytes = 0;
  for (std::size_t i = first; i < batch.size() && packs(to_peer, batch[i].first, batch[i].second); ++i, ++n) {
    bytes += wire::packed_record_bytes(batch[i].second.size());
    if (bytes > packed_frame_max) break;
  }
  return n;
}

void Link::Impl::send_pending() {
  if (sockets_closed) return;
  while (!pending.empty()) {
    Outgoing& o = pending.front();
    if (send_one(o.to_peer, o.routing_id, o.header, o.payload) == Sent::again) return;
    pop_sent();
  }
}

void Link::Impl::pop_sent() {
  const bool counted = pending.front().counted;
  pending.pop_front();
  if (counted) {
    std::lock_guard lock(m);
    --unflushed;
    cv.notify_all();
  }
}

void Link::Impl::after_sent(const wire::Header& h) {
  if (!inbound) return;
  if (h.type == wire::MessageType::window) inbound->sent_window(Window{h.window, h.t, h.dT, h.iteration});
  if (h.type == wire::MessageType::goodbye) inbound->sent_goodbye();
}

void Link::Impl::submit(std::vector<std::pair<wire::Header, wire::Payload>>& batch, bool to_peer, const std::string& routing_id) {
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

}  // namespace kiln::bridge::detail
