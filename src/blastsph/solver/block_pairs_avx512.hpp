#pragma once
/// \file block_pairs_avx512.hpp
/// The pair sums of one particle in the block-symmetric force loop
/// (stage_rates_blocks.hpp) for eight neighbours at a time with AVX-512,
/// chosen at run time on a CPU that has it (core/simd.hpp;
/// docs/performance.md, "Vector loops"). The same terms as the scalar loop, pair for pair:
/// momentum (docs/theory/sph.md 6), energy (7), continuity (4), Monaghan
/// viscosity (8) and its mu for the step limit. Steps:
/// 1. the neighbours whose pair was already evaluated from the other side
///    (same block, j < i) are dropped, the rest compressed into a list;
/// 2. eight at a time: the neighbours' fields loaded (x and v with one
///    load each and a transpose, the others gathered), the pair terms
///    computed in lanes (kernel branches and the viscosity's v.x < 0 as
///    masks), i's sums kept in vector accumulators;
/// 3. the j halves of in-block pairs added to the block's sums
///    (block_sums.hpp) lane by lane: the eight lanes' terms transposed into
///    one record vector each, then one load, masked add / max and store per
///    in-block j (no conflict handling needed: the eight j are distinct;
///    faster than scatters).
/// The sums over i's neighbours come in another order than in the scalar
/// loop (eight partial sums), so results agree to rounding, not bit for bit.
/// Contact pairs (two materials, interface = "contact") are handed back
/// to the caller's scalar loop; the caller checks
/// kernel::KernelAvx512<K>::available.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "blastsph/core/kernel_avx512.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/solver/block_sums.hpp"

namespace blastsph {

#ifdef BLASTSPH_HAVE_AVX512
/// Particle i's own sums over its plain pairs, returned by block_pairs_avx512.
struct PairSumsI {
  double a[3];
  double de, cont, mu;
  std::size_t n_contact;  ///< contact pairs left in evc for the scalar loop
};

/// The first four doubles of the records base[stride j], j = idx[0..8), as
/// four eight-lane vectors (out[c] = component c of the eight records): one
/// masked load per j (`load` = the components to read: 0x7 for a 3-vector,
/// whose fourth lane is then 0; lanes >= n read nothing and give 0) and a
/// transpose in registers. Cheaper than a gather per component.
BLASTSPH_AVX512 inline void load4_transposed(const double* base, std::size_t stride, __mmask8 load,
                                             const uint32_t* idx, std::size_t n, __m512d out[4]) {
  __m256d a[8];
  for (int l = 0; l < 8; ++l) {
    const bool in = static_cast<std::size_t>(l) < n;
    a[l] = _mm256_maskz_loadu_pd(in ? load : static_cast<__mmask8>(0), base + stride * (in ? idx[l] : 0u));
  }
  // pairs of records per register: [c0 c1 c2 c3 | c0 c1 c2 c3]
  const __m512d A = _mm512_insertf64x4(_mm512_castpd256_pd512(a[0]), a[1], 1);
  const __m512d B = _mm512_insertf64x4(_mm512_castpd256_pd512(a[2]), a[3], 1);
  const __m512d C = _mm512_insertf64x4(_mm512_castpd256_pd512(a[4]), a[5], 1);
  const __m512d E = _mm512_insertf64x4(_mm512_castpd256_pd512(a[6]), a[7], 1);
  const __m512i c01 = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);  // component 0 of 4 records, then 1
  const __m512i c23 = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
  const __m512d t0 = _mm512_permutex2var_pd(A, c01, B), t1 = _mm512_permutex2var_pd(A, c23, B);
  const __m512d u0 = _mm512_permutex2var_pd(C, c01, E), u1 = _mm512_permutex2var_pd(C, c23, E);
  out[0] = _mm512_shuffle_f64x2(t0, u0, 0x44);
  out[1] = _mm512_shuffle_f64x2(t0, u0, 0xEE);
  out[2] = _mm512_shuffle_f64x2(t1, u1, 0x44);
  out[3] = _mm512_shuffle_f64x2(t1, u1, 0xEE);
}

