#pragma once
/// \file neighbours.hpp
/// Neighbour search for per-particle smoothing lengths: a hierarchy of
/// cell-linked lists. Particles are binned into levels by h (a factor 2 in h
/// per level); each level has its own uniform grid with cells of size
/// kappa * h_max(level) / 2. A query of particle i visits, in every level, the
/// cells within kappa * (h_i + h_max(level)) / 2, so a 100x spread of h costs
/// a handful of levels instead of one grid sized by the largest h.
/// Pair criterion (symmetric, so i in list(j) <=> j in list(i)):
///   |x_i - x_j| < kappa * h_ij,  h_ij = (h_i + h_j) / 2.
/// The lists are stored per block of kBlock consecutive particles: the block
/// that the query filled is kept as it is (no copy into one global array,
/// which needed the lists twice at the peak, docs/performance.md). Within a
/// block the lists are contiguous, CSR-like, with per-particle local ends.
/// Their order depends only on positions, never on the number of threads, so
/// results are reproducible.
/// Without stored lists (build(..., false), for a step with one pair pass)
/// only the grids are built, and neighbours(i, scratch) runs the same query
/// for i into the caller's scratch: the same neighbours in the same order, so
/// the same results, without ~4 bytes per pair of memory
/// (docs/performance.md).
#include <cstdint>
#include <vector>

#include "blastsph/core/vec.hpp"

namespace blastsph {

template <int D>
class NeighbourSearch {
 public:
  NeighbourSearch() = default;
  // block_data_ points into block_lists_: a copy re-points it at its own lists
  NeighbourSearch(const NeighbourSearch& o) { *this = o; }
  NeighbourSearch& operator=(const NeighbourSearch& o) {
    if (this == &o) return *this;
    levels_ = o.levels_; n_levels_ = o.n_levels_; members_ = o.members_; level_of_ = o.level_of_;
    ends_ = o.ends_; total_pairs_ = o.total_pairs_; block_lists_ = o.block_lists_;
    n_ = o.n_; store_ = o.store_; simd_ = o.simd_; xq_ = o.xq_; hq_ = o.hq_; aq_ = o.aq_; kappa_ = o.kappa_;
    cl_j_ = o.cl_j_; cl_lanes_ = o.cl_lanes_; cl_ends_ = o.cl_ends_; n_clusters_ = o.n_clusters_; cl_block_ = o.cl_block_;
    block_data_.resize(o.block_data_.size());
    for (std::size_t b = 0; b < block_data_.size(); ++b) block_data_[b] = block_lists_[b].data();
    return *this;
  }
  NeighbourSearch(NeighbourSearch&&) noexcept = default;  // vector moves keep their buffers
  NeighbourSearch& operator=(NeighbourSearch&&) noexcept = default;

  /// Build the neighbour lists of all active particles (inactive ones get
  /// empty lists and appear in no list); with store_lists = false only the
  /// grids. x, h and active must stay as they are (same vectors, same
  /// values) while the neighbours are used.
  void build(const std::vector<Vec<D>>& x, const std::vector<double>& h,
             const std::vector<int32_t>& active, double kappa, bool store_lists = true);

  /// The neighbours of i as a range: its stored list, or a fresh query
  /// written into `scratch` (one per thread) when the lists are not stored.
  struct Range {
    const uint32_t* first;
    const uint32_t* last;
    const uint32_t* begin() const { return first; }
    const uint32_t* end() const { return last; }
  };
  Range neighbours(std::size_t i, std::vector<uint32_t>& scratch) const {
    if (store_) return {begin(i), end(i)};
    if (!(*aq_)[i]) return {nullptr, nullptr};
    const std::size_t n = query(i, scratch, 0);
    return {scratch.data(), scratch.data() + n};
  }
  bool stored() const { return store_; }
  /// The support factor of the last build (neighbours: r < kappa (h_i + h_j) / 2).
  double kappa() const { return kappa_; }
  /// Candidates for all particles inside the box [lo, hi] whose h is at most
  /// h_max: every active particle j with dist(x_j, box) < kappa (h_max +
  /// h_j) / 2 (a superset of the union of their lists, which the caller
  /// tests pair by pair), written to out[0, ...); returns their number.
  /// One query for a cluster of particles instead of one per particle
  /// (solver/cluster_pairs_avx512.hpp).
  std::size_t query_box(const Vec<D>& lo, const Vec<D>& hi, double h_max, std::vector<uint32_t>& out) const;

