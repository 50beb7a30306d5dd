#pragma once
// Ctrl-C and SIGTERM as a request to stop at the next safe point (a window boundary), so that a
// stopped run still leaves complete, readable output files. A second signal ends the process at once.
namespace kiln {

/// Installs the SIGINT/SIGTERM handlers (idempotent).
void install_stop_handlers();
/// True once a stop was requested.
[[nodiscard]] bool stop_requested() noexcept;
/// Exit status for a run that stopped on request (128 + SIGINT).
inline constexpr int stopped_exit_status = 130;

}  // namespace kiln
