#pragma once
/// \file domain.hpp
/// MPI domain decomposition (docs/parallel.md). Each rank owns the particles
/// whose Morton key (over a box fixed between rebalances) lies in its range of
/// the space-filling curve; the ranges split the active particles into equal
/// counts and are recomputed when the most loaded rank holds more than 10 %
/// above the mean. Before each neighbour build every rank receives, as halo,
/// copies of the other ranks' particles that can pair with one of its own:
/// particle j of rank s goes to rank r when its distance to the bounding box
/// of r's particles is below kappa (h_j + h_max,r) / 2, which bounds the pair
/// reach kappa (h_i + h_j) / 2 of every i of r. Correctness therefore does
/// not depend on where the particles are; migration (at the reorder steps)
/// only keeps each rank's box small. Halo particles take part in the sums of
/// the owned ones and are removed with the ghosts after the evaluation.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/parallel/comm.hpp"
#include "blastsph/parallel/particle_pack.hpp"

namespace blastsph::par {

template <int D>
class Domain {
 public:
  /// Imbalance (max / mean - 1 of the active counts) that triggers new ranges.
  static constexpr double kRebalance = 0.10;

  /// Keep this rank's share of a store every rank holds whole (the initial
  /// state, built identically from the deck on every rank).
  void take_share(Particles<D>& P) {
    if (!comm::parallel()) return;
    rebalance(P, true);
    std::vector<uint32_t> keep;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (owner_of(P, i, /*replicated=*/true) == comm::rank()) keep.push_back(static_cast<uint32_t>(i));
    P.permute(keep);
    P.resize(keep.size());
    measure_imbalance(P);
  }

  /// Send every particle to the rank that owns its key; new ranges first
  /// when the load is more than kRebalance out of balance.
  void migrate(Particles<D>& P) {
    if (!comm::parallel()) return;
    if (imbalance_ > kRebalance) rebalance(P, false);
    const int R = comm::size(), me = comm::rank();
    std::vector<std::vector<uint32_t>> go(static_cast<std::size_t>(R));
    std::vector<uint32_t> keep;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const int r = owner_of(P, i, false);
      (r == me ? keep : go[static_cast<std::size_t>(r)]).push_back(static_cast<uint32_t>(i));
    }
    std::vector<std::vector<char>> send(static_cast<std::size_t>(R));
    for (int r = 0; r < R; ++r)
      if (r != me) pack(P, go[static_cast<std::size_t>(r)], send[static_cast<std::size_t>(r)]);
    const auto recv = comm::alltoallv(send);
    P.permute(keep);
    P.resize(keep.size());
    const std::size_t b = particle_bytes(P);
    for (int s = 0; s < R; ++s)
      if (s != me) unpack_append(P, recv[static_cast<std::size_t>(s)].data(), recv[static_cast<std::size_t>(s)].size() / b);
    migrated_ += static_cast<std::size_t>(P.size() - keep.size());
    measure_imbalance(P);
  }

