#include "kiln/io/hdf5.hpp"

#include <cerrno>
#include <fcntl.h>
#include <fmt/format.h>
#include <stdexcept>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "kiln/io/output_error.hpp"
#include "kiln/io/text_file.hpp"

namespace kiln::h5 {

namespace {

// HDF5 prints its whole error stack to stderr by default; kiln reports one line instead (the
// innermost message of the stack, and for a failed write the file and the system's reason).
void quiet_error_stack() {
  static const bool done = [] { return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0; }();
  (void)done;
}

struct StackCause {
  std::string text;      // the innermost description
  int error_number = 0;  // errno of a failed system call, when the stack holds one
};

// The errno HDF5 writes into a failed system call's description ("... errno = 28, ..."), or 0.
// (A scan by hand: std::regex trips GCC 12's -Wmaybe-uninitialized in the sanitizer build.)
int errno_in(const std::string& desc) {
  static constexpr std::string_view key = "errno = ";
  const auto at = desc.find(key);
  if (at == std::string::npos) return 0;
  int number = 0;
  for (auto i = at + key.size(); i < desc.size() && desc[i] >= '0' && desc[i] <= '9'; ++i) {
    number = number * 10 + (desc[i] - '0');
    if (number > 100000) return 0;  // no errno is this large: not a number HDF5 wrote
  }
  return number;
}

StackCause stack_cause() {
  StackCause cause;
  auto visit = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    auto& c = *static_cast<StackCause*>(data);
    const std::string desc = e->desc ? e->desc : "";
    if (c.text.empty()) c.text = desc;
    if (c.error_number == 0) c.error_number = errno_in(desc);
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, visit, &cause);
  H5Eclear2(H5E_DEFAULT);
  if (const auto cut = cause.text.find(" (file write failed"); cut != std::string::npos) cause.text.resize(cut);
  return cause;
}

std::filesystem::path file_of(hid_t object) {
  if (object < 0) return {};
  const ssize_t n = H5Fget_name(object, nullptr, 0);
  if (n <= 0) return {};
  std::string name(static_cast<std::size_t>(n) + 1, '\0');
  H5Fget_name(object, name.data(), name.size());
  name.resize(static_cast<std::size_t>(n));
  return name;
}

// A failed call: a write whose system call failed is an OutputError naming the file ("disk full at
// PATH"); anything else says what failed and HDF5's innermost reason.
[[noreturn]] void fail(std::string_view what, bool writing, const std::filesystem::path& file) {
  const StackCause cause = stack_cause();
  if (writing && cause.error_number != 0 && !file.empty()) throw write_failed(file, cause.error_number);
  const std::string where = file.empty() ? "" : fmt::format(" ({})", file.string());
  throw std::runtime_error(fmt::format("HDF5: {} failed{}{}", what, where, cause.text.empty() ? "" : ": " + cause.text));
}

hid_t check(hid_t id, std::string_view what, hid_t where = -1) {
  if (id < 0) fail(what, false, file_of(where));
  return id;
}

void check_status(herr_t status, std::string_view what, hid_t where = -1) {
  if (status < 0) fail(what, false, file_of(where));
}

// The same for calls that write into the file of `where`.
hid_t check_write(hid_t id, std::string_view what, hid_t where) {
  if (id < 0) fail(what, true, file_of(where));
  return id;
}

void check_written(herr_t status, std::string_view what, hid_t where) {
  if (status < 0) fail(what, true, file_of(where));
}

Handle simple_space(const std::vector<hsize_t>& dims, const std::vector<hsize_t>* max = nullptr) {
  return Handle(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max ? max->data() : nullptr),
                      "H5Screate_simple"),
                H5Sclose);
}

Handle string_type(std::size_t length) {
  Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
  check_status(H5Tset_size(type.get(), std::max<std::size_t>(length, 1)), "H5Tset_size");
  return type;
}

void write_attribute(hid_t object, const std::string& name, hid_t type, const void* value) {
  if (H5Aexists(object, name.c_str()) > 0) check_written(H5Adelete(object, name.c_str()), "H5Adelete", object);
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  Handle attr(check_write(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                          fmt::format("create attribute '{}'", name), object),
              H5Aclose);
  check_written(H5Awrite(attr.get(), type, value), fmt::format("write attribute '{}'", name), object);
}

