// Ring kernel of Omang, Borve & Trulsen 2006 (core/ring_kernel.hpp): the 3-D
// cubic spline averaged over the azimuth, as a direct quadrature and as the
// default 256 x 256 table.
//  - normalisation: \int W_c(r, z; r', z') 2 pi r' dr' dz' = 1 for rings at
//    r/h = 0, 0.05, 0.3, 1, 3, 50 (Gauss-Legendre product rule on 8 x 8
//    panels per h in (r', z'), panels split at the kernel's kinks only
//    approximately, so the tolerance is 2e-4);
//  - limits: at r = 0 the ring kernel is the 3-D kernel of the distance; for
//    r >> h it tends to the line kernel (the table's s = 0 row);
//  - symmetry: W_c(i; j) = W_c(j; i), dW/dr(i; j) = dW/dr'(j; i),
//    dW/dz antisymmetric;
//  - derivatives (dr, dr', dz, dh) of the quadrature against central finite
//    differences of the quadrature value;
//  - table against quadrature over random pairs in the support: errors of W
//    relative to the peak 1/(pi h^3), of the derivatives relative to the peak
//    of |dW/dr| (printed and recorded as test properties).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "blastsph/core/kernel.hpp"
#include "blastsph/core/ring_kernel.hpp"

using namespace blastsph;

namespace {

constexpr double kPi = std::numbers::pi;

// Gauss-Legendre 8-point rule on [-1, 1].
constexpr std::array<double, 8> kGx = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                       -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                       0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGw = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                       0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                       0.2223810344533745, 0.1012285362903763};

/// \int W 2 pi r' dr' dz' over the support of a ring at (r, 0), panels of
/// h/8 in r' and z', with W from `w(r, z, rp, zp, h)`.
template <class F>
double ring_integral(const F& w, double r, double h) {
  const double rlo = std::max(0.0, r - 2.0 * h), rhi = r + 2.0 * h;
  const int nr = static_cast<int>(std::ceil((rhi - rlo) / (h / 8.0)));
  const int nz = 32;
  const double dr = (rhi - rlo) / nr, dz = 4.0 * h / nz;
  double s = 0.0;
  for (int a = 0; a < nr; ++a)
    for (int b = 0; b < nz; ++b)
      for (int p = 0; p < 8; ++p)
        for (int q = 0; q < 8; ++q) {
          const double rp = rlo + (a + 0.5 + 0.5 * kGx[p]) * dr;
          const double zp = -2.0 * h + (b + 0.5 + 0.5 * kGx[q]) * dz;
          s += 0.25 * kGw[p] * kGw[q] * dr * dz * 2.0 * kPi * rp * w(r, 0.0, rp, zp, h);
        }
  return s;
}

}  // namespace

TEST(RingKernel, NormalisationQuadratureAndTable) {
  const RingKernelTable& T = RingKernelTable::shared();
  const double h = 0.7;
  for (double rh : {0.0, 0.05, 0.3, 1.0, 3.0, 50.0}) {
    const double r = rh * h;
    const double iq = ring_integral(
        [](double a, double b, double c, double d, double hh) { return ring_kernel_quadrature(a, b, c, d, hh).w; }, r,
        h);
    const double it = ring_integral(
        [&T](double a, double b, double c, double d, double hh) { return T.value(a, b, c, d, hh); }, r, h);
    std::printf("ring kernel normalisation r/h = %5.2f: quadrature %.7f table %.7f\n", rh, iq, it);
    EXPECT_NEAR(iq, 1.0, 2e-4) << "r/h = " << rh;
    EXPECT_NEAR(it, 1.0, 2e-4) << "r/h = " << rh;
  }
}

TEST(RingKernel, AxisLimitIsTheThreeDKernel) {
  const double h = 1.3;
  for (double rp : {0.0, 0.4, 1.1, 2.2}) {
    for (double dz : {0.0, 0.5, 1.7}) {
      const double d = std::hypot(rp, dz);
      const double w3 = kernel::CubicSpline<3>::w(d, h);
      EXPECT_NEAR(ring_kernel_quadrature(0.0, 0.0, rp, dz, h).w, w3, 1e-12 / (h * h * h));
      EXPECT_NEAR(RingKernelTable::shared().value(0.0, 0.0, rp, dz, h), w3, 2e-4 / (kPi * h * h * h));
    }
  }
}

