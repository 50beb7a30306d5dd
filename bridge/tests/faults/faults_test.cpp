// Scripted faults (issue 4): every one must end with a clear message naming the peer and the cause
// and a non-zero exit (64 + error code) within 10 s, with no hang and no core dump. The side under
// test runs as a real process (toy_controller, toy_fluid, toy_fluid.py); the misbehaving side is
// faults/fault_peer.py, a toy peer with --fault, or a signal.
#include <gtest/gtest.h>

#include <signal.h>

#include <thread>

#include "kiln/bridge/error.hpp"
#include "kiln/bridge/settings.hpp"
#include "kiln/testing/expect_exit.hpp"
#include "support/paths.hpp"
#include "kiln/testing/process.hpp"

namespace kiln::bridge {
namespace {

using kiln::testing::Child;
using kiln::testing::TempDir;
using namespace std::chrono_literals;

// Short timeouts so that every fault resolves in a few seconds.
const std::vector<std::string> quick{"--heartbeat", "0.2", "--peer-timeout", "2", "--stall-timeout", "3",
                                     "--connect-timeout", "4", "--exit-grace", "2"};

Child controller(const TempDir& dir, std::vector<std::string> extra = {}, const std::string& name = "controller") {
  std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", dir.ipc(), "--max-frame", "65536"};
  argv.insert(argv.end(), quick.begin(), quick.end());
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, dir.path() / (name + ".log"));
}

Child cpp_fluid(const TempDir& dir, std::vector<std::string> extra = {}, const std::string& name = "fluid") {
  std::vector<std::string> argv{testing::toy_fluid_exe(), "--endpoint", dir.ipc(), "--connect-timeout", "4",
                                "--exit-grace", "2"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, dir.path() / (name + ".log"));
}

Child python_fluid(const TempDir& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{testing::python(), testing::python_toy_fluid(), "--endpoint", dir.ipc(),
                                "--connect-timeout", "4", "--exit-grace", "2"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, dir.path() / "python_fluid.log", {testing::python_path()});
}

Child fault_peer(const TempDir& dir, const std::string& role, const std::string& mode, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{testing::python(), testing::fault_peer(), role, dir.ipc(), mode};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, dir.path() / "fault_peer.log");
}

/// The C++ (FluidPeer) or the Python (kiln_bridge) toy fluid.
Child toy_fluid(const TempDir& dir, bool python, std::vector<std::string> extra = {}) {
  return python ? python_fluid(dir, std::move(extra)) : cpp_fluid(dir, std::move(extra));
}

class EachFluidClient : public ::testing::TestWithParam<bool> {};  // true: the Python client

/// The process ends within 10 s, by exit (no signal, no core), with exit_status(code) and a message
/// that contains every word.
void expect_clean_failure(Child& c, ErrorCode code, const std::vector<std::string>& words) {
  kiln::testing::expect_exit(c, exit_status(code), words);
}

/// A fault peer that saw the expected REJECT or ABORT exits 0.
void expect_answered(Child& peer) { kiln::testing::expect_exit(peer, 0); }
void expect_success(Child& c) { kiln::testing::expect_exit(c, 0); }

// ---- handshake faults --------------------------------------------------------------------------

// ---- two real peers: each refuses or stops the other with the code and words of its row ----------

struct PeerFault {
  std::string name;
  std::vector<std::string> controller_args;
  bool python_fluid;
  std::vector<std::string> fluid_args;
  ErrorCode controller_code;
  std::vector<std::string> controller_words;
  ErrorCode fluid_code;
  std::vector<std::string> fluid_words;
};

void PrintTo(const PeerFault& row, std::ostream* os) { *os << row.name; }  // the ctest name shows it

class BothPeersExit : public ::testing::TestWithParam<PeerFault> {};

