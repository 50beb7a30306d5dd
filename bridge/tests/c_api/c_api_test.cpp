// The C API as an embedded library must behave (kiln/bridge.h): every misuse is an error at the
// call that is wrong, a session that failed says so at every later call, nothing is logged past
// the host's callback and malloc is never tuned. A controller runs in this process (main thread),
// the C handle in a second thread. This executable interposes mallopt to count the calls.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <atomic>
#include <fstream>
#include <future>
#include <mutex>
#include <tuple>
#include <string>
#include <vector>

#include "kiln/bridge.h"
#include "kiln/bridge/controller.hpp"
#include "kiln/bridge/settings_file.hpp"
#include "kiln/testing/process.hpp"

namespace {
std::atomic<int> mallopt_calls{0};
}

// Counts every mallopt call of the process (the library's included) and forwards it to glibc.
extern "C" int mallopt(int param, int value) {
  ++mallopt_calls;
  using Real = int (*)(int, int);
  static const auto real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "mallopt"));
  return real ? real(param, value) : 0;
}

namespace kiln::bridge {
namespace {

using kiln::testing::TempDir;

ControllerSettings controller_settings(const TempDir& dir) {
  ControllerSettings s{.endpoint = dir.ipc(), .code_name = "c-api-test-controller", .connect_timeout_s = 10,
                       .liveness = {0.2, 5, 10}, .exit_grace_s = -1};
  s.tune_malloc = false;  // only the C handle may be counted
  return s;
}

struct Log {
  std::mutex m;
  std::vector<std::string> lines;
  static void write(int level, const char* text, void* user) {
    auto* log = static_cast<Log*>(user);
    std::lock_guard lock(log->m);
    log->lines.push_back(std::to_string(level) + " " + text);
  }
  bool has(const std::string& part) {
    std::lock_guard lock(m);
    for (const auto& l : lines)
      if (l.find(part) != std::string::npos) return true;
    return false;
  }
};

/// A C fluid handle on `dir`'s endpoint that writes gas_temperature and reads heat_source, one cell.
kiln_bridge_t* c_fluid(const TempDir& dir, Log* log = nullptr) {
  static thread_local std::string endpoint;
  endpoint = dir.ipc();
  kiln_bridge_fluid_settings s;
  kiln_bridge_fluid_settings_init(&s);
  s.endpoint = endpoint.c_str();
  s.connect_timeout_s = 10;
  if (log) {
    s.log = &Log::write;
    s.log_user = log;
  }
  kiln_bridge_t* h = nullptr;
  EXPECT_EQ(kiln_bridge_fluid_create(&s, &h), KILN_BRIDGE_OK) << kiln_bridge_last_error(h);
  const double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
  const uint64_t counts[3] = {1, 1, 1};
  EXPECT_EQ(kiln_bridge_catalogue_write(h, "gas_temperature"), KILN_BRIDGE_OK);
  EXPECT_EQ(kiln_bridge_catalogue_read(h, "heat_source", 1), KILN_BRIDGE_OK);
  EXPECT_EQ(kiln_bridge_cells_block(h, origin, spacing, counts, nullptr), KILN_BRIDGE_OK);
  return h;
}

const FieldOffer controller_offer{catalogue_fields({"heat_source"}), catalogue_reads({"gas_temperature"})};

/// The controller's side of n serial windows: receive T, send q = T + window index.
void drive(Controller& c, std::uint64_t n) {
  for (std::uint64_t k = 0; k < n; ++k) {
    c.begin_window({k, static_cast<double>(k), 1.0, 0});
    const Fields gas = c.receive();
    Outbox out = c.outbox();
    out["heat_source"][0] = gas["gas_temperature"][0] + static_cast<double>(k);
    c.send(std::move(out));
  }
}

TEST(CApi, EmbeddedHandleLogsOnlyThroughItsCallbackAndNeverTunesMalloc) {
  TempDir dir;
  Controller c(controller_settings(dir));
  Log log;
  mallopt_calls = 0;
  auto fluid = std::async(std::launch::async, [&] {
    kiln_bridge_t* h = c_fluid(dir, &log);
    EXPECT_EQ(kiln_bridge_connect(h), KILN_BRIDGE_OK) << kiln_bridge_last_error(h);
    kiln_bridge_window w;
    int more = 0;
    double got = 0;
    while (kiln_bridge_next_window(h, &w, &more) == KILN_BRIDGE_OK && more) {
      const double T = 300.0;
      EXPECT_EQ(kiln_bridge_put_field(h, "gas_temperature", &T, 1), KILN_BRIDGE_OK);
      EXPECT_EQ(kiln_bridge_send(h), KILN_BRIDGE_OK);
      EXPECT_EQ(kiln_bridge_receive(h), KILN_BRIDGE_OK);
      const double* q = nullptr;
      size_t n = 0;
      EXPECT_EQ(kiln_bridge_get_field(h, "heat_source", &q, &n), KILN_BRIDGE_OK);
      got = q[0];
    }
    kiln_bridge_destroy(h);
    return got;
  });
  c.accept(controller_offer);
  drive(c, 3);
  c.finish();
  EXPECT_EQ(fluid.get(), 302.0);  // window 2: T + 2
  EXPECT_EQ(mallopt_calls.load(), 0);
  EXPECT_TRUE(log.has("attached to")) << "the handle's info line went elsewhere";
}

TEST(CApi, MisuseIsRefusedAtTheCallThatIsWrong) {
  TempDir dir;
  Controller c(controller_settings(dir));
  auto fluid = std::async(std::launch::async, [&] {
    kiln_bridge_t* h = c_fluid(dir);
    // A field declared twice: refused here, not at connect.
    EXPECT_EQ(kiln_bridge_catalogue_write(h, "gas_temperature"), KILN_BRIDGE_INVALID_ARGUMENT);
    EXPECT_NE(std::string(kiln_bridge_last_error(h)).find("already declared"), std::string::npos);
    EXPECT_EQ(kiln_bridge_exit_status(h), 1);
    EXPECT_EQ(kiln_bridge_connect(h), KILN_BRIDGE_OK) << kiln_bridge_last_error(h);
    kiln_bridge_window w;
    int more = 0;
    EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_OK);
    // Nothing filled: send refuses and sends nothing; the window stays usable.
    EXPECT_EQ(kiln_bridge_send(h), KILN_BRIDGE_UNFILLED_FIELD);
    EXPECT_NE(std::string(kiln_bridge_last_error(h)).find("gas_temperature"), std::string::npos);
    const double T = 290.0;
    EXPECT_EQ(kiln_bridge_put_field(h, "gas_temperature", &T, 1), KILN_BRIDGE_OK);
    EXPECT_EQ(kiln_bridge_send(h), KILN_BRIDGE_OK);
    EXPECT_EQ(kiln_bridge_receive(h), KILN_BRIDGE_OK);
    EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_OK);
    // Last window's fields are not this window's.
    const double* q = nullptr;
    size_t n = 0;
    EXPECT_EQ(kiln_bridge_get_field(h, "heat_source", &q, &n), KILN_BRIDGE_INVALID_STATE);
    double* buf = nullptr;
    EXPECT_EQ(kiln_bridge_field_buffer(h, "gas_temperature", &buf, &n), KILN_BRIDGE_OK);  // taking it fills it
    buf[0] = 291.0;
    EXPECT_EQ(kiln_bridge_send(h), KILN_BRIDGE_OK);
    EXPECT_EQ(kiln_bridge_receive(h), KILN_BRIDGE_OK);
    EXPECT_EQ(kiln_bridge_get_field(h, "heat_source", &q, &n), KILN_BRIDGE_OK);
    const double last = q[0];
    EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_OK);
    EXPECT_EQ(more, 0);
    kiln_bridge_destroy(h);
    return last;
  });
  c.accept(controller_offer);
  drive(c, 2);
  c.finish();
  EXPECT_EQ(fluid.get(), 292.0);
}

