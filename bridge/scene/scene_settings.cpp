#include "kiln/bridge/scene_settings.hpp"

#include <fstream>

#include <spdlog/spdlog.h>

#include "connection/endpoint.hpp"
#include "kiln/bridge/error.hpp"
#include "kiln/bridge/trace.hpp"

namespace kiln::bridge {

namespace {

namespace fs = std::filesystem;

// A key file as kiln-bridge-keygen writes it: "public=<40 chars>" and (for its owner) "secret=<40 chars>".
fs::path key_file_path(const Params& p, const SceneFile& scene, std::string_view key) {
  if (!p.has(key)) return {};
  fs::path file = p.string(key);
  return fs::absolute(file.is_relative() ? scene.directory() / file : file);
}

std::optional<CurveKeyPair> read_key_file(const Params& p, const SceneFile& scene, std::string_view key) {
  if (!p.has(key)) return std::nullopt;
  const fs::path file = key_file_path(p, scene, key);
  std::ifstream in(file);
  if (!in) p.fail(key, "cannot read the CURVE key file '" + file.string() + "'");
  CurveKeyPair keys;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("public=", 0) == 0) keys.public_key = line.substr(7);
    if (line.rfind("secret=", 0) == 0) keys.secret_key = line.substr(7);
  }
  if (keys.public_key.size() != 40 || !(keys.secret_key.empty() || keys.secret_key.size() == 40))
    p.fail(key, "'" + file.string() + "' needs a 40-character 'public=' line (and, for its owner, a 'secret=' line)");
  return keys;
}

CurveKeyPair with_secret(const std::optional<CurveKeyPair>& keys, std::string_view key) {
  if (keys->secret_key.empty())
    throw BridgeError(ErrorCode::bad_settings, "", "[coupling] " + std::string(key) + " has no 'secret=' line");
  return *keys;
}

// The bridge's messages go to this process's spdlog logger, which filters by its own level.
LogSink spdlog_sink() {
  return LogSink{[](LogLevel level, std::string_view text) {
                   constexpr spdlog::level::level_enum to_spdlog[] = {spdlog::level::debug, spdlog::level::info,
                                                                      spdlog::level::warn, spdlog::level::err,
                                                                      spdlog::level::off};
                   spdlog::log(to_spdlog[static_cast<int>(level)], "{}", text);
                 },
                 LogLevel::debug};
}

// What both roles take from the scene alike.
template <class Settings>
Settings common_settings(const CouplingScene& c, std::string code_name, std::string code_version) {
  Settings s;
  s.endpoint = c.endpoint;
  s.code_name = std::move(code_name);
  s.code_version = std::move(code_version);
  s.connect_timeout_s = c.connect_timeout_s;
  s.liveness = c.liveness;
  s.progress_timeout_s = c.progress_timeout_s;
  s.log = spdlog_sink();
  s.trace_opener = hdf5_trace_opener();
  return s;
}

}  // namespace

