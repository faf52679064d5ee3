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
#include <unordered_map>
#include <vector>

#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/solver/ghosts.hpp"

namespace blastsph {

namespace wall_detail {
inline std::int64_t site_key(long a, long b, long k) {
  return (static_cast<std::int64_t>(a) * 1000003 + b) * 4099 + k;
}
}  // namespace wall_detail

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
  struct Site {
    long u, v, k;
    std::size_t creator;
    double h;
  };
  std::vector<Site> sites;
  std::unordered_map<std::int64_t, std::size_t> index;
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
  for (std::size_t i = 0; i < n_real; ++i) {
    if (!P.active[i]) continue;
    const double reach = kappa * P.h[i];
    const double d = pl.side * (P.x[i][a] - pl.position);
    if (d < 0.0 || d >= reach) continue;
    const long k_max = static_cast<long>(std::floor((reach - d) / spacing + 0.5));
    const long u0 = std::max(0L, static_cast<long>(std::floor((P.x[i][t[0]] - reach - pl.lo[t[0]]) / du)));
    const long u1 = std::min(nu - 1, static_cast<long>(std::floor((P.x[i][t[0]] + reach - pl.lo[t[0]]) / du)));
    const long v0 = std::max(0L, static_cast<long>(std::floor((P.x[i][t[1]] - reach - pl.lo[t[1]]) / dv)));
    const long v1 = std::min(nv - 1, static_cast<long>(std::floor((P.x[i][t[1]] + reach - pl.lo[t[1]]) / dv)));
    for (long k = 0; k <= k_max; ++k)
      for (long v = v0; v <= v1; ++v)
        for (long u = u0; u <= u1; ++u) {
          const Vec<D> xs = site_x(u, v, k);
          if (norm2(xs - P.x[i]) >= reach * reach) continue;
          const auto key = wall_detail::site_key(u, v, k);
          const auto it = index.find(key);
          if (it == index.end()) {
            index.emplace(key, sites.size());
            sites.push_back({u, v, k, i, P.h[i]});
          } else {
            sites[it->second].h = std::max(sites[it->second].h, P.h[i]);
          }
        }
  }
  const std::size_t n0 = P.size();
  P.resize(n0 + sites.size());
  P.for_each_field([&](const char*, FieldRole, auto& arr) {
    for (std::size_t s = 0; s < sites.size(); ++s) arr[n0 + s] = arr[sites[s].creator];
  });
  const double volume = du * dv * spacing;
  for (std::size_t s = 0; s < sites.size(); ++s) {
    const std::size_t w = n0 + s;
    P.x[w] = site_x(sites[s].u, sites[s].v, sites[s].k);
    P.v[w] = Vec<D>{};
    P.h[w] = sites[s].h;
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
