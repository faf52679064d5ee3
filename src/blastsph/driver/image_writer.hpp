#pragma once
/// \file image_writer.hpp
/// [[images]] (docs/deck.md, section 19): at each requested time, the
/// particles of the drawn plane with one scalar field go into
/// images/<name>_<k>.csv (columns x, y, value, spacing; plane coordinates
/// and the local spacing h / h_factor in m), and tools/field_image.py draws
/// images/<name>_<k>.png from it. 2d: x-y; rz: r-z, mirrored by the script;
/// 3d: the particles within one spacing of y = 0, drawn in x-z; 1d: x with
/// y = 0, drawn as a line plot. A drawing failure is a warning.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iterator>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "blastsph/core/particles.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/io/plot.hpp"
#include "blastsph/io/snapshot.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

/// Throws a deck error on images[k].field when the run's particles have no
/// such field (the explosive fields exist only with a burning material, the
/// rz ones only in rz).
template <int D>
void check_image_fields(const RunSpec& spec, Particles<D>& P) {
  const auto names = io::snapshot_field_names(P);
  const std::set<std::string> known(names.begin(), names.end());
  for (const ImageSpec& im : spec.images)
    if (!is_magnitude_field(im.field) && !known.count(im.field))
      throw im.table->error("field", fmt::format("this run has no particle field '{}' (burn fields exist only "
                                                 "with a burning explosive, solid fields only with a solid, rz fields only in rz)",
                                                 im.field));
}

/// Unit of a field as drawn on the colour bar (docs/deck.md section 8).
inline std::string image_field_unit(const std::string& f, const std::string& geometry) {
  if (f == "pressure" || f == "burnout_pressure" || f == "von_mises_stress") return "Pa";
  if (f == "density") return "kg/m^3";
  if (f == "internal_energy") return "J/kg";
  if (f == "velocity_magnitude" || f == "sound_speed" || f == "mu_max" || f == "h_rate") return "m/s";
  if (f == "acceleration_magnitude") return "m/s^2";
  if (f == "h" || f == "dx0") return "m";
  if (f == "mass") return geometry == "1d" ? "kg/m^2" : (geometry == "2d" ? "kg/m" : "kg");
  if (f == "mass_per_radian") return "kg";
  if (f == "density_rate") return "kg/(m^3 s)";
  if (f == "energy_rate") return "J/(kg s)";
  if (f == "lighting_time") return "s";
  if (f == "hoop_strain_rate") return "1/s";
  return "-";
}

/// "0.200 ms": microseconds below 0.1 ms, milliseconds below 1 s, else s.
inline std::string image_time_label(double t) {
  if (t < 1e-4) return fmt::format("{:.3f} us", t * 1e6);
  if (t < 1.0) return fmt::format("{:.3f} ms", t * 1e3);
  return fmt::format("{:.4g} s", t);
}

template <int D>
class ImageWriter {
 public:
  ImageWriter(const RunSpec& spec, std::filesystem::path run_dir) : spec_(spec), dir_(std::move(run_dir) / "images") {
    for (std::size_t i = 0; i < spec.images.size(); ++i)
      for (std::size_t k = 0; k < spec.images[i].times.size(); ++k) due_.push_back({spec.images[i].times[k], i, k});
    std::sort(due_.begin(), due_.end(), [](const Due& a, const Due& b) { return a.t < b.t; });
  }
  bool enabled() const { return !due_.empty(); }
  /// Earliest picture time not drawn yet (+inf when none is left).
  double next_time() const { return next_ < due_.size() ? due_[next_].t : std::numeric_limits<double>::infinity(); }
  /// Checkpoint (docs/checkpoint.md): how many pictures are drawn.
  std::size_t drawn() const { return next_; }
  void set_drawn(std::size_t n) { next_ = std::min(n, due_.size()); }

