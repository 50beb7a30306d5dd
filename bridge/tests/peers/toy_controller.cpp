// toy_controller: the controller side of the toy exchange (peers/toy_exchange.hpp) as a process,
// for the conformance suite and the fault scripts. Exit 0 when every received field matched the
// closed form; a BridgeError exits with its exit_status; a wrong value exits 1.
//
//   toy_controller --endpoint ipc:///tmp/x/bridge.sock --scheme parallel --windows 6
//   toy_controller --endpoint tcp://127.0.0.1:* --endpoint-file ep.txt   (prints the port it got)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "kiln/bridge/controller.hpp"
#include "kiln/bridge/trace.hpp"
#include "peers/toy_exchange.hpp"

using namespace kiln::bridge;

int main(int argc, char** argv) {
  CLI::App app("controller side of the kiln bridge toy exchange");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // later flags win
  ControllerSettings s;
  s.code_name = "toy-controller";
  std::string scheme = "serial", endpoint_file, fault;
  int windows = 6, fault_window = 2, window_delay_ms = 0;
  app.add_option("--endpoint", s.endpoint)->required();
  app.add_option("--endpoint-file", endpoint_file, "write the bound endpoint here (the test's own copy)");
  app.add_option("--publish-endpoint", s.endpoint_file, "ControllerSettings::endpoint_file (with a tcp port *)");
  app.add_option("--scheme", scheme)->check(CLI::IsMember({"serial", "parallel"}));
  app.add_option("--windows", windows);
  app.add_option("--connect-timeout", s.connect_timeout_s);
  app.add_option("--stall-timeout", s.liveness.stall_timeout_s);
  app.add_option("--heartbeat", s.liveness.heartbeat_s);
  app.add_option("--peer-timeout", s.liveness.peer_timeout_s);
  app.add_option("--progress-timeout", s.progress_timeout_s);
  app.add_option("--exit-grace", s.exit_grace_s);
  app.add_option("--max-frame", s.max_frame_bytes);
  app.add_option("--trace", s.trace);
  s.trace_opener = kiln::bridge::hdf5_trace_opener();
  app.add_option("--fault", fault, "abort | stall | require-missing")
      ->check(CLI::IsMember({"", "abort", "stall", "require-missing"}));
  app.add_option("--fault-window", fault_window);
  app.add_option("--window-delay-ms", window_delay_ms, "sleep this long in every window (a slow particle solver)");
  std::string curve_public, curve_secret;
  app.add_option("--curve-public", curve_public);
  app.add_option("--curve-secret", curve_secret);
  app.add_option("--allow-client", s.curve_allowed_clients);
  app.add_flag("--allow-remote", s.allow_remote, "bind beyond loopback");
  app.add_flag("--insecure", s.insecure, "beyond loopback without CURVE keys");
  CLI11_PARSE(app, argc, argv);
  s.scheme = scheme == "parallel" ? Scheme::parallel : Scheme::serial;
  if (!curve_public.empty()) s.curve = CurveKeyPair{curve_public, curve_secret};

  try {
    Controller bridge(s);
    if (!endpoint_file.empty()) {
      std::ofstream(endpoint_file + ".tmp") << bridge.endpoint() << "\n";
      std::rename((endpoint_file + ".tmp").c_str(), endpoint_file.c_str());
    }
    FieldOffer offer = toy::controller_offer();
    if (fault == "require-missing") offer.reads.push_back({catalogue_field("gas_viscosity"), Need::required});
    bridge.accept(offer);
    const auto hook = [&](std::int64_t k) {
      if (window_delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(window_delay_ms));
      if (k != fault_window) return;
      if (fault == "abort") {
        bridge.abort("toy controller: the particle solver diverged (on purpose)");
        std::exit(3);
      }
      // The solver stops calling the bridge; its I/O thread keeps STATUS going.
      if (fault == "stall") std::this_thread::sleep_for(std::chrono::hours(1));
    };
    const std::string mismatch = toy::run_controller(bridge, windows, hook);
    if (!mismatch.empty()) {
      std::fprintf(stderr, "toy controller: %s\n", mismatch.c_str());
      return 1;
    }
    std::printf("toy controller: %d windows, all values exact\n", windows);
    return 0;
  } catch (const BridgeError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return e.exit_status();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
}
