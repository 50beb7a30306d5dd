// kiln-bench-bridge: the bridge's field exchange against a raw zero-copy libzmq ping-pong of the
// same bytes in the same message pattern, in the same run, on ipc and tcp (loopback).
//
//   kiln-bench-bridge                      # 1e4, 1e5, 1e6 cells x 10 fields each way, ipc and tcp
//   kiln-bench-bridge --cells 10000 --trials 3 --transport ipc
//
// One window of the exchange (serial scheme): controller -> fluid WINDOW (80 bytes), fluid ->
// controller 10 fields of n float64, controller -> fluid 10 fields. The raw ping-pong sends a
// 64-byte message, then the same chunks (4 MiB frames, as the bridge) back and forth with
// zmq_msg_init_data (zero copy) between a ROUTER and a DEALER. Neither side touches the data, so
// the comparison is transport overhead only. Trials of raw and bridge alternate; the table shows
// medians of the trials and the ratio of the medians.
//
// Small-message round trip: raw 64-byte ping-pong vs one bridge window in the parallel scheme with
// one cell and one field each way (WINDOW + FIELD out, FIELD back).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <zmq.hpp>

#include "kiln/bridge/controller.hpp"
#include "kiln/bridge/fluid_peer.hpp"

extern char** environ;
using namespace kiln::bridge;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t fields = 10;
constexpr std::size_t chunk_bytes = default_max_frame_bytes;

std::vector<FieldSpec> numbered(const std::string& prefix) {
  std::vector<FieldSpec> v;
  for (std::size_t i = 0; i < fields; ++i) v.push_back({prefix + std::to_string(i), Location::cell, 1, "1"});
  return v;
}

std::vector<FieldRead> reading(const std::vector<FieldSpec>& v) {
  std::vector<FieldRead> r;
  for (const auto& f : v) r.push_back({f, Need::required});
  return r;
}

CartesianBlock cells_of(std::uint64_t n) { return make_block({0, 0, 0}, {1, 1, 1}, {n, 1, 1}); }

/// Frame sizes of one direction: every field cut into chunks as the bridge cuts it.
std::vector<std::size_t> frames_of(std::uint64_t cells, std::size_t count) {
  std::vector<std::size_t> out;
  const std::size_t bytes = cells * 8;
  for (std::size_t f = 0; f < count; ++f)
    for (std::size_t at = 0; at < bytes; at += chunk_bytes) out.push_back(std::min(chunk_bytes, bytes - at));
  return out;
}

void no_free(void*, void*) noexcept {}

/// Raw side: zero-copy sends of preallocated buffers, receives that are dropped.
struct Raw {
  zmq::context_t ctx{1};
  zmq::socket_t sock;
  std::string peer;  // ROUTER: the DEALER's routing id
  std::vector<char> buffer;
  Raw(bool router, const std::string& endpoint, std::size_t max_frame)
      : sock(ctx, router ? zmq::socket_type::router : zmq::socket_type::dealer), buffer(max_frame, 1) {
    sock.set(zmq::sockopt::linger, 0);
    if (router) {
      sock.bind(endpoint);
    } else {
      sock.connect(endpoint);
      sock.send(zmq::str_buffer("hi"));
    }
  }
  /// ROUTER: learns the DEALER's routing id from its first message.
  void wait_for_peer() {
    zmq::message_t id, hi;
    (void)sock.recv(id);
    (void)sock.recv(hi);
    peer = id.to_string();
  }
  void send(std::size_t bytes) {
    if (!peer.empty()) sock.send(zmq::buffer(peer), zmq::send_flags::sndmore);
    zmq::message_t m(buffer.data(), bytes, no_free, nullptr);
    sock.send(m, zmq::send_flags::none);
  }
  void receive() {
    zmq::message_t m;
    if (!peer.empty()) (void)sock.recv(m);
    (void)sock.recv(m);
  }
  void send_all(const std::vector<std::size_t>& frames) {
    for (auto b : frames) send(b);
  }
  void receive_all(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) receive();
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) throw std::runtime_error("spawn");
  return pid;
}

void reap(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::fprintf(stderr, "peer %d failed (status %d)\n", pid, status);
}

// ---- the peer process ----------------------------------------------------------------------------

