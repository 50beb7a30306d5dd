#include "connection/link_impl.hpp"

#include <cstring>

#include <fmt/format.h>

#include "connection/endpoint.hpp"

namespace kiln::bridge::detail {

namespace {

constexpr const char* monitor_address = "inproc://kiln-bridge-monitor";
constexpr const char* zap_address = "inproc://zeromq.zap.01";
constexpr int linger_ms = 1000;

}  // namespace

void Link::Impl::open_socket() {
  const Endpoint ep = parse_endpoint(s.endpoint);
  const bool router = s.role == Role::controller;
  const RemoteAccess access{s.allow_remote, s.curve.has_value(), s.insecure, s.log};
  if (router)
    check_bind_endpoint(ep, s.endpoint, access);
  else
    check_connect_endpoint(ep, s.endpoint, {false, !s.curve_server_key.empty(), s.insecure});
  try {
    sock.emplace(ctx, router ? zmq::socket_type::router : zmq::socket_type::dealer);
    sock->set(zmq::sockopt::linger, linger_ms);
    sock->set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(s.max_frame_bytes + 65536));
    sock->set(zmq::sockopt::heartbeat_ivl, ms(s.liveness.heartbeat_s));
    sock->set(zmq::sockopt::heartbeat_timeout, ms(s.liveness.peer_timeout_s));
    sock->set(zmq::sockopt::heartbeat_ttl, zmtp_heartbeat_ttl_ms(s.liveness.peer_timeout_s));
    if (ep.ipv6()) sock->set(zmq::sockopt::ipv6, 1);
    if (router) sock->set(zmq::sockopt::router_mandatory, 1);
    if (s.curve) set_up_curve(router);
    zmq_socket_monitor(sock->handle(), monitor_address, ZMQ_EVENT_ALL);
    monitor.emplace(ctx, zmq::socket_type::pair);
    monitor->connect(monitor_address);
    if (router) {
      sock->bind(s.endpoint);
      endpoint = sock->get(zmq::sockopt::last_endpoint);
    } else {
      sock->connect(s.endpoint);
      endpoint = s.endpoint;
    }
    sock_fd = sock->get(zmq::sockopt::fd);
    monitor_fd = monitor->get(zmq::sockopt::fd);
    if (zap) zap_fd = zap->get(zmq::sockopt::fd);
  } catch (const zmq::error_t& e) {
    throw BridgeError(ErrorCode::bad_settings, "",
                      fmt::format("cannot {} '{}': {}", router ? "bind" : "connect to", s.endpoint, e.what()));
  }
}

void Link::Impl::set_up_curve(bool router) {
  if (s.curve->public_key.size() != 40 || s.curve->secret_key.size() != 40)
    throw BridgeError(ErrorCode::bad_settings, "", "CURVE keys must be 40-character Z85 texts");
  if (router) {
    for (const auto& k : s.curve_allowed_clients) {
      std::array<std::uint8_t, 32> key{};
      if (k.size() != 40 || !zmq_z85_decode(key.data(), k.c_str()))
        throw BridgeError(ErrorCode::bad_settings, "", fmt::format("allowed client key '{}' is not 40-character Z85", k));
      allowed_keys.push_back(key);
    }
    zap.emplace(ctx, zmq::socket_type::rep);
    zap->bind(zap_address);
    sock->set(zmq::sockopt::curve_server, 1);
    sock->set(zmq::sockopt::curve_secretkey, s.curve->secret_key);
    sock->set(zmq::sockopt::zap_domain, "kiln");
  } else {
    if (s.curve_server_key.size() != 40)
      throw BridgeError(ErrorCode::bad_settings, "", "CURVE needs the controller's 40-character Z85 public key");
    sock->set(zmq::sockopt::curve_serverkey, s.curve_server_key);
    sock->set(zmq::sockopt::curve_publickey, s.curve->public_key);
    sock->set(zmq::sockopt::curve_secretkey, s.curve->secret_key);
  }
}

void Link::Impl::close_sockets() noexcept {
  if (sockets_closed) return;
  sockets_closed = true;
  try {
    // Stop the monitor while our end of it is open: libzmq sends MONITOR_STOPPED with a blocking send.
    if (sock) zmq_socket_monitor(sock->handle(), nullptr, 0);
    monitor.reset();
    zap.reset();
    sock.reset();
    ctx.close();
  } catch (...) {
  }
}

void Link::Impl::monitor_events() {
  for (;;) {
    zmq::message_t ev;
    if (!monitor->recv(ev, zmq::recv_flags::dontwait)) return;
    zmq::message_t addr;
    if (ev.more()) (void)monitor->recv(addr, zmq::recv_flags::none);
    if (ev.size() < 6) continue;
    std::uint16_t event = 0;
    std::uint32_t value = 0;
    std::memcpy(&event, ev.data(), 2);
    std::memcpy(&value, static_cast<const char*>(ev.data()) + 2, 4);
    const std::string where(static_cast<const char*>(addr.data()), addr.size());
    on_event(event, static_cast<int>(value), where);
  }
}

