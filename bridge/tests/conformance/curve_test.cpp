// CURVE over tcp: an allowed client completes the toy exchange; a client with an unlisted key is
// refused by the controller's ZAP handler; a client with the wrong server key never gets through.
#include <gtest/gtest.h>

#include <zmq.h>

#include <array>

#include "kiln/bridge/error.hpp"
#include "kiln/testing/expect_exit.hpp"
#include "support/paths.hpp"
#include "kiln/testing/process.hpp"

namespace kiln::bridge {
namespace {

using kiln::testing::Child;
using kiln::testing::expect_exit;
using kiln::testing::TempDir;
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

  // Connect timeouts of 20 s: a refusal must be told within seconds, not found out by a timeout.
  Child controller(const std::vector<std::string>& allow) {
    std::vector<std::string> argv{testing::toy_controller_exe(), "--endpoint", "tcp://127.0.0.1:*", "--endpoint-file",
                                  (dir.path() / "endpoint").string(), "--curve-public", server.pub, "--curve-secret",
                                  server.sec, "--connect-timeout", "20"};
    for (const auto& a : allow) argv.insert(argv.end(), {"--allow-client", a});
    Child c(argv, dir.path() / "controller.log");
    endpoint = kiln::testing::wait_for_line(dir.path() / "endpoint", 10s);
    return c;
  }
  Child fluid(const std::string& server_key, const Keys& own) {
    return Child({testing::toy_fluid_exe(), "--endpoint", endpoint, "--curve-server", server_key, "--curve-public", own.pub,
                  "--curve-secret", own.sec, "--connect-timeout", "20"},
                 dir.path() / "fluid.log");
  }
};

/// The process ended with `code` and `words` well before any timeout (a generous bound: 5 s).
void expect_refused_at_once(Child& c, ErrorCode code, std::initializer_list<std::string> words) {
  expect_exit(c, exit_status(code), words);
  const auto exit = c.wait_for(0s);
  ASSERT_TRUE(exit);
  EXPECT_LT(exit->seconds, 5.0) << "refused after " << exit->seconds << " s:\n" << c.log();
}

TEST(Curve, AllowedClientCompletesTheExchange) {
  CurveRun run;
  auto c = run.controller({run.client.pub});
  auto f = run.fluid(run.server.pub, run.client);
  expect_exit(f, 0);
  expect_exit(c, 0);
}

TEST(Curve, UnlistedClientKeyIsRefusedOnBothSidesAtOnce) {
  // On main the controller found out by its connect timeout (exit 75).
  CurveRun run;
  auto c = run.controller({keypair().pub});  // some other client is allowed, not this one
  auto f = run.fluid(run.server.pub, run.client);
  expect_refused_at_once(f, ErrorCode::auth_failed, {"CURVE authentication refused"});
  expect_refused_at_once(c, ErrorCode::auth_failed, {"refused by CURVE authentication", "curve_client_keys_file"});
}

TEST(Curve, WrongServerKeyIsAnAuthenticationFailureOnBothSidesAtOnce) {
  CurveRun run;
  auto c = run.controller({});
  auto f = run.fluid(keypair().pub, run.client);
  expect_refused_at_once(c, ErrorCode::auth_failed, {"failed the CURVE handshake", "curve_server_keys_file"});
  expect_refused_at_once(f, ErrorCode::auth_failed, {"closed the CURVE handshake", "curve_server_key"});
}

TEST(Curve, AFluidWithoutKeysIsToldTheControllerRequiresThem) {
  // Whichever side sees the mechanism mismatch first closes; the fluid says why at once either way
  // (the controller then too, or at its connect timeout when the fluid closed first).
  CurveRun run;
  auto c = run.controller({});
  Child f({testing::toy_fluid_exe(), "--endpoint", run.endpoint, "--connect-timeout", "20"}, run.dir.path() / "fluid.log");
  expect_refused_at_once(f, ErrorCode::bad_settings, {"CURVE keys", "curve_server_keys_file"});
  c.signal(SIGTERM);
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
              {"tcp://0.0.0.0:*", "beyond this machine (allow_remote = true) without CURVE keys", "curve_server_keys_file", "insecure = true"});
}

TEST(Security, InsecureTrueBindsInPlainTextWithAWarning) {
  TempDir dir;
  auto c = remote_controller(dir, {"--insecure"});
  const std::string ep = kiln::testing::wait_for_line(dir.path() / "endpoint", 10s);
  const std::string port = ep.substr(ep.rfind(':') + 1);
  Child f({testing::toy_fluid_exe(), "--endpoint", "tcp://127.0.0.1:" + port, "--connect-timeout", "4"},
          dir.path() / "fluid.log");
  expect_exit(f, 0);
  expect_exit(c, 0, {"kiln-bridge: warn:", "WITHOUT CURVE (insecure = true)", "plain text"});
}

TEST(Security, AllowRemoteWithCurveKeysBindsWithoutWarning) {
  TempDir dir;
  const Keys server = keypair(), client = keypair();
  auto c = remote_controller(dir, {"--curve-public", server.pub, "--curve-secret", server.sec});
  const std::string ep = kiln::testing::wait_for_line(dir.path() / "endpoint", 10s);
  Child f({testing::toy_fluid_exe(), "--endpoint", "tcp://127.0.0.1:" + ep.substr(ep.rfind(':') + 1), "--curve-server",
           server.pub, "--curve-public", client.pub, "--curve-secret", client.sec, "--connect-timeout", "4"},
          dir.path() / "fluid.log");
  expect_exit(f, 0);
  expect_exit(c, 0);
  EXPECT_EQ(c.log().find("WITHOUT CURVE"), std::string::npos) << c.log();
}

}  // namespace
}  // namespace kiln::bridge
