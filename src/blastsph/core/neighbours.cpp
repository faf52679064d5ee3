#include "blastsph/core/neighbours.hpp"

#include "blastsph/core/cluster_lanes_avx512.hpp"
#include "blastsph/core/neighbour_row_scan.hpp"
#include "blastsph/core/simd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <omp.h>

namespace blastsph {

namespace {

/// Below this many particles the build's loops stay on one thread.
constexpr std::size_t kParallelBuild = 20000;

template <int D>
void bounding_box(const std::vector<Vec<D>>& x, const std::vector<uint32_t>& ids, Vec<D>& lo,
                  Vec<D>& hi) {
  for (int k = 0; k < D; ++k) {
    lo[k] = std::numeric_limits<double>::max();
    hi[k] = -std::numeric_limits<double>::max();
  }
  const auto n = static_cast<std::ptrdiff_t>(ids.size());
#pragma omp parallel if (ids.size() > kParallelBuild)
  {
    Vec<D> l = lo, u = hi;
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t a = 0; a < n; ++a)
      for (int k = 0; k < D; ++k) {
        l[k] = std::min(l[k], x[ids[a]][k]);
        u[k] = std::max(u[k], x[ids[a]][k]);
      }
#pragma omp critical(blastsph_bounding_box)
    for (int k = 0; k < D; ++k) {
      lo[k] = std::min(lo[k], l[k]);
      hi[k] = std::max(hi[k], u[k]);
    }
  }
}

}  // namespace

