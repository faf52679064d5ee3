#pragma once
/// \file sensor_recorder.hpp
/// The sensor on the rigid wall ([wall], docs/deck.md; docs/theory/sensor.md 3).
/// The wall acts on the fluid only through its mirror ghosts, so the force the
/// fluid exerts on the wall is the ghost-on-real pair force, negated:
///   f_i = m_i a_i^wall (from SolverInterface::wall_accelerations),
///   R = -sum_i f_i,   M = sum_i (x_i - c) x (-f_i)
/// (each pair force acts along x_i - x_j', which crosses the plane at the
/// pair's midpoint, so x_i is a point of its line of action and M is the
/// exact moment of the pair forces about the sensor centre c). The pressure of
/// cell k is the normal part of the particles' forces shared among the cells
/// by each particle's kernel footprint (sensor_footprint.hpp), over the cell
/// area:
///   P_k = sum_i w_ik f_i . n / A_cell   (n: wall normal, towards the fluid),
/// w_ik the share of cell k in the footprint of particle i (`[wall] map =
/// "cell"`: 1 for the cell i projects into, 0 elsewhere).
/// Every step: sensor.csv (time, R, |R|, M, |M|, max_k P_k); running maxima
/// per cell and the impulse per cell (trapezoidal in time). At the end:
/// sensor_maxp.csv, sensor_impulse.csv, the map sensor_maxp.png and a
/// "sensor" object for summary.json. save() / resume(): the checkpoint of
/// this state (docs/checkpoint.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "blastsph/core/particles.hpp"
#include "blastsph/driver/sensor_footprint.hpp"
#include "blastsph/io/checkpoint.hpp"
#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"

#include <sstream>
#include "blastsph/io/plot.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

/// The maximum over time of one quantity and when it occurred.
struct RunningMax {
  double value = -std::numeric_limits<double>::infinity();
  double time = 0.0;
  void update(double v, double t) {
    if (v > value) value = v, time = t;
  }
};

template <int D>
class SensorRecorder {
 public:
  explicit SensorRecorder(const RunSpec& spec) {
    if constexpr (D == 3) {
      if (!spec.wall) return;
      w_ = *spec.wall;
      enabled_ = true;
      plots_ = spec.output.plots;
      const std::size_t cells = static_cast<std::size_t>(w_.nx) * static_cast<std::size_t>(w_.ny);
      p_.assign(cells, 0.0);
      p_last_.assign(cells, 0.0);
      p_max_.assign(cells, RunningMax{});
      impulse_.assign(cells, 0.0);
      cell_area_ = (w_.size[0] / w_.nx) * (w_.size[1] / w_.ny);
      for (const ShapeSpec& sh : spec.shapes)
        if (sh.charge && outline_.empty()) outline_ = charge_outline(sh);
    }
    (void)spec;
  }
  bool enabled() const { return enabled_; }

  void open(const std::filesystem::path& dir) {
    dir_ = dir;
    csv_ = std::make_unique<io::CsvWriter>(dir / "sensor.csv", columns());
  }

  /// Into a checkpoint: the cell pressures, running maxima and impulses, the
  /// last sample and the length of sensor.csv (flushed).
  void save(io::CheckpointData& c) {
    c.put("sensor/p", p_);
    c.put("sensor/p_last", p_last_);
    c.put("sensor/impulse", impulse_);
    std::vector<double> mv, mt;
    for (const RunningMax& m : p_max_) mv.push_back(m.value), mt.push_back(m.time);
    c.put("sensor/p_max", std::move(mv));
    c.put("sensor/p_max_time", std::move(mt));
    std::vector<double> maxima;
    for (const RunningMax* m : running_maxima()) maxima.push_back(m->value), maxima.push_back(m->time);
    c.put("sensor/maxima", std::move(maxima));
    std::vector<double> fm;
    for (int k = 0; k < D; ++k) fm.push_back(force_[k]);
    for (int k = 0; k < D; ++k) fm.push_back(moment_[k]);
    c.put("sensor/force_moment", std::move(fm));
    c.put("sensor/scalars", std::vector<double>{impulse_total_, Rn_last_, t_last_});
    c.put_int("sensor/have_last", have_last_ ? 1 : 0);
    c.put_int("sensor/rows", rows_);
    c.put_int("sensor/csv_bytes", csv_ ? static_cast<std::int64_t>(csv_->flushed_bytes()) : -1);
  }