  /// Draws every picture whose time is at or before t (the first step at or
  /// after it: the driver stops the time step on each picture time); `say`
  /// gets one log line per picture.
  /// Whether a picture is due at t (draw_due would draw one).
  bool due(double t) const { return next_ < due_.size() && due_[next_].t <= t * (1.0 + 1e-12) + 1e-300; }
  /// Count the pictures due at t as drawn without drawing them (the MPI ranks
  /// other than 0, which keep the same stop times, docs/parallel.md).
  void skip_due(double t) {
    while (due(t)) ++next_;
  }
  template <class Say>
  void draw_due(double t, Particles<D>& P, Say&& say) {
    while (next_ < due_.size() && due_[next_].t <= t * (1.0 + 1e-12) + 1e-300) {
      const auto [png, ok] = draw(due_[next_], t, P);
      say(fmt::format("image {} t = {:.6e} s (requested {:.6e} s){}", png, t, due_[next_].t,
                      ok ? "" : "; not drawn"));
      ++next_;
    }
  }

 private:
  struct Due {
    double t;
    std::size_t image, k;
  };

  static std::vector<double> values(const std::string& field, Particles<D>& P) {
    std::vector<double> v(P.size(), 0.0);
    if (is_magnitude_field(field)) {
      const auto& a = field == "velocity_magnitude" ? P.v : P.dv;
      for (std::size_t i = 0; i < P.size(); ++i) {
        double s = 0.0;
        for (int k = 0; k < D; ++k) s += a[i][k] * a[i][k];
        v[i] = std::sqrt(s);
      }
      return v;
    }
    P.for_each_field([&](const char* name, FieldRole, auto& arr) {
      if (field != name) return;
      using T = typename std::decay_t<decltype(arr)>::value_type;
      if constexpr (std::is_arithmetic_v<T>)
        for (std::size_t i = 0; i < P.size(); ++i) v[i] = static_cast<double>(arr[i]);
    });
    return v;
  }

  std::pair<std::string, bool> draw(const Due& d, double t, Particles<D>& P) {
    const ImageSpec& im = spec_.images[d.image];
    std::filesystem::create_directories(dir_);
    const std::string stem = fmt::format("{}_{}", im.name, d.k);
    const std::filesystem::path csv = dir_ / (stem + ".csv");
    const std::filesystem::path png = dir_ / (stem + ".png");
    const std::vector<double> val = values(im.field, P);
    const bool three = spec_.geometry == "3d";
    {
      // written under a temporary name and renamed (docs/deck.md 13); a write
      // failure stops the run like any other record's
      std::string f = "x,y,value,spacing\n";
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (!P.active[i]) continue;
        if (im.material >= 0 && P.mat[i] != im.material) continue;
        const double dx = P.h[i] / spec_.numerics.h_factor;  // local spacing
        double x = P.x[i][0], y = 0.0;
        if constexpr (D >= 2) y = P.x[i][1];
        if constexpr (D == 3) {
          if (std::abs(P.x[i][1]) > dx) continue;  // within one spacing of y = 0
          y = P.x[i][2];
        }
        fmt::format_to(std::back_inserter(f), "{:.17g},{:.17g},{:.17g},{:.17g}\n", x, y, val[i], dx);
      }
      io::write_text_atomic(csv, f);
    }
    const std::string unit = image_field_unit(im.field, spec_.geometry);
    std::string title = fmt::format("{}, t = {}", im.field, image_time_label(t));
    if (three) title += " (particles within one spacing of y = 0)";
    if (im.material >= 0) title += fmt::format(" ({} only)", spec_.materials[static_cast<std::size_t>(im.material)].name);
    std::vector<std::pair<std::string, std::string>> o = {
        {"geometry", spec_.geometry}, {"field-label", fmt::format("{} [{}]", im.field, unit)},
        {"title", title},             {"units", im.units},
        {"colormap", im.colormap}};
    if (!im.auto_range) {
      o.emplace_back("vmin", fmt::format("{:.17g}", im.range_min));
      o.emplace_back("vmax", fmt::format("{:.17g}", im.range_max));
    }
    if (im.has_region) {
      std::string r;
      for (double c : im.region_min) r += fmt::format("{:.17g},", c);
      for (double c : im.region_max) r += fmt::format("{:.17g},", c);
      r.pop_back();
      o.emplace_back("region", r);
    }
    const bool ok = io::draw_field_image(csv, png, o);
    return {"images/" + stem + ".png", ok};
  }

  const RunSpec& spec_;
  std::filesystem::path dir_;
  std::vector<Due> due_;
  std::size_t next_ = 0;
};

}  // namespace blastsph
