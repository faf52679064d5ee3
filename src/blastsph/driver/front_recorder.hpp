#pragma once
/// \file front_recorder.hpp
/// The detonation records of a run (docs/deck.md 16.4), read by `blastsph
/// detonation-params` (analysis/detonation_params.hpp). Nothing here uses the
/// programmed-burn lighting times: positions are the particles' own, and
/// arrivals are detected from their velocities.
///
///  - `front.csv`, one row per step: among the burning explosive particles
///    (0 < F), the one of highest pressure; its current distance from the
///    initiation (see below), its pressure and density, and the burned mass
///    fraction sum m F / sum m. Columns: time, front_position,
///    peak_pressure, peak_density, burned_fraction.
///  - `arrivals.csv`, written at the end of the run: one arrival station per
///    explosive particle, its initial distance from the initiation and the
///    first time its outward velocity reached half of the burn's C-J
///    particle velocity u_CJ = P_CJ / (rho0 D) (linear interpolation between
///    the two steps that bracket the crossing). Columns: distance,
///    arrival_time, id; sorted by distance; particles that never arrived
///    have no row.
///  - `front_profiles.csv`, at every snapshot: the explosive particles binned
///    by current distance from the initiation, bin width dx0 / 2 (dx0 the
///    explosive's smallest initial spacing), the means of each non-empty bin.
///    Columns: time, distance, pressure, density, velocity (outward
///    component), burn_fraction, count, h.
///
/// Distance from the initiation, per particle from its responsible
/// detonator (the one whose programmed front reaches the particle's initial
/// position first, t0 + d / D, chosen once at the start): point detonator
/// |x - x_d| (in RZ x = (r, z), which is the 3-D distance for a detonator on
/// the axis), plane |(x - x_p) . n| (both sides), line: the distance to the
/// segment. The outward direction is the unit vector from the nearest point
/// of the detonator to the particle (plane: +-n). Arrivals use the initial
/// position and direction. The profiles and front.csv use the current
/// position: for a plane (and any detonator in 1d) the signed distance along
/// the particle's initial outward normal, so products blown back across the
/// detonation plane get negative distances instead of folding onto the
/// charge; for a point or line the current distance and direction.
///
/// save() / resume(): the checkpoint of the running state (arrivals found so
/// far, the last outward velocities, the lengths of the two CSVs;
/// docs/checkpoint.md). The stations' constants come again from the initial
/// state.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "blastsph/core/parallel.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/io/checkpoint.hpp"
#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

/// Distance of x from a detonator and the outward unit vector there (zero
/// on the detonator itself).
template <int D>
std::pair<double, Vec<D>> initiation_distance(const DetonatorSpec& d, const Vec<D>& x) {
  auto vec = [](const std::vector<double>& a) {
    Vec<D> v{};
    for (int k = 0; k < D && k < static_cast<int>(a.size()); ++k) v[k] = a[static_cast<std::size_t>(k)];
    return v;
  };
  auto radial = [](const Vec<D>& r) {
    const double n = norm(r);
    return std::pair<double, Vec<D>>{n, n > 0.0 ? r * (1.0 / n) : Vec<D>{}};
  };
  switch (d.type) {
    case DetonatorSpec::Type::point: return radial(x - vec(d.a));
    case DetonatorSpec::Type::plane: {
      Vec<D> n = vec(d.b);
      const double nn = norm(n);
      if (!(nn > 0.0)) return {0.0, Vec<D>{}};
      n *= 1.0 / nn;
      const double s = dot(x - vec(d.a), n);
      return {std::abs(s), s > 0.0 ? n : (s < 0.0 ? -n : Vec<D>{})};
    }
    case DetonatorSpec::Type::line: {
      const Vec<D> a = vec(d.a), ab = vec(d.b) - a;
      const double L2 = norm2(ab);
      const double t = L2 > 0.0 ? std::clamp(dot(x - a, ab) / L2, 0.0, 1.0) : 0.0;
      return radial(x - (a + t * ab));
    }
  }
  return {0.0, Vec<D>{}};
}

