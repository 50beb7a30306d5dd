// The replay peer: plays one recorded role against a live program (kiln/bridge/trace.hpp).
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "connection/link.hpp"
#include "log/log.hpp"
#include "kiln/bridge/trace.hpp"
#include "message/bodies.hpp"
#include "message/header.hpp"

namespace kiln::bridge {

namespace {

using detail::Clock;

struct Step {
  std::size_t number = 0;  // position in the recording, for messages
  Role sender = Role::fluid;
  wire::Header header;
  std::vector<std::byte> payload;
};

Role other(Role r) { return r == Role::controller ? Role::fluid : Role::controller; }

std::string name_of(const Step& s, const std::vector<FieldSpec>& to_fluid, const std::vector<FieldSpec>& to_controller) {
  const auto& h = s.header;
  std::string what = fmt::format("message {} of the recording ({} from the {}", s.number, wire::to_string(h.type),
                                 s.sender == Role::controller ? "controller" : "fluid");
  if (h.type == wire::MessageType::window || h.type == wire::MessageType::field) what += fmt::format(", window {}", h.window);
  if (h.type == wire::MessageType::field) {
    const auto& list = s.sender == Role::controller ? to_fluid : to_controller;
    what += fmt::format(", field {} '{}', chunk {} of {}", h.array, h.array < list.size() ? list[h.array].name : "?",
                        h.chunk_index + 1, h.chunk_count);
  }
  return what + ")";
}

/// The first header field that differs, or "". HELLO and WELCOME are compared by content (their
/// size changes with the code name), so their payload size is not compared here.
std::string header_difference(const wire::Header& a, wire::Header b) {
  if (a.type == wire::MessageType::hello || a.type == wire::MessageType::welcome) b.payload_bytes = a.payload_bytes;
  auto d = [](std::string_view n, auto x, auto y) { return x == y ? std::string() : fmt::format("{} {} instead of {}", n, y, x); };
  for (const auto& s : {d("type", wire::to_string(a.type), wire::to_string(b.type)), d("sequence", a.sequence, b.sequence),
                        d("window", a.window, b.window), d("iteration", a.iteration, b.iteration),
                        d("array", a.array, b.array), d("t", a.t, b.t), d("dT", a.dT, b.dT), d("total", a.total, b.total),
                        d("offset", a.offset, b.offset), d("chunk index", a.chunk_index, b.chunk_index),
                        d("chunk count", a.chunk_count, b.chunk_count), d("payload bytes", a.payload_bytes, b.payload_bytes)})
    if (!s.empty()) return s;
  return "";
}

std::string hello_difference(std::span<const std::byte> a, std::span<const std::byte> b) {
  const auto x = wire::decode_hello(a), y = wire::decode_hello(b);
  if (x.version_min != y.version_min || x.version_max != y.version_max) return "protocol versions differ";
  if (x.capabilities != y.capabilities) return "capabilities differ";
  if (x.writes != y.writes) return "the fields it writes differ";
  if (x.reads != y.reads) return "the fields it reads differ";
  if (x.max_frame_bytes != y.max_frame_bytes) return "max_frame_bytes differs";
  const auto& c = x.cells;
  const auto& e = y.cells;
  if (c.kind != e.kind || c.cells != e.cells || std::memcmp(c.origin, e.origin, sizeof c.origin) != 0 ||
      std::memcmp(c.spacing, e.spacing, sizeof c.spacing) != 0 || std::memcmp(c.counts, e.counts, sizeof c.counts) != 0)
    return "the cell layout differs";
  return "";
}

std::string welcome_difference(std::span<const std::byte> a, std::span<const std::byte> b) {
  const auto x = wire::decode_welcome(a), y = wire::decode_welcome(b);
  if (x.version != y.version || x.scheme != y.scheme) return "version or scheme differs";
  if (x.controller_writes != y.controller_writes || x.fluid_writes != y.fluid_writes) return "the negotiated fields differ";
  if (x.max_frame_bytes != y.max_frame_bytes) return "max_frame_bytes differs";
  if (x.liveness.heartbeat_s != y.liveness.heartbeat_s || x.liveness.peer_timeout_s != y.liveness.peer_timeout_s ||
      x.liveness.stall_timeout_s != y.liveness.stall_timeout_s)
    return "the timeouts differ";
  return "";
}

std::string payload_difference(const wire::Header& h, std::span<const std::byte> a, std::span<const std::byte> b,
                               std::uint16_t components) {
  switch (h.type) {
    case wire::MessageType::hello: return hello_difference(a, b);
    case wire::MessageType::welcome: return welcome_difference(a, b);
    case wire::MessageType::abort: return wire::decode_abort(a).code == wire::decode_abort(b).code ? "" : "ABORT code differs";
    case wire::MessageType::goodbye:
      return wire::decode_goodbye(a).windows == wire::decode_goodbye(b).windows ? "" : "GOODBYE window count differs";
    case wire::MessageType::field: {
      for (std::size_t i = 0; i + 8 <= a.size() && i + 8 <= b.size(); i += 8)
        if (std::memcmp(a.data() + i, b.data() + i, 8) != 0) {
          double x, y;
          std::memcpy(&x, a.data() + i, 8);
          std::memcpy(&y, b.data() + i, 8);
          const std::size_t v = h.offset + i / 8;
          return fmt::format("value {} of the array (cell {}, component {}) is {} instead of {}", v, v / components,
                             v % components, y, x);
        }
      return a.size() == b.size() ? "" : "payload sizes differ";
    }
    default:
      return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size()) == 0) ? "" : "payload bytes differ";
  }
}