template <int D>
void NeighbourSearch<D>::build(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                               const std::vector<int32_t>& active, double kappa, bool store_lists) {
  const std::size_t n = x.size();
  n_ = n;
  store_ = store_lists;
  n_clusters_ = 0;  // cluster lists belong to one build (build_clusters)
  xq_ = &x;
  hq_ = &h;
  aq_ = &active;
  kappa_ = kappa;
  simd_ = use_avx512();
  n_levels_ = 0;
  total_pairs_ = 0;
  if (!store_) {  // give the lists' memory back (docs/performance.md)
    std::vector<uint32_t>().swap(ends_);
    std::vector<std::vector<uint32_t>>().swap(block_lists_);
    std::vector<const uint32_t*>().swap(block_data_);
  } else {
    ends_.assign(n, 0);
  }
  constexpr std::size_t block = kBlock;
  const std::size_t nblocks = store_ ? (n + block - 1) / block : 0;
  if (block_lists_.size() < nblocks) block_lists_.resize(nblocks);
  block_data_.assign(nblocks, nullptr);
  for (std::size_t b = 0; b < nblocks; ++b) block_data_[b] = block_lists_[b].data();
  // the per-particle parts of the build run on the threads; the counting
  // sort's histogram and scatter stay serial (docs/performance.md)
  const auto ni = static_cast<std::ptrdiff_t>(n);
  double h_min = std::numeric_limits<double>::max();
#pragma omp parallel for reduction(min : h_min) schedule(static) if (n > kParallelBuild)
  for (std::ptrdiff_t i = 0; i < ni; ++i)
    if (active[i]) h_min = std::min(h_min, h[i]);
  if (h_min == std::numeric_limits<double>::max()) return;

  // --- bin particles into levels by h
  constexpr int max_levels = 24;
  auto& members = members_;
  members.resize(max_levels);
  for (auto& m : members) m.clear();
  level_of_.resize(n);
#pragma omp parallel for schedule(static) if (n > kParallelBuild)
  for (std::ptrdiff_t i = 0; i < ni; ++i) {
    // h < 2 h_min (the common single level) needs no logarithm
    const double ratio = h[i] / h_min;
    const int lvl = ratio < 2.0 ? 0 : static_cast<int>(std::floor(std::log2(ratio)));
    level_of_[i] = active[i] ? static_cast<uint8_t>(std::clamp(lvl, 0, max_levels - 1)) : uint8_t{255};
  }
  for (std::size_t i = 0; i < n; ++i)
    if (level_of_[i] != 255) members[level_of_[i]].push_back(static_cast<uint32_t>(i));
  for (auto& ids : members) {
    if (ids.empty()) continue;
    if (n_levels_ == levels_.size()) levels_.emplace_back();
    Level& L = levels_[n_levels_++];  // reused: its arrays keep their memory
    const auto nl = static_cast<std::ptrdiff_t>(ids.size());
    double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max) schedule(static) if (ids.size() > kParallelBuild)
    for (std::ptrdiff_t a = 0; a < nl; ++a) h_max = std::max(h_max, h[ids[a]]);
    L.h_max = h_max;
    Vec<D> lo, hi;
    bounding_box(x, ids, lo, hi);
    // half-support cells: a query spans ~5 cells per axis, scanning ~3.7x the
    // support volume instead of ~6.4x with full-support cells
    L.cell = 0.5 * kappa * L.h_max;
    // Keep the dense grid at most a few cells per particle: a sparse level
    // spread over a large box gets coarser cells (still correct, see query).
    for (;;) {
      double cells = 1.0;
      for (int k = 0; k < D; ++k) cells *= std::floor((hi[k] - lo[k]) / L.cell) + 1.0;
      if (cells <= 4.0 * static_cast<double>(ids.size()) + 64.0) break;
      L.cell *= 1.5;
    }
    L.origin = lo;
    std::size_t ncell = 1;
    for (int k = 0; k < D; ++k) {
      L.dims[k] = static_cast<int>(std::floor((hi[k] - lo[k]) / L.cell)) + 1;
      ncell *= static_cast<std::size_t>(L.dims[k]);
    }
    // counting sort of the level's particles by cell
    std::vector<uint32_t> cell_of(ids.size());
    L.cell_start.assign(ncell + 1, 0);
#pragma omp parallel for schedule(static) if (ids.size() > kParallelBuild)
    for (std::ptrdiff_t a = 0; a < nl; ++a) {
      std::size_t c = 0;
      for (int k = D - 1; k >= 0; --k) {
        int ck = static_cast<int>((x[ids[a]][k] - lo[k]) / L.cell);
        ck = std::clamp(ck, 0, L.dims[k] - 1);
        c = c * static_cast<std::size_t>(L.dims[k]) + static_cast<std::size_t>(ck);
      }
      cell_of[a] = static_cast<uint32_t>(c);
    }
    for (std::size_t a = 0; a < ids.size(); ++a) ++L.cell_start[cell_of[a] + 1];
    for (std::size_t c = 0; c < ncell; ++c) L.cell_start[c + 1] += L.cell_start[c];
    L.particles.resize(ids.size());
    std::vector<uint32_t> fill(L.cell_start.begin(), L.cell_start.end() - 1);
    for (std::size_t a = 0; a < ids.size(); ++a) L.particles[fill[cell_of[a]]++] = ids[a];
    for (int k = 0; k < D; ++k) L.xc[k].resize(ids.size());
    L.hs.resize(ids.size());
#pragma omp parallel for schedule(static) if (ids.size() > kParallelBuild)
    for (std::ptrdiff_t a = 0; a < nl; ++a) {
      for (int k = 0; k < D; ++k) L.xc[k][a] = x[L.particles[a]][k];
      L.hs[a] = h[L.particles[a]];
    }
  }

  if (!store_) return;  // the stages query on the fly (neighbours())

  // --- query, in blocks so that the list order is independent of threads
  auto& block_lists = block_lists_;
#pragma omp parallel for schedule(dynamic, 4) if (nblocks > 4)
  for (std::size_t b = 0; b < nblocks; ++b) {
    // out's size is its buffer, kept between builds; the block's lists fill
    // out[0, used) (used = ends_ of its last particle). Growing by 1/4 when a
    // row of candidates does not fit (zero-filling only the new part) keeps
    // the slack small; a block that shrank a lot gives memory back below.
    auto& out = block_lists[b];
    std::size_t used = 0;
    const std::size_t i0 = b * block, i1 = std::min(n, i0 + block);
    for (std::size_t i = i0; i < i1; ++i) {
      if (active[i]) used = query(i, out, used);
      ends_[i] = static_cast<uint32_t>(used);  // local to the block
    }
    if (out.size() > used + used / 2 + 4096) {
      out.resize(used + used / 16 + 2048);
      out.shrink_to_fit();
    }
    block_data_[b] = out.data();
  }
  for (std::size_t b = 0; b < nblocks; ++b) total_pairs_ += ends_[std::min(n, (b + 1) * block) - 1];
}

