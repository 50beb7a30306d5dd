#include "connection/link_impl.hpp"

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace kiln::bridge::detail {

bool Link::Impl::set_failure(const BridgeError& e, bool observed) {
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

void Link::Impl::fail_locked(ErrorCode code, const std::string& cause, bool tell_peer, bool observed) {
  const BridgeError e(code, peer_description(), cause);
  if (!set_failure(e, observed)) return;
  spdlog::debug("bridge: {}", e.what());
  if (tell_peer && (adopted || s.role == Role::fluid)) {
    queue_abort(code, cause);
    send_pending();
  }
}

void Link::Impl::queue_abort(ErrorCode code, const std::string& reason) {
  wire::Abort a{s.role, s.code_name, code, reason};
  wire::Header h;
  h.type = wire::MessageType::abort;
  pending.push_back({true, peer_rid, h, wire::Payload::own(wire::encode(a)), false});
}

std::string Link::Impl::peer_description() const {
  std::lock_guard lock(m);
  return peer_desc;
}

void Link::Impl::set_note(std::string text) {
  std::lock_guard lock(m);
  note = std::move(text);
}

bool Link::Impl::has_failed() const {
  std::lock_guard lock(m);
  return failure.has_value();
}

bool Link::Impl::is_closing() const {
  std::lock_guard lock(m);
  return closing;
}

void Link::Impl::timers() {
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

}  // namespace kiln::bridge::detail
