#pragma once
/// \file gauge_recorder.hpp
/// Point gauges (docs/theory/sph.md 14): at fixed positions, every step, the pressure
/// by kernel-normalised interpolation from one material,
///   p(x) = sum_j V_j p_j W(|x - x_j|, h_j) / sum_j V_j W(|x - x_j|, h_j),
/// V_j = m_j/rho_j (in RZ the area m_j/(2 pi r_j rho_j) of the meridian
/// plane, with the 2D kernel in (r, z)); a gauge no particle reaches reads
/// p_ambient. Writes gauges.csv (time, one column per gauge) every step, and
/// at the end gauge_summary.csv (peak pressure and its time, arrival time,
/// positive-phase impulse I = integral of max(p - p_ambient, 0) dt) and
/// gauges.png. save() / resume(): the checkpoint of this state
/// (docs/checkpoint.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

#include "blastsph/core/kernel.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/io/checkpoint.hpp"
#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/io/plot.hpp"
#include "blastsph/physics/rz_area.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

template <int D>
class GaugeRecorder {
 public:
  GaugeRecorder(const RunSpec& spec) : spec_(spec), rz_(spec.geometry == "rz") {
    const std::size_t n = spec.gauges.size();
    peak_.assign(n, -std::numeric_limits<double>::infinity());
    t_peak_.assign(n, 0.0);
    impulse_.assign(n, 0.0);
    last_.assign(n, 0.0);
  }
  bool enabled() const { return !spec_.gauges.empty(); }

  void open(const std::filesystem::path& dir) {
    dir_ = dir;
    csv_ = std::make_unique<io::CsvWriter>(dir / "gauges.csv", columns());
  }

  /// Into a checkpoint: the samples so far, peaks, impulses, the last sample
  /// and the length of gauges.csv (flushed).
  void save(io::CheckpointData& c) {
    const std::size_t G = spec_.gauges.size();
    c.put("gauges/peak", peak_);
    c.put("gauges/peak_time", t_peak_);
    c.put("gauges/impulse", impulse_);
    c.put("gauges/last", last_);
    std::vector<double> h;
    h.reserve(history_.size() * (G + 1));
    for (const auto& row : history_) h.insert(h.end(), row.begin(), row.end());
    c.put("gauges/history", std::move(h), {history_.size(), G + 1});
    c.put("gauges/t_last", t_last_);
    c.put_int("gauges/have_last", have_last_ ? 1 : 0);
    c.put_int("gauges/rows", rows_);
    c.put_int("gauges/csv_bytes", static_cast<std::int64_t>(csv_->flushed_bytes()));
  }

  /// Restart: the state save() stored, and gauges.csv in `dir` cut back to
  /// its length then and appended to. Throws io::CheckpointError.
  void resume(const std::filesystem::path& dir, const io::CheckpointData& c) {
    const std::size_t G = spec_.gauges.size();
    auto sized = [&](const char* key) {
      const std::vector<double>& v = c.doubles(std::string("gauges/") + key);
      if (v.size() != G) throw io::CheckpointError(std::string("checkpoint: gauges/") + key + " does not match the gauges");
      return v;
    };
    peak_ = sized("peak");
    t_peak_ = sized("peak_time");
    impulse_ = sized("impulse");
    last_ = sized("last");
    const std::vector<double>& h = c.doubles("gauges/history");
    if (h.size() % (G + 1) != 0) throw io::CheckpointError("checkpoint: gauges/history does not match the gauges");
    history_.clear();
    for (std::size_t k = 0; k < h.size(); k += G + 1)
      history_.emplace_back(h.begin() + static_cast<std::ptrdiff_t>(k), h.begin() + static_cast<std::ptrdiff_t>(k + G + 1));
    t_last_ = c.scalar("gauges/t_last");
    have_last_ = c.integer("gauges/have_last") != 0;
    rows_ = static_cast<long>(c.integer("gauges/rows"));
    dir_ = dir;
    csv_ = std::make_unique<io::CsvWriter>(dir / "gauges.csv", columns(),
                                           static_cast<std::uintmax_t>(c.integer("gauges/csv_bytes")),
                                           history_.size());
  }

