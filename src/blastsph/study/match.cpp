/// \file match.cpp
/// Design ranking by max-pressure map similarity (docs/study.md 7): map
/// reading (CSV, PNG through libpng's simplified API), resampling, Gaussian
/// smoothing, normalised cross-correlation.
#include "blastsph/study/match.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "blastsph/analysis/json_reader.hpp"
#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"

namespace blastsph::study {

namespace fs = std::filesystem;

Raster read_sensor_map(const fs::path& csv) {
  std::vector<std::string> header;
  const auto rows = io::read_csv(csv, &header);
  if (header.size() < 5 || header[0] != "i" || header[1] != "j")
    throw std::runtime_error(fmt::format("{}:1: expected the columns i, j, two coordinates and a value (a "
                                         "sensor_maxp.csv of blastsph run)",
                                         csv.string()));
  std::size_t col = 4;
  for (std::size_t c = 2; c < header.size(); ++c)
    if (header[c] == "p_max" || header[c] == "value") {
      col = c;
      break;
    }
  if (rows.empty()) throw std::runtime_error(fmt::format("{}: no cells", csv.string()));
  int nx = 0, ny = 0;
  for (const auto& r : rows) {
    nx = std::max(nx, static_cast<int>(r[0]) + 1);
    ny = std::max(ny, static_cast<int>(r[1]) + 1);
  }
  if (static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) != rows.size())
    throw std::runtime_error(fmt::format("{}: {} rows, but i and j span {} x {} cells", csv.string(), rows.size(), nx, ny));
  Raster m;
  m.nx = nx;
  m.ny = ny;
  m.v.assign(rows.size(), std::numeric_limits<double>::quiet_NaN());
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const auto& r : rows) {
    const int i = static_cast<int>(r[0]), j = static_cast<int>(r[1]);
    if (i < 0 || j < 0 || r[0] != i || r[1] != j)
      throw std::runtime_error(fmt::format("{}: i and j must be non-negative integers", csv.string()));
    m.v[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)] = r[col];
    xmin = std::min(xmin, r[2]), xmax = std::max(xmax, r[2]);
    ymin = std::min(ymin, r[3]), ymax = std::max(ymax, r[3]);
  }
  m.x0 = xmin;
  m.y0 = ymin;
  m.dx = nx > 1 ? (xmax - xmin) / (nx - 1) : 1.0;
  m.dy = ny > 1 ? (ymax - ymin) / (ny - 1) : m.dx;
  if (nx == 1) m.dx = m.dy;
  for (double& x : m.v)
    if (!std::isfinite(x)) x = std::numeric_limits<double>::quiet_NaN();  // -inf: a cell never sampled
  return m;
}

Raster read_png_map(const fs::path& png, const Raster& plate, bool dark_high) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&img, png.c_str()) == 0)
    throw std::runtime_error(fmt::format("{}: cannot read as PNG: {}", png.string(), img.message));
  img.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> px(PNG_IMAGE_SIZE(img));
  const png_color black{0, 0, 0};
  if (png_image_finish_read(&img, &black, px.data(), 0, nullptr) == 0) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw std::runtime_error(fmt::format("{}: cannot decode the PNG: {}", png.string(), msg));
  }
  const int w = static_cast<int>(img.width), h = static_cast<int>(img.height);
  png_image_free(&img);
  if (w < 2 || h < 2) throw std::runtime_error(fmt::format("{}: a {} x {} image is too small for a map", png.string(), w, h));
  // the image covers the plate: from the outer edges of its first and last cells
  const double x_lo = plate.x0 - 0.5 * plate.dx, x_hi = plate.x0 + (plate.nx - 0.5) * plate.dx;
  const double y_lo = plate.y0 - 0.5 * plate.dy, y_hi = plate.y0 + (plate.ny - 0.5) * plate.dy;
  Raster r;
  r.nx = w;
  r.ny = h;
  r.dx = (x_hi - x_lo) / w;
  r.dy = (y_hi - y_lo) / h;
  r.x0 = x_lo + 0.5 * r.dx;
  r.y0 = y_lo + 0.5 * r.dy;
  r.v.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int row = 0; row < h; ++row)
    for (int i = 0; i < w; ++i) {
      const unsigned char* p = &px[(static_cast<std::size_t>(row) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)) * 3];
      const double lum = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
      const int j = h - 1 - row;  // the top row is the largest second coordinate
      r.v[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] = dark_high ? 1.0 - lum : lum;
    }
  return r;
}

