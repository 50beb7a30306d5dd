#include "kiln/io/text_file.hpp"

#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "kiln/io/output_error.hpp"

namespace kiln {

TextFile::TextFile(const std::filesystem::path& path, bool append) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd_ < 0) throw write_failed(path, errno);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw write_failed(path, errno);
  size_ = static_cast<std::uintmax_t>(st.st_size);
}

TextFile::TextFile(TextFile&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)), size_(other.size_) {}

TextFile::~TextFile() {
  if (fd_ >= 0) ::close(fd_);
}

void TextFile::append(std::string_view record) {
  const std::uintmax_t before = size_;
  std::size_t done = 0;
  int error = injected_write_error(before + record.size());
  while (error == 0 && done < record.size()) {
    const ssize_t n = ::write(fd_, record.data() + done, record.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : ENOSPC;  // write() returns 0 only when nothing more fits
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (error == 0) {
    size_ = before + done;
    return;
  }
  // Readers see whole records only: cut off what of this one made it (shrinking needs no space).
  if (done > 0 && ::ftruncate(fd_, static_cast<off_t>(before)) != 0) size_ = before + done;
  throw write_failed(path_, error);
}

void replace_through_temporary(const std::filesystem::path& path,
                               const std::function<void(const std::filesystem::path& tmp)>& write) {
  const auto tmp = std::filesystem::path(path.string() + ".tmp");
  std::error_code ignored;
  try {
    write(tmp);
  } catch (const OutputError& e) {
    std::filesystem::remove(tmp, ignored);
    if (e.error_number() != 0) throw write_failed(path, e.error_number());  // the file the user knows
    throw;
  } catch (...) {
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw write_failed(path, ec.value());
}

void replace_text_file(const std::filesystem::path& path, std::string_view text) {
  replace_through_temporary(path, [&](const std::filesystem::path& tmp) { TextFile(tmp, false).append(text); });
}

}  // namespace kiln
