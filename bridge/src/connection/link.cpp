#include "connection/link_impl.hpp"
#include "log/log.hpp"

#include <malloc.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/eventfd.h>

#include <algorithm>

#include <fmt/format.h>

namespace kiln::bridge::detail {

namespace {

/// Every window frees the fields it received (tens of MiB) at once; glibc would hand that memory back
/// to the kernel (trim, munmap) and fault it in again for the next window, which costs as much as
/// the transfer. Raise the thresholds once per process so freed receive buffers are reused.
void keep_freed_memory(const LogSink& log) {
  static std::once_flag once;
  std::call_once(once, [&] {
    // 32 MiB is the largest mmap threshold glibc accepts on 64-bit systems (HEAP_MAX_SIZE / 2);
    // frames are at most max_frame_bytes (4 MiB by default), so they come from the heap.
    const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
    const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 512 << 20) == 1;
    if (!mmap_ok || !trim_ok) detail::log(log, LogLevel::debug, "bridge: glibc refused the malloc thresholds; receive buffers may be faulted in every window");
  });
}

}  // namespace

Link::Impl::Impl(LinkSettings settings) : s(std::move(settings)), live(s.liveness) {
  if (s.tune_malloc) keep_freed_memory(s.log);
  peer_desc = s.role == Role::controller ? "the fluid" : "the controller";
  open_socket();
  wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  app_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd < 0 || app_fd < 0) throw BridgeError(ErrorCode::internal, "", "eventfd failed");
  if (!s.trace.empty()) {
    if (!s.trace_opener)
      throw BridgeError(ErrorCode::bad_settings, "",
                        fmt::format("cannot record the trace '{}': this program has no trace recorder (link "
                                    "kiln_bridge_trace and set trace_opener = kiln::bridge::hdf5_trace_opener())",
                                    s.trace.string()));
    try {
      recorder = s.trace_opener(s.trace, s.role, s.code_name, endpoint);
    } catch (const std::exception& e) {
      throw BridgeError(ErrorCode::bad_settings, "", fmt::format("cannot record the trace: {}", e.what()));
    }
  }
  io = std::thread([this] { run(); });
}

void Link::Impl::close() noexcept {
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

void Link::Impl::run() {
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

void Link::Impl::loop() {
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

Clock::time_point Link::Impl::next_due() const {
  auto due = Clock::now() + std::chrono::milliseconds(ms(std::min(live.heartbeat_s, service_interval_s)));
  if (!pending.empty()) due = std::min(due, next_retry);
  return due;
}

namespace {

/// Blocks every signal in the calling thread while it lives. The I/O thread and libzmq's threads
/// (started with the first socket) inherit the mask, so a host's signals are never delivered to
/// the library's threads, where the host's handlers do not expect to run.
class AllSignalsBlocked {
 public:
  AllSignalsBlocked() {
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &saved_);
  }
  ~AllSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }
  AllSignalsBlocked(const AllSignalsBlocked&) = delete;
  AllSignalsBlocked& operator=(const AllSignalsBlocked&) = delete;

 private:
  sigset_t saved_{};
};

std::unique_ptr<Link::Impl> make_impl(LinkSettings settings) {
  const AllSignalsBlocked blocked;
  return std::make_unique<Link::Impl>(std::move(settings));
}

}  // namespace

Link::Link(LinkSettings settings) : impl_(make_impl(std::move(settings))) {}
Link::~Link() = default;

const std::string& Link::endpoint() const noexcept { return impl_->endpoint; }
const LogSink& Link::log_sink() const noexcept { return impl_->s.log; }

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

void Link::set_peer_max_frame_bytes(std::size_t bytes) noexcept {
  std::lock_guard sl(impl_->sock_m);
  impl_->peer_max_frame_bytes = bytes;
}

std::optional<LinkEvent> Link::next(Clock::time_point deadline) { return impl_->next(deadline); }

void Link::set_state(wire::PeerState state, std::uint64_t window) noexcept {
  std::lock_guard lock(impl_->m);
  impl_->state = state;
  impl_->window = window;
  impl_->progress = -1.0;
}

void Link::set_progress(double fraction) noexcept {
  std::lock_guard lock(impl_->m);
  impl_->progress = std::isfinite(fraction) && fraction >= 0.0 ? std::min(fraction, 1.0) : -1.0;
}

std::optional<Link::PeerStatusAge> Link::peer_status() const {
  std::lock_guard lock(impl_->m);
  if (!impl_->peer_status) return std::nullopt;
  const auto now = Clock::now();
  return PeerStatusAge{*impl_->peer_status, std::chrono::duration<double>(now - impl_->peer_status_at).count(),
                       std::chrono::duration<double>(now - impl_->peer_progress_at).count()};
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
