#pragma once
/// \file kernel.hpp
/// SPH smoothing kernels W(r, h) with support radius 2h (kappa = 2).
///  - Cubic B-spline (Monaghan & Lattanzio 1985; Monaghan 1992, Annu. Rev.
///    Astron. Astrophys. 30, 543), normalisation 2/3, 10/(7 pi), 1/pi over h^d.
///  - Wendland C2 (Wendland 1995, Adv. Comput. Math. 4, 389; Dehnen & Aly
///    2012, MNRAS 425, 1068): (1-s)^3(1+3s) in 1D, (1-s)^4(1+4s) in 2D/3D with
///    s = r/(2h), normalised to 5/(8h), 7/(4 pi h^2), 21/(16 pi h^3).
/// Each kernel returns W and dW/dr; the gradient is dW/dr * x_ij / r.
#include <numbers>

namespace blastsph::kernel {

/// Support radius in units of h for every kernel here.
inline constexpr double kappa = 2.0;

/// Cubic B-spline in KD dimensions.
template <int KD>
struct CubicSpline {
  static constexpr double sigma() {
    if constexpr (KD == 1) return 2.0 / 3.0;
    else if constexpr (KD == 2) return 10.0 / (7.0 * std::numbers::pi);
    else return 1.0 / std::numbers::pi;
  }
  static constexpr double inv_h_pow(double h) {
    const double ih = 1.0 / h;
    if constexpr (KD == 1) return ih;
    else if constexpr (KD == 2) return ih * ih;
    else return ih * ih * ih;
  }
  /// Kernel value W(r, h).
  static double w(double r, double h) {
    const double q = r / h;
    double f = 0.0;
    if (q < 1.0) f = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    else if (q < 2.0) { const double t = 2.0 - q; f = 0.25 * t * t * t; }
    return sigma() * inv_h_pow(h) * f;
  }
  /// Radial derivative dW/dr.
  static double dw(double r, double h) {
    const double q = r / h;
    double f = 0.0;
    if (q < 1.0) f = -3.0 * q + 2.25 * q * q;
    else if (q < 2.0) { const double t = 2.0 - q; f = -0.75 * t * t; }
    return sigma() * inv_h_pow(h) * f / h;
  }
  /// 1/h^KD from ih = 1/h (multiplications only).
  static constexpr double ih_pow(double ih) {
    if constexpr (KD == 1) return ih;
    else if constexpr (KD == 2) return ih * ih;
    else return ih * ih * ih;
  }
  /// dW/dr from ih = 1/h: the same function as dw() without its three
  /// divisions, for the pair loop (docs/performance.md); equal to dw() to
  /// rounding.
  static double dw_ih(double r, double ih) {
    const double q = r * ih;
    double f = 0.0;
    if (q < 1.0) f = -3.0 * q + 2.25 * q * q;
    else if (q < 2.0) { const double t = 2.0 - q; f = -0.75 * t * t; }
    return sigma() * ih_pow(ih) * ih * f;
  }
};

/// Wendland C2 in KD dimensions (support 2h).
template <int KD>
struct WendlandC2 {
  static constexpr double sigma() {
    if constexpr (KD == 1) return 5.0 / 8.0;
    else if constexpr (KD == 2) return 7.0 / (4.0 * std::numbers::pi);
    else return 21.0 / (16.0 * std::numbers::pi);
  }
  static constexpr double inv_h_pow(double h) { return CubicSpline<KD>::inv_h_pow(h); }
  static double w(double r, double h) {
    const double s = 0.5 * r / h;
    if (s >= 1.0) return 0.0;
    const double t = 1.0 - s;
    double f;
    if constexpr (KD == 1) f = t * t * t * (1.0 + 3.0 * s);
    else f = t * t * t * t * (1.0 + 4.0 * s);
    return sigma() * inv_h_pow(h) * f;
  }
  static double dw(double r, double h) {
    const double s = 0.5 * r / h;
    if (s >= 1.0) return 0.0;
    const double t = 1.0 - s;
    double f;  // d f / d s
    if constexpr (KD == 1) f = -12.0 * s * t * t;
    else f = -20.0 * s * t * t * t;
    return sigma() * inv_h_pow(h) * f * 0.5 / h;
  }
  /// dW/dr from ih = 1/h without divisions (see CubicSpline::dw_ih).
  static double dw_ih(double r, double ih) {
    const double s = 0.5 * r * ih;
    if (s >= 1.0) return 0.0;
    const double t = 1.0 - s;
    double f;  // d f / d s
    if constexpr (KD == 1) f = -12.0 * s * t * t;
    else f = -20.0 * s * t * t * t;
    return sigma() * CubicSpline<KD>::ih_pow(ih) * f * 0.5 * ih;
  }
};

/// Runtime choice of kernel, resolved once at set-up.
enum class KernelType { cubic_spline, wendland_c2 };

}  // namespace blastsph::kernel
