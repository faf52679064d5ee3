#pragma once
/// \file stage_rates.hpp
/// The force stage for Cartesian geometries (1d, 2d, 3d): one sweep over the
/// neighbour lists computes, per particle, the continuity rate, acceleration,
/// energy rate, div(v) for the smoothing length and the viscous mu_max. Each
/// term is a pair function in physics/; this loop owns the parallelism.
/// Pairs of two materials use the contact forms of physics/contact_pair.hpp
/// when interface = "contact" (docs/theory/sph.md 15), all others the forms of
/// docs/theory/sph.md 4, 6, 7, 8, and pairs within a material with
/// `pair_model = "riemann"` the Riemann pair of physics/riemann_pair.hpp with
/// the gradients `grads` of solver/stage_gradients.hpp (docs/theory/sph.md 16).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "blastsph/core/parallel.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/physics/artificial_viscosity.hpp"
#include "blastsph/physics/contact_pair.hpp"
#include "blastsph/physics/continuity.hpp"
#include "blastsph/physics/energy.hpp"
#include "blastsph/physics/momentum.hpp"
#include "blastsph/physics/smoothing_length.hpp"
#include "blastsph/solver/config.hpp"
#include "blastsph/solver/stage_gradients.hpp"
#include "blastsph/solver/stage_rates_blocks.hpp"

