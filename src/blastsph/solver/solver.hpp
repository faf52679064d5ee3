#pragma once
/// \file solver.hpp
/// The step loop. A step reads like the algorithm: reorder (periodically),
/// kick-drift (or predict), boundaries, neighbours, density, EOS, rates,
/// kick (or correct), Shepard (periodically), guards. Each stage is timed.
/// Geometry G and kernel K are template parameters; runtime options are
/// resolved before the loop.
#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "blastsph/core/geometry.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/particles.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/parallel/domain.hpp"
#include "blastsph/solver/config.hpp"
#include "blastsph/solver/diagnostics.hpp"
#include "blastsph/solver/solver_interface.hpp"
#include "blastsph/solver/stage_gradients.hpp"
#include "blastsph/solver/stage_solid.hpp"

namespace blastsph {

template <class G, class K>
class Solver final : public SolverInterface<G::dim> {
 public:
  static constexpr int D = G::dim;
  using V = Vec<D>;

  /// `box_lo`/`box_hi`: domain box; particles leaving it are deactivated.
  Solver(Particles<D>& particles, std::vector<Material> materials, NumericsConfig cfg, V box_lo,
         V box_hi);

  /// Rates and the first time step at t = 0; records the initial invariants.
  void initialise() override;
  /// Advance one step. Returns false when a guard fired; the particles are
  /// then restored to the last good state and failure() says why.
  bool step() override;
  /// The next step will not go past t_stop (used to land on output times).
  void set_stop_time(double t_stop) override { t_stop_ = t_stop; }

  double time() const override { return t_; }
  double dt() const override { return dt_next_; }
  std::int64_t steps() const override { return steps_; }
  bool finished() const override { return t_ >= cfg_.t_end * (1.0 - 1e-12); }
  const Failure& failure() const override { return failure_; }
  const Conservation<D>& initial() const override { return initial_; }
  Conservation<D> conservation() const override;
  /// (E(t) + E_removed - E(0)) / |E(0)|.
  double energy_error() const override;
  // counters summed over the ranks (docs/parallel.md)
  std::size_t deactivated() const override { return ranks_sum(deactivated_); }
  std::size_t reflected() const override { return ranks_sum(reflected_); }
  std::size_t wall_reflected() const override { return ranks_sum(wall_reflected_); }
  V wall_reflection_impulse() const override { return wall_reflection_impulse_; }
  std::size_t axis_crossings() const override { return ranks_sum(axis_crossings_); }
  const NeighbourSearch<D>& neighbours() const override { return ns_; }
  const StageTimes& stage_times() const override { return times_; }
  const std::vector<Material>& materials() const { return mats_; }
  const NumericsConfig& config() const override { return cfg_; }
  std::size_t active_count() const override;
  const std::vector<V>* wall_accelerations() const override {
    return cfg_.walls.empty() ? nullptr : &wall_acc_;
  }
  typename SolverInterface<D>::DomainStats domain_stats() const override {
    return {domain_.halo_count(), domain_.imbalance(), domain_.rebalances()};
  }
  SolverState<D> state() const override;
  void restore(const SolverState<D>& s) override;

 private:
  void evaluate_rates(double t);  // ghosts, neighbours, density, EOS, rates at time t
  void open_neighbourhood();  // halo of the other ranks (MPI), then the ghosts
  void add_ghosts();
  static std::size_t ranks_sum(std::size_t v) {
    return static_cast<std::size_t>(comm::sum(static_cast<std::int64_t>(v)));
  }
  void share_failure(bool mine);  // MPI: the failure record of the rank that has it
  void drop_ghosts();
  bool store_lists() const;  // whether the neighbour search keeps its lists
  double compute_dt() const;
  void deactivate_outside(bool book_step_start);
  bool check_state(double dt_used);
  void step_leapfrog(double dt);
  void step_predictor_corrector(double dt);
  void apply_density_h();
  void clamp_h();
  void reflect_all();  // symmetry planes, and in RZ the axis r = 0
  bool axis_ghosts() const;
  void eos(double t);  // EOS stage, and the longitudinal sound speed of solids

  template <class F>
  double timed(int stage, F&& f);

  Particles<D>& P_;
  std::vector<Material> mats_;
  NumericsConfig cfg_;
  V box_lo_, box_hi_;
  NeighbourSearch<D> ns_;
  Particles<D> backup_;
  // integrator scratch: state at the start of the step
  std::vector<V> v0_, x0_;
  std::vector<double> rho0_, e0_, h0_;
  double t_ = 0.0, dt_next_ = 0.0, t_stop_ = 0.0;
  std::int64_t steps_ = 0;
  std::size_t deactivated_ = 0;
  std::size_t reflected_ = 0;
  std::size_t wall_reflected_ = 0;
  std::size_t axis_crossings_ = 0;
  std::size_t n_real_ = 0;       // owned particles: P_[0, n_real_)
  std::size_t ghost_begin_ = 0;  // mirror ghosts from here on (after the halo)
  par::Domain<D> domain_;        // MPI domain decomposition (docs/parallel.md)
  std::vector<uint32_t> ghost_src_;
  // rigid wall (cfg_.walls): its ghosts start at wall_begin_; wall_acc_ is the
  // acceleration they give each real particle (docs/theory/sensor.md 2)
  std::size_t wall_begin_ = std::numeric_limits<std::size_t>::max();
  std::size_t wall_end_ = 0;  // boundary-particle walls: P[wall_begin_, wall_end_)
  void extrapolate_wall(bool thermo);
  std::vector<std::size_t> plane_begin_;
  std::vector<V> wall_acc_;
  // solids (docs/theory/solids.md): only used when a material has strength
  bool solid_ = false;
  std::vector<uint8_t> ghost_flip_;  // filled for solids and Riemann pairs
  // where append_mirror_ghosts writes the ghosts' mirror flips (null: not needed)
  std::vector<uint8_t>* ghost_flips() { return (solid_ || riemann_) ? &ghost_flip_ : nullptr; }
  // Riemann pairs (docs/theory/sph.md 16): only when a material uses them
  bool riemann_ = false;
  PairGradients<D> pair_grads_;
  SolidScratch solid_scratch_;
  std::vector<physics::Sym3> s0_;  // deviator at the start (or half) of the step
  double removed_energy_ = 0.0;
  double removed_mass_ = 0.0;
  V removed_momentum_{};
  V wall_reflection_impulse_{};  // momentum given to particles put back at the wall
  Conservation<D> initial_;
  Failure failure_;
  StageTimes times_;
};

}  // namespace blastsph