int run_peer(const std::string& mode, const std::string& raw_endpoint, const std::string& bridge_endpoint,
             std::uint64_t cells, std::size_t windows, std::size_t trials) {
  if (mode == "exchange") {
    Raw raw(false, raw_endpoint, chunk_bytes);
    FluidPeer bridge({.endpoint = bridge_endpoint, .code_name = "bench-fluid"});
    const auto to_controller = numbered("f");
    bridge.connect({to_controller, reading(numbered("c"))}, cells_of(cells));
    const auto frames = frames_of(cells, fields);
    auto raw_window = [&] {  // tiny message in, big back, big in
      raw.receive();
      raw.send_all(frames);
      raw.receive_all(frames.size());
    };
    auto bridge_window = [&] {
      if (!bridge.next_window()) throw std::runtime_error("GOODBYE too early");
      bridge.send(bridge.outbox(Outbox::Init::none));
      (void)bridge.receive();
    };
    // The schedule the controller follows: a warm-up window of each, then per trial W raw, W bridge.
    bridge_window();
    raw_window();
    for (std::size_t t = 0; t < trials; ++t) {
      for (std::size_t w = 0; w < windows; ++w) raw_window();
      for (std::size_t w = 0; w < windows; ++w) bridge_window();
    }
    if (bridge.next_window()) throw std::runtime_error("expected GOODBYE");
    return 0;
  }
  // small-message round trips, alternating trials as above
  Raw raw(false, raw_endpoint, 64);
  FluidPeer bridge({.endpoint = bridge_endpoint, .code_name = "bench-fluid", .schemes = {Scheme::parallel}});
  bridge.connect({catalogue_fields({"gas_temperature"}), catalogue_reads({"heat_source"})}, cells_of(1));
  auto bridge_window = [&] {
    if (!bridge.next_window()) throw std::runtime_error("GOODBYE too early");
    bridge.send(bridge.outbox(Outbox::Init::none));
    (void)bridge.receive();
  };
  for (std::size_t t = 0; t < trials; ++t) {
    for (std::size_t i = 0; i < windows; ++i) {
      raw.receive();
      raw.send(64);
    }
    for (std::size_t i = 0; i < windows; ++i) bridge_window();
  }
  if (bridge.next_window()) throw std::runtime_error("expected GOODBYE");
  return 0;
}

// ---- the controller process ----------------------------------------------------------------------

std::string endpoint(const std::string& transport, const std::filesystem::path& dir, const std::string& name, int port) {
  return transport == "ipc" ? "ipc://" + (dir / name).string() : "tcp://127.0.0.1:" + std::to_string(port);
}

void exchange(const std::string& transport, std::uint64_t cells, int trials, const std::filesystem::path& dir, int port) {
  const std::size_t windows = std::max<std::size_t>(3, static_cast<std::size_t>(2e7 / static_cast<double>(cells)));
  const std::string raw_ep = endpoint(transport, dir, "raw.sock", port), bridge_ep = endpoint(transport, dir, "bridge.sock", port + 1);
  Raw raw(true, raw_ep, chunk_bytes);  // binds; the peer connects below
  Controller bridge({.endpoint = bridge_ep, .code_name = "bench-controller"});
  const pid_t pid = spawn({"kiln-bench-bridge", "--peer", "exchange", "--raw-endpoint", raw_ep, "--bridge-endpoint",
                           bridge_ep, "--cells", std::to_string(cells), "--windows", std::to_string(windows),
                           "--trials", std::to_string(trials)});
  raw.wait_for_peer();
  bridge.accept({numbered("c"), reading(numbered("f"))});
  const auto frames = frames_of(cells, fields);
  std::vector<double> raw_s, bridge_s;
  std::uint64_t k = 0;
  auto window_bridge = [&] {
    bridge.begin_window({k, static_cast<double>(k), 1.0, 0});
    ++k;
    (void)bridge.receive();
    bridge.send(bridge.outbox(Outbox::Init::none));
  };
  window_bridge();  // warm up: pools, connections
  raw.send(64);
  raw.receive_all(frames.size());
  raw.send_all(frames);
  for (int t = 0; t < trials; ++t) {
    auto t0 = Clock::now();
    for (std::size_t w = 0; w < windows; ++w) {
      raw.send(64);
      raw.receive_all(frames.size());
      raw.send_all(frames);
    }
    raw_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(windows));
    t0 = Clock::now();
    for (std::size_t w = 0; w < windows; ++w) window_bridge();
    bridge_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(windows));
  }
  bridge.finish();
  reap(pid);
  const double bytes = 2.0 * static_cast<double>(cells * 8 * fields);  // both directions per window
  const double r = median(raw_s), b = median(bridge_s);
  std::printf("| %-4s | %9llu | %8.2f | %10.3f | %7.2f | %10.3f | %7.2f | %5.0f %% |\n", transport.c_str(),
              static_cast<unsigned long long>(cells), bytes / 2 / 1e6, r * 1e3, bytes / r / 1e9, b * 1e3, bytes / b / 1e9,
              100.0 * r / b);
  std::fflush(stdout);
}