TEST_P(BothPeersExit, EachNamingTheOther) {
  const auto& row = GetParam();
  TempDir dir;
  auto c = controller(dir, row.controller_args);
  auto f = toy_fluid(dir, row.python_fluid, row.fluid_args);
  expect_clean_failure(c, row.controller_code, row.controller_words);
  expect_clean_failure(f, row.fluid_code, row.fluid_words);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, BothPeersExit,
    ::testing::Values(
        PeerFault{"WrongProtocolVersionIsRejectedOnBothSides", {}, false, {"--fault", "version"},
                  ErrorCode::version_mismatch, {"toy-fluid", "speaks 7..9", "1.." + std::to_string(protocol_version_max)},
                  ErrorCode::version_mismatch, {"controller", "rejected this fluid", "7..9"}},
        PeerFault{"WrongVersionPythonClientIsRejected", {}, true, {"--version", "7", "9"}, ErrorCode::version_mismatch,
                  {"toy-fluid-py"}, ErrorCode::version_mismatch, {"rejected this fluid"}},
        PeerFault{"MissingRequiredFieldOfTheFluid", {}, false, {"--fault", "require-missing"}, ErrorCode::missing_field,
                  {"toy-fluid", "drag_coefficient", "does not write"}, ErrorCode::missing_field,
                  {"rejected this fluid", "drag_coefficient"}},
        PeerFault{"MissingRequiredFieldOfTheController", {"--fault", "require-missing"}, true, {}, ErrorCode::missing_field,
                  {"gas_viscosity", "the fluid 'toy-fluid-py' does not write"}, ErrorCode::missing_field, {"gas_viscosity"}},
        // The controller gives up after stall_timeout_s and ABORTs; the stalled fluid's I/O thread gets
        // the ABORT and, as its solver never calls in, ends the process after exit_grace_s.
        PeerFault{"StalledFluidTimesOutAndBothExit", {}, false, {"--fault", "stall", "--fault-window", "1"},
                  ErrorCode::stall_timeout, {"fluid 'toy-fluid'", "no fields for window 2", "computing window 1"},
                  ErrorCode::peer_aborted, {"controller 'toy-controller'", "aborted the run", "exiting"}},
        PeerFault{"StalledControllerTimesOutAndBothExit", {"--fault", "stall", "--fault-window", "1"}, true, {},
                  ErrorCode::peer_aborted, {"fluid 'toy-fluid-py'", "aborted the run"}, ErrorCode::stall_timeout,
                  {"controller 'toy-controller'", "no fields for window 1"}}),
    [](const auto& param_info) { return param_info.param.name; });

TEST(Faults, WrongProtocolVersionFromARawPeer) {
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", "wrong-version");
  expect_clean_failure(c, ErrorCode::version_mismatch, {"version mismatch"});
  expect_answered(p);
}

TEST(Faults, MissingRequiredFieldFromARawPeer) {
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", "missing-field");
  expect_clean_failure(c, ErrorCode::missing_field, {"drag_coefficient"});
  expect_answered(p);
}

// ---- what the spec says of a HELLO, and of a session's versions and unused header fields (item 12) --

struct HandshakeRule {
  std::string mode;
  ErrorCode code;
  std::string words;
};

void PrintTo(const HandshakeRule& r, std::ostream* os) { *os << r.mode; }  // ctest names, not bytes
class SpecRule : public ::testing::TestWithParam<HandshakeRule> {};

TEST_P(SpecRule, ControllerRefusesWhatTheSpecRefuses) {
  // The fault peer also checks that a REJECT carries the controller's highest version (not 1).
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", GetParam().mode);
  expect_clean_failure(c, GetParam().code, {GetParam().words});
  expect_answered(p);
}

INSTANTIATE_TEST_SUITE_P(
    Bridge, SpecRule,
    ::testing::Values(
        HandshakeRule{"hello-version-77", ErrorCode::malformed_message, "HELLO with header version 77 but versions 1..1"},
        HandshakeRule{"hello-iteration-3", ErrorCode::malformed_message, "HELLO with iteration 3"},
        HandshakeRule{"field-version-2", ErrorCode::version_mismatch, "message in protocol version 2, this side speaks 1..1"},
        HandshakeRule{"cells-with-window", ErrorCode::malformed_message, "CELLS with non-zero header fields it does not use (window)"},
        HandshakeRule{"missing-field", ErrorCode::missing_field, "drag_coefficient"}),
    [](const auto& param_info) {
      std::string n = param_info.param.mode;
      std::erase(n, '-');
      return n;
    });