namespace {

double bilinear(const Raster& s, double x, double y) {
  double fx = std::clamp((x - s.x0) / s.dx, 0.0, static_cast<double>(s.nx - 1));
  double fy = std::clamp((y - s.y0) / s.dy, 0.0, static_cast<double>(s.ny - 1));
  const int i = std::min(static_cast<int>(fx), std::max(s.nx - 2, 0));
  const int j = std::min(static_cast<int>(fy), std::max(s.ny - 2, 0));
  fx -= i;
  fy -= j;
  if (s.nx == 1 && s.ny == 1) return s.at(0, 0);
  const int i1 = std::min(i + 1, s.nx - 1), j1 = std::min(j + 1, s.ny - 1);
  return (1 - fx) * (1 - fy) * s.at(i, j) + fx * (1 - fy) * s.at(i1, j) + (1 - fx) * fy * s.at(i, j1) +
         fx * fy * s.at(i1, j1);
}

}  // namespace

Raster resample(const Raster& src, const Raster& grid) {
  Raster out = grid;
  out.v.assign(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny), 0.0);
  const bool same = src.nx == grid.nx && src.ny == grid.ny && std::abs(src.x0 - grid.x0) < 1e-9 * std::abs(grid.dx) * grid.nx &&
                    std::abs(src.y0 - grid.y0) < 1e-9 * std::abs(grid.dy) * grid.ny &&
                    std::abs(src.dx - grid.dx) < 1e-9 * std::abs(grid.dx) && std::abs(src.dy - grid.dy) < 1e-9 * std::abs(grid.dy);
  if (same) {
    out.v = src.v;
    return out;
  }
  std::vector<double> sum(out.v.size(), 0.0);
  std::vector<int> n(out.v.size(), 0);
  if (std::abs(src.dx) <= std::abs(grid.dx) && std::abs(src.dy) <= std::abs(grid.dy)) {
    for (int j = 0; j < src.ny; ++j)
      for (int i = 0; i < src.nx; ++i) {
        const double x = src.x0 + i * src.dx, y = src.y0 + j * src.dy;
        const long gi = std::lround((x - grid.x0) / grid.dx), gj = std::lround((y - grid.y0) / grid.dy);
        if (gi < 0 || gi >= grid.nx || gj < 0 || gj >= grid.ny) continue;
        const double v = src.at(i, j);
        if (!std::isfinite(v)) continue;
        const std::size_t k = static_cast<std::size_t>(gj) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(gi);
        sum[k] += v;
        ++n[k];
      }
  }
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(i);
      out.v[k] = n[k] > 0 ? sum[k] / n[k] : bilinear(src, grid.x0 + i * grid.dx, grid.y0 + j * grid.dy);
    }
  return out;
}

Raster smooth(const Raster& r, double sigma_cells) {
  if (!(sigma_cells > 0.0)) return r;
  const int half = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_cells)));
  std::vector<double> w(static_cast<std::size_t>(2 * half + 1));
  for (int o = -half; o <= half; ++o) w[static_cast<std::size_t>(o + half)] = std::exp(-0.5 * o * o / (sigma_cells * sigma_cells));
  auto pass = [&](const Raster& in, bool along_x) {
    Raster out = in;
    for (int j = 0; j < in.ny; ++j)
      for (int i = 0; i < in.nx; ++i) {
        double s = 0.0, sw = 0.0;
        for (int o = -half; o <= half; ++o) {
          const int ii = along_x ? i + o : i, jj = along_x ? j : j + o;
          if (ii < 0 || ii >= in.nx || jj < 0 || jj >= in.ny) continue;
          const double v = in.at(ii, jj);
          if (!std::isfinite(v)) continue;
          s += w[static_cast<std::size_t>(o + half)] * v;
          sw += w[static_cast<std::size_t>(o + half)];
        }
        out.v[static_cast<std::size_t>(j) * static_cast<std::size_t>(in.nx) + static_cast<std::size_t>(i)] =
            sw > 0.0 ? s / sw : std::numeric_limits<double>::quiet_NaN();
      }
    return out;
  };
  return pass(pass(r, true), false);
}

