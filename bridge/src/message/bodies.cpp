#include "message/bodies.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "message/wire.hpp"

namespace kiln::bridge::wire {

namespace {

// Smallest encodings, used to bound list counts before reserving.
constexpr std::size_t min_spec_bytes = 2 + 1 + 2 + 2;  // name, location, components, unit
constexpr std::size_t min_string_bytes = 2;

void put(Writer& w, const FieldSpec& f) {
  w.str(f.name);
  w.u8(static_cast<std::uint8_t>(f.location));
  w.u16(f.components);
  w.str(f.unit);
}

FieldSpec get_spec(Reader& r) {
  FieldSpec f;
  f.name = r.str();
  const auto loc = r.u8();
  if (loc != 1 && loc != 2) r.fail(fmt::format("field '{}' has location {} (1 = cell, 2 = particle)", f.name, loc));
  f.location = static_cast<Location>(loc);
  f.components = r.u16();
  f.unit = r.str();
  if (f.name.empty()) r.fail("field with an empty name");
  if (f.components == 0) r.fail(fmt::format("field '{}' with 0 components", f.name));
  return f;
}

void put_specs(Writer& w, const std::vector<FieldSpec>& v) {
  w.u16(static_cast<std::uint16_t>(v.size()));
  for (const auto& f : v) put(w, f);
}

std::vector<FieldSpec> get_specs(Reader& r) {
  const auto n = r.count(min_spec_bytes);
  std::vector<FieldSpec> v;
  v.reserve(n);
  for (std::size_t i = 0; i < n; ++i) v.push_back(get_spec(r));
  return v;
}

void put_strings(Writer& w, const std::vector<std::string>& v) {
  w.u16(static_cast<std::uint16_t>(v.size()));
  for (const auto& s : v) w.str(s);
}

std::vector<std::string> get_strings(Reader& r) {
  const auto n = r.count(min_string_bytes);
  std::vector<std::string> v;
  v.reserve(n);
  for (std::size_t i = 0; i < n; ++i) v.push_back(r.str());
  return v;
}

Role get_role(Reader& r) {
  const auto v = r.u8();
  if (v != 1 && v != 2) r.fail(fmt::format("role {} (1 = controller, 2 = fluid)", v));
  return static_cast<Role>(v);
}

// Any code: a later version may add codes (PROTOCOL.md section 8), which are reported by number.
ErrorCode get_code(Reader& r) { return static_cast<ErrorCode>(r.u16()); }

double get_positive(Reader& r, std::string_view name) {
  const double v = r.f64();
  if (!(std::isfinite(v) && v > 0)) r.fail(fmt::format("{} = {} (must be finite and > 0)", name, v));
  return v;
}

}  // namespace

std::vector<std::byte> encode(const Hello& m) {
  Writer w;
  w.u16(m.version_min);
  w.u16(m.version_max);
  w.u8(static_cast<std::uint8_t>(m.role));
  w.str(m.code_name);
  w.str(m.code_version);
  w.str(m.host);
  w.u32(m.pid);
  w.u32(m.max_frame_bytes);
  put_strings(w, m.capabilities);
  put_specs(w, m.writes);
  w.u16(static_cast<std::uint16_t>(m.reads.size()));
  for (const auto& r : m.reads) {
    put(w, r.field);
    w.u8(static_cast<std::uint8_t>(r.need));
  }
  w.u8(static_cast<std::uint8_t>(m.cells.kind));
  w.u64(m.cells.cells);
  if (m.cells.kind == CellSummary::Kind::block) {
    for (double v : m.cells.origin) w.f64(v);
    for (double v : m.cells.spacing) w.f64(v);
    for (auto v : m.cells.counts) w.u64(v);
  }
  return w.take();
}

Hello decode_hello(std::span<const std::byte> body) {
  Reader r(body, "HELLO");
  Hello m;
  m.version_min = r.u16();
  m.version_max = r.u16();
  m.role = get_role(r);
  m.code_name = r.str();
  m.code_version = r.str();
  m.host = r.str();
  m.pid = r.u32();
  m.max_frame_bytes = r.u32();
  m.capabilities = get_strings(r);
  m.writes = get_specs(r);
  const auto n = r.count(min_spec_bytes + 1);
  m.reads.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    FieldRead fr;
    fr.field = get_spec(r);
    const auto need = r.u8();
    if (need > 1) r.fail(fmt::format("field '{}' with need {} (0 = optional, 1 = required)", fr.field.name, need));
    fr.need = static_cast<Need>(need);
    m.reads.push_back(std::move(fr));
  }
  const auto kind = r.u8();
  if (kind != 1 && kind != 2) r.fail(fmt::format("cell layout kind {} (1 = block, 2 = cloud)", kind));
  m.cells.kind = static_cast<CellSummary::Kind>(kind);
  m.cells.cells = r.u64();
  if (m.cells.kind == CellSummary::Kind::block) {
    for (double& v : m.cells.origin) v = r.f64();
    for (double& v : m.cells.spacing) v = r.f64();
    for (auto& v : m.cells.counts) v = r.u64();
  }
  r.finish();
  if (m.version_min > m.version_max) r.fail(fmt::format("version range {}..{} is empty", m.version_min, m.version_max));
  if (m.max_frame_bytes < 4096) r.fail(fmt::format("max_frame_bytes = {} (at least 4096)", m.max_frame_bytes));
  return m;
}

