#pragma once
// The [coupling] table of a scene, read the same way by both processes (kiln-particles as the
// controller, kiln-fluid or another code as the fluid), so that both agree on the scheme, the
// endpoint and the timeouts and both pass the unknown-key check. Keys and defaults: docs/coupling.md.
//
//   auto controller = kiln::bridge::controller_settings_from_scene(scene, run_folder);
//   auto fluid      = kiln::bridge::fluid_settings_from_scene(scene, run_folder);
//
// `run_folder` is the --out folder both processes receive: the default endpoint is
// ipc://<run folder>/kiln-bridge.sock and traces go to <run folder>/trace_<role>.h5.
#include <filesystem>
#include <optional>
#include <string>

#include "kiln/bridge/settings.hpp"
#include "kiln/bridge/settings_file.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::bridge {

struct CouplingScene {
  Scheme scheme = Scheme::serial;
  std::string endpoint{};
  double connect_timeout_s = 60.0;
  Liveness liveness{};
  double progress_timeout_s = default_progress_timeout_s;
  bool record_trace = false;
  bool allow_remote = false;
  bool insecure = false;  // tcp beyond this machine without CURVE keys, in plain text (a warning then)
  std::filesystem::path run_folder{};
  /// Which fluid code the runner (./kiln run) starts: "kiln-fluid" or a path relative to the scene
  /// file. The solvers only validate it (the runner reads it).
  std::string fluid_code = "kiln-fluid";
  /// CURVE keys from curve_server_keys_file / curve_client_keys_file ("public=...", "secret=..." lines as
  /// kiln-bridge-keygen prints them). A secret may be missing from the other side's file.
  std::optional<CurveKeyPair> curve_server_keys{};
  std::optional<CurveKeyPair> curve_client_keys{};
  std::filesystem::path curve_server_keys_path{};  // the files they came from (absolute)
  std::filesystem::path curve_client_keys_path{};

  /// Reads every key of [coupling] (an absent table gives the defaults); errors are SceneErrors
  /// with file:line. Paths are relative to the scene file.
  static CouplingScene from_scene(const SceneFile& scene, const std::filesystem::path& run_folder);
  /// The controller's settings: binds `endpoint`; with CURVE, the server keys (and, when a client key
  /// file is given, only that client is accepted).
  [[nodiscard]] ControllerSettings controller(std::string code_name, std::string code_version) const;
  /// The fluid's settings: connects to `endpoint` offering only the scene's scheme; with CURVE, its
  /// own keys from the client key file and the server's public key.
  [[nodiscard]] FluidSettings fluid(std::string code_name, std::string code_version) const;
  /// What a fluid code reads from RUN_FOLDER/kiln-bridge.settings (kiln/bridge/settings_file.hpp).
  [[nodiscard]] FluidSettingsFile fluid_settings_file() const;
};

[[nodiscard]] ControllerSettings controller_settings_from_scene(const SceneFile& scene,
                                                                const std::filesystem::path& run_folder,
                                                                std::string code_version = "");
[[nodiscard]] FluidSettings fluid_settings_from_scene(const SceneFile& scene, const std::filesystem::path& run_folder,
                                                      std::string code_name = "kiln-fluid",
                                                      std::string code_version = "");

}  // namespace kiln::bridge
