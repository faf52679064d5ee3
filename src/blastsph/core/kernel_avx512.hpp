#pragma once
/// \file kernel_avx512.hpp
/// dW/dr of the kernels of kernel.hpp for eight pairs at once (AVX-512,
/// chosen at run time, core/simd.hpp): the same formulas as Kernel::dw_ih, with
/// the branches as lane masks. KernelAvx512<K>::available is false for a
/// kernel without a vector form (the caller then takes the scalar loop).
#include "blastsph/core/kernel.hpp"

#include "blastsph/core/simd.hpp"

namespace blastsph::kernel {

template <class K>
struct KernelAvx512 {
  static constexpr bool available = false;
};

#ifdef BLASTSPH_HAVE_AVX512
/// 1/h^KD from ih (multiplications only), as CubicSpline::ih_pow.
template <int KD>
BLASTSPH_AVX512 inline __m512d ih_pow_avx512(__m512d ih) {
  if constexpr (KD == 1) return ih;
  else if constexpr (KD == 2) return _mm512_mul_pd(ih, ih);
  else return _mm512_mul_pd(_mm512_mul_pd(ih, ih), ih);
}

template <int KD>
struct KernelAvx512<CubicSpline<KD>> {
  static constexpr bool available = true;
  /// q = r ih; f = -3 q + 9/4 q^2 (q < 1), -3/4 (2 - q)^2 (1 <= q < 2), 0.
  BLASTSPH_AVX512 static __m512d dw_ih(__m512d r, __m512d ih) {
    const __m512d q = _mm512_mul_pd(r, ih);
    const __m512d inner = _mm512_fmadd_pd(_mm512_set1_pd(2.25), _mm512_mul_pd(q, q), _mm512_mul_pd(_mm512_set1_pd(-3.0), q));
    const __m512d t = _mm512_sub_pd(_mm512_set1_pd(2.0), q);
    const __m512d outer = _mm512_mul_pd(_mm512_set1_pd(-0.75), _mm512_mul_pd(t, t));
    const __mmask8 in1 = _mm512_cmp_pd_mask(q, _mm512_set1_pd(1.0), _CMP_LT_OQ);
    const __mmask8 in2 = _mm512_cmp_pd_mask(q, _mm512_set1_pd(2.0), _CMP_LT_OQ);
    const __m512d f = _mm512_mask_blend_pd(in1, _mm512_maskz_mov_pd(in2, outer), inner);
    const __m512d s = _mm512_mul_pd(_mm512_set1_pd(CubicSpline<KD>::sigma()), ih_pow_avx512<KD>(ih));
    return _mm512_mul_pd(_mm512_mul_pd(s, ih), f);
  }
};

template <int KD>
struct KernelAvx512<WendlandC2<KD>> {
  static constexpr bool available = true;
  /// s = r ih / 2; df/ds = -12 s (1-s)^2 (1D), -20 s (1-s)^3 (2D, 3D), s < 1.
  BLASTSPH_AVX512 static __m512d dw_ih(__m512d r, __m512d ih) {
    const __m512d s = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(0.5), r), ih);
    const __m512d t = _mm512_sub_pd(_mm512_set1_pd(1.0), s);
    __m512d f;
    if constexpr (KD == 1) f = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(-12.0), s), _mm512_mul_pd(t, t));
    else f = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(-20.0), s), _mm512_mul_pd(_mm512_mul_pd(t, t), t));
    f = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(s, _mm512_set1_pd(1.0), _CMP_LT_OQ), f);
    const __m512d sg = _mm512_mul_pd(_mm512_set1_pd(WendlandC2<KD>::sigma()), ih_pow_avx512<KD>(ih));
    return _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(sg, f), _mm512_set1_pd(0.5)), ih);
  }
};
#endif

}  // namespace blastsph::kernel
