#pragma once
/// \file state_checkpoint.hpp
/// The particle store and the solver state in a checkpoint
/// (docs/checkpoint.md): every particle field by its snapshot name under
/// particles/, the order of the extra fields, and the SolverState under
/// solver/. Restoring them into a freshly built run of the same deck makes
/// its next step the one the saved run would have taken.
#include <string>
#include <type_traits>
#include <vector>

#include "blastsph/core/particles.hpp"
#include "blastsph/io/checkpoint.hpp"
#include "blastsph/solver/solver_state.hpp"

namespace blastsph {

template <int D>
void save_particles(Particles<D>& P, io::CheckpointData& c) {
  c.put_int("particles/count", static_cast<std::int64_t>(P.size()));
  std::string names;
  for (const auto& [name, arr] : P.extra) names += name + '\n';
  c.put_text("particles/extra_fields", names);
  P.for_each_field([&](const char* name, FieldRole, auto& arr) {
    using T = typename std::decay_t<decltype(arr)>::value_type;
    const std::string key = std::string("particles/") + name;
    if constexpr (std::is_same_v<T, Vec<D>>) c.put_vecs<D>(key, arr);
    else if constexpr (std::is_same_v<T, double>) c.put(key, arr);
    else c.put(key, std::vector<std::int64_t>(arr.begin(), arr.end()));
  });
}

/// Replaces every field of P (and the list of extra fields) by the
/// checkpoint's. Throws io::CheckpointError.
template <int D>
void load_particles(const io::CheckpointData& c, Particles<D>& P) {
  const std::size_t n = static_cast<std::size_t>(c.integer("particles/count"));
  P.extra.clear();
  const std::string& names = c.text("particles/extra_fields");
  for (std::size_t a = 0, b; a < names.size(); a = b + 1) {
    b = names.find('\n', a);
    if (b == std::string::npos) b = names.size();
    if (b > a) P.extra.emplace_back(names.substr(a, b - a), std::vector<double>{});
  }
  P.for_each_field([&](const char* name, FieldRole, auto& arr) {
    using T = typename std::decay_t<decltype(arr)>::value_type;
    const std::string key = std::string("particles/") + name;
    if constexpr (std::is_same_v<T, Vec<D>>) arr = c.vecs<D>(key);
    else if constexpr (std::is_same_v<T, double>) arr = c.doubles(key);
    else {
      const auto& v = c.ints(key);
      arr.assign(v.begin(), v.end());
    }
    if (arr.size() != n) throw io::CheckpointError("checkpoint: " + key + " does not hold one value per particle");
  });
}

template <int D>
void save_solver_state(const SolverState<D>& s, io::CheckpointData& c) {
  c.put("solver/time", s.t);
  c.put("solver/dt_next", s.dt_next);
  c.put_int("solver/steps", s.steps);
  c.put("solver/counters", std::vector<std::int64_t>{static_cast<std::int64_t>(s.deactivated),
                                                     static_cast<std::int64_t>(s.reflected),
                                                     static_cast<std::int64_t>(s.wall_reflected),
                                                     static_cast<std::int64_t>(s.axis_crossings)});
  std::vector<double> removed = {s.removed_energy, s.removed_mass};
  for (int k = 0; k < D; ++k) removed.push_back(s.removed_momentum[k]);
  for (int k = 0; k < D; ++k) removed.push_back(s.wall_reflection_impulse[k]);
  c.put("solver/removed", std::move(removed));
  const Conservation<D>& i = s.initial;
  std::vector<double> init = {i.mass, i.kinetic, i.internal, i.removed, i.released, i.failed, i.failed_mass,
                              i.removed_mass};
  for (int k = 0; k < D; ++k) init.push_back(i.momentum[k]);
  for (int k = 0; k < D; ++k) init.push_back(i.removed_momentum[k]);
  c.put("solver/initial", std::move(init));
  c.put_int("solver/initial_failed_count", static_cast<std::int64_t>(i.failed_count));
  c.put_vecs<D>("solver/x0", s.x0);
  c.put_vecs<D>("solver/v0", s.v0);
  c.put("solver/rho0", s.rho0);
  c.put("solver/e0", s.e0);
  c.put("solver/h0", s.h0);
  std::vector<double> s0;
  for (const physics::Sym3& t : s.s0)
    for (double v : {t.xx, t.yy, t.zz, t.xy, t.xz, t.yz}) s0.push_back(v);
  c.put("solver/s0", std::move(s0), {s.s0.size(), 6});
  c.put_vecs<D>("solver/wall_acc", s.wall_acc);
  c.put("solver/stage_seconds", std::vector<double>(s.times.seconds.begin(), s.times.seconds.end()));
}

template <int D>
SolverState<D> load_solver_state(const io::CheckpointData& c) {
  SolverState<D> s;
  s.t = c.scalar("solver/time");
  s.dt_next = c.scalar("solver/dt_next");
  s.steps = c.integer("solver/steps");
  const auto& n = c.ints("solver/counters");
  if (n.size() != 4) throw io::CheckpointError("checkpoint: solver/counters has the wrong length");
  s.deactivated = static_cast<std::uint64_t>(n[0]);
  s.reflected = static_cast<std::uint64_t>(n[1]);
  s.wall_reflected = static_cast<std::uint64_t>(n[2]);
  s.axis_crossings = static_cast<std::uint64_t>(n[3]);
  const auto& removed = c.doubles("solver/removed");
  if (removed.size() != 2 + 2 * D) throw io::CheckpointError("checkpoint: solver/removed has the wrong length");
  s.removed_energy = removed[0];
  s.removed_mass = removed[1];
  for (int k = 0; k < D; ++k) s.removed_momentum[k] = removed[static_cast<std::size_t>(2 + k)];
  for (int k = 0; k < D; ++k) s.wall_reflection_impulse[k] = removed[static_cast<std::size_t>(2 + D + k)];
  const auto& init = c.doubles("solver/initial");
  if (init.size() != 8 + 2 * D) throw io::CheckpointError("checkpoint: solver/initial has the wrong length");
  Conservation<D>& i = s.initial;
  i.mass = init[0], i.kinetic = init[1], i.internal = init[2], i.removed = init[3], i.released = init[4];
  i.failed = init[5], i.failed_mass = init[6], i.removed_mass = init[7];
  for (int k = 0; k < D; ++k) i.momentum[k] = init[static_cast<std::size_t>(8 + k)];
  for (int k = 0; k < D; ++k) i.removed_momentum[k] = init[static_cast<std::size_t>(8 + D + k)];
  i.failed_count = static_cast<std::size_t>(c.integer("solver/initial_failed_count"));
  s.x0 = c.vecs<D>("solver/x0");
  s.v0 = c.vecs<D>("solver/v0");
  s.rho0 = c.doubles("solver/rho0");
  s.e0 = c.doubles("solver/e0");
  s.h0 = c.doubles("solver/h0");
  const auto& s0 = c.doubles("solver/s0");
  if (s0.size() % 6 != 0) throw io::CheckpointError("checkpoint: solver/s0 is not an array of tensors");
  for (std::size_t k = 0; k < s0.size(); k += 6)
    s.s0.push_back({s0[k], s0[k + 1], s0[k + 2], s0[k + 3], s0[k + 4], s0[k + 5]});
  s.wall_acc = c.vecs<D>("solver/wall_acc");
  const auto& st = c.doubles("solver/stage_seconds");
  for (std::size_t k = 0; k < st.size() && k < s.times.seconds.size(); ++k) s.times.seconds[k] = st[k];
  return s;
}

}  // namespace blastsph
