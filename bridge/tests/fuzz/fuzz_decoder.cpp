#include "fuzz/fuzz_decoder.hpp"

#include <cstring>
#include <span>
#include <vector>

#include "message/bodies.hpp"
#include "message/header.hpp"
#include "message/inbound.hpp"
#include "message/packed.hpp"

namespace kiln::bridge::fuzz {

namespace {

template <class F>
void quietly(F&& f) {
  try {
    f();
  } catch (const BridgeError&) {  // the only acceptable failure
  }
}

wire::CellSummary cells(bool cloud) {
  wire::CellSummary c;
  c.kind = cloud ? wire::CellSummary::Kind::cloud : wire::CellSummary::Kind::block;
  c.cells = cloud ? 3 : 4;
  c.counts[0] = 2;
  c.counts[1] = 2;
  c.counts[2] = 1;
  for (double& s : c.spacing) s = 0.5;
  return c;
}

Schema schema() {
  Schema s;
  s.version = 1;
  s.controller_writes = catalogue_fields({"heat_source", "drag_momentum_explicit"});
  s.fluid_writes = catalogue_fields({"gas_temperature", "gas_velocity"});
  return s;
}

void touch(const wire::InboundEvent& e) {
  if (const auto* f = std::get_if<wire::FieldsReceived>(&e)) {
    for (const auto& field : f->fields) {
      std::vector<double> copy(field.size());
      field.copy_to(copy);
      const auto v = field.values();
      if (!v.empty() && std::memcmp(v.data(), copy.data(), v.size_bytes()) != 0) __builtin_trap();  // join is wrong
    }
  }
  if (const auto* c = std::get_if<wire::CellsReceived>(&e)) (void)cell_count(c->cells);
}

}  // namespace

void decode_everything(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::uint8_t flags = data[0];
  const std::span<const std::byte> rest(reinterpret_cast<const std::byte*>(data + 1), size - 1);

  quietly([&] { (void)wire::decode_hello(rest); });
  quietly([&] { (void)wire::decode_welcome(rest); });
  quietly([&] { (void)wire::decode_reject(rest); });
  quietly([&] { (void)wire::decode_abort(rest); });
  quietly([&] { (void)wire::decode_status(rest); });
  quietly([&] { (void)wire::decode_goodbye(rest); });
  (void)wire::peek_hello_versions(rest);
  (void)wire::peek_prefix(rest);

  const Role side = (flags & 8) ? Role::fluid : Role::controller;
  // bit 4: a version-2 session, where a one-frame message with PACKED set is a packed frame
  const bool packed_session = (flags & 16) != 0;
  const std::uint16_t version_max = packed_session ? 2 : 1;
  wire::Inbound inbound(wire::Inbound::Config{side, schema(), cells(flags & 4), 2});
  std::uint64_t sequence = 2;
  std::size_t pos = 0;
  while (pos < rest.size()) {
    const std::size_t frames = 1 + std::to_integer<std::size_t>(rest[pos++]) % 2;
    std::vector<std::vector<std::byte>> f;
    for (std::size_t i = 0; i < frames && pos + 2 <= rest.size(); ++i) {
      std::uint16_t len = 0;
      std::memcpy(&len, rest.data() + pos, 2);
      pos += 2;
      const std::size_t n = std::min<std::size_t>(len, rest.size() - pos);
      f.emplace_back(rest.begin() + static_cast<std::ptrdiff_t>(pos), rest.begin() + static_cast<std::ptrdiff_t>(pos + n));
      pos += n;
    }
    if (f.empty()) break;
    if (f[0].size() >= wire::header_bytes) {  // optional repairs let the fuzzer get past the cheap checks
      if (flags & 1) std::memcpy(f[0].data() + 8, &sequence, 8);
      if (flags & 2) {
        const auto n = static_cast<std::uint32_t>(f.size() > 1 ? f[1].size() : 0);
        std::memcpy(f[0].data() + 72, &n, 4);
      }
    }
    // One message as the session sees it: decode, then the state machine.
    auto feed = [&](std::span<const std::byte> head, std::optional<std::span<const std::byte>> payload) {
      const auto h = wire::decode_header(head, payload ? std::optional(payload->size()) : std::nullopt, 1 << 16, 1,
                                         version_max);
      if (h.type != wire::MessageType::status) ++sequence;
      // On the controller side a WINDOW stands for "the controller opened this window".
      if (side == Role::controller && h.type == wire::MessageType::window) {
        inbound.sent_window(Window{h.window, h.t, h.dT, 0});
        return;
      }
      if (side == Role::controller && h.type == wire::MessageType::goodbye) inbound.sent_goodbye();
      const auto owned = payload ? wire::Payload::own({payload->begin(), payload->end()}) : wire::Payload{};
      if (auto e = inbound.accept(h, owned)) touch(*e);
    };
    bool stop = false;
    quietly([&] {
      try {
        if (packed_session && f.size() == 1 && wire::is_packed(f[0])) {
          std::vector<std::byte> heads;
          for (const auto& m : wire::unpack(f[0], heads))
            feed(m.header, m.payload.empty() ? std::nullopt : std::optional(m.payload));
        } else {
          feed(f[0], f.size() > 1 ? std::optional(std::span<const std::byte>(f[1])) : std::nullopt);
        }
      } catch (const BridgeError&) {
        stop = true;  // a real side stops at the first violation
        throw;
      }
    });
    if (stop) break;
  }
}

}  // namespace kiln::bridge::fuzz
