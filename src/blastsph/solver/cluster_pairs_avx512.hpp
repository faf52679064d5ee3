#pragma once
/// \file cluster_pairs_avx512.hpp
/// The block-symmetric force loop (stage_rates_blocks.hpp) for a cluster of
/// eight consecutive particles at a time, 3D, AVX-512 (docs/performance.md,
/// "Cluster pairs"): the eight particles are the lanes; every neighbour j of
/// any of them is read once (its fields broadcast), and its pairs with the
/// eight are evaluated together, lanes that are not its neighbours masked
/// off. The same terms as the scalar loop, pair for pair: momentum
/// (docs/theory/sph.md 6), energy (7), continuity (4), Monaghan viscosity (8)
/// and its mu for the step limit. Steps:
/// 1. the candidates: one query for the members' box (cluster_pairs_queried)
///    or the stored cluster list (cluster_pairs_stored), with one bit per
///    lane saying whose neighbour j is (core/cluster_lanes_avx512.hpp: the
///    neighbour search's own test), without the pairs evaluated from the
///    other side (same block, j <= i);
/// 2. per candidate (cluster_pair_sums): the pair terms in lanes; the eight
///    particles' sums kept in vector accumulators; j's half (in-block j)
///    summed over the lanes and added to j's block record (block_sums.hpp);
/// 3. the eight particles' own sums added to their records.
/// No gathers and no transposes per pair: a lane whose particle is not a
/// neighbour of j costs its arithmetic (about two of three lanes on the
/// Sedov lattice). Sums come in another order than in the scalar loop, so
/// results agree to rounding. Contact pairs (two materials, interface =
/// "contact") are not handled here: the caller uses block_pairs_avx512 then.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "blastsph/core/cluster_lanes_avx512.hpp"
#include "blastsph/core/kernel_avx512.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/solver/block_pairs_avx512.hpp"
#include "blastsph/solver/block_sums.hpp"

namespace blastsph {

#ifdef BLASTSPH_HAVE_AVX512
/// Scratch of one thread: a cluster's box query, its candidates and their
/// lane bits (cluster_candidates).
struct ClusterScratch {
  std::vector<uint32_t> query, cand;
  std::vector<uint8_t> lanes;
};

/// The sum over the lanes of t[0..5) in lanes 0..5 of the result (lanes 5..8
/// zero): three rounds of pairwise adds (unpack, two-source permute, halves).
BLASTSPH_AVX512 inline __m512d lane_sums5(const __m512d t[5]) {
  const __m512d zero = _mm512_setzero_pd();
  const __m512d u01 = _mm512_add_pd(_mm512_unpacklo_pd(t[0], t[1]), _mm512_unpackhi_pd(t[0], t[1]));
  const __m512d u23 = _mm512_add_pd(_mm512_unpacklo_pd(t[2], t[3]), _mm512_unpackhi_pd(t[2], t[3]));
  const __m512d u4 = _mm512_add_pd(_mm512_unpacklo_pd(t[4], zero), _mm512_unpackhi_pd(t[4], zero));
  // u01 = [t0 (0+1), t1 (0+1), t0 (2+3), t1 (2+3), t0 (4+5), t1 (4+5), t0 (6+7), t1 (6+7)]
  const __m512i a = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), b = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d v03 = _mm512_add_pd(_mm512_permutex2var_pd(u01, a, u23), _mm512_permutex2var_pd(u01, b, u23));
  const __m512d v4 = _mm512_add_pd(_mm512_permutex2var_pd(u4, a, zero), _mm512_permutex2var_pd(u4, b, zero));
  // v03 = [t0, t1, t2, t3 over lanes 0-3 | the same over lanes 4-7]
  return _mm512_add_pd(_mm512_shuffle_f64x2(v03, v4, 0x44), _mm512_shuffle_f64x2(v03, v4, 0xEE));
}