TEST(CApi, AFailedSessionSaysSoAtEveryLaterCallAndKeepsItsText) {
  TempDir dir;
  std::promise<void> fluid_waiting;
  auto c = std::make_unique<Controller>(controller_settings(dir));
  auto fluid = std::async(std::launch::async, [&] {
    kiln_bridge_t* h = c_fluid(dir);
    EXPECT_EQ(kiln_bridge_connect(h), KILN_BRIDGE_OK) << kiln_bridge_last_error(h);
    kiln_bridge_window w;
    int more = 0;
    fluid_waiting.set_value();
    const auto first = kiln_bridge_next_window(h, &w, &more);
    const char* text = kiln_bridge_last_error(h);
    const std::string copy = text;
    const int exit_status = kiln_bridge_exit_status(h);
    // Every later call: the session ended, naming the failure; the first text stays readable.
    const auto later = kiln_bridge_send(h);
    const int later_exit = kiln_bridge_exit_status(h);
    char buf[16];
    const size_t full = kiln_bridge_error_text(h, buf, sizeof buf);
    const bool same_text = copy == text;
    const bool truncated = std::string(buf).size() == sizeof buf - 1 && full > sizeof buf;
    kiln_bridge_destroy(h);
    return std::tuple{first, copy, exit_status, later, later_exit, same_text, truncated};
  });
  c->accept(controller_offer);
  fluid_waiting.get_future().wait();
  c->abort("the particle side gives up");
  c.reset();
  const auto [first, text, exit_status, later, later_exit, same_text, truncated] = fluid.get();
  EXPECT_EQ(first, KILN_BRIDGE_PEER_ABORTED);
  EXPECT_NE(text.find("the particle side gives up"), std::string::npos) << text;
  EXPECT_EQ(exit_status, 64 + KILN_BRIDGE_PEER_ABORTED);
  EXPECT_EQ(later, KILN_BRIDGE_SESSION_ENDED);
  EXPECT_EQ(later_exit, 64 + KILN_BRIDGE_PEER_ABORTED);
  EXPECT_TRUE(same_text);
  EXPECT_TRUE(truncated);
}