CouplingScene CouplingScene::from_scene(const SceneFile& scene, const fs::path& run_folder) {
  CouplingScene c;
  c.run_folder = run_folder;
  c.endpoint = "ipc://" + (run_folder / "kiln-bridge.sock").string();
  const auto t = scene.optional_table("coupling");
  if (!t) return c;
  c.scheme = t->choice_or("scheme", "serial", {"serial", "parallel"}) == "parallel" ? Scheme::parallel : Scheme::serial;
  c.endpoint = t->string_or("endpoint", c.endpoint);
  c.fluid_code = t->string_or("fluid", c.fluid_code);
  if (c.fluid_code.empty()) t->fail("fluid", "must name a fluid code: \"kiln-fluid\" or a path to one");
  if (c.endpoint.rfind("ipc://", 0) != 0 && c.endpoint.rfind("tcp://", 0) != 0)
    t->fail("endpoint", "must start with ipc:// or tcp://");
  try {  // its form, and the length of an ipc path, are the scene's to get right (checked before a run)
    (void)detail::parse_endpoint(c.endpoint);
  } catch (const BridgeError& e) {
    t->fail("endpoint", e.cause());
  }
  c.connect_timeout_s = t->number_or("connect_timeout_s", c.connect_timeout_s, Range::closed(0.1, 86400));
  c.liveness.heartbeat_s = t->number_or("heartbeat_s", c.liveness.heartbeat_s, Range::closed(0.01, 600));
  c.liveness.peer_timeout_s = t->number_or("peer_timeout_s", c.liveness.peer_timeout_s, Range::closed(0.05, 86400));
  if (c.liveness.peer_timeout_s <= c.liveness.heartbeat_s)
    t->fail("peer_timeout_s", "must be longer than heartbeat_s (" + std::to_string(c.liveness.heartbeat_s) + " s)");
  c.liveness.stall_timeout_s = t->number_or("stall_timeout_s", c.liveness.stall_timeout_s, Range::closed(0.1, 1e7));
  c.progress_timeout_s = t->number_or("progress_timeout_s", c.progress_timeout_s, Range::closed(0.1, 1e7));
  c.record_trace = t->boolean_or("record_trace", false);
  c.allow_remote = t->boolean_or("allow_remote", false);
  c.curve_server_keys = read_key_file(*t, scene, "curve_server_keys_file");
  c.curve_client_keys = read_key_file(*t, scene, "curve_client_keys_file");
  c.curve_server_keys_path = key_file_path(*t, scene, "curve_server_keys_file");
  c.curve_client_keys_path = key_file_path(*t, scene, "curve_client_keys_file");
  if (c.curve_client_keys && !c.curve_server_keys)
    t->fail("curve_client_keys_file", "needs curve_server_keys_file (CURVE is configured by the server's keys)");
  c.insecure = t->boolean_or("insecure", false);
  // Refused here, with the file and line, as at the bind and the connect (PROTOCOL.md section 1).
  if (c.endpoint.rfind("tcp://", 0) == 0) {
    detail::Endpoint ep;
    try {
      ep = detail::parse_endpoint(c.endpoint);
    } catch (const BridgeError& e) {
      t->fail("endpoint", e.cause());
    }
    if (detail::reaches_beyond_this_machine(ep) && !c.curve_server_keys && !c.insecure)
      t->fail("endpoint", detail::plain_text_refusal(c.endpoint, c.allow_remote));
  }
  t->reject_unread_keys();
  return c;
}

ControllerSettings CouplingScene::controller(std::string code_name, std::string code_version) const {
  auto s = common_settings<ControllerSettings>(*this, std::move(code_name), std::move(code_version));
  s.scheme = scheme;
  s.allow_remote = allow_remote;
  s.insecure = insecure;
  s.endpoint_file = run_folder / "kiln-bridge.endpoint";  // used with a tcp port "*" only
  if (record_trace) s.trace = run_folder / "trace_controller.h5";
  if (curve_server_keys) {
    s.curve = with_secret(curve_server_keys, "curve_server_keys_file");
    if (curve_client_keys) s.curve_allowed_clients = {curve_client_keys->public_key};
  }
  return s;
}

FluidSettings CouplingScene::fluid(std::string code_name, std::string code_version) const {
  auto s = common_settings<FluidSettings>(*this, std::move(code_name), std::move(code_version));
  s.schemes = {scheme};
  s.insecure = insecure;
  s.endpoint_file = run_folder / "kiln-bridge.endpoint";  // used with a tcp port "*" only
  if (record_trace) s.trace = run_folder / "trace_fluid.h5";
  if (curve_server_keys) {
    if (!curve_client_keys)
      throw BridgeError(ErrorCode::bad_settings, "",
                        "[coupling] curve_server_keys_file is set: the fluid needs its own key pair in curve_client_keys_file");
    s.curve_server_key = curve_server_keys->public_key;
    s.curve = with_secret(curve_client_keys, "curve_client_keys_file");
  }
  return s;
}

FluidSettingsFile CouplingScene::fluid_settings_file() const {
  FluidSettingsFile f;
  f.endpoint = endpoint;
  f.endpoint_file = run_folder / "kiln-bridge.endpoint";
  f.scheme = scheme;
  f.connect_timeout_s = connect_timeout_s;
  f.progress_timeout_s = progress_timeout_s;
  f.liveness = liveness;
  f.insecure = insecure;
  f.curve_server_keys_file = curve_server_keys_path;
  f.curve_client_keys_file = curve_client_keys_path;
  return f;
}

ControllerSettings controller_settings_from_scene(const SceneFile& scene, const fs::path& run_folder,
                                                  std::string code_version) {
  return CouplingScene::from_scene(scene, run_folder).controller("kiln-particles", std::move(code_version));
}

FluidSettings fluid_settings_from_scene(const SceneFile& scene, const fs::path& run_folder, std::string code_name,
                                        std::string code_version) {
  return CouplingScene::from_scene(scene, run_folder).fluid(std::move(code_name), std::move(code_version));
}

}  // namespace kiln::bridge
