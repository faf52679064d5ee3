#pragma once
/// \file sensor_footprint.hpp
/// How a particle's push on the wall is shared among the sensor cells
/// (docs/theory/sensor.md 3.1). With `[wall] map = "footprint"` (default)
/// the normal force f_n of particle i is spread over its kernel footprint on
/// the plane with the tensor product of two one-dimensional cubic B-splines
/// (the M4 assignment function of particle-mesh codes, Hockney & Eastwood
/// 1988, "Computer Simulation Using Particles", ch. 5) of width
/// b = max(h_i, cell size) along each axis, integrated exactly over each cell:
///   P_k += f_n w_u(k) w_v(k) / A_cell,
///   w_u = F((u_1 - u_i)/b) - F((u_0 - u_i)/b),
/// with [u_0, u_1] the cell's extent and F the cumulative of the spline, so
/// the weights of a footprint inside the plate sum to one and the map's
/// integral is the particles' normal force. With `map = "cell"` the whole
/// f_n goes to the cell the particle projects into (the weights are the
/// indicator of that cell).
#include <algorithm>
#include <cmath>

namespace blastsph::sensor {

/// Cumulative of the normalised 1-D cubic B-spline of support [-2, 2]:
/// w(q) = (2 - |q|)^3 / 6 - 4 (1 - |q|)^3 / 6 for |q| < 1, (2 - |q|)^3 / 6
/// for 1 <= |q| < 2, 0 beyond; F(-2) = 0, F(0) = 1/2, F(2) = 1.
inline double m4_cumulative(double q) {
  const double s = std::min(std::abs(q), 2.0), m = std::min(s, 1.0);
  const double a = 2.0 - s, b = 1.0 - m;
  const double g = (16.0 - a * a * a * a) / 24.0 - (1.0 - b * b * b * b) / 6.0;  // integral over [0, s]
  return q < 0.0 ? 0.5 - g : 0.5 + g;
}

/// Weights of the cells [lo + k d, lo + (k + 1) d), k = first .. first + count - 1,
/// for a footprint centred at x with smoothing length h (h <= 0: the cell of x
/// alone). Returns the first cell index and fills w (count entries, at most
/// `cap`); cells outside [0, n) are dropped, so near an edge the weights sum
/// to less than one.
template <int Cap>
int footprint_weights(double x, double h, double lo, double d, int n, double (&w)[Cap], int& first) {
  const double rel = (x - lo) / d;
  if (!(h > 0.0)) {
    const long k = static_cast<long>(std::floor(rel));
    first = static_cast<int>(k);
    if (k < 0 || k >= n) return 0;
    w[0] = 1.0;
    return 1;
  }
  long k0 = static_cast<long>(std::floor((x - 2.0 * h - lo) / d));
  long k1 = static_cast<long>(std::floor((x + 2.0 * h - lo) / d));
  k0 = std::max(k0, 0L);
  k1 = std::min(k1, static_cast<long>(n) - 1);
  if (k1 - k0 + 1 > Cap) {  // a footprint wider than Cap cells: keep the middle Cap ones
    const long mid = static_cast<long>(std::floor(rel));
    k0 = std::max(k0, mid - Cap / 2);
    k1 = std::min(k1, k0 + Cap - 1);
  }
  first = static_cast<int>(k0);
  if (k1 < k0) return 0;
  double prev = m4_cumulative((lo + static_cast<double>(k0) * d - x) / h);
  for (long k = k0; k <= k1; ++k) {
    const double next = m4_cumulative((lo + static_cast<double>(k + 1) * d - x) / h);
    w[k - k0] = next - prev;
    prev = next;
  }
  return static_cast<int>(k1 - k0 + 1);
}

}  // namespace blastsph::sensor
