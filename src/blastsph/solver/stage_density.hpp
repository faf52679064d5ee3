#pragma once
/// \file stage_density.hpp
/// Density stages that replace rho from kernel sums: summation density
/// (rho_i = sum_j m_j W_ij, self term included) and the Shepard filter
/// (physics/shepard.hpp), both over the current neighbour lists.
#include <vector>

#include "blastsph/core/parallel.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/physics/shepard.hpp"

namespace blastsph {

template <class K, int D>
void stage_summation_density(Particles<D>& P, const NeighbourSearch<D>& ns) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(guided, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    static thread_local std::vector<uint32_t> nb;  // the query's scratch (unstored lists)
    double rho = P.m[i] * K::w(0.0, P.h[i]);
    const auto nbr = ns.neighbours(i, nb);  // stored list or a fresh query
    for (const uint32_t* it = nbr.begin(); it != nbr.end(); ++it) {
      const uint32_t j = *it;
      rho += P.m[j] * K::w(norm(P.x[i] - P.x[j]), 0.5 * (P.h[i] + P.h[j]));
    }
    P.rho[i] = rho;
  }
}

template <class K, int D>
void stage_shepard(Particles<D>& P, const NeighbourSearch<D>& ns) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P.size());
  std::vector<double> out(P.rho);
#pragma omp parallel for schedule(dynamic, 256) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    static thread_local std::vector<uint32_t> nb;  // the query's scratch (unstored lists)
    physics::ShepardSums s;
    s.add(P.m[i], P.rho[i], K::w(0.0, P.h[i]));
    const auto nbr = ns.neighbours(i, nb);  // stored list or a fresh query
    for (const uint32_t* it = nbr.begin(); it != nbr.end(); ++it) {
      const uint32_t j = *it;
      if (P.mat[j] != P.mat[i]) continue;
      s.add(P.m[j], P.rho[j], K::w(norm(P.x[i] - P.x[j]), 0.5 * (P.h[i] + P.h[j])));
    }
    out[i] = s.density(P.rho[i]);
  }
  P.rho.swap(out);
}

}  // namespace blastsph