  /// Cluster lists (3D with the AVX-512 loops only; otherwise none): for
  /// each cluster of eight consecutive particles [8c, 8c + 8) of the first
  /// n_members, the particles in any member's list, with one bit per member
  /// whose list holds it (docs/performance.md, "Cluster pairs"). Built from
  /// the last build()'s inputs; a later build() drops them. The benchmark's
  /// stored-list mode uses them, so that the rates stage is the cluster
  /// pair loop alone (NumericsConfig::keep_neighbour_lists).
  /// Without the pairs that a force loop over blocks of `block` particles
  /// evaluates from the other side: j in [i0, 8c] (i0 = the start of the
  /// cluster's block) is left out.
  void build_clusters(std::size_t n_members, std::size_t block);
  bool has_clusters() const { return n_clusters_ > 0; }
  /// The block size the cluster lists were built for (0: none).
  std::size_t cluster_block() const { return n_clusters_ > 0 ? cl_block_ : 0; }
  struct ClusterList {
    const uint32_t* j;
    const uint8_t* lanes;
    std::size_t n;
  };
  ClusterList cluster(std::size_t c) const {
    const std::size_t k = c / kClusterChunk, first = (c % kClusterChunk) ? cl_ends_[c - 1] : 0u;
    return {cl_j_[k].data() + first, cl_lanes_[k].data() + first, cl_ends_[c] - first};
  }
  /// Clusters per storage chunk.
  static constexpr std::size_t kClusterChunk = 64;

  /// Particles per storage block (a power of two).
  static constexpr std::size_t kBlockBits = 9, kBlock = std::size_t{1} << kBlockBits;

  std::size_t size() const { return n_; }
  /// Stored lists only: the neighbours of i, [begin(i), end(i)) inside the
  /// list of i's block.
  const uint32_t* begin(std::size_t i) const {
    return block_data_[i >> kBlockBits] + ((i & (kBlock - 1)) ? ends_[i - 1] : 0u);
  }
  const uint32_t* end(std::size_t i) const { return block_data_[i >> kBlockBits] + ends_[i]; }
  /// Without stored lists these two run the query (statistics, not stages).
  std::size_t count(std::size_t i) const;
  std::size_t total_pairs() const;
  /// Number of levels used in the last build (diagnostic).
  int levels() const { return static_cast<int>(n_levels_); }
  /// Bytes held by the lists and grids.
  std::size_t bytes() const;

 private:
  /// One level of the hierarchy: a uniform grid over the particles of one
  /// range of h, the particles sorted by cell (neighbours.cpp).
  struct Level {
    double h_max = 0.0;
    double cell = 0.0;
    Vec<D> origin{};
    int dims[D] = {};
    std::vector<uint32_t> cell_start;  // size ncells + 1
    std::vector<uint32_t> particles;   // sorted by cell
    std::vector<double> xc[D];         // coordinate k of the particles in cell order (contiguous reads)
    std::vector<double> hs;            // h in cell order
  };
  std::vector<Level> levels_;  // pool; the first n_levels_ are in use
  std::size_t n_levels_ = 0;
  std::vector<std::vector<uint32_t>> members_;  // scratch: particles per level
  std::vector<uint8_t> level_of_;  // scratch: level of each particle (255: inactive)
  std::vector<uint32_t> ends_;  // per particle: end of its list, local to its block
  std::size_t total_pairs_ = 0;
  // the lists of each block, kept between builds so that their memory is
  // reused instead of being allocated (and page-faulted) again every step
  std::vector<std::vector<uint32_t>> block_lists_;
  std::vector<const uint32_t*> block_data_;  // block_lists_[b].data()
  // the inputs of the last build, for the queries without stored lists
  std::size_t n_ = 0;
  bool store_ = true;
  const std::vector<Vec<D>>* xq_ = nullptr;
  const std::vector<double>* hq_ = nullptr;
  const std::vector<int32_t>* aq_ = nullptr;
  double kappa_ = 0.0;
  bool simd_ = false;  // the AVX-512 row scan (core/simd.hpp), decided at build
  // cluster lists (build_clusters): per chunk of kClusterChunk clusters the
  // candidates and their lane bits, per cluster the end in its chunk
  std::vector<std::vector<uint32_t>> cl_j_;
  std::vector<std::vector<uint8_t>> cl_lanes_;
  std::vector<uint32_t> cl_ends_;
  std::size_t n_clusters_ = 0;
  std::size_t cl_block_ = 0;
  /// Append the neighbours of active particle i to out[used, ...); returns the new end.
  std::size_t query(std::size_t i, std::vector<uint32_t>& out, std::size_t used) const;
};

/// Brute-force reference with the same criterion (tests only): sorted lists.
template <int D>
std::vector<std::vector<uint32_t>> brute_force_neighbours(const std::vector<Vec<D>>& x,
                                                          const std::vector<double>& h,
                                                          double kappa);

/// Morton (Z-order) key of x in the cube [lo, lo + ext]^D (coordinates
/// outside it are clamped to its faces): 62 bits in 1D, 31 per axis in 2D,
/// 21 in 3D. The curve of space_filling_curve_order and of the MPI
/// partition (parallel/domain.hpp).
template <int D>
uint64_t morton_key(const Vec<D>& x, const Vec<D>& lo, double ext);

/// Space-filling-curve order (Morton / Z-order over the bounding box of the
/// active particles; inactive particles go last). Returns the permutation
/// order[k] = old index of the particle placed at k.
template <int D>
std::vector<uint32_t> space_filling_curve_order(const std::vector<Vec<D>>& x,
                                                const std::vector<int32_t>& active);

}  // namespace blastsph