/// The members of a cluster whose pair with candidate j is evaluated with
/// the cluster: those before an in-block j (the others see j's pair from
/// j's side, or are j), all for a j of another block.
BLASTSPH_AVX512 inline __mmask8 cluster_block_lanes(uint32_t j, std::size_t c0, std::size_t i0, std::size_t i1) {
  // without branches: the pattern of in-block and near j is irregular
  const std::size_t d = j - c0;  // j > c0 for in-block j here (the callers drop [i0, c0])
  const unsigned below = d >= 8 ? 0xFFu : ((1u << (d & 7u)) - 1u);
  return static_cast<__mmask8>(j - i0 < i1 - i0 ? below : 0xFFu);
}

/// The pairs of the cluster [c0, c0 + nm) (nm <= 8, inside the block
/// [i0, i1)) with the candidates cand[0, nc) (none in [i0, c0]), lanes[a] =
/// the members whose list holds cand[a] (restricted here to this block's
/// pairs, cluster_block_lanes): the j halves of in-block pairs
/// and the members' own sums added to the block's records `sums` (indexed
/// j - i0), the pair evaluations counted. pr = p/rho^2, mr = m/rho.
template <class K>
BLASTSPH_AVX512 void cluster_pair_sums(const Particles<3>& P, const ClusterLanes& C, const double* pr,
                                       const double* mr, std::size_t c0, std::size_t nm, std::size_t i0,
                                       std::size_t i1, double alpha,
                                       double beta, bool own_pressure, const uint32_t* cand, const uint8_t* lanes,
                                       std::size_t nc, double* sums, std::size_t& evaluations,
                                       std::size_t& both_halves) {
  // the members' fields in lanes (x and h from C; consecutive particles:
  // plain loads)
  const __mmask8 in = static_cast<__mmask8>((1u << nm) - 1u), live = C.live;
  const __m512d zero = _mm512_setzero_pd(), half = _mm512_set1_pd(0.5);
  const __m512d xi[3] = {C.x[0], C.x[1], C.x[2]};  // copies: the record stores below could alias C
  __m512d vi[3];
  {
    const __m512i idx = _mm512_mullo_epi64(_mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7), _mm512_set1_epi64(3));
    const double* const vb = reinterpret_cast<const double*>(P.v.data() + c0);
    for (int k = 0; k < 3; ++k) vi[k] = _mm512_mask_i64gather_pd(zero, in, idx, vb + k, 8);
  }
  const __m512d hi = C.h;
  const __m512d ci = _mm512_maskz_loadu_pd(in, P.c.data() + c0);
  const __m512d rhoi = _mm512_mask_loadu_pd(_mm512_set1_pd(1.0), in, P.rho.data() + c0);
  const __m512d mi = _mm512_maskz_loadu_pd(in, P.m.data() + c0);
  const __m512d pri = _mm512_maskz_loadu_pd(in, pr + c0);
  const __m512d mri = _mm512_maskz_loadu_pd(in, mr + c0);
  const __m512d valpha = _mm512_set1_pd(alpha), vbeta = _mm512_set1_pd(beta);
  const __m512d halfmi = _mm512_mul_pd(half, mi);
  __m512d sa[3] = {zero, zero, zero}, sde = zero, scont = zero, smu = zero;
  constexpr __mmask8 add_lanes = static_cast<__mmask8>((1u << kSumMu) - 1u);
  constexpr __mmask8 max_lane = static_cast<__mmask8>(1u << kSumMu);
  std::size_t n_pairs = 0, n_both = 0;
  for (std::size_t a = 0; a < nc; ++a) {
    const uint32_t j = cand[a];
    const __mmask8 lm = static_cast<__mmask8>(lanes[a] & cluster_block_lanes(j, c0, i0, i1));
    const double hj = P.h[j];
    const double* const xj = reinterpret_cast<const double*>(P.x.data() + j);
    __m512d xij[3];
    for (int k = 0; k < 3; ++k) xij[k] = _mm512_sub_pd(xi[k], _mm512_set1_pd(xj[k]));
    const double* const vj = reinterpret_cast<const double*>(P.v.data() + j);
    __m512d vij[3];
    for (int k = 0; k < 3; ++k) vij[k] = _mm512_sub_pd(vi[k], _mm512_set1_pd(vj[k]));
    __m512d r2 = _mm512_mul_pd(xij[0], xij[0]);
    r2 = _mm512_fmadd_pd(xij[1], xij[1], r2);
    r2 = _mm512_fmadd_pd(xij[2], xij[2], r2);
    const __m512d r = _mm512_sqrt_pd(r2);
    const __mmask8 ok = _mm512_mask_cmp_pd_mask(lm, r, zero, _CMP_GT_OQ);  // r <= 0: no pair
    const __m512d hij = _mm512_mul_pd(half, _mm512_add_pd(hi, _mm512_set1_pd(hj)));
    const __m512d ih = _mm512_div_pd(_mm512_set1_pd(1.0), hij);
    const __m512d dwdr = kernel::KernelAvx512<K>::dw_ih(r, ih);
    const __m512d g = _mm512_maskz_div_pd(ok, dwdr, r);  // grad W = (dW/dr / r) x_ij; 0 off the pairs
    __m512d gradw[3];
    __m512d vg = zero, vx = zero;
    for (int k = 0; k < 3; ++k) {
      gradw[k] = _mm512_mul_pd(g, xij[k]);
      vg = _mm512_fmadd_pd(vij[k], gradw[k], vg);
      vx = _mm512_fmadd_pd(vij[k], xij[k], vx);
    }
    // Monaghan viscosity, approaching pairs only
    const __mmask8 appr = _mm512_mask_cmp_pd_mask(ok, vx, zero, _CMP_LT_OQ);
    const __m512d den = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_set1_pd(0.01), hij), hij, r2);
    const __m512d muv = _mm512_maskz_div_pd(appr, _mm512_mul_pd(hij, vx), den);
    const __m512d cij = _mm512_mul_pd(half, _mm512_add_pd(ci, _mm512_set1_pd(P.c[j])));
    const __m512d rhoij = _mm512_mul_pd(half, _mm512_add_pd(rhoi, _mm512_set1_pd(P.rho[j])));
    const __m512d num = _mm512_fmadd_pd(_mm512_mul_pd(vbeta, muv), muv, _mm512_mul_pd(_mm512_mul_pd(valpha, cij), _mm512_sub_pd(zero, muv)));
    const __m512d pi = _mm512_maskz_div_pd(appr, num, rhoij);
    const __m512d mu_pos = _mm512_sub_pd(zero, muv);  // |mu| (0 where not approaching)
    smu = _mm512_max_pd(smu, mu_pos);
    // momentum, energy, continuity: the members' halves
    const __m512d prj = _mm512_set1_pd(pr[j]);
    const __m512d mj = _mm512_set1_pd(P.m[j]);
    const __m512d f = _mm512_add_pd(_mm512_add_pd(pri, prj), pi);
    const __m512d mjf = _mm512_mul_pd(mj, f);
    for (int k = 0; k < 3; ++k) sa[k] = _mm512_fnmadd_pd(mjf, gradw[k], sa[k]);
    const __m512d epi = own_pressure ? _mm512_add_pd(pri, pri) : _mm512_add_pd(pri, prj);
    sde = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_mul_pd(half, mj), _mm512_add_pd(epi, pi)), vg, sde);
    scont = _mm512_fmadd_pd(_mm512_set1_pd(mr[j]), vg, scont);
    n_pairs += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(lm)));
    const auto npair = static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(ok)));
    // j's half of an in-block pair, summed over the lanes (gradw and vg
    // are 0 off the pairs, so are these), added to j's record
    if (j - i0 >= i1 - i0) continue;
    n_both += npair;
    const __m512d mif = _mm512_mul_pd(mi, f);
    const __m512d epj = own_pressure ? _mm512_add_pd(prj, prj) : _mm512_add_pd(prj, pri);
    __m512d t[5];
    for (int k = 0; k < 3; ++k) t[k] = _mm512_mul_pd(mif, gradw[k]);
    t[kSumDe] = _mm512_mul_pd(_mm512_mul_pd(halfmi, _mm512_add_pd(epj, pi)), vg);
    t[kSumCont] = _mm512_mul_pd(mri, vg);
    const __m512d add = lane_sums5(t);
    double* const sj = sums + kSumStride * (j - i0);
    __m512d rec = _mm512_loadu_pd(sj);
    rec = _mm512_mask_add_pd(rec, add_lanes, rec, add);
    rec = _mm512_mask_max_pd(rec, max_lane, rec, _mm512_set1_pd(_mm512_reduce_max_pd(mu_pos)));
    _mm512_storeu_pd(sj, rec);
  }
  evaluations += n_pairs;
  both_halves += n_both;

  // 3. the members' own sums (lane l -> record of c0 + l)
  __m512d t[8] = {sa[0], sa[1], sa[2], sde, scont, smu, zero, zero};
  __m512d rec[8];
  transpose8(t, rec);
  for (std::size_t l = 0; l < nm; ++l) {
    if (!((live >> l) & 1u)) continue;
    double* const si = sums + kSumStride * (c0 + l - i0);
    __m512d s = _mm512_loadu_pd(si);
    s = _mm512_mask_add_pd(s, add_lanes, s, rec[l]);
    s = _mm512_mask_max_pd(s, max_lane, s, rec[l]);
    _mm512_storeu_pd(si, s);
  }
}

