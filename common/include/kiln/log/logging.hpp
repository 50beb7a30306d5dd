#pragma once
// Logging for every kiln process: spdlog to stderr (results go to files, never to the log).
#include <string_view>

namespace kiln::log {

/// Installs the stderr logger with "[time] [process] [level] message" lines.
/// `level` is one of trace, debug, info, warn, error; KILN_LOG_LEVEL overrides it.
void setup(std::string_view process_name, std::string_view level = "info");

/// Warns when `threads` > 1 and OMP_WAIT_POLICY is not set: libgomp's threads then spin while they
/// wait, which makes a run several times slower on shared cores (bench/dem/RESULTS.md). libgomp
/// reads the variable when the process starts, so only the caller's environment can set it.
void warn_if_threads_spin(int threads);

}  // namespace kiln::log