double normalised_cross_correlation(const Raster& a, const Raster& b) {
  if (a.v.size() != b.v.size()) throw std::invalid_argument("normalised_cross_correlation: maps of different sizes");
  double sa = 0.0, sb = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.v.size(); ++k)
    if (std::isfinite(a.v[k]) && std::isfinite(b.v[k])) sa += a.v[k], sb += b.v[k], ++n;
  if (n == 0) return 0.0;
  const double ma = sa / static_cast<double>(n), mb = sb / static_cast<double>(n);
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t k = 0; k < a.v.size(); ++k)
    if (std::isfinite(a.v[k]) && std::isfinite(b.v[k])) {
      const double da = a.v[k] - ma, db = b.v[k] - mb;
      ab += da * db, aa += da * da, bb += db * db;
    }
  if (aa <= 0.0 || bb <= 0.0) return 0.0;
  return std::clamp(ab / std::sqrt(aa * bb), -1.0, 1.0);
}

MatchResult match_designs(const fs::path& study_dir, const fs::path& target, const MatchOptions& options) {
  const fs::path table = study_dir / "designs.csv";
  if (!fs::is_regular_file(table))
    throw analysis::InputError(fmt::format("{}: no designs.csv: not a blastsph study folder", study_dir.string()));
  if (!fs::is_regular_file(target)) throw analysis::InputError(fmt::format("{}: no such target file", target.string()));
  std::vector<std::string> header;
  const auto designs = io::read_csv(table, &header);
  MatchResult m;
  if (header.size() < 2) throw analysis::InputError(fmt::format("{}:1: not a designs.csv", table.string()));
  m.parameters.assign(header.begin() + 1, header.end() - (header.back() == "status" ? 1 : 0));
  std::optional<Raster> grid, tgt;
  for (const auto& d : designs) {
    const auto k = static_cast<std::size_t>(d[0]);
    const fs::path map = study_dir / "designs" / fmt::format("{:04d}", k) / "sensor_maxp.csv";
    if (!fs::is_regular_file(map)) {
      ++m.skipped;
      continue;
    }
    const Raster own = read_sensor_map(map);
    if (!grid) {
      grid = own;
      const std::string ext = target.extension().string();
      const bool png = ext == ".png" || ext == ".PNG";
      const Raster raw = png ? read_png_map(target, *grid, options.dark_high) : read_sensor_map(target);
      tgt = smooth(resample(raw, *grid), options.smooth_cells);
    } else if (own.nx != grid->nx || own.ny != grid->ny) {
      throw analysis::InputError(fmt::format("{}: a {} x {} map, design {} has {} x {}", map.string(), own.nx, own.ny,
                                             m.rows.empty() ? 0 : m.rows.front().design, grid->nx, grid->ny));
    }
    MatchRow row;
    row.design = k;
    row.x.assign(d.begin() + 1, d.begin() + 1 + static_cast<long>(m.parameters.size()));
    row.ncc = normalised_cross_correlation(smooth(own, options.smooth_cells), *tgt);
    m.rows.push_back(std::move(row));
  }
  if (m.rows.empty())
    throw analysis::InputError(fmt::format("{}: no design has a sensor_maxp.csv (no [wall] sensor, or no design "
                                           "finished)",
                                           study_dir.string()));
  std::stable_sort(m.rows.begin(), m.rows.end(), [](const MatchRow& a, const MatchRow& b) { return a.ncc > b.ncc; });
  return m;
}

std::string write_match_tables(const MatchResult& m, const fs::path& csv, const fs::path& md, std::size_t top) {
  std::ostringstream c, t;
  c << "rank,design";
  t << "| rank | design |";
  for (const auto& p : m.parameters) c << ',' << p, t << ' ' << p << " |";
  c << ",ncc\n";
  t << " NCC |\n|---|---|";
  for (std::size_t j = 0; j < m.parameters.size(); ++j) t << "---|";
  t << "---|\n";
  std::string shown;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    const MatchRow& row = m.rows[r];
    c << r + 1 << ',' << row.design;
    std::string line = fmt::format("| {} | {:04d} |", r + 1, row.design);
    for (double x : row.x) c << ',' << fmt::format("{}", x), line += fmt::format(" {:.6g} |", x);
    c << ',' << fmt::format("{:.6f}", row.ncc) << '\n';
    line += fmt::format(" {:.4f} |\n", row.ncc);
    t << line;
    if (top == 0 || r < top) shown += line;
  }
  io::write_text_atomic(csv, c.str());
  io::write_text_atomic(md, t.str());
  const std::string head = t.str().substr(0, t.str().find('\n', t.str().find('\n') + 1) + 1);
  return head + shown;
}

}  // namespace blastsph::study
