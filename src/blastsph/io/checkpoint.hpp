#pragma once
/// \file checkpoint.hpp
/// The checkpoint of a run (docs/checkpoint.md): a flat, named set of arrays
/// (doubles, 64-bit integers) and strings, filled by the parts of a run that
/// carry state from step to step (particles, solver, recorders), and its
/// HDF5 file. A key "a/b/c" is the dataset c in the group a/b. Only
/// checkpoint.cpp sees HDF5.
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "blastsph/core/vec.hpp"

namespace blastsph::io {

/// A missing, unreadable or inconsistent checkpoint.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CheckpointData {
 public:
  enum class Kind { f64, i64, text };
  struct Item {
    Kind kind = Kind::f64;
    std::vector<double> f;
    std::vector<std::int64_t> i;
    std::string s;
    std::vector<std::uint64_t> shape;  ///< dims (row-major); empty: 1-D of the data's length
  };

  void put(const std::string& key, std::vector<double> v, std::vector<std::uint64_t> shape = {});
  void put(const std::string& key, std::vector<std::int64_t> v, std::vector<std::uint64_t> shape = {});
  void put(const std::string& key, double v) { put(key, std::vector<double>{v}); }
  void put_int(const std::string& key, std::int64_t v) { put(key, std::vector<std::int64_t>{v}); }
  void put_text(const std::string& key, std::string s);
  template <int D>
  void put_vecs(const std::string& key, const std::vector<Vec<D>>& a) {
    std::vector<double> f;
    f.reserve(a.size() * D);
    for (const auto& x : a)
      for (int k = 0; k < D; ++k) f.push_back(x[k]);
    put(key, std::move(f), {a.size(), static_cast<std::uint64_t>(D)});
  }

  bool has(const std::string& key) const { return items_.count(key) != 0; }
  /// These throw CheckpointError naming the key if it is missing or of
  /// another kind (or, for the scalars, not of length 1).
  const std::vector<double>& doubles(const std::string& key) const;
  const std::vector<std::int64_t>& ints(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  double scalar(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  template <int D>
  std::vector<Vec<D>> vecs(const std::string& key) const {
    const std::vector<double>& f = doubles(key);
    if (f.size() % D != 0) throw CheckpointError("checkpoint: '" + key + "' is not an array of vectors");
    std::vector<Vec<D>> a(f.size() / D);
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int k = 0; k < D; ++k) a[i][k] = f[i * D + static_cast<std::size_t>(k)];
    return a;
  }

  const std::map<std::string, Item>& items() const { return items_; }
  std::map<std::string, Item>& items() { return items_; }

 private:
  const Item& item(const std::string& key, Kind kind) const;
  std::map<std::string, Item> items_;
};

/// Writes `d` to `file` atomically: into `file`.tmp, fsync, rename over
/// `file`, fsync the folder; a crash leaves either the previous checkpoint
/// or the new one. Throws CheckpointError.
void write_checkpoint(const std::filesystem::path& file, const CheckpointData& d);

/// Reads every dataset of a checkpoint file. Throws CheckpointError if the
/// file is missing, is not HDF5 or a dataset cannot be read.
CheckpointData read_checkpoint(const std::filesystem::path& file);

}  // namespace blastsph::io
