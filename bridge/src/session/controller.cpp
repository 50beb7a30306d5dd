#include "kiln/bridge/controller.hpp"
#include "log/log.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "message/bodies.hpp"
#include "message/schema.hpp"
#include "session/local_host.hpp"
#include "session/session_core.hpp"

namespace kiln::bridge {

using detail::Clock;

namespace {

detail::LinkSettings link_settings(const ControllerSettings& s) {
  if (!(s.connect_timeout_s > 0) || !(s.liveness.heartbeat_s > 0) || !(s.liveness.peer_timeout_s > s.liveness.heartbeat_s) ||
      !(s.liveness.stall_timeout_s > 0) || !(s.progress_timeout_s > 0))
    throw BridgeError(ErrorCode::bad_settings, "",
                      "timeouts must be > 0 and peer_timeout_s larger than heartbeat_s");
  if (s.max_frame_bytes < 4096 || s.max_frame_bytes > (std::size_t{1} << 30))
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("max_frame_bytes = {} (4 KiB .. 1 GiB)", s.max_frame_bytes));
  detail::LinkSettings l;
  l.role = Role::controller;
  l.endpoint = s.endpoint;
  l.code_name = s.code_name;
  l.allow_remote = s.allow_remote;
  l.insecure = s.insecure;
  l.max_frame_bytes = s.max_frame_bytes;
  l.liveness = s.liveness;
  l.exit_grace_s = s.exit_grace_s;
  l.curve = s.curve;
  l.curve_allowed_clients = s.curve_allowed_clients;
  l.trace = s.trace;
  l.tune_malloc = s.tune_malloc;
  l.log = s.log;
  l.trace_opener = s.trace_opener;
  return l;
}

}  // namespace

struct Controller::Impl {
  ControllerSettings settings;
  detail::SessionCore core;
  CellLayout cells;