  /// Restart: the state save() stored, and sensor.csv in `dir` cut back to
  /// its length then and appended to. Throws io::CheckpointError.
  void resume(const std::filesystem::path& dir, const io::CheckpointData& c) {
    const std::size_t cells = p_.size();
    auto sized = [&](const std::string& key, std::size_t n) {
      const std::vector<double>& v = c.doubles(key);
      if (v.size() != n) throw io::CheckpointError("checkpoint: " + key + " does not match the sensor");
      return v;
    };
    p_ = sized("sensor/p", cells);
    p_last_ = sized("sensor/p_last", cells);
    impulse_ = sized("sensor/impulse", cells);
    const auto mv = sized("sensor/p_max", cells), mt = sized("sensor/p_max_time", cells);
    for (std::size_t k = 0; k < cells; ++k) p_max_[k] = {mv[k], mt[k]};
    const auto rm = running_maxima();
    const auto maxima = sized("sensor/maxima", 2 * rm.size());
    for (std::size_t k = 0; k < rm.size(); ++k) *rm[k] = {maxima[2 * k], maxima[2 * k + 1]};
    const auto fm = sized("sensor/force_moment", 2 * D);
    for (int k = 0; k < D; ++k) force_[k] = fm[static_cast<std::size_t>(k)], moment_[k] = fm[static_cast<std::size_t>(D + k)];
    const auto sc = sized("sensor/scalars", 3);
    impulse_total_ = sc[0];
    Rn_last_ = sc[1];
    t_last_ = sc[2];
    have_last_ = c.integer("sensor/have_last") != 0;
    rows_ = static_cast<long>(c.integer("sensor/rows"));
    dir_ = dir;
    const std::int64_t bytes = c.integer("sensor/csv_bytes");
    if (bytes >= 0)
      csv_ = std::make_unique<io::CsvWriter>(dir / "sensor.csv", columns(), static_cast<std::uintmax_t>(bytes),
                                             static_cast<std::size_t>(rows_));
  }

