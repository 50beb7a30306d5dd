// [coupling]: one reader for both processes (bridge/include/kiln/bridge/scene_settings.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kiln/bridge/scene_settings.hpp"
#include "kiln/testing/error_of.hpp"
#include "kiln/scene/scene_error.hpp"

namespace kiln::bridge {
namespace {

TEST(CouplingSettings, DefaultsWithoutATable) {
  const auto scene = SceneFile::parse("[run]\nmode = \"coupled\"\n");
  const auto c = controller_settings_from_scene(scene, "/tmp/run1");
  EXPECT_EQ(c.endpoint, "ipc:///tmp/run1/kiln-bridge.sock");
  EXPECT_EQ(c.scheme, Scheme::serial);
  EXPECT_EQ(c.connect_timeout_s, 60.0);
  EXPECT_EQ(c.liveness.peer_timeout_s, 10.0);
  EXPECT_TRUE(c.trace.empty());
  const auto f = fluid_settings_from_scene(scene, "/tmp/run1");
  EXPECT_EQ(f.endpoint, c.endpoint);
  EXPECT_EQ(f.schemes, (std::vector<Scheme>{Scheme::serial}));
}

TEST(CouplingSettings, BothSidesReadEveryKeyTheSameWay) {
  const auto scene = SceneFile::parse(R"([coupling]
scheme = "parallel"
endpoint = "tcp://127.0.0.1:5555"
connect_timeout_s = 5
heartbeat_s = 0.5
peer_timeout_s = 4
stall_timeout_s = 100
record_trace = true
allow_remote = false
)");
  const auto c = controller_settings_from_scene(scene, "out");
  const auto f = fluid_settings_from_scene(scene, "out");
  EXPECT_NO_THROW(scene.check_unread());  // every key was read
  EXPECT_EQ(c.scheme, Scheme::parallel);
  EXPECT_EQ(f.schemes, (std::vector<Scheme>{Scheme::parallel}));
  EXPECT_EQ(c.endpoint, "tcp://127.0.0.1:5555");
  EXPECT_EQ(f.endpoint, c.endpoint);
  EXPECT_EQ(c.liveness.heartbeat_s, 0.5);
  EXPECT_EQ(f.liveness.peer_timeout_s, 4.0);
  EXPECT_EQ(c.liveness.stall_timeout_s, 100.0);
  EXPECT_EQ(c.connect_timeout_s, 5.0);
  EXPECT_EQ(c.trace, std::filesystem::path("out") / "trace_controller.h5");
  EXPECT_EQ(f.trace, std::filesystem::path("out") / "trace_fluid.h5");
}

TEST(CouplingSettings, ErrorsNameTheKey) {
  auto error_of = [](const std::string& text) {
    return kiln::testing::error_of([&] { (void)controller_settings_from_scene(SceneFile::parse(text, "s.toml"), "out"); });
  };
  EXPECT_NE(error_of("[coupling]\nscheme = \"implicit\"\n").find("s.toml:2: [coupling] scheme"), std::string::npos);
  EXPECT_NE(error_of("[coupling]\nheartbeat_s = 2\npeer_timeout_s = 1\n").find("peer_timeout_s"), std::string::npos);
  EXPECT_NE(error_of("[coupling]\nendpoint = \"udp://x\"\n").find("ipc:// or tcp://"), std::string::npos);
  EXPECT_NE(error_of("[coupling]\nstal_timeout_s = 1\n").find("stall_timeout_s"), std::string::npos);  // did you mean
}

TEST(CouplingSettings, PlainTextBeyondThisMachineNeedsInsecureInSoManyWords) {
  // issue 13 item 11: allow_remote without keys bound 0.0.0.0 in plain text without a warning.
  auto error_of = [](const std::string& text) {
    return kiln::testing::error_of([&] {
      (void)controller_settings_from_scene(SceneFile::parse(text, "s.toml"), "out");
      (void)fluid_settings_from_scene(SceneFile::parse(text, "s.toml"), "out");
    });
  };
  const std::string remote = "[coupling]\nendpoint = \"tcp://0.0.0.0:5555\"\nallow_remote = true\n";
  const std::string refused = error_of(remote);
  EXPECT_NE(refused.find("s.toml:2: [coupling] endpoint"), std::string::npos) << refused;
  EXPECT_NE(refused.find("without CURVE keys"), std::string::npos) << refused;
  EXPECT_NE(refused.find("insecure = true"), std::string::npos) << refused;
  // the fluid's side of it: connecting to another host in plain text
  EXPECT_NE(error_of("[coupling]\nendpoint = \"tcp://particles-host:5555\"\n").find("connects beyond this machine"),
            std::string::npos);
  EXPECT_EQ(error_of(remote + "insecure = true\n"), "no error");
  const auto s = controller_settings_from_scene(SceneFile::parse(remote + "insecure = true\n", "s.toml"), "out");
  EXPECT_TRUE(s.insecure && s.allow_remote);
  EXPECT_EQ(error_of("[coupling]\nendpoint = \"tcp://127.0.0.1:5555\"\n"), "no error");  // loopback: no keys needed
  EXPECT_NE(error_of("[coupling]\nendpoint = \"tcp://127.0.0.1:port\"\n").find("s.toml:2: [coupling] endpoint"),
            std::string::npos);
}

TEST(CouplingSettings, ATcpPortTheOsPicksTravelsThroughTheRunFolder) {
  // tcp://127.0.0.1:* : both sides are pointed at <run folder>/kiln-bridge.endpoint (PROTOCOL.md 1).
  const auto scene = SceneFile::parse("[coupling]\nendpoint = \"tcp://127.0.0.1:*\"\n", "s.toml");
  EXPECT_EQ(controller_settings_from_scene(scene, "out").endpoint_file, std::filesystem::path("out") / "kiln-bridge.endpoint");
  EXPECT_EQ(fluid_settings_from_scene(scene, "out").endpoint_file, std::filesystem::path("out") / "kiln-bridge.endpoint");
}

TEST(CouplingSettings, CurveKeyFilesGiveEachSideWhatItNeeds) {
  const auto dir = std::filesystem::temp_directory_path() / ("kiln_curve_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string pub_s(40, 'S'), sec_s(40, 's'), pub_c(40, 'C'), sec_c(40, 'c');
  std::ofstream(dir / "server.keys") << "public=" << pub_s << "\nsecret=" << sec_s << "\n";
  std::ofstream(dir / "client.keys") << "public=" << pub_c << "\nsecret=" << sec_c << "\n";
  std::ofstream(dir / "scene.toml") << "[coupling]\nendpoint = \"tcp://127.0.0.1:*\"\n"
                                       "curve_server_keys_file = \"server.keys\"\ncurve_client_keys_file = \"client.keys\"\n";
  const auto scene = SceneFile::load(dir / "scene.toml");
  const auto c = controller_settings_from_scene(scene, "out");
  const auto f = fluid_settings_from_scene(scene, "out");
  ASSERT_TRUE(c.curve && f.curve);
  EXPECT_EQ(c.curve->secret_key, sec_s);
  EXPECT_EQ(c.curve_allowed_clients, (std::vector<std::string>{pub_c}));
  EXPECT_EQ(f.curve_server_key, pub_s);
  EXPECT_EQ(f.curve->secret_key, sec_c);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kiln::bridge
