#pragma once
// Where the test peers are (compile definitions from bridge/tests/tests.cmake).
#include <string>

namespace kiln::bridge::testing {

inline std::string toy_fluid_exe() { return KILN_BRIDGE_TOY_FLUID; }
inline std::string toy_fluid_c_exe() { return KILN_BRIDGE_TOY_FLUID_C; }
inline std::string toy_controller_exe() { return KILN_BRIDGE_TOY_CONTROLLER; }
inline std::string replay_exe() { return KILN_BRIDGE_REPLAY; }
inline std::string python() { return "/usr/bin/python3"; }
inline std::string bridge_source() { return KILN_BRIDGE_SOURCE_DIR; }
inline std::string python_toy_fluid() { return bridge_source() + "/tests/peers/toy_fluid.py"; }
inline std::string fault_peer() { return bridge_source() + "/tests/faults/fault_peer.py"; }
/// Environment for Python peers: the kiln_bridge package on the path.
inline std::string python_path() { return "PYTHONPATH=" + bridge_source() + "/python"; }

}  // namespace kiln::bridge::testing
