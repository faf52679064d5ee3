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
/// 1. the candidates: the union of the eight lists without the pairs
///    evaluated from the other side (same block, j <= i), with one bit per
///    lane saying whose neighbour j is;
/// 2. per candidate: the pair terms in lanes; the eight particles' sums kept
///    in vector accumulators; j's half (in-block j) summed over the lanes and
///    added to j's block record (block_sums.hpp);
/// 3. the eight particles' own sums added to their records.
/// No gathers and no transposes per pair: a lane whose particle is not a
/// neighbour of j costs its arithmetic (about half the lanes on a regular
/// lattice). Sums come in another order than in the scalar loop, so results
/// agree to rounding. Contact pairs (two materials, interface = "contact")
/// are not handled here: the caller uses block_pairs_avx512 then.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "blastsph/core/kernel_avx512.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/solver/block_pairs_avx512.hpp"
#include "blastsph/solver/block_sums.hpp"

namespace blastsph {

#ifdef BLASTSPH_HAVE_AVX512
/// Scratch of one thread for cluster_pairs_avx512: a byte per particle (the
/// lanes j is a neighbour of, zero between clusters), the candidates, and
/// room for the eight members' lists when they are queried, not stored.
struct ClusterScratch {
  std::vector<uint8_t> lanes;
  std::vector<uint32_t> cand;
  std::vector<uint32_t> list[8];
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

/// The pairs of the cluster [c0, c0 + nm) (nm <= 8, inside the block
/// [i0, i1)) with all their neighbours: the j halves of in-block pairs and
/// the members' own sums added to the block's records `sums` (indexed
/// j - i0), the pair evaluations counted. pr = p/rho^2, mr = m/rho.
template <class K>
BLASTSPH_AVX512 void cluster_pairs_avx512(const Particles<3>& P, const NeighbourSearch<3>& ns, const double* pr,
                                          const double* mr, std::size_t c0, std::size_t nm, std::size_t i0,
                                          std::size_t i1, double alpha, double beta, bool own_pressure,
                                          ClusterScratch& sc, double* sums, std::size_t& evaluations,
                                          std::size_t& both_halves) {
  // 1. candidates: j of any member's list, less the in-block j <= i (their
  // pair is evaluated from j's side or j is i); lanes[j] = the members it
  // is a neighbour of
  if (sc.lanes.size() < P.size()) sc.lanes.assign(P.size(), 0);
  std::size_t nc = 0;
  __mmask8 live = 0;
  for (std::size_t l = 0; l < nm; ++l) {
    const std::size_t i = c0 + l;
    if (!P.active[i]) continue;
    live |= static_cast<__mmask8>(1u << l);
    const auto nbr = ns.neighbours(i, sc.list[l]);
    const std::size_t m = static_cast<std::size_t>(nbr.end() - nbr.begin());
    if (sc.cand.size() < nc + m + 1) sc.cand.resize(2 * (nc + m) + 64);
    uint32_t* const cand = sc.cand.data();
    uint8_t* const lanes = sc.lanes.data();
    const std::size_t done = i - i0;
    // without branches (which of them is taken does not follow a pattern):
    // every j is written at the end of the candidates and kept there when it
    // is new and not in [i0, i]
    for (const uint32_t j : nbr) {
      const unsigned keep = (j - i0) > done ? 1u : 0u;  // unsigned: j in [i0, i] drops
      const unsigned had = lanes[j];
      cand[nc] = j;
      nc += keep & (had == 0u ? 1u : 0u);
      lanes[j] = static_cast<uint8_t>(had | (keep << l));
    }
  }
  if (!live) return;

  // 2. the members' fields in lanes (consecutive particles: plain loads)
  const __mmask8 in = static_cast<__mmask8>((1u << nm) - 1u);
  const __m512d zero = _mm512_setzero_pd(), half = _mm512_set1_pd(0.5);
  __m512d xi[3], vi[3];
  {
    const __m512i idx = _mm512_mullo_epi64(_mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7), _mm512_set1_epi64(3));
    const double* const xb = reinterpret_cast<const double*>(P.x.data() + c0);
    const double* const vb = reinterpret_cast<const double*>(P.v.data() + c0);
    for (int k = 0; k < 3; ++k) {
      xi[k] = _mm512_mask_i64gather_pd(zero, in, idx, xb + k, 8);
      vi[k] = _mm512_mask_i64gather_pd(zero, in, idx, vb + k, 8);
    }
  }
  const __m512d hi = _mm512_mask_loadu_pd(_mm512_set1_pd(1.0), in, &P.h[c0]);
  const __m512d ci = _mm512_maskz_loadu_pd(in, &P.c[c0]);
  const __m512d rhoi = _mm512_mask_loadu_pd(_mm512_set1_pd(1.0), in, &P.rho[c0]);
  const __m512d mi = _mm512_maskz_loadu_pd(in, &P.m[c0]);
  const __m512d pri = _mm512_maskz_loadu_pd(in, pr + c0);
  const __m512d mri = _mm512_maskz_loadu_pd(in, mr + c0);
  const __m512d valpha = _mm512_set1_pd(alpha), vbeta = _mm512_set1_pd(beta);
  const __m512d halfmi = _mm512_mul_pd(half, mi);
  __m512d sa[3] = {zero, zero, zero}, sde = zero, scont = zero, smu = zero;
  constexpr __mmask8 add_lanes = static_cast<__mmask8>((1u << kSumMu) - 1u);
  constexpr __mmask8 max_lane = static_cast<__mmask8>(1u << kSumMu);
  std::size_t n_pairs = 0, n_both = 0;
  for (std::size_t a = 0; a < nc; ++a) {
    const uint32_t j = sc.cand[a];
    const __mmask8 lm = static_cast<__mmask8>(sc.lanes[j]);
    sc.lanes[j] = 0;
    const double* const xj = reinterpret_cast<const double*>(P.x.data() + j);
    const double* const vj = reinterpret_cast<const double*>(P.v.data() + j);
    __m512d xij[3], vij[3];
    for (int k = 0; k < 3; ++k) {
      xij[k] = _mm512_sub_pd(xi[k], _mm512_set1_pd(xj[k]));
      vij[k] = _mm512_sub_pd(vi[k], _mm512_set1_pd(vj[k]));
    }
    __m512d r2 = _mm512_mul_pd(xij[0], xij[0]);
    r2 = _mm512_fmadd_pd(xij[1], xij[1], r2);
    r2 = _mm512_fmadd_pd(xij[2], xij[2], r2);
    const __m512d r = _mm512_sqrt_pd(r2);
    const __mmask8 ok = _mm512_mask_cmp_pd_mask(lm, r, zero, _CMP_GT_OQ);  // r <= 0: no pair
    const __m512d hij = _mm512_mul_pd(half, _mm512_add_pd(hi, _mm512_set1_pd(P.h[j])));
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
#endif

}  // namespace blastsph
