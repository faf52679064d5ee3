#pragma once
/// \file ghosts.hpp
/// Mirror ghost particles across symmetry planes (a free-slip rigid wall, or
/// the cut planes of a symmetric model such as an octant). Before each rate
/// evaluation every particle closer to a plane than the reach of any pair,
/// kappa (h_i + h_max) / 2, is copied and mirrored: x_a -> 2 p - x_a,
/// v_a -> -v_a, all other fields copied. Planes are applied one after the
/// other to real particles and earlier ghosts, so an octant gets its edge and
/// corner images too. Ghosts take part in density and forces of real
/// particles; their own rates are never used, and they are removed again
/// after the evaluation (Libersky et al. 1993, J. Comput. Phys. 109, 67,
/// "ghost particles" for reflecting boundaries).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "blastsph/core/particles.hpp"

namespace blastsph {

struct SymmetryPlane {
  int axis = 0;          ///< coordinate index normal to the plane
  double position = 0.0; ///< plane x_axis = position
  int side = +1;         ///< +1: material at x_axis >= position; -1: below
  /// A rigid wall of finite extent ([wall], docs/theory/sensor.md 2): only
  /// particles whose coordinates other than `axis` lie in [lo, hi] are
  /// mirrored or reflected, and a crossing is put back only when it lies
  /// less than `band` behind the plane. The defaults (an unbounded plane)
  /// make every test below pass, so symmetry planes behave as before.
  double lo[3] = {-kUnbounded, -kUnbounded, -kUnbounded};
  double hi[3] = {kUnbounded, kUnbounded, kUnbounded};
  double band = kUnbounded;
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();

  template <int D>
  bool covers(const Vec<D>& x) const {
    for (int k = 0; k < D; ++k)
      if (k != axis && (x[k] < lo[k] || x[k] > hi[k])) return false;
    return true;
  }
};

/// Append the ghosts of P[0, n) to P; returns, per ghost, its source index.
/// `flips` (may be null): per ghost, the bit mask of the axes it is mirrored
/// along an odd number of times (the stress of a solid needs it,
/// solver/stage_solid.hpp).
/// `plane_begin` (may be null): per plane, the index of its first ghost in P
/// (the ghosts of plane k are P[plane_begin[k], plane_begin[k + 1])).
template <int D>
std::vector<uint32_t> append_mirror_ghosts(Particles<D>& P, const std::vector<SymmetryPlane>& planes,
                                           double kappa, std::vector<uint8_t>* flips = nullptr,
                                           std::vector<std::size_t>* plane_begin = nullptr) {
  std::vector<uint32_t> source;
  if (flips) flips->clear();
  if (planes.empty()) return source;
  double h_max = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.active[i]) h_max = std::max(h_max, P.h[i]);
  const std::size_t n_real = P.size();
  if (plane_begin) plane_begin->clear();
  for (const SymmetryPlane& pl : planes) {
    const std::size_t n_now = P.size();
    if (plane_begin) plane_begin->push_back(n_now);
    std::vector<uint32_t> pick;
    for (std::size_t i = 0; i < n_now; ++i) {
      if (!P.active[i]) continue;
      const double d = pl.side * (P.x[i][pl.axis] - pl.position);
      if (d < kappa * 0.5 * (P.h[i] + h_max) && pl.covers<D>(P.x[i])) pick.push_back(static_cast<uint32_t>(i));
    }
    if (pick.empty()) continue;
    P.resize(n_now + pick.size());
    P.for_each_field([&](const char*, FieldRole, auto& arr) {
      for (std::size_t k = 0; k < pick.size(); ++k) arr[n_now + k] = arr[pick[k]];
    });
    for (std::size_t k = 0; k < pick.size(); ++k) {
      const std::size_t g = n_now + k;
      P.x[g][pl.axis] = 2.0 * pl.position - P.x[g][pl.axis];
      P.v[g][pl.axis] = -P.v[g][pl.axis];
      if (flips)
        flips->push_back(static_cast<uint8_t>((pick[k] < n_real ? 0u : (*flips)[pick[k] - n_real]) ^
                                              (1u << pl.axis)));
      source.push_back(pick[k] < n_real ? pick[k] : source[pick[k] - n_real]);
    }
  }
  return source;
}

/// Put real particles that crossed a plane back on their side (mirror
/// position and normal velocity); returns how many were reflected. The
/// integrator's saved start-of-step velocity and position (`v_saved`,
/// `x_saved`, may be null) are mirrored too, so the rest of the step keeps
/// the reflection. `impulse` (may be null) accumulates the momentum the
/// reflections give the particles, -2 m v_n per reflection (v_n of the saved
/// velocity when there is one: that is what the rest of the step keeps).
template <int D>
std::size_t reflect_crossings(Particles<D>& P, const std::vector<SymmetryPlane>& planes,
                              std::vector<Vec<D>>* v_saved = nullptr, std::vector<Vec<D>>* x_saved = nullptr,
                              Vec<D>* impulse = nullptr) {
  std::size_t count = 0;
  for (const SymmetryPlane& pl : planes)
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!P.active[i]) continue;
      const double d = pl.side * (P.x[i][pl.axis] - pl.position);
      if (d < 0.0 && -d < pl.band && pl.covers<D>(P.x[i])) {
        if (impulse) {
          const bool saved = v_saved && i < v_saved->size();
          (*impulse)[pl.axis] -= 2.0 * P.m[i] * (saved ? (*v_saved)[i][pl.axis] : P.v[i][pl.axis]);
        }
        P.x[i][pl.axis] = 2.0 * pl.position - P.x[i][pl.axis];
        P.v[i][pl.axis] = -P.v[i][pl.axis];
        if (v_saved && i < v_saved->size()) (*v_saved)[i][pl.axis] = -(*v_saved)[i][pl.axis];
        if (x_saved && i < x_saved->size()) (*x_saved)[i][pl.axis] = 2.0 * pl.position - (*x_saved)[i][pl.axis];
        ++count;
      }
    }
  return count;
}

}  // namespace blastsph
