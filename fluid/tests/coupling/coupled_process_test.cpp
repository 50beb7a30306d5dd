// kiln-fluid as a process in a coupled run: a controller that dies mid-window, Ctrl-C, a refused
// handshake and --check. Each must end kiln-fluid within seconds, with its exit status and one
// line that names the peer and the cause.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "kiln/bridge/scene_settings.hpp"
#include "kiln/io/hdf5.hpp"
#include "kiln/log/stop_request.hpp"
#include "kiln/testing/expect_exit.hpp"
#include "support/scripted_controller.hpp"

namespace kiln::fluid {
namespace {

using kiln::testing::Child;
using kiln::testing::expect_exit;
using kiln::testing::TempDir;

std::string kiln_fluid() { return KILN_FLUID_EXE; }

void box_sources(int, const bridge::Fields*, bridge::Outbox& out) {
  testing::fill(out, "solid_volume_fraction", 0.3);
  testing::fill(out, "heat_source", 1000.0);
}

/// A controller in a forked child: accepts the fluid with `offer`, drives the box windows and,
/// in window `die_in`, dies without a word (after the fluid sent its gas, before the sources).
pid_t forked_controller(const std::filesystem::path& scene, const std::filesystem::path& dir,
                        const bridge::FieldOffer& offer, int die_in) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  try {
    bridge::Controller c(bridge::controller_settings_from_scene(SceneFile::load(scene), dir));
    c.accept(offer);
    testing::drive(c, {5, 0.1, box_sources, [&](int k, const bridge::Fields&) {
                         if (k == die_in) ::_exit(9);
                       }});
  } catch (...) {
    ::_exit(1);
  }
  ::_exit(0);
}

int wait_child(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(CoupledProcess, ControllerKilledMidWindowEndsTheFluidWithinSeconds) {
  TempDir dir;
  const auto scene = testing::write_scene(dir.path(), testing::closed_box_scene("serial"));
  const pid_t controller = forked_controller(scene, dir.path(), testing::particle_like_offer(false, true, false), 2);
  Child fluid({kiln_fluid(), scene.string(), "--out", dir.path().string()}, dir.path() / "fluid.log");
  // 64 + peer_lost; the one line names the controller and the cause
  expect_exit(fluid, 64 + 9, {"controller 'kiln-particles'", "peer lost"});
  EXPECT_EQ(wait_child(controller), 9);
  const auto b = testing::read_csv(dir.path() / "balance.csv");
  EXPECT_EQ(b.rows.size(), 3u);  // t = 0 and the two complete windows
  EXPECT_NO_THROW((void)h5::File::open_read(dir.path() / "fields.h5"));
}

TEST(CoupledProcess, RefusedHandshakeIsOneLineNamingTheMissingField) {
  TempDir dir;
  const auto scene = testing::write_scene(dir.path(), testing::closed_box_scene("serial"));
  // a controller that writes no solid_volume_fraction, which kiln-fluid requires
  const bridge::FieldOffer offer{bridge::catalogue_fields({"heat_source"}), bridge::catalogue_reads({"gas_temperature"})};
  const pid_t controller = forked_controller(scene, dir.path(), offer, -1);
  Child fluid({kiln_fluid(), scene.string(), "--out", dir.path().string()}, dir.path() / "fluid.log");
  expect_exit(fluid, 64 + 2, {"rejected this fluid", "solid_volume_fraction", "[missing field]"});
  EXPECT_EQ(wait_child(controller), 1);  // its accept() threw: it refused the fluid
}

TEST(CoupledProcess, CtrlCEndsAtTheNextWindowWithAbortAndCompleteFiles) {
  TempDir dir;
  const auto scene = testing::write_scene(dir.path(), testing::closed_box_scene("serial"));
  bridge::Controller controller(bridge::controller_settings_from_scene(SceneFile::load(scene), dir.path()));
  Child fluid({kiln_fluid(), scene.string(), "--out", dir.path().string()}, dir.path() / "fluid.log");
  controller.accept(testing::particle_like_offer(false, true, false));
  try {
    testing::drive(controller, {5, 0.1, box_sources, [&](int k, const bridge::Fields&) {
                                  if (k == 2) fluid.signal(SIGINT);
                                }});
    FAIL() << "the controller finished although the fluid was stopped in window 2";
  } catch (const bridge::BridgeError& e) {
    EXPECT_EQ(e.code(), bridge::ErrorCode::peer_aborted) << e.what();
    EXPECT_NE(e.cause().find("stopped (Ctrl-C or SIGTERM) after 3 windows"), std::string::npos) << e.what();
  }
  expect_exit(fluid, stopped_exit_status, {"stopped after 3 windows"});
  const auto b = testing::read_csv(dir.path() / "balance.csv");
  ASSERT_EQ(b.rows.size(), 4u);  // t = 0 and windows 0, 1, 2: window 2 was completed
  EXPECT_DOUBLE_EQ(b.at(3, "time_s"), 0.3);
  auto f = h5::File::open_read(dir.path() / "fields.h5");
  EXPECT_DOUBLE_EQ(f.root().open_group("step_000002").double_attribute("time_s"), 0.3);  // 0, 0.2 and the last
}

TEST(CoupledProcess, CheckValidatesTheSceneWithoutConnecting) {
  TempDir dir;
  const auto scene = testing::write_scene(dir.path(), testing::closed_box_scene("parallel"));
  Child ok({kiln_fluid(), scene.string(), "--out", (dir.path() / "out").string(), "--check"}, dir.path() / "ok.log");
  expect_exit(ok, 0, {"valid for a coupled run"});
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));

  std::string text = testing::closed_box_scene("parallel");
  text.replace(text.find("scheme ="), 8, "shceme =");
  const auto bad = testing::write_scene(dir.path(), text);
  Child refused({kiln_fluid(), bad.string(), "--check"}, dir.path() / "bad.log");
  expect_exit(refused, 2, {"scene.toml:", "shceme"});
}

}  // namespace
}  // namespace kiln::fluid
