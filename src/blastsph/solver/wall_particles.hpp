#pragma once
/// \file wall_particles.hpp
/// The second rigid-wall model (docs/theory/sensor.md 2.2): fixed boundary
/// particles behind the wall plane whose state is extrapolated from the
/// fluid (Adami, Hu & Adams 2012, J. Comput. Phys. 231, 7057, eq. 27 without
/// body force: the wall moves not, so p_w = sum_f p_f W_wf / sum_f W_wf).
///
/// Before each rate evaluation the lattice sites behind the wall rectangle
/// that some active real particle reaches (|x_i - x_w| < kappa h_i, sites
/// on a square lattice of spacing `spacing` in the plane and in depth) are
/// made particles: a copy of the particle that first reached the site (so
/// material, burn fields and every other field are valid), at the site,
/// velocity 0, smoothing length the largest h of the particles that reach
/// it, volume spacing^D. Their density, energy, pressure and sound speed are
/// the kernel-weighted (Shepard) means over the real particles of the same
/// material around them; their mass is density x volume. Like the mirror
/// ghosts they take part in the rates of real particles and are removed
/// after the evaluation; their own rates are never used.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/solver/ghosts.hpp"

namespace blastsph {

/// Appends the boundary particles of wall `pl` for the real particles
/// P[0, n_real); returns how many were appended (they start at the old size).
template <int D>
std::size_t append_wall_particles(Particles<D>& P, std::size_t n_real, const SymmetryPlane& pl, double spacing,
                                  double kappa) {
  static_assert(D == 3, "boundary-particle walls are 3-D ([wall] needs geometry 3d)");
  const int a = pl.axis;
  int t[2], m = 0;
  for (int k = 0; k < 3; ++k)
    if (k != a) t[m++] = k;
  const long nu = std::max(1L, std::lround((pl.hi[t[0]] - pl.lo[t[0]]) / spacing));
  const long nv = std::max(1L, std::lround((pl.hi[t[1]] - pl.lo[t[1]]) / spacing));
  const double du = (pl.hi[t[0]] - pl.lo[t[0]]) / static_cast<double>(nu);
  const double dv = (pl.hi[t[1]] - pl.lo[t[1]]) / static_cast<double>(nv);
  auto site_x = [&](long u, long v, long k) {
    Vec<D> x{};
    x[t[0]] = pl.lo[t[0]] + (static_cast<double>(u) + 0.5) * du;
    x[t[1]] = pl.lo[t[1]] + (static_cast<double>(v) + 0.5) * dv;
    x[a] = pl.position - pl.side * (static_cast<double>(k) + 0.5) * spacing;
    return x;
  };
  // the index box of the sites each near-wall particle reaches
  struct Reach {
    std::size_t i;
    long u0, u1, v0, v1, k1;
  };
  std::vector<Reach> near;
  long U0 = nu, U1 = -1, V0 = nv, V1 = -1, K1 = -1;
  for (std::size_t i = 0; i < n_real; ++i) {
    if (!P.active[i]) continue;
    const double reach = kappa * P.h[i];
    const double d = pl.side * (P.x[i][a] - pl.position);
    if (d < 0.0 || d >= reach) continue;
    Reach r{i, std::max(0L, static_cast<long>(std::floor((P.x[i][t[0]] - reach - pl.lo[t[0]]) / du))),
            std::min(nu - 1, static_cast<long>(std::floor((P.x[i][t[0]] + reach - pl.lo[t[0]]) / du))),
            std::max(0L, static_cast<long>(std::floor((P.x[i][t[1]] - reach - pl.lo[t[1]]) / dv))),
            std::min(nv - 1, static_cast<long>(std::floor((P.x[i][t[1]] + reach - pl.lo[t[1]]) / dv))),
            static_cast<long>(std::floor((reach - d) / spacing + 0.5))};
    if (r.u0 > r.u1 || r.v0 > r.v1) continue;
    U0 = std::min(U0, r.u0), U1 = std::max(U1, r.u1), V0 = std::min(V0, r.v0), V1 = std::max(V1, r.v1);
    K1 = std::max(K1, r.k1);
    near.push_back(r);
  }
  const std::size_t n0 = P.size();
  if (near.empty()) return 0;
  // dense box of sites: the largest h reaching each, and the first particle that did
  const long NU = U1 - U0 + 1, NV = V1 - V0 + 1, NK = K1 + 1;
  std::vector<double> h_site(static_cast<std::size_t>(NU * NV * NK), 0.0);
  std::vector<std::size_t> creator(h_site.size(), 0);
  for (const Reach& r : near) {
    const double reach2 = kappa * kappa * P.h[r.i] * P.h[r.i];
    for (long k = 0; k <= r.k1; ++k)
      for (long v = r.v0; v <= r.v1; ++v)
        for (long u = r.u0; u <= r.u1; ++u) {
          if (norm2(site_x(u, v, k) - P.x[r.i]) >= reach2) continue;
          const std::size_t q = static_cast<std::size_t>((k * NV + (v - V0)) * NU + (u - U0));
          if (h_site[q] == 0.0) creator[q] = r.i;
          h_site[q] = std::max(h_site[q], P.h[r.i]);
        }
  }
  std::vector<std::size_t> sites;
  for (std::size_t q = 0; q < h_site.size(); ++q)
    if (h_site[q] > 0.0) sites.push_back(q);
  P.resize(n0 + sites.size());
  P.for_each_field([&](const char*, FieldRole, auto& arr) {
    for (std::size_t s = 0; s < sites.size(); ++s) arr[n0 + s] = arr[creator[sites[s]]];
  });
  const double volume = du * dv * spacing;
  for (std::size_t s = 0; s < sites.size(); ++s) {
    const std::size_t w = n0 + s, q = sites[s];
    const long u = U0 + static_cast<long>(q % static_cast<std::size_t>(NU));
    const long v = V0 + static_cast<long>((q / static_cast<std::size_t>(NU)) % static_cast<std::size_t>(NV));
    const long k = static_cast<long>(q / static_cast<std::size_t>(NU * NV));
    P.x[w] = site_x(u, v, k);
    P.v[w] = Vec<D>{};
    P.h[w] = h_site[q];
    P.m[w] = P.rho[w] * volume;  // density of the creator until extrapolated
  }
  return sites.size();
}

/// Shepard means over the real particles (index < n_real) of the same
/// material around each boundary particle P[begin, end): with `thermo` the
/// energy, pressure and sound speed (after the EOS), else the density and
/// with it the mass (density x volume, before the density sums).
template <int D, class K>
void extrapolate_wall_state(Particles<D>& P, const NeighbourSearch<D>& ns, std::size_t n_real, std::size_t begin,
                            std::size_t end, double volume, bool thermo) {
  const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(begin), e = static_cast<std::ptrdiff_t>(end);
#pragma omp parallel for schedule(static) if (e - b > 2048)
  for (std::ptrdiff_t w = b; w < e; ++w) {
    double sw = 0.0, srho = 0.0, se = 0.0, sp = 0.0, sc = 0.0;
    for (const uint32_t* it = ns.begin(static_cast<std::size_t>(w)); it != ns.end(static_cast<std::size_t>(w)); ++it) {
      const uint32_t f = *it;
      if (f >= n_real || P.mat[f] != P.mat[w]) continue;
      const double wk = K::w(norm(P.x[w] - P.x[f]), 0.5 * (P.h[w] + P.h[f]));
      sw += wk;
      srho += wk * P.rho[f];
      se += wk * P.e[f];
      sp += wk * P.p[f];
      sc += wk * P.c[f];
    }
    if (!(sw > 0.0)) continue;  // no fluid of its material in reach: keep the creator's copy
    if (thermo) {
      P.e[w] = se / sw;
      P.p[w] = sp / sw;
      P.c[w] = sc / sw;
    } else {
      P.rho[w] = srho / sw;
      P.m[w] = P.rho[w] * volume;
    }
  }
}

}  // namespace blastsph