namespace {

/// The row [s, e) of a level against the box [lo, hi]: the particles within
/// rc = half_kappa (h_max + h_j) of it (a distance slightly inflated: a
/// superset, the caller tests the pairs exactly).
template <int D>
std::size_t scan_row_box(const Vec<D>& lo, const Vec<D>& hi, double h_max, double half_kappa,
                         const double* const* xc, const double* hs, const uint32_t* ids, uint32_t s, uint32_t e,
                         uint32_t* out, std::size_t kk) {
  constexpr double inflate = 1.0 + 1e-9;
  for (uint32_t a = s; a < e; ++a) {
    double d2 = 0.0;
    for (int k = 0; k < D; ++k) {
      const double d = std::max({0.0, lo[k] - xc[k][a], xc[k][a] - hi[k]});
      d2 += d * d;
    }
    const double rc = half_kappa * (h_max + hs[a]) * inflate;
    out[kk] = ids[a];
    kk += static_cast<std::size_t>(d2 < rc * rc);
  }
  return kk;
}

#ifdef BLASTSPH_HAVE_AVX512
template <int D>
BLASTSPH_AVX512 std::size_t scan_row_box_avx512(const Vec<D>& lo, const Vec<D>& hi, double h_max, double half_kappa,
                                                const double* const* xc, const double* hs, const uint32_t* ids,
                                                uint32_t s, uint32_t e, uint32_t* out, std::size_t kk) {
  const __m512d zero = _mm512_setzero_pd();
  const __m512d vh = _mm512_set1_pd(h_max), vk = _mm512_set1_pd(half_kappa * (1.0 + 1e-9));
  for (uint32_t a = s; a < e; a += 8) {
    const uint32_t rem = e - a;
    const __mmask8 lm = rem >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << rem) - 1u);
    __m512d d2 = zero;
    for (int k = 0; k < D; ++k) {
      const __m512d x = _mm512_maskz_loadu_pd(lm, xc[k] + a);
      const __m512d d = _mm512_max_pd(zero, _mm512_max_pd(_mm512_sub_pd(_mm512_set1_pd(lo[k]), x),
                                                          _mm512_sub_pd(x, _mm512_set1_pd(hi[k]))));
      d2 = _mm512_fmadd_pd(d, d, d2);
    }
    const __m512d rc = _mm512_mul_pd(vk, _mm512_add_pd(vh, _mm512_maskz_loadu_pd(lm, hs + a)));
    const __mmask8 m = _mm512_mask_cmp_pd_mask(lm, d2, _mm512_mul_pd(rc, rc), _CMP_LT_OQ);
    const __m256i pa = _mm256_maskz_loadu_epi32(lm, ids + a);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + kk), _mm256_maskz_compress_epi32(m, pa));
    kk += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(m)));
  }
  return kk;
}
#endif

