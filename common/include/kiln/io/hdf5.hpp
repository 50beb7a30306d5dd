#pragma once
// Small RAII layer over the HDF5 C API (1.10): files, groups, whole datasets, datasets that grow by
// rows (time series), and attributes. Every hid_t is owned by exactly one object.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <hdf5.h>

namespace kiln::h5 {

/// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t));
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  [[nodiscard]] hid_t get() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

class Group;

/// A dataset of doubles with a fixed number of columns that grows one row at a time.
class GrowingTable {
 public:
  GrowingTable(const Group& parent, const std::string& name, std::size_t columns, std::string_view unit);
  /// The existing table `name` of a file opened with File::open_write, to append after its rows.
  static GrowingTable open(const Group& parent, const std::string& name);
  void append(std::span<const double> row);
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }
  /// Bytes the next append() adds to the file: its row, and a whole new chunk when it starts one
  /// (for File::reserve).
  [[nodiscard]] std::uintmax_t next_append_bytes() const noexcept;

 private:
  GrowingTable() = default;
  Handle dataset_;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  std::size_t chunk_rows_ = 1;
};

/// A 1-D dataset of bytes that grows at the end (raw message traces of the bridge).
class GrowingBytes {
 public:
  GrowingBytes(const Group& parent, const std::string& name);
  void append(std::span<const std::uint8_t> bytes);
  [[nodiscard]] std::size_t size() const noexcept { return size_; }

 private:
  Handle dataset_;
  std::size_t size_ = 0;
};

/// A dataset of int64 with a fixed number of columns that grows one row at a time.
class GrowingIntTable {
 public:
  GrowingIntTable(const Group& parent, const std::string& name, std::size_t columns);
  void append(std::span<const std::int64_t> row);
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }

 private:
  Handle dataset_;
  std::size_t columns_;
  std::size_t rows_ = 0;
};

class Group {
 public:
  explicit Group(Handle handle) : handle_(std::move(handle)) {}
  [[nodiscard]] hid_t id() const noexcept { return handle_.get(); }

  [[nodiscard]] Group create_group(const std::string& name) const;
  [[nodiscard]] Group open_group(const std::string& name) const;
  [[nodiscard]] bool has(const std::string& name) const;
  /// Names of the group's members, in name order.
  [[nodiscard]] std::vector<std::string> children() const;

  /// Writes a dense array of the given shape (row-major), with a "unit" attribute when not empty.
  void write(const std::string& name, std::span<const double> data, std::vector<std::size_t> shape,
             std::string_view unit = "") const;
  void write(const std::string& name, std::span<const std::int64_t> data, std::vector<std::size_t> shape,
             std::string_view unit = "") const;
  void write_bytes(const std::string& name, std::span<const std::uint8_t> data) const;

  [[nodiscard]] std::vector<double> read_doubles(const std::string& name, std::vector<std::size_t>* shape = nullptr) const;
  [[nodiscard]] std::vector<std::int64_t> read_ints(const std::string& name) const;
  [[nodiscard]] std::vector<std::uint8_t> read_bytes(const std::string& name) const;
  /// `count` bytes from `offset` of a 1-D byte dataset (throws when the range is outside it).
  [[nodiscard]] std::vector<std::uint8_t> read_bytes(const std::string& name, std::size_t offset, std::size_t count) const;

  void set_attribute(const std::string& name, std::string_view value) const;
  void set_attribute(const std::string& name, double value) const;
  void set_attribute(const std::string& name, std::int64_t value) const;
  [[nodiscard]] bool has_attribute(const std::string& name) const;
  [[nodiscard]] std::string string_attribute(const std::string& name) const;
  [[nodiscard]] double double_attribute(const std::string& name) const;
  [[nodiscard]] std::int64_t int_attribute(const std::string& name) const;

 private:
  Handle handle_;
};

class File {
 public:
  /// Creates (truncates) a file for writing; OutputError when the folder cannot be written.
  static File create(const std::filesystem::path& path);
  static File open_read(const std::filesystem::path& path);
  /// Opens an existing file to add to it (a continued run appending to its outputs).
  static File open_write(const std::filesystem::path& path);
  File(File&& other) noexcept;
  File& operator=(File&&) = delete;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  /// Closes the file and gives back what reserve() set aside beyond its end.
  ~File();
  [[nodiscard]] Group& root() noexcept { return root_; }
  [[nodiscard]] const Group& root() const noexcept { return root_; }
  /// Before an output of about `bytes` of data: sets disk space aside for it (with HDF5's overhead,
  /// at least what the last output took), so that the output never stops half-way on a full disk. Throws OutputError ("disk full at PATH (no room for the next output ...)") before
  /// anything is written when the space is not there; the file stays as the last flush left it.
  void reserve(std::uintmax_t bytes);
  /// Pushes buffered data to disk so that a run that is killed later leaves a readable file; throws
  /// OutputError when the write fails.
  void flush();

 private:
  File(Handle file, std::filesystem::path path);
  [[nodiscard]] int descriptor() const;
  [[nodiscard]] std::uintmax_t size_on_disk() const;
  Handle file_;
  Group root_;
  std::filesystem::path path_;
  std::uintmax_t flushed_size_ = 0, last_growth_ = 0;
  bool reserved_ = false;
};

/// Writes a whole new file: `fill` writes into the root of `file` + ".tmp", which is flushed (checked),
/// closed and renamed to `file`, so that a failure (a full disk) never replaces a good file by half of
/// one; the temporary file is removed then and the error goes on (OutputError for a failed write).
void write_file_whole(const std::filesystem::path& file, const std::function<void(const Group& root)>& fill);

/// Sets an attribute on a dataset inside `group` (e.g. the unit of a dataset written by write()).
void set_dataset_attribute(const Group& group, const std::string& dataset, const std::string& name,
                           std::string_view value);

}  // namespace kiln::h5
