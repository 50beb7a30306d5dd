#pragma once
// The fluid's share of a scene's [coupling] table as a plain "key = value" file, so that a fluid
// code started by the runner (`[coupling] fluid = "path"`) connects as the scene says without a
// TOML parser of its own. kiln-particles writes RUN_FOLDER/kiln-bridge.settings before it binds;
// the C API reads it when kiln_bridge_fluid_settings.run_folder is set (bridge/README.md).
//
//   # kiln-bridge settings 1: written by kiln-particles from [coupling]; read by fluid codes
//   endpoint = ipc:///runs/a/kiln-bridge.sock
//   scheme = serial
//   connect_timeout_s = 60
//   ...
#include <filesystem>
#include <string>

#include "kiln/bridge/settings.hpp"

namespace kiln::bridge {

inline constexpr const char* fluid_settings_file_name = "kiln-bridge.settings";

struct FluidSettingsFile {
  std::string endpoint{};
  std::filesystem::path endpoint_file{};  // where the controller writes a port it picked ("tcp://h:*")
  Scheme scheme = Scheme::serial;
  double connect_timeout_s = 60.0;
  double progress_timeout_s = default_progress_timeout_s;
  Liveness liveness{};
  bool insecure = false;
  std::filesystem::path curve_server_keys_file{};  // "public=" line: the controller's key
  std::filesystem::path curve_client_keys_file{};  // "public=" and "secret=": the fluid's own pair
};

/// Writes atomically (a temporary file renamed), so a reader never sees half a file.
void write_fluid_settings_file(const std::filesystem::path& file, const FluidSettingsFile& settings);
/// Waits up to wait_s for the file to appear; throws BridgeError{bad_settings} naming the file and
/// line of anything it cannot read, connect_timeout when it does not appear.
[[nodiscard]] FluidSettingsFile read_fluid_settings_file(const std::filesystem::path& file, double wait_s);
/// Endpoint, scheme, timeouts and CURVE keys (read from the key files) of `file` into `settings`.
void apply_fluid_settings_file(const FluidSettingsFile& file, FluidSettings& settings);

}  // namespace kiln::bridge