/// The query over all levels, with the scalar or the AVX-512 row scan;
/// inlined into the entry points below so that the vector one is compiled
/// for AVX-512 throughout. Box = false: the neighbours of one particle at
/// xi = bhi (NeighbourSearch::query); true: the candidates for the box
/// [xi, bhi] with h = h_max (NeighbourSearch::query_box, radius inflated by
/// 1e-9: a superset).
template <int D, bool Simd, bool Box, class Level>
[[gnu::always_inline]] inline std::size_t query_levels(const Level* levels, std::size_t n_levels, const Vec<D>& xi,
                                                       const Vec<D>& bhi, double hi, double kappa, uint32_t self,
                                                       std::vector<uint32_t>& out, std::size_t used) {
  for (std::size_t l = 0; l < n_levels; ++l) {
    const Level& L = levels[l];
    const double R = kappa * 0.5 * (hi + L.h_max) * (Box ? 1.0 + 1e-9 : 1.0);
    int lo[D], up[D];
    bool empty = false;
    for (int k = 0; k < D; ++k) {
      const double a = (xi[k] - R - L.origin[k]) / L.cell;
      const double c = (bhi[k] + R - L.origin[k]) / L.cell;
      lo[k] = static_cast<int>(std::floor(std::max(a, -1.0)));
      up[k] = static_cast<int>(std::floor(std::min(c, static_cast<double>(L.dims[k]))));
      lo[k] = std::max(lo[k], 0);
      up[k] = std::min(up[k], L.dims[k] - 1);
      if (lo[k] > up[k]) empty = true;
    }
    if (empty) continue;
    const double* xc[D];
    for (int k = 0; k < D; ++k) xc[k] = L.xc[k].data();
    // iterate the D-dimensional cell range; innermost over dim 0
    int idx[D];
    for (int k = 0; k < D; ++k) idx[k] = lo[k];
    for (;;) {
      std::size_t row = 0;
      for (int k = D - 1; k >= 1; --k)
        row = row * static_cast<std::size_t>(L.dims[k]) + static_cast<std::size_t>(idx[k]);
      row *= static_cast<std::size_t>(L.dims[0]);
      const uint32_t s = L.cell_start[row + static_cast<std::size_t>(lo[0])];
      const uint32_t e = L.cell_start[row + static_cast<std::size_t>(up[0]) + 1];
      // the row's candidates (core/neighbour_row_scan.hpp), room left for
      // the vector form's slack
      const std::size_t need = used + (e - s) + kRowScanSlack;
      if (need > out.size()) out.resize(std::max(out.size() + out.size() / 4, need + 2048));
      if constexpr (Box) {
#ifdef BLASTSPH_HAVE_AVX512
        if constexpr (Simd)
          used = scan_row_box_avx512<D>(xi, bhi, hi, 0.5 * kappa, xc, L.hs.data(), L.particles.data(), s, e, out.data(), used);
        else
#endif
          used = scan_row_box<D>(xi, bhi, hi, 0.5 * kappa, xc, L.hs.data(), L.particles.data(), s, e, out.data(), used);
      } else {
#ifdef BLASTSPH_HAVE_AVX512
        if constexpr (Simd)
          used = scan_row_avx512<D>(xi, hi, 0.5 * kappa, self, xc, L.hs.data(), L.particles.data(), s, e, out.data(), used);
        else
#endif
          used = scan_row<D>(xi, hi, 0.5 * kappa, self, xc, L.hs.data(), L.particles.data(), s, e, out.data(), used);
      }
      int k = 1;
      for (; k < D; ++k) {
        if (++idx[k] <= up[k]) break;
        idx[k] = lo[k];
      }
      if (k == D) break;
    }
  }
  return used;
}

#ifdef BLASTSPH_HAVE_AVX512
template <int D, class Level>
BLASTSPH_AVX512 std::size_t query_levels_avx512(const Level* levels, std::size_t n_levels, const Vec<D>& xi, double hi,
                                                double kappa, uint32_t self, std::vector<uint32_t>& out,
                                                std::size_t used) {
  return query_levels<D, true, false>(levels, n_levels, xi, xi, hi, kappa, self, out, used);
}

template <int D, class Level>
BLASTSPH_AVX512 std::size_t query_box_avx512(const Level* levels, std::size_t n_levels, const Vec<D>& lo,
                                             const Vec<D>& hi, double h_max, double kappa, std::vector<uint32_t>& out) {
  return query_levels<D, true, true>(levels, n_levels, lo, hi, h_max, kappa, 0u, out, 0);
}
#endif

}  // namespace

template <int D>
std::size_t NeighbourSearch<D>::query(std::size_t i, std::vector<uint32_t>& out, std::size_t used) const {
  const Vec<D> xi = (*xq_)[i];
  const double hi = (*hq_)[i];
  const auto self = static_cast<uint32_t>(i);
#ifdef BLASTSPH_HAVE_AVX512
  if (simd_) return query_levels_avx512<D>(levels_.data(), n_levels_, xi, hi, kappa_, self, out, used);
#endif
  return query_levels<D, false, false>(levels_.data(), n_levels_, xi, xi, hi, kappa_, self, out, used);
}