/// The cluster [c0, c0 + nm) with one query for its members' box (the
/// default run, lists not stored): the candidates less the in-block j <= c0,
/// each tested in the lanes with the neighbour search's own test
/// (core/cluster_lanes_avx512.hpp) in a pass of its own, so that the pair
/// loop has no branch on a pattern-less condition.
template <class K>
BLASTSPH_AVX512 void cluster_pairs_queried(const Particles<3>& P, const NeighbourSearch<3>& ns, const double* pr,
                                           const double* mr, std::size_t c0, std::size_t nm, std::size_t i0,
                                           std::size_t i1, double alpha, double beta, bool own_pressure,
                                           ClusterScratch& sc, double* sums, std::size_t& evaluations,
                                           std::size_t& both_halves) {
  ClusterLanes C;
  const std::size_t n = cluster_candidates(ns, P.x.data(), P.h.data(), P.active.data(), c0, nm, i0, C, sc.query,
                                           sc.cand, sc.lanes, 0);
  if (!C.live) return;
  cluster_pair_sums<K>(P, C, pr, mr, c0, nm, i0, i1, alpha, beta, own_pressure, sc.cand.data(), sc.lanes.data(), n,
                       sums, evaluations, both_halves);
}

/// The cluster c (members [8c, 8c + nm)) from its stored cluster list
/// (NeighbourSearch::build_clusters with this stage's block size: the
/// benchmark's stored-list mode): the same pair sums.
template <class K>
BLASTSPH_AVX512 void cluster_pairs_stored(const Particles<3>& P, const NeighbourSearch<3>& ns, const double* pr,
                                          const double* mr, std::size_t c, std::size_t nm, std::size_t i0,
                                          std::size_t i1, double alpha, double beta, bool own_pressure,
                                          double* sums, std::size_t& evaluations, std::size_t& both_halves) {
  const std::size_t c0 = 8 * c;
  const ClusterLanes C = cluster_lanes(P.x.data(), P.h.data(), P.active.data(), c0, nm);
  if (!C.live) return;
  const auto L = ns.cluster(c);
  cluster_pair_sums<K>(P, C, pr, mr, c0, nm, i0, i1, alpha, beta, own_pressure, L.j, L.lanes, L.n, sums, evaluations,
                       both_halves);
}
#endif

}  // namespace blastsph
