#pragma once
/// \file ring_kernel.hpp
/// Axisymmetric (RZ) ring kernel: the 3-D cubic B-spline integrated over the
/// azimuth, after M. Omang, S. Borve & J. Trulsen, "SPH in spherical and
/// cylindrical coordinates", J. Comput. Phys. 213 (2006) 391-412.
///
/// Each RZ particle is a ring of full mass m = rho * 2 pi r dr dz. The ring
/// kernel used here is the azimuthal *average* of the 3-D kernel,
///
///     W_c(r, z; r', z'; h) = (1 / 2 pi) \int_0^{2 pi} W3(|x - x'|, h) dphi,
///     |x - x'|^2 = r^2 + r'^2 - 2 r r' cos(phi) + (z - z')^2,
///
/// so that rho_i = sum_j m_j W_c(i, j) is the 3-D density (m_j full ring mass)
/// and \int W_c 2 pi r' dr' dz' = 1. W_c is symmetric in (r,z) <-> (r',z').
///
/// With u = ((r - r')^2 + (z - z')^2)/h^2 (minimum distance^2 / h^2) and
/// b = 2 r r' / h^2, W_c = Phi(u, b) / h^3 and
///
///     Phi(u, b)   = (2/pi^2) \int_0^{pi/2} w(q) dpsi,  q^2 = u + 2 b sin^2(psi)
///     Phi_u(u, b) = (2/pi^2) \int_0^{pi/2} w'(q)/(2q) dpsi
///     Phi_b(u, b) = (2/pi^2) \int_0^{pi/2} w'(q)/(2q) 2 sin^2(psi) dpsi
///
/// (w: the dimensionless cubic spline, sigma_3 = 1/pi folded into 2/pi^2;
/// Phi_b is the b-derivative at fixed u, i.e. F_a + F_b in the (a, b)
/// invariants). Support: u < 4. For b -> infinity Phi ~ 1/sqrt(b) (the ring
/// becomes a straight line), so the table stores the smooth scaled functions
///
///     H = Phi / s,  P = Phi_u / s,  Q = Phi_b / s^3,   s = 1/sqrt(1 + b),
///
/// on a uniform grid in t = sqrt(u) in [0, 2] and s in [0, 1]; s = 0 (b = inf)
/// is the exact line limit, so every b >= 0 is covered without a switch.
/// Interpolation is bilinear. Derivation and accuracy: docs/theory/rz.md.
#include <algorithm>
#include <cmath>
#include <vector>

namespace blastsph {

/// Ring kernel and its partial derivatives at one pair (all 1/length^3 units
/// for w; derivatives per unit length). dW/dz' = -dw_dz.
struct RingKernelValue {
  double w;       ///< W_c(r, z; r', z'; h)
  double dw_dr;   ///< dW_c / dr   (first ring's radius)
  double dw_dz;   ///< dW_c / dz   (= -dW_c/dz')
  double dw_drp;  ///< dW_c / dr'  (second ring's radius)
  double dw_dh;   ///< dW_c / dh   (for variable smoothing length)
  /// 2 Phi_u / h^5 = dW_c/d(u h^2) * 2: with the in-plane separation
  /// (r - r', z - z') it gives the central part of the gradient
  /// (dw_dz = g_phi_u (z - z')); used by the in-plane artificial viscosity.
  double g_phi_u;
};

/// Invariant-level kernel: Phi, dPhi/du (fixed b), dPhi/db (fixed u).
struct RingKernelInvariants {
  double phi, phi_u, phi_b;
};

/// Direct adaptive Gauss-Legendre quadrature of Phi, Phi_u, Phi_b (b >= 0).
/// Reference for tests and for building the table; slow.
RingKernelInvariants ring_kernel_invariants_quadrature(double u, double b);

/// Direct quadrature of the ring kernel and derivatives (reference; slow).
/// Same conventions as RingKernelTable::eval.
RingKernelValue ring_kernel_quadrature(double r, double z, double rp, double zp,
                                       double h);

/// Tabulated ring kernel. Built once; eval() is const, allocation-free and
/// safe to call concurrently from any number of threads.
class RingKernelTable {
 public:
  /// Support radius in units of h (cubic B-spline).
  static constexpr double kappa = 2.0;

  /// n_t intervals in t = sqrt(u) on [0, 2], n_s intervals in s on [0, 1].
  /// Defaults (256 x 256, ~1.6 MB) give < 1e-4 of the kernel peak; see
  /// tests/unit/test_ring_kernel.cpp for measured numbers.
  explicit RingKernelTable(int n_t = 256, int n_s = 256);

