#pragma once
/// \file solver_interface.hpp
/// What the run driver and the tests see of a solver, independent of the
/// kernel template parameter; `make_solver` resolves the runtime kernel choice
/// once at set-up.
#include <cstdint>
#include <memory>
#include <vector>

#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/solver/config.hpp"
#include "blastsph/solver/diagnostics.hpp"
#include "blastsph/solver/solver_state.hpp"
#include "blastsph/solver/stage_times.hpp"

namespace blastsph {

template <int D>
class SolverInterface {
 public:
  virtual ~SolverInterface() = default;
  virtual void initialise() = 0;
  virtual bool step() = 0;
  virtual void set_stop_time(double t_stop) = 0;
  virtual double time() const = 0;
  virtual double dt() const = 0;
  virtual std::int64_t steps() const = 0;
  virtual bool finished() const = 0;
  virtual const Failure& failure() const = 0;
  virtual const Conservation<D>& initial() const = 0;
  virtual Conservation<D> conservation() const = 0;
  virtual double energy_error() const = 0;
  virtual std::size_t deactivated() const = 0;
  /// Real particles put back across a symmetry plane (should stay 0).
  virtual std::size_t reflected() const = 0;
  /// Real particles put back across the rigid wall (docs/theory/sensor.md 2).
  virtual std::size_t wall_reflected() const { return 0; }
  /// Momentum the wall gave the particles it put back (docs/theory/sensor.md 3).
  virtual Vec<D> wall_reflection_impulse() const { return Vec<D>{}; }
  /// RZ: real particles that crossed the axis (r < 0) and were put back
  /// (should stay 0); always 0 in other geometries.
  virtual std::size_t axis_crossings() const { return 0; }
  virtual std::size_t active_count() const = 0;
  /// MPI (docs/parallel.md): this rank's halo size after the last rate
  /// evaluation, the load imbalance (max / mean - 1) and the number of
  /// rebalances so far; zeros on one rank.
  struct DomainStats {
    std::size_t halo = 0;
    double imbalance = 0.0;
    int rebalances = 0;
  };
  virtual DomainStats domain_stats() const { return {}; }
  virtual const NeighbourSearch<D>& neighbours() const = 0;
  virtual const StageTimes& stage_times() const = 0;
  virtual const NumericsConfig& config() const = 0;
  /// Per real particle, the acceleration the ghosts of the rigid wall gave it
  /// in the last rate evaluation (the state at time()); null without a wall
  /// (docs/theory/sensor.md 2).
  virtual const std::vector<Vec<D>>* wall_accelerations() const { return nullptr; }
  /// The state a checkpoint holds besides the particles (docs/checkpoint.md).
  virtual SolverState<D> state() const = 0;
  /// Continue from `s` (after the particles were restored) instead of
  /// initialise(): the next step() is the one the saved run would have taken.
  virtual void restore(const SolverState<D>& s) = 0;
};

/// Build the solver for geometry G ("1d", "2d", "3d", "rz") with the deck's kernel.
template <class G>
std::unique_ptr<SolverInterface<G::dim>> make_solver(Particles<G::dim>& particles,
                                                     std::vector<Material> materials,
                                                     NumericsConfig cfg, Vec<G::dim> box_lo,
                                                     Vec<G::dim> box_hi);

}  // namespace blastsph