TEST(RingKernel, LargeRadiusTendsToTheLineKernel) {
  // r = r' = R >> h: W_c ~ (1 / 2 pi R) \int W3(sqrt(d^2 + y^2)) dy (the ring
  // is a straight line of mass per length m / 2 pi R).
  const double h = 1.0, R = 2000.0;
  double line0 = 0.0;
  for (double d : {0.0, 0.5, 1.2, 1.9}) {
    double line = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double y = (k + 0.5) * 4.0 / n - 2.0;
      line += kernel::CubicSpline<3>::w(std::hypot(d, y), h) * 4.0 / n;
    }
    line /= 2.0 * kPi * R;
    if (d == 0.0) line0 = line;
    const double q = ring_kernel_quadrature(R, 0.0, R, d, h).w;
    const double t = RingKernelTable::shared().value(R, 0.0, R, d, h);
    // 1/R corrections of the curvature are O(h^2/R^2); table error relative to the peak
    EXPECT_NEAR(q / line, 1.0, 1e-4) << d;
    EXPECT_NEAR(t, line, 1e-4 * line0) << d;
  }
}

TEST(RingKernel, Symmetry) {
  const RingKernelTable& T = RingKernelTable::shared();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double h = 0.9;
  for (int k = 0; k < 200; ++k) {
    const double r = 4.0 * h * U(rng), z = h * U(rng);
    const double rp = std::max(0.0, r + 2.0 * h * (2.0 * U(rng) - 1.0)), zp = z + 2.0 * h * (2.0 * U(rng) - 1.0);
    for (int which = 0; which < 2; ++which) {
      const RingKernelValue a = which ? T.eval(r, z, rp, zp, h) : ring_kernel_quadrature(r, z, rp, zp, h);
      const RingKernelValue b = which ? T.eval(rp, zp, r, z, h) : ring_kernel_quadrature(rp, zp, r, z, h);
      const double s = 1e-12 / std::pow(h, 4);
      EXPECT_NEAR(a.w, b.w, 1e-12 / std::pow(h, 3));
      EXPECT_NEAR(a.dw_dr, b.dw_drp, s);
      EXPECT_NEAR(a.dw_drp, b.dw_dr, s);
      EXPECT_NEAR(a.dw_dz, -b.dw_dz, s);
      EXPECT_NEAR(a.dw_dh, b.dw_dh, s);
    }
  }
}

TEST(RingKernel, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double h = 1.1, eps = 1e-5 * h;
  double worst = 0.0, peak = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double r = 0.02 * h + 5.0 * h * U(rng), z = 0.0;
    const double rp = std::max(0.02 * h, r + 2.0 * h * (2.0 * U(rng) - 1.0)), zp = 2.0 * h * (2.0 * U(rng) - 1.0);
    auto W = [](double a, double b, double c, double d, double hh) {
      return ring_kernel_quadrature(a, b, c, d, hh).w;
    };
    const RingKernelValue v = ring_kernel_quadrature(r, z, rp, zp, h);
    const double fr = (W(r + eps, z, rp, zp, h) - W(r - eps, z, rp, zp, h)) / (2 * eps);
    const double frp = (W(r, z, rp + eps, zp, h) - W(r, z, rp - eps, zp, h)) / (2 * eps);
    const double fz = (W(r, z + eps, rp, zp, h) - W(r, z - eps, rp, zp, h)) / (2 * eps);
    const double fh = (W(r, z, rp, zp, h + eps) - W(r, z, rp, zp, h - eps)) / (2 * eps);
    for (double e : {v.dw_dr - fr, v.dw_drp - frp, v.dw_dz - fz, v.dw_dh - fh}) worst = std::max(worst, std::abs(e));
    peak = std::max({peak, std::abs(v.dw_dr), std::abs(v.dw_dz)});
  }
  std::printf("ring kernel derivatives vs finite differences: max error %.3e, relative to peak %.3e\n", worst,
              worst / peak);
  EXPECT_LT(worst, 1e-6 * peak);
}

