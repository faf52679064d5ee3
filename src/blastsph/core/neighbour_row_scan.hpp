#pragma once
/// \file neighbour_row_scan.hpp
/// The inner loop of the neighbour query (core/neighbours.cpp): one row of
/// cells, i.e. the contiguous candidates [s, e) of a level in cell order, is
/// tested against particle i with the pair criterion |x_i - x_a| < kappa
/// (h_i + h_a) / 2, and the candidates that pass (i itself excluded) are
/// appended to out in candidate order (docs/performance.md, "Vector
/// loops"). Two forms with the same arithmetic, so the same neighbours in
/// the same order:
/// - scan_row: a branch-free scalar loop (every candidate is written, the
///   end moves on only for a neighbour: about a quarter of the candidates,
///   an unpredictable branch otherwise);
/// - scan_row_avx512 (core/simd.hpp: chosen at run time on a CPU with
///   AVX-512): eight candidates at a time, masked loads of the level's
///   coordinate arrays, one mask compare, the passing ids compressed in a
///   register and stored at once (compress in a register, not to memory,
///   which is slow on some CPUs). It writes up to kRowScanSlack slots past
///   the new end: the caller leaves room.
#include <cstddef>
#include <cstdint>

#include "blastsph/core/simd.hpp"
#include "blastsph/core/vec.hpp"

namespace blastsph {

/// Slots past the returned end that scan_row_avx512 may write (and the caller must have).
constexpr std::size_t kRowScanSlack = 8;

/// Keeps v as a rounded double: the compiler cannot fuse the product that
/// made it into a following add (an empty asm that may change v). The pair
/// criterion's r^2 is summed with it, so that the scalar forms, the vector
/// form and every build (with or without fused multiply-adds) agree on a
/// pair exactly at the cut-off.
inline void keep_rounded(double& v) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  __asm__("" : "+x"(v));
#elif defined(__GNUC__) && defined(__aarch64__)
  __asm__("" : "+w"(v));
#endif
}

/// r2 += d d with the product rounded: one term of the pair criterion's r^2.
inline void add_square_rounded(double& r2, double d) {
  double dd = d * d;
  keep_rounded(dd);
  r2 += dd;
}

/// |a - b|^2 of the pair criterion: d0 d0 + d1 d1 + ..., each product rounded.
template <int D>
inline double pair_distance2(const Vec<D>& a, const Vec<D>& b) {
  double r2 = 0.0;
  for (int k = 0; k < D; ++k) add_square_rounded(r2, a[k] - b[k]);
  return r2;
}

/// xc[k] = coordinate k of the level's particles in cell order, hs their h,
/// ids their particle indices; half_kappa = kappa / 2. Returns the new end.
template <int D>
inline std::size_t scan_row(const Vec<D>& xi, double hi, double half_kappa, uint32_t self,
                            const double* const* xc, const double* hs, const uint32_t* ids, uint32_t s,
                            uint32_t e, uint32_t* out, std::size_t kk) {
  for (uint32_t a = s; a < e; ++a) {
    double r2 = 0.0;
    for (int k = 0; k < D; ++k) add_square_rounded(r2, xi[k] - xc[k][a]);
    const double rc = half_kappa * (hi + hs[a]);
    const uint32_t pa = ids[a];
    out[kk] = pa;
    kk += static_cast<std::size_t>((r2 < rc * rc) & (pa != self));
  }
  return kk;
}

#ifdef BLASTSPH_HAVE_AVX512
template <int D>
BLASTSPH_AVX512 inline std::size_t scan_row_avx512(const Vec<D>& xi, double hi, double half_kappa, uint32_t self,
                                                   const double* const* xc, const double* hs, const uint32_t* ids,
                                                   uint32_t s, uint32_t e, uint32_t* out, std::size_t kk) {
  const __m512d vhi = _mm512_set1_pd(hi), vk = _mm512_set1_pd(half_kappa);
  const __m256i vself = _mm256_set1_epi32(static_cast<int>(self));
  for (uint32_t a = s; a < e; a += 8) {
    const uint32_t rem = e - a;
    const __mmask8 lm = rem >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << rem) - 1u);
    // r2 = d0 d0 + d1 d1 + ... in the order of the scalar loop and, like
    // it (keep_rounded), without fused multiply-adds: the same neighbours to
    // the last bit, also for a pair exactly at the cut-off
    // (the explicitly rounded forms, which the compiler does not contract)
    constexpr int rn = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
    __m512d d = _mm512_sub_pd(_mm512_set1_pd(xi[0]), _mm512_maskz_loadu_pd(lm, xc[0] + a));
    __m512d r2 = _mm512_mul_round_pd(d, d, rn);
    for (int k = 1; k < D; ++k) {
      d = _mm512_sub_pd(_mm512_set1_pd(xi[k]), _mm512_maskz_loadu_pd(lm, xc[k] + a));
      r2 = _mm512_add_round_pd(r2, _mm512_mul_round_pd(d, d, rn), rn);
    }
    const __m512d rc = _mm512_mul_pd(vk, _mm512_add_pd(vhi, _mm512_maskz_loadu_pd(lm, hs + a)));
    __mmask8 m = _mm512_mask_cmp_pd_mask(lm, r2, _mm512_mul_pd(rc, rc), _CMP_LT_OQ);
    const __m256i pa = _mm256_maskz_loadu_epi32(lm, ids + a);
    m = _mm256_mask_cmpneq_epi32_mask(m, pa, vself);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + kk), _mm256_maskz_compress_epi32(m, pa));
    kk += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(m)));
  }
  return kk;
}
#endif

}  // namespace blastsph