template <class T>
void write_dataset(hid_t group, const std::string& name, hid_t type, std::span<const T> data,
                   std::vector<std::size_t> shape, std::string_view unit) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  std::size_t count = 1;
  for (auto d : shape) count *= d;
  if (count != data.size())
    throw std::invalid_argument(fmt::format("HDF5 write '{}': shape holds {} values, data has {}", name, count, data.size()));
  Handle space = simple_space(dims);
  Handle set(check_write(H5Dcreate2(group, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         fmt::format("create dataset '{}'", name), group),
             H5Dclose);
  if (count > 0)
    check_written(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
                  fmt::format("write dataset '{}'", name), group);
  if (!unit.empty()) {
    Handle t = string_type(unit.size());
    const std::string u(unit);
    write_attribute(set.get(), "unit", t.get(), u.c_str());
  }
}

template <class T>
std::vector<T> read_dataset(hid_t group, const std::string& name, hid_t type, std::vector<std::size_t>* shape) {
  Handle set(check(H5Dopen2(group, name.c_str(), H5P_DEFAULT), fmt::format("open dataset '{}'", name)), H5Dclose);
  Handle space(check(H5Dget_space(set.get()), "H5Dget_space"), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  std::size_t count = 1;
  for (auto d : dims) count *= d;
  std::vector<T> out(count);
  if (count > 0) check_status(H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread");
  if (shape) shape->assign(dims.begin(), dims.end());
  return out;
}

// Extendible datasets of the Growing* classes: rank 1 (bytes) or 2 (rows of `columns`).
Handle create_extendible(hid_t parent, const std::string& name, hid_t type, std::size_t columns, hsize_t chunk_rows) {
  const int rank = columns == 0 ? 1 : 2;
  const std::vector<hsize_t> dims{0, columns};
  const std::vector<hsize_t> max{H5S_UNLIMITED, columns};
  Handle space(check(H5Screate_simple(rank, dims.data(), max.data()), "H5Screate_simple"), H5Sclose);
  Handle props(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
  const hsize_t chunk[2] = {chunk_rows, std::max<std::size_t>(columns, 1)};
  check_status(H5Pset_chunk(props.get(), rank, chunk), "H5Pset_chunk");
  return Handle(check_write(H5Dcreate2(parent, name.c_str(), type, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT),
                            fmt::format("create dataset '{}'", name), parent),
                H5Dclose);
}

// Appends `rows` rows (rank 2) or `rows` elements (rank 1, columns == 0) after `done`.
void append_extendible(hid_t dataset, hid_t type, std::size_t columns, hsize_t done, hsize_t rows, const void* data) {
  if (rows == 0) return;
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t new_dims[2] = {done + rows, columns};
  check_written(H5Dset_extent(dataset, new_dims), "H5Dset_extent", dataset);
  Handle file_space(check(H5Dget_space(dataset), "H5Dget_space"), H5Sclose);
  const hsize_t start[2] = {done, 0};
  const hsize_t count[2] = {rows, columns};
  check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  Handle mem_space(check(H5Screate_simple(rank, count, nullptr), "H5Screate_simple"), H5Sclose);
  check_written(H5Dwrite(dataset, type, mem_space.get(), file_space.get(), H5P_DEFAULT, data), "H5Dwrite", dataset);
}

}  // namespace

Handle::Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
Handle::Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && close_) close_(id_);
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}
Handle::~Handle() {
  if (id_ >= 0 && close_) close_(id_);
}

