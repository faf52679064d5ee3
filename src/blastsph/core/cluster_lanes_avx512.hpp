#pragma once
/// \file cluster_lanes_avx512.hpp
/// Which of eight consecutive particles (a cluster, docs/performance.md,
/// "Cluster pairs") have particle j in their neighbour list: the test of the
/// neighbour search itself (r^2 < (kappa (h_i + h_j) / 2)^2, r^2 summed
/// component by component with every product and sum rounded, as in
/// neighbour_row_scan.hpp), in eight lanes, so that a pair exactly at the
/// cut-off is decided as the per-particle query decides it. Used by the
/// stored cluster lists (NeighbourSearch::build_clusters) and by the force
/// loop that queries per cluster (solver/cluster_pairs_avx512.hpp).
#include <cstddef>
#include <cstdint>

#include "blastsph/core/simd.hpp"
#include "blastsph/core/vec.hpp"

namespace blastsph {

#ifdef BLASTSPH_HAVE_AVX512
/// The members of a cluster in lanes: positions, h, and which lanes hold an
/// active particle.
struct ClusterLanes {
  __m512d x[3];
  __m512d h;
  __mmask8 live = 0;
};

/// The members [c0, c0 + nm) (nm <= 8) of a cluster from the position and h
/// arrays, the inactive ones (active[i] == 0) left out of `live`.
BLASTSPH_AVX512 inline ClusterLanes cluster_lanes(const Vec<3>* x, const double* h, const int32_t* active,
                                                  std::size_t c0, std::size_t nm) {
  ClusterLanes C;
  const __mmask8 in = static_cast<__mmask8>((1u << nm) - 1u);
  const __m512i idx = _mm512_mullo_epi64(_mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7), _mm512_set1_epi64(3));
  const double* const xb = reinterpret_cast<const double*>(x + c0);
  for (int k = 0; k < 3; ++k) C.x[k] = _mm512_mask_i64gather_pd(_mm512_setzero_pd(), in, idx, xb + k, 8);
  C.h = _mm512_mask_loadu_pd(_mm512_set1_pd(1.0), in, h + c0);
  for (std::size_t l = 0; l < nm; ++l)
    if (active[c0 + l]) C.live = static_cast<__mmask8>(C.live | (1u << l));
  return C;
}

/// The lanes of C whose neighbour list holds the particle at xj with hj
/// (half_kappa = kappa / 2). A member itself passes (r = 0): the caller
/// takes it out.
BLASTSPH_AVX512 inline __mmask8 cluster_lanes_of(const ClusterLanes& C, double half_kappa, const double* xj,
                                                 double hj) {
  constexpr int rn = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  __m512d d = _mm512_sub_pd(C.x[0], _mm512_set1_pd(xj[0]));
  __m512d r2 = _mm512_mul_round_pd(d, d, rn);
  for (int k = 1; k < 3; ++k) {
    d = _mm512_sub_pd(C.x[k], _mm512_set1_pd(xj[k]));
    r2 = _mm512_add_round_pd(r2, _mm512_mul_round_pd(d, d, rn), rn);
  }
  const __m512d rc = _mm512_mul_pd(_mm512_set1_pd(half_kappa), _mm512_add_pd(C.h, _mm512_set1_pd(hj)));
  return _mm512_mask_cmp_pd_mask(C.live, r2, _mm512_mul_pd(rc, rc), _CMP_LT_OQ);
}

/// The box of a cluster's live members and their largest h (for
/// NeighbourSearch::query_box); false when none is live.
inline bool cluster_box(const Vec<3>* x, const double* h, const int32_t* active, std::size_t c0, std::size_t nm,
                        Vec<3>& lo, Vec<3>& hi, double& h_max) {
  bool any = false;
  h_max = 0.0;
  for (std::size_t l = 0; l < nm; ++l) {
    const std::size_t i = c0 + l;
    if (!active[i]) continue;
    const Vec<3> xi = x[i];
    if (!any) lo = hi = xi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = xi[k] < lo[k] ? xi[k] : lo[k];
      hi[k] = xi[k] > hi[k] ? xi[k] : hi[k];
    }
    h_max = h[i] > h_max ? h[i] : h_max;
    any = true;
  }
  return any;
}
#endif

}  // namespace blastsph
