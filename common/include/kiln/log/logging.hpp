#pragma once
// Logging for every kiln process: spdlog to stderr (results go to files, never to the log).
#include <string_view>

namespace kiln::log {

/// Installs the stderr logger with "[time] [process] [level] message" lines.
/// `level` is one of trace, debug, info, warn, error; KILN_LOG_LEVEL overrides it.
void setup(std::string_view process_name, std::string_view level = "info");

}  // namespace kiln::log
