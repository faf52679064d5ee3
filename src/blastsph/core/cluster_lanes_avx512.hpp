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
#include <vector>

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

/// Drops the candidates j in [i0, c0] of cand[0, n) in place (their pairs
/// with every member of the cluster starting at c0 are evaluated from j's
/// side, or j is c0); returns how many are left.
BLASTSPH_AVX512 inline std::size_t drop_done(uint32_t* cand, std::size_t n, std::size_t c0, std::size_t i0) {
  const __m512i vi0 = _mm512_set1_epi32(static_cast<int>(i0));
  const __m512i vdone = _mm512_set1_epi32(static_cast<int>(c0 - i0));
  std::size_t kept = 0;
  for (std::size_t a = 0; a < n; a += 16) {
    const std::size_t rem = n - a;
    const __mmask16 lm = rem >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << rem) - 1u);
    const __m512i j = _mm512_maskz_loadu_epi32(lm, cand + a);
    const __mmask16 keep = _mm512_mask_cmpgt_epu32_mask(lm, _mm512_sub_epi32(j, vi0), vdone);
    _mm512_mask_compressstoreu_epi32(cand + kept, keep, j);
    kept += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(keep)));
  }
  return kept;
}

/// The candidates of the cluster [c0, c0 + nm) (members from x, h, active;
/// its block starts at i0): one box query into `scratch`
/// (NeighbourSearch::query_box), the j in [i0, c0] dropped (drop_done), each
/// candidate's lanes by cluster_lanes_of, a member's own lane cleared, the
/// candidates of no lane left out (branch-free); appended to cand / lanes
/// from `used` (both grown as needed). Returns the new end; C receives the
/// members (C.live = 0 and nothing appended when none is active). The force
/// loop that queries per cluster and the stored cluster lists both take
/// their candidates from here.
template <class NS>
BLASTSPH_AVX512 inline std::size_t cluster_candidates(const NS& ns, const Vec<3>* x, const double* h,
                                                      const int32_t* active, std::size_t c0, std::size_t nm,
                                                      std::size_t i0, ClusterLanes& C,
                                                      std::vector<uint32_t>& scratch, std::vector<uint32_t>& cand,
                                                      std::vector<uint8_t>& lanes, std::size_t used) {
  Vec<3> lo{}, hi{};
  double h_max = 0.0;
  C.live = 0;
  if (!cluster_box(x, h, active, c0, nm, lo, hi, h_max)) return used;
  C = cluster_lanes(x, h, active, c0, nm);
  const ClusterLanes M = C;  // a local copy: the byte stores below may alias C, which would be reloaded per store
  const std::size_t m = drop_done(scratch.data(), ns.query_box(lo, hi, h_max, scratch), c0, i0);
  if (cand.size() < used + m) cand.resize(2 * (used + m) + 1024);
  if (lanes.size() < cand.size()) lanes.resize(cand.size());
  const double half_kappa = 0.5 * ns.kappa();
  for (std::size_t a = 0; a < m; ++a) {
    const uint32_t j = scratch[a];
    __mmask8 lm = cluster_lanes_of(M, half_kappa, reinterpret_cast<const double*>(x + j), h[j]);
    if (j - c0 < 8) lm = static_cast<__mmask8>(lm & ~(1u << (j - c0)));  // a member is not its own neighbour
    cand[used] = j;
    lanes[used] = static_cast<uint8_t>(lm);
    used += lm ? 1u : 0u;
  }
  return used;
}
#endif

}  // namespace blastsph
