#pragma once
/// \file snapshot.hpp
/// Particle snapshots: the requested fields of the particle store, by the
/// names of Particles::for_each_field, written as one VTU file.
#include <filesystem>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "blastsph/core/particles.hpp"
#include "blastsph/io/vtu.hpp"

namespace blastsph::io {

/// Names a deck may list in [output].fields for this store.
template <int D>
std::vector<std::string> snapshot_field_names(Particles<D>& P) {
  std::vector<std::string> names;
  P.for_each_field([&](const char* name, FieldRole, auto&) {
    if (std::string(name) != "position") names.emplace_back(name);
  });
  return names;
}

/// The arrays of a snapshot: the fields named in `fields` (unknown names are
/// ignored: they are validated against snapshot_field_names when the deck is
/// read) and always the `active` flag, so deactivated particles can be
/// filtered. They point into P.
template <int D>
void snapshot_arrays(Particles<D>& P, const std::vector<std::string>& fields, std::vector<VtuField>& real,
                     std::vector<VtuIntField>& ints) {
  std::set<std::string> want(fields.begin(), fields.end());
  want.insert("active");
  P.for_each_field([&](const char* name, FieldRole, auto& arr) {
    if (!want.count(name)) return;
    using T = typename std::decay_t<decltype(arr)>::value_type;
    if constexpr (std::is_same_v<T, double>) {
      real.push_back({name, 1, arr.data(), false});
    } else if constexpr (std::is_same_v<T, int32_t>) {
      ints.push_back({name, arr.data()});
    } else {
      real.push_back({name, D, reinterpret_cast<const double*>(arr.data()), true});
    }
  });
}

/// Write one VTU file of P (a whole run's particles, or one rank's piece).
template <int D>
void write_snapshot(const std::filesystem::path& file, Particles<D>& P,
                    const std::vector<std::string>& fields, double time) {
  std::vector<VtuField> real;
  std::vector<VtuIntField> ints;
  snapshot_arrays(P, fields, real, ints);
  write_vtu(file, P.size(), D, reinterpret_cast<const double*>(P.x.data()), real, ints, time);
}

/// The .pvtu of an MPI run's pieces (io/vtu.hpp write_pvtu), arrays as
/// write_snapshot writes them.
template <int D>
void write_snapshot_set(const std::filesystem::path& file, Particles<D>& P, const std::vector<std::string>& fields,
                        const std::vector<std::string>& pieces) {
  std::vector<VtuField> real;
  std::vector<VtuIntField> ints;
  snapshot_arrays(P, fields, real, ints);
  write_pvtu(file, pieces, real, ints);
}

}  // namespace blastsph::io
