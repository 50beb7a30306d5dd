// Record and replay: a run recorded on either side drives each side alone, and the replayed side
// reproduces the recorded run bit for bit (its messages and its final temperature field).
#include <gtest/gtest.h>

#include <ostream>
#include <thread>

#include "kiln/bridge/error.hpp"
#include "kiln/bridge/trace.hpp"
#include "kiln/testing/expect_exit.hpp"
#include "support/paths.hpp"
#include "kiln/testing/process.hpp"

namespace kiln::bridge {
namespace {

using kiln::testing::Child;
using kiln::testing::expect_exit;
using kiln::testing::TempDir;
using namespace std::chrono_literals;

std::string bytes_of(const std::filesystem::path& f) { return kiln::testing::read_file(f); }

Child toy_controller(const TempDir& d, const std::string& scheme, std::vector<std::string> extra, const std::string& log) {
  std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", d.ipc(), "--scheme", scheme,
                                "--max-frame", "4096", "--connect-timeout", "8"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, d.path() / log);
}

Child toy_fluid(const TempDir& d, std::vector<std::string> extra, const std::string& log) {
  std::vector<std::string> argv{testing::toy_fluid_exe(), "--endpoint", d.ipc(), "--max-frame", "4096",
                                "--connect-timeout", "8"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, d.path() / log);
}

Child replay_peer(const TempDir& d, const std::filesystem::path& trace, const std::string& play) {
  return Child({testing::replay_exe(), "--trace", trace.string(), "--play", play, "--endpoint", d.ipc(), "--timeout", "8"},
               d.path() / ("replay_" + play + ".log"));
}

struct Recording {
  Role recorded_by;
  std::string scheme;
};
// ctest shows the case by name, not as the struct's bytes.
void PrintTo(const Recording& r, std::ostream* os) {
  *os << (r.recorded_by == Role::controller ? "recorded by the controller, " : "recorded by the fluid, ") << r.scheme;
}

class Replay : public ::testing::TestWithParam<Recording> {
 protected:
  TempDir dir;
  std::filesystem::path trace = dir.path() / "run.h5";

  void record() {
    const bool at_controller = GetParam().recorded_by == Role::controller;
    std::vector<std::string> ctrace{"--trace", trace.string()}, none;
    auto c = toy_controller(dir, GetParam().scheme, at_controller ? ctrace : none, "recorded_controller.log");
    std::vector<std::string> fargs{"--result", (dir.path() / "T_recorded.bin").string()};
    if (!at_controller) fargs.insert(fargs.end(), ctrace.begin(), ctrace.end());
    auto f = toy_fluid(dir, fargs, "recorded_fluid.log");
    expect_exit(c, 0);
    expect_exit(f, 0);
    const auto info = read_trace_info(trace);
    EXPECT_EQ(info.recorded_by, GetParam().recorded_by);
    EXPECT_GT(info.messages, 6u * 10u);
  }
};

TEST_P(Replay, FluidAloneAgainstTheRecordedController) {
  record();
  auto r = replay_peer(dir, trace, "controller");
  std::this_thread::sleep_for(200ms);
  auto f = toy_fluid(dir, {"--result", (dir.path() / "T_replayed.bin").string()}, "replayed_fluid.log");
  expect_exit(f, 0);
  expect_exit(r, 0);
  EXPECT_NE(r.log().find("reproduced the recording exactly"), std::string::npos) << r.log();
  const auto recorded = bytes_of(dir.path() / "T_recorded.bin");
  ASSERT_EQ(recorded.size(), 1920u * 8u);
  EXPECT_TRUE(bytes_of(dir.path() / "T_replayed.bin") == recorded) << "the replayed fluid's result differs";
}

TEST_P(Replay, ControllerAloneAgainstTheRecordedFluid) {
  record();
  auto r = replay_peer(dir, trace, "fluid");
  auto c = toy_controller(dir, GetParam().scheme, {}, "replayed_controller.log");
  expect_exit(c, 0);  // toy_controller checks every received value against the closed form
  expect_exit(r, 0);
  EXPECT_NE(r.log().find("reproduced the recording exactly"), std::string::npos) << r.log();
}

INSTANTIATE_TEST_SUITE_P(Bridge, Replay,
                         ::testing::Values(Recording{Role::controller, "serial"}, Recording{Role::controller, "parallel"},
                                           Recording{Role::fluid, "serial"}, Recording{Role::fluid, "parallel"}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.recorded_by == Role::controller ? "RecordedByController"
                                                                                              : "RecordedByFluid") +
                                  "_" + param_info.param.scheme;
                         });

TEST(ReplayCheck, NamesTheFirstDifferenceAndStopsBothSides) {
  TempDir dir;
  const auto trace = dir.path() / "run.h5";
  auto c = toy_controller(dir, "serial", {"--trace", trace.string()}, "recorded_controller.log");
  auto f = toy_fluid(dir, {}, "recorded_fluid.log");
  expect_exit(c, 0);
  expect_exit(f, 0);
  auto r = replay_peer(dir, trace, "controller");
  std::this_thread::sleep_for(200ms);
  auto bad = toy_fluid(dir, {"--fault", "wrong-result", "--fault-window", "2"}, "bad_fluid.log");
  expect_exit(r, exit_status(ErrorCode::trace_mismatch));
  const auto log = r.log();
  for (const char* w : {"window 2", "gas_velocity", "cell 2, component 1", "-0.75 instead of -1"})
    EXPECT_NE(log.find(w), std::string::npos) << "no '" << w << "' in:\n" << log;
  expect_exit(bad, exit_status(ErrorCode::peer_aborted));
}

TEST(ReplayCheck, PythonFluidReproducesACppFluidTraceBitForBit) {
  TempDir dir;
  const auto trace = dir.path() / "run.h5";
  auto c = toy_controller(dir, "parallel", {"--trace", trace.string()}, "recorded_controller.log");
  auto f = toy_fluid(dir, {"--result", (dir.path() / "T_cpp.bin").string()}, "recorded_fluid.log");
  expect_exit(c, 0);
  expect_exit(f, 0);
  auto r = replay_peer(dir, trace, "controller");
  std::this_thread::sleep_for(200ms);
  Child py({testing::python(), testing::python_toy_fluid(), "--endpoint", dir.ipc(), "--max-frame", "4096", "--result",
            (dir.path() / "T_py.bin").string()},
           dir.path() / "python_fluid.log", {testing::python_path()});
  expect_exit(py, 0);
  expect_exit(r, 0);
  const auto cpp = bytes_of(dir.path() / "T_cpp.bin");
  ASSERT_EQ(cpp.size(), 1920u * 8u);
  EXPECT_TRUE(bytes_of(dir.path() / "T_py.bin") == cpp) << "the Python fluid's result differs from the C++ fluid's";
}

}  // namespace
}  // namespace kiln::bridge
