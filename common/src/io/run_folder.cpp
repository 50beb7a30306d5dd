#include "kiln/io/run_folder.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <utility>

#include "kiln/io/output_error.hpp"

namespace kiln {

namespace {

bool same_file(int fd, const std::filesystem::path& path) {
  struct stat a {}, b {};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// "kiln-fluid (pid 4242)" from the lock file; the holder writes it right after locking, so an empty
// file is read again for a moment.
std::string holder(const std::filesystem::path& lock) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::ifstream in(lock);
    long pid = 0;
    std::string program;
    if (in >> pid >> program && pid > 0) return fmt::format("{} (pid {})", program, pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "a process that did not say its pid";
}

[[noreturn]] void refuse(const std::filesystem::path& dir, const std::filesystem::path& lock) {
  throw OutputError(fmt::format("{} is in use by another run: {} holds {}; wait for it to end or choose another "
                                "--out (nothing in the folder was touched)",
                                dir.string(), holder(lock), lock.filename().string()));
}

}  // namespace

std::filesystem::path RunFolder::lock_file(const std::filesystem::path& dir, std::string_view role) {
  return dir / fmt::format(".kiln-{}.lock", role);
}

RunFolder::RunFolder(const std::filesystem::path& dir, std::string_view role, std::string_view program)
    : dir_(dir), lock_(lock_file(dir, role)) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw write_failed(dir, ec.value(), "creating the output folder");
  if (take_inherited()) return;
  fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw write_failed(dir, errno);  // a read-only folder, typically
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) refuse(dir, lock_);
    throw write_failed(lock_, error);
  }
  const std::string text = fmt::format("{} {}\n", ::getpid(), program);
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw write_failed(lock_, errno);
}

bool RunFolder::take_inherited() {
  const char* list = std::getenv("KILN_RUN_LOCK_FDS");
  if (list == nullptr) return false;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const long fd = std::strtol(item.c_str(), &end, 10);
    if (end == item.c_str() || fd < 0) continue;
    // Only the runner's open lock file passes both tests: the same file, and a lock this descriptor
    // already holds (flock on a descriptor of another open file would fail while the runner holds it).
    if (same_file(static_cast<int>(fd), lock_) && ::flock(static_cast<int>(fd), LOCK_EX | LOCK_NB) == 0) {
      fd_ = static_cast<int>(fd);
      shared_ = true;
      return true;
    }
  }
  return false;
}

RunFolder::RunFolder(RunFolder&& other) noexcept
    : dir_(std::move(other.dir_)), lock_(std::move(other.lock_)), fd_(std::exchange(other.fd_, -1)),
      shared_(other.shared_) {}

RunFolder::~RunFolder() {
  if (fd_ >= 0 && !shared_) ::close(fd_);  // an inherited descriptor stays open: the runner's lock lives on
}

}  // namespace kiln
