#pragma once
/// \file particles.hpp
/// The particle store: a structure of arrays, one std::vector per field.
/// Every field is listed once in for_each_field(), which drives reordering
/// along the space-filling curve, state backups and output, so none of them
/// can miss a field.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "blastsph/core/vec.hpp"

namespace blastsph {

/// Whether a field is written to snapshots by default.
enum class FieldRole { state, derived, rate };

template <int D>
struct Particles {
  using V = Vec<D>;
  // --- state integrated in time
  std::vector<V> x;          ///< position [m]
  std::vector<V> v;          ///< velocity [m/s]
  std::vector<double> rho;   ///< density [kg/m^3]
  std::vector<double> e;     ///< specific internal energy [J/kg]
  std::vector<double> h;     ///< smoothing length [m]
  // --- constant per particle
  std::vector<double> m;     ///< mass [kg] (in RZ: full ring mass)
  std::vector<double> dx0;   ///< initial lattice spacing [m]
  std::vector<int32_t> mat;  ///< material index
  std::vector<int32_t> id;   ///< persistent particle id
  std::vector<int32_t> active;  ///< 1 = takes part, 0 = deactivated
  // --- derived each step
  std::vector<double> p;     ///< pressure [Pa]
  std::vector<double> c;     ///< sound speed [m/s]
  // --- rates
  std::vector<V> dv;         ///< acceleration [m/s^2]
  std::vector<double> drho;  ///< density rate [kg/m^3/s]
  std::vector<double> de;    ///< energy rate [J/kg/s]
  std::vector<double> dh;    ///< smoothing-length rate [m/s]
  std::vector<double> mu_max;  ///< max viscous mu over neighbours (time step)
  /// Per-material extra scalar fields (burn fraction, lighting time, ...).
  std::vector<std::pair<std::string, std::vector<double>>> extra;

  std::size_t size() const { return x.size(); }

  /// Visit every array as f(name, role, vector&).
  template <class F>
  void for_each_field(F&& f) {
    visit_fields(*this, *this, [&f](const char* name, FieldRole role, auto& a, auto&) { f(name, role, a); });
    for (auto& [name, arr] : extra) f(name.c_str(), FieldRole::state, arr);
  }

  /// Fields that no step changes (a step's backup leaves them out).
  static bool constant_field(const char* name) {
    const std::string s = name;
    return s == "mass" || s == "dx0" || s == "material" || s == "id";
  }

  /// Copy the state that a step changes from `src` (the extras included):
  /// neither the constant fields (constant_field) nor the rates
  /// (FieldRole::rate), which the copy leaves as they are. Used for the
  /// step's roll-back copy and its restore (docs/performance.md): the
  /// restored particles get their rates evaluated again, so the copy need
  /// not hold them, 84 bytes per particle less in 3D than a full copy.
  void copy_state_from(Particles& src) {
    visit_fields(*this, src, [](const char* name, FieldRole role, auto& dst, auto& from) {
      if (!constant_field(name) && role != FieldRole::rate) parallel_assign(dst, from);
    });
    extra.resize(src.extra.size());
    for (std::size_t k = 0; k < extra.size(); ++k) {
      extra[k].first = src.extra[k].first;
      parallel_assign(extra[k].second, src.extra[k].second);
    }
  }

  /// dst = src, the elements copied by the OpenMP threads (the step's
  /// roll-back copy is a serial part of every step otherwise,
  /// docs/performance.md).
  template <class T>
  static void parallel_assign(std::vector<T>& dst, const std::vector<T>& src) {
    dst.resize(src.size());
    const auto n = static_cast<std::ptrdiff_t>(src.size());
    T* d = dst.data();
    const T* s = src.data();
#pragma omp parallel for schedule(static) if (n > 65536)
    for (std::ptrdiff_t i = 0; i < n; ++i) d[i] = s[i];
  }

  /// Resize every field to n (new entries value-initialised).
  void resize(std::size_t n) {
    for_each_field([n](const char*, FieldRole, auto& arr) { arr.resize(n); });
  }

  /// Add (or find) an extra scalar field, sized like the others.
  std::vector<double>& extra_field(const std::string& name, double init = 0.0) {
    for (auto& [nm, arr] : extra)
      if (nm == name) return arr;
    extra.emplace_back(name, std::vector<double>(size(), init));
    return extra.back().second;
  }
  const std::vector<double>* find_extra(const std::string& name) const {
    for (auto& [nm, arr] : extra)
      if (nm == name) return &arr;
    return nullptr;
  }

  /// Reorder all fields: new[k] = old[order[k]] for k < order.size() (a
  /// shorter order gathers a subset into the front).
  void permute(const std::vector<uint32_t>& order) {
    for_each_field([&order](const char*, FieldRole, auto& arr) {
      auto old = arr;
      for (std::size_t k = 0; k < order.size(); ++k) arr[k] = old[order[k]];
    });
  }

 private:
  /// The one list of the fixed fields: f(name, role, a.field, b.field).
  template <class F>
  static void visit_fields(Particles& a, Particles& b, F&& f) {
    f("position", FieldRole::state, a.x, b.x);
    f("velocity", FieldRole::state, a.v, b.v);
    f("density", FieldRole::state, a.rho, b.rho);
    f("internal_energy", FieldRole::state, a.e, b.e);
    f("h", FieldRole::state, a.h, b.h);
    f("mass", FieldRole::state, a.m, b.m);
    f("dx0", FieldRole::state, a.dx0, b.dx0);
    f("material", FieldRole::state, a.mat, b.mat);
    f("id", FieldRole::state, a.id, b.id);
    f("active", FieldRole::state, a.active, b.active);
    f("pressure", FieldRole::derived, a.p, b.p);
    f("sound_speed", FieldRole::derived, a.c, b.c);
    f("acceleration", FieldRole::rate, a.dv, b.dv);
    f("density_rate", FieldRole::rate, a.drho, b.drho);
    f("energy_rate", FieldRole::rate, a.de, b.de);
    f("h_rate", FieldRole::rate, a.dh, b.dh);
    f("mu_max", FieldRole::rate, a.mu_max, b.mu_max);
  }
};

}  // namespace blastsph
