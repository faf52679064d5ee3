#pragma once
/// \file stage_rates_blocks.hpp
/// The force stage of the Cartesian fluid evaluated once per pair within
/// blocks of consecutive particles (docs/performance.md, "Block-symmetric
/// pairs"). The particles are in space-filling-curve order, so a block of
/// pair_block_size() of them is a compact cluster and most of a particle's neighbours
/// lie in its own block. A pair i < j of one block is evaluated once, when
/// i is visited, and its terms are added to both particles (the momentum,
/// energy and continuity terms of a pair are antisymmetric or symmetric in
/// i and j: grad_j W_ji = -grad_i W_ij, v_ji . grad_j W_ji = v_ij . grad_i
/// W_ij); a pair that crosses blocks is evaluated from each side, as in the
/// gather loop of stage_rates.hpp. One thread owns a whole block, so no two
/// threads add to one particle, and the blocks do not depend on the number
/// of threads: the sums come in the same order on any thread count.
/// Contact pairs (two materials, interface = "contact") are always
/// evaluated from each side (their forms are not written for the pair).
#include <algorithm>
#include <cmath>
#include <vector>

#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/parallel.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/physics/artificial_viscosity.hpp"
#include "blastsph/physics/contact_pair.hpp"
#include "blastsph/physics/continuity.hpp"
#include "blastsph/physics/energy.hpp"
#include "blastsph/physics/momentum.hpp"
#include "blastsph/physics/smoothing_length.hpp"
#include "blastsph/solver/block_pairs_avx512.hpp"
#include "blastsph/solver/cluster_pairs_avx512.hpp"
#include "blastsph/solver/block_sums.hpp"
#include "blastsph/solver/config.hpp"

