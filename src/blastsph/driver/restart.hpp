#pragma once
/// \file restart.hpp
/// `blastsph run --restart DIR` (docs/checkpoint.md): the checkpoint of a
/// run folder read and checked before anything is built, the names that the
/// driver and the checkpoint share, and the run-level parts of a checkpoint
/// (format, deck, particles.pvd entries).
#include <filesystem>
#include <string>
#include <vector>

#include "blastsph/io/checkpoint.hpp"
#include "blastsph/io/pvd.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

inline constexpr const char* kCheckpointFile = "checkpoint.h5";
inline constexpr const char* kCheckpointFormat = "blastsph checkpoint";
inline constexpr std::int64_t kCheckpointVersion = 1;

/// meta/ (format, version, `writer`: the blastsph version) and deck/: the
/// deck text as read, its file name, scale and geometry (what a restart
/// parses again) and the resolved deck for the record.
inline void save_header(io::CheckpointData& c, const std::string& writer, const std::string& deck_text,
                        const ParsedDeck& parsed) {
  c.put_text("meta/format", kCheckpointFormat);
  c.put_int("meta/version", kCheckpointVersion);
  c.put_text("meta/blastsph", writer);
  c.put_text("deck/source", deck_text);
  c.put_text("deck/file", parsed.spec.deck_file);
  c.put("deck/scale", parsed.spec.scale);
  c.put_text("deck/geometry", parsed.spec.geometry);
  c.put_text("deck/resolved", parsed.deck.resolved_text());
}

/// The snapshots of particles.pvd: run/pvd_times, run/pvd_files (one a line).
inline void save_pvd_entries(const std::vector<io::PvdWriter::Entry>& entries, io::CheckpointData& c) {
  std::vector<double> t;
  std::string f;
  for (const auto& e : entries) {
    t.push_back(e.time);
    f += (f.empty() ? "" : "\n") + e.file;
  }
  c.put("run/pvd_times", std::move(t));
  c.put_text("run/pvd_files", f);
}

inline std::vector<io::PvdWriter::Entry> load_pvd_entries(const io::CheckpointData& c) {
  const std::vector<double>& t = c.doubles("run/pvd_times");
  const std::string& files = c.text("run/pvd_files");
  std::vector<io::PvdWriter::Entry> e;
  for (std::size_t a = 0, b = 0; a < files.size(); a = b + 1) {
    b = files.find('\n', a);
    if (b == std::string::npos) b = files.size();
    e.push_back({e.size() < t.size() ? t[e.size()] : 0.0, files.substr(a, b - a)});
  }
  if (e.size() != t.size()) throw io::CheckpointError("checkpoint: run/pvd_times does not match run/pvd_files");
  return e;
}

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
