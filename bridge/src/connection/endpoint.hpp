#pragma once
// Endpoint rules (PROTOCOL.md section 1): ipc:// paths that fit a Unix socket, tcp:// on loopback
// unless remote access is asked for. Throws BridgeError{bad_settings} with what to do instead.
#include <string>
#include <string_view>

namespace kiln::bridge::detail {

enum class Transport { ipc, tcp };

struct Endpoint {
  Transport transport;
  std::string host;  // tcp: host part ("127.0.0.1", "[::1]", "*"); ipc: the path
  std::string port;  // tcp: number or "*"
  [[nodiscard]] bool ipv6() const noexcept { return !host.empty() && host.front() == '['; }
};

Endpoint parse_endpoint(std::string_view endpoint);
/// For bind: ipc folder exists and no live process listens there; tcp host is loopback unless allow_remote.
void check_bind_endpoint(const Endpoint& e, std::string_view text, bool allow_remote);
[[nodiscard]] bool is_loopback(std::string_view host) noexcept;

}  // namespace kiln::bridge::detail
