#pragma once
// Endpoint rules (PROTOCOL.md section 1): ipc:// paths that fit a Unix socket, tcp:// on loopback
// unless remote access is asked for. Throws BridgeError{bad_settings} with what to do instead.
#include <string>
#include <string_view>

#include "kiln/bridge/log.hpp"

namespace kiln::bridge::detail {

enum class Transport { ipc, tcp };

struct Endpoint {
  Transport transport;
  std::string host;  // tcp: host part ("127.0.0.1", "[::1]", "*"); ipc: the path
  std::string port;  // tcp: number or "*"
  [[nodiscard]] bool ipv6() const noexcept { return !host.empty() && host.front() == '['; }
};

/// How a tcp endpoint beyond this machine may be used (PROTOCOL.md section 1).
struct RemoteAccess {
  bool allowed = false;   // bind: allow_remote
  bool curve = false;     // CURVE keys are set
  bool insecure = false;  // plain text beyond this machine was asked for in so many words
  LogSink log{};          // where the plain-text warning goes
};

Endpoint parse_endpoint(std::string_view endpoint);
/// For bind: ipc folder exists and no live process listens there; a tcp host beyond loopback needs
/// allow_remote and CURVE keys, or insecure (then a warning is logged).
void check_bind_endpoint(const Endpoint& e, std::string_view text, const RemoteAccess& access);
/// For connect: a tcp host beyond loopback needs CURVE keys, or insecure (then a warning is logged).
void check_connect_endpoint(const Endpoint& e, std::string_view text, const RemoteAccess& access);
[[nodiscard]] bool is_loopback(std::string_view host) noexcept;
/// A tcp endpoint whose host is not loopback (tcp://*:p, tcp://0.0.0.0:p, tcp://host:p).
[[nodiscard]] bool reaches_beyond_this_machine(const Endpoint& e) noexcept;
/// The refusal of a plain-text endpoint beyond this machine (shared by the scene check and the bind).
[[nodiscard]] std::string plain_text_refusal(std::string_view text, bool bind);

}  // namespace kiln::bridge::detail
