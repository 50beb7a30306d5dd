#include "kiln/bridge/fluid_peer.hpp"
#include "log/log.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <zmq.h>

#include "message/bodies.hpp"
#include "message/schema.hpp"
#include "session/local_host.hpp"
#include "session/session_core.hpp"

namespace kiln::bridge {

using detail::Clock;

namespace {

/// "tcp://host:*": the port the controller got, from its endpoint file, waiting up to connect_timeout_s
/// for the file (PROTOCOL.md section 1). Any other endpoint as it is.
std::string resolved_endpoint(const FluidSettings& s) {
  if (!s.endpoint.starts_with("tcp://") || !s.endpoint.ends_with(":*")) return s.endpoint;
  if (s.endpoint_file.empty())
    throw BridgeError(ErrorCode::bad_settings, "",
                      fmt::format("'{}': a fluid needs the port the controller got; it reads it from the controller's "
                                  "endpoint file (FluidSettings::endpoint_file), or give the port",
                                  s.endpoint));
  const auto deadline = detail::deadline_in(s.connect_timeout_s);
  for (;;) {
    std::ifstream in(s.endpoint_file);
    std::string line;
    if (in && std::getline(in, line) && line.starts_with("tcp://") && line.rfind(':') != std::string::npos) {
      const std::string port = line.substr(line.rfind(':') + 1);
      const std::string endpoint = s.endpoint.substr(0, s.endpoint.size() - 1) + port;
      detail::log(s.log, LogLevel::info, "bridge: the controller listens on {} (read from {}); connecting to {}", line, s.endpoint_file.string(),
                   endpoint);
      return endpoint;
    }
    if (detail::Clock::now() >= deadline)
      throw BridgeError(ErrorCode::connect_timeout, "",
                        fmt::format("'{}' has no port, and no controller wrote the one it got to '{}' within {} s; is "
                                    "the controller (kiln-particles) running with this endpoint and run folder?",
                                    s.endpoint, s.endpoint_file.string(), s.connect_timeout_s));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

detail::LinkSettings link_settings(const FluidSettings& s) {
  if (!(s.connect_timeout_s > 0)) throw BridgeError(ErrorCode::bad_settings, "", "connect_timeout_s must be > 0");
  if (!(s.progress_timeout_s > 0)) throw BridgeError(ErrorCode::bad_settings, "", "progress_timeout_s must be > 0");
  if (s.max_frame_bytes < 4096 || s.max_frame_bytes > (std::size_t{1} << 30))
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("max_frame_bytes = {} (4 KiB .. 1 GiB)", s.max_frame_bytes));
  if (s.schemes.empty()) throw BridgeError(ErrorCode::bad_settings, "", "the fluid offers no coupling scheme");
  detail::LinkSettings l;
  l.role = Role::fluid;
  l.endpoint = resolved_endpoint(s);
  l.code_name = s.code_name;
  l.max_frame_bytes = s.max_frame_bytes;
  l.exit_grace_s = s.exit_grace_s;
  l.liveness = s.liveness;
  l.curve = s.curve;
  l.curve_server_key = s.curve_server_key;
  l.insecure = s.insecure;
  l.trace = s.trace;
  l.tune_malloc = s.tune_malloc;
  l.log = s.log;
  l.trace_opener = s.trace_opener;
  l.version_min = s.version_min;
  l.version_max = s.version_max;
  if (s.curve_server_key.size() && !s.curve) {
    // A client without keys of its own gets a fresh pair (accepted when the controller allows any key).
    std::array<char, 41> pub{}, sec{};
    if (zmq_curve_keypair(pub.data(), sec.data()) != 0) throw BridgeError(ErrorCode::bad_settings, "", "CURVE is not available in this libzmq");
    l.curve = CurveKeyPair{pub.data(), sec.data()};
  }
  return l;
}

/// A copy of the bytes of a vector, owned by the payload.
template <class T>
wire::Payload payload_copy(const std::vector<T>& v) {
  std::vector<std::byte> b(v.size() * sizeof(T));
  if (!b.empty()) std::memcpy(b.data(), v.data(), b.size());
  return wire::Payload::own(std::move(b));
}

}  // namespace

struct FluidPeer::Impl {
  FluidSettings settings;
  detail::SessionCore core;
  explicit Impl(FluidSettings s) : settings(std::move(s)), core(Role::fluid, link_settings(settings)) {
    core.progress_timeout_s = settings.progress_timeout_s;
  }

