// Checkpoint files (see checkpoint.hpp): one HDF5 dataset per variable,
// written into a temporary file that replaces the last checkpoint in one
// rename, so that a kill while writing leaves the previous one intact.
#include "cs/io/checkpoint.hpp"

#include "cs/io/sha256.hpp"
#include "hdf5_handle.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace cs::io {

namespace {

using checkpoint_detail::Kind;

hid_t file_type(Kind k) {
  switch (k) {
    case Kind::f64: return H5T_NATIVE_DOUBLE;
    case Kind::i64: return H5T_NATIVE_INT64;
    case Kind::i32: return H5T_NATIVE_INT32;
    case Kind::u8:
    case Kind::bytes: return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_UINT8;
}

void write_int_attribute(hid_t obj, const char* name, long long value, const std::string& what) {
  const hdf5::Handle space = hdf5::owned(H5Screate(H5S_SCALAR), H5Sclose, what);
  const hdf5::Handle attr = hdf5::owned(
      H5Acreate2(obj, name, H5T_NATIVE_LLONG, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, what);
  hdf5::check(H5Awrite(attr.get(), H5T_NATIVE_LLONG, &value), what);
}

long long read_int_attribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return -1;
  const hdf5::Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  long long value = -1;
  if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_LLONG, &value) < 0) return -1;
  return value;
}

/// The checksum of a dataset: SHA-256 of its elements as this binary holds
/// them, a 64-character string attribute. A bit flipped anywhere in the
/// data, or an edit that keeps the attributes, no longer matches.
constexpr const char* kChecksum = "sha256";

void write_checksum(hid_t obj, const void* data, std::size_t bytes, const std::string& what) {
  const std::string sum = sha256_hex({static_cast<const char*>(data), bytes});
  const hdf5::Handle type = hdf5::owned(H5Tcopy(H5T_C_S1), H5Tclose, what);
  hdf5::check(H5Tset_size(type.get(), sum.size()), what);
  hdf5::check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), what);  // 64 characters, no terminator
  const hdf5::Handle space = hdf5::owned(H5Screate(H5S_SCALAR), H5Sclose, what);
  const hdf5::Handle attr = hdf5::owned(
      H5Acreate2(obj, kChecksum, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, what);
  hdf5::check(H5Awrite(attr.get(), type.get(), sum.data()), what);
}

