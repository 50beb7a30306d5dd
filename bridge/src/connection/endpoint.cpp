#include "connection/endpoint.hpp"
#include "log/log.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "kiln/bridge/error.hpp"

namespace kiln::bridge::detail {

namespace {

[[noreturn]] void bad(std::string_view endpoint, const std::string& why) {
  throw BridgeError(ErrorCode::bad_settings, "", fmt::format("endpoint '{}': {}", endpoint, why));
}

/// True when a process accepts connections on the Unix socket `path`.
bool someone_listens(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const bool live = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return live;
}

}  // namespace

bool is_loopback(std::string_view host) noexcept {
  return host == "localhost" || host == "[::1]" || host.starts_with("127.");
}

Endpoint parse_endpoint(std::string_view text) {
  if (text.starts_with("ipc://")) {
    Endpoint e{Transport::ipc, std::string(text.substr(6)), ""};
    if (e.host.empty()) bad(text, "no path after ipc://");
    if (e.host.size() >= sizeof(sockaddr_un{}.sun_path))
      bad(text, fmt::format("the path has {} bytes but Unix sockets allow {}; use a shorter run folder or tcp://",
                            e.host.size(), sizeof(sockaddr_un{}.sun_path) - 1));
    return e;
  }
  if (text.starts_with("tcp://")) {
    const auto rest = text.substr(6);
    const auto colon = rest.rfind(':');
    if (colon == std::string_view::npos || colon == 0 || colon + 1 == rest.size())
      bad(text, "expected tcp://host:port (for example tcp://127.0.0.1:5555)");
    Endpoint e{Transport::tcp, std::string(rest.substr(0, colon)), std::string(rest.substr(colon + 1))};
    if (e.port != "*" && e.port.find_first_not_of("0123456789") != std::string::npos)
      bad(text, fmt::format("port '{}' is not a number or '*'", e.port));
    return e;
  }
  bad(text, "the bridge speaks ipc://<path> (default, same machine) or tcp://<host>:<port>");
}

bool reaches_beyond_this_machine(const Endpoint& e) noexcept { return e.transport == Transport::tcp && !is_loopback(e.host); }

std::string plain_text_refusal(std::string_view text, bool bind) {
  return fmt::format("'{}' {} beyond this machine{} without CURVE keys: anyone who can reach the port could {} the "
                     "run and read or change its fields in plain text. Give curve_server_keys_file (and "
                     "curve_client_keys_file; kiln-bridge-keygen, bridge/README.md), or set insecure = true to "
                     "accept plain text on a network you trust",
                     text, bind ? "opens a port" : "connects", bind ? " (allow_remote = true)" : "",
                     bind ? "join" : "intercept");
}

namespace {

void warn_plain_text(const LogSink& log, std::string_view text, bool bind) {
  detail::log(log, LogLevel::warn, "bridge: {} '{}' beyond this machine WITHOUT CURVE (insecure = true): anyone who can reach the port "
               "can {} the run and read or change its fields in plain text",
               bind ? "binding" : "connecting to", text, bind ? "join" : "intercept");
}

}  // namespace

void check_connect_endpoint(const Endpoint& e, std::string_view text, const RemoteAccess& access) {
  if (!reaches_beyond_this_machine(e) || access.curve) return;
  if (!access.insecure) throw BridgeError(ErrorCode::bad_settings, "", plain_text_refusal(text, false));
  warn_plain_text(access.log, text, false);
}

void check_bind_endpoint(const Endpoint& e, std::string_view text, const RemoteAccess& access) {
  const bool allow_remote = access.allowed;
  if (e.transport == Transport::ipc) {
    const auto folder = std::filesystem::path(e.host).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder))
      bad(text, fmt::format("folder '{}' does not exist", folder.string()));
    if (std::filesystem::exists(e.host) && someone_listens(e.host))
      bad(text, "another process is listening there (a second run in the same folder?)");
    return;
  }
  if (!allow_remote && !is_loopback(e.host))
    bad(text, fmt::format("binding to '{}' opens a port beyond this machine; use 127.0.0.1, or set allow_remote "
                          "(with CURVE keys) when the fluid runs on another machine",
                          e.host));
  if (!reaches_beyond_this_machine(e) || access.curve) return;
  if (!access.insecure) throw BridgeError(ErrorCode::bad_settings, "", plain_text_refusal(text, true));
  warn_plain_text(access.log, text, true);
}

}  // namespace kiln::bridge::detail
