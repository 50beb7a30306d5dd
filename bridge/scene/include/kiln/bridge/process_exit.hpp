#pragma once
// How a kiln solver process (kiln-particles, kiln-fluid, or a fluid code built on the bridge) turns
// what its run throws into one error line and its exit status (README.md, "Exit statuses"):
// bridge errors 64 + code (PROTOCOL.md section 8), scene errors 2, run-folder or write errors 4,
// the solver's own error type `SolverError` (if given) `solver_error_status`, anything else 1.
#include <exception>
#include <spdlog/spdlog.h>
#include <type_traits>

#include "kiln/bridge/error.hpp"
#include "kiln/io/output_error.hpp"
#include "kiln/scene/scene_error.hpp"

namespace kiln::bridge {

template <class SolverError = void, class Run>
int run_with_exit_status(Run&& run, int solver_error_status = 1) {
  try {
    return run();
  } catch (const BridgeError& e) {
    spdlog::error("{}", e.what());  // "bridge: <peer>: <cause> [code]", one line
    return e.exit_status();
  } catch (const SceneError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const OutputError& e) {
    spdlog::error("{}", e.what());  // "disk full at DIR/fields.h5", "DIR is in use by another run: ..."
    return output_error_exit_status;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    if constexpr (!std::is_void_v<SolverError>)
      if (dynamic_cast<const SolverError*>(&e) != nullptr) return solver_error_status;
    return 1;
  }
}

}  // namespace kiln::bridge