TEST(RingKernel, TableAgainstQuadrature) {
  const RingKernelTable& T = RingKernelTable::shared();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double h = 1.0;
  const double w_peak = 1.0 / (kPi * h * h * h);
  double err_w = 0.0, err_d = 0.0, d_peak = 0.0, err_h = 0.0;
  for (int k = 0; k < 4000; ++k) {
    // radii from the axis to far out (log-spread), pairs within the support
    const double r = h * (U(rng) < 0.3 ? 2.0 * U(rng) : std::exp(std::log(100.0) * U(rng)));
    const double ang = 2.0 * kPi * U(rng), d = 2.0 * h * std::sqrt(U(rng));
    const double rp = std::abs(r + d * std::cos(ang)), zp = d * std::sin(ang);
    const RingKernelValue q = ring_kernel_quadrature(r, 0.0, rp, zp, h);
    const RingKernelValue t = T.eval(r, 0.0, rp, zp, h);
    err_w = std::max(err_w, std::abs(t.w - q.w));
    err_d = std::max({err_d, std::abs(t.dw_dr - q.dw_dr), std::abs(t.dw_drp - q.dw_drp), std::abs(t.dw_dz - q.dw_dz)});
    err_h = std::max(err_h, std::abs(t.dw_dh - q.dw_dh));
    d_peak = std::max({d_peak, std::abs(q.dw_dr), std::abs(q.dw_dz)});
    EXPECT_NEAR(T.value(r, 0.0, rp, zp, h), t.w, 1e-15);
    // the central factor of the in-plane viscosity: g Phi_u (z - z') = dW/dz
    EXPECT_NEAR(t.g_phi_u * (0.0 - zp), t.dw_dz, 1e-14 * d_peak + 1e-15);
    EXPECT_NEAR(q.g_phi_u * (0.0 - zp), q.dw_dz, 1e-14 * d_peak + 1e-15);
    EXPECT_LE(t.g_phi_u, 0.0);
  }
  std::printf("ring kernel table 256x256 vs quadrature: |dW| max %.3e of peak W; derivatives %.3e of peak |dW/dr|; "
              "dW/dh %.3e\n",
              err_w / w_peak, err_d / d_peak, err_h / d_peak);
  ::testing::Test::RecordProperty("table_w_error_rel_peak", std::to_string(err_w / w_peak));
  ::testing::Test::RecordProperty("table_grad_error_rel_peak", std::to_string(err_d / d_peak));
  EXPECT_LT(err_w, 1e-4 * w_peak);
  EXPECT_LT(err_d, 2e-3 * d_peak);
  EXPECT_LT(err_h, 5e-3 * d_peak);
}

TEST(RingKernel, OutsideSupportIsZero) {
  const RingKernelTable& T = RingKernelTable::shared();
  const RingKernelValue v = T.eval(1.0, 0.0, 1.0, 2.0001, 1.0);
  EXPECT_EQ(v.w, 0.0);
  EXPECT_EQ(v.dw_dr, 0.0);
  EXPECT_EQ(v.dw_dz, 0.0);
  EXPECT_EQ(ring_kernel_quadrature(3.0, 0.0, 0.9, 0.0, 1.0).w, 0.0);
}

// A ring whose h or position went NaN inside a step must not make the table
// lookup read outside the table (a segfault seen in a full free-field run,
// 2026-12-15): the lookup falls back to the first cell and the NaN reaches
// the rates, where the step's guard stops the run with its diagnostic.
TEST(RingKernel, NanArgumentsStayInsideTheTable) {
  const RingKernelTable& T = RingKernelTable::shared();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& a : {std::array<double, 5>{0.1, 0.0, 0.1, 0.01, nan}, std::array<double, 5>{nan, 0.0, 0.1, 0.0, 0.02},
                        std::array<double, 5>{0.1, nan, 0.1, 0.0, 0.02}, std::array<double, 5>{0.1, 0.0, 0.1, 0.0, 0.0}}) {
    const RingKernelValue v = T.eval(a[0], a[1], a[2], a[3], a[4]);
    const double w = T.value(a[0], a[1], a[2], a[3], a[4]);
    EXPECT_FALSE(std::isfinite(v.w) && std::isfinite(w) && std::isfinite(v.dw_dr) && std::isfinite(v.dw_dz))
        << "a NaN or zero-h input gave finite kernel values";
  }
}
