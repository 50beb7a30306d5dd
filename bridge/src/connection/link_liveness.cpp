#include "connection/link_impl.hpp"
#include "log/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "connection/endpoint.hpp"
#include "session/local_host.hpp"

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
  detail::log(s.log, LogLevel::debug, "bridge: {}", e.what());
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

bool Link::Impl::delivered_answer() const {
  std::lock_guard lock(m);
  return !inbox.empty();
}

namespace {

enum class ProcessState { gone, stopped, running, unknown };

/// The state of process `pid` on this machine from /proc/<pid>/stat (the letter after "(comm)").
ProcessState process_state(std::uint32_t pid) {
  if (pid == 0) return ProcessState::unknown;
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  std::string stat;
  if (!in || !std::getline(in, stat)) return ProcessState::gone;
  const auto close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return ProcessState::unknown;
  switch (stat[close + 2]) {
    case 'Z':
    case 'X': return ProcessState::gone;
    case 'T':
    case 't': return ProcessState::stopped;
    default: return ProcessState::running;
  }
}

}  // namespace

Link::Impl::Lost Link::Impl::lost_connection() {
  const std::string limit =
      fmt::format("ZMQ_MAXMSGSIZE = max_frame_bytes + 65536 = {} bytes", s.max_frame_bytes + 65536);
  const bool here = parse_endpoint(s.endpoint).transport == Transport::ipc || peer_info.host == host_name() ||
                    peer_info.host == "localhost";
  if (!here)
    return {ErrorCode::peer_lost,
            fmt::format("the connection closed: the process exited or was killed, its host or the network went down, or "
                        "libzmq dropped a frame above the receiver's size limit (here {})",
                        limit)};
  // A killed process closes its sockets before it becomes a zombie: give it a moment to get there.
  ProcessState st = process_state(peer_info.pid);
  for (int i = 0; i < 30 && st == ProcessState::running; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    st = process_state(peer_info.pid);
  }
  switch (st) {
    case ProcessState::gone:
    case ProcessState::unknown:
      return {ErrorCode::peer_lost, "the connection closed: the process exited or was killed"};
    case ProcessState::stopped:
      return {ErrorCode::peer_lost, fmt::format("the connection closed: the process (pid {}) is stopped (SIGSTOP or a "
                                                "debugger), so its heartbeats stopped",
                                                peer_info.pid)};
    case ProcessState::running: break;
  }
  // Alive and running, yet libzmq closed the connection: what libzmq does with a frame above a
  // receiver's ZMQ_MAXMSGSIZE (the only ZMTP failure a working peer causes, PROTOCOL.md section 1).
  return {ErrorCode::frame_too_large,
          fmt::format("the connection closed although its process (pid {}) is still running. libzmq closes a connection "
                      "when one side sends a frame above the other's ZMQ_MAXMSGSIZE (kiln: max_frame_bytes + 65536): "
                      "this side accepts frames up to {} bytes and sent frames of up to {} bytes; the peer announced "
                      "max_frame_bytes = {}. Chunks must not exceed the smaller max_frame_bytes of the two sides "
                      "(PROTOCOL.md section 3.2)",
                      peer_info.pid, s.max_frame_bytes + 65536, largest_frame_sent, peer_max_frame_bytes)};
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
      detail::log(s.log, LogLevel::error, "{} (the solver did not stop within {} s; exiting)", e.what(), s.exit_grace_s);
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
