#include "log/log.hpp"

#include <cstdio>

namespace kiln::bridge {

std::string_view level_name(LogLevel level) noexcept {
  switch (level) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warn: return "warn";
    case LogLevel::error: return "error";
    case LogLevel::off: return "off";
  }
  return "?";
}

namespace detail {

void write_log(const LogSink& sink, LogLevel level, std::string_view text) noexcept {
  try {
    if (sink.write) {
      sink.write(level, text);
      return;
    }
    // One fprintf per line, so lines of two threads do not interleave.
    const auto name = level_name(level);
    std::fprintf(stderr, "kiln-bridge: %.*s: %.*s\n", static_cast<int>(name.size()), name.data(),
                 static_cast<int>(text.size()), text.data());
  } catch (...) {
  }
}

}  // namespace detail
}  // namespace kiln::bridge