GrowingTable::GrowingTable(const Group& parent, const std::string& name, std::size_t columns, std::string_view unit)
    : columns_(columns) {
  const std::vector<hsize_t> dims{0, columns};
  const std::vector<hsize_t> max{H5S_UNLIMITED, columns};
  Handle space = simple_space(dims, &max);
  Handle props(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
  // Chunks of about 64 KiB: a few rows of a wide table or many rows of a narrow one.
  chunk_rows_ = std::max<std::size_t>(1, 8192 / std::max<std::size_t>(columns, 1));
  const hsize_t chunk[2] = {chunk_rows_, std::max<std::size_t>(columns, 1)};
  check_status(H5Pset_chunk(props.get(), 2, chunk), "H5Pset_chunk");
  dataset_ = Handle(check_write(H5Dcreate2(parent.id(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                                           props.get(), H5P_DEFAULT),
                                fmt::format("create dataset '{}'", name), parent.id()),
                    H5Dclose);
  if (!unit.empty()) {
    Handle t = string_type(unit.size());
    const std::string u(unit);
    write_attribute(dataset_.get(), "unit", t.get(), u.c_str());
  }
}

GrowingTable GrowingTable::open(const Group& parent, const std::string& name) {
  GrowingTable t;
  t.dataset_ = Handle(check(H5Dopen2(parent.id(), name.c_str(), H5P_DEFAULT), fmt::format("open '{}'", name)), H5Dclose);
  Handle space(check(H5Dget_space(t.dataset_.get()), "H5Dget_space"), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 2) throw std::runtime_error(fmt::format("'{}' is not a table", name));
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  Handle props(check(H5Dget_create_plist(t.dataset_.get()), "H5Dget_create_plist"), H5Pclose);
  hsize_t chunk[2] = {1, 1};
  if (H5Pget_chunk(props.get(), 2, chunk) == 2) t.chunk_rows_ = std::max<std::size_t>(1, chunk[0]);
  t.rows_ = dims[0];
  t.columns_ = dims[1];
  return t;
}

std::uintmax_t GrowingTable::next_append_bytes() const noexcept {
  const std::uintmax_t row = columns_ * sizeof(double);
  return rows_ % chunk_rows_ == 0 ? row * chunk_rows_ : row;
}

void GrowingTable::append(std::span<const double> row) {
  if (row.size() != columns_)
    throw std::invalid_argument(fmt::format("GrowingTable: row of {} values, table has {} columns", row.size(), columns_));
  const hsize_t new_dims[2] = {rows_ + 1, columns_};
  check_written(H5Dset_extent(dataset_.get(), new_dims), "H5Dset_extent", dataset_.get());
  Handle file_space(check(H5Dget_space(dataset_.get()), "H5Dget_space"), H5Sclose);
  const hsize_t start[2] = {rows_, 0};
  const hsize_t count[2] = {1, columns_};
  check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  Handle mem_space = simple_space({1, columns_});
  if (columns_ > 0)
    check_written(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT,
                           row.data()),
                  "H5Dwrite", dataset_.get());
  ++rows_;
}

GrowingBytes::GrowingBytes(const Group& parent, const std::string& name)
    : dataset_(create_extendible(parent.id(), name, H5T_NATIVE_UINT8, 0, 1 << 20)) {}

void GrowingBytes::append(std::span<const std::uint8_t> bytes) {
  append_extendible(dataset_.get(), H5T_NATIVE_UINT8, 0, size_, bytes.size(), bytes.data());
  size_ += bytes.size();
}

GrowingIntTable::GrowingIntTable(const Group& parent, const std::string& name, std::size_t columns)
    : dataset_(create_extendible(parent.id(), name, H5T_NATIVE_INT64, std::max<std::size_t>(columns, 1),
                                 std::max<hsize_t>(1, 8192 / std::max<std::size_t>(columns, 1)))),
      columns_(std::max<std::size_t>(columns, 1)) {}

void GrowingIntTable::append(std::span<const std::int64_t> row) {
  if (row.size() != columns_)
    throw std::invalid_argument(fmt::format("GrowingIntTable: row of {} values, table has {} columns", row.size(), columns_));
  append_extendible(dataset_.get(), H5T_NATIVE_INT64, columns_, rows_, 1, row.data());
  ++rows_;
}

Group Group::create_group(const std::string& name) const {
  return Group(Handle(check_write(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                  fmt::format("create group '{}'", name), id()),
                      H5Gclose));
}

Group Group::open_group(const std::string& name) const {
  return Group(Handle(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), fmt::format("open group '{}'", name)), H5Gclose));
}

bool Group::has(const std::string& name) const { return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0; }

bool Group::has_attribute(const std::string& name) const { return H5Aexists(id(), name.c_str()) > 0; }

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  check_status(H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names), "H5Literate");
  return names;
}

void Group::write(const std::string& name, std::span<const double> data, std::vector<std::size_t> shape,
                  std::string_view unit) const {
  write_dataset<double>(id(), name, H5T_NATIVE_DOUBLE, data, std::move(shape), unit);
}

