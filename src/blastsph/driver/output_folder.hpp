#pragma once
/// \file output_folder.hpp
/// The output folder of a run: refuses to overwrite an existing non-empty
/// folder unless forced, and keeps summary.json saying whether the run is
/// running, finished or failed (a folder whose status is not "finished" is
/// never mistaken for a complete result).
#include <filesystem>
#include <stdexcept>
#include <string>

#include "blastsph/io/json.hpp"

namespace blastsph {

struct OutputFolderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputFolder {
 public:
  OutputFolder(const std::filesystem::path& dir, bool force) : dir_(dir) {
    namespace fs = std::filesystem;
    if (fs::exists(dir) && !fs::is_directory(dir))
      throw OutputFolderError("output path '" + dir.string() + "' exists and is not a folder");
    if (fs::exists(dir) && !fs::is_empty(dir)) {
      if (!force)
        throw OutputFolderError("output folder '" + dir.string() +
                                "' already holds results; choose another with -o or pass --force to overwrite");
      // --force replaces an earlier run, never an arbitrary folder (which
      // could hold the deck itself): it must have a run's summary.json
      if (!fs::exists(dir / "summary.json"))
        throw OutputFolderError("output folder '" + dir.string() +
                                "' is not empty and holds no summary.json, so it is not a blastsph run; "
                                "--force only replaces earlier runs: choose another folder with -o");
      fs::remove_all(dir);
    }
    fs::create_directories(dir);
  }
  /// An existing run's folder, kept as it is (restart from its checkpoint,
  /// docs/checkpoint.md).
  struct Existing {};
  OutputFolder(const std::filesystem::path& dir, Existing) : dir_(dir) {
    if (!std::filesystem::is_directory(dir)) throw OutputFolderError("'" + dir.string() + "' is not a folder");
  }
  const std::filesystem::path& path() const { return dir_; }
  void write_summary(const io::JsonObject& s) const { io::write_text_atomic(dir_ / "summary.json", s.dump(2) + "\n"); }

 private:
  std::filesystem::path dir_;
};

}  // namespace blastsph
