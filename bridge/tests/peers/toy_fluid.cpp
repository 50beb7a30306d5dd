// toy_fluid: the fluid side of the toy exchange (peers/toy_exchange.hpp) with the C++ FluidPeer.
// Writes its final temperature field to --result (raw little-endian float64) and exits 0 when every
// received source matched the closed form; a BridgeError exits with its exit_status.
//
//   toy_fluid --endpoint ipc:///tmp/x/bridge.sock --result T.bin
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "kiln/bridge/fluid_peer.hpp"
#include "kiln/bridge/trace.hpp"
#include "peers/toy_exchange.hpp"

using namespace kiln::bridge;

int main(int argc, char** argv) {
  CLI::App app("fluid side of the kiln bridge toy exchange");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // later flags win
  FluidSettings s;
  s.code_name = "toy-fluid";
  std::string result, fault, curve_public, curve_secret;
  int fault_window = 2;
  app.add_option("--endpoint", s.endpoint)->required();
  app.add_option("--result", result);
  app.add_option("--connect-timeout", s.connect_timeout_s);
  app.add_option("--exit-grace", s.exit_grace_s);
  app.add_option("--progress-timeout", s.progress_timeout_s);
  app.add_option("--max-frame", s.max_frame_bytes);
  app.add_option("--trace", s.trace);
  s.trace_opener = kiln::bridge::hdf5_trace_opener();
  app.add_option("--endpoint-file", s.endpoint_file, "with a tcp port *: read the controller's endpoint here");
  app.add_option("--curve-server", s.curve_server_key);
  app.add_option("--curve-public", curve_public);
  app.add_option("--curve-secret", curve_secret);
  app.add_option("--fault", fault, "version | require-missing | abort | stall | wrong-result | nan")
      ->check(CLI::IsMember({"", "version", "require-missing", "abort", "stall", "wrong-result", "nan"}));
  app.add_option("--fault-window", fault_window);
  app.add_option("--version-max", s.version_max, "offer protocol versions up to this one");
  CLI11_PARSE(app, argc, argv);
  if (!curve_public.empty()) s.curve = CurveKeyPair{curve_public, curve_secret};
  if (fault == "version") s.version_min = 7, s.version_max = 9;

  try {
    FluidPeer bridge(s);
    FieldOffer offer = toy::fluid_offer();
    if (fault == "require-missing") offer.reads.push_back({catalogue_field("drag_coefficient"), Need::required});
    bridge.connect(offer, toy::block());
    const auto hook = [&](std::int64_t k) {
      if (k != fault_window) return;
      if (fault == "abort") {
        bridge.abort("toy fluid: the gas solver diverged (on purpose)");
        std::exit(3);
      }
      // The solver stops calling the bridge; its I/O thread keeps STATUS going.
      if (fault == "stall") std::this_thread::sleep_for(std::chrono::hours(1));
    };
    const auto tamper = [&](std::int64_t k, std::span<double> u) {
      if (fault == "wrong-result" && k == fault_window) u[7] += 0.25;
      if (fault == "nan" && k == fault_window) u[3 * 7] = std::numeric_limits<double>::quiet_NaN();
    };
    std::vector<double> T;
    const std::string mismatch = toy::run_fluid(bridge, T, hook, tamper);
    if (!mismatch.empty()) {
      std::fprintf(stderr, "toy fluid: %s\n", mismatch.c_str());
      return 1;
    }
    if (!result.empty())
      std::ofstream(result, std::ios::binary).write(reinterpret_cast<const char*>(T.data()),
                                                    static_cast<std::streamsize>(T.size() * sizeof(double)));
    std::printf("toy fluid: finished, all sources exact\n");
    return 0;
  } catch (const BridgeError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return e.exit_status();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}
