#pragma once
// The library's one way to write a message: through the session's LogSink (kiln/bridge/log.hpp).
#include <string>
#include <utility>

#include <fmt/format.h>

#include "kiln/bridge/log.hpp"

namespace kiln::bridge::detail {

/// Writes one line through the sink (stderr when it has no writer). Never throws: a failing sink
/// must not take a session down.
void write_log(const LogSink& sink, LogLevel level, std::string_view text) noexcept;

template <class... Args>
void log(const LogSink& sink, LogLevel level, fmt::format_string<Args...> format, Args&&... args) noexcept {
  if (level < sink.level || sink.level == LogLevel::off) return;
  try {
    write_log(sink, level, fmt::format(format, std::forward<Args>(args)...));
  } catch (...) {
  }
}

}  // namespace kiln::bridge::detail
