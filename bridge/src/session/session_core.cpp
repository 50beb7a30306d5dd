#include "session/session_core.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace kiln::bridge::detail {

namespace {
constexpr auto flush_on_exit = std::chrono::seconds(1);
constexpr auto progress_poll = std::chrono::milliseconds(250);  // how often a wait looks at the peer's progress
}

wire::Header window_header(wire::MessageType type, const Window& w) {
  wire::Header h;
  h.type = type;
  h.window = w.index;
  h.t = w.t;
  h.dT = w.dT;
  h.iteration = w.iteration;
  return h;
}

SessionCore::SessionCore(Role r, LinkSettings link_settings)
    : role(r),
      code_name(link_settings.code_name),
      max_frame_bytes(link_settings.max_frame_bytes),
      link(std::make_unique<Link>(std::move(link_settings))) {}

SessionCore::~SessionCore() {
  if (!finished) {
    abort(std::uncaught_exceptions() > 0
              ? fmt::format("the {} stopped on an error", role == Role::controller ? "controller" : "fluid")
              : fmt::format("the {} closed the bridge without finishing the run", role == Role::controller ? "controller" : "fluid"),
          ErrorCode::local_failure);
  }
}

const std::vector<FieldSpec>& SessionCore::writes() const {
  return role == Role::controller ? schema.controller_writes : schema.fluid_writes;
}
const std::vector<FieldSpec>& SessionCore::reads() const {
  return role == Role::controller ? schema.fluid_writes : schema.controller_writes;
}

void SessionCore::require_connected(std::string_view call) const {
  if (!connected) throw std::logic_error(fmt::format("bridge: {}() before the handshake", call));
  if (finished) throw std::logic_error(fmt::format("bridge: {}() after the session ended", call));
}

Outbox SessionCore::outbox(Outbox::Init init) {
  require_connected("outbox");
  if (!outbox_specs) outbox_specs = std::make_shared<const std::vector<FieldSpec>>(writes());
  Outbox o;
  o.specs_ = outbox_specs;
  o.items_ = static_cast<std::size_t>(cells);
  o.buffers_.reserve(o.specs_->size());
  o.sizes_.reserve(o.specs_->size());
  for (const auto& f : *o.specs_) {
    const std::size_t n = o.items_ * f.components;
    auto buffer = pool->get(n);
    if (init == Outbox::Init::zero) std::fill_n(buffer.get(), n, 0.0);
    o.buffers_.push_back(std::move(buffer));
    o.sizes_.push_back(n);
  }
  return o;
}

void SessionCore::open_window(const Window& w) {
  if (!sent || !received)
    throw std::logic_error(fmt::format("bridge: window {} still needs {}", window->index,
                                       !sent && !received ? "send() and receive()" : !sent ? "send()" : "receive()"));
  window = w;
  sent = false;
  received = false;
  link->set_state(wire::PeerState::computing, w.index);
}

void SessionCore::chunk_array(Batch& batch, wire::Header h, const wire::Payload& whole, std::size_t element_bytes) const {
  const std::size_t total = whole.size() / element_bytes;
  const std::size_t per_chunk = std::max<std::size_t>(1, chunk_bytes / element_bytes);
  const std::size_t count = std::max<std::size_t>(1, (total + per_chunk - 1) / per_chunk);
  h.total = total;
  h.chunk_count = static_cast<std::uint32_t>(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t first = i * per_chunk;
    const std::size_t n = std::min(per_chunk, total - std::min(total, first));
    h.offset = first;
    h.chunk_index = static_cast<std::uint32_t>(i);
    h.payload_bytes = static_cast<std::uint32_t>(n * element_bytes);
    batch.emplace_back(h, wire::Payload{whole.bytes.subspan(first * element_bytes, n * element_bytes), whole.owner});
  }
}

void SessionCore::send(Outbox&& out) {
  require_connected("send");
  if (!window) throw std::logic_error("bridge: send() before a window is open");
  if (sent) throw std::logic_error(fmt::format("bridge: send() twice in window {}", window->index));
  if (!out.specs_ || out.specs_ != outbox_specs || out.items_ != cells)
    throw std::logic_error("bridge: send() with an outbox that was not made by this session's outbox()");
  link->check();
  // Nothing impossible leaves this process (PROTOCOL.md section 5): a NaN or out-of-range value is
  // this side's failure, named here, not the peer's when it arrives there.
  for (std::size_t f = 0; f < out.specs_->size(); ++f) {
    const auto& spec = (*out.specs_)[f];
    try {
      wire::check_values({&spec, value_range(spec.name), &cell_summary, window->index},
                         {out.buffers_[f].get(), out.sizes_[f]}, 0, fmt::format("{} computed", code_name));
    } catch (const BridgeError& e) {
      fail_here(e);
    }
  }
  Batch batch;
  if (staged_window) batch.emplace_back(*std::exchange(staged_window, std::nullopt), wire::Payload{});
  batch.reserve(1 + out.specs_->size());
  for (std::size_t f = 0; f < out.specs_->size(); ++f) {
    wire::Header h = window_header(wire::MessageType::field, *window);
    h.array = static_cast<std::uint32_t>(f);
    const auto& buffer = out.buffers_[f];
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(buffer.get()), out.sizes_[f] * sizeof(double));
    chunk_array(batch, h, wire::Payload{bytes, std::shared_ptr<const void>(buffer, buffer.get())}, sizeof(double));
  }
  link->send(std::move(batch));
  out = Outbox();
  sent = true;
}

void SessionCore::submit_staged_window() {
  if (staged_window) link->send(*std::exchange(staged_window, std::nullopt));
}

