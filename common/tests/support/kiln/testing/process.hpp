#pragma once
// Child processes for the tests that run real processes (the bridge's conformance and fault tests,
// kiln-fluid as a process): spawn with output to a log file, wait with a bound (a child that
// outlives it is killed and reported as a hang), signal, read the log. Part of kiln_test_support.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace kiln::testing {

struct ExitInfo {
  bool exited = false;  // false: killed by a signal
  int code = -1;        // exit status when exited
  int signal = 0;
  bool core_dumped = false;
  double seconds = 0;   // from spawn (or from the given start) to exit
};

class Child {
 public:
  /// Runs argv[0] with `env_extra` ("NAME=value") added to this process's environment.
  Child(std::vector<std::string> argv, std::filesystem::path log, std::vector<std::string> env_extra = {});
  Child(Child&& o) noexcept;
  Child& operator=(Child&&) = delete;
  ~Child();  // kills a child that still runs

  /// Waits up to `limit`; nullopt when it is still running then (it keeps running).
  std::optional<ExitInfo> wait_for(std::chrono::duration<double> limit);
  void signal(int sig) const;
  [[nodiscard]] pid_t pid() const noexcept { return pid_; }
  [[nodiscard]] std::string log() const;
  [[nodiscard]] std::chrono::steady_clock::time_point started() const noexcept { return start_; }

 private:
  pid_t pid_ = -1;
  std::filesystem::path log_;
  std::chrono::steady_clock::time_point start_;
  std::optional<ExitInfo> done_;
};

/// A fresh folder with a short path (ipc socket paths are limited to 107 bytes); removed at exit.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::string ipc(const std::string& name = "bridge.sock") const { return "ipc://" + (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// Waits until `file` exists and returns its first line (for peers that report their endpoint).
std::string wait_for_line(const std::filesystem::path& file, std::chrono::duration<double> limit);

/// The whole content of a file ("" when it does not exist).
std::string read_file(const std::filesystem::path& file);

/// Connects to 127.0.0.1:port, writes `bytes` and closes; false if nothing listens.
bool send_tcp_junk(int port, const std::string& bytes);

/// A free-looking loopback TCP port (the OS picks it; it is closed again before use).
int free_tcp_port();

}  // namespace kiln::testing
