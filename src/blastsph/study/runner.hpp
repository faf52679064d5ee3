#pragma once
/// \file runner.hpp
/// Runs a study's designs (docs/study.md 6): each design is an independent
/// `blastsph run decks/NNNN.toml -o designs/NNNN --threads T -q`, `jobs` at a
/// time. Finished designs (summary.json status "finished") are skipped,
/// failed ones (status "failed": a guard tripped) are not rerun, anything
/// else (never started, or killed while running) is deleted and rerun. After
/// every design designs.csv and responses.csv are rewritten. A run killed by
/// a signal takes its design runs with it (they get SIGKILL when the study
/// process dies), so a restart finds no stray writer in a design folder.
#include <cstddef>
#include <filesystem>
#include <optional>

#include "blastsph/study/study_folder.hpp"

namespace blastsph::study {

/// Options of one runner call.
struct RunnerOptions {
  std::filesystem::path executable;        ///< the blastsph program
  int jobs = 1;                            ///< designs at a time
  std::optional<std::size_t> only;         ///< --design K: that design alone (rerun even if finished)
  bool quiet = false;                      ///< no progress lines
  int rank = 0;                            ///< under an MPI launcher (ranks.hpp): this rank runs the
  int size = 1;                            ///< designs k with k % size == rank; tables rewritten under the folder lock
};

/// Outcome of a runner call.
struct RunnerResult {
  std::size_t finished = 0;   ///< designs finished after the call (all of them)
  std::size_t failed = 0;     ///< designs whose run failed a guard (exit 3)
  std::size_t errors = 0;     ///< runs that exited with 1, 2 or a signal
  std::size_t ran = 0;        ///< runs started by this call
  bool bad_deck = false;      ///< a run exited with 2 (deck error): no new run was started after it
};

/// Runs the designs that need it; prints one progress line per design that
/// ends (`study: 5/12 designs done (0 failed), 2 running, ETA 0:00:31`;
/// with size > 1 prefixed `study[rank R/S]:`, and a line
/// `study[rank R/S]: design NNNN ended with exit E` before it).
RunnerResult run_designs(const StudySpec& spec, const Designs& designs, const StudyFolder& folder,
                         const RunnerOptions& options);

}  // namespace blastsph::study
