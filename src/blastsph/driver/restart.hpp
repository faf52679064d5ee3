#pragma once
/// \file restart.hpp
/// `blastsph run --restart DIR` (docs/checkpoint.md): the checkpoint of a
/// run folder read and checked before anything is built, and the names that
/// the driver and the checkpoint share.
#include <filesystem>
#include <string>

#include "blastsph/io/checkpoint.hpp"

namespace blastsph {

inline constexpr const char* kCheckpointFile = "checkpoint.h5";
inline constexpr const char* kCheckpointFormat = "blastsph checkpoint";
inline constexpr std::int64_t kCheckpointVersion = 1;

/// A run folder and its checkpoint.
struct RestartInput {
  std::filesystem::path dir;
  io::CheckpointData data;
};

/// Reads DIR/checkpoint.h5 and checks that it is a blastsph checkpoint whose
/// records (the CSVs of the folder) are at least as long as it says. Throws
/// io::CheckpointError with a message for the user.
inline RestartInput read_restart(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw io::CheckpointError("'" + dir.string() + "' is not a folder");
  const fs::path file = dir / kCheckpointFile;
  if (!fs::exists(file))
    throw io::CheckpointError("'" + dir.string() + "' holds no " + kCheckpointFile +
                              " (written by [output] checkpoint_every / checkpoint_every_wall_s and on "
                              "SIGINT / SIGTERM; docs/checkpoint.md)");
  RestartInput r{dir, io::read_checkpoint(file)};
  const io::CheckpointData& c = r.data;
  if (!c.has("meta/format") || c.text("meta/format") != kCheckpointFormat)
    throw io::CheckpointError(file.string() + " is not a blastsph checkpoint");
  if (c.integer("meta/version") != kCheckpointVersion)
    throw io::CheckpointError(file.string() + " has checkpoint version " + std::to_string(c.integer("meta/version")) +
                              ", this blastsph reads version " + std::to_string(kCheckpointVersion));
  const std::pair<const char*, const char*> records[] = {{"records/energy_bytes", "energy.csv"},
                                                         {"gauges/csv_bytes", "gauges.csv"},
                                                         {"front/csv_bytes", "front.csv"},
                                                         {"front/profiles_bytes", "front_profiles.csv"},
                                                         {"sensor/csv_bytes", "sensor.csv"}};
  for (const auto& [key, name] : records) {
    if (!c.has(key) || c.integer(key) < 0) continue;
    std::error_code ec;
    const auto size = fs::file_size(dir / name, ec);
    if (ec || size < static_cast<std::uintmax_t>(c.integer(key)))
      throw io::CheckpointError("the record " + (dir / name).string() + (ec ? " is missing" : " is shorter than") +
                                (ec ? "" : " the checkpoint's") + "; the folder does not belong to its checkpoint");
  }
  return r;
}

}  // namespace blastsph
