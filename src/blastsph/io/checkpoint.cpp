/// \file checkpoint.cpp
/// HDF5 reading and writing of checkpoints (docs/checkpoint.md), with the C API.
#include "blastsph/io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include <fmt/format.h>

namespace blastsph::io {

// ---- CheckpointData -------------------------------------------------------

void CheckpointData::put(const std::string& key, std::vector<double> v, std::vector<std::uint64_t> shape) {
  Item it;
  it.kind = Kind::f64;
  it.f = std::move(v);
  it.shape = std::move(shape);
  items_[key] = std::move(it);
}

void CheckpointData::put(const std::string& key, std::vector<std::int64_t> v, std::vector<std::uint64_t> shape) {
  Item it;
  it.kind = Kind::i64;
  it.i = std::move(v);
  it.shape = std::move(shape);
  items_[key] = std::move(it);
}

void CheckpointData::put_text(const std::string& key, std::string s) {
  Item it;
  it.kind = Kind::text;
  it.s = std::move(s);
  items_[key] = std::move(it);
}

const CheckpointData::Item& CheckpointData::item(const std::string& key, Kind kind) const {
  const auto p = items_.find(key);
  if (p == items_.end()) throw CheckpointError("checkpoint has no '" + key + "'");
  if (p->second.kind != kind) throw CheckpointError("checkpoint: '" + key + "' has the wrong type");
  return p->second;
}

const std::vector<double>& CheckpointData::doubles(const std::string& key) const { return item(key, Kind::f64).f; }
const std::vector<std::int64_t>& CheckpointData::ints(const std::string& key) const {
  return item(key, Kind::i64).i;
}
const std::string& CheckpointData::text(const std::string& key) const { return item(key, Kind::text).s; }

double CheckpointData::scalar(const std::string& key) const {
  const auto& v = doubles(key);
  if (v.size() != 1) throw CheckpointError("checkpoint: '" + key + "' is not a scalar");
  return v[0];
}

std::int64_t CheckpointData::integer(const std::string& key) const {
  const auto& v = ints(key);
  if (v.size() != 1) throw CheckpointError("checkpoint: '" + key + "' is not a scalar");
  return v[0];
}

// ---- HDF5 -----------------------------------------------------------------

namespace {

/// Closes an HDF5 handle with `close` at scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id; }
};

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw CheckpointError("checkpoint " + file.string() + ": " + what);
}

void check(herr_t r, const std::filesystem::path& file, const std::string& what) {
  if (r < 0) fail(file, what);
}

void write_item(hid_t f, const std::string& key, const CheckpointData::Item& it, hid_t lcpl,
                const std::filesystem::path& file) {
  if (it.kind == CheckpointData::Kind::text) {
    // fixed-length string, padded with NULs (at least one byte)
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    check(H5Tset_size(type, std::max<std::size_t>(1, it.s.size())), file, key);
    check(H5Tset_strpad(type, H5T_STR_NULLPAD), file, key);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle ds(H5Dcreate2(f, key.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (ds < 0) fail(file, "cannot create " + key);
    std::string buf = it.s;
    if (buf.empty()) buf.push_back('\0');
    check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), file, "cannot write " + key);
    return;
  }
  const bool f64 = it.kind == CheckpointData::Kind::f64;
  const std::size_t n = f64 ? it.f.size() : it.i.size();
  hsize_t dims[H5S_MAX_RANK];
  const std::size_t rank = it.shape.empty() ? 1 : it.shape.size();
  if (rank > H5S_MAX_RANK) fail(file, "bad shape of " + key);
  dims[0] = n;
  hsize_t count = 1;
  for (std::size_t k = 0; k < it.shape.size(); ++k) dims[k] = it.shape[k], count *= it.shape[k];
  if (!it.shape.empty() && count != n) fail(file, "the shape of " + key + " does not match its length");
  Handle space(H5Screate_simple(static_cast<int>(rank), dims, nullptr), H5Sclose);
  if (space < 0) fail(file, "bad shape of " + key);
  const hid_t mem = f64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
  const hid_t disk = f64 ? H5T_IEEE_F64LE : H5T_STD_I64LE;
  Handle ds(H5Dcreate2(f, key.c_str(), disk, space, lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (ds < 0) fail(file, "cannot create " + key);
  if (n > 0)
    check(H5Dwrite(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                   f64 ? static_cast<const void*>(it.f.data()) : static_cast<const void*>(it.i.data())),
          file, "cannot write " + key);
}

void fsync_path(const std::filesystem::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) fail(p, std::string("cannot open for fsync: ") + std::strerror(errno));
  const int r = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (r != 0) fail(p, std::string("fsync: ") + std::strerror(err));
}

struct ReadCtx {
  CheckpointData* d;
  const std::filesystem::path* file;
  std::string error;
};

bool read_dataset(hid_t ds, const std::string& key, CheckpointData& d) {
  Handle type(H5Dget_type(ds), H5Tclose);
  Handle space(H5Dget_space(ds), H5Sclose);
  if (type < 0 || space < 0) return false;
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_STRING) {
    const std::size_t size = H5Tget_size(type);
    if (H5Tis_variable_str(type) > 0 || size == 0) return false;
    std::string s(size, '\0');
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    if (H5Tset_size(mem, size) < 0 || H5Tset_strpad(mem, H5T_STR_NULLPAD) < 0) return false;
    if (H5Dread(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0) return false;
    while (!s.empty() && s.back() == '\0') s.pop_back();
    d.put_text(key, std::move(s));
    return true;
  }
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) return false;
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0) return false;
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) return false;
  std::vector<std::uint64_t> shape(dims.begin(), dims.end());
  if (shape.size() == 1) shape.clear();
  if (cls == H5T_FLOAT) {
    std::vector<double> v(static_cast<std::size_t>(n));
    if (n > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) return false;
    d.put(key, std::move(v), std::move(shape));
    return true;
  }
  if (cls == H5T_INTEGER) {
    std::vector<std::int64_t> v(static_cast<std::size_t>(n));
    if (n > 0 && H5Dread(ds, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) return false;
    d.put(key, std::move(v), std::move(shape));
    return true;
  }
  return false;
}

