#pragma once
/// \file run_driver.hpp
/// `blastsph run`: deck -> scene -> solver loop -> output folder.
/// Exit codes: 0 finished, 2 bad input (nothing written), 3 the run went
/// unstable (last good state written, summary.json status "failed"),
/// 130 / 143 interrupted by SIGINT / SIGTERM (state and records written,
/// status "interrupted", a checkpoint written: docs/checkpoint.md,
/// driver/stop_signal.hpp), 1 any other error.
#include <optional>
#include <string>

namespace blastsph {

struct RunOptions {
  std::string deck;
  std::string out_dir;   ///< empty: runs/<case name>
  int threads = 0;       ///< 0: OpenMP default
  double scale = 1.0;
  bool force = false;    ///< overwrite an existing output folder
  bool quiet = false;    ///< no progress lines
  /// Run folder to continue from its checkpoint (docs/checkpoint.md); the
  /// deck, scale and output folder then come from the checkpoint. Exit 2 if
  /// the folder has no readable checkpoint.
  std::string restart;
};

int run_deck(const RunOptions& opt);

/// `blastsph check`: validate the deck, build the particles, print a summary.
int check_deck(const std::string& deck, double scale);

/// Default output folder for a deck: runs/<parent folder> for .../case.toml,
/// else runs/<file stem>.
std::string default_output_dir(const std::string& deck);

}  // namespace blastsph