TEST_P(EachFluidClient, AControllerOnATcpPortTheOsPickedIsFoundThroughItsEndpointFile) {
  // tcp://127.0.0.1:* : the controller writes the endpoint it bound, the fluid reads the port there.
  TempDir dir;
  const std::string file = (dir.path() / "kiln-bridge.endpoint").string();
  std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", "tcp://127.0.0.1:*", "--publish-endpoint", file};
  argv.insert(argv.end(), quick.begin(), quick.end());
  Child c(argv, dir.path() / "controller.log");
  std::vector<std::string> fluid{"--endpoint", "tcp://127.0.0.1:*", "--endpoint-file", file};
  Child f = GetParam() ? Child({testing::python(), testing::python_toy_fluid(), fluid[0], fluid[1], fluid[2], fluid[3],
                                "--connect-timeout", "4"},
                               dir.path() / "fluid.log", {testing::python_path()})
                       : Child({testing::toy_fluid_exe(), fluid[0], fluid[1], fluid[2], fluid[3], "--connect-timeout", "4"},
                               dir.path() / "fluid.log");
  expect_success(f);
  expect_success(c);
  EXPECT_NE(c.log().find("listening on tcp://127.0.0.1:"), std::string::npos) << c.log();
  EXPECT_FALSE(std::filesystem::exists(file)) << "the controller removes its endpoint file when it closes";
}

TEST(Faults, DuplicateRoleIsRejectedAndTheRunGoesOn) {
  TempDir dir;
  auto c = controller(dir, {"--fault", "stall", "--fault-window", "0", "--stall-timeout", "8"});
  auto f = cpp_fluid(dir);
  std::this_thread::sleep_for(500ms);  // the first fluid attaches; the controller then waits in window 0
  auto p = fault_peer(dir, "fluid", "duplicate");
  expect_answered(p);
  const std::string log = p.log();
  EXPECT_NE(log.find("toy-fluid"), std::string::npos) << "the REJECT should name the attached fluid:\n" << log;
}

TEST(Faults, DuplicateRoleDoesNotDisturbACompleteRun) {
  TempDir dir;
  auto c = controller(dir, {"--windows", "20", "--window-delay-ms", "50"});
  auto f = cpp_fluid(dir);
  for (int i = 0; i < 500 && c.log().find("attached") == std::string::npos; ++i) std::this_thread::sleep_for(10ms);
  auto second = cpp_fluid(dir, {}, "second_fluid");  // arrives while the run goes on (20 x 50 ms)
  expect_clean_failure(second, ErrorCode::duplicate_role, {"rejected this fluid", "the fluid role is taken by fluid 'toy-fluid'"});
  expect_success(f);  // the first fluid finished with exact values
  expect_success(c);
}

TEST(Faults, GarbageInsteadOfHello) {
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", "garbage-hello");
  expect_clean_failure(c, ErrorCode::malformed_message, {"bad magic"});
  expect_answered(p);
}

TEST(Faults, JunkOnTheTcpPortIsIgnored) {
  // Bytes that are not ZMTP (a port scanner, a browser) end in libzmq's handshake; the run goes on.
  TempDir dir;
  const int port = kiln::testing::free_tcp_port();
  const std::string ep = "tcp://127.0.0.1:" + std::to_string(port);
  std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", ep};
  argv.insert(argv.end(), quick.begin(), quick.end());
  Child c(argv, dir.path() / "controller.log");
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(kiln::testing::send_tcp_junk(port, "GET / HTTP/1.0\r\n\r\n\x00\xff garbage"));
  Child f({testing::toy_fluid_exe(), "--endpoint", ep, "--connect-timeout", "4"}, dir.path() / "fluid.log");
  expect_success(f);
  expect_success(c);
}

// ---- faults in the middle of a window ----------------------------------------------------------

struct MidWindow {
  std::string mode;
  ErrorCode code;
  std::string words;
};

void PrintTo(const MidWindow& m, std::ostream* os) { *os << m.mode; }
class MalformedMidWindow : public ::testing::TestWithParam<MidWindow> {};

TEST_P(MalformedMidWindow, ControllerAbortsAndExits) {
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", GetParam().mode);
  expect_clean_failure(c, GetParam().code, {"fluid 'fault-peer'", GetParam().words});
  expect_answered(p);
}

