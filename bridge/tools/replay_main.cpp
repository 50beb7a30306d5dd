// kiln-bridge-replay: plays one role of a recorded bridge trace against a live program.
//
//   kiln-bridge-replay --trace run.h5 --play controller --endpoint ipc:///tmp/run/kiln-bridge.sock
//       then start the fluid (same endpoint): it gets the recorded controller's messages, and every
//       message it sends is compared bit for bit with the recording.
//   kiln-bridge-replay --trace run.h5 --play fluid --endpoint ipc:///tmp/run/kiln-bridge.sock
//       tests a controller against the recorded fluid.
// Exit 0 when the live side reproduced the recording exactly; 64 + code otherwise (81: mismatch).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "kiln/bridge/trace.hpp"
#include "kiln/log/logging.hpp"

int main(int argc, char** argv) {
  using namespace kiln::bridge;
  CLI::App app("kiln-bridge-replay: play one side of a recorded bridge trace against a live program");
  ReplaySettings s;
  std::string play = "controller";
  app.add_option("--trace", s.trace, "HDF5 trace recorded with ControllerSettings::trace or FluidSettings::trace")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--play", play, "the recorded role to play")->check(CLI::IsMember({"controller", "fluid"}));
  app.add_option("--endpoint", s.endpoint, "bind (playing the controller) or connect (playing the fluid)")->required();
  app.add_option("--timeout", s.timeout_s, "seconds to wait for each live message");
  CLI11_PARSE(app, argc, argv);
  s.play = play == "fluid" ? Role::fluid : Role::controller;
  kiln::log::setup("replay");
  try {
    const auto info = read_trace_info(s.trace);
    std::printf("replay: %s recorded by the %s '%s', %zu messages; playing the %s\n", s.trace.c_str(),
                info.recorded_by == Role::controller ? "controller" : "fluid", info.code_name.c_str(), info.messages,
                play.c_str());
    std::fflush(stdout);
    const auto r = replay(s);
    std::printf("replay: the live side reproduced the recording exactly: %zu messages compared, %zu played, %zu windows\n",
                r.compared, r.sent, r.windows);
    return 0;
  } catch (const BridgeError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return e.exit_status();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kiln-bridge-replay: %s\n", e.what());
    return 1;
  }
}