/// The stored checksum, empty when there is none or it is not 64 characters.
std::string read_checksum(hid_t obj) {
  if (H5Aexists(obj, kChecksum) <= 0) return {};
  const hdf5::Handle attr(H5Aopen(obj, kChecksum, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) return {};
  // Read in the attribute's own type (null-terminated or null-padded, as
  // the writer chose): a conversion could cut the 64th character.
  const hdf5::Handle stored(H5Aget_type(attr.get()), H5Tclose);
  if (!stored.valid() || H5Tget_class(stored.get()) != H5T_STRING ||
      H5Tis_variable_str(stored.get()) != 0 || H5Tget_size(stored.get()) != 64)
    return {};
  std::string sum(64, '\0');
  if (H5Aread(attr.get(), stored.get(), sum.data()) < 0) return {};
  return sum;
}

void sync_file(const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

// ---------------------------------------------------------------- writing

struct CheckpointWriter::Impl {
  std::filesystem::path file, tmp;
  hdf5::Handle h5;
};

CheckpointWriter::CheckpointWriter(std::filesystem::path file) : impl_(std::make_unique<Impl>()) {
  hdf5::init();
  impl_->file = std::move(file);
  impl_->tmp = impl_->file.string() + ".tmp";
  impl_->h5 = hdf5::owned(H5Fcreate(impl_->tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                          H5Fclose, "create the checkpoint " + impl_->tmp.string());
}

CheckpointWriter::~CheckpointWriter() {
  if (impl_->h5.valid()) {  // not committed: an exception on the way
    impl_->h5.close();
    std::error_code ignored;
    std::filesystem::remove(impl_->tmp, ignored);
  }
}

void CheckpointWriter::put(const std::string& name, const void* data, std::size_t count,
                           std::size_t bytes, Kind kind) {
  const std::string what = "write " + name + " into the checkpoint " + impl_->tmp.string();
  const hsize_t n = kind == Kind::bytes ? count * bytes : count;
  const hdf5::Handle space = hdf5::owned(H5Screate_simple(1, &n, nullptr), H5Sclose, what);
  const hdf5::Handle set = hdf5::owned(H5Dcreate2(impl_->h5.get(), name.c_str(), file_type(kind),
                                                  space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                       H5Dclose, what);
  if (n > 0) hdf5::check(H5Dwrite(set.get(), file_type(kind), H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
  write_int_attribute(set.get(), "element_bytes", static_cast<long long>(bytes), what);
  write_int_attribute(set.get(), "kind", static_cast<long long>(kind), what);
  write_checksum(set.get(), data, count * bytes, what);
}

void CheckpointWriter::commit() {
  const std::string what = "close the checkpoint " + impl_->tmp.string();
  hdf5::check(H5Fflush(impl_->h5.get(), H5F_SCOPE_GLOBAL), what);
  if (!impl_->h5.close()) hdf5::check(-1, what);
  sync_file(impl_->tmp);
  std::error_code ec;
  std::filesystem::rename(impl_->tmp, impl_->file, ec);
  if (ec) {
    std::filesystem::remove(impl_->tmp, ec);
    throw std::runtime_error("cannot put the checkpoint in place at " + impl_->file.string() + ": " +
                             ec.message());
  }
  sync_file(impl_->file.parent_path());
}

// ---------------------------------------------------------------- reading

struct CheckpointReader::Impl {
  std::filesystem::path file;
  hdf5::Handle h5;
};

CheckpointReader::CheckpointReader(std::filesystem::path file) : impl_(std::make_unique<Impl>()) {
  hdf5::init();
  impl_->file = std::move(file);
  impl_->h5 = hdf5::Handle(H5Fopen(impl_->file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!impl_->h5.valid())
    throw std::runtime_error("checkpoint " + impl_->file.string() + ": cannot be opened as HDF5");
}

CheckpointReader::~CheckpointReader() = default;

const std::filesystem::path& CheckpointReader::file() const { return impl_->file; }

bool CheckpointReader::has(const std::string& name) const {
  return H5Lexists(impl_->h5.get(), name.c_str(), H5P_DEFAULT) > 0;
}

void CheckpointReader::fail(const std::string& name, const std::string& why) const {
  throw std::runtime_error("checkpoint " + impl_->file.string() + ": " + name + " " + why);
}

void CheckpointReader::fail(const std::string& fault) const {
  const std::size_t space = fault.find(' ');
  fail(fault.substr(0, space), space == std::string::npos ? "" : fault.substr(space + 1));
}

std::size_t CheckpointReader::count(const std::string& name, std::size_t bytes, Kind kind) const {
  if (!has(name)) fail(name, "is missing (written by another version of csbench?)");
  const hdf5::Handle set(H5Dopen2(impl_->h5.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail(name, "cannot be opened");
  if (read_int_attribute(set.get(), "kind") != static_cast<long long>(kind) ||
      read_int_attribute(set.get(), "element_bytes") != static_cast<long long>(bytes))
    fail(name, "has another type or element size than this csbench expects");
  const hdf5::Handle space(H5Dget_space(set.get()), H5Sclose);
  hsize_t n = 0;
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1 ||
      H5Sget_simple_extent_dims(space.get(), &n, nullptr) < 0)
    fail(name, "is not a one-dimensional array");
  // No dataset holds more than the file: a flipped dimension must not
  // become a resize to petabytes.
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(impl_->file, ec);
  const hsize_t element = kind == Kind::bytes ? 1 : bytes;
  if (ec || n > file_bytes / element) fail(name, "claims more elements than the file holds");
  if (kind == Kind::bytes) {
    if (n % bytes != 0) fail(name, "holds a partial element");
    return static_cast<std::size_t>(n / bytes);
  }
  return static_cast<std::size_t>(n);
}

void CheckpointReader::get(const std::string& name, void* data, std::size_t bytes, Kind kind) const {
  const hdf5::Handle set(H5Dopen2(impl_->h5.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail(name, "cannot be opened");
  const std::string stored = read_checksum(set.get());
  if (stored.empty()) fail(name, "has no checksum (not a checkpoint of this csbench)");
  // Read as the type this binary expects, whatever the file declares: HDF5
  // converts, and the checksum tells whether the values are the ones written.
  // Into a buffer first: a refused dataset leaves its variable as it was.
  std::string buffer(bytes, '\0');
  if (bytes > 0 && H5Dread(set.get(), file_type(kind), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0)
    fail(name, "cannot be read");
  if (sha256_hex(buffer) != stored)
    fail(name, "does not match its checksum (the file is damaged or was edited)");
  if (bytes > 0) std::memcpy(data, buffer.data(), bytes);
}

}  // namespace cs::io