INSTANTIATE_TEST_SUITE_P(
    Bridge, MalformedMidWindow,
    ::testing::Values(MidWindow{"wrong-length", ErrorCode::bad_array, "wrong array length"},
                      MidWindow{"truncated-header", ErrorCode::malformed_message, "truncated header"},
                      MidWindow{"truncated-payload", ErrorCode::malformed_message, "truncated frame"},
                      MidWindow{"oversized-frame", ErrorCode::frame_too_large, "above the limit"},
                      MidWindow{"garbage", ErrorCode::malformed_message, "bad magic"},
                      MidWindow{"sequence-gap", ErrorCode::malformed_message, "sequence number"},
                      MidWindow{"silent", ErrorCode::peer_lost, "nothing heard"},
                      MidWindow{"status-only", ErrorCode::stall_timeout, "no fields for window 0"}),
    [](const auto& param_info) {
      std::string n = param_info.param.mode;
      std::erase(n, '-');
      return n;
    });

// ---- values that no gas (or source) can have, and peers that stop making progress (issue 13) -----

struct BadValue {
  std::string bad;    // FIELD=VALUE, sent in cell 4 (i = 4, j = 0, k = 0 of the toy block)
  std::string shown;  // how the message shows field and value
};

void PrintTo(const BadValue& b, std::ostream* os) { *os << b.bad; }
class BadGasValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(BadGasValue, ControllerAbortsNamingFieldCellAndValue) {
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", "bad-value", {"--bad", GetParam().bad, "--bad-window", "0"});
  expect_clean_failure(c, ErrorCode::bad_value,
                       {"fluid 'fault-peer'", GetParam().shown + " at cell 4 (i = 4, j = 0, k = 0) in window 0", "must be finite"});
  expect_answered(p);  // it got ABORT(bad_value)
}

INSTANTIATE_TEST_SUITE_P(Bridge, BadGasValue,
                         ::testing::Values(BadValue{"gas_temperature=nan", "gas_temperature = nan"},
                                           BadValue{"gas_velocity=inf", "gas_velocity[x] = inf"},
                                           BadValue{"gas_temperature=1e5", "gas_temperature = 100000"},
                                           BadValue{"gas_velocity=1e200", "gas_velocity[x] = 1e+200"},
                                           BadValue{"gas_temperature=-50", "gas_temperature = -50"}),
                         [](const auto& param_info) {
                           std::string n = param_info.param.bad;
                           std::erase_if(n, [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); });
                           return n;
                         });

INSTANTIATE_TEST_SUITE_P(Bridge, EachFluidClient, ::testing::Values(false, true),
                         [](const auto& param_info) { return std::string(param_info.param ? "Python" : "Cpp"); });

TEST(Faults, AFluidThatComputesNaNStopsItselfAndSendsNothing) {
  TempDir dir;
  auto c = controller(dir);
  auto f = cpp_fluid(dir, {"--fault", "nan", "--fault-window", "1"});
  expect_clean_failure(f, ErrorCode::bad_value, {"toy-fluid computed gas_velocity[x] = nan at cell 7 (i = 7, j = 0, k = 0) in window 1"});
  expect_clean_failure(c, ErrorCode::peer_aborted, {"fluid 'toy-fluid'", "toy-fluid computed gas_velocity[x] = nan"});
}

TEST(Faults, APythonFluidThatComputesNaNStopsItself) {
  TempDir dir;
  auto c = controller(dir);
  auto f = python_fluid(dir, {"--nan-in-window", "1"});
  expect_clean_failure(f, ErrorCode::bad_value, {"toy-fluid-py computed gas_temperature = nan at cell 7"});
  expect_clean_failure(c, ErrorCode::peer_aborted, {"fluid 'toy-fluid-py'", "computed gas_temperature = nan"});
}

TEST(Faults, RunawayFluidWhoseStatusShowsNoProgressIsStopped) {
  // STATUS keeps it alive (no peer_lost) but its progress does not move: stall after progress_timeout_s,
  // long before stall_timeout_s.
  TempDir dir;
  auto c = controller(dir, {"--progress-timeout", "1.5", "--stall-timeout", "60"});
  auto p = fault_peer(dir, "fluid", "runaway");
  expect_clean_failure(c, ErrorCode::stall_timeout,
                       {"fluid 'fault-peer'", "no progress for", "progress_timeout_s = 1.5 s", "computing window 0, 25 % done"});
  expect_answered(p);
}

// ---- what really happened, not a guess (issue 13 item 9) ------------------------------------------

