#pragma once
/// \file pvd.hpp
/// ParaView collection file (.pvd) listing the particle snapshots of a run with
/// their times, so ParaView opens the whole series as one time-dependent source.
#include <filesystem>
#include <string>
#include <vector>

namespace blastsph::io {

/// Keeps the list of snapshots and rewrites the .pvd file after every add(),
/// atomically (temporary file + rename), so the file on disk is always a
/// complete, valid collection even while the run is going or after a crash.
class PvdWriter {
public:
  /// One snapshot of the collection.
  struct Entry {
    double time;       ///< simulation time [s]
    std::string file;  ///< path of the .vtu relative to the .pvd's folder
  };

  /// Starts a new, empty collection and writes it to `pvd_file` at once
  /// (an existing file is replaced). Throws std::runtime_error on I/O failure.
  explicit PvdWriter(std::filesystem::path pvd_file);
  /// Resumes a collection with the snapshots `entries` (restart from a
  /// checkpoint, docs/checkpoint.md) and rewrites the file at once.
  PvdWriter(std::filesystem::path pvd_file, std::vector<Entry> entries);

  /// Appends a snapshot and rewrites the file. `relative_vtu_path` is relative
  /// to the folder of the .pvd file (e.g. "particles/particles_000012.vtu").
  /// Throws std::invalid_argument for an empty path, std::runtime_error on
  /// I/O failure.
  void add(double time, const std::string& relative_vtu_path);

  /// The snapshots listed so far, in the order added.
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  /// The .pvd file being maintained.
  [[nodiscard]] const std::filesystem::path& path() const { return file_; }

private:
  void rewrite() const;

  std::filesystem::path file_;
  std::vector<Entry> entries_;
};

}  // namespace blastsph::io
