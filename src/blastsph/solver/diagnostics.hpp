#pragma once
/// \file diagnostics.hpp
/// Conservation diagnostics (docs/theory/sph.md 12) and the failure record of
/// the guards.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "blastsph/core/particles.hpp"

namespace blastsph {

template <int D>
struct Conservation {
  double mass = 0.0;
  Vec<D> momentum{};
  double kinetic = 0.0;
  double internal = 0.0;
  double removed = 0.0;   ///< energy carried away by deactivated particles
  double removed_mass = 0.0;   ///< mass of the deactivated particles (not in `mass`)
  Vec<D> removed_momentum{};   ///< their momentum when they left (not in `momentum`)
  double released = 0.0;  ///< chemical energy released by the burn (part of internal)
  /// Eroded solid particles (docs/theory/solids.md 9), still in the domain:
  /// their kinetic plus internal energy (not in `kinetic`, `internal`), mass
  /// and count. Their mass and momentum are in `mass` and `momentum`.
  double failed = 0.0;
  double failed_mass = 0.0;
  std::size_t failed_count = 0;
  double total() const { return kinetic + internal + removed + failed; }
};

/// Sum over active particles (mass-weighted energies). `failed` (may be
/// null): the per-particle failed flag of a solid run; a failed particle's
/// energy goes to the `failed` term.
template <int D>
Conservation<D> measure(const Particles<D>& P, const std::vector<double>* failed = nullptr) {
  // partial sums over fixed chunks of particles (on the threads), then added
  // in chunk order: the same sums on any number of threads (energy.csv does
  // not depend on it)
  constexpr std::size_t chunk = 4096;
  const std::size_t n = P.size(), nc = (n + chunk - 1) / chunk;
  std::vector<Conservation<D>> part(nc);
  const auto ncs = static_cast<std::ptrdiff_t>(nc);
#pragma omp parallel for schedule(static) if (n > 2 * chunk)
  for (std::ptrdiff_t c = 0; c < ncs; ++c) {
    Conservation<D>& s = part[static_cast<std::size_t>(c)];
    const std::size_t i1 = std::min(n, (static_cast<std::size_t>(c) + 1) * chunk);
    for (std::size_t i = static_cast<std::size_t>(c) * chunk; i < i1; ++i) {
      if (!P.active[i]) continue;
      s.mass += P.m[i];
      s.momentum += P.m[i] * P.v[i];
      const double ek = 0.5 * P.m[i] * norm2(P.v[i]), ei = P.m[i] * P.e[i];
      if (failed && (*failed)[i] != 0.0) {
        s.failed += ek + ei;
        s.failed_mass += P.m[i];
        ++s.failed_count;
        continue;
      }
      s.kinetic += ek;
      s.internal += ei;
    }
  }
  Conservation<D> s;
  for (const Conservation<D>& p : part) {
    s.mass += p.mass;
    s.momentum += p.momentum;
    s.kinetic += p.kinetic;
    s.internal += p.internal;
    s.failed += p.failed;
    s.failed_mass += p.failed_mass;
    s.failed_count += p.failed_count;
  }
  return s;
}

/// Why a run stopped early.
struct Failure {
  bool failed = false;
  std::string reason;     ///< one line: what, which particle, where
  long particle_id = -1;
};

}  // namespace blastsph
