// physics/riemann_pair.hpp and solver/stage_gradients.hpp: the second-order
// Riemann pair within one material (docs/theory/sph.md 16).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blastsph/core/kernel.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/physics/riemann_pair.hpp"
#include "blastsph/solver/stage_gradients.hpp"

using namespace blastsph;
namespace ph = blastsph::physics;

TEST(RiemannPair, MonotonizedCentralLimiter) {
  EXPECT_EQ(ph::limited_slope(1.0, 1.0), 1.0);    // a linear field keeps its slope
  EXPECT_EQ(ph::limited_slope(-2.0, -2.0), -2.0);
  EXPECT_EQ(ph::limited_slope(1.0, -1.0), 0.0);   // an extremum: first order
  EXPECT_EQ(ph::limited_slope(0.0, 3.0), 0.0);
  EXPECT_EQ(ph::limited_slope(1.0, 3.0), 2.0);    // the mean (s + d)/2
  EXPECT_EQ(ph::limited_slope(1.0, 10.0), 2.0);   // cut to 2 min(|s|, |d|)
  EXPECT_EQ(ph::limited_slope(-10.0, -1.0), -2.0);
}

TEST(RiemannPair, LinearFieldGivesTheMidpointState) {
  // p and u linear along the pair: both reconstructed states are the
  // midpoint values, so p*, u* are those values whatever the impedances
  // and the pair adds no dissipation
  const double zi = 1.5e6, zj = 1.6e6;
  const ph::PairSide i{3.0e7, 10.0, zi, 2.0e7, 8.0};  // slopes = the pair differences
  const ph::PairSide j{1.0e7, 2.0, zj, 2.0e7, 8.0};
  const auto c = ph::riemann_pair(i, j);
  EXPECT_NEAR(c.p, 2.0e7, 1e-8 * 2.0e7);
  EXPECT_NEAR(c.u, 6.0, 1e-12 * 6.0);
}

TEST(RiemannPair, ExtremumFallsBackToTheFirstOrderContact) {
  // slopes of the other sign than the pair difference (a crest between
  // them): no reconstruction, the acoustic contact of the particle values
  const ph::PairSide i{3.0e7, -5.0, 1.5e6, -1.0e7, 4.0};
  const ph::PairSide j{1.0e7, 2.0, 1.6e6, -3.0e6, 2.0};
  const auto c = ph::riemann_pair(i, j);
  const auto a = ph::acoustic_contact(3.0e7, -5.0, 1.5e6, 1.0e7, 2.0, 1.6e6);
  EXPECT_EQ(c.p, a.p);
  EXPECT_EQ(c.u, a.u);
  // an approaching pair (u_j > u_i along e from j to i) is compressed: p* above the mean
  EXPECT_GT(c.p, 2.0e7);
}

TEST(RiemannPair, SymmetricInTheTwoParticles) {
  // seen from j: e and x_ij change sign, so u and grad p . x_ij change sign
  // and e . (grad v) x_ij does not; p* is the same and u* changes sign (the
  // pair conserves momentum and energy, physics/contact_pair.hpp)
  const ph::PairSide i{3.1e7, 12.0, 1.5e6, 1.2e7, 5.0};
  const ph::PairSide j{1.0e7, 1.0, 1.6e6, 2.5e7, 9.0};
  const ph::PairSide i2{j.p, -j.u, j.z, -j.slope_p, j.slope_u};
  const ph::PairSide j2{i.p, -i.u, i.z, -i.slope_p, i.slope_u};
  const auto a = ph::riemann_pair(i, j);
  const auto b = ph::riemann_pair(i2, j2);
  EXPECT_NEAR(a.p, b.p, 1e-9 * std::abs(a.p));
  EXPECT_NEAR(a.u, -b.u, 1e-9 * std::abs(a.u));
}

namespace {

template <int D>
Particles<D> lattice(int n, double dx, double rho, bool rz) {
  Particles<D> P;
  std::vector<Vec<D>> xs;
  const int m = D == 1 ? n : n;
  const int ny = D >= 2 ? m : 1, nz = D >= 3 ? m : 1;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c) {
        Vec<D> x{};
        x[0] = (a + 0.5) * dx;
        if constexpr (D >= 2) x[1] = (b + 0.5) * dx;
        if constexpr (D >= 3) x[2] = (c + 0.5) * dx;
        xs.push_back(x);
      }
  P.resize(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    P.x[i] = xs[i];
    P.rho[i] = rho;
    P.h[i] = 1.3 * dx;
    const double vol = rz ? 2.0 * 3.141592653589793 * xs[i][0] * dx * dx : std::pow(dx, D);
    P.m[i] = rho * vol;
    P.mat[i] = 0;
    P.active[i] = 1;
  }
  return P;
}

