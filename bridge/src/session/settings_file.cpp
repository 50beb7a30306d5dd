#include "kiln/bridge/settings_file.hpp"

#include <cerrno>
#include <cmath>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <thread>

#include <fmt/format.h>

#include "kiln/bridge/error.hpp"

namespace kiln::bridge {

namespace {

namespace fs = std::filesystem;
constexpr std::string_view first_line = "# kiln-bridge settings 1: written by kiln-particles from [coupling]; read by fluid codes";

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

struct Entries {
  fs::path file;
  std::map<std::string, std::pair<std::string, int>> values;  // key -> (value, line)

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("{}:{}: {}", file.string(), line, what));
  }
  [[nodiscard]] const std::string* text(const std::string& key) const {
    const auto it = values.find(key);
    return it == values.end() ? nullptr : &it->second.first;
  }
  [[nodiscard]] double number(const std::string& key, double fallback) const {
    const auto it = values.find(key);
    if (it == values.end()) return fallback;
    const auto& v = it->second.first;
    double x = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc() || end != v.data() + v.size() || !(x > 0) || !std::isfinite(x))
      fail(it->second.second, fmt::format("{} = '{}': expected a positive number of seconds", key, v));
    return x;
  }
};

Entries parse(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw BridgeError(ErrorCode::bad_settings, "", fmt::format("cannot read '{}'", file.string()));
  Entries e{file, {}};
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const auto t = trimmed(line);
    if (t.empty() || t.front() == '#') continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos) e.fail(n, fmt::format("'{}': expected key = value", t));
    e.values[trimmed(std::string_view(t).substr(0, eq))] = {trimmed(std::string_view(t).substr(eq + 1)), n};
  }
  if (!e.text("endpoint")) e.fail(n, "no 'endpoint = ...' line");
  return e;
}

/// "public=" / "secret=" lines of a key file as kiln-bridge-keygen writes it.
CurveKeyPair read_keys(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw BridgeError(ErrorCode::bad_settings, "", fmt::format("cannot read the CURVE key file '{}'", file.string()));
  CurveKeyPair keys;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("public=", 0) == 0) keys.public_key = trimmed(line.substr(7));
    if (line.rfind("secret=", 0) == 0) keys.secret_key = trimmed(line.substr(7));
  }
  if (keys.public_key.size() != 40)
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("'{}' has no 40-character 'public=' line", file.string()));
  return keys;
}

}  // namespace

void write_fluid_settings_file(const fs::path& file, const FluidSettingsFile& s) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << first_line << "\n";
    out << fmt::format("endpoint = {}\n", s.endpoint);
    if (!s.endpoint_file.empty()) out << fmt::format("endpoint_file = {}\n", fs::absolute(s.endpoint_file).string());
    out << fmt::format("scheme = {}\n", s.scheme == Scheme::parallel ? "parallel" : "serial");
    out << fmt::format("connect_timeout_s = {}\nprogress_timeout_s = {}\n", s.connect_timeout_s, s.progress_timeout_s);
    out << fmt::format("heartbeat_s = {}\npeer_timeout_s = {}\nstall_timeout_s = {}\n", s.liveness.heartbeat_s,
                       s.liveness.peer_timeout_s, s.liveness.stall_timeout_s);
    if (s.insecure) out << "insecure = true\n";
    if (!s.curve_server_keys_file.empty())
      out << fmt::format("curve_server_keys_file = {}\n", fs::absolute(s.curve_server_keys_file).string());
    if (!s.curve_client_keys_file.empty())
      out << fmt::format("curve_client_keys_file = {}\n", fs::absolute(s.curve_client_keys_file).string());
    if (!out.flush())
      throw BridgeError(ErrorCode::bad_settings, "", fmt::format("cannot write '{}'", tmp.string()));
  }
  std::error_code failed;
  fs::rename(tmp, file, failed);
  if (failed)
    throw BridgeError(ErrorCode::bad_settings, "", fmt::format("cannot write '{}': {}", file.string(), failed.message()));
}

FluidSettingsFile read_fluid_settings_file(const fs::path& file, double wait_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (!fs::exists(file)) {
    if (std::chrono::steady_clock::now() >= deadline)
      throw BridgeError(ErrorCode::connect_timeout, "",
                        fmt::format("'{}' did not appear within {} s: is kiln-particles running a coupled scene with "
                                    "this run folder (--out)?",
                                    file.string(), wait_s));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto e = parse(file);
  FluidSettingsFile s;
  s.endpoint = e.values.at("endpoint").first;
  if (const auto* f = e.text("endpoint_file")) s.endpoint_file = *f;
  if (const auto* sch = e.text("scheme")) {
    if (*sch != "serial" && *sch != "parallel")
      e.fail(e.values.at("scheme").second, fmt::format("scheme = '{}': expected serial or parallel", *sch));
    s.scheme = *sch == "parallel" ? Scheme::parallel : Scheme::serial;
  }
  s.connect_timeout_s = e.number("connect_timeout_s", s.connect_timeout_s);
  s.progress_timeout_s = e.number("progress_timeout_s", s.progress_timeout_s);
  s.liveness.heartbeat_s = e.number("heartbeat_s", s.liveness.heartbeat_s);
  s.liveness.peer_timeout_s = e.number("peer_timeout_s", s.liveness.peer_timeout_s);
  s.liveness.stall_timeout_s = e.number("stall_timeout_s", s.liveness.stall_timeout_s);
  if (const auto* v = e.text("insecure")) s.insecure = *v == "true";
  if (const auto* f = e.text("curve_server_keys_file")) s.curve_server_keys_file = *f;
  if (const auto* f = e.text("curve_client_keys_file")) s.curve_client_keys_file = *f;
  return s;
}

void apply_fluid_settings_file(const FluidSettingsFile& f, FluidSettings& s) {
  s.endpoint = f.endpoint;
  s.endpoint_file = f.endpoint_file;
  s.schemes = {f.scheme};
  s.connect_timeout_s = f.connect_timeout_s;
  s.progress_timeout_s = f.progress_timeout_s;
  s.liveness.heartbeat_s = f.liveness.heartbeat_s;
  s.liveness.peer_timeout_s = f.liveness.peer_timeout_s;
  s.insecure = f.insecure;
  if (!f.curve_server_keys_file.empty()) {
    if (f.curve_client_keys_file.empty())
      throw BridgeError(ErrorCode::bad_settings, "", "the scene uses CURVE: the fluid needs curve_client_keys_file");
    s.curve_server_key = read_keys(f.curve_server_keys_file).public_key;
    auto own = read_keys(f.curve_client_keys_file);
    if (own.secret_key.size() != 40)
      throw BridgeError(ErrorCode::bad_settings, "",
                        fmt::format("'{}' has no 40-character 'secret=' line", f.curve_client_keys_file.string()));
    s.curve = std::move(own);
  }
}

}  // namespace kiln::bridge
