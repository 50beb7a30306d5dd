// Conformance: the C++ controller against the C++ fluid peer, the C API fluid and the pure-Python
// client, over ipc and tcp, serial and parallel, with the toy exchange whose result is exact
// (peers/toy_exchange.hpp). Chunking is exercised by 4 KiB frames (a field of 1920 values is 4 chunks).
// Both protocol versions: 2 (the default; small messages and the last short chunk of each field travel
// in packed frames, full 4 KiB chunks as header + payload frames) and 1 (the fluid offers only 1).
#include <gtest/gtest.h>

#include <fstream>

#include "peers/toy_exchange.hpp"
#include "support/paths.hpp"
#include "kiln/testing/process.hpp"

namespace kiln::bridge {
namespace {

using kiln::testing::Child;
using kiln::testing::TempDir;

enum class Peer { cpp, c_api, python };
struct Case {
  Peer peer;
  bool tcp;
  Scheme scheme;
  std::uint16_t version = protocol_version_max;  // the highest version the fluid offers
};

std::string name_of(const ::testing::TestParamInfo<Case>& info) {
  const auto& c = info.param;
  const char* peer = c.peer == Peer::cpp ? "CppFluid" : c.peer == Peer::c_api ? "CFluid" : "PythonFluid";
  return std::string(peer) + (c.tcp ? "_Tcp_" : "_Ipc_") + (c.scheme == Scheme::serial ? "Serial" : "Parallel") +
         (c.version == protocol_version_max ? "" : "_V" + std::to_string(c.version));
}

ControllerSettings test_settings(const TempDir& dir, bool tcp, Scheme scheme) {
  ControllerSettings s;
  s.endpoint = tcp ? "tcp://127.0.0.1:*" : dir.ipc();
  s.code_name = "conformance-controller";
  s.scheme = scheme;
  s.connect_timeout_s = 20;
  s.liveness = {0.2, 5.0, 20.0};
  s.exit_grace_s = -1;
  s.max_frame_bytes = 4096;
  return s;
}

Child start_fluid(Peer peer, std::uint16_t version, const std::string& endpoint, const TempDir& dir) {
  const std::string result = (dir.path() / "T.bin").string();
  const auto log = dir.path() / "fluid.log";
  const std::string v = std::to_string(version);
  switch (peer) {
    case Peer::cpp:
      return Child({testing::toy_fluid_exe(), "--endpoint", endpoint, "--result", result, "--max-frame", "4096",
                    "--version-max", v},
                   log);
    case Peer::c_api: return Child({testing::toy_fluid_c_exe(), endpoint, result}, log);
    case Peer::python:
      return Child({testing::python(), testing::python_toy_fluid(), "--endpoint", endpoint, "--result", result,
                    "--max-frame", "4096", "--version", "1", v},
                   log, {testing::python_path()});
  }
  throw std::logic_error("peer");
}

std::vector<double> read_doubles(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<double> v(std::filesystem::exists(file) ? std::filesystem::file_size(file) / sizeof(double) : 0);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
  return v;
}

std::vector<std::string> names(const std::vector<FieldSpec>& v) {
  std::vector<std::string> n;
  for (const auto& f : v) n.push_back(f.name);
  return n;
}

void PrintTo(const Case& c, std::ostream* os) {  // ctest names, not bytes
  *os << (c.tcp ? "tcp" : "ipc") << ", " << (c.scheme == Scheme::serial ? "serial" : "parallel") << ", version "
      << c.version;
}
class ToyExchange : public ::testing::TestWithParam<Case> {};

TEST_P(ToyExchange, ResultIsExact) {
  const Case c = GetParam();
  TempDir dir;
  Controller bridge(test_settings(dir, c.tcp, c.scheme));
  Child fluid = start_fluid(c.peer, c.version, bridge.endpoint(), dir);
  bridge.accept(toy::controller_offer());
  EXPECT_EQ(bridge.schema().version, c.version);
  EXPECT_EQ(std::get<CartesianBlock>(bridge.cells()), toy::block());
  // Exactly what the readers need: no gas_pressure (written, unread), no vapour_source (optional, unwritten).
  EXPECT_EQ(names(bridge.schema().fluid_writes), (std::vector<std::string>{"gas_temperature", "gas_velocity"}));
  EXPECT_EQ(names(bridge.schema().controller_writes), (std::vector<std::string>{"heat_source", "solid_volume_fraction"}));
  EXPECT_EQ(bridge.peer().role, Role::fluid);
  constexpr int windows = 6;
  EXPECT_EQ(toy::run_controller(bridge, windows), "");
  const auto exit = fluid.wait_for(std::chrono::seconds(10));
  ASSERT_TRUE(exit) << "the fluid did not exit after GOODBYE\n" << fluid.log();
  ASSERT_TRUE(exit->exited && exit->code == 0) << fluid.log();
  const auto T = read_doubles(dir.path() / "T.bin");
  ASSERT_EQ(T.size(), toy::cells);
  for (std::uint64_t i = 0; i < toy::cells; ++i)
    ASSERT_EQ(T[i], toy::temperature(i, windows, c.scheme)) << "cell " << i;  // bitwise: see toy_exchange.hpp
}

INSTANTIATE_TEST_SUITE_P(
    Bridge, ToyExchange,
    ::testing::Values(Case{Peer::cpp, false, Scheme::serial}, Case{Peer::cpp, false, Scheme::parallel},
                      Case{Peer::cpp, true, Scheme::serial}, Case{Peer::cpp, true, Scheme::parallel},
                      Case{Peer::python, false, Scheme::serial}, Case{Peer::python, false, Scheme::parallel},
                      Case{Peer::python, true, Scheme::serial}, Case{Peer::python, true, Scheme::parallel},
                      Case{Peer::c_api, false, Scheme::serial}, Case{Peer::c_api, true, Scheme::parallel},
                      Case{Peer::cpp, false, Scheme::serial, 1}, Case{Peer::cpp, true, Scheme::parallel, 1},
                      Case{Peer::python, false, Scheme::parallel, 1}, Case{Peer::python, true, Scheme::serial, 1}),
    name_of);

}  // namespace
}  // namespace kiln::bridge