TEST(Faults, AFrameAboveTheReceiversLimitIsNamedAsSuch) {
  // An 8 MiB FIELD in one frame: libzmq drops the connection (ZMQ_MAXMSGSIZE). On main: "the process
  // exited or was killed", although the sender still ran.
  TempDir dir;
  auto c = controller(dir);
  auto p = fault_peer(dir, "fluid", "huge-frame");
  expect_clean_failure(c, ErrorCode::frame_too_large,
                       {"fluid 'fault-peer'", "still running", "ZMQ_MAXMSGSIZE", "accepts frames up to 131072 bytes"});
  expect_answered(p);
}

// ---- a fault peer playing the controller: the fluid stops with the code and words of its row ------

struct ControllerFault {
  std::string name;
  std::string mode;
  std::vector<std::string> peer_args;
  bool python_fluid;
  std::vector<std::string> fluid_args;
  ErrorCode code;
  std::vector<std::string> words;
  bool answered = true;  // the fault peer saw the ABORT it expects and exits 0
};

void PrintTo(const ControllerFault& row, std::ostream* os) { *os << row.name; }

class FaultyController : public ::testing::TestWithParam<ControllerFault> {};

TEST_P(FaultyController, StopsTheFluidNamingTheFault) {
  const auto& row = GetParam();
  TempDir dir;
  auto p = fault_peer(dir, "controller", row.mode, row.peer_args);
  std::this_thread::sleep_for(200ms);
  auto f = toy_fluid(dir, row.python_fluid, row.fluid_args);
  expect_clean_failure(f, row.code, row.words);
  if (row.answered) expect_answered(p);
}

/// The row for each fluid client (C++ and Python), named NAME_Cpp and NAME_Python.
std::vector<ControllerFault> for_each_client(ControllerFault row) {
  auto python = row;
  row.name += "_Cpp";
  python.name += "_Python";
  python.python_fluid = true;
  return {row, python};
}

std::vector<ControllerFault> controller_faults() {
  std::vector<ControllerFault> rows{
      {"GarbageInsteadOfWelcome", "garbage-welcome", {}, false, {}, ErrorCode::malformed_message,
       {"answered HELLO with a bad message", "bad magic"}},
      {"WrongArrayLengthFromTheController", "wrong-length", {}, false, {}, ErrorCode::bad_array,
       {"controller 'fault-controller'", "wrong array length"}},
      {"SilentControllerIsLost", "silent", {}, true, {}, ErrorCode::peer_lost, {"controller 'fault-controller'", "nothing heard"}},
  };
  for (auto each : {
           ControllerFault{"BadSourceValueStopsTheFluidNamingFieldCellAndValue", "bad-value",
                           {"--bad", "heat_source=nan", "--bad-window", "0"}, false, {}, ErrorCode::bad_value,
                           {"controller 'fault-controller'", "heat_source = nan at cell 4 (i = 4, j = 0, k = 0) in window 0",
                            "which must be finite"}},
           ControllerFault{"StuckControllerWhoseStatusShowsNoProgressIsStopped", "stuck", {}, false,
                           {"--progress-timeout", "1.5"}, ErrorCode::stall_timeout,
                           {"controller 'fault-controller'", "no progress for", "50 % done"}},
           // the other end: a controller that announces 4 MiB but drops anything above 1000 bytes
           ControllerFault{"ASenderWhoseFramesThePeerDropsIsToldSo", "small-maxmsgsize", {}, false, {},
                           ErrorCode::frame_too_large,
                           {"controller 'fault-controller'", "still running", "sent frames of up to", "max_frame_bytes = 4194304"},
                           false},
           // on main: "no answer to HELLO within 20 s (nothing listens at ...)" although HELLO was delivered
           ControllerFault{"AControllerThatTookTheHelloAndLeftIsNamedAtOnce", "exit-after-hello", {}, false,
                           {"--connect-timeout", "20"}, ErrorCode::peer_lost,
                           {"took the connection and this fluid's HELLO", "without an answer"}},
       })
    for (auto& row : for_each_client(each)) rows.push_back(row);
  return rows;
}

INSTANTIATE_TEST_SUITE_P(Faults, FaultyController, ::testing::ValuesIn(controller_faults()),
                         [](const auto& param_info) { return param_info.param.name; });

// ---- processes that die, stall or never come ---------------------------------------------------

