#pragma once
/// \file stage_gradients.hpp
/// Pressure and velocity gradients of the particles whose material uses
/// Riemann pairs (`pair_model = "riemann"`, physics/riemann_pair.hpp,
/// docs/theory/sph.md 16), for the reconstruction of the pair's states. Per
/// particle, over its neighbours of the same material only (the interface
/// with another material stays a first-order contact):
///   g_i = [sum_j V_j (q_j - q_i) grad_i W_ij] M_i^-1,
///   M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij,
/// the kernel-gradient-corrected form of physics/velocity_gradient.hpp (exact
/// for a linear field on any support: a free surface, the bubble wall, the
/// axis), with V_j = m_j/rho_j, and in RZ the area V_j = m_j/(2 pi r_j rho_j)
/// with the deck's 2-D kernel in the (r, z) plane (the correction makes the
/// weights' scale irrelevant). A particle whose M is too poorly conditioned
/// keeps the uncorrected sum. Mirror ghosts take their source's gradients with
/// the mirrored components' signs flipped; halo particles (MPI) get their
/// owners' values; other ghosts (wall particles) have none and their pairs
/// use zero slopes (first order).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/parallel.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/physics/riemann_pair.hpp"
#include "blastsph/physics/velocity_gradient.hpp"

namespace blastsph {

/// Per particle: grad p (D values) and grad v (D x D, row a = grad v_a), in
/// one array of stride D + D^2 (so that a halo refresh moves one block).
template <int D>
struct PairGradients {
  static constexpr int stride = D + D * D;
  std::vector<double> g;
  std::vector<double> volume;  ///< scratch of stage_pair_gradients: V_j per particle
  const double* p(std::size_t i) const { return &g[i * stride]; }
  const double* v(std::size_t i, int a) const { return &g[i * stride + D + a * D]; }
  /// grad q . x for a gradient row q.
  static double along(const double* q, const Vec<D>& x) {
    double s = 0.0;
    for (int b = 0; b < D; ++b) s += q[b] * x[b];
    return s;
  }
  /// The pair slopes of particle k along x_ij (e = x_ij / |x_ij|):
  /// grad p . x_ij and e . (grad v) x_ij.
  void slopes(std::size_t k, const Vec<D>& xij, const Vec<D>& e, double& sp, double& su) const {
    sp = along(p(k), xij);
    su = 0.0;
    for (int a = 0; a < D; ++a) su += e[a] * along(v(k, a), xij);
  }
};

/// The Riemann pair's contact state p*, u* of particles i, j along
/// e = x_ij / r (physics/riemann_pair.hpp), from their values and slopes;
/// the force stages of every geometry use it (in RZ x_ij is in-plane).
template <int D>
physics::ContactState riemann_state(const Particles<D>& P, const PairGradients<D>& G, std::size_t i, uint32_t j,
                                    const Vec<D>& xij, double r) {
  const Vec<D> e = (1.0 / r) * xij;
  physics::PairSide si{P.p[i], dot(P.v[i], e), P.rho[i] * P.c[i], 0.0, 0.0};
  physics::PairSide sj{P.p[j], dot(P.v[j], e), P.rho[j] * P.c[j], 0.0, 0.0};
  G.slopes(i, xij, e, si.slope_p, si.slope_u);
  G.slopes(j, xij, e, sj.slope_p, sj.slope_u);
  return physics::riemann_pair(si, sj);
}

/// True if any material uses Riemann pairs.
inline bool any_riemann(const std::vector<Material>& mats) {
  for (const Material& m : mats)
    if (m.riemann) return true;
  return false;
}

/// Gradients of the real particles P[0, n_real) of Riemann materials (the
/// others get zeros); the rest of the array (halo, ghosts) is zeroed for the
/// caller to fill. `rz`: area weights with |r|.
template <int D, class K>
void stage_pair_gradients(const Particles<D>& P, const NeighbourSearch<D>& ns, const std::vector<Material>& mats,
                          std::size_t n_real, bool rz, PairGradients<D>& out) {
  constexpr int S = PairGradients<D>::stride;
  out.g.assign(P.size() * S, 0.0);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(n_real);
  // the neighbours' volumes, once per particle instead of a division per pair
  std::vector<double>& vol_of = out.volume;
  vol_of.resize(P.size());
  const std::ptrdiff_t n_all = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) if (n_all > kOmpMinParticles)
  for (std::ptrdiff_t jj = 0; jj < n_all; ++jj) {
    const std::size_t j = static_cast<std::size_t>(jj);
    const double r = std::max(std::abs(P.x[j][0]), 1e-6 * P.h[j]);
    vol_of[j] = rz ? P.m[j] / (2.0 * std::numbers::pi * r * P.rho[j]) : P.m[j] / P.rho[j];
  }
#pragma omp parallel for schedule(guided, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (!P.active[i] || !mats[static_cast<std::size_t>(P.mat[i])].riemann) continue;
    static thread_local std::vector<uint32_t> nb;
    const auto nbr = ns.neighbours(i, nb);
    physics::Mat3 Lv, Lp, M;  // Lp: row 0 is the pressure gradient
    for (const uint32_t* it = nbr.begin(); it != nbr.end(); ++it) {
      const uint32_t j = *it;
      if (P.mat[j] != P.mat[i] || !P.active[j]) continue;
      const Vec<D> xij = P.x[i] - P.x[j];
      const double r = std::sqrt(norm2(xij));
      if (r <= 0.0) continue;
      const Vec<D> gradw = (K::dw(r, 0.5 * (P.h[i] + P.h[j])) / r) * xij;
      const double vol = vol_of[j];
      // velocity_gradient_pair takes (v_i - v_j) and the pair's m/rho: give it vol via m = vol, rho = 1
      physics::velocity_gradient_pair<D>(Lv, vol, 1.0, P.v[i] - P.v[j], gradw);
      physics::kernel_moment_pair<D>(M, vol, 1.0, xij, gradw);
      for (int b = 0; b < D; ++b) Lp.a[0][b] += vol * (P.p[j] - P.p[i]) * gradw[b];
    }
    physics::Mat3 inv;
    if (physics::invert_moment<D>(M, inv)) {
      physics::right_multiply<D>(Lv, inv);
      physics::right_multiply<D>(Lp, inv);
    }
    double* g = &out.g[i * S];
    for (int b = 0; b < D; ++b) g[b] = Lp.a[0][b];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) g[D + a * D + b] = Lv.a[a][b];
  }
}

/// Mirror ghosts P[ghost_begin + k] from their sources src[k]: a component
/// along a mirrored axis changes sign once for each mirrored index (grad p_a:
/// a; grad v_ab: a and b). flips[k]: bit a set if mirrored along axis a.
template <int D>
void mirror_pair_gradients(PairGradients<D>& G, std::size_t ghost_begin, const std::vector<uint32_t>& src,
                           const std::vector<uint8_t>& flips) {
  constexpr int S = PairGradients<D>::stride;
  for (std::size_t k = 0; k < src.size() && k < flips.size(); ++k) {
    const double* s = &G.g[static_cast<std::size_t>(src[k]) * S];
    double* o = &G.g[(ghost_begin + k) * S];
    const unsigned m = flips[k];
    auto sign = [m](int a) { return ((m >> a) & 1u) ? -1.0 : 1.0; };
    for (int a = 0; a < D; ++a) o[a] = sign(a) * s[a];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) o[D + a * D + b] = sign(a) * sign(b) * s[D + a * D + b];
  }
}

}  // namespace blastsph
