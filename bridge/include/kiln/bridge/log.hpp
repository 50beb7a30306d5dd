#pragma once
// Where the library's messages go. The bridge is embedded in other programs (a CFD code, a plug-in
// loaded into one), so it owns no logger: each session writes through the sink in its settings.
// The default sink prints "kiln-bridge: <level>: <text>" lines to stderr. kiln's own solvers pass a
// sink that forwards to their spdlog logger (kiln/bridge/scene_settings.hpp).
//
// Thread model: the sink is called from the thread that calls into the session and from the
// session's I/O thread, never from two threads of one session at once; it must not call back into
// the session.
#include <functional>
#include <string_view>

namespace kiln::bridge {

enum class LogLevel : int { debug = 0, info = 1, warn = 2, error = 3, off = 4 };

struct LogSink {
  /// Receives each message at or above `level` (no trailing newline). Empty: stderr.
  std::function<void(LogLevel, std::string_view)> write{};
  LogLevel level = LogLevel::info;
};

/// "debug", "info", "warn", "error", "off".
[[nodiscard]] std::string_view level_name(LogLevel level) noexcept;

}  // namespace kiln::bridge