namespace blastsph {

/// A Riemann pair within one material (physics/riemann_pair.hpp) seen from
/// particle i: the same pair factor and work term as a contact pair
/// (contact_terms), from the reconstructed midpoint states.
template <int D>
ContactTerms riemann_terms(const Particles<D>& P, const PairGradients<D>& G, std::size_t i, uint32_t j,
                           const Vec<D>& xij, double r, const Vec<D>& gradw, double dwdr) {
  const auto cs = riemann_state<D>(P, G, i, j, xij, r);
  return {physics::contact_pair_factor(cs.p, P.rho[i], P.rho[j]), dot(P.v[i], gradw) - cs.u * dwdr};
}

/// `wall_acc` (may be null): per real particle, the part of its acceleration
/// due to the ghosts P[wall_begin, ...) of a rigid wall (docs/theory/sensor.md 2).
/// `grads` (null if no material uses Riemann pairs): their gradients.
/// Returns the pair evaluations (StageTimes::pair_evaluations).
template <class G, class K>
PairCount stage_rates(Particles<G::dim>& P, const NeighbourSearch<G::dim>& ns,
                 const std::vector<Material>& mats, const NumericsConfig& cfg, std::size_t n_real,
                 const PairGradients<G::dim>* grads = nullptr, std::vector<Vec<G::dim>>* wall_acc = nullptr,
                 std::size_t wall_begin = std::numeric_limits<std::size_t>::max()) {
  constexpr int D = G::dim;
  // rates of the real particles only; ghosts (index >= n_real) are neighbours
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(n_real);
  const bool contact = cfg.interface == InterfaceModel::contact;
  const bool own_pressure = cfg.energy_equation == EnergyEquation::own_pressure;
  // fixed boundary particles do no work and take none: the whole pair work
  // goes to the fluid particle (docs/theory/sensor.md 2.2)
  const bool wall_full_work = cfg.wall_model == WallModel::boundary_particles;
  // one alpha and one beta for all materials (the usual case): the pair
  // means 0.5 (a + a) = a exactly, so the loop skips the per-pair material read
  bool uniform_av = true;
  for (const Material& m : mats) uniform_av = uniform_av && m.alpha == mats[0].alpha && m.beta == mats[0].beta;
  // per particle, once: p/rho^2 and m/rho, which every pair would otherwise
  // divide out again (ghosts included: they are neighbours). Kept per thread
  // between calls so that they are not allocated every step.
  static thread_local std::vector<double> pr_store, mr_store;
  const std::ptrdiff_t n_all = static_cast<std::ptrdiff_t>(P.size());
  pr_store.resize(P.size());
  mr_store.resize(P.size());
  double* const pr = pr_store.data();
  double* const mr = mr_store.data();
#pragma omp parallel for schedule(static) if (n_all > kOmpMinParticles)
  for (std::ptrdiff_t j = 0; j < n_all; ++j) {
    pr[j] = P.p[j] / (P.rho[j] * P.rho[j]);
    mr[j] = P.m[j] / P.rho[j];
  }
  // one alpha and beta, no wall: each pair once within blocks
  // (stage_rates_blocks.hpp, docs/performance.md)
  if (uniform_av && !grads && !wall_acc && wall_begin == std::numeric_limits<std::size_t>::max() && !mats.empty()) {
    return stage_rates_blocks<G, K>(P, ns, cfg, n_real, pr, mr, mats[0].alpha, mats[0].beta, mats.size());
  }
  std::size_t evaluations = 0;
  // guided: each thread starts on a long run of consecutive (curve-ordered)
  // particles, so the two threads' neighbour reads stay apart in memory;
  // faster than dynamic chunks of 256 on 2 threads (bench/RESULTS.md)
#pragma omp parallel for schedule(guided, 256) reduction(+ : evaluations) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P.active[i]) continue;
    static thread_local std::vector<uint32_t> nb;  // the query's scratch (unstored lists)
    const Vec<D> xi = P.x[i], vi = P.v[i];
    const double hi = P.h[i], rhoi = P.rho[i], ci = P.c[i];
    const double pri = pr[i];
    const Material& mi = mats[static_cast<std::size_t>(P.mat[i])];
    Vec<D> acc{}, acc_wall{};
    double cont = 0.0, de = 0.0, mu_max = 0.0;
    const auto nbr = ns.neighbours(i, nb);  // stored list or a fresh query
    evaluations += static_cast<std::size_t>(nbr.end() - nbr.begin());
    for (const uint32_t* it = nbr.begin(); it != nbr.end(); ++it) {
      const uint32_t j = *it;
      const Vec<D> xij = xi - P.x[j];
      const double r2 = norm2(xij);
      const double r = std::sqrt(r2);
      if (r <= 0.0) continue;
      const double hij = 0.5 * (hi + P.h[j]);
      const double dwdr = K::dw_ih(r, 1.0 / hij);  // two divisions per pair, not five
      const Vec<D> gradw = (dwdr / r) * xij;
      const Vec<D> vij = vi - P.v[j];
      const double vg = dot(vij, gradw);
      double alpha = mi.alpha, beta = mi.beta;
      if (!uniform_av) {
        const Material& mj = mats[static_cast<std::size_t>(P.mat[j])];
        alpha = 0.5 * (mi.alpha + mj.alpha);
        beta = 0.5 * (mi.beta + mj.beta);
      }
      const auto visc = physics::monaghan_viscosity(dot(vij, xij), r2, hij, 0.5 * (ci + P.c[j]),
                                                    0.5 * (rhoi + P.rho[j]), alpha, beta);
      const double rhoj = P.rho[j];
      mu_max = std::max(mu_max, visc.mu);  // the viscous step limit stays, also for contact pairs
      // a Riemann pair (never with a wall's boundary particles) or a contact pair
      const bool riemann = grads && mi.riemann && P.mat[j] == P.mat[i] && j < wall_begin;
      if (riemann || (contact && P.mat[j] != P.mat[i])) {
        const std::size_t ui = static_cast<std::size_t>(i);
        const ContactTerms ct = riemann ? riemann_terms<D>(P, *grads, ui, j, xij, r, gradw, dwdr)
                                        : contact_terms<D>(P, ui, j, xij, r, gradw, dwdr);
        const Vec<D> aij = (P.m[j] * ct.f) * gradw;
        acc -= aij;
        if (j >= wall_begin) acc_wall -= aij;
        de += P.m[j] * ct.f * ct.wg;
        cont += 2.0 * physics::continuity_pair(P.m[j], rhoj, ct.wg);
        continue;
      }
      const double prj = pr[j];
      const double f = physics::momentum_pair_factor(pri, prj, visc.pi);
      const Vec<D> aij = (P.m[j] * f) * gradw;
      acc -= aij;
      if (j >= wall_begin) acc_wall -= aij;
      if (wall_full_work && j >= wall_begin) de += physics::energy_pair(P.m[j], 2.0 * f, vg);
      else de += physics::energy_pair(P.m[j], physics::energy_pressure_factor(own_pressure, pri, prj) + visc.pi, vg);
      cont += mr[j] * vg;  // physics::continuity_pair(m_j, rho_j, vg), m_j / rho_j precomputed
    }
    P.dv[i] = acc;
    if (wall_acc) (*wall_acc)[i] = acc_wall;
    P.de[i] = de;
    P.drho[i] = cfg.density == DensityModel::continuity ? rhoi * cont : 0.0;
    P.dh[i] = cfg.h_model == physics::HModel::benz ? physics::benz_h_rate(hi, -cont, G::h_dim) : 0.0;
    P.mu_max[i] = mu_max;
  }
  return {evaluations, 0};
}

}  // namespace blastsph
