#pragma once
/// \file riemann_pair.hpp
/// Second-order interparticle Riemann pair within one material (material key
/// `pair_model = "riemann"`; docs/theory/sph.md 16). Along the line of centres
/// e = x_ij/|x_ij| the pair is the acoustic Riemann problem of
/// physics/contact_pair.hpp (Parshikov & Medin 2002, J. Comput. Phys. 180,
/// 358), but its left and right states are the particles' values
/// reconstructed to the pair's midpoint with their own gradients, each slope
/// limited against the pair difference (MUSCL, van Leer 1979, J. Comput.
/// Phys. 32, 101):
///   q_R = q_i - lim(grad q_i . x_ij, q_i - q_j) / 2     (particle i, right)
///   q_L = q_j + lim(grad q_j . x_ij, q_i - q_j) / 2     (particle j, left)
/// for q = p and q = u = v . e (the velocity slope is e . (grad v) x_ij),
/// with the limiter lim below. On a linear field both states equal the
/// midpoint value and the pair adds no dissipation; at a jump or an extremum
/// the slopes are cut and the pair is the first-order (Godunov-type) contact,
/// whose dissipation is Z_i Z_j/(Z_i + Z_j) times the velocity jump. That is
/// what removes the dispersive wave train behind a weak shock in water
/// without spreading the pulse (docs/theory/underwater.md, "Riemann pairs in
/// the water").
#include <algorithm>
#include <cmath>

#include "blastsph/physics/contact_pair.hpp"

namespace blastsph::physics {

/// Limited slope over the pair: the particle's own slope s (its gradient
/// along x_ij) against the pair difference d, with the monotonized central
/// limiter (van Leer 1977, J. Comput. Phys. 23, 276):
///   lim(s, d) = sign(s) min(2|s|, 2|d|, |s + d|/2) if s d > 0, else 0,
/// the mean of the two slopes cut to twice the smaller one, and 0 at an
/// extremum (s and d of opposite signs). Chosen by measurement against van
/// Leer's harmonic mean (more dissipative), superbee (over-steepens the front
/// into a spike) and minmod (docs/theory/underwater.md, "Riemann pairs in the
/// water").
inline double limited_slope(double s, double d) {
  // written without branches: the sign test is data-dependent in every pair
  const double a = std::min(std::min(2.0 * std::abs(s), 2.0 * std::abs(d)), 0.5 * std::abs(s + d));
  return s * d > 0.0 ? std::copysign(a, s) : 0.0;
}

/// One side of the pair: its pressure and normal velocity u = v . e, their
/// slopes along x_ij (grad p . x_ij and e . (grad v) x_ij) and Z = rho c.
struct PairSide {
  double p, u, z, slope_p, slope_u;
};

/// p*, u* of the pair from the midpoint states of i (right) and j (left).
inline ContactState riemann_pair(const PairSide& i, const PairSide& j) {
  const double dp = i.p - j.p, du = i.u - j.u;
  return acoustic_contact(i.p - 0.5 * limited_slope(i.slope_p, dp), i.u - 0.5 * limited_slope(i.slope_u, du), i.z,
                          j.p + 0.5 * limited_slope(j.slope_p, dp), j.u + 0.5 * limited_slope(j.slope_u, du), j.z);
}

}  // namespace blastsph::physics
