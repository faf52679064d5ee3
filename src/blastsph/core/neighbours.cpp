#include "blastsph/core/neighbours.hpp"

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

/// The query of one particle over all levels (NeighbourSearch::query), with
/// the scalar or the AVX-512 row scan; inlined into the two entry points
/// below so that the vector one is compiled for AVX-512 throughout.
template <int D, bool Simd, class Level>
[[gnu::always_inline]] inline std::size_t query_levels(const Level* levels, std::size_t n_levels, const Vec<D>& xi,
                                                       double hi, double kappa, uint32_t self,
                                                       std::vector<uint32_t>& out, std::size_t used) {
  for (std::size_t l = 0; l < n_levels; ++l) {
    const Level& L = levels[l];
    const double R = kappa * 0.5 * (hi + L.h_max);
    int lo[D], up[D];
    bool empty = false;
    for (int k = 0; k < D; ++k) {
      const double a = (xi[k] - R - L.origin[k]) / L.cell;
      const double c = (xi[k] + R - L.origin[k]) / L.cell;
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
#ifdef BLASTSPH_HAVE_AVX512
      if constexpr (Simd)
        used = scan_row_avx512<D>(xi, hi, 0.5 * kappa, self, xc, L.hs.data(), L.particles.data(), s, e, out.data(), used);
      else
#endif
        used = scan_row<D>(xi, hi, 0.5 * kappa, self, xc, L.hs.data(), L.particles.data(), s, e, out.data(), used);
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
  return query_levels<D, true>(levels, n_levels, xi, hi, kappa, self, out, used);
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
  return query_levels<D, false>(levels_.data(), n_levels_, xi, hi, kappa_, self, out, used);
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