TEST(CApi, AFailedConnectLeavesAHandleThatSaysSo) {
  TempDir dir;  // nobody listens
  kiln_bridge_fluid_settings s;
  kiln_bridge_fluid_settings_init(&s);
  const std::string endpoint = dir.ipc();
  s.endpoint = endpoint.c_str();
  s.connect_timeout_s = 0.3;
  kiln_bridge_t* h = nullptr;
  ASSERT_EQ(kiln_bridge_fluid_create(&s, &h), KILN_BRIDGE_OK);
  const double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
  const uint64_t counts[3] = {1, 1, 1};
  ASSERT_EQ(kiln_bridge_cells_block(h, origin, spacing, counts, nullptr), KILN_BRIDGE_OK);
  EXPECT_EQ(kiln_bridge_connect(h), KILN_BRIDGE_CONNECT_TIMEOUT);
  EXPECT_EQ(kiln_bridge_exit_status(h), 64 + KILN_BRIDGE_CONNECT_TIMEOUT);
  kiln_bridge_window w;
  int more = 0;
  EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_SESSION_ENDED);
  EXPECT_NE(std::string(kiln_bridge_last_error(h)).find("already ended"), std::string::npos);
  kiln_bridge_destroy(h);
}

TEST(CApi, WaitReportsNothingYetThenReadyWithoutLosingTheMessage) {
  TempDir dir;
  Controller c(controller_settings(dir));
  std::promise<void> polled_once;
  auto fluid = std::async(std::launch::async, [&] {
    kiln_bridge_t* h = c_fluid(dir);
    EXPECT_EQ(kiln_bridge_connect(h), KILN_BRIDGE_OK);
    int ready = -1;
    EXPECT_EQ(kiln_bridge_wait(h, 0.05, &ready), KILN_BRIDGE_OK);
    const int before = ready;
    polled_once.set_value();
    while (ready == 0) EXPECT_EQ(kiln_bridge_wait(h, 0.05, &ready), KILN_BRIDGE_OK);
    kiln_bridge_window w;
    int more = 0;
    EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_OK);
    const double T = 280.0;
    kiln_bridge_put_field(h, "gas_temperature", &T, 1);
    kiln_bridge_send(h);
    kiln_bridge_receive(h);
    EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_OK);
    kiln_bridge_destroy(h);
    return std::pair{before, w.index};
  });
  c.accept(controller_offer);
  polled_once.get_future().wait();  // the fluid looked before the window was opened
  drive(c, 1);
  c.finish();
  const auto [before, index] = fluid.get();
  EXPECT_EQ(before, 0);
  EXPECT_EQ(index, 0u);
}

TEST(CApi, RunFolderSettingsFileGivesTheScenesEndpointAndScheme) {
  TempDir dir;
  auto cs = controller_settings(dir);
  cs.scheme = Scheme::parallel;
  Controller c(cs);
  FluidSettingsFile f;
  f.endpoint = dir.ipc();
  f.scheme = Scheme::parallel;
  f.connect_timeout_s = 7;
  write_fluid_settings_file(dir.path() / fluid_settings_file_name, f);
  const std::string run_folder = dir.path().string();
  auto fluid = std::async(std::launch::async, [&] {
    kiln_bridge_fluid_settings s;
    kiln_bridge_fluid_settings_init(&s);
    s.run_folder = run_folder.c_str();  // no endpoint of its own
    kiln_bridge_t* h = nullptr;
    EXPECT_EQ(kiln_bridge_fluid_create(&s, &h), KILN_BRIDGE_OK) << kiln_bridge_last_error(h);
    const double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
    const uint64_t counts[3] = {1, 1, 1};
    kiln_bridge_cells_block(h, origin, spacing, counts, nullptr);
    EXPECT_EQ(kiln_bridge_connect(h), KILN_BRIDGE_OK) << kiln_bridge_last_error(h);
    const int scheme = kiln_bridge_scheme(h);
    kiln_bridge_window w;
    int more = 0;
    EXPECT_EQ(kiln_bridge_next_window(h, &w, &more), KILN_BRIDGE_OK);
    kiln_bridge_destroy(h);
    return scheme;
  });
  c.accept({});
  c.finish();
  EXPECT_EQ(fluid.get(), 2);  // parallel, as the file says
}

TEST(CApi, ABadSettingsFileNamesItsLine) {
  TempDir dir;
  {
    std::ofstream(dir.path() / fluid_settings_file_name) << "# x\nendpoint = ipc:///tmp/x.sock\nconnect_timeout_s = soon\n";
  }
  const std::string run_folder = dir.path().string();
  kiln_bridge_fluid_settings s;
  kiln_bridge_fluid_settings_init(&s);
  s.run_folder = run_folder.c_str();
  kiln_bridge_t* h = nullptr;
  EXPECT_EQ(kiln_bridge_fluid_create(&s, &h), KILN_BRIDGE_BAD_SETTINGS);
  EXPECT_NE(std::string(kiln_bridge_last_error(h)).find("kiln-bridge.settings:3: connect_timeout_s = 'soon'"),
            std::string::npos)
      << kiln_bridge_last_error(h);
  kiln_bridge_destroy(h);
}

}  // namespace
}  // namespace kiln::bridge
