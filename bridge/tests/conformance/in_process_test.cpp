// Controller and fluid in one process (two threads): cloud cells end to end, one-way coupling,
// chunk joining, reserved features and API misuse.
#include <gtest/gtest.h>

#include <future>
#include <numeric>

#include "kiln/bridge/controller.hpp"
#include "kiln/bridge/fluid_peer.hpp"
#include "support/error_code.hpp"
#include "kiln/testing/process.hpp"

namespace kiln::bridge {
namespace {

using testing::code_of;
using kiln::testing::TempDir;

ControllerSettings controller_settings(const TempDir& dir) {
  ControllerSettings s{.endpoint = dir.ipc(), .code_name = "in-process-controller", .connect_timeout_s = 10,
                       .liveness = {0.2, 5, 10}, .exit_grace_s = -1, .max_frame_bytes = 4096};
  return s;
}

FluidSettings fluid_settings(const TempDir& dir) {
  return FluidSettings{.endpoint = dir.ipc(), .code_name = "in-process-fluid", .connect_timeout_s = 10, .exit_grace_s = -1,
                       .max_frame_bytes = 4096};
}

CellCloud cloud(std::size_t n) {
  CellCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.centroids.insert(c.centroids.end(), {0.1 * static_cast<double>(i), 1.0, -2.0});
    c.volumes.push_back(1e-6 * static_cast<double>(i + 1));
  }
  return c;
}

TEST(InProcess, CloudCellsAndChunkedFieldsArriveExactly) {
  TempDir dir;
  Controller c(controller_settings(dir));
  constexpr std::size_t n = 1000;  // 24 kB of centroids, 24 kB per velocity field: many 4 KiB chunks
  auto fluid = std::async(std::launch::async, [&] {
    FluidPeer f(fluid_settings(dir));
    f.connect({catalogue_fields({"gas_velocity"}), catalogue_reads({"drag_momentum_explicit"})}, cloud(n));
    while (auto w = f.next_window()) {
      Outbox out = f.outbox();
      auto u = out["gas_velocity"];
      std::iota(u.begin(), u.end(), static_cast<double>(w->index));
      f.send(std::move(out));
      const Fields in = f.receive();
      std::vector<double> copy(in["drag_momentum_explicit"].size());
      in["drag_momentum_explicit"].copy_to(copy);
      const auto joined = in["drag_momentum_explicit"].values();
      if (!std::equal(copy.begin(), copy.end(), joined.begin()) || joined[5] != 5.0 * static_cast<double>(w->index))
        return false;
    }
    return true;
  });
  c.accept({catalogue_fields({"drag_momentum_explicit"}), catalogue_reads({"gas_velocity"})});
  EXPECT_EQ(std::get<CellCloud>(c.cells()), cloud(n));
  for (std::uint64_t k = 0; k < 3; ++k) {
    c.begin_window({k, 0.1 * static_cast<double>(k), 0.1, 0});
    const Fields gas = c.receive();
    const auto& u = gas["gas_velocity"];
    EXPECT_EQ(u.items(), n);
    EXPECT_GT(u.chunks().size(), 1u);  // chunked at 4 KiB
    EXPECT_EQ(u[3 * n - 1], static_cast<double>(k) + 3.0 * n - 1.0);
    Outbox out = c.outbox();
    auto d = out["drag_momentum_explicit"];
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = static_cast<double>(i * k);
    c.send(std::move(out));
  }
  c.finish();
  EXPECT_TRUE(fluid.get());
}

TEST(InProcess, OneWayCouplingExchangesNothingBack) {
  TempDir dir;
  Controller c(controller_settings(dir));
  auto fluid = std::async(std::launch::async, [&] {
    FluidPeer f(fluid_settings(dir));
    f.connect({catalogue_fields({"gas_velocity"}), {}}, make_block({0, 0, 0}, {1, 1, 1}, {4, 1, 1}));
    int windows = 0;
    while (f.next_window()) {
      Outbox out = f.outbox();
      f.send(std::move(out));
      if (f.receive().size() != 0) return -1;  // the particles write nothing the fluid reads
      ++windows;
    }
    return windows;
  });
  c.accept({catalogue_fields({"heat_source"}), catalogue_reads({"gas_velocity"})});  // heat_source: read by nobody
  EXPECT_TRUE(c.schema().controller_writes.empty());
  for (std::uint64_t k = 0; k < 2; ++k) {
    c.begin_window({k, 0.0 + static_cast<double>(k), 1.0, 0});
    EXPECT_EQ(c.receive()["gas_velocity"].size(), 12u);
    c.send(c.outbox());
  }
  c.finish();
  EXPECT_EQ(fluid.get(), 2);
}

// A continued run opens its first window at the index it stopped at (PROTOCOL.md section 7): both
// peers take it, and GOODBYE counts on from there.
TEST(InProcess, FirstWindowMayHaveAnyIndex) {
  TempDir dir;
  Controller c(controller_settings(dir));
  auto fluid = std::async(std::launch::async, [&] {
    FluidPeer f(fluid_settings(dir));
    f.connect({catalogue_fields({"gas_velocity"}), {}}, make_block({0, 0, 0}, {1, 1, 1}, {2, 1, 1}));
    std::vector<std::uint64_t> seen;
    while (auto w = f.next_window()) {
      seen.push_back(w->index);
      f.send(f.outbox());
      (void)f.receive();
    }
    return seen;
  });
  c.accept({{}, catalogue_reads({"gas_velocity"})});
  for (std::uint64_t k = 17; k < 20; ++k) {
    c.begin_window({k, static_cast<double>(k), 1.0, 0});
    (void)c.receive();
    c.send(c.outbox());
  }
  c.finish();
  EXPECT_EQ(fluid.get(), (std::vector<std::uint64_t>{17, 18, 19}));
}

TEST(InProcess, ParticleLocatedFieldsAreReservedInVersion1) {
  TempDir dir;
  Controller c(controller_settings(dir));
  auto fluid = std::async(std::launch::async, [&] {
    FluidPeer f(fluid_settings(dir));
    FieldSpec per_particle{"particle_temperature", Location::particle, 1, "K"};
    return code_of([&] { f.connect({{}, {{per_particle, Need::required}}}, make_block({0, 0, 0}, {1, 1, 1}, {1, 1, 1})); });
  });
  FieldSpec per_particle{"particle_temperature", Location::particle, 1, "K"};
  EXPECT_EQ(code_of([&] { c.accept({{per_particle}, {}}); }), ErrorCode::unsupported);
  EXPECT_EQ(fluid.get(), ErrorCode::unsupported);
}

TEST(InProcess, MisuseIsALogicErrorNotAHang) {
  TempDir dir;
  Controller c(controller_settings(dir));
  EXPECT_THROW(c.begin_window({0, 0, 1, 0}), std::logic_error);  // before accept
  auto fluid = std::async(std::launch::async, [&] {
    FluidPeer f(fluid_settings(dir));
    f.connect({catalogue_fields({"gas_temperature"}), catalogue_reads({"heat_source"})},
              make_block({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
    while (auto w = f.next_window()) {
      Outbox gas = f.outbox();
      std::ranges::fill(gas["gas_temperature"], 300.0);  // zeros are no gas temperature (bad_value)
      f.send(std::move(gas));
      (void)f.receive();
    }
  });
  c.accept({catalogue_fields({"heat_source"}), catalogue_reads({"gas_temperature"})});
  EXPECT_THROW(c.begin_window({0, 0, 0.0, 0}), std::invalid_argument);  // dT must be > 0
  c.begin_window({0, 0, 1, 0});
  EXPECT_THROW(c.begin_window({1, 1, 1, 0}), std::logic_error);  // window 0 still needs send and receive
  Outbox out = c.outbox();
  EXPECT_THROW((void)out["gas_temperature"], std::out_of_range);       // not a field this side writes
  EXPECT_THROW(out.set("heat_source", std::vector<double>(7)), std::invalid_argument);  // 8 cells
  (void)c.receive();
  c.send(std::move(out));
  EXPECT_THROW(c.send(c.outbox()), std::logic_error);  // twice in one window
  EXPECT_THROW(c.begin_window({5, 1, 1, 0}), std::invalid_argument);  // windows advance by one
  c.finish();
  fluid.get();
}

}  // namespace
}  // namespace kiln::bridge
