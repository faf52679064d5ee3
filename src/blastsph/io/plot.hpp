#pragma once
/// \file plot.hpp
/// PNG line plots of CSV columns, drawn by `tools/plot_csv.py` with matplotlib
/// (Debian's python3-matplotlib, run by /usr/bin/python3 with the Agg
/// backend). Plots are a convenience: when Python, matplotlib or the script is
/// missing, the run goes on with a one-line warning.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace blastsph::io {

/// Folder holding plot_csv.py: $BLASTSPH_TOOLS_DIR if set and non-empty, else,
/// relative to the running executable (/proc/self/exe, symlinks resolved),
/// the first of `EXE_DIR/tools` (the build tree, where CMake copies tools/*.py)
/// and `EXE_DIR/../share/blastsph/tools` (an installed prefix) that holds
/// plot_csv.py; empty if neither does.
std::filesystem::path tools_dir();

/// Plots `y_columns` of `csv` against `x_column` into `png`.
///
/// \param log_y  logarithmic y axis
/// \returns true if the PNG was written; false (after printing one warning
///          line to stderr, never throwing) if /usr/bin/python3, matplotlib or
///          the script is missing, or the script failed (e.g. unknown column).
bool plot_csv(const std::filesystem::path& csv, const std::filesystem::path& png,
              const std::string& x_column, const std::vector<std::string>& y_columns,
              const std::string& title, const std::string& xlabel, const std::string& ylabel,
              bool log_y = false);

/// Polar plot of `r_columns` of `csv` against `angle_column` (degrees) into
/// `png`, e.g. peak pressure against the angle around a charge. `rlabel`
/// describes the radius (quantity and unit). Same failure behaviour as plot_csv.
bool plot_csv_polar(const std::filesystem::path& csv, const std::filesystem::path& png,
                    const std::string& angle_column, const std::vector<std::string>& r_columns,
                    const std::string& title, const std::string& rlabel, bool log_r = false);

/// Draws a field picture (docs/deck.md section 19) with tools/field_image.py
/// from `csv` (columns x, y, value, spacing) into `png`; `options` are passed
/// as --name=value (geometry, field_label, title, units, colormap, vmin,
/// vmax, region). Same failure behaviour as plot_csv.
bool draw_field_image(const std::filesystem::path& csv, const std::filesystem::path& png,
                      const std::vector<std::pair<std::string, std::string>>& options);

/// Runs any plotting script of the tools folder, `tools/<script>`, with
/// `options` passed as --name=value, for pictures the functions above do not
/// draw (e.g. tools/study_plot.py, docs/study.md). Same failure behaviour as
/// plot_csv.
bool run_plot_script(const std::string& script, const std::filesystem::path& png,
                     const std::vector<std::pair<std::string, std::string>>& options);

}  // namespace blastsph::io