/// The front geometry of a run for the profile fit of detonation-params:
/// "planar" (1d, plane detonators; lines in 2d / rz: a line in 2d, a disc
/// in rz), "spherical" (point in 3d or rz) or "cylindrical" (point in 2d,
/// line in 3d), from the detonator that fires first.
inline std::string front_geometry(const RunSpec& spec) {
  if (spec.dim == 1 || spec.detonators.empty()) return "planar";
  const DetonatorSpec* first = &spec.detonators.front();
  for (const DetonatorSpec& d : spec.detonators)
    if (d.t0 < first->t0) first = &d;
  switch (first->type) {
    case DetonatorSpec::Type::plane: return "planar";
    case DetonatorSpec::Type::point: return (spec.dim == 3 || spec.geometry == "rz") ? "spherical" : "cylindrical";
    case DetonatorSpec::Type::line: return spec.dim == 3 ? "cylindrical" : "planar";
  }
  return "planar";
}

template <int D>
class FrontRecorder {
 public:
  /// `P` is the initial state (before the first step): it gives each
  /// explosive particle (by id) its initial distance, outward direction,
  /// detonator and arrival threshold.
  FrontRecorder(const RunSpec& spec, const Particles<D>& P) : spec_(spec) {
    for (std::size_t k = 0; k < spec.materials.size(); ++k)
      if (spec.materials[k].burn) {
        mat_ = static_cast<int>(k);
        break;
      }
    if (mat_ < 0 || !P.find_extra("burn_fraction") || spec.detonators.empty()) {
      mat_ = -1;
      return;
    }
    std::int32_t id_max = -1;
    for (std::size_t i = 0; i < P.size(); ++i) id_max = std::max(id_max, P.id[i]);
    const std::size_t n = static_cast<std::size_t>(id_max + 1);
    st_.assign(n, Station{});
    dx0_ = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Material& m = spec.materials[static_cast<std::size_t>(P.mat[i])];
      if (!m.burn || P.id[i] < 0) continue;
      Station& s = st_[static_cast<std::size_t>(P.id[i])];
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < spec.detonators.size(); ++k) {
        const auto [dist, dir] = initiation_distance<D>(spec.detonators[k], P.x[i]);
        const double t = spec.detonators[k].t0 + dist / m.burn->D;
        if (t < best) {
          best = t;
          s.detonator = static_cast<int>(k);
          s.distance = dist;
          s.dir = dir;
        }
      }
      s.threshold = 0.5 * m.burn->P_CJ / (m.burn->rho0 * m.burn->D);
      s.u_prev = dot(P.v[i], s.dir);
      if (P.dx0[i] > 0.0) dx0_ = std::min(dx0_, P.dx0[i]);
    }
    if (!std::isfinite(dx0_)) dx0_ = 0.0;
  }
  bool enabled() const { return mat_ >= 0; }

  /// The explosive's constants for summary.json ("explosive"), with the
  /// front geometry, the explosive's initial spacing dx0 and the arrival
  /// threshold u_CJ / 2 of the first explosive material.
  io::JsonObject explosive_json() const {
    const Material& m = spec_.materials[static_cast<std::size_t>(mat_)];
    io::JsonObject o;
    o.set("material", m.name).set("library", m.library).set("rho0", m.burn->rho0);
    double A = 0, B = 0, R1 = 0, R2 = 0, omega = 0, E0 = m.e_chem * m.burn->rho0;
    if (const auto* j = std::get_if<eos::jwl::Params>(&m.eos)) {
      A = j->A; B = j->B; R1 = j->R1; R2 = j->R2; omega = j->omega; E0 = j->E0;
    }
    o.set("eos", eos::model_name(m.eos));
    o.set("A", A).set("B", B).set("R1", R1).set("R2", R2).set("omega", omega).set("E0", E0);
    o.set("D", m.burn->D).set("P_CJ", m.burn->P_CJ);
    o.set("front_geometry", front_geometry(spec_)).set("dx0", dx0_);
    o.set("arrival_velocity", 0.5 * m.burn->P_CJ / (m.burn->rho0 * m.burn->D));
    return o;
  }

  /// Opens `file` (front.csv) and front_profiles.csv beside it; arrivals.csv
  /// goes to the same folder at close().
  void open(const std::filesystem::path& file) {
    dir_ = file.parent_path();
    csv_ = std::make_unique<io::CsvWriter>(file, front_columns());
    profiles_ = std::make_unique<io::CsvWriter>(dir_ / "front_profiles.csv", profile_columns());
  }

  /// Into a checkpoint (docs/checkpoint.md).
  void save(io::CheckpointData& c) {
    std::vector<double> u, arr;
    u.reserve(st_.size());
    arr.reserve(st_.size());
    for (const Station& s : st_) u.push_back(s.u_prev), arr.push_back(s.arrival);
    c.put("front/u_prev", std::move(u));
    c.put("front/arrival", std::move(arr));
    c.put("front/t_prev", t_prev_);
    c.put_int("front/rows", rows_);
    c.put_int("front/csv_bytes", static_cast<std::int64_t>(csv_->flushed_bytes()));
    c.put_int("front/csv_rows", static_cast<std::int64_t>(csv_->rows()));
    c.put_int("front/profiles_bytes", static_cast<std::int64_t>(profiles_->flushed_bytes()));
    c.put_int("front/profiles_rows", static_cast<std::int64_t>(profiles_->rows()));
  }

  /// Restart: the state save() stored; `file` (front.csv) and
  /// front_profiles.csv cut back to their lengths then and appended to.
  /// Throws io::CheckpointError.
  void resume(const std::filesystem::path& file, const io::CheckpointData& c) {
    const std::vector<double>& u = c.doubles("front/u_prev");
    const std::vector<double>& arr = c.doubles("front/arrival");
    if (u.size() != st_.size() || arr.size() != st_.size())
      throw io::CheckpointError("checkpoint: front/u_prev does not match the explosive particles");
    for (std::size_t k = 0; k < st_.size(); ++k) st_[k].u_prev = u[k], st_[k].arrival = arr[k];
    t_prev_ = c.scalar("front/t_prev");
    rows_ = static_cast<long>(c.integer("front/rows"));
    dir_ = file.parent_path();
    auto n = [&](const char* key) { return static_cast<std::uintmax_t>(c.integer(key)); };
    csv_ = std::make_unique<io::CsvWriter>(file, front_columns(), n("front/csv_bytes"), n("front/csv_rows"));
    profiles_ = std::make_unique<io::CsvWriter>(dir_ / "front_profiles.csv", profile_columns(),
                                                n("front/profiles_bytes"), n("front/profiles_rows"));
  }

  /// Every step: the front.csv row and the arrival detection.
  void record(double t, const Particles<D>& P) {
    const std::vector<double>& bf = *P.find_extra("burn_fraction");
    double pmax = -std::numeric_limits<double>::infinity(), mass = 0.0, burned = 0.0;
    std::size_t imax = P.size();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!P.active[i] || !spec_.materials[static_cast<std::size_t>(P.mat[i])].burn) continue;
      mass += P.m[i];
      burned += P.m[i] * bf[i];
      if (bf[i] > 0.0 && P.p[i] > pmax) {
        pmax = P.p[i];
        imax = i;
      }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (imax == P.size()) {
      csv_->row({t, nan, nan, nan, mass > 0 ? burned / mass : 0.0});
    } else {
      const Station* s = station(P, imax);
      const double r = s ? current_distance(*s, P.x[imax]).first : nan;
      csv_->row({t, r, P.p[imax], P.rho[imax], burned / mass});
    }
    if (++rows_ % 100 == 0) csv_->flush();
    detect_arrivals(t, P);
  }

  /// At every snapshot: the binned profile rows of front_profiles.csv.
  void snapshot(double t, const Particles<D>& P) {
    if (!profiles_ || !(dx0_ > 0.0)) return;
    const double width = 0.5 * dx0_;
    const std::vector<double>& bf = *P.find_extra("burn_fraction");
    struct Acc {
      double r = 0, p = 0, rho = 0, u = 0, F = 0, h = 0;
      std::size_t n = 0;
    };
    std::map<long long, Acc> bins;  // by bin index floor(r / width), ordered
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!P.active[i]) continue;
      const Station* s = station(P, i);
      if (!s) continue;
      const auto [r, dir] = current_distance(*s, P.x[i]);
      Acc& a = bins[static_cast<long long>(std::floor(r / width))];
      a.r += r;
      a.p += P.p[i];
      a.rho += P.rho[i];
      a.u += dot(P.v[i], dir);
      a.F += bf[i];
      a.h += P.h[i];
      ++a.n;
    }
    for (const auto& [k, a] : bins) {
      const double n = static_cast<double>(a.n);
      profiles_->row({t, a.r / n, a.p / n, a.rho / n, a.u / n, a.F / n, n, a.h / n});
    }
    profiles_->flush();
  }

  /// Flushes front.csv and front_profiles.csv and writes arrivals.csv.
  void close() {
    if (csv_) csv_->flush();
    if (profiles_) profiles_->flush();
    if (!csv_) return;
    std::vector<std::size_t> order;
    for (std::size_t id = 0; id < st_.size(); ++id)
      if (st_[id].detonator >= 0 && std::isfinite(st_[id].arrival)) order.push_back(id);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return st_[a].distance < st_[b].distance; });
    io::CsvTable w(dir_ / "arrivals.csv", {"distance", "arrival_time", "id"});
    for (std::size_t id : order) w.row({st_[id].distance, st_[id].arrival, static_cast<double>(id)});
    w.commit();
  }

 private:
  /// Per explosive particle (indexed by id).
  struct Station {
    int detonator = -1;     ///< responsible detonator; -1: not explosive
    double distance = 0.0;  ///< initial distance from it [m]
    Vec<D> dir{};           ///< initial outward direction
    double threshold = 0.0; ///< u_CJ / 2 [m/s]
    double u_prev = 0.0;    ///< outward velocity at the previous record [m/s]
    double arrival = std::numeric_limits<double>::quiet_NaN();  ///< [s]
  };

  const Station* station(const Particles<D>& P, std::size_t i) const {
    const std::int32_t id = P.id[i];
    if (id < 0 || static_cast<std::size_t>(id) >= st_.size()) return nullptr;
    const Station& s = st_[static_cast<std::size_t>(id)];
    return s.detonator >= 0 ? &s : nullptr;
  }

  /// Current distance from the initiation and outward direction (see the
  /// file comment).
  std::pair<double, Vec<D>> current_distance(const Station& s, const Vec<D>& x) const {
    const DetonatorSpec& d = spec_.detonators[static_cast<std::size_t>(s.detonator)];
    if (D == 1 || d.type == DetonatorSpec::Type::plane) {
      Vec<D> a{};
      for (int k = 0; k < D && k < static_cast<int>(d.a.size()); ++k) a[k] = d.a[static_cast<std::size_t>(k)];
      return {dot(x - a, s.dir), s.dir};
    }
    return initiation_distance<D>(d, x);
  }

  void detect_arrivals(double t, const Particles<D>& P) {
    const double t_prev = t_prev_;
    const bool have_prev = std::isfinite(t_prev) && t > t_prev;
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) if (n > kOmpMinParticles)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const std::int32_t id = P.id[i];
      if (!P.active[i] || id < 0 || static_cast<std::size_t>(id) >= st_.size()) continue;
      Station& s = st_[static_cast<std::size_t>(id)];
      if (s.detonator < 0 || std::isfinite(s.arrival) || !(s.distance > 0.0)) continue;
      const double u = dot(P.v[i], s.dir);
      if (u >= s.threshold) {
        s.arrival = (have_prev && s.u_prev < s.threshold && u > s.u_prev)
                        ? t_prev + (s.threshold - s.u_prev) / (u - s.u_prev) * (t - t_prev)
                        : t;
      }
      s.u_prev = u;
    }
    t_prev_ = t;
  }

  static std::vector<std::string> front_columns() {
    return {"time", "front_position", "peak_pressure", "peak_density", "burned_fraction"};
  }
  static std::vector<std::string> profile_columns() {
    return {"time", "distance", "pressure", "density", "velocity", "burn_fraction", "count", "h"};
  }

  const RunSpec& spec_;
  int mat_ = -1;
  double dx0_ = 0.0;
  std::vector<Station> st_;
  double t_prev_ = std::numeric_limits<double>::quiet_NaN();
  std::filesystem::path dir_;
  std::unique_ptr<io::CsvWriter> csv_, profiles_;
  long rows_ = 0;
};

}  // namespace blastsph