  void record(double t, const Particles<D>& P) {
    const std::size_t G = spec_.gauges.size();
    std::vector<double> num(G, 0.0), den(G, 0.0);
    for (std::size_t j = 0; j < P.size(); ++j) {
      if (!P.active[j]) continue;
      const double reach = kernel::kappa * P.h[j];
      // meridian-plane area in RZ: m / eta, eta = 2 pi r rho
      const double vol = P.m[j] / (rz_ ? physics::area_density(std::max(P.x[j][0], 1e-300), P.rho[j]) : P.rho[j]);
      for (std::size_t g = 0; g < G; ++g) {
        const GaugeSpec& gs = spec_.gauges[g];
        if (gs.material >= 0 && P.mat[j] != gs.material) continue;
        double r2 = 0.0;
        for (int k = 0; k < D; ++k) {
          const double d = P.x[j][k] - gs.position[static_cast<std::size_t>(k)];
          r2 += d * d;
        }
        if (r2 >= reach * reach) continue;
        const double w = vol * kernel::CubicSpline<D>::w(std::sqrt(r2), P.h[j]);
        num[g] += w * P.p[j];
        den[g] += w;
      }
    }
    std::vector<double> row = {t};
    for (std::size_t g = 0; g < G; ++g) {
      const double pa = spec_.gauges[g].p_ambient;
      const double p = den[g] > 0.0 ? num[g] / den[g] : pa;
      row.push_back(p);
      if (p > peak_[g]) {
        peak_[g] = p;
        t_peak_[g] = t;
      }
      if (have_last_) impulse_[g] += 0.5 * (std::max(last_[g] - pa, 0.0) + std::max(p - pa, 0.0)) * (t - t_last_);
      last_[g] = p;
    }
    history_.push_back(row);
    t_last_ = t;
    have_last_ = true;
    csv_->row(row);
    if (++rows_ % 200 == 0) csv_->flush();
  }

  /// Summary CSV and plot; arrival = first time p - p_ambient reaches 10 % of
  /// the gauge's peak overpressure.
  void finish(const std::string& title) {
    if (!csv_) return;
    csv_->flush();
    std::vector<std::string> cols = {"gauge", "peak_pressure", "peak_time", "arrival_time", "impulse"};
    for (int k = 0; k < D; ++k) cols.insert(cols.begin() + 1 + k, k == 0 ? (rz_ ? "r" : "x") : (k == 1 ? (rz_ ? "z" : "y") : "z"));
    std::ostringstream f;  // written whole under a temporary name, then renamed
    for (std::size_t c = 0; c < cols.size(); ++c) f << (c ? "," : "") << cols[c];
    f << '\n';
    f.precision(10);
    for (std::size_t g = 0; g < spec_.gauges.size(); ++g) {
      const GaugeSpec& gs = spec_.gauges[g];
      double arrival = std::numeric_limits<double>::quiet_NaN();
      const double thr = gs.p_ambient + 0.1 * (peak_[g] - gs.p_ambient);
      if (peak_[g] > gs.p_ambient)
        for (const auto& row : history_)
          if (row[g + 1] >= thr) {
            arrival = row[0];
            break;
          }
      f << gs.name;
      for (int k = 0; k < D; ++k) f << ',' << gs.position[static_cast<std::size_t>(k)];
      f << ',' << peak_[g] << ',' << t_peak_[g] << ',' << arrival << ',' << impulse_[g] << '\n';
    }
    io::write_text_atomic(dir_ / "gauge_summary.csv", f.str());
    std::vector<std::string> names;
    for (const GaugeSpec& g : spec_.gauges) names.push_back(g.name);
    if (spec_.output.plots)
      io::plot_csv(dir_ / "gauges.csv", dir_ / "gauges.png", "time", names, title + ": gauges", "t [s]", "p [Pa]");
  }

 private:
  std::vector<std::string> columns() const {
    std::vector<std::string> cols = {"time"};
    for (const GaugeSpec& g : spec_.gauges) cols.push_back(g.name);
    return cols;
  }

  const RunSpec& spec_;
  bool rz_;
  std::filesystem::path dir_;
  std::unique_ptr<io::CsvWriter> csv_;
  std::vector<double> peak_, t_peak_, impulse_, last_;
  std::vector<std::vector<double>> history_;
  double t_last_ = 0.0;
  bool have_last_ = false;
  long rows_ = 0;
};

}  // namespace blastsph