  /// Append the halo of P[0, P.size()) (the owned particles) to P.
  void exchange_halo(Particles<D>& P, double kappa) {
    halo_begin_ = P.size();
    halo_count_ = 0;
    if (!comm::parallel()) return;
    const int R = comm::size(), me = comm::rank();
    // this rank's box and largest h: lo[D], hi[D], h_max
    constexpr std::size_t W = 2 * D + 1;
    double mine[W];
    for (int k = 0; k < D; ++k) mine[k] = std::numeric_limits<double>::infinity(), mine[D + k] = -mine[k];
    mine[2 * D] = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!P.active[i]) continue;
      for (int k = 0; k < D; ++k) mine[k] = std::min(mine[k], P.x[i][k]), mine[D + k] = std::max(mine[D + k], P.x[i][k]);
      mine[2 * D] = std::max(mine[2 * D], P.h[i]);
    }
    const std::vector<char> all = comm::allgather(mine, sizeof mine);
    const double* box = reinterpret_cast<const double*>(all.data());
    send_.assign(static_cast<std::size_t>(R), {});
    for (int r = 0; r < R; ++r) {
      const double* b = box + W * static_cast<std::size_t>(r);
      if (r == me || !(b[2 * D] > 0.0)) continue;  // an empty rank needs no halo
      auto& list = send_[static_cast<std::size_t>(r)];
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (!P.active[i]) continue;
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) {
          const double out = std::max({0.0, b[k] - P.x[i][k], P.x[i][k] - b[D + k]});
          d2 += out * out;
        }
        const double reach = kappa * 0.5 * (P.h[i] + b[2 * D]);
        if (d2 < reach * reach) list.push_back(static_cast<uint32_t>(i));
      }
    }
    std::vector<std::vector<char>> send(static_cast<std::size_t>(R));
    for (int r = 0; r < R; ++r) pack(P, send_[static_cast<std::size_t>(r)], send[static_cast<std::size_t>(r)]);
    const auto recv = comm::alltoallv(send);
    const std::size_t b = particle_bytes(P);
    recv_.assign(static_cast<std::size_t>(R), 0);
    for (int s = 0; s < R; ++s) {
      const auto& buf = recv[static_cast<std::size_t>(s)];
      recv_[static_cast<std::size_t>(s)] = buf.size() / b;
      unpack_append(P, buf.data(), buf.size() / b);
    }
    halo_count_ = P.size() - halo_begin_;
  }

  /// Send the owners' current values of one scalar field to the halo of the
  /// last exchange (the summation density, computed after the exchange).
  void refresh_halo(Particles<D>& P, std::vector<double> Particles<D>::*field) { refresh_halo_values(P.*field, 1); }

  /// The same for a per-particle array of `stride` values per particle
  /// (particle k at f[k * stride, (k + 1) * stride)), e.g. the Riemann pairs'
  /// gradients (solver/stage_gradients.hpp).
  void refresh_halo_values(std::vector<double>& f, std::size_t stride) {
    if (!comm::parallel()) return;
    const int R = comm::size();
    const std::size_t bytes = stride * sizeof(double);
    std::vector<std::vector<char>> send(static_cast<std::size_t>(R));
    for (int r = 0; r < R; ++r) {
      const auto& list = send_[static_cast<std::size_t>(r)];
      auto& buf = send[static_cast<std::size_t>(r)];
      buf.resize(list.size() * bytes);
      for (std::size_t k = 0; k < list.size(); ++k) std::memcpy(buf.data() + k * bytes, &f[list[k] * stride], bytes);
    }
    const auto recv = comm::alltoallv(send);
    std::size_t at = halo_begin_;
    for (int s = 0; s < R; ++s) {
      const auto& buf = recv[static_cast<std::size_t>(s)];
      const std::size_t n = buf.size() / bytes;
      if (n != recv_[static_cast<std::size_t>(s)]) throw std::runtime_error("halo refresh out of step with the exchange");
      std::memcpy(&f[at * stride], buf.data(), buf.size());
      at += n;
    }
  }

  std::size_t halo_begin() const { return halo_begin_; }
  std::size_t halo_count() const { return halo_count_; }
  /// max / mean - 1 of the active particles per rank after the last migration.
  double imbalance() const { return imbalance_; }
  int rebalances() const { return rebalances_; }
  /// Particles received by migration on this rank so far.
  std::size_t migrated() const { return migrated_; }

 private:
  uint64_t key(const Vec<D>& x) const { return morton_key<D>(x, lo_, ext_); }
  int owner_of(const Particles<D>& P, std::size_t i, bool replicated) const {
    // inactive particles stay where they are (they take part in nothing);
    // in a replicated store they are dealt out by id
    if (!P.active[i]) return replicated ? static_cast<int>(static_cast<std::size_t>(P.id[i]) % static_cast<std::size_t>(comm::size())) : comm::rank();
    const uint64_t k = key(P.x[i]);
    return static_cast<int>(std::upper_bound(split_.begin(), split_.end(), k) - split_.begin());
  }
  /// New key box and ranges from the active particles of all ranks (of this
  /// rank alone when every rank holds the whole store).
  void rebalance(const Particles<D>& P, bool replicated) {
    double b[2 * D];
    for (int k = 0; k < D; ++k) b[k] = std::numeric_limits<double>::infinity(), b[D + k] = b[k];
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.active[i])
        for (int k = 0; k < D; ++k) b[k] = std::min(b[k], P.x[i][k]), b[D + k] = std::min(b[D + k], -P.x[i][k]);
    if (!replicated) comm::min(b, 2 * D);
    ext_ = 0.0;
    for (int k = 0; k < D; ++k) {
      lo_[k] = std::isfinite(b[k]) ? b[k] : 0.0;
      ext_ = std::max(ext_, std::isfinite(b[D + k]) ? -b[D + k] - lo_[k] : 0.0);
    }
    if (!(ext_ > 0.0)) ext_ = 1.0;
    std::vector<uint64_t> keys;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.active[i]) keys.push_back(key(P.x[i]));
    if (!replicated) {
      std::vector<char> mine(keys.size() * sizeof(uint64_t));
      if (!keys.empty()) std::memcpy(mine.data(), keys.data(), mine.size());
      const std::vector<char> all = comm::allgatherv(mine);
      keys.resize(all.size() / sizeof(uint64_t));
      if (!keys.empty()) std::memcpy(keys.data(), all.data(), all.size());
    }
    std::sort(keys.begin(), keys.end());
    const std::size_t R = static_cast<std::size_t>(comm::size());
    split_.assign(R - 1, std::numeric_limits<uint64_t>::max());
    for (std::size_t r = 1; r < R; ++r)
      if (!keys.empty()) split_[r - 1] = keys[std::min(keys.size() - 1, r * keys.size() / R)];
    ++rebalances_;
  }
  void measure_imbalance(const Particles<D>& P) {
    const double n = static_cast<double>(std::count(P.active.begin(), P.active.end(), 1));
    const double total = comm::sum(n), most = comm::max(n);
    const double mean = total / comm::size();
    imbalance_ = mean > 0.0 ? most / mean - 1.0 : 0.0;
  }

  Vec<D> lo_{};
  double ext_ = 1.0;
  std::vector<uint64_t> split_;  // rank r owns keys in [split_[r-1], split_[r])
  std::vector<std::vector<uint32_t>> send_;  // last halo: what went to each rank
  std::vector<std::size_t> recv_;            // and how many came from each
  std::size_t halo_begin_ = 0, halo_count_ = 0;
  double imbalance_ = 0.0;
  int rebalances_ = 0;
  std::size_t migrated_ = 0;
};

/// Every rank's particles on `root_rank`, ordered by id, into `out` (left
/// empty elsewhere); with one rank a copy.
template <int D>
void gather_particles(Particles<D>& local, Particles<D>& out, int root_rank = 0) {
  out = empty_like(local);
  std::vector<uint32_t> all(local.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint32_t>(i);
  std::vector<char> buf;
  pack(local, all, buf);
  std::vector<std::size_t> counts;
  const std::vector<char> got = comm::gatherv(buf, root_rank, &counts);
  if (comm::rank() != root_rank) return;
  unpack_blocks(out, got, counts);
  sort_by_id(out);
}

}  // namespace blastsph::par