std::optional<VersionRange> peek_hello_versions(std::span<const std::byte> body) noexcept {
  if (body.size() < 4) return std::nullopt;
  VersionRange v{};
  std::memcpy(&v.min, body.data(), 2);
  std::memcpy(&v.max, body.data() + 2, 2);
  return v;
}

std::vector<std::byte> encode(const Welcome& m) {
  Writer w;
  w.u16(m.version);
  w.str(m.code_name);
  w.str(m.code_version);
  w.str(m.host);
  w.u32(m.pid);
  w.u32(m.max_frame_bytes);
  w.u8(static_cast<std::uint8_t>(m.scheme));
  w.f64(m.liveness.heartbeat_s);
  w.f64(m.liveness.peer_timeout_s);
  w.f64(m.liveness.stall_timeout_s);
  put_specs(w, m.controller_writes);
  put_specs(w, m.fluid_writes);
  return w.take();
}

Welcome decode_welcome(std::span<const std::byte> body) {
  Reader r(body, "WELCOME");
  Welcome m;
  m.version = r.u16();
  m.code_name = r.str();
  m.code_version = r.str();
  m.host = r.str();
  m.pid = r.u32();
  m.max_frame_bytes = r.u32();
  const auto scheme = r.u8();
  if (scheme != 1 && scheme != 2) r.fail(fmt::format("scheme {} (1 = serial, 2 = parallel)", scheme));
  m.scheme = static_cast<Scheme>(scheme);
  m.liveness.heartbeat_s = get_positive(r, "heartbeat_s");
  m.liveness.peer_timeout_s = get_positive(r, "peer_timeout_s");
  m.liveness.stall_timeout_s = get_positive(r, "stall_timeout_s");
  m.controller_writes = get_specs(r);
  m.fluid_writes = get_specs(r);
  r.finish();
  if (m.max_frame_bytes < 4096) r.fail(fmt::format("max_frame_bytes = {} (at least 4096)", m.max_frame_bytes));
  return m;
}

std::vector<std::byte> encode(const Reject& m) {
  Writer w;
  w.u16(static_cast<std::uint16_t>(m.code));
  w.str(m.reason);
  w.u16(m.version_min);
  w.u16(m.version_max);
  return w.take();
}

Reject decode_reject(std::span<const std::byte> body) {
  Reader r(body, "REJECT");
  Reject m;
  m.code = get_code(r);
  m.reason = r.str();
  m.version_min = r.u16();
  m.version_max = r.u16();
  // REJECT is frozen across versions: later versions may append, so trailing bytes are allowed.
  return m;
}

std::vector<std::byte> encode(const Abort& m) {
  Writer w;
  w.u8(static_cast<std::uint8_t>(m.origin));
  w.str(m.origin_code);
  w.u16(static_cast<std::uint16_t>(m.code));
  w.str(m.reason);
  return w.take();
}

Abort decode_abort(std::span<const std::byte> body) {
  Reader r(body, "ABORT");
  Abort m;
  m.origin = get_role(r);
  m.origin_code = r.str();
  m.code = get_code(r);
  m.reason = r.str();
  r.finish();
  return m;
}

std::vector<std::byte> encode(const Status& m) {
  Writer w;
  w.u8(static_cast<std::uint8_t>(m.state));
  w.u64(m.window);
  w.f64(m.progress);
  return w.take();
}

Status decode_status(std::span<const std::byte> body) {
  Reader r(body, "STATUS");
  Status m;
  const auto s = r.u8();
  if (s < 1 || s > 4) r.fail(fmt::format("state {} (1..4)", s));
  m.state = static_cast<PeerState>(s);
  m.window = r.u64();
  m.progress = r.f64();
  r.finish();
  if (!(m.progress == -1.0 || (m.progress >= 0.0 && m.progress <= 1.0)))
    r.fail(fmt::format("progress {} (in [0, 1] or -1)", m.progress));
  return m;
}

std::vector<std::byte> encode(const Goodbye& m) {
  Writer w;
  w.u64(m.windows);
  w.str(m.note);
  return w.take();
}

Goodbye decode_goodbye(std::span<const std::byte> body) {
  Reader r(body, "GOODBYE");
  Goodbye m;
  m.windows = r.u64();
  m.note = r.str();
  r.finish();
  return m;
}

std::string_view to_string(PeerState s) noexcept {
  switch (s) {
    case PeerState::handshaking: return "handshaking";
    case PeerState::computing: return "computing";
    case PeerState::waiting: return "waiting";
    case PeerState::finishing: return "finishing";
  }
  return "unknown";
}

std::string_view to_string(Role r) noexcept { return r == Role::controller ? "controller" : "fluid"; }
std::string_view to_string(Scheme s) noexcept { return s == Scheme::serial ? "serial" : "parallel"; }

}  // namespace kiln::bridge::wire