/// in[r] lane c -> out[c] lane r for 8 x 8 doubles (three rounds of
/// shuffles: pairs of rows, quads, halves).
BLASTSPH_AVX512 inline void transpose8(const __m512d in[8], __m512d out[8]) {
  __m512d a[8], b[8];
  for (int r = 0; r < 8; r += 2) {
    a[r] = _mm512_unpacklo_pd(in[r], in[r + 1]);      // r0 r1 of lanes 0, 2, 4, 6
    a[r + 1] = _mm512_unpackhi_pd(in[r], in[r + 1]);  // lanes 1, 3, 5, 7
  }
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  for (int q = 0; q < 8; q += 4) {
    b[q] = _mm512_permutex2var_pd(a[q], lo, a[q + 2]);          // lanes 0, 4
    b[q + 1] = _mm512_permutex2var_pd(a[q + 1], lo, a[q + 3]);  // lanes 1, 5
    b[q + 2] = _mm512_permutex2var_pd(a[q], hi, a[q + 2]);      // lanes 2, 6
    b[q + 3] = _mm512_permutex2var_pd(a[q + 1], hi, a[q + 3]);  // lanes 3, 7
  }
  for (int c = 0; c < 4; ++c) {
    out[c] = _mm512_shuffle_f64x2(b[c], b[c + 4], 0x44);
    out[c + 4] = _mm512_shuffle_f64x2(b[c], b[c + 4], 0xEE);
  }
}

