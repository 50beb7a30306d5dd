// CURVE over tcp: an allowed client completes the toy exchange; a client with an unlisted key is
// refused by the controller's ZAP handler; a client with the wrong server key never gets through.
#include <gtest/gtest.h>

#include <zmq.h>

#include <array>

#include "kiln/bridge/error.hpp"
#include "support/expect_exit.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace kiln::bridge {
namespace {

using testing::Child;
using testing::expect_exit;
using testing::TempDir;
using namespace std::chrono_literals;

struct Keys {
  std::string pub, sec;
};

Keys keypair() {
  std::array<char, 41> p{}, s{};
  EXPECT_EQ(zmq_curve_keypair(p.data(), s.data()), 0);
  return {p.data(), s.data()};
}

struct CurveRun {
  TempDir dir;
  Keys server = keypair(), client = keypair();
  std::string endpoint;

  Child controller(const std::vector<std::string>& allow) {
    std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", "tcp://127.0.0.1:*", "--endpoint-file",
                                  (dir.path() / "endpoint").string(), "--curve-public", server.pub, "--curve-secret",
                                  server.sec, "--connect-timeout", "4"};
    for (const auto& a : allow) argv.insert(argv.end(), {"--allow-client", a});
    Child c(argv, dir.path() / "controller.log");
    endpoint = testing::wait_for_line(dir.path() / "endpoint", 10s);
    return c;
  }
  Child fluid(const std::string& server_key, const Keys& own) {
    return Child({testing::toy_fluid_exe(), "--endpoint", endpoint, "--curve-server", server_key, "--curve-public", own.pub,
                  "--curve-secret", own.sec, "--connect-timeout", "3"},
                 dir.path() / "fluid.log");
  }
};

TEST(Curve, AllowedClientCompletesTheExchange) {
  CurveRun run;
  auto c = run.controller({run.client.pub});
  auto f = run.fluid(run.server.pub, run.client);
  expect_exit(f, 0);
  expect_exit(c, 0);
}

TEST(Curve, UnlistedClientKeyIsRefused) {
  CurveRun run;
  auto c = run.controller({keypair().pub});  // some other client is allowed, not this one
  auto f = run.fluid(run.server.pub, run.client);
  expect_exit(f, exit_status(ErrorCode::auth_failed), {"CURVE authentication refused"});
  expect_exit(c, exit_status(ErrorCode::connect_timeout), {"failed CURVE authentication"});
}

TEST(Curve, WrongServerKeyNeverConnects) {
  CurveRun run;
  auto c = run.controller({});
  auto f = run.fluid(keypair().pub, run.client);
  expect_exit(f, exit_status(ErrorCode::connect_timeout), {"no answer to HELLO"});
  expect_exit(c, exit_status(ErrorCode::connect_timeout));
}

// ---- binding beyond this machine (issue 13 item 11) ---------------------------------------------

Child remote_controller(const TempDir& dir, std::vector<std::string> extra) {
  std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", "tcp://0.0.0.0:*", "--endpoint-file",
                                (dir.path() / "endpoint").string(), "--allow-remote", "--connect-timeout", "4"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, dir.path() / "controller.log");
}

TEST(Security, AllowRemoteWithoutCurveKeysIsRefused) {
  // On main this bound 0.0.0.0 in plain text without a word.
  TempDir dir;
  auto c = remote_controller(dir, {});
  expect_exit(c, exit_status(ErrorCode::bad_settings),
              {"tcp://0.0.0.0:*", "beyond this machine without CURVE keys", "curve_server_keys_file", "insecure = true"});
}

TEST(Security, InsecureTrueBindsInPlainTextWithAWarning) {
  TempDir dir;
  auto c = remote_controller(dir, {"--insecure"});
  const std::string ep = testing::wait_for_line(dir.path() / "endpoint", 10s);
  const std::string port = ep.substr(ep.rfind(':') + 1);
  Child f({testing::toy_fluid_exe(), "--endpoint", "tcp://127.0.0.1:" + port, "--connect-timeout", "4"},
          dir.path() / "fluid.log");
  expect_exit(f, 0);
  expect_exit(c, 0, {"[warning]", "WITHOUT CURVE (insecure = true)", "plain text"});
}

TEST(Security, AllowRemoteWithCurveKeysBindsWithoutWarning) {
  TempDir dir;
  const Keys server = keypair(), client = keypair();
  auto c = remote_controller(dir, {"--curve-public", server.pub, "--curve-secret", server.sec});
  const std::string ep = testing::wait_for_line(dir.path() / "endpoint", 10s);
  Child f({testing::toy_fluid_exe(), "--endpoint", "tcp://127.0.0.1:" + ep.substr(ep.rfind(':') + 1), "--curve-server",
           server.pub, "--curve-public", client.pub, "--curve-secret", client.sec, "--connect-timeout", "4"},
          dir.path() / "fluid.log");
  expect_exit(f, 0);
  expect_exit(c, 0);
  EXPECT_EQ(c.log().find("WITHOUT CURVE"), std::string::npos) << c.log();
}

}  // namespace
}  // namespace kiln::bridge
