#include "kiln/io/hdf5.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace kiln::h5 {

namespace {

hid_t check(hid_t id, std::string_view what) {
  if (id < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
  return id;
}

void check_status(herr_t status, std::string_view what) {
  if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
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
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  Handle attr(check(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT), "H5Acreate2"),
              H5Aclose);
  check_status(H5Awrite(attr.get(), type, value), "H5Awrite");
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
  Handle set(check(H5Dcreate2(group, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "H5Dcreate2"),
             H5Dclose);
  if (count > 0) check_status(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "H5Dwrite");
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
  return Handle(check(H5Dcreate2(parent, name.c_str(), type, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT),
                      fmt::format("create dataset '{}'", name)),
                H5Dclose);
}

// Appends `rows` rows (rank 2) or `rows` elements (rank 1, columns == 0) after `done`.
void append_extendible(hid_t dataset, hid_t type, std::size_t columns, hsize_t done, hsize_t rows, const void* data) {
  if (rows == 0) return;
  const int rank = columns == 0 ? 1 : 2;
  const hsize_t new_dims[2] = {done + rows, columns};
  check_status(H5Dset_extent(dataset, new_dims), "H5Dset_extent");
  Handle file_space(check(H5Dget_space(dataset), "H5Dget_space"), H5Sclose);
  const hsize_t start[2] = {done, 0};
  const hsize_t count[2] = {rows, columns};
  check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  Handle mem_space(check(H5Screate_simple(rank, count, nullptr), "H5Screate_simple"), H5Sclose);
  check_status(H5Dwrite(dataset, type, mem_space.get(), file_space.get(), H5P_DEFAULT, data), "H5Dwrite");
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
  const hsize_t chunk_rows = std::max<hsize_t>(1, 8192 / std::max<std::size_t>(columns, 1));
  const hsize_t chunk[2] = {chunk_rows, std::max<std::size_t>(columns, 1)};
  check_status(H5Pset_chunk(props.get(), 2, chunk), "H5Pset_chunk");
  dataset_ = Handle(check(H5Dcreate2(parent.id(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                                     props.get(), H5P_DEFAULT),
                          "H5Dcreate2"),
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
  t.rows_ = dims[0];
  t.columns_ = dims[1];
  return t;
}

void GrowingTable::append(std::span<const double> row) {
  if (row.size() != columns_)
    throw std::invalid_argument(fmt::format("GrowingTable: row of {} values, table has {} columns", row.size(), columns_));
  const hsize_t new_dims[2] = {rows_ + 1, columns_};
  check_status(H5Dset_extent(dataset_.get(), new_dims), "H5Dset_extent");
  Handle file_space(check(H5Dget_space(dataset_.get()), "H5Dget_space"), H5Sclose);
  const hsize_t start[2] = {rows_, 0};
  const hsize_t count[2] = {1, columns_};
  check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  Handle mem_space = simple_space({1, columns_});
  if (columns_ > 0)
    check_status(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, row.data()),
                 "H5Dwrite");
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
  return Group(Handle(check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                            fmt::format("create group '{}'", name)),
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

File::File(Handle file) : file_(std::move(file)), root_(Handle(check(H5Gopen2(file_.get(), "/", H5P_DEFAULT), "open /"), H5Gclose)) {}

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
  const Handle fapl = writing_access();
  return File(Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                           fmt::format("create '{}'", path.string())),
                     H5Fclose));
}

File File::open_read(const std::filesystem::path& path) {
  return File(Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), fmt::format("open '{}'", path.string())),
                     H5Fclose));
}

File File::open_write(const std::filesystem::path& path) {
  const Handle fapl = writing_access();
  return File(Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), fmt::format("open '{}'", path.string())),
                     H5Fclose));
}

void File::flush() const { H5Fflush(file_.get(), H5F_SCOPE_GLOBAL); }

void set_dataset_attribute(const Group& group, const std::string& dataset, const std::string& name,
                           std::string_view value) {
  Handle set(check(H5Dopen2(group.id(), dataset.c_str(), H5P_DEFAULT), "H5Dopen2"), H5Dclose);
  Handle t = string_type(value.size());
  const std::string v(value);
  write_attribute(set.get(), name, t.get(), v.c_str());
}

}  // namespace kiln::h5