void round_trip(const std::string& transport, int trials, const std::filesystem::path& dir, int port) {
  const std::size_t n = 2000;
  const std::string raw_ep = endpoint(transport, dir, "raw_rt.sock", port), bridge_ep = endpoint(transport, dir, "bridge_rt.sock", port + 1);
  Raw raw(true, raw_ep, 64);
  Controller bridge({.endpoint = bridge_ep, .code_name = "bench-controller", .scheme = Scheme::parallel});
  const pid_t pid = spawn({"kiln-bench-bridge", "--peer", "small", "--raw-endpoint", raw_ep, "--bridge-endpoint",
                           bridge_ep, "--cells", "1", "--windows", std::to_string(n), "--trials", std::to_string(trials)});
  raw.wait_for_peer();
  bridge.accept({catalogue_fields({"heat_source"}), catalogue_reads({"gas_temperature"})});
  std::vector<double> raw_s, bridge_s;
  std::uint64_t k = 0;
  for (int t = 0; t < trials; ++t) {
    auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      raw.send(64);
      raw.receive();
    }
    raw_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(n));
    t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i, ++k) {
      bridge.begin_window({k, static_cast<double>(k), 1.0, 0});
      bridge.send(bridge.outbox(Outbox::Init::none));
      (void)bridge.receive();
    }
    bridge_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(n));
  }
  bridge.finish();
  reap(pid);
  const double r = median(raw_s), b = median(bridge_s);
  std::printf("| %-4s | raw 64 B ping-pong %7.1f us | bridge window (1 cell, 1 field each way) %7.1f us | %4.2f x |\n",
              transport.c_str(), r * 1e6, b * 1e6, b / r);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("kiln-bench-bridge: bridge field exchange against raw zero-copy libzmq in the same run");
  std::vector<std::uint64_t> cells{10000, 100000, 1000000};
  std::vector<std::string> transports{"ipc", "tcp"};
  int trials = 5;
  std::string peer, raw_ep, bridge_ep;
  std::size_t windows = 0;
  bool round_trip_only = false;
  app.add_flag("--round-trip-only", round_trip_only, "only the small-message round trip");
  app.add_option("--cells", cells, "cell counts (10 fields each way)");
  app.add_option("--transport", transports)->check(CLI::IsMember({"ipc", "tcp"}));
  app.add_option("--trials", trials, "alternating raw/bridge trials; medians are shown");
  app.add_option("--peer", peer)->group("");  // internal: the spawned peer process
  app.add_option("--raw-endpoint", raw_ep)->group("");
  app.add_option("--bridge-endpoint", bridge_ep)->group("");
  app.add_option("--windows", windows)->group("");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  try {
    if (!peer.empty()) return run_peer(peer, raw_ep, bridge_ep, cells.front(), windows, static_cast<std::size_t>(trials));
    const auto dir = std::filesystem::temp_directory_path() / ("kiln-bench-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    int port = 47000 + getpid() % 1000 * 10;
    std::printf("field exchange, serial window: WINDOW, 10 fields fluid -> controller, 10 fields back; %d trials, medians\n\n",
                trials);
    std::printf("| net  |     cells | MB/dir   | raw ms/win | raw GB/s | bridge ms/win | GB/s | bridge/raw |\n");
    std::printf("|------|-----------|----------|------------|----------|---------------|------|------------|\n");
    for (const auto& t : transports)
      for (auto n : cells)
        if (!round_trip_only) exchange(t, n, trials, dir, port += 2);
    std::printf("\nsmall-message round trip, %d alternating trials x 2000, medians\n\n", trials);
    for (const auto& t : transports) round_trip(t, trials, dir, port += 2);
    std::filesystem::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kiln-bench-bridge: %s\n", e.what());
    return 1;
  }
}