/// p = p0 + g . x, v_a = sum_b A_ab x_b on a block with free faces (and in
/// RZ the axis): the corrected gradients are exact at every particle
/// (within rounding of the sums), the faces and corners included.
template <int D, bool RZ = false>
void check_linear_field_exact(int n) {
  const double dx = 0.01;
  Particles<D> P = lattice<D>(n, dx, 1000.0, RZ);
  const double g[3] = {3.0e8, -1.0e8, 2.0e8};
  const double A[3][3] = {{40.0, -10.0, 5.0}, {7.0, -30.0, 2.0}, {-4.0, 9.0, 15.0}};
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.p[i] = 1.0e7;
    for (int a = 0; a < D; ++a) {
      P.p[i] += g[a] * P.x[i][a];
      P.v[i][a] = 0.0;
      for (int b = 0; b < D; ++b) P.v[i][a] += A[a][b] * P.x[i][b];
    }
  }
  std::vector<Material> mats(1);
  mats[0].riemann = true;
  NeighbourSearch<D> ns;
  ns.build(P.x, P.h, P.active, 2.0, true);
  PairGradients<D> G;
  stage_pair_gradients<D, kernel::CubicSpline<D>>(P, ns, mats, P.size(), RZ, G);
  double worst_p = 0.0, worst_v = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int a = 0; a < D; ++a) {
      worst_p = std::max(worst_p, std::abs(G.p(i)[a] - g[a]) / 3.0e8);
      for (int b = 0; b < D; ++b) worst_v = std::max(worst_v, std::abs(G.v(i, a)[b] - A[a][b]) / 40.0);
    }
  // exact up to the rounding of sums of ~100 terms of size p0 / h
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
}

}  // namespace

TEST(PairGradients, ExactForLinearFields1D) { check_linear_field_exact<1>(20); }
TEST(PairGradients, ExactForLinearFields3DWithFreeFaces) { check_linear_field_exact<3>(8); }
TEST(PairGradients, ExactForLinearFieldsRZOnTheAxis) { check_linear_field_exact<2, true>(12); }

TEST(PairGradients, OtherMaterialsNeitherGetNorGiveGradients) {
  // a particle of another material contributes nothing (the interface stays
  // a first-order contact) and a non-Riemann material has zero gradients
  Particles<1> P = lattice<1>(20, 0.01, 1000.0, false);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.p[i] = 1.0e9 * P.x[i][0];
    if (i >= 10) P.mat[i] = 1;
    if (i >= 10) P.p[i] = 5.0e9;  // a jump into the other material
  }
  std::vector<Material> mats(2);
  mats[0].riemann = true;
  NeighbourSearch<1> ns;
  ns.build(P.x, P.h, P.active, 2.0, true);
  PairGradients<1> G;
  stage_pair_gradients<1, kernel::CubicSpline<1>>(P, ns, mats, P.size(), false, G);
  EXPECT_NEAR(G.p(9)[0], 1.0e9, 1e-6 * 1.0e9);  // next to the interface: its own material's slope
  EXPECT_EQ(G.p(12)[0], 0.0);
}

TEST(PairGradients, MirrorGhostsFlipTheMirroredComponents) {
  PairGradients<2> G;
  G.g.assign(2 * PairGradients<2>::stride, 0.0);
  const double src[6] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};  // grad p, then rows of grad v
  for (int k = 0; k < 6; ++k) G.g[k] = src[k];
  mirror_pair_gradients<2>(G, 1, std::vector<uint32_t>{0}, std::vector<uint8_t>{1u});  // mirrored along x
  // grad p: x component flips; grad v: v_x,y and v_y,x flip, the diagonal stays
  EXPECT_EQ(G.p(1)[0], -1.0);
  EXPECT_EQ(G.p(1)[1], 2.0);
  EXPECT_EQ(G.v(1, 0)[0], 3.0);
  EXPECT_EQ(G.v(1, 0)[1], -4.0);
  EXPECT_EQ(G.v(1, 1)[0], -5.0);
  EXPECT_EQ(G.v(1, 1)[1], 6.0);
}

