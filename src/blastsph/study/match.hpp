#pragma once
/// \file match.hpp
/// `blastsph study match STUDY_DIR TARGET` (docs/study.md 7): ranks the
/// finished designs of a study by the similarity of their max-pressure maps
/// (designs/NNNN/sensor_maxp.csv) to a target map, the normalised
/// cross-correlation after resampling the target onto the sensor grid.
///
/// A map is a raster of cell values over the sensor plate: nx x ny cells,
/// the centre of cell (0, 0) at (x0, y0), steps dx, dy, row-major with row j
/// at y0 + j dy (j grows with the plate's second in-plane axis).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace blastsph::study {

struct Raster {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0, dx = 1.0, dy = 1.0;
  std::vector<double> v;  ///< v[j * nx + i]
  [[nodiscard]] double at(int i, int j) const { return v[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]; }
};

/// A sensor map CSV as written by blastsph run (`i,j,<u>,<v>,p_max,...`:
/// grid indices, cell centre, value) or any CSV with columns i, j, two
/// coordinates and a value column named `p_max` or `value` (else the fifth
/// column). Throws std::runtime_error naming the file for a malformed one.
Raster read_sensor_map(const std::filesystem::path& csv);

/// A PNG image (greyscale or colour, 8 or 16 bit, libpng) as luminance in
/// [0, 1] (Rec. 709 weights of R, G, B; alpha ignored), laid over the
/// rectangle of `plate` (the image covers the plate exactly, its top row at
/// the largest second coordinate); `dark_high`: 1 - luminance (a blackened
/// pattern, dark where the pressure was high).
Raster read_png_map(const std::filesystem::path& png, const Raster& plate, bool dark_high);

/// `src` resampled onto the cells of `grid`: where src is at least as fine
/// as the grid, the mean of the src cells whose centres fall in each grid
/// cell; otherwise (or where none falls in it) bilinear interpolation at the
/// cell centre, clamped to src's extent.
Raster resample(const Raster& src, const Raster& grid);

/// Gaussian smoothing with standard deviation `sigma_cells` (cells, separable,
/// truncated at 3 sigma, renormalised at the edges); sigma <= 0: unchanged.
Raster smooth(const Raster& r, double sigma_cells);

/// Normalised cross-correlation sum (a - abar)(b - bbar) / sqrt(sum (a - abar)^2
/// sum (b - bbar)^2) over the cells where both are finite; in [-1, 1]; 0 if
/// either is constant. The rasters must have the same cell count.
double normalised_cross_correlation(const Raster& a, const Raster& b);

/// One design's score.
struct MatchRow {
  std::size_t design = 0;
  std::vector<double> x;  ///< its parameters (designs.csv)
  double ncc = 0.0;
};

struct MatchOptions {
  double smooth_cells = 2.0;   ///< Gaussian sigma applied to both maps
  bool dark_high = false;      ///< PNG target: dark = high pressure
};

struct MatchResult {
  std::vector<std::string> parameters;  ///< parameter names (designs.csv columns)
  std::vector<MatchRow> rows;           ///< best first
  std::size_t skipped = 0;              ///< designs without a sensor_maxp.csv
};

/// Ranks the designs of the study folder whose designs/NNNN/sensor_maxp.csv
/// exists against TARGET (.png, else a CSV as read_sensor_map). Throws
/// std::runtime_error / analysis::InputError for a missing designs.csv, no
/// design map, or an unreadable target.
MatchResult match_designs(const std::filesystem::path& study_dir, const std::filesystem::path& target,
                          const MatchOptions& options);

/// Writes the ranked table as CSV (rank, design, parameters, ncc) and
/// Markdown; returns the Markdown (the first `top` rows; 0: all).
std::string write_match_tables(const MatchResult& m, const std::filesystem::path& csv, const std::filesystem::path& md,
                               std::size_t top);

}  // namespace blastsph::study