namespace blastsph {

/// Particles per block: a power of two from 2048 to 16384, at most n / 16,
/// so that even a small run has 16 blocks to share among threads, while a
/// large one gets big blocks, which hold more of each particle's neighbours
/// (fewer pairs evaluated twice). It depends on the particle count only,
/// never on the number of threads. On the 1e6 Sedov benchmark, 2 threads,
/// blocks of 4096 / 8192 / 16384 gave 1.08 / 1.13 / 1.15e6 particle-steps/s;
/// at 97,336 particles 4096 was 2-6 % faster than 2048 (bench/RESULTS.md
/// 2026-12-24).
inline std::size_t pair_block_size(std::size_t n) {
  std::size_t b = 2048;
  while (b < 16384 && 2 * b <= n / 16) b *= 2;
  return b;
}

/// A contact pair (two materials, interface = "contact", docs/theory/sph.md
/// 15) seen from particle i: the pair factor f and (v_i - u* e) . grad_i W_ij
/// (e = x_ij / r, so that is v_i . grad_i W_ij - u* dW/dr). Both force loops
/// (this file's and stage_rates.hpp's) use it.
struct ContactTerms {
  double f, wg;
};
template <int D>
ContactTerms contact_terms(const Particles<D>& P, std::size_t i, uint32_t j, const Vec<D>& xij, double r,
                           const Vec<D>& gradw, double dwdr) {
  const double rhoi = P.rho[i], rhoj = P.rho[j];
  const auto cs = physics::acoustic_contact(P.p[i], dot(P.v[i], xij) / r, rhoi * P.c[i], P.p[j],
                                            dot(P.v[j], xij) / r, rhoj * P.c[j]);
  return {physics::contact_pair_factor(cs.p, rhoi, rhoj), dot(P.v[i], gradw) - cs.u * dwdr};
}

/// Pair evaluations of a rates stage (StageTimes): all of them, and those
/// that added both particles' halves.
struct PairCount {
  std::size_t evaluations = 0, both_halves = 0;
};

/// Asks for the cache lines of a stored neighbour list ahead of its use:
/// the lists are read once per step from memory, and the next particle's
/// list is fetched while this particle's pairs are summed
/// (docs/performance.md, "Where the time goes").
inline void prefetch_list(const uint32_t* first, const uint32_t* last) {
  for (const char* p = reinterpret_cast<const char*>(first); p < reinterpret_cast<const char*>(last); p += 64)
    __builtin_prefetch(p, 0, 0);
}

/// The block's sums (records of block_sums.hpp) as the particles' rates.
template <class G>
inline void write_block_rates(Particles<G::dim>& P, const double* sums, std::size_t i0, std::size_t i1,
                              bool continuity, bool benz) {
  for (std::size_t i = i0; i < i1; ++i) {
    if (!P.active[i]) continue;
    const double* const si = sums + kSumStride * (i - i0);
    for (int k = 0; k < G::dim; ++k) P.dv[i][k] = si[k];
    P.de[i] = si[kSumDe];
    P.drho[i] = continuity ? P.rho[i] * si[kSumCont] : 0.0;
    P.dh[i] = benz ? physics::benz_h_rate(P.h[i], -si[kSumCont], G::h_dim) : 0.0;
    P.mu_max[i] = si[kSumMu];
  }
}

/// Rates of the real particles P[0, n_real) with one alpha and beta for all
/// materials and no wall; pr = p/rho^2 and mr = m/rho per particle (ghosts
/// included); n_materials = the run's number of materials. Returns the
/// pair evaluations.
template <class G, class K>
PairCount stage_rates_blocks(Particles<G::dim>& P, const NeighbourSearch<G::dim>& ns, const NumericsConfig& cfg,
                        std::size_t n_real, const double* pr, const double* mr, double alpha, double beta,
                        std::size_t n_materials) {
  constexpr int D = G::dim;
  const std::size_t n = n_real;
  // with one material there is no contact pair (and no material read per pair)
  const bool contact = cfg.interface == InterfaceModel::contact && n_materials > 1;
  const bool own_pressure = cfg.energy_equation == EnergyEquation::own_pressure;
  const bool continuity = cfg.density == DensityModel::continuity;
  const bool benz = cfg.h_model == physics::HModel::benz;
  const std::size_t block = pair_block_size(n);
  [[maybe_unused]] const bool simd = kernel::KernelAvx512<K>::available && use_avx512();
  const auto nblocks = static_cast<std::ptrdiff_t>((n + block - 1) / block);
  std::size_t evaluations = 0, both_halves = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : evaluations, both_halves) if (n > kOmpMinParticles)
  for (std::ptrdiff_t b = 0; b < nblocks; ++b) {
    const std::size_t i0 = static_cast<std::size_t>(b) * block, i1 = std::min(n, i0 + block);
    // the block's sums, per thread (kept between calls): one record of
    // kSumStride doubles per particle (block_sums.hpp)
    static thread_local std::vector<double> sums_store;
    static thread_local std::vector<uint32_t> nb, ev, evc;
    sums_store.assign(kSumStride * (i1 - i0 + 1), 0.0);  // + a spare record (block_pairs_avx512.hpp)
    double* const sums = sums_store.data();
#ifdef BLASTSPH_HAVE_AVX512
    if constexpr (D == 3 && kernel::KernelAvx512<K>::available) {
      // clusters of eight (cluster_pairs_avx512.hpp): one query per cluster,
      // or the stored cluster lists; the blocks start at multiples of 8
      if (simd && !contact && (!ns.stored() || ns.cluster_block() == block) && use_cluster_pairs()) {
        static thread_local ClusterScratch sc;
        for (std::size_t c0 = i0; c0 < i1; c0 += 8) {
          const std::size_t nm = std::min<std::size_t>(8, i1 - c0);
          if (ns.has_clusters())
            cluster_pairs_stored<K>(P, ns, pr, mr, c0 / 8, nm, i0, i1, alpha, beta, own_pressure, sums, evaluations,
                                    both_halves);
          else
            cluster_pairs_queried<K>(P, ns, pr, mr, c0, nm, i0, i1, alpha, beta, own_pressure, sc, sums,
                                     evaluations, both_halves);
        }
        write_block_rates<G>(P, sums, i0, i1, continuity, benz);
        continue;
      }
    }
#endif
    for (std::size_t i = i0; i < i1; ++i) {
      if (!P.active[i]) continue;
      const std::size_t li = i - i0;
      const Vec<D> xi = P.x[i], vi = P.v[i];
      const double hi = P.h[i], rhoi = P.rho[i], ci = P.c[i], mi = P.m[i];
      const double pri = pr[i], mri = mr[i];
      const int mati = P.mat[i];
      Vec<D> a{};
      double dei = 0.0, conti = 0.0, mui = 0.0;
      const auto nbr = ns.neighbours(i, nb);
      if (ns.stored() && i + 1 < i1) prefetch_list(ns.begin(i + 1), ns.end(i + 1));
      const uint32_t* first = nbr.begin();
      const uint32_t* last = nbr.end();
#ifdef BLASTSPH_HAVE_AVX512
      // the plain pairs eight at a time (block_pairs_avx512.hpp); the loop
      // below then takes only the contact pairs it leaves
      if constexpr (kernel::KernelAvx512<K>::available) {
        if (simd) {
          const PairSumsI s = block_pairs_avx512<D, K>(P, pr, mr, i, i0, i1, first, static_cast<std::size_t>(last - first),
                                                       alpha, beta, own_pressure, contact, ev, evc, sums,
                                                       evaluations, both_halves);
          for (int k = 0; k < D; ++k) a[k] = s.a[k];
          dei = s.de;
          conti = s.cont;
          mui = s.mu;
          first = evc.data();
          last = first + s.n_contact;
        }
      }
#endif
      for (const uint32_t* it = first; it != last; ++it) {
        const uint32_t j = *it;
        const bool in_block = j >= i0 && j < i1;
        const bool plain = !contact || P.mat[j] == mati;
        if (in_block && plain && j < i) continue;  // evaluated when j was visited
        ++evaluations;
        const Vec<D> xij = xi - P.x[j];
        const double r2 = norm2(xij);
        const double r = std::sqrt(r2);
        if (r <= 0.0) continue;
        const double hij = 0.5 * (hi + P.h[j]);
        const double dwdr = K::dw_ih(r, 1.0 / hij);
        const Vec<D> gradw = (dwdr / r) * xij;
        const Vec<D> vij = vi - P.v[j];
        const double vg = dot(vij, gradw);
        const double rhoj = P.rho[j];
        const auto visc = physics::monaghan_viscosity(dot(vij, xij), r2, hij, 0.5 * (ci + P.c[j]),
                                                      0.5 * (rhoi + rhoj), alpha, beta);
        mui = std::max(mui, visc.mu);
        if (!plain) {  // contact pair, this side only
          const ContactTerms ct = contact_terms<D>(P, i, j, xij, r, gradw, dwdr);
          a -= (P.m[j] * ct.f) * gradw;
          dei += P.m[j] * ct.f * ct.wg;
          conti += 2.0 * physics::continuity_pair(P.m[j], rhoj, ct.wg);
          continue;
        }
        const double prj = pr[j];
        const double f = physics::momentum_pair_factor(pri, prj, visc.pi);
        a -= (P.m[j] * f) * gradw;
        dei += physics::energy_pair(P.m[j], physics::energy_pressure_factor(own_pressure, pri, prj) + visc.pi, vg);
        conti += mr[j] * vg;
        if (in_block) {  // j > i: its half of the pair
          ++both_halves;
          double* const sj = sums + kSumStride * (j - i0);
          const Vec<D> aj = (mi * f) * gradw;
          for (int k = 0; k < D; ++k) sj[k] += aj[k];
          sj[kSumDe] += physics::energy_pair(mi, physics::energy_pressure_factor(own_pressure, prj, pri) + visc.pi, vg);
          sj[kSumCont] += mri * vg;
          sj[kSumMu] = std::max(sj[kSumMu], visc.mu);
        }
      }
      double* const si = sums + kSumStride * li;
      for (int k = 0; k < D; ++k) si[k] += a[k];
      si[kSumDe] += dei;
      si[kSumCont] += conti;
      si[kSumMu] = std::max(si[kSumMu], mui);
    }
    write_block_rates<G>(P, sums, i0, i1, continuity, benz);
  }
  return {evaluations, both_halves};
}

}  // namespace blastsph