  /// A process-wide table with the default resolution (built on first use,
  /// thread-safe initialisation).
  static const RingKernelTable& shared();

  /// Kernel and derivatives for rings at (r, z) and (rp, zp), common h > 0.
  /// r, rp are radii (>= 0); a negative radius is treated as the same ring
  /// (W even in r and in rp), derivative signs follow.
  RingKernelValue eval(double r, double z, double rp, double zp, double h) const;

  /// Kernel value only (density sums).
  double value(double r, double z, double rp, double zp, double h) const;

  /// Interpolated invariants (for tests): u >= 0, b >= 0.
  RingKernelInvariants invariants(double u, double b) const;

  int n_t() const { return n_t_; }
  int n_s() const { return n_s_; }

 private:
  struct Node {
    double H, P, Q;
  };
  struct Cell {
    const Node *n00, *n10, *n01, *n11;  // (t, s), (t+, s), (t, s+), (t+, s+)
    double ft, fs;
  };
  Cell locate(double t, double s) const {
    // a NaN argument (a ring whose h or position went NaN inside a step)
    // reads the first cell instead of an index out of the table: the step's
    // guard then stops the run on the NaN state with its diagnostic
    // (docs/deck.md 12) rather than the process crashing here
    const double x = t >= 0.0 ? std::min(t, 2.0) * inv_dt_ : 0.0;
    const double y = s >= 0.0 ? s * inv_ds_ : 0.0;
    const int i = std::min(static_cast<int>(x), n_t_ - 1);
    const int j = std::min(static_cast<int>(y), n_s_ - 1);
    const Node* base = nodes_.data() + static_cast<std::size_t>(j) * stride_ + i;
    return Cell{base, base + 1, base + stride_, base + stride_ + 1, x - i, y - j};
  }

  int n_t_, n_s_;
  std::size_t stride_;
  double inv_dt_, inv_ds_;
  std::vector<Node> nodes_;  // index j * (n_t + 1) + i, t fastest
};

inline RingKernelValue RingKernelTable::eval(double r, double z, double rp,
                                             double zp, double h) const {
  const double ra = std::fabs(r), rpa = std::fabs(rp);
  const double ih = 1.0 / h, ih2 = ih * ih, ih3 = ih2 * ih;
  const double dr = ra - rpa, dz = z - zp;
  const double u = (dr * dr + dz * dz) * ih2;
  const double b = 2.0 * ra * rpa * ih2;
  const double s = 1.0 / std::sqrt(1.0 + b);
  const Cell c = locate(std::sqrt(u), s);
  const double w00 = (1.0 - c.ft) * (1.0 - c.fs), w10 = c.ft * (1.0 - c.fs);
  const double w01 = (1.0 - c.ft) * c.fs, w11 = c.ft * c.fs;
  const double H = w00 * c.n00->H + w10 * c.n10->H + w01 * c.n01->H + w11 * c.n11->H;
  const double P = w00 * c.n00->P + w10 * c.n10->P + w01 * c.n01->P + w11 * c.n11->P;
  const double Q = w00 * c.n00->Q + w10 * c.n10->Q + w01 * c.n01->Q + w11 * c.n11->Q;
  const double phi = s * H, phi_u = s * P, phi_b = s * s * s * Q;
  const double g = 2.0 * ih2 * ih3;
  RingKernelValue v;
  v.w = phi * ih3;
  v.dw_dr = std::copysign(1.0, r) * g * (phi_u * dr + phi_b * rpa);
  v.dw_drp = std::copysign(1.0, rp) * g * (phi_b * ra - phi_u * dr);
  v.dw_dz = g * phi_u * dz;
  v.dw_dh = -ih * (3.0 * v.w + 2.0 * ih3 * (u * phi_u + b * phi_b));
  v.g_phi_u = g * phi_u;
  return v;
}

inline double RingKernelTable::value(double r, double z, double rp, double zp,
                                     double h) const {
  const double ih2 = 1.0 / (h * h);
  const double dr = std::fabs(r) - std::fabs(rp), dz = z - zp;
  const double u = (dr * dr + dz * dz) * ih2;
  const double s = 1.0 / std::sqrt(1.0 + 2.0 * std::fabs(r * rp) * ih2);
  const Cell c = locate(std::sqrt(u), s);
  const double H = (1.0 - c.fs) * ((1.0 - c.ft) * c.n00->H + c.ft * c.n10->H) +
                   c.fs * ((1.0 - c.ft) * c.n01->H + c.ft * c.n11->H);
  return s * H * ih2 * std::sqrt(ih2);
}

}  // namespace blastsph
