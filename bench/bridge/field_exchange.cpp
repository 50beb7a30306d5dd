// kiln-bench-bridge: the bridge's field exchange against a raw zero-copy libzmq ping-pong of the
// same bytes in the same message pattern, in the same run, on ipc and tcp (loopback).
//
//   kiln-bench-bridge                      # 1e4, 1e5, 1e6 cells x 10 fields each way, ipc and tcp
//   kiln-bench-bridge --cells 10000 --trials 3 --transport ipc
//   kiln-bench-bridge --round-trip-only --repeat 3     # the small-message round trip, three runs
//   perf record -g -- kiln-bench-bridge --round-trip-only --only bridge   # one side alone
//
// One window of the exchange (serial scheme): controller -> fluid WINDOW (80 bytes), fluid ->
// controller 10 fields of n float64, controller -> fluid 10 fields. The raw ping-pong sends a
// 64-byte message, then the same chunks (4 MiB frames, as the bridge) back and forth with
// zmq_msg_init_data (zero copy) between a ROUTER and a DEALER. Neither side touches the data, so
// the comparison is transport overhead only. Trials of raw and bridge alternate; the table shows
// medians of the trials and the ratio of the medians.
//
// Small-message round trip: one bridge window in the parallel scheme with one cell and one field
// each way against a raw ping-pong of the same bytes. In protocol version 1 the bridge sends, to the
// fluid, WINDOW (one 80-byte header frame) and FIELD (80-byte header frame + 8-byte payload frame) as
// two ZeroMQ messages, and back FIELD (80 + 8, one message of two frames): 3 messages, 5 frames (plus
// the ROUTER's routing-id frames). Version 2 packs them (PROTOCOL.md section 3.4): WINDOW + FIELD in
// one 168-byte frame out, FIELD in one 88-byte frame back. The raw side sends the same bytes, 168 B
// out and 88 B back, as one zero-copy frame each way: 2 messages, 2 frames. `--protocol 1 2` runs
// both versions in turn. Many short trials
// (--rt-trials pairs of --rt-per-trial round trips) alternate raw and bridge, and which of them goes
// first; the ratio is the median over the pairs of bridge/raw, so a change of the machine's load
// between trials cancels out. CPU is the CPU time of both processes (every thread: the caller,
// libzmq's I/O thread, the bridge's I/O thread) per round trip, less sensitive to the load than
// the elapsed time.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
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
  std::string bound;  // ROUTER: the endpoint it bound
  std::vector<char> buffer;
  Raw(bool router, const std::string& endpoint, std::size_t max_frame)
      : sock(ctx, router ? zmq::socket_type::router : zmq::socket_type::dealer), buffer(max_frame, 1) {
    sock.set(zmq::sockopt::linger, 0);
    if (router) {
      sock.bind(endpoint);
      bound = sock.get(zmq::sockopt::last_endpoint);  // tcp://127.0.0.1:* picks a free port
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
  void send_copy(const void* data, std::size_t bytes) {
    if (!peer.empty()) sock.send(zmq::buffer(peer), zmq::send_flags::sndmore);
    sock.send(zmq::const_buffer(data, bytes), zmq::send_flags::none);
  }
  zmq::message_t receive_message() {
    zmq::message_t m;
    if (!peer.empty()) (void)sock.recv(m);
    (void)sock.recv(m);
    return m;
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

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

/// CPU time of this process (all its threads: the caller, libzmq's I/O thread, the bridge's).
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string load_average() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return "?";
  char text[64] = {};
  const bool ok = std::fgets(text, sizeof text, f) != nullptr;
  std::fclose(f);
  if (!ok) return "?";
  std::string s(text);
  std::size_t at = 0;
  for (int i = 0; i < 3 && at != std::string::npos; ++i) at = s.find(' ', at + 1);  // the 1, 5 and 15 min averages
  return s.substr(0, at);
}

// The small-message round trip. The bridge's window (parallel scheme, 1 cell, 1 field each way)
// puts WINDOW (80-byte header) and FIELD (80-byte header + 8 bytes) on the wire to the fluid and
// FIELD (80 + 8) back; the raw ping-pong sends the same bytes, one zero-copy frame each way.
constexpr std::size_t rt_out_bytes = 80 + 80 + 8, rt_back_bytes = 80 + 8;

/// Which round trips a trial runs, in order: raw and bridge alternate, and so does who goes first.
/// `only` ("raw", "bridge") runs one side alone (for profilers).
enum class Side { raw, bridge };
std::vector<Side> schedule(std::size_t trial, const std::string& only) {
  if (only == "raw") return {Side::raw};
  if (only == "bridge") return {Side::bridge};
  if (trial % 2 == 0) return {Side::raw, Side::bridge};
  return {Side::bridge, Side::raw};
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
             std::uint64_t cells, std::size_t windows, std::size_t trials, std::uint16_t protocol, const std::string& only) {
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
      // zeros: every value must be finite (the bridge checks both ways); Init::none would send
      // whatever the pooled buffer held
      bridge.send(bridge.outbox(Outbox::Init::zero));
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
  // small-message round trips: the schedule of round_trip() below, then this process's CPU times
  Raw raw(false, raw_endpoint, rt_out_bytes);
  FluidPeer bridge({.endpoint = bridge_endpoint,
                    .code_name = "bench-fluid",
                    .schemes = {Scheme::parallel},
                    .version_max = protocol});
  bridge.connect({catalogue_fields({"gas_temperature"}), catalogue_reads({"heat_source"})}, cells_of(1));
  auto bridge_window = [&] {
    if (!bridge.next_window()) throw std::runtime_error("GOODBYE too early");
    Outbox gas = bridge.outbox(Outbox::Init::none);
    gas["gas_temperature"][0] = 300.0;  // a gas temperature (the bridge refuses what no gas can be)
    bridge.send(std::move(gas));
    (void)bridge.receive();
  };
  std::vector<double> cpu;  // per trial: raw, bridge (seconds of this process)
  for (std::size_t t = 0; t <= trials; ++t) {  // trial 0 warms up
    for (const Side side : schedule(t, only)) {
      const double c0 = process_cpu_s();
      for (std::size_t i = 0; i < windows; ++i) {
        if (side == Side::raw) {
          raw.receive();
          raw.send(rt_back_bytes);
        } else {
          bridge_window();
        }
      }
      if (t > 0) cpu.push_back(process_cpu_s() - c0);
    }
  }
  if (bridge.next_window()) throw std::runtime_error("expected GOODBYE");
  raw.send_copy(cpu.data(), cpu.size() * sizeof(double));
  return 0;
}

// ---- the controller process ----------------------------------------------------------------------

/// A fresh endpoint to bind (tcp: the OS picks the port; read it back after the bind).
std::string endpoint(const std::string& transport, const std::filesystem::path& dir, const std::string& name) {
  static int run = 0;
  return transport == "ipc" ? "ipc://" + (dir / (name + std::to_string(++run) + ".sock")).string() : "tcp://127.0.0.1:*";
}

void exchange(const std::string& transport, std::uint64_t cells, int trials, const std::filesystem::path& dir) {
  const std::size_t windows = std::max<std::size_t>(3, static_cast<std::size_t>(2e7 / static_cast<double>(cells)));
  Raw raw(true, endpoint(transport, dir, "raw"), chunk_bytes);  // binds; the peer connects below
  Controller bridge({.endpoint = endpoint(transport, dir, "bridge"), .code_name = "bench-controller"});
  const std::string raw_ep = raw.bound, bridge_ep = bridge.endpoint();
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
    bridge.send(bridge.outbox(Outbox::Init::zero));  // finite values, as the bridge checks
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

struct RoundTrip {
  std::size_t trials = 60, per_trial = 100;
  std::uint16_t protocol = protocol_version_max;  // the bridge's: the fluid offers up to this version
  std::string only;
};

void round_trip(const std::string& transport, const RoundTrip& rt, const std::filesystem::path& dir) {
  const std::string load_before = load_average();
  Raw raw(true, endpoint(transport, dir, "raw_rt"), rt_out_bytes);
  Controller bridge({.endpoint = endpoint(transport, dir, "bridge_rt"), .code_name = "bench-controller", .scheme = Scheme::parallel});
  const std::string raw_ep = raw.bound, bridge_ep = bridge.endpoint();
  std::vector<std::string> args{"kiln-bench-bridge", "--peer", "small", "--raw-endpoint", raw_ep, "--bridge-endpoint", bridge_ep,
                                "--cells", "1", "--windows", std::to_string(rt.per_trial), "--trials", std::to_string(rt.trials),
                                "--protocol", std::to_string(rt.protocol)};
  if (!rt.only.empty()) args.insert(args.end(), {"--only", rt.only});
  const pid_t pid = spawn(args);
  raw.wait_for_peer();
  bridge.accept({catalogue_fields({"heat_source"}), catalogue_reads({"gas_temperature"})});
  std::vector<double> wall[2], cpu[2], ratio;  // per trial; [Side]
  std::uint64_t k = 0;
  for (std::size_t t = 0; t <= rt.trials; ++t) {  // trial 0 warms up
    double trial_wall[2] = {0, 0};
    for (const Side side : schedule(t, rt.only)) {
      const double c0 = process_cpu_s();
      const auto t0 = Clock::now();
      for (std::size_t i = 0; i < rt.per_trial; ++i) {
        if (side == Side::raw) {
          raw.send(rt_out_bytes);
          raw.receive();
        } else {
          bridge.begin_window({k, static_cast<double>(k), 1.0, 0});
          ++k;
          bridge.send(bridge.outbox(Outbox::Init::zero));  // heat_source 0: finite, as the bridge checks
          (void)bridge.receive();
        }
      }
      const double w = std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(rt.per_trial);
      const double c = (process_cpu_s() - c0) / static_cast<double>(rt.per_trial);
      if (t == 0) continue;
      const auto i = static_cast<std::size_t>(side);
      wall[i].push_back(w);
      cpu[i].push_back(c);
      trial_wall[i] = w;
    }
    if (t > 0 && rt.only.empty()) ratio.push_back(trial_wall[1] / trial_wall[0]);
  }
  bridge.finish();
  const zmq::message_t report = raw.receive_message();  // the peer's CPU seconds per trial, in schedule order
  reap(pid);
  const auto* peer_cpu = static_cast<const double*>(report.data());
  const std::size_t sides = rt.only.empty() ? 2 : 1;
  if (report.size() == rt.trials * sides * sizeof(double)) {
    for (std::size_t t = 0; t < rt.trials; ++t) {
      const auto order = schedule(t + 1, rt.only);
      for (std::size_t j = 0; j < sides; ++j) {
        auto& v = cpu[static_cast<std::size_t>(order[j])];
        v[t] += peer_cpu[t * sides + j] / static_cast<double>(rt.per_trial);
      }
    }
  }
  auto us = [](double s) { return s * 1e6; };
  const std::string net = fmt::format("{} v{}", transport, rt.protocol);
  if (rt.only.empty()) {
    std::printf("| %-6s | %7.1f | %7.1f | %5.2f | %4.2f-%4.2f | %6.1f | %6.1f | %s -> %s |\n", net.c_str(), us(median(wall[0])),
                us(median(wall[1])), median(ratio), quantile(ratio, 0.25), quantile(ratio, 0.75), us(median(cpu[0])),
                us(median(cpu[1])), load_before.c_str(), load_average().c_str());
  } else {
    const auto i = static_cast<std::size_t>(rt.only == "raw" ? Side::raw : Side::bridge);
    std::printf("| %-6s | %s only: %7.1f us per round trip, CPU %6.1f us | %s -> %s |\n", net.c_str(), rt.only.c_str(),
                us(median(wall[i])), us(median(cpu[i])), load_before.c_str(), load_average().c_str());
  }
  std::fflush(stdout);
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
  RoundTrip rt;
  std::vector<std::uint16_t> protocols{protocol_version_max};
  int repeat = 1;
  app.add_flag("--round-trip-only", round_trip_only, "only the small-message round trip");
  app.add_option("--cells", cells, "cell counts (10 fields each way)");
  app.add_option("--transport", transports)->check(CLI::IsMember({"ipc", "tcp"}));
  app.add_option("--trials", trials, "field exchange: alternating raw/bridge trials; medians are shown");
  app.add_option("--rt-trials", rt.trials, "round trip: alternating raw/bridge trial pairs")->capture_default_str();
  app.add_option("--rt-per-trial", rt.per_trial, "round trip: round trips per trial")->capture_default_str();
  app.add_option("--protocol", protocols, "round trip: protocol versions the fluid offers at most (e.g. 1 2: both, in turn)")
      ->check(CLI::Range(protocol_version_min, protocol_version_max))
      ->capture_default_str();
  app.add_option("--repeat", repeat, "round trip: run the whole set this many times")->capture_default_str();
  app.add_option("--only", rt.only, "round trip: one side alone, for profilers")->check(CLI::IsMember({"raw", "bridge"}));
  app.add_option("--peer", peer)->group("");  // internal: the spawned peer process
  app.add_option("--raw-endpoint", raw_ep)->group("");
  app.add_option("--bridge-endpoint", bridge_ep)->group("");
  app.add_option("--windows", windows)->group("");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  try {
    if (!peer.empty())
      return run_peer(peer, raw_ep, bridge_ep, cells.front(), windows, static_cast<std::size_t>(trials),
                      protocols.front(), rt.only);
    const auto dir = std::filesystem::temp_directory_path() / ("kiln-bench-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    if (!round_trip_only) {
      std::printf("field exchange, serial window: WINDOW, 10 fields fluid -> controller, 10 fields back; %d trials, medians\n\n",
                  trials);
      std::printf("| net  |     cells | MB/dir   | raw ms/win | raw GB/s | bridge ms/win | GB/s | bridge/raw |\n");
      std::printf("|------|-----------|----------|------------|----------|---------------|------|------------|\n");
      for (const auto& t : transports)
        for (auto n : cells) exchange(t, n, trials, dir);
      std::printf("\n");
    }
    std::printf("small-message round trip: %zu trial pairs x %zu round trips, raw and bridge alternating (and who goes\n"
                "first); raw sends the bridge's bytes (%zu B out, %zu B back) as one zero-copy frame each way.\n"
                "ratio = median over the pairs of bridge/raw; CPU = both processes, all threads, per round trip\n\n",
                rt.trials, rt.per_trial, rt_out_bytes, rt_back_bytes);
    std::printf("| net    | raw us  | bridge us | ratio | ratio IQR | raw CPU us | bridge CPU us | load average before -> after |\n");
    std::printf("|--------|---------|-----------|-------|-----------|------------|---------------|------------------------------|\n");
    for (int r = 0; r < repeat; ++r)
      for (const auto& t : transports)
        for (const auto v : protocols) {
          rt.protocol = v;
          round_trip(t, rt, dir);
        }
    std::filesystem::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kiln-bench-bridge: %s\n", e.what());
    return 1;
  }
}