void Group::write(const std::string& name, std::span<const std::int64_t> data, std::vector<std::size_t> shape,
                  std::string_view unit) const {
  write_dataset<std::int64_t>(id(), name, H5T_NATIVE_INT64, data, std::move(shape), unit);
}

void Group::write_bytes(const std::string& name, std::span<const std::uint8_t> data) const {
  write_dataset<std::uint8_t>(id(), name, H5T_NATIVE_UINT8, data, {data.size()}, "");
}

std::vector<double> Group::read_doubles(const std::string& name, std::vector<std::size_t>* shape) const {
  return read_dataset<double>(id(), name, H5T_NATIVE_DOUBLE, shape);
}

std::vector<std::int64_t> Group::read_ints(const std::string& name) const {
  return read_dataset<std::int64_t>(id(), name, H5T_NATIVE_INT64, nullptr);
}

std::vector<std::uint8_t> Group::read_bytes(const std::string& name) const {
  return read_dataset<std::uint8_t>(id(), name, H5T_NATIVE_UINT8, nullptr);
}

std::vector<std::uint8_t> Group::read_bytes(const std::string& name, std::size_t offset, std::size_t count) const {
  Handle set(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), fmt::format("open dataset '{}'", name)), H5Dclose);
  Handle space(check(H5Dget_space(set.get()), "H5Dget_space"), H5Sclose);
  hsize_t size = 0;
  if (H5Sget_simple_extent_ndims(space.get()) != 1) throw std::runtime_error(fmt::format("HDF5: '{}' is not 1-D", name));
  H5Sget_simple_extent_dims(space.get(), &size, nullptr);
  if (offset > size || count > size - offset)
    throw std::out_of_range(fmt::format("HDF5: bytes {}..{} of '{}' which has {}", offset, offset + count, name, size));
  std::vector<std::uint8_t> out(count);
  if (count == 0) return out;
  const hsize_t start = offset, n = count;
  check_status(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &n, nullptr), "hyperslab");
  Handle mem(check(H5Screate_simple(1, &n, nullptr), "H5Screate_simple"), H5Sclose);
  check_status(H5Dread(set.get(), H5T_NATIVE_UINT8, mem.get(), space.get(), H5P_DEFAULT, out.data()), "H5Dread");
  return out;
}

void Group::set_attribute(const std::string& name, std::string_view value) const {
  Handle t = string_type(value.size());
  const std::string v(value);
  write_attribute(id(), name, t.get(), v.c_str());
}

void Group::set_attribute(const std::string& name, double value) const {
  write_attribute(id(), name, H5T_NATIVE_DOUBLE, &value);
}

void Group::set_attribute(const std::string& name, std::int64_t value) const {
  write_attribute(id(), name, H5T_NATIVE_INT64, &value);
}

std::string Group::string_attribute(const std::string& name) const {
  Handle attr(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), fmt::format("open attribute '{}'", name)), H5Aclose);
  Handle type(check(H5Aget_type(attr.get()), "H5Aget_type"), H5Tclose);
  std::string out(H5Tget_size(type.get()), '\0');
  check_status(H5Aread(attr.get(), type.get(), out.data()), "H5Aread");
  out.erase(out.find_last_not_of('\0') + 1);
  return out;
}

double Group::double_attribute(const std::string& name) const {
  Handle attr(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), fmt::format("open attribute '{}'", name)), H5Aclose);
  double v = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), "H5Aread");
  return v;
}

std::int64_t Group::int_attribute(const std::string& name) const {
  Handle attr(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), fmt::format("open attribute '{}'", name)), H5Aclose);
  std::int64_t v = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_INT64, &v), "H5Aread");
  return v;
}

File::File(Handle file, std::filesystem::path path)
    : file_(std::move(file)), root_(Handle(check(H5Gopen2(file_.get(), "/", H5P_DEFAULT), "open /"), H5Gclose)),
      path_(std::move(path)) {
  flushed_size_ = size_on_disk();
}

File::File(File&& o) noexcept
    : file_(std::move(o.file_)), root_(std::move(o.root_)), path_(std::move(o.path_)), flushed_size_(o.flushed_size_),
      last_growth_(o.last_growth_), reserved_(std::exchange(o.reserved_, false)) {}