herr_t visit(hid_t group, const char* name, const H5L_info_t* info, void* op) {
  auto& ctx = *static_cast<ReadCtx*>(op);
  if (info->type != H5L_TYPE_HARD) return 0;
  Handle obj(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
  if (obj < 0) {
    ctx.error = std::string("cannot open ") + name;
    return -1;
  }
  if (H5Iget_type(obj) != H5I_DATASET) return 0;
  if (!read_dataset(obj, name, *ctx.d)) {
    ctx.error = std::string("cannot read ") + name;
    return -1;
  }
  return 0;
}

/// The HDF5 file `tmp`, closed and fsynced. The file is built in memory (HDF5
/// core driver, no backing store) and its bytes are written here with plain
/// write(2) calls: a full disk or a file-size limit is then an error of ours,
/// reported with errno, and never a failed write inside HDF5 (which leaves
/// the file open in the library and crashed it at exit, docs/checkpoint.md).
void write_file(const std::filesystem::path& tmp, const CheckpointData& d) {
  std::vector<unsigned char> image;
  {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    check(H5Pset_fapl_core(fapl, 1 << 20, 0), tmp, "memory file driver");
    Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
    if (f < 0) fail(tmp, "cannot create");
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    check(H5Pset_create_intermediate_group(lcpl, 1), tmp, "link property");
    for (const auto& [key, it] : d.items()) write_item(f, key, it, lcpl, tmp);
    check(H5Fflush(f, H5F_SCOPE_GLOBAL), tmp, "flush");
    const ssize_t size = H5Fget_file_image(f, nullptr, 0);
    if (size <= 0) fail(tmp, "cannot get the file image");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(f, image.data(), image.size()) != size) fail(tmp, "cannot copy the file image");
  }
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(tmp, std::string("cannot create: ") + std::strerror(errno));
  std::size_t done = 0;
  while (done < image.size()) {
    const ssize_t w = ::write(fd, image.data() + done, image.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = w < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(tmp, fmt::format("write failed after {} of {} bytes: {}", done, image.size(), std::strerror(err)));
    }
    done += static_cast<std::size_t>(w);
  }
  const int r = ::fsync(fd);
  const int err = errno;
  if (::close(fd) != 0 || r != 0) fail(tmp, std::string("fsync/close: ") + std::strerror(r != 0 ? err : errno));
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const CheckpointData& d) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr dumps
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  try {
    write_file(tmp, d);
  } catch (const CheckpointError&) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) fail(file, "cannot rename " + tmp.string() + " over it: " + ec.message());
  fsync_path(file.has_parent_path() ? file.parent_path() : std::filesystem::path("."), O_RDONLY | O_DIRECTORY);
}

CheckpointData read_checkpoint(const std::filesystem::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::is_regular_file(file)) fail(file, "no such file");
  if (H5Fis_hdf5(file.c_str()) <= 0) fail(file, "not an HDF5 file");
  Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (f < 0) fail(file, "cannot open");
  CheckpointData d;
  ReadCtx ctx{&d, &file, {}};
  if (H5Lvisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, &visit, &ctx) < 0)
    fail(file, ctx.error.empty() ? std::string("cannot list its datasets") : ctx.error);
  return d;
}

}  // namespace blastsph::io
