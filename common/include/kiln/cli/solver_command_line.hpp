#pragma once
// The command-line pieces kiln-particles and kiln-fluid share (CLI11, header-only so that common/
// itself does not link CLI11): --log-level, --version, and the parse with kiln's exit statuses.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <optional>
#include <string>

namespace kiln::cli {

/// --log-level LEVEL (into `log_level`) and --version ("<program> <version>").
inline void add_log_level_and_version(CLI::App& app, std::string& log_level, const std::string& program) {
  app.add_option("--log-level", log_level, "trace, debug, info, warn or error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.set_version_flag("--version", fmt::format("{} {}", program, KILN_VERSION));
}

/// Parses the command line: nothing when the program goes on, else its exit status. --help and
/// --version exit 0; a wrong command line exits 2, as a wrong scene (README.md, "Exit statuses"),
/// not with CLI11's own codes (105, 109, ...).
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

}  // namespace kiln::cli
