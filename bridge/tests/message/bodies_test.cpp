#include <gtest/gtest.h>

#include "message/bodies.hpp"
#include "message/wire.hpp"

namespace kiln::bridge::wire {
namespace {

TEST(Bodies, HelloRoundTripsWithFieldsAndBlock) {
  Hello h;
  h.version_min = 1;
  h.version_max = 3;
  h.code_name = "toy";
  h.code_version = "0.1";
  h.host = "box";
  h.pid = 42;
  h.max_frame_bytes = 1 << 20;
  h.capabilities = {"status", "scheme:serial"};
  h.writes = catalogue_fields({"gas_velocity", "gas_temperature"});
  h.reads = catalogue_reads({"heat_source"});
  h.reads.push_back({catalogue_field("vapour_source"), Need::optional});
  h.cells.kind = CellSummary::Kind::block;
  h.cells.cells = 24;
  h.cells.counts[0] = 2;
  h.cells.counts[1] = 3;
  h.cells.counts[2] = 4;
  h.cells.spacing[0] = 0.5;
  const Hello d = decode_hello(encode(h));
  EXPECT_EQ(d.version_max, 3);
  EXPECT_EQ(d.code_name, "toy");
  EXPECT_EQ(d.pid, 42u);
  EXPECT_EQ(d.capabilities, h.capabilities);
  EXPECT_EQ(d.writes, h.writes);
  EXPECT_EQ(d.reads, h.reads);
  EXPECT_EQ(d.cells.counts[2], 4u);
  EXPECT_EQ(d.cells.spacing[0], 0.5);
}

TEST(Bodies, EveryTruncationOfAHelloIsRejectedCleanly) {
  Hello h;
  h.max_frame_bytes = 1 << 20;
  h.code_name = "x";
  h.writes = catalogue_fields({"gas_velocity"});
  h.cells.kind = CellSummary::Kind::cloud;
  h.cells.cells = 5;
  const auto bytes = encode(h);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      (void)decode_hello(std::span<const std::byte>(bytes).first(n));
      ADD_FAILURE() << "decoded a HELLO cut at " << n << " of " << bytes.size() << " bytes";
    } catch (const BridgeError& e) {
      EXPECT_EQ(e.code(), ErrorCode::malformed_message);
    }
  }
  auto longer = bytes;
  longer.push_back(std::byte{0});
  EXPECT_THROW((void)decode_hello(longer), BridgeError);
}

TEST(Bodies, ListCountsAreCheckedBeforeAnythingIsReserved) {
  // A HELLO whose capability count says 65535 but carries no strings: must fail, not allocate.
  Writer w;
  w.u16(1);
  w.u16(1);
  w.u8(2);
  w.str("x");
  w.str("");
  w.str("");
  w.u32(1);
  w.u32(1 << 20);
  w.u16(0xffff);
  EXPECT_THROW((void)decode_hello(w.take()), BridgeError);
}

TEST(Bodies, WelcomeRejectAbortStatusGoodbyeRoundTrip) {
  Welcome w;
  w.version = 1;
  w.code_name = "kiln-particles";
  w.max_frame_bytes = 4096;
  w.scheme = Scheme::parallel;
  w.liveness = {0.5, 3.0, 7.0};
  w.controller_writes = catalogue_fields({"heat_source"});
  w.fluid_writes = catalogue_fields({"gas_temperature"});
  const auto dw = decode_welcome(encode(w));
  EXPECT_EQ(dw.scheme, Scheme::parallel);
  EXPECT_EQ(dw.liveness.stall_timeout_s, 7.0);
  EXPECT_EQ(dw.fluid_writes, w.fluid_writes);

  const auto dr = decode_reject(encode(Reject{ErrorCode::duplicate_role, "taken", 1, 2}));
  EXPECT_EQ(dr.code, ErrorCode::duplicate_role);
  EXPECT_EQ(dr.reason, "taken");
  EXPECT_EQ(dr.version_max, 2);

  const auto da = decode_abort(encode(Abort{Role::fluid, "toy", ErrorCode::local_failure, "diverged"}));
  EXPECT_EQ(da.origin, Role::fluid);
  EXPECT_EQ(da.reason, "diverged");

  const auto ds = decode_status(encode(Status{PeerState::waiting, 9, 0.5}));
  EXPECT_EQ(ds.window, 9u);
  EXPECT_EQ(ds.progress, 0.5);
  EXPECT_THROW((void)decode_status(encode(Status{PeerState::waiting, 9, 2.0})), BridgeError);

  const auto dg = decode_goodbye(encode(Goodbye{12, "done"}));
  EXPECT_EQ(dg.windows, 12u);
}

}  // namespace
}  // namespace kiln::bridge::wire
