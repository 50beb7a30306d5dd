#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <numeric>

#include "message/inbound.hpp"
#include "support/error_code.hpp"

namespace kiln::bridge::wire {
namespace {

using testing::code_of;

// A controller that receives from a fluid with a 2 x 3 x 1 block and one scalar and one vector field.
struct ControllerSide {
  Schema schema{1, Scheme::serial, catalogue_fields({"heat_source"}),
                catalogue_fields({"gas_temperature", "gas_velocity"}), {}};
  CellSummary cells = [] {
    CellSummary c;
    c.kind = CellSummary::Kind::block;
    c.cells = 6;
    c.counts[0] = 2;
    c.counts[1] = 3;
    c.counts[2] = 1;
    c.spacing[0] = c.spacing[1] = c.spacing[2] = 0.1;
    return c;
  }();
  Inbound in{Inbound::Config{Role::controller, schema, cells, 2}};
  std::uint64_t seq = 2;

  std::optional<InboundEvent> feed(Header h, std::span<const std::byte> payload = {}) {
    h.sequence = seq++;
    h.payload_bytes = static_cast<std::uint32_t>(payload.size());
    auto owned = Payload::own(std::vector<std::byte>(payload.begin(), payload.end()));
    return in.accept(h, owned);
  }
  std::optional<InboundEvent> send_cells() {
    std::vector<std::byte> mask(6, std::byte{0});
    mask[4] = std::byte{1};
    Header h;
    h.type = MessageType::cells;
    h.total = 6;
    h.chunk_count = 1;
    return feed(h, mask);
  }
};

std::vector<std::byte> bytes_of(const std::vector<double>& v) {
  std::vector<std::byte> b(v.size() * sizeof(double));
  std::memcpy(b.data(), v.data(), b.size());
  return b;
}

Header field_chunk(std::uint32_t field, std::uint64_t total, std::uint64_t offset, std::uint32_t index, std::uint32_t count) {
  Header h;
  h.type = MessageType::field;
  h.window = 0;
  h.t = 0.0;
  h.dT = 0.5;
  h.array = field;
  h.total = total;
  h.offset = offset;
  h.chunk_index = index;
  h.chunk_count = count;
  return h;
}

TEST(Inbound, AssemblesCellsAndChunkedFieldsInSchemaOrder) {
  ControllerSide c;
  auto cells = c.send_cells();
  ASSERT_TRUE(cells && std::holds_alternative<CellsReceived>(*cells));
  const auto& block = std::get<CartesianBlock>(std::get<CellsReceived>(*cells).cells);
  EXPECT_EQ(block.solid, (std::vector<std::uint8_t>{0, 0, 0, 0, 1, 0}));

  c.in.sent_window(Window{0, 0.0, 0.5, 0});
  const std::vector<double> temperature{300, 301, 302, 303, 304, 305};
  EXPECT_FALSE(c.feed(field_chunk(0, 6, 0, 0, 1), bytes_of(temperature)));
  std::vector<double> velocity(18);
  std::iota(velocity.begin(), velocity.end(), 0.0);
  const auto vb = bytes_of(velocity);
  EXPECT_FALSE(c.feed(field_chunk(1, 18, 0, 0, 2), std::span(vb).first(10 * 8)));
  auto done = c.feed(field_chunk(1, 18, 10, 1, 2), std::span(vb).subspan(10 * 8));
  ASSERT_TRUE(done && std::holds_alternative<FieldsReceived>(*done));
  const auto& fields = std::get<FieldsReceived>(*done).fields;
  EXPECT_EQ(fields.window().index, 0u);
  const auto t = fields["gas_temperature"].values();
  EXPECT_EQ(std::vector<double>(t.begin(), t.end()), temperature);
  const auto v = fields["gas_velocity"].values();  // joined from two chunks
  EXPECT_EQ(std::vector<double>(v.begin(), v.end()), velocity);
  EXPECT_EQ(fields["gas_velocity"].items(), 6u);
}

TEST(Inbound, ANonFiniteOrImpossibleValueIsABadValueNamingFieldCellAndValue) {
  // issue 13 item 2: NaN, inf and impossible gas states are refused where they arrive.
  auto refused = [](std::uint32_t field, std::vector<double> values) -> std::string {
    ControllerSide c;
    c.send_cells();
    c.in.sent_window(Window{0, 0.0, 0.5, 0});
    if (field == 1) c.feed(field_chunk(0, 6, 0, 0, 1), bytes_of({300, 301, 302, 303, 304, 305}));
    try {
      c.feed(field_chunk(field, values.size(), 0, 0, 1), bytes_of(values));
    } catch (const BridgeError& e) {
      EXPECT_EQ(e.code(), ErrorCode::bad_value);
      return e.cause();
    }
    return "accepted";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string T = refused(0, {300, 301, 302, nan, 304, 305});
  EXPECT_NE(T.find("gas_temperature = nan at cell 3 (i = 1, j = 1, k = 0) in window 0"), std::string::npos) << T;
  EXPECT_NE(T.find("[50, 10000] K"), std::string::npos) << T;
  EXPECT_NE(refused(0, {300, 301, 302, 303, 1e5, 305}).find("gas_temperature = 100000 at cell 4"), std::string::npos);
  EXPECT_NE(refused(0, {300, -50, 302, 303, 304, 305}).find("gas_temperature = -50 at cell 1"), std::string::npos);
  std::vector<double> u(18, 1.0);
  u[3 * 5 + 1] = 1e200;
  const std::string U = refused(1, u);
  EXPECT_NE(U.find("gas_velocity[y] = 1e+200 at cell 5 (i = 1, j = 2, k = 0)"), std::string::npos) << U;
  u[3 * 5 + 1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(refused(1, u).find("gas_velocity[y] = inf"), std::string::npos);
}

TEST(Inbound, WrongLengthsOffsetsAndOrderAreBadArrays) {
  const std::vector<double> five(5, 1.0), six(6, 1.0);
  {
    ControllerSide c;
    c.send_cells();
    c.in.sent_window(Window{0, 0.0, 0.5, 0});
    EXPECT_EQ(code_of([&] { c.feed(field_chunk(0, 5, 0, 0, 1), bytes_of(five)); }), ErrorCode::bad_array);
  }
  {
    ControllerSide c;  // announced 6 values, carries 5
    c.send_cells();
    c.in.sent_window(Window{0, 0.0, 0.5, 0});
    EXPECT_EQ(code_of([&] { c.feed(field_chunk(0, 6, 0, 0, 1), bytes_of(five)); }), ErrorCode::bad_array);
  }
  {
    ControllerSide c;  // second field first
    c.send_cells();
    c.in.sent_window(Window{0, 0.0, 0.5, 0});
    EXPECT_EQ(code_of([&] { c.feed(field_chunk(1, 18, 0, 0, 1), bytes_of(six)); }), ErrorCode::bad_array);
  }
  {
    ControllerSide c;  // chunk 1 before chunk 0
    c.send_cells();
    c.in.sent_window(Window{0, 0.0, 0.5, 0});
    EXPECT_EQ(code_of([&] { c.feed(field_chunk(0, 6, 3, 1, 2), bytes_of(std::vector<double>(3))); }), ErrorCode::bad_array);
  }
  {
    ControllerSide c;  // wrong window
    c.send_cells();
    c.in.sent_window(Window{0, 0.0, 0.5, 0});
    auto h = field_chunk(0, 6, 0, 0, 1);
    h.window = 1;
    EXPECT_EQ(code_of([&] { c.feed(h, bytes_of(six)); }), ErrorCode::bad_array);
  }
}

TEST(Inbound, StateMachineAndSequenceNumbers) {
  {
    ControllerSide c;  // FIELD before the cells
    EXPECT_EQ(code_of([&] { c.feed(field_chunk(0, 6, 0, 0, 1), bytes_of(std::vector<double>(6))); }),
              ErrorCode::unexpected_message);
  }
  {
    ControllerSide c;  // GOODBYE before the controller's
    c.send_cells();
    Header h;
    h.type = MessageType::goodbye;
    EXPECT_EQ(code_of([&] { c.feed(h); }), ErrorCode::unexpected_message);
  }
  {
    ControllerSide c;  // a gap in the sequence numbers
    c.seq = 3;
    EXPECT_EQ(code_of([&] { c.send_cells(); }), ErrorCode::malformed_message);
  }
  {
    // A fluid sees windows 0 then 2.
    Schema s{1, Scheme::serial, {}, {}, {}};
    CellSummary cells;
    cells.cells = 1;
    Inbound in{Inbound::Config{Role::fluid, s, cells, 2}};
    Header w;
    w.type = MessageType::window;
    w.dT = 1;
    w.sequence = 2;
    EXPECT_TRUE(in.accept(w, {}));
    w.window = 2;
    w.sequence = 3;
    EXPECT_EQ(code_of([&] { in.accept(w, {}); }), ErrorCode::unexpected_message);
  }
}

TEST(Inbound, CellValidation) {
  auto block = make_block({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  EXPECT_NO_THROW(validate_cells(block, 100));
  EXPECT_EQ(code_of([&] { validate_cells(block, 7); }), ErrorCode::bad_cells);
  block.solid[3] = 2;
  EXPECT_EQ(code_of([&] { validate_cells(block, 100); }), ErrorCode::bad_cells);
  CellCloud cloud{{0, 0, 0, 1, 1, 1}, {1.0, -1.0}};
  EXPECT_EQ(code_of([&] { validate_cells(cloud, 100); }), ErrorCode::bad_cells);
  CellSummary huge;
  huge.counts[0] = huge.counts[1] = huge.counts[2] = std::uint64_t{1} << 30;
  huge.cells = 1;
  huge.spacing[0] = huge.spacing[1] = huge.spacing[2] = 1;
  EXPECT_EQ(code_of([&] { validate_summary(huge, std::uint64_t{1} << 31); }), ErrorCode::bad_cells);
}

}  // namespace
}  // namespace kiln::bridge::wire