  explicit Impl(ControllerSettings s) : settings(std::move(s)), core(Role::controller, link_settings(settings)) {
    core.progress_timeout_s = settings.progress_timeout_s;
    publish_endpoint();
  }
  ~Impl() {
    std::error_code ignored;
    if (published) std::filesystem::remove(settings.endpoint_file, ignored);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  bool published = false;

  /// The port the OS picked, for a fluid started with the same "*" endpoint (PROTOCOL.md section 1).
  void publish_endpoint() {
    if (settings.endpoint_file.empty() || !settings.endpoint.starts_with("tcp://") || !settings.endpoint.ends_with(":*")) return;
    const auto tmp = settings.endpoint_file.string() + ".tmp";
    std::ofstream(tmp) << core.link->endpoint() << "\n";
    std::error_code failed;
    std::filesystem::rename(tmp, settings.endpoint_file, failed);
    if (failed)
      throw BridgeError(ErrorCode::bad_settings, "",
                        fmt::format("cannot write the bound endpoint to '{}': {}", settings.endpoint_file.string(),
                                    failed.message()));
    published = true;
    detail::log(settings.log, LogLevel::info, "bridge: listening on {} (written to {})", core.link->endpoint(), settings.endpoint_file.string());
  }

  /// Answers `rid` with REJECT and throws the same reason as this side's error.
  [[noreturn]] void reject(const std::string& rid, const std::string& who, ErrorCode code, const std::string& reason) {
    wire::Reject r{code, reason, protocol_version_min, protocol_version_max};
    wire::Header h;
    h.type = wire::MessageType::reject;
    h.version = protocol_version_max;  // REJECT carries the rejecting side's highest version (section 2)
    core.link->send_to(rid, h, wire::Payload::own(wire::encode(r)));
    core.link->flush(Clock::now() + std::chrono::seconds(1));
    core.link->close();
    core.finished = true;
    throw BridgeError(code, who, fmt::format("rejected: {}", reason));
  }

  void handshake(const detail::RawFrames& raw, const FieldOffer& offer) {
    const std::string who = "the fluid that connected";
    const auto& frames = raw.frames;
    if (frames.empty() || frames.size() > 2)
      reject(raw.routing_id, who, ErrorCode::malformed_message,
             fmt::format("a message of {} frames (a header and at most one payload)", frames.size()));
    const auto payload_size = frames.size() == 2 ? std::optional<std::size_t>(frames[1].size()) : std::nullopt;
    const auto body = frames.size() == 2 ? frames[1].bytes : std::span<const std::byte>();
    wire::Header h;
    wire::Hello hello;
    try {
      // The header and the HELLO body keep their layout in every version, so any HELLO decodes.
      h = wire::decode_header(frames[0].bytes, payload_size, settings.max_frame_bytes, 0, 0xffff);
      if (h.type != wire::MessageType::hello)
        throw BridgeError(ErrorCode::unexpected_message, "", fmt::format("{} before HELLO", wire::to_string(h.type)));
      if (h.sequence != 1) throw BridgeError(ErrorCode::malformed_message, "", fmt::format("HELLO with sequence {} (must be 1)", h.sequence));
      hello = wire::decode_hello(body);
      if (h.version != hello.version_max)
        throw BridgeError(ErrorCode::malformed_message, "",
                          fmt::format("HELLO with header version {} but versions {}..{} in its body: the header carries "
                                      "the fluid's highest version",
                                      h.version, hello.version_min, hello.version_max));
    } catch (const BridgeError& e) {
      const auto range = wire::peek_hello_versions(body);
      const auto prefix = wire::peek_prefix(frames[0].bytes);
      if (prefix && prefix->type == static_cast<std::uint16_t>(wire::MessageType::hello) && range &&
          (range->max < protocol_version_min || range->min > protocol_version_max))
        reject(raw.routing_id, who, ErrorCode::version_mismatch,
               fmt::format("protocol version mismatch: the fluid speaks {}..{}, this controller {}..{}", range->min,
                           range->max, protocol_version_min, protocol_version_max));
      reject(raw.routing_id, who, e.code(), e.cause());
    }
    PeerInfo peer{hello.role, hello.code_name, hello.code_version, hello.host, hello.pid};
    const std::string name = peer.describe();
    const std::uint16_t version = std::min(hello.version_max, protocol_version_max);
    if (version < std::max(hello.version_min, protocol_version_min))
      reject(raw.routing_id, name, ErrorCode::version_mismatch,
             fmt::format("protocol version mismatch: the fluid speaks {}..{}, this controller {}..{}", hello.version_min,
                         hello.version_max, protocol_version_min, protocol_version_max));
    if (hello.role != Role::fluid)
      reject(raw.routing_id, name, ErrorCode::duplicate_role, "the controller role is taken: this process is the controller");
    const std::string scheme_cap = fmt::format("scheme:{}", wire::to_string(settings.scheme));
    if (std::ranges::find(hello.capabilities, scheme_cap) == hello.capabilities.end())
      reject(raw.routing_id, name, ErrorCode::unsupported,
             fmt::format("the run uses the {} scheme, which the fluid does not offer", wire::to_string(settings.scheme)));
    Schema schema;
    try {
      wire::validate_summary(hello.cells, settings.max_cells);
      schema = wire::negotiate({offer, {hello.writes, hello.reads}, "the controller '" + settings.code_name + "'",
                                "the fluid '" + hello.code_name + "'"},
                               settings.scheme, version, settings.liveness);
    } catch (const BridgeError& e) {
      reject(raw.routing_id, name, e.code(), e.cause());
    }
    core.schema = schema;
    core.peer = peer;
    core.cells = hello.cells.cells;
    core.cell_summary = hello.cells;
    core.link->set_peer_max_frame_bytes(hello.max_frame_bytes);
    core.chunk_bytes = std::min<std::size_t>(settings.max_frame_bytes, hello.max_frame_bytes) / 8 * 8;
    wire::Welcome w{version, settings.code_name, settings.code_version, detail::host_name(), detail::process_id(),
                    static_cast<std::uint32_t>(settings.max_frame_bytes), settings.scheme, settings.liveness,
                    schema.controller_writes, schema.fluid_writes};
    wire::Header wh;
    wh.type = wire::MessageType::welcome;
    wh.version = version;
    core.link->adopt(raw.routing_id, peer, wire::Inbound::Config{Role::controller, schema, hello.cells, 2},
                     settings.liveness, version, wh, wire::Payload::own(wire::encode(w)));
  }
};

Controller::Controller(ControllerSettings settings) : impl_(std::make_unique<Impl>(std::move(settings))) {}
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;
Controller::~Controller() = default;

const std::string& Controller::endpoint() const { return impl_->core.link->endpoint(); }

void Controller::accept(const FieldOffer& offer) {
  auto& core = impl_->core;
  if (core.connected || core.finished) throw std::logic_error("bridge: accept() called twice");
  wire::check_offer(offer, "the controller");
  const double timeout = impl_->settings.connect_timeout_s;
  const auto raw = core.await_handshake(
      detail::deadline_in(timeout), "no fluid",
      fmt::format("no fluid connected to {} within {} s; is the fluid running with this endpoint?", endpoint(), timeout));
  impl_->handshake(raw, offer);
  auto e = core.await("cell layout", timeout, ErrorCode::connect_timeout);
  auto* cells = std::get_if<wire::CellsReceived>(&e);
  if (!cells) core.fail(ErrorCode::internal, "the cell layout did not come after WELCOME");
  impl_->cells = std::move(cells->cells);
  core.connected = true;
  detail::log(core.link->log_sink(), LogLevel::info, "bridge: {} attached: {} cells, {} scheme, {} field(s) to it, {} from it", core.peer.describe(), core.cells,
               wire::to_string(core.schema.scheme), core.schema.controller_writes.size(), core.schema.fluid_writes.size());
}

const Schema& Controller::schema() const { return impl_->core.schema; }
const CellLayout& Controller::cells() const { return impl_->cells; }
const PeerInfo& Controller::peer() const { return impl_->core.peer; }

void Controller::begin_window(const Window& w) {
  auto& core = impl_->core;
  core.require_connected("begin_window");
  if (!std::isfinite(w.t) || !(std::isfinite(w.dT) && w.dT > 0))
    throw std::invalid_argument(fmt::format("bridge: window {} with t = {}, dT = {} (dT must be finite and > 0)", w.index, w.t, w.dT));
  if (core.window && w.index != core.window->index + 1)
    throw std::invalid_argument(fmt::format("bridge: window {} after window {} (windows advance by one)", w.index, core.window->index));
  if (w.iteration != 0) throw std::invalid_argument("bridge: window iterations need the implicit scheme (not in protocol 1)");
  core.link->check();
  core.open_window(w);
  core.staged_window = detail::window_header(wire::MessageType::window, w);  // goes out with the next call
}

Outbox Controller::outbox(Outbox::Init init) { return impl_->core.outbox(init); }
void Controller::send(Outbox&& fields) { impl_->core.send(std::move(fields)); }
Fields Controller::receive() { return impl_->core.receive(); }
void Controller::progress(double fraction) { impl_->core.link->set_progress(fraction); }
void Controller::check() { impl_->core.link->check(); }

void Controller::finish() {
  auto& core = impl_->core;
  core.require_connected("finish");
  if (!core.sent || !core.received) throw std::logic_error("bridge: finish() in the middle of a window");
  core.link->check();
  core.submit_staged_window();
  core.link->set_state(wire::PeerState::finishing, core.window ? core.window->index : 0);
  wire::Header h;
  h.type = wire::MessageType::goodbye;
  wire::Goodbye g{core.window ? core.window->index + 1 : 0, "run complete"};
  core.link->send(h, wire::Payload::own(wire::encode(g)));
  auto e = core.await("GOODBYE in answer to the controller's", core.schema.liveness.stall_timeout_s, ErrorCode::stall_timeout);
  if (!std::holds_alternative<wire::PeerGoodbye>(e)) core.fail(ErrorCode::internal, "expected GOODBYE");
  core.link->closing();
  core.link->flush(Clock::now() + std::chrono::seconds(1));
  core.link->close();
  core.finished = true;
}

void Controller::abort(std::string_view reason, ErrorCode code) noexcept {
  if (impl_ && !impl_->core.finished) impl_->core.abort(reason, code);
}

}  // namespace kiln::bridge