std::vector<Step> steps_of(const std::filesystem::path& file, Role recorded_by, const LogSink& log) {
  std::vector<Step> steps;
  const auto records = read_trace(file);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    const auto prefix = wire::peek_prefix(r.header);
    if (!r.session_peer || !prefix || prefix->type == static_cast<std::uint16_t>(wire::MessageType::status)) continue;
    try {
      Step s;
      s.number = i;
      s.sender = r.sent_by_recorder ? recorded_by : other(recorded_by);
      s.header = wire::decode_header(r.header, r.payload.empty() ? std::nullopt : std::optional(r.payload.size()),
                                     std::size_t{1} << 30, 0, 0xffff);
      s.payload = r.payload;
      steps.push_back(std::move(s));
    } catch (const BridgeError& e) {
      detail::log(log, LogLevel::warn, "replay: skipping recorded message {} that does not decode: {}", i, e.cause());
    }
  }
  if (steps.size() < 2 || steps[0].header.type != wire::MessageType::hello)
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("trace '{}' does not start with a handshake", file.string()));
  return steps;
}

wire::Payload own(const std::vector<std::byte>& v) { return wire::Payload::own(v); }

}  // namespace

ReplayReport replay(const ReplaySettings& s) {
  const TraceInfo info = read_trace_info(s.trace);
  const auto steps = steps_of(s.trace, info.recorded_by, s.log);
  std::vector<FieldSpec> to_fluid, to_controller;
  for (const auto& st : steps)
    if (st.header.type == wire::MessageType::welcome) {
      const auto w = wire::decode_welcome(st.payload);
      to_fluid = w.controller_writes;
      to_controller = w.fluid_writes;
    }
  const Role tested = other(s.play);
  const std::string who = fmt::format("the live {}", tested == Role::controller ? "controller" : "fluid");

  detail::LinkSettings ls;
  ls.role = s.play;
  ls.endpoint = s.endpoint;
  ls.code_name = "kiln-bridge-replay";
  ls.max_frame_bytes = std::size_t{1} << 30;
  ls.liveness = s.liveness;
  ls.exit_grace_s = s.exit_grace_s;
  ls.log = s.log;
  detail::Link link(ls);
  ReplayReport report;

  auto fail = [&](ErrorCode code, const std::string& cause) {
    const BridgeError e(code, who, cause);
    link.fail(e, true);
    link.flush(Clock::now() + std::chrono::seconds(1));
    link.close();
    throw e;
  };
  auto expect = [&](const Step& want) -> std::string {
    const auto deadline = detail::deadline_in(s.timeout_s);
    std::optional<detail::LinkEvent> e;
    try {
      e = link.next(deadline);
    } catch (const BridgeError& err) {
      if (err.code() == ErrorCode::peer_aborted && want.header.type == wire::MessageType::abort) return "";
      link.close();
      throw;
    }
    if (!e) fail(ErrorCode::stall_timeout, fmt::format("no message within {} s where the recording has {}", s.timeout_s, name_of(want, to_fluid, to_controller)));
    auto& raw = std::get<detail::RawFrames>(*e);
    const auto& frames = raw.frames;
    wire::Header got;
    try {
      got = wire::decode_header(frames[0].bytes, frames.size() > 1 ? std::optional(frames[1].size()) : std::nullopt,
                                std::size_t{1} << 30, 0, 0xffff);
    } catch (const BridgeError& err) {
      fail(ErrorCode::trace_mismatch, fmt::format("an undecodable message ({}) where the recording has {}", err.cause(),
                                                  name_of(want, to_fluid, to_controller)));
    }
    auto diff = header_difference(want.header, got);
    const auto& list = want.sender == Role::controller ? to_fluid : to_controller;
    const std::uint16_t components = want.header.array < list.size() ? list[want.header.array].components : 1;
    if (diff.empty())
      diff = payload_difference(want.header, want.payload,
                                frames.size() > 1 ? frames[1].bytes : std::span<const std::byte>(), components);
    if (!diff.empty())
      fail(ErrorCode::trace_mismatch, fmt::format("differs from {}: {}", name_of(want, to_fluid, to_controller), diff));
    ++report.compared;
    return raw.routing_id;
  };

  std::size_t i = 0;
  if (s.play == Role::controller) {
    const std::string rid = expect(steps[0]);  // the live fluid's HELLO
    const auto hello = wire::decode_hello(steps[0].payload);
    const Step& answer = steps[1];
    if (answer.header.type != wire::MessageType::welcome) {
      link.send_to(rid, answer.header, own(answer.payload));
      link.flush(Clock::now() + std::chrono::seconds(1));
      link.close();
      return report;
    }
    link.adopt(rid, PeerInfo{Role::fluid, hello.code_name, hello.code_version, hello.host, hello.pid}, std::nullopt,
               s.liveness, wire::decode_welcome(answer.payload).version, answer.header, own(answer.payload));
    ++report.sent;
  } else {
    link.send(steps[0].header, own(steps[0].payload));
    ++report.sent;
    expect(steps[1]);
    if (steps[1].header.type != wire::MessageType::welcome) {
      link.close();
      return report;
    }
    const auto w = wire::decode_welcome(steps[1].payload);
    link.adopt("", PeerInfo{Role::controller, w.code_name, w.code_version, w.host, w.pid}, std::nullopt, s.liveness,
               w.version);
  }
  for (i = 2; i < steps.size(); ++i) {
    const Step& st = steps[i];
    if (st.header.type == wire::MessageType::window) ++report.windows;
    if (st.header.type == wire::MessageType::goodbye) link.closing();
    if (st.sender == s.play) {
      link.send(st.header, own(st.payload));
      ++report.sent;
      if (st.header.type == wire::MessageType::abort) break;
    } else {
      expect(st);
      if (st.header.type == wire::MessageType::abort) break;
    }
  }
  link.closing();
  link.flush(Clock::now() + std::chrono::seconds(1));
  link.close();
  return report;
}

}  // namespace kiln::bridge