/// Waits until the log of `c` says the session is attached (so a kill lands mid-run).
void wait_attached(Child& c) {
  for (int i = 0; i < 500 && c.log().find("attached") == std::string::npos; ++i) std::this_thread::sleep_for(10ms);
}

struct Kill {
  bool kill_controller;  // else the fluid is killed
  bool python_fluid;
};

void PrintTo(const Kill& k, std::ostream* os) {
  *os << (k.kill_controller ? "controller killed" : "fluid killed") << (k.python_fluid ? ", Python fluid" : "");
}
class KilledMidWindow : public ::testing::TestWithParam<Kill> {};

TEST_P(KilledMidWindow, SurvivorNamesThePeerAndExits) {
  TempDir dir;
  const Kill k = GetParam();
  // The victim stops calling the bridge in window 1, so the kill lands while the survivor waits.
  auto c = k.kill_controller ? controller(dir, {"--fault", "stall", "--fault-window", "1", "--stall-timeout", "30"})
                             : controller(dir, {"--stall-timeout", "30"});
  std::vector<std::string> stall{"--fault", "stall", "--fault-window", "1"};
  if (k.python_fluid) stall = {"--stall-in-window", "1"};
  auto f = k.python_fluid ? python_fluid(dir, k.kill_controller ? std::vector<std::string>{} : stall)
                          : cpp_fluid(dir, k.kill_controller ? std::vector<std::string>{} : stall);
  wait_attached(c);
  std::this_thread::sleep_for(k.python_fluid ? 500ms : 300ms);
  (k.kill_controller ? c : f).signal(SIGKILL);
  if (k.kill_controller)
    expect_clean_failure(f, ErrorCode::peer_lost, {"controller 'toy-controller'", "connection closed"});
  else
    expect_clean_failure(c, ErrorCode::peer_lost, {k.python_fluid ? "fluid 'toy-fluid-py'" : "fluid 'toy-fluid'", "connection closed"});
}

INSTANTIATE_TEST_SUITE_P(Bridge, KilledMidWindow,
                         ::testing::Values(Kill{false, false}, Kill{true, false}, Kill{false, true}, Kill{true, true}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.kill_controller ? "Controller" : "Fluid") +
                                  (param_info.param.python_fluid ? "_PythonFluid" : "_CppFluid");
                         });

TEST(Faults, FrozenFluidIsLost) {
  TempDir dir;
  auto c = controller(dir, {"--stall-timeout", "30"});
  auto f = cpp_fluid(dir, {"--fault", "stall", "--fault-window", "1"});
  wait_attached(c);
  std::this_thread::sleep_for(300ms);
  f.signal(SIGSTOP);  // the whole process, I/O thread and libzmq included, stops answering
  expect_clean_failure(c, ErrorCode::peer_lost, {"fluid 'toy-fluid'"});
  f.signal(SIGKILL);
}

TEST(Faults, FluidAbortReachesTheController) {
  TempDir dir;
  auto c = controller(dir);
  auto f = cpp_fluid(dir, {"--fault", "abort", "--fault-window", "2"});
  expect_clean_failure(c, ErrorCode::peer_aborted, {"fluid 'toy-fluid'", "the gas solver diverged"});
}

TEST(Faults, ControllerAbortReachesTheFluid) {
  TempDir dir;
  auto c = controller(dir, {"--fault", "abort", "--fault-window", "2"});
  auto f = python_fluid(dir);
  expect_clean_failure(f, ErrorCode::peer_aborted, {"controller 'toy-controller'", "the particle solver diverged"});
}

TEST(Faults, FluidThatNeverConnects) {
  TempDir dir;
  auto c = controller(dir, {"--connect-timeout", "2"});
  expect_clean_failure(c, ErrorCode::connect_timeout, {"no fluid connected to ipc://", "within 2 s"});
}

TEST(Faults, ControllerThatNeverBinds) {
  TempDir dir;
  auto f = cpp_fluid(dir, {"--connect-timeout", "2"});
  expect_clean_failure(f, ErrorCode::connect_timeout, {"no answer to HELLO within 2 s"});
}

TEST(Faults, PythonFluidWithoutController) {
  TempDir dir;
  auto f = python_fluid(dir, {"--connect-timeout", "2"});
  expect_clean_failure(f, ErrorCode::connect_timeout, {"no answer to HELLO within 2"});
}

}  // namespace
}  // namespace kiln::bridge