File::~File() {
  if (!file_.valid()) return;
  root_ = Group(Handle());
  file_ = Handle();
  // What reserve() set aside beyond the end goes back to the file system.
  struct stat st {};
  if (reserved_ && ::stat(path_.c_str(), &st) == 0) (void)::truncate(path_.c_str(), st.st_size);
}

namespace {

// File access for the files a run writes all along (fields.h5, particles.h5): the metadata of an
// object (its header, attributes) leaves HDF5's metadata cache when the object is closed. Without
// this the cache kept every snapshot's groups and datasets (about 50 kB a snapshot for a 45-cell
// grid), so a process grew for as long as it wrote (issue 13 item 14). Nothing here reopens old
// objects, so nothing is read back for it.
Handle writing_access() {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate"), H5Pclose);
  check_status(H5Pset_evict_on_close(fapl.get(), 1), "H5Pset_evict_on_close");
  return fapl;
}

}  // namespace

File File::create(const std::filesystem::path& path) {
  quiet_error_stack();
  const Handle fapl = writing_access();
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) fail(fmt::format("create '{}'", path.string()), true, path);
  return File(Handle(id, H5Fclose), path);
}

File File::open_read(const std::filesystem::path& path) {
  quiet_error_stack();
  return File(Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), fmt::format("open '{}'", path.string())),
                     H5Fclose),
              path);
}

File File::open_write(const std::filesystem::path& path) {
  quiet_error_stack();
  const Handle fapl = writing_access();
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get());
  if (id < 0) fail(fmt::format("open '{}' for writing", path.string()), true, path);
  return File(Handle(id, H5Fclose), path);
}

int File::descriptor() const {
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file_.get(), H5P_DEFAULT, &handle) < 0 || handle == nullptr) {
    H5Eclear2(H5E_DEFAULT);
    return -1;
  }
  return *static_cast<int*>(handle);  // the sec2 driver's file descriptor
}

std::uintmax_t File::size_on_disk() const {
  struct stat st {};
  const int fd = descriptor();
  return fd >= 0 && ::fstat(fd, &st) == 0 ? static_cast<std::uintmax_t>(st.st_size) : 0;
}

void File::reserve(std::uintmax_t bytes) {
  // HDF5 adds headers, heaps and B-tree nodes to the raw data: the caller's bytes (with the chunks
  // an append starts) plus a quarter, or the last output's growth (measured at each flush) plus a
  // quarter, whichever is more, and a margin.
  constexpr std::uintmax_t margin = 64 * 1024;
  const std::uintmax_t want = std::max(bytes + bytes / 4, last_growth_ + last_growth_ / 4) + margin;
  const std::uintmax_t size = size_on_disk();
  const auto detail = fmt::format("no room for the next output of about {} kB", (want + 1023) / 1024);
  if (const int error = injected_write_error(size + want); error != 0) throw write_failed(path_, error, detail);
  const int fd = descriptor();
  if (fd < 0) return;
  // Space set aside beyond the end (FALLOC_FL_KEEP_SIZE: the file's size stays): the output that
  // follows cannot run out of disk half-way, which would leave metadata pointing past the end of the
  // file and the whole file unreadable. A file system without fallocate just goes without.
  if (::fallocate(fd, FALLOC_FL_KEEP_SIZE, static_cast<off_t>(size), static_cast<off_t>(want)) == 0) {
    reserved_ = true;
    return;
  }
  if (errno == ENOSPC || errno == EDQUOT || errno == EFBIG) throw write_failed(path_, errno, detail);
}

void File::flush() {
  check_written(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush", file_.get());
  const std::uintmax_t size = size_on_disk();
  last_growth_ = size > flushed_size_ ? size - flushed_size_ : 0;
  flushed_size_ = size;
}

void write_file_whole(const std::filesystem::path& file, const std::function<void(const Group& root)>& fill) {
  replace_through_temporary(file, [&](const std::filesystem::path& tmp) {
    auto f = File::create(tmp);
    fill(f.root());
    f.flush();
  });
}

void set_dataset_attribute(const Group& group, const std::string& dataset, const std::string& name,
                           std::string_view value) {
  Handle set(check(H5Dopen2(group.id(), dataset.c_str(), H5P_DEFAULT), "H5Dopen2"), H5Dclose);
  Handle t = string_type(value.size());
  const std::string v(value);
  write_attribute(set.get(), name, t.get(), v.c_str());
}

}  // namespace kiln::h5