void Link::Impl::on_event(std::uint16_t event, int value, const std::string& where) {
  const bool router = s.role == Role::controller;
  switch (event) {
    case ZMQ_EVENT_ACCEPTED: set_note(fmt::format("a peer connected to {} but sent no valid HELLO", where)); break;
    case ZMQ_EVENT_CONNECTED: set_note(fmt::format("connected to {}, but no answer to HELLO", where)); break;
    case ZMQ_EVENT_HANDSHAKE_SUCCEEDED:
      if (!router && !adopted) {
        hello_delivered = true;  // the ZMTP handshake is done: libzmq writes the queued HELLO now
        set_note(fmt::format("connected to {} and sent HELLO, but no answer came", where));
      }
      break;
    case ZMQ_EVENT_CONNECT_RETRIED:
      if (!adopted) set_note(fmt::format("nothing listens at {} (connection refused; retrying)", where));
      break;
    case ZMQ_EVENT_HANDSHAKE_FAILED_AUTH:
      if (!router)
        fail_locked(ErrorCode::auth_failed,
                    "CURVE authentication refused by the controller (is this client's public key allowed?)", false);
      else if (!adopted)  // most likely the fluid this controller was started for (section 7): say so now
        fail_locked(ErrorCode::auth_failed,
                    fmt::format("the fluid that connected to {} was refused by CURVE authentication: its public key "
                                "is not the allowed one (curve_client_keys_file)",
                                where),
                    false);
      else
        set_note("a peer failed CURVE authentication (its public key is not allowed)");
      break;
    case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL:
    case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL:
      on_failed_handshake(event, value, where);
      break;
    case ZMQ_EVENT_DISCONNECTED:
      drain();  // an ABORT or GOODBYE that arrived just before the close explains it
      if (adopted && !is_closing() && !has_failed() && (!router || value == peer_fd)) {
        const auto lost = lost_connection();
        fail_locked(lost.code, lost.cause, false);
      } else if (!router && !adopted && hello_delivered && !has_failed() && !delivered_answer()) {
        fail_locked(ErrorCode::peer_lost,
                    fmt::format("the controller at {} took the connection and this fluid's HELLO, then closed it "
                                "without an answer: it exited or was killed (see its log)",
                                where),
                    false);
      }
      break;
    default: break;
  }
}

void Link::Impl::on_failed_handshake(std::uint16_t event, int value, const std::string& where) {
  const bool router = s.role == Role::controller;
  if (router) {
    // A CURVE client with another server key, or a peer with(out) CURVE when this side is the other
    // way: before a fluid is attached it is most likely the fluid this controller was started for.
    const bool crypto = event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL && value == ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC;
    const bool mechanism = event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL && value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH;
    if (!adopted && (crypto || mechanism))
      fail_locked(ErrorCode::auth_failed,
                  crypto ? fmt::format("the fluid that connected to {} failed the CURVE handshake: it does not use this "
                                       "controller's public key (curve_server_keys_file) as its server key",
                                       where)
                         : fmt::format("the fluid that connected to {} {} CURVE, this controller {}", where,
                                       s.curve ? "does not use" : "uses", s.curve ? "requires it" : "has no keys"),
                  false);
    else
      set_note(fmt::format("a connection to {} failed the ZMTP handshake (not a ZeroMQ peer, or CURVE settings differ)", where));
    return;
  }
  if (adopted) return;
  // The fluid looks for one controller: a handshake with it that fails does not heal by retrying
  // (libzmq does not even retry after a protocol error), so say why at once.
  const bool mechanism = event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL && value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH;
  if (mechanism)
    fail_locked(ErrorCode::bad_settings,
                s.curve ? fmt::format("the controller at {} does not use CURVE, but this fluid does (curve_server_key)", where)
                        : fmt::format("the controller at {} requires CURVE keys: give curve_server_keys_file and "
                                      "curve_client_keys_file",
                                      where),
                false);
  else if (s.curve)
    fail_locked(ErrorCode::auth_failed,
                fmt::format("the controller at {} closed the CURVE handshake: curve_server_key is most likely not its "
                            "public key (the public= line of its curve_server_keys_file)",
                            where),
                false);
  else
    fail_locked(ErrorCode::bad_settings,
                fmt::format("the ZMTP handshake with {} failed: it is not a kiln bridge, or it requires CURVE keys "
                            "(curve_server_keys_file, curve_client_keys_file)",
                            where),
                false);
}

void Link::Impl::answer_zap() {
  for (;;) {
    std::vector<zmq::message_t> req;
    for (;;) {
      zmq::message_t part;
      if (!zap->recv(part, zmq::recv_flags::dontwait)) break;
      const bool more = part.more();
      req.push_back(std::move(part));
      if (!more) break;
    }
    if (req.empty()) return;
    if (req.size() < 6) continue;
    bool ok = true;
    if (!allowed_keys.empty()) {
      ok = req.size() >= 7 && req[6].size() == 32 &&
           std::ranges::any_of(allowed_keys, [&](const auto& k) { return std::memcmp(k.data(), req[6].data(), 32) == 0; });
    }
    const std::array<std::string, 6> reply{"1.0", req[1].to_string(), ok ? "200" : "400",
                                           ok ? "OK" : "client key not allowed", "", ""};
    for (std::size_t i = 0; i < reply.size(); ++i)
      (void)zap->send(zmq::buffer(reply[i]), i + 1 < reply.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  }
}

}  // namespace kiln::bridge::detail