/// Particle i's sums over its neighbours nb[0, m) (returned), the j halves
/// of its in-block pairs added to the block's records `sums` (indexed
/// j - i0, block_sums.hpp), the count of evaluated pairs added to
/// `evaluations` (those with both halves to `both_halves`); the contact pairs are left in evc. ev, evc: scratch of the
/// caller's thread.
template <int D, class K>
BLASTSPH_AVX512 PairSumsI block_pairs_avx512(const Particles<D>& P, const double* pr, const double* mr, std::size_t i,
                             std::size_t i0, std::size_t i1, const uint32_t* nb, std::size_t m, double alpha,
                             double beta, bool own_pressure, bool contact, std::vector<uint32_t>& ev,
                             std::vector<uint32_t>& evc, double* sums, std::size_t& evaluations, std::size_t& both_halves) {
  // 1. drop j in [i0, i) ((j - i0) < (i - i0), unsigned); with the contact
  // interface the pairs of two materials go to evc instead
  if (ev.size() < m + 16) ev.resize(m + 64);
  if (contact && evc.size() < m + 16) evc.resize(m + 64);
  std::size_t ne = 0, nc = 0;
  {
    const __m512i vi0 = _mm512_set1_epi32(static_cast<int>(i0));
    const __m512i vdone = _mm512_set1_epi32(static_cast<int>(i - i0));
    const __m512i vmat = _mm512_set1_epi32(P.mat[i]);
    for (std::size_t a = 0; a < m; a += 16) {
      const std::size_t rem = m - a;
      const __mmask16 lm = rem >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << rem) - 1u);
      const __m512i j = _mm512_maskz_loadu_epi32(lm, nb + a);
      __mmask16 keep = _mm512_mask_cmpge_epu32_mask(lm, _mm512_sub_epi32(j, vi0), vdone);
      if (contact) {
        const __m512i mj = _mm512_mask_i32gather_epi32(vmat, lm, j, P.mat.data(), 4);
        const __mmask16 other = _mm512_mask_cmpneq_epi32_mask(lm, mj, vmat);
        if (other) {
          keep &= static_cast<__mmask16>(~other);
          _mm512_storeu_si512(evc.data() + nc, _mm512_maskz_compress_epi32(other, j));
          nc += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(other)));
        }
      }
      _mm512_storeu_si512(ev.data() + ne, _mm512_maskz_compress_epi32(keep, j));
      ne += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(keep)));
    }
  }
  evaluations += ne;

  // 2. the pairs, eight at a time
  const double* const xb = reinterpret_cast<const double*>(P.x.data());
  const double* const vb = reinterpret_cast<const double*>(P.v.data());
  const Vec<D> xi = P.x[i], vi = P.v[i];
  const double hi = P.h[i], rhoi = P.rho[i], ci = P.c[i], mi = P.m[i], pri = pr[i], mri = mr[i];
  const __m512d zero = _mm512_setzero_pd(), half = _mm512_set1_pd(0.5);
  const __m512d vhi = _mm512_set1_pd(hi), vrhoi = _mm512_set1_pd(rhoi), vci = _mm512_set1_pd(ci);
  const __m512d vpri = _mm512_set1_pd(pri), vmi = _mm512_set1_pd(mi), vmri = _mm512_set1_pd(mri);
  const __m512d valpha = _mm512_set1_pd(alpha), vbeta = _mm512_set1_pd(beta);
  const __m256i vi0 = _mm256_set1_epi32(static_cast<int>(i0));
  const __m256i vblock = _mm256_set1_epi32(static_cast<int>(i1 - i0));
  __m512d sa[D], sde = zero, scont = zero, smu = zero;
  for (int k = 0; k < D; ++k) sa[k] = zero;
  alignas(32) uint32_t lj[8];
  for (std::size_t a = 0; a < ne; a += 8) {
    const std::size_t rem = ne - a;
    const __mmask8 lm = rem >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << rem) - 1u);
    const __m256i j = _mm256_maskz_loadu_epi32(lm, ev.data() + a);
    __m512d xij[D], vij[D];
    if constexpr (D == 3) {  // one 3-lane load per neighbour and a transpose (cheaper than 6 gathers)
      __m512d xj[4], vj[4];
      load4_transposed(xb, 3, 0x7, ev.data() + a, rem, xj);
      load4_transposed(vb, 3, 0x7, ev.data() + a, rem, vj);
      for (int k = 0; k < D; ++k) {
        xij[k] = _mm512_sub_pd(_mm512_set1_pd(xi[k]), xj[k]);
        vij[k] = _mm512_sub_pd(_mm512_set1_pd(vi[k]), vj[k]);
      }
    } else {
      const __m256i jd = _mm256_mullo_epi32(j, _mm256_set1_epi32(D));
      for (int k = 0; k < D; ++k) {
        xij[k] = _mm512_sub_pd(_mm512_set1_pd(xi[k]), _mm512_mask_i32gather_pd(zero, lm, jd, xb + k, 8));
        vij[k] = _mm512_sub_pd(_mm512_set1_pd(vi[k]), _mm512_mask_i32gather_pd(zero, lm, jd, vb + k, 8));
      }
    }
    __m512d r2 = _mm512_mul_pd(xij[0], xij[0]);
    for (int k = 1; k < D; ++k) r2 = _mm512_fmadd_pd(xij[k], xij[k], r2);
    const __m512d r = _mm512_sqrt_pd(r2);
    const __mmask8 ok = _mm512_mask_cmp_pd_mask(lm, r, zero, _CMP_GT_OQ);  // r <= 0: no pair
    const __m512d hij = _mm512_mul_pd(half, _mm512_add_pd(vhi, _mm512_mask_i32gather_pd(vhi, lm, j, P.h.data(), 8)));
    const __m512d ih = _mm512_div_pd(_mm512_set1_pd(1.0), hij);
    const __m512d dwdr = kernel::KernelAvx512<K>::dw_ih(r, ih);
    const __m512d g = _mm512_maskz_div_pd(ok, dwdr, r);  // grad W = (dW/dr / r) x_ij
    __m512d gradw[D];
    __m512d vg = zero, vx = zero;
    for (int k = 0; k < D; ++k) {
      gradw[k] = _mm512_mul_pd(g, xij[k]);
      vg = _mm512_fmadd_pd(vij[k], gradw[k], vg);
      vx = _mm512_fmadd_pd(vij[k], xij[k], vx);
    }
    // Monaghan viscosity, approaching pairs only
    const __m512d cj = _mm512_mask_i32gather_pd(vci, lm, j, P.c.data(), 8);
    const __m512d rhoj = _mm512_mask_i32gather_pd(vrhoi, lm, j, P.rho.data(), 8);
    const __mmask8 appr = _mm512_mask_cmp_pd_mask(ok, vx, zero, _CMP_LT_OQ);
    const __m512d den = _mm512_fmadd_pd(_mm512_mul_pd(_mm512_set1_pd(0.01), hij), hij, r2);
    const __m512d muv = _mm512_maskz_div_pd(appr, _mm512_mul_pd(hij, vx), den);
    const __m512d cij = _mm512_mul_pd(half, _mm512_add_pd(vci, cj));
    const __m512d rhoij = _mm512_mul_pd(half, _mm512_add_pd(vrhoi, rhoj));
    const __m512d num = _mm512_fmadd_pd(_mm512_mul_pd(vbeta, muv), muv, _mm512_mul_pd(_mm512_mul_pd(valpha, cij), _mm512_sub_pd(zero, muv)));
    const __m512d pi = _mm512_maskz_div_pd(appr, num, rhoij);
    const __m512d mu_pos = _mm512_sub_pd(zero, muv);  // |mu| (0 where not approaching)
    smu = _mm512_max_pd(smu, mu_pos);
    // momentum, energy, continuity
    const __m512d prj = _mm512_mask_i32gather_pd(zero, lm, j, pr, 8);
    const __m512d mj = _mm512_mask_i32gather_pd(zero, lm, j, P.m.data(), 8);
    const __m512d mrj = _mm512_mask_i32gather_pd(zero, lm, j, mr, 8);
    const __m512d f = _mm512_add_pd(_mm512_add_pd(vpri, prj), pi);
    const __m512d mjf = _mm512_mul_pd(mj, f);
    for (int k = 0; k < D; ++k) sa[k] = _mm512_mask3_fnmadd_pd(mjf, gradw[k], sa[k], ok);
    const __m512d epi = own_pressure ? _mm512_add_pd(vpri, vpri) : _mm512_add_pd(vpri, prj);
    sde = _mm512_mask3_fmadd_pd(_mm512_mul_pd(_mm512_mul_pd(half, mj), _mm512_add_pd(epi, pi)), vg, sde, ok);
    scont = _mm512_mask3_fmadd_pd(mrj, vg, scont, ok);
    // 3. j halves of the in-block pairs (j > i there)
    const __m256i jl = _mm256_sub_epi32(j, vi0);
    const __mmask8 inb = _mm256_mask_cmplt_epu32_mask(ok, jl, vblock);
    if (!inb) continue;
    both_halves += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(inb)));
    const __m512d mif = _mm512_mul_pd(vmi, f);
    const __m512d epj = own_pressure ? _mm512_add_pd(prj, prj) : _mm512_add_pd(prj, vpri);
    // the j halves as rows of one block-sum record each (block_sums.hpp):
    // acceleration components, de, cont, mu; transposed so that lane l's
    // record is one vector, then added to j's record with one load, a masked
    // add (max for mu) and one store
    __m512d t[kSumStride];
    for (int k = 0; k < 3; ++k) t[k] = k < D ? _mm512_mul_pd(mif, gradw[k < D ? k : 0]) : zero;
    t[kSumDe] = _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(half, vmi), _mm512_add_pd(epj, pi)), vg);
    t[kSumCont] = _mm512_mul_pd(vmri, vg);
    t[kSumMu] = mu_pos;
    t[6] = zero;
    t[7] = zero;
    __m512d rec[8];
    transpose8(t, rec);
    // lanes without an in-block j add to the spare record after the block's
    // (a fixed trip count: no branch to mispredict)
    _mm256_store_si256(reinterpret_cast<__m256i*>(lj), _mm256_mask_blend_epi32(inb, vblock, jl));
    constexpr __mmask8 add_lanes = static_cast<__mmask8>((1u << kSumMu) - 1u);
    constexpr __mmask8 max_lane = static_cast<__mmask8>(1u << kSumMu);
    for (int l = 0; l < 8; ++l) {
      double* const sj = sums + kSumStride * lj[l];
      __m512d r = _mm512_loadu_pd(sj);
      r = _mm512_mask_add_pd(r, add_lanes, r, rec[l]);
      r = _mm512_mask_max_pd(r, max_lane, r, rec[l]);
      _mm512_storeu_pd(sj, r);
    }
  }
  PairSumsI s{};
  for (int k = 0; k < D; ++k) s.a[k] = _mm512_reduce_add_pd(sa[k]);
  s.de = _mm512_reduce_add_pd(sde);
  s.cont = _mm512_reduce_add_pd(scont);
  s.mu = _mm512_reduce_max_pd(smu);
  s.n_contact = nc;
  return s;
}
#endif

}  // namespace blastsph