  /// One sample at time t: `acc` is the wall acceleration of every real
  /// particle (SolverInterface::wall_accelerations).
  void record(double t, const Particles<D>& P, const std::vector<Vec<D>>& acc) {
    if constexpr (D == 3) {
      const int a = w_.axis, u = w_.tangent[0], v = w_.tangent[1];
      const double du = w_.size[0] / w_.nx, dv = w_.size[1] / w_.ny;
      std::fill(p_.begin(), p_.end(), 0.0);
      Vec<3> R{}, M{};
      for (std::size_t i = 0; i < acc.size() && i < P.size(); ++i) {
        if (!P.active[i]) continue;
        const Vec<3> f = P.m[i] * acc[i];  // force of the wall on particle i
        if (f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0) continue;
        Vec<3> r;
        for (int k = 0; k < 3; ++k) r[k] = P.x[i][k] - w_.center[static_cast<std::size_t>(k)];
        R -= f;
        M -= Vec<3>{{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]}};
        // the push shared among the cells (sensor_footprint.hpp; outside the plate: in R, M only)
        // (the width: the particle's h, at least one cell)
        const double hu = w_.footprint_map ? std::max(P.h[i], du) : 0.0;
        const double hv = w_.footprint_map ? std::max(P.h[i], dv) : 0.0;
        int u0 = 0, v0 = 0;
        const int nu = sensor::footprint_weights(r[u], hu, -0.5 * w_.size[0], du, w_.nx, wu_, u0);
        const int nv = sensor::footprint_weights(r[v], hv, -0.5 * w_.size[1], dv, w_.ny, wv_, v0);
        const double fn = w_.side * f[a] / cell_area_;
        for (int jv = 0; jv < nv; ++jv) {
          double* row = p_.data() + static_cast<std::size_t>(v0 + jv) * static_cast<std::size_t>(w_.nx) +
                        static_cast<std::size_t>(u0);
          const double fv = fn * wv_[jv];
          for (int ju = 0; ju < nu; ++ju) row[ju] += fv * wu_[ju];
        }
      }
      double p_top = -std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < p_.size(); ++k) {
        p_max_[k].update(p_[k], t);
        if (have_last_) impulse_[k] += 0.5 * (p_last_[k] + p_[k]) * (t - t_last_);
        p_top = std::max(p_top, p_[k]);
      }
      const double Rn = -w_.side * R[a];  // push of the fluid into the wall
      if (have_last_) impulse_total_ += 0.5 * (Rn_last_ + Rn) * (t - t_last_);
      force_ = R;
      moment_ = M;
      max_R_.update(norm(R), t);
      for (int k = 0; k < 3; ++k) max_M_[k].update(std::abs(M[k]), t);
      max_M_total_.update(norm(M), t);
      max_P_.update(p_top, t);
      p_last_ = p_;
      Rn_last_ = Rn;
      t_last_ = t;
      have_last_ = true;
      if (csv_) {
        csv_->row({t, R[0], R[1], R[2], norm(R), M[0], M[1], M[2], norm(M), p_top});
        if (++rows_ % 200 == 0) csv_->flush();
      }
    }
  }

  /// Last sample: force on the wall, moment about its centre, cell pressures
  /// (row-major, nx cells along the first in-plane axis).
  const Vec<D>& force() const { return force_; }
  const Vec<D>& moment() const { return moment_; }
  const std::vector<double>& cell_pressure() const { return p_; }
  const std::vector<RunningMax>& cell_max() const { return p_max_; }
  const std::vector<double>& cell_impulse() const { return impulse_; }
  double cell_area() const { return cell_area_; }
  /// Time integral of the normal push of the fluid on the wall [N s].
  double total_impulse() const { return impulse_total_; }
  /// The deck's end condition (docs/deck.md 22): R_total has peaked and is
  /// now below `end_force_fraction` of its peak.
  bool force_has_fallen() const {
    return enabled_ && w_.end_force_fraction > 0.0 && max_R_.value > 0.0 && t_last_ > max_R_.time &&
           norm(force_) < w_.end_force_fraction * max_R_.value;
  }
  /// Component of a vector along the wall normal (pointing into the fluid).
  double normal_component(const Vec<D>& v) const { return w_.side * v[w_.axis]; }

  /// Writes the two maps and returns the summary object.
  io::JsonObject finish() {
    io::JsonObject s;
    if (!enabled_) return s;
    if (csv_) csv_->flush();
    if (!dir_.empty()) {
      write_map(dir_ / "sensor_maxp.csv", "p_max,time_of_max", [&](std::size_t k, std::ostream& o) {
        o << p_max_[k].value << ',' << p_max_[k].time;
      });
      write_map(dir_ / "sensor_impulse.csv", "impulse", [&](std::size_t k, std::ostream& o) { o << impulse_[k]; });
      if (plots_) draw_pictures();
    }
    s.set("max_R_total", max_R_.value).set("time_max_R_total", max_R_.time);
    const char* names[] = {"max_abs_M_x", "max_abs_M_y", "max_abs_M_z"};
    const char* times[] = {"time_max_abs_M_x", "time_max_abs_M_y", "time_max_abs_M_z"};
    for (int k = 0; k < 3; ++k) s.set(names[k], max_M_[k].value).set(times[k], max_M_[k].time);
    s.set("max_M_total", max_M_total_.value).set("time_max_M_total", max_M_total_.time);
    s.set("max_P", max_P_.value).set("time_max_P", max_P_.time);
    s.set("total_impulse", impulse_total_);
    s.set("cells", std::vector<double>{static_cast<double>(w_.nx), static_cast<double>(w_.ny)});
    return s;
  }

 private:
  // The pictures (docs/theory/sensor.md 4): sensor_maxp.png, the max-pressure
  // map ("blackened pattern"), and sensor_impulse.png, drawn by
  // tools/field_image.py from sensor_maxp_points.csv / sensor_impulse_points.csv
  // (x, y, value, spacing: cell centres in the plane and the cell size; kept
  // for redrawing by hand) with the charge's projected outline
  // (sensor_outline.csv); sensor_force.png (R_total) and sensor_moments.png
  // (M_x, M_y, M_total) from sensor.csv.
  void draw_pictures() const {
    std::string outline_csv;
    if (!outline_.empty()) {
      const std::filesystem::path oc = dir_ / "sensor_outline.csv";
      std::ostringstream f;
      f << "x,y\n";
      f.precision(10);
      for (const auto& q : outline_) f << q[0] << ',' << q[1] << '\n';
      io::write_text_atomic(oc, f.str());
      outline_csv = oc.string();
    }
    draw_map(outline_csv, "sensor_maxp", [&](std::size_t k) { return std::max(p_max_[k].value, 0.0); }, "max pressure [Pa]",
             "max pressure on the sensor", "inferno");
    draw_map(outline_csv, "sensor_impulse", [&](std::size_t k) { return impulse_[k]; }, "impulse [Pa s]",
             "impulse per unit area on the sensor", "viridis");
    io::plot_csv(dir_ / "sensor.csv", dir_ / "sensor_force.png", "time", {"R_total"},
                 "resultant force on the sensor", "t [s]", "R_total [N]");
    io::plot_csv(dir_ / "sensor.csv", dir_ / "sensor_moments.png", "time", {"M_x", "M_y", "M_total"},
                 "moments about the sensor centre", "t [s]", "moment [N m]");
  }

  /// NAME_points.csv (the cells' centres and value(k)) and NAME.png, with the
  /// outline of `outline_csv` unless empty.
  template <class V>
  void draw_map(const std::string& outline_csv, const std::string& name, V&& value, const char* label,
                const char* title, const char* cmap) const {
    const std::filesystem::path csv = dir_ / (name + "_points.csv");
    {
      std::ostringstream f;  // written whole under a temporary name, then renamed
      f << "x,y,value,spacing\n";
      f.precision(10);
      const double spacing = std::min(w_.size[0] / w_.nx, w_.size[1] / w_.ny);
      for (int j = 0; j < w_.ny; ++j)
        for (int i = 0; i < w_.nx; ++i) {
          const auto [u, v] = cell_centre(i, j);
          f << u << ',' << v << ',' << value(cell_index(i, j)) << ',' << spacing << '\n';
        }
      io::write_text_atomic(csv, f.str());
    }
    std::vector<std::pair<std::string, std::string>> opts = {
        {"geometry", "2d"}, {"field-label", label}, {"title", title}, {"units", "mm"}, {"colormap", cmap}};
    if (!outline_csv.empty()) opts.emplace_back("outline", outline_csv);
    io::draw_field_image(csv, dir_ / (name + ".png"), opts);
  }

  /// Cell (i, j) of the sensor grid: its index and its centre in the plane's
  /// two tangent coordinates [m].
  std::size_t cell_index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(w_.nx) + static_cast<std::size_t>(i);
  }
  std::array<double, 2> cell_centre(int i, int j) const {
    const double du = w_.size[0] / w_.nx, dv = w_.size[1] / w_.ny;
    return {w_.center[static_cast<std::size_t>(w_.tangent[0])] - 0.5 * w_.size[0] + (i + 0.5) * du,
            w_.center[static_cast<std::size_t>(w_.tangent[1])] - 0.5 * w_.size[1] + (j + 0.5) * dv};
  }

  /// Points of the charge cylinder's two end circles projected onto the
  /// sensor plane (its two tangent coordinates); their convex hull is the
  /// projected outline.
  std::vector<std::array<double, 2>> charge_outline(const ShapeSpec& sh) const {
    std::vector<std::array<double, 2>> pts;
    if (sh.center.size() != 3 || sh.axis.size() != 3) return pts;
    const Vec<3> a{sh.axis[0], sh.axis[1], sh.axis[2]};
    // two unit vectors normal to the axis
    const Vec<3> ref = std::abs(a[0]) < 0.9 ? Vec<3>{1.0, 0.0, 0.0} : Vec<3>{0.0, 1.0, 0.0};
    Vec<3> e1 = ref - dot(ref, a) * a;
    e1 = (1.0 / std::sqrt(norm2(e1))) * e1;
    const Vec<3> e2{a[1] * e1[2] - a[2] * e1[1], a[2] * e1[0] - a[0] * e1[2], a[0] * e1[1] - a[1] * e1[0]};
    constexpr int kN = 72;
    for (int end = -1; end <= 1; end += 2)
      for (int k = 0; k < kN; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / kN;
        Vec<3> q{sh.center[0], sh.center[1], sh.center[2]};
        q += (0.5 * end * sh.length) * a + (sh.radius * std::cos(phi)) * e1 + (sh.radius * std::sin(phi)) * e2;
        pts.push_back({q[w_.tangent[0]], q[w_.tangent[1]]});
      }
    return pts;
  }

  template <class F>
  void write_map(const std::filesystem::path& file, const char* value_cols, F&& value) const {
    const char* ax = "xyz";
    std::ostringstream f;  // written whole under a temporary name, then renamed
    f << "i,j," << ax[w_.tangent[0]] << ',' << ax[w_.tangent[1]] << ',' << value_cols << '\n';
    f.precision(10);
    for (int j = 0; j < w_.ny; ++j)
      for (int i = 0; i < w_.nx; ++i) {
        const auto [u, v] = cell_centre(i, j);
        f << i << ',' << j << ',' << u << ',' << v << ',';
        value(cell_index(i, j), f);
        f << '\n';
      }
    io::write_text_atomic(file, f.str());
  }

  static std::vector<std::string> columns() {
    return {"time", "R_x", "R_y", "R_z", "R_total", "M_x", "M_y", "M_z", "M_total", "P_max"};
  }
  std::vector<RunningMax*> running_maxima() {
    return {&max_R_, &max_M_[0], &max_M_[1], &max_M_[2], &max_M_total_, &max_P_};
  }

  bool enabled_ = false;
  static constexpr int kFootprintCells = 128;  // cells per axis a footprint may cover
  double wu_[kFootprintCells], wv_[kFootprintCells];

  bool plots_ = true;  // [output] plots
  std::vector<std::array<double, 2>> outline_;  // the charge's projected end circles (charge_outline)
  WallSpec w_;
  double cell_area_ = 0.0;
  std::filesystem::path dir_;
  std::unique_ptr<io::CsvWriter> csv_;
  std::vector<double> p_, p_last_, impulse_;
  std::vector<RunningMax> p_max_;
  RunningMax max_R_, max_M_[3], max_M_total_, max_P_;
  Vec<D> force_{}, moment_{};
  double impulse_total_ = 0.0, Rn_last_ = 0.0, t_last_ = 0.0;
  bool have_last_ = false;
  long rows_ = 0;
};

}  // namespace blastsph
