#pragma once
/// \file diagnostics.hpp
/// Conservation diagnostics (docs/theory/sph.md 12) and the failure record of
/// the guards.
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
  Conservation<D> s;
  for (std::size_t i = 0; i < P.size(); ++i) {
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
  return s;
}

/// Why a run stopped early.
struct Failure {
  bool failed = false;
  std::string reason;     ///< one line: what, which particle, where
  long particle_id = -1;
};

}  // namespace blastsph