template <int D>
std::size_t NeighbourSearch<D>::query_box(const Vec<D>& lo, const Vec<D>& hi, double h_max,
                                          std::vector<uint32_t>& out) const {
#ifdef BLASTSPH_HAVE_AVX512
  if (simd_) return query_box_avx512<D>(levels_.data(), n_levels_, lo, hi, h_max, kappa_, out);
#endif
  return query_levels<D, false, true>(levels_.data(), n_levels_, lo, hi, h_max, kappa_, 0u, out, 0);
}

namespace {

#ifdef BLASTSPH_HAVE_AVX512
/// The cluster lists of clusters [c_begin, c_end) (NeighbourSearch::
/// build_clusters) into js / lanes (their used length returned), ends[c -
/// c_begin] = each cluster's end.
template <class NS>
BLASTSPH_AVX512 std::size_t cluster_chunk_avx512(const NS& ns, const Vec<3>* x, const double* h,
                                                 const int32_t* active, std::size_t c_begin, std::size_t c_end,
                                                 std::size_t n_members, std::size_t block, std::vector<uint32_t>& js,
                                                 std::vector<uint8_t>& lanes, uint32_t* ends,
                                                 std::vector<uint32_t>& scratch) {
  // sorting each list by j gained 2 % in the force loop for three times the
  // build (not done)
  std::size_t used = 0;
  for (std::size_t c = c_begin; c < c_end; ++c) {
    const std::size_t c0 = 8 * c, nm = std::min<std::size_t>(8, n_members - c0);
    ClusterLanes C;
    used = cluster_candidates(ns, x, h, active, c0, nm, c0 / block * block, C, scratch, js, lanes, used);
    ends[c - c_begin] = static_cast<uint32_t>(used);
  }
  return used;
}
#endif

}  // namespace

template <int D>
void NeighbourSearch<D>::build_clusters(std::size_t n_members, std::size_t block) {
  n_clusters_ = 0;
  cl_block_ = block;
#ifdef BLASTSPH_HAVE_AVX512
  if constexpr (D == 3) {
    if (!simd_ || n_members == 0 || block == 0 || block % 8 != 0) return;
    const std::size_t nc = (n_members + 7) / 8;
    const std::size_t nchunks = (nc + kClusterChunk - 1) / kClusterChunk;
    if (cl_j_.size() < nchunks) {
      cl_j_.resize(nchunks);
      cl_lanes_.resize(nchunks);
    }
    cl_ends_.assign(nc, 0);
    const auto nch = static_cast<std::ptrdiff_t>(nchunks);
#pragma omp parallel for schedule(dynamic, 4) if (n_members > kParallelBuild)
    for (std::ptrdiff_t b = 0; b < nch; ++b) {
      static thread_local std::vector<uint32_t> scratch;
      const std::size_t c_begin = static_cast<std::size_t>(b) * kClusterChunk;
      const std::size_t c_end = std::min(nc, c_begin + kClusterChunk);
      cluster_chunk_avx512(*this, xq_->data(), hq_->data(), aq_->data(), c_begin, c_end, n_members, block,
                           cl_j_[static_cast<std::size_t>(b)], cl_lanes_[static_cast<std::size_t>(b)],
                           cl_ends_.data() + c_begin, scratch);
    }
    n_clusters_ = nc;
  }
#endif
}

template <int D>
std::size_t NeighbourSearch<D>::count(std::size_t i) const {
  if (store_) return static_cast<std::size_t>(end(i) - begin(i));
  // after the evaluation the store may be shorter (ghosts dropped) and h
  // moved on: a count for statistics, over the particles still there
  if (i >= n_ || i >= xq_->size() || !(*aq_)[i]) return 0;
  static thread_local std::vector<uint32_t> scratch;
  return query(i, scratch, 0);
}

template <int D>
std::size_t NeighbourSearch<D>::total_pairs() const {
  if (store_) return total_pairs_;
  std::size_t t = 0;
  const auto n = static_cast<std::ptrdiff_t>(n_);
#pragma omp parallel for reduction(+ : t) schedule(dynamic, 512)
  for (std::ptrdiff_t i = 0; i < n; ++i) t += count(static_cast<std::size_t>(i));
  return t;
}

