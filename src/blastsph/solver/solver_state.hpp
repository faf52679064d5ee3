#pragma once
/// \file solver_state.hpp
/// What a solver carries from one step to the next besides the particle
/// store: the clock, the counters, the initial invariants and the
/// integrator scratch. A checkpoint holds it (with every particle field) so
/// that a restarted run continues bit-identically (docs/checkpoint.md).
/// Ghosts, neighbour lists and the stage scratch are rebuilt by every rate
/// evaluation and are not part of it.
#include <cstdint>
#include <vector>

#include "blastsph/core/vec.hpp"
#include "blastsph/physics/sym_tensor.hpp"
#include "blastsph/solver/diagnostics.hpp"
#include "blastsph/solver/stage_times.hpp"

namespace blastsph {

template <int D>
struct SolverState {
  double t = 0.0;        ///< simulated time [s]
  double dt_next = 0.0;  ///< the step the next step() takes (before t_stop) [s]
  std::int64_t steps = 0;
  std::uint64_t deactivated = 0, reflected = 0, wall_reflected = 0, axis_crossings = 0;
  double removed_energy = 0.0;  ///< energy carried away by deactivated particles [J]
  double removed_mass = 0.0;    ///< their mass [kg]
  Vec<D> removed_momentum{};    ///< their momentum when they left
  Vec<D> wall_reflection_impulse{};  ///< momentum given by wall reflections
  Conservation<D> initial;      ///< invariants at t = 0 (energy error reference)
  // integrator scratch (state at the start or half of the last step)
  std::vector<Vec<D>> x0, v0;
  std::vector<double> rho0, e0, h0;
  std::vector<physics::Sym3> s0;  ///< solids: deviator at the start (or half) of the step
  std::vector<Vec<D>> wall_acc;   ///< wall accelerations of the last evaluation (sensor)
  StageTimes times;               ///< wall seconds per stage so far
};

}  // namespace blastsph
