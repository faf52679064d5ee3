#pragma once
/// \file lattice.hpp
/// Cartesian lattice fill of the deck shapes. A box is filled exactly
/// (n = round(L/dx) cells per axis, points at cell centres, so two boxes with
/// different spacings tile a tube without gap); a sphere or cylinder gets the
/// lattice c + (i + 1/2) dx clipped to the shape, symmetric about its centre
/// (the close-in blast study of docs/theory/materials.md 5: a Cartesian lattice clipped to the
/// rotated cylinder).
/// In rz the same lattice lives in the (r, z) half-plane: a box from r = 0
/// and a sphere centred on the axis both give r = (i + 1/2) dr, the points
/// at r < 0 being clipped by the domain; build_particles gives each point the
/// ring mass rho 2 pi r dr dz.
#include <cmath>
#include <vector>

#include "blastsph/core/particles.hpp"
#include "blastsph/scene/run_spec.hpp"

namespace blastsph {

template <int D>
struct LatticeFill {
  std::vector<Vec<D>> points;
  double cell_volume = 0.0;
  double spacing = 0.0;
};

template <int D>
bool inside_shape(const ShapeSpec& s, const Vec<D>& x) {
  switch (s.type) {
    case ShapeType::box:
      for (int k = 0; k < D; ++k)
        if (x[k] < s.min[k] || x[k] > s.max[k]) return false;
      return true;
    case ShapeType::sphere: {
      double r2 = 0.0, side = 0.0;
      for (int k = 0; k < D; ++k) r2 += (x[k] - s.center[k]) * (x[k] - s.center[k]);
      // `half` (docs/deck.md 5): a hemisphere, the side (x - c) . n >= 0
      if (!s.half.empty())
        for (int k = 0; k < D; ++k) side += (x[k] - s.center[k]) * s.half[static_cast<std::size_t>(k)];
      return r2 <= s.radius * s.radius && side >= 0.0;
    }
    case ShapeType::cylinder: {
      double ax = 0.0, r2 = 0.0;
      for (int k = 0; k < D; ++k) ax += (x[k] - s.center[k]) * s.axis[k];
      for (int k = 0; k < D; ++k) {
        const double d = x[k] - s.center[k] - ax * s.axis[k];
        r2 += d * d;
      }
      return std::abs(ax) <= 0.5 * s.length && r2 <= s.radius * s.radius;
    }
  }
  return false;
}

template <int D>
LatticeFill<D> fill_shape(const ShapeSpec& s) {
  LatticeFill<D> f;
  f.spacing = s.spacing;
  if (s.type == ShapeType::box) {
    int n[D];
    double d[D];
    f.cell_volume = 1.0;
    for (int k = 0; k < D; ++k) {
      n[k] = std::max(1, static_cast<int>(std::lround((s.max[k] - s.min[k]) / s.spacing)));
      d[k] = (s.max[k] - s.min[k]) / n[k];
      f.cell_volume *= d[k];
    }
    int idx[D] = {};
    for (;;) {
      Vec<D> p;
      for (int k = 0; k < D; ++k) p[k] = s.min[k] + (idx[k] + 0.5) * d[k];
      f.points.push_back(p);
      int k = 0;
      for (; k < D; ++k) {
        if (++idx[k] < n[k]) break;
        idx[k] = 0;
      }
      if (k == D) break;
    }
    return f;
  }
  const double ext = s.type == ShapeType::sphere ? s.radius : std::hypot(s.radius, 0.5 * s.length);
  const int m = static_cast<int>(std::ceil(ext / s.spacing)) + 1;
  f.cell_volume = std::pow(s.spacing, D);
  int idx[D];
  for (int k = 0; k < D; ++k) idx[k] = -m;
  for (;;) {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = s.center[k] + (idx[k] + 0.5) * s.spacing;
    if (inside_shape<D>(s, p)) f.points.push_back(p);
    int k = 0;
    for (; k < D; ++k) {
      if (++idx[k] < m) break;
      idx[k] = -m;
    }
    if (k == D) break;
  }
  return f;
}

}  // namespace blastsph
