#pragma once
// The output folder of a run, held by the process that writes it. Two runs into one folder destroy
// each other's files (issue 13, item 6), so a process takes DIR/.kiln-<role>.lock (flock, holding
// "PID PROGRAM") before it creates or removes anything there, and keeps it until it exits. A second
// process of the same role on that folder is refused at once, naming the holder's pid; nothing of the
// first run is touched.
//
// One lock per role (particles, fluid), not one per folder: the two processes of a coupled run share
// their folder (started by hand as in docs/coupling.md, both with --out DIR and the ipc endpoint in
// DIR), and each process guards its own outputs. kiln_run.py takes the locks of both roles before it
// touches the folder (it deletes the previous run's files) and passes them to the processes it starts:
// the open lock descriptors are inherited, listed in KILN_RUN_LOCK_FDS, and a process that finds its
// role's lock among them holds it with the runner (flock belongs to the open file, which they share).
#include <filesystem>
#include <string>
#include <string_view>

namespace kiln {

class RunFolder {
 public:
  /// Creates `dir` if missing and takes its `role` lock for `program` (e.g. "kiln-fluid"); throws
  /// OutputError when another process holds it ("DIR is in use by another run: kiln-fluid (pid 4242)
  /// ...") or when the folder cannot be written.
  RunFolder(const std::filesystem::path& dir, std::string_view role, std::string_view program);
  RunFolder(RunFolder&& other) noexcept;
  RunFolder& operator=(RunFolder&&) = delete;
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  ~RunFolder();

  [[nodiscard]] const std::filesystem::path& dir() const noexcept { return dir_; }
  /// True when the lock came from the runner that started this process (KILN_RUN_LOCK_FDS).
  [[nodiscard]] bool shared_with_runner() const noexcept { return shared_; }

  /// The lock file of `role` in `dir`.
  [[nodiscard]] static std::filesystem::path lock_file(const std::filesystem::path& dir, std::string_view role);

 private:
  bool take_inherited();
  std::filesystem::path dir_, lock_;
  int fd_ = -1;
  bool shared_ = false;
};

}  // namespace kiln