template <int D>
std::size_t NeighbourSearch<D>::bytes() const {
  std::size_t b = ends_.capacity() * sizeof(uint32_t) + block_data_.capacity() * sizeof(void*);
  for (const auto& l : block_lists_) b += l.capacity() * sizeof(uint32_t);
  b += cl_ends_.capacity() * sizeof(uint32_t);
  for (const auto& l : cl_j_) b += l.capacity() * sizeof(uint32_t);
  for (const auto& l : cl_lanes_) b += l.capacity();
  for (const Level& L : levels_)
    b += (L.cell_start.capacity() + L.particles.capacity()) * sizeof(uint32_t) +
         (D * L.xc[0].capacity() + L.hs.capacity()) * sizeof(double);
  return b;
}

template <int D>
std::vector<std::vector<uint32_t>> brute_force_neighbours(const std::vector<Vec<D>>& x,
                                                          const std::vector<double>& h,
                                                          double kappa) {
  const std::size_t n = x.size();
  std::vector<std::vector<uint32_t>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double rc = kappa * 0.5 * (h[i] + h[j]);
      if (pair_distance2<D>(x[i], x[j]) < rc * rc) out[i].push_back(static_cast<uint32_t>(j));
    }
  return out;
}

namespace {
/// Spread the low 21 (3D), 32 (2D) or 63 (1D) bits of v for interleaving.
template <int D>
uint64_t spread_bits(uint64_t v) {
  if constexpr (D == 1) {
    return v;
  } else if constexpr (D == 2) {
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
  } else {
    v &= 0x1fffffULL;
    v = (v | (v << 32)) & 0x1f00000000ffffULL;
    v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
    v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
    v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
    v = (v | (v << 2)) & 0x1249249249249249ULL;
    return v;
  }
}
}  // namespace

template <int D>
uint64_t morton_key(const Vec<D>& x, const Vec<D>& lo, double ext) {
  constexpr int bits = D == 1 ? 62 : (D == 2 ? 31 : 21);
  const double scale = static_cast<double>((1ULL << bits) - 1);
  uint64_t kk = 0;
  for (int k = 0; k < D; ++k) {
    const double u = std::clamp((x[k] - lo[k]) / ext, 0.0, 1.0);
    kk |= spread_bits<D>(static_cast<uint64_t>(u * scale)) << k;
  }
  return kk;
}

template <int D>
std::vector<uint32_t> space_filling_curve_order(const std::vector<Vec<D>>& x,
                                                const std::vector<int32_t>& active) {
  const std::size_t n = x.size();
  std::vector<uint32_t> ids;
  ids.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (active[i]) ids.push_back(static_cast<uint32_t>(i));
  Vec<D> lo, hi;
  std::vector<uint64_t> key(n, std::numeric_limits<uint64_t>::max());
  if (!ids.empty()) {
    bounding_box(x, ids, lo, hi);
    double ext = 0.0;
    for (int k = 0; k < D; ++k) ext = std::max(ext, hi[k] - lo[k]);
    if (ext <= 0.0) ext = 1.0;
    for (uint32_t i : ids) key[i] = morton_key<D>(x[i], lo, ext);
  }
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&key](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  return order;
}

#define BLASTSPH_INSTANTIATE(D)                                                         \
  template class NeighbourSearch<D>;                                                    \
  template std::vector<std::vector<uint32_t>> brute_force_neighbours<D>(                \
      const std::vector<Vec<D>>&, const std::vector<double>&, double);                  \
  template std::vector<uint32_t> space_filling_curve_order<D>(const std::vector<Vec<D>>&, \
                                                              const std::vector<int32_t>&); \
  template uint64_t morton_key<D>(const Vec<D>&, const Vec<D>&, double);
BLASTSPH_INSTANTIATE(1)
BLASTSPH_INSTANTIATE(2)
BLASTSPH_INSTANTIATE(3)
#undef BLASTSPH_INSTANTIATE

}  // namespace blastsph