  void check_welcome(const wire::Welcome& w, const FieldOffer& offer, const std::string& who) {
    auto fail = [&](ErrorCode code, const std::string& why) { core.fail(code, why); };
    if (w.version < settings.version_min || w.version > settings.version_max)
      fail(ErrorCode::version_mismatch, fmt::format("WELCOME chose protocol version {}, this fluid speaks {}..{}", w.version,
                                                    settings.version_min, settings.version_max));
    if (std::ranges::find(settings.schemes, w.scheme) == settings.schemes.end())
      fail(ErrorCode::unsupported, fmt::format("WELCOME chose the {} scheme, which this fluid did not offer", wire::to_string(w.scheme)));
    for (const auto& f : w.fluid_writes)
      if (std::ranges::find(offer.writes, f) == offer.writes.end())
        fail(ErrorCode::schema_mismatch, fmt::format("{} asks for {}, which this fluid does not write", who, describe(f)));
    for (const auto& f : w.controller_writes)
      if (std::ranges::find(offer.reads, f, &FieldRead::field) == offer.reads.end())
        fail(ErrorCode::schema_mismatch, fmt::format("{} would send {}, which this fluid does not read", who, describe(f)));
    for (const auto& r : offer.reads)
      if (r.need == Need::required && std::ranges::find(w.controller_writes, r.field) == w.controller_writes.end())
        fail(ErrorCode::missing_field, fmt::format("{} does not send the required {}", who, describe(r.field)));
  }
};

FluidPeer::FluidPeer(FluidSettings settings) : impl_(std::make_unique<Impl>(std::move(settings))) {}
FluidPeer::FluidPeer(FluidPeer&&) noexcept = default;
FluidPeer& FluidPeer::operator=(FluidPeer&&) noexcept = default;
FluidPeer::~FluidPeer() = default;

void FluidPeer::connect(const FieldOffer& offer, const CellLayout& cells) {
  auto& core = impl_->core;
  const auto& s = impl_->settings;
  if (core.connected || core.finished) throw std::logic_error("bridge: connect() called twice");
  wire::check_offer(offer, "the fluid");
  wire::validate_cells(cells, std::uint64_t{1} << 40);
  wire::Hello hello;
  hello.version_min = s.version_min;
  hello.version_max = s.version_max;
  hello.role = Role::fluid;
  hello.code_name = s.code_name;
  hello.code_version = s.code_version;
  hello.host = detail::host_name();
  hello.pid = detail::process_id();
  hello.max_frame_bytes = static_cast<std::uint32_t>(s.max_frame_bytes);
  hello.capabilities = {"status"};
  for (auto sc : s.schemes) hello.capabilities.push_back(fmt::format("scheme:{}", wire::to_string(sc)));
  hello.writes = offer.writes;
  hello.reads = offer.reads;
  hello.cells = wire::summarize(cells);
  wire::Header h;
  h.type = wire::MessageType::hello;
  h.version = s.version_max;
  core.link->send(h, wire::Payload::own(wire::encode(hello)));

  const std::string who = fmt::format("the controller at {}", s.endpoint);
  const auto raw_frames = core.await_handshake(
      detail::deadline_in(s.connect_timeout_s), who,
      fmt::format("no answer to HELLO within {} s; is the controller (kiln-particles) running with this endpoint?",
                  s.connect_timeout_s));
  const auto* raw = &raw_frames;
  wire::Welcome welcome;
  try {
    const auto& frames = raw->frames;
    if (frames.empty() || frames.size() > 2)
      throw BridgeError(ErrorCode::malformed_message, "", fmt::format("answer to HELLO of {} frames", frames.size()));
    const auto payload_size = frames.size() == 2 ? std::optional<std::size_t>(frames[1].size()) : std::nullopt;
    const auto wh = wire::decode_header(frames[0].bytes, payload_size, s.max_frame_bytes, s.version_min, s.version_max);
    const auto body = frames.size() == 2 ? frames[1].bytes : std::span<const std::byte>();
    if (wh.type == wire::MessageType::reject) {
      const auto r = wire::decode_reject(body);
      core.finished = true;
      if (!is_known(r.code))  // a later version's reason: no exit status of ours stands for it
        throw BridgeError(ErrorCode::unsupported, who, fmt::format("rejected this fluid ({}): {}", code_text(r.code), r.reason));
      throw BridgeError(r.code, who, fmt::format("rejected this fluid: {}", r.reason));
    }
    if (wh.type != wire::MessageType::welcome || wh.sequence != 1)
      throw BridgeError(ErrorCode::unexpected_message, "",
                        fmt::format("{} (sequence {}) in answer to HELLO", wire::to_string(wh.type), wh.sequence));
    welcome = wire::decode_welcome(body);
    if (wh.version != welcome.version)
      throw BridgeError(ErrorCode::malformed_message, "",
                        fmt::format("WELCOME with header version {} but version {} in its body: both carry the "
                                    "negotiated version",
                                    wh.version, welcome.version));
  } catch (const BridgeError& err) {
    if (core.finished) throw;
    core.fail(err.code(), fmt::format("answered HELLO with a bad message: {}", err.cause()));
  }
  impl_->check_welcome(welcome, offer, who);
  core.peer = PeerInfo{Role::controller, welcome.code_name, welcome.code_version, welcome.host, welcome.pid};
  core.schema = Schema{welcome.version, welcome.scheme, welcome.controller_writes, welcome.fluid_writes, welcome.liveness};
  core.cells = hello.cells.cells;
  core.cell_summary = hello.cells;
  core.link->set_peer_max_frame_bytes(welcome.max_frame_bytes);
  core.chunk_bytes = std::min<std::size_t>(s.max_frame_bytes, welcome.max_frame_bytes) / 8 * 8;
  core.link->adopt("", core.peer, wire::Inbound::Config{Role::fluid, core.schema, hello.cells, 2}, welcome.liveness,
                   welcome.version);
  // The cells, once: a block sends its solid mask, a cloud its centroids and volumes.
  wire::Header ch;
  ch.type = wire::MessageType::cells;
  detail::SessionCore::Batch batch;
  if (const auto* b = std::get_if<CartesianBlock>(&cells)) {
    ch.array = static_cast<std::uint32_t>(wire::CellArray::solid);
    core.chunk_array(batch, ch, payload_copy(b->solid), 1);
  } else {
    const auto& c = std::get<CellCloud>(cells);
    ch.array = static_cast<std::uint32_t>(wire::CellArray::centroids);
    core.chunk_array(batch, ch, payload_copy(c.centroids), sizeof(double));
    ch.array = static_cast<std::uint32_t>(wire::CellArray::volumes);
    core.chunk_array(batch, ch, payload_copy(c.volumes), sizeof(double));
  }
  core.link->send(std::move(batch));
  core.link->set_state(wire::PeerState::waiting, 0);
  core.connected = true;
  detail::log(core.link->log_sink(), LogLevel::info, "bridge: attached to {}: {} scheme, {} field(s) to it, {} from it", core.peer.describe(),
               wire::to_string(core.schema.scheme), core.schema.fluid_writes.size(), core.schema.controller_writes.size());
}

const Schema& FluidPeer::schema() const { return impl_->core.schema; }
const PeerInfo& FluidPeer::peer() const { return impl_->core.peer; }

std::optional<Window> FluidPeer::next_window() {
  auto& core = impl_->core;
  core.require_connected("next_window");
  if (!core.sent || !core.received)
    throw std::logic_error(fmt::format("bridge: next_window() before send() and receive() of window {}", core.window->index));
  core.link->set_state(wire::PeerState::waiting, core.window ? core.window->index : 0);
  auto e = core.await("next window", core.schema.liveness.stall_timeout_s, ErrorCode::stall_timeout);
  if (auto* w = std::get_if<wire::WindowOpened>(&e)) {
    core.open_window(w->window);
    return w->window;
  }
  if (!std::holds_alternative<wire::PeerGoodbye>(e)) core.fail(ErrorCode::internal, "expected WINDOW or GOODBYE");
  core.link->closing();
  wire::Header h;
  h.type = wire::MessageType::goodbye;
  wire::Goodbye g{core.window ? core.window->index + 1 : 0, "fluid done"};
  core.link->send(h, wire::Payload::own(wire::encode(g)));
  core.link->flush(Clock::now() + std::chrono::seconds(1));
  core.link->close();
  core.finished = true;
  return std::nullopt;
}

Outbox FluidPeer::outbox(Outbox::Init init) { return impl_->core.outbox(init); }
void FluidPeer::send(Outbox&& fields) { impl_->core.send(std::move(fields)); }
Fields FluidPeer::receive() { return impl_->core.receive(); }
bool FluidPeer::wait(double timeout_s) { return impl_->core.wait_ready(timeout_s); }
void FluidPeer::progress(double fraction) { impl_->core.link->set_progress(fraction); }
void FluidPeer::check() { impl_->core.link->check(); }

void FluidPeer::abort(std::string_view reason, ErrorCode code) noexcept {
  if (impl_ && !impl_->core.finished) impl_->core.abort(reason, code);
}

}  // namespace kiln::bridge