// The rates of Riemann pairs conserve momentum and total energy pair by pair
// (docs/theory/sph.md 16): on a jittered cloud with random p, v (approaching
// and receding pairs, gradients of every sign, so that the limiter takes all
// its branches), sum_i m_i dv_i = 0 and sum_i m_i (v_i . dv_i + de_i) = 0 to
// rounding, in 3-D through stage_rates and in RZ (ring formulation, without
// the near-axis correction, which moves energy on purpose) through
// stage_rates_rz (z-momentum and energy).
#include <random>

#include "blastsph/core/geometry.hpp"
#include "blastsph/solver/stage_rates.hpp"
#include "blastsph/solver/stage_rates_rz.hpp"

namespace {

template <int D>
Particles<D> jittered_cloud(int n1, unsigned seed, bool rz) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dx = 1.0 / n1;
  Particles<D> P;
  std::size_t n = 1;
  for (int k = 0; k < D; ++k) n *= static_cast<std::size_t>(n1);
  P.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    std::size_t r = q;
    for (int k = 0; k < D; ++k) {
      P.x[q][k] = dx * (static_cast<double>(r % n1) + 0.5 + 0.2 * u(rng));
      r /= static_cast<std::size_t>(n1);
      P.v[q][k] = u(rng);
    }
    P.h[q] = 1.3 * dx * (1.0 + 0.1 * u(rng));
    P.rho[q] = 1.0 + 0.1 * u(rng);
    P.p[q] = 1.0 + 0.5 * u(rng) + 0.3 * P.x[q][0];
    P.c[q] = 1.0 + 0.2 * u(rng);
    const double vol = rz ? 2.0 * 3.141592653589793 * P.x[q][0] * dx * dx : std::pow(dx, D);
    P.m[q] = P.rho[q] * vol * (1.0 + 0.1 * u(rng));
    P.mat[q] = 0;
    P.active[q] = 1;
  }
  return P;
}

template <int D>
void expect_conserved(const Particles<D>& P, int first_component) {
  double mom[3] = {0, 0, 0}, mom_scale = 0.0, energy = 0.0, energy_scale = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (int k = 0; k < D; ++k) {
      mom[k] += P.m[i] * P.dv[i][k];
      mom_scale += P.m[i] * std::abs(P.dv[i][k]);
    }
    energy += P.m[i] * (dot(P.v[i], P.dv[i]) + P.de[i]);
    energy_scale += P.m[i] * std::abs(P.de[i]);
  }
  ASSERT_GT(energy_scale, 0.0);
  for (int k = first_component; k < D; ++k) EXPECT_LT(std::abs(mom[k]), 1e-12 * mom_scale) << "component " << k;
  EXPECT_LT(std::abs(energy), 1e-12 * energy_scale);
}

/// One Riemann material, its neighbour lists and gradients.
template <int D, class K>
struct RiemannSetup {
  std::vector<Material> mats;
  NumericsConfig cfg;
  NeighbourSearch<D> ns;
  PairGradients<D> G;
  RiemannSetup(const Particles<D>& P, bool rz) : mats(1) {
    mats[0].riemann = true;
    cfg.density = DensityModel::continuity;
    ns.build(P.x, P.h, P.active, 2.0, true);
    stage_pair_gradients<D, K>(P, ns, mats, P.size(), rz, G);
  }
};

}  // namespace

TEST(RiemannPair, Conserves3D) {
  using K = kernel::CubicSpline<3>;
  Particles<3> P = jittered_cloud<3>(9, 5, false);
  RiemannSetup<3, K> s(P, false);
  auto& [mats, cfg, ns, G] = s;
  stage_rates<Geom3D, K>(P, ns, mats, cfg, P.size(), &G);
  expect_conserved<3>(P, 0);
  // the Riemann branch was taken: without gradients (the viscosity form) the rates differ
  const std::vector<Vec<3>> dv = P.dv;
  stage_rates<Geom3D, K>(P, ns, mats, cfg, P.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) diff = std::max(diff, std::abs(P.dv[i][0] - dv[i][0]));
  EXPECT_GT(diff, 1e-3);
}

TEST(RiemannPair, ConservesRZRing) {
  using K = kernel::CubicSpline<2>;
  Particles<2> P = jittered_cloud<2>(14, 9, true);
  RiemannSetup<2, K> s(P, true);
  auto& [mats, cfg, ns, G] = s;
  cfg.rz_formulation = RzFormulation::ring;
  cfg.axis = AxisTreatment::mirror;  // ring formulation: no ghosts, no repulsion
  cfg.axis_gradient = AxisGradient::conservative;
  stage_rates_rz<K>(P, ns, mats, cfg, P.size(), &G);
  expect_conserved<2>(P, 1);  // z-momentum (the hoop stress takes r-momentum)
}