Fields SessionCore::receive() {
  require_connected("receive");
  if (!window) throw std::logic_error("bridge: receive() before a window is open");
  if (received) throw std::logic_error(fmt::format("bridge: receive() twice in window {}", window->index));
  received = true;
  submit_staged_window();
  if (reads().empty()) {
    link->check();
    return Fields(*window, {});
  }
  link->set_state(wire::PeerState::waiting, window->index);
  auto e = await("fields for window", schema.liveness.stall_timeout_s, ErrorCode::stall_timeout, window->index);
  link->set_state(wire::PeerState::computing, window->index);
  auto* f = std::get_if<wire::FieldsReceived>(&e);
  if (!f) fail(ErrorCode::internal, "the peer's fields did not come next");
  return std::move(f->fields);
}

RawFrames SessionCore::await_handshake(Clock::time_point deadline, const std::string& who, const std::string& missing) {
  for (;;) {
    std::optional<LinkEvent> e;
    try {
      e = link->next(deadline);
    } catch (...) {
      finished = true;
      throw;
    }
    if (!e) {
      finished = true;
      const auto note = link->connection_note();
      throw BridgeError(ErrorCode::connect_timeout, who, fmt::format("{}{}", missing, note.empty() ? "" : " (" + note + ")"));
    }
    if (auto* raw = std::get_if<RawFrames>(&*e)) return std::move(*raw);
  }
}

wire::InboundEvent SessionCore::await(std::string_view what, double timeout_s, ErrorCode code,
                                      std::optional<std::uint64_t> window_index) {
  if (held_event) {
    auto e = std::move(*held_event);
    held_event.reset();
    return e;
  }
  waiting_since.reset();
  const auto deadline = deadline_in(timeout_s);
  const bool watch_progress = code == ErrorCode::stall_timeout;
  for (;;) {
    const auto wake = watch_progress ? std::min(deadline, Clock::now() + progress_poll) : deadline;
    auto e = link->next(wake);
    if (!e && Clock::now() >= wake && Clock::now() < deadline) {  // (before `wake`: the link closed)
      if (const auto stuck = no_progress(); !stuck.empty())
        fail(ErrorCode::stall_timeout,
             fmt::format("no {}{}: {}", what, window_index ? fmt::format(" {}", *window_index) : std::string(), stuck));
      continue;
    }
    if (!e) {
      fail(code, fmt::format("no {}{} within {} s {}{}", what, window_index ? fmt::format(" {}", *window_index) : std::string(),
                             timeout_s, peer_state_note(),
                             code == ErrorCode::stall_timeout ? "; raise stall_timeout_s if its windows take longer" : ""));
    }
    if (auto* ev = std::get_if<wire::InboundEvent>(&*e)) return std::move(*ev);
    // RawFrames after the handshake only come from a raw (replay) session; they are not expected here.
    fail(ErrorCode::internal, "raw message in a checked session");
  }
}

bool SessionCore::wait_ready(double timeout_s) {
  require_connected("wait");
  if (held_event) return true;
  if (!waiting_since) {
    waiting_since = Clock::now();
    link->set_state(wire::PeerState::waiting, window ? window->index : 0);  // the peer must not see a stall
  }
  auto e = link->next(deadline_in(std::max(0.0, timeout_s)));
  if (e) {
    auto* ev = std::get_if<wire::InboundEvent>(&*e);
    if (!ev) fail(ErrorCode::internal, "raw message in a checked session");
    held_event = std::move(*ev);
    waiting_since.reset();
    return true;
  }
  const double waited = std::chrono::duration<double>(Clock::now() - *waiting_since).count();
  if (const auto stuck = no_progress(); !stuck.empty()) fail(ErrorCode::stall_timeout, fmt::format("nothing from it: {}", stuck));
  if (waited > schema.liveness.stall_timeout_s)
    fail(ErrorCode::stall_timeout, fmt::format("nothing from it for {:.1f} s {}; raise stall_timeout_s if its windows "
                                               "take longer", waited, peer_state_note()));
  return false;
}

std::string SessionCore::peer_state_note() const {
  const auto st = link->peer_status();
  if (!st) return "(no STATUS received from it)";
  const auto& s = st->status;
  return fmt::format("(it last reported: {} window {}{}, {:.1f} s ago)", wire::to_string(s.state), s.window,
                     s.progress >= 0 ? fmt::format(", {:.0f} % done", 100 * s.progress) : std::string(), st->age_s);
}

std::string SessionCore::no_progress() const {
  const auto st = link->peer_status();
  if (!st || st->status.state != wire::PeerState::computing || st->status.progress < 0 ||
      st->progress_age_s <= progress_timeout_s)
    return "";
  return fmt::format("it has made no progress for {:.1f} s, longer than progress_timeout_s = {} s (it keeps reporting "
                     "computing window {}, {:.0f} % done): the peer is alive but stuck or running away",
                     st->progress_age_s, progress_timeout_s, st->status.window, 100 * st->status.progress);
}

void SessionCore::fail(ErrorCode code, const std::string& cause) {
  const BridgeError e(code, link->peer_description(), cause);
  link->fail(e, true);
  link->flush(Clock::now() + flush_on_exit);
  link->close();
  finished = true;
  throw e;
}

void SessionCore::fail_here(const BridgeError& e) {
  link->fail(e, true);
  link->flush(Clock::now() + flush_on_exit);
  link->close();
  finished = true;
  throw e;
}

void SessionCore::abort(std::string_view reason, ErrorCode code) noexcept {
  try {
    link->fail(BridgeError(code, link->peer_description(), std::string(reason)), true);
    link->flush(Clock::now() + flush_on_exit);
    link->close();
  } catch (...) {
  }
  finished = true;
}

}  // namespace kiln::bridge::detail
