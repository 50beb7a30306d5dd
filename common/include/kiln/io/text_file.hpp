#pragma once
// Text output that is checked at every write: a file of whole records (CSV rows, log-like lines) that
// grows at its end, and a file replaced as a whole (XDMF indexes). A failed write throws OutputError
// ("disk full at PATH") and leaves what was there before: an appended record that did not fit is cut
// off again, a replaced file keeps its previous content (it is written beside and renamed).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>

namespace kiln {

class TextFile {
 public:
  /// Creates (truncates) `path`, or with `append` opens it to add at its end (creating it if missing).
  TextFile(const std::filesystem::path& path, bool append);
  TextFile(TextFile&& other) noexcept;
  TextFile& operator=(TextFile&&) = delete;
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;
  ~TextFile();

  /// Writes `record` whole, or throws OutputError with the file as it was before the call.
  void append(std::string_view record);
  [[nodiscard]] std::uintmax_t size() const noexcept { return size_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uintmax_t size_ = 0;
};

/// Replaces `path` by what `write` puts into the file it is given (`path` + ".tmp"), with a rename: a
/// failure (a full disk) never leaves half a file in place of a good one; the temporary file is
/// removed then and the error goes on (OutputError for a failed write).
void replace_through_temporary(const std::filesystem::path& path,
                               const std::function<void(const std::filesystem::path& tmp)>& write);

/// Replaces `path` by `text` through `path` + ".tmp" and a rename, so that a reader sees the old or
/// the new file, never half of one; throws OutputError when it cannot (the old file stays).
void replace_text_file(const std::filesystem::path& path, std::string_view text);

}  // namespace kiln
