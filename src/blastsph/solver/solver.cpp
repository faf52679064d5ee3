#include "blastsph/core/parallel.hpp"
#include "blastsph/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <optional>
#include <stdexcept>

#include "blastsph/physics/smoothing_length.hpp"
#include "blastsph/physics/time_step.hpp"
#include "blastsph/solver/stage_density.hpp"
#include "blastsph/solver/stage_eos.hpp"
#include "blastsph/solver/stage_rates.hpp"
#include "blastsph/solver/stage_rates_rz.hpp"
#include "blastsph/solver/wall_particles.hpp"

namespace blastsph {

namespace {
/// "(x, y, z)" with 6 significant digits, for the guards' messages.
template <int D>
std::string vec_text(const Vec<D>& x) {
  std::string s = "(";
  for (int k = 0; k < D; ++k) s += fmt::format("{}{:.6g}", k ? ", " : "", x[k]);
  return s + ")";
}
}  // namespace

template <class G, class K>
Solver<G, K>::Solver(Particles<D>& particles, std::vector<Material> materials, NumericsConfig cfg,
                     V box_lo, V box_hi)
    : P_(particles), mats_(std::move(materials)), cfg_(cfg), box_lo_(box_lo), box_hi_(box_hi) {
  t_stop_ = cfg_.t_end;
  solid_ = solid::any_strength(mats_);
  riemann_ = any_riemann(mats_);
  if (solid_) {
    if constexpr (G::axisymmetric)
      if (cfg_.rz_formulation != RzFormulation::area)
        throw std::invalid_argument("material strength in rz needs rz_formulation = \"area\" "
                                    "(docs/theory/solids.md 11)");
    if (!P_.find_extra(solid::kInitialNames[0])) solid::create_fields(P_);  // if the set-up did not
  }
  if (comm::parallel() && (solid_ || !cfg_.walls.empty()))
    throw std::invalid_argument(fmt::format("{} does not run on several MPI ranks yet (docs/parallel.md); "
                                            "run it on one rank with OpenMP threads",
                                            solid_ ? "material strength" : "a [wall]"));
  if constexpr (G::axisymmetric) {
    P_.extra_field(rz::hoop_strain_rate_field);
    if (cfg_.rz_formulation == RzFormulation::ring) (void)RingKernelTable::shared();  // build the table now
  }
}

template <class G, class K>
template <class F>
double Solver<G, K>::timed(int stage, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  times_.seconds[static_cast<std::size_t>(stage)] += s;
  return s;
}

template <class G, class K>
std::size_t Solver<G, K>::active_count() const {
  return ranks_sum(static_cast<std::size_t>(std::count(P_.active.begin(), P_.active.end(), 1)));
}

template <class G, class K>
void Solver<G, K>::share_failure(bool mine) {
  if (!comm::parallel()) return;
  // the lowest rank that has a failure tells the others
  const double w = comm::min(mine ? static_cast<double>(comm::rank()) : 1e300);
  if (!(w < comm::size())) return;  // none has one: each keeps its own
  const int who = static_cast<int>(w);
  failure_.failed = true;
  failure_.reason = comm::broadcast(failure_.reason, who);
  failure_.particle_id = std::stol(comm::broadcast(std::to_string(failure_.particle_id), who));
}

template <class G, class K>
void Solver<G, K>::apply_density_h() {
  if (cfg_.h_model != physics::HModel::density) return;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!P_.active[i]) continue;
    if constexpr (G::axisymmetric)  // spacing in (r, z): volume m / eta, eta = 2 pi r rho
      P_.h[i] = physics::density_h(
          cfg_.h_factor, P_.m[i] / physics::area_density(rz::safe_r(P_.x[i][0], P_.h[i]), P_.rho[i]), G::h_dim);
    else
      P_.h[i] = physics::density_h(cfg_.h_factor, P_.m[i] / P_.rho[i], G::h_dim);
  }
}

template <class G, class K>
void Solver<G, K>::clamp_h() {
  for (std::size_t i = 0; i < P_.size(); ++i)
    P_.h[i] = physics::clamp_h(P_.h[i], cfg_.h_min, cfg_.h_max);
}

namespace {
/// RZ: the axis r = 0 as a mirror plane (ghosts of the area formulation,
/// reflection of crossing rings in both formulations).
constexpr SymmetryPlane kAxisPlane{0, 0.0, +1};
}  // namespace

template <class G, class K>
bool Solver<G, K>::axis_ghosts() const {
  // RZ: only the area formulation mirrors particles across the axis; the ring
  // kernel already holds the far side of every ring (docs/theory/rz.md)
  if constexpr (G::axisymmetric)
    return cfg_.axis == AxisTreatment::mirror && cfg_.rz_formulation == RzFormulation::area;
  return false;
}

template <class G, class K>
void Solver<G, K>::open_neighbourhood() {
  n_real_ = P_.size();
  domain_.exchange_halo(P_, kernel::kappa);  // nothing on one rank
  add_ghosts();
}

template <class G, class K>
void Solver<G, K>::add_ghosts() {
  // mirror ghosts of the owned particles and of the halo (a halo particle's
  // image can be a neighbour of an owned one); n_real_ is set by the caller
  ghost_begin_ = P_.size();
  if (axis_ghosts()) {
    std::vector<SymmetryPlane> planes{kAxisPlane};
    planes.insert(planes.end(), cfg_.symmetry_planes.begin(), cfg_.symmetry_planes.end());
    ghost_src_ = append_mirror_ghosts(P_, planes, kernel::kappa, ghost_flips());
    return;
  }
  if (!cfg_.walls.empty() && cfg_.wall_model == WallModel::boundary_particles) {
    // fixed boundary particles behind the wall (docs/theory/sensor.md 2.2), after the mirror ghosts
    ghost_src_ = append_mirror_ghosts(P_, cfg_.symmetry_planes, kernel::kappa, ghost_flips());
    wall_begin_ = P_.size();
    if constexpr (D == 3)
      for (const SymmetryPlane& w : cfg_.walls) append_wall_particles(P_, n_real_, w, cfg_.wall_spacing, kernel::kappa);
    wall_end_ = P_.size();
    return;
  }
  if (!cfg_.walls.empty()) {  // the walls last, so their ghosts are one block (docs/theory/sensor.md 2)
    std::vector<SymmetryPlane> planes = cfg_.symmetry_planes;
    planes.insert(planes.end(), cfg_.walls.begin(), cfg_.walls.end());
    ghost_src_ = append_mirror_ghosts(P_, planes, kernel::kappa, ghost_flips(), &plane_begin_);
    wall_begin_ = plane_begin_[cfg_.symmetry_planes.size()];
    return;
  }
  ghost_src_ = append_mirror_ghosts(P_, cfg_.symmetry_planes, kernel::kappa, ghost_flips());
}

template <class G, class K>
void Solver<G, K>::reflect_all() {
  reflected_ += reflect_crossings(P_, cfg_.symmetry_planes, &v0_, &x0_);
  if (!cfg_.walls.empty())
    wall_reflected_ += reflect_crossings(P_, cfg_.walls, &v0_, &x0_, &wall_reflection_impulse_);
  if constexpr (G::axisymmetric) {  // a real ring never has r < 0: put it back, count it
    static const std::vector<SymmetryPlane> axis{kAxisPlane};
    axis_crossings_ += reflect_crossings(P_, axis, &v0_, &x0_);
  }
}

template <class G, class K>
bool Solver<G, K>::store_lists() const {
  // one pair pass per evaluation (Cartesian fluid, continuity density): the
  // rates stage queries each particle's neighbours itself and no lists are
  // kept, ~4 bytes per pair less (docs/performance.md); every other set-up
  // reads the lists more than once (summation density then rates, the solid
  // stage, the wall's extrapolation, the rz stages)
  return cfg_.keep_neighbour_lists || G::axisymmetric || cfg_.density != DensityModel::continuity || solid_ || !cfg_.walls.empty();
}

template <class G, class K>
void Solver<G, K>::drop_ghosts() {
  if (P_.size() != n_real_) P_.resize(n_real_);
}

template <class G, class K>
void Solver<G, K>::evaluate_rates(double t) {
  std::optional<FailedOutOfInteractions<D>> eroded;  // docs/theory/solids.md 9
  if (solid_) eroded.emplace(P_, true);
  apply_density_h();
  clamp_h();
  timed(1, [&] {
    open_neighbourhood();
    ns_.build(P_.x, P_.h, P_.active, kernel::kappa, store_lists());
    // the benchmark's stored-list mode: the cluster lists too, so that the
    // rates stage is the cluster pair loop alone (stage_rates_blocks.hpp)
    if (cfg_.keep_neighbour_lists && D == 3) ns_.build_clusters(n_real_, pair_block_size(n_real_));
  });
  extrapolate_wall(false);
  if (cfg_.density == DensityModel::summation)
    timed(2, [&] {
      if constexpr (G::axisymmetric) stage_summation_density_rz<K>(P_, ns_, cfg_);
      else stage_summation_density<K>(P_, ns_);
      domain_.refresh_halo(P_, &Particles<D>::rho);  // the owners' sums (MPI)
      for (std::size_t g = 0; g < ghost_src_.size(); ++g) P_.rho[ghost_begin_ + g] = P_.rho[ghost_src_[g]];
      extrapolate_wall(false);
    });
  timed(3, [&] { eos(t); });
  extrapolate_wall(true);
  timed(4, [&] {
    const PairGradients<D>* grads = nullptr;
    if (riemann_) {  // the Riemann pairs' reconstruction (solver/stage_gradients.hpp)
      stage_pair_gradients<D, K>(P_, ns_, mats_, n_real_, G::axisymmetric, pair_grads_);
      domain_.refresh_halo_values(pair_grads_.g, PairGradients<D>::stride);  // the owners' gradients (MPI)
      mirror_pair_gradients<D>(pair_grads_, ghost_begin_, ghost_src_, ghost_flip_);
      grads = &pair_grads_;
    }
    if constexpr (G::axisymmetric) stage_rates_rz<K>(P_, ns_, mats_, cfg_, n_real_, grads);
    else {
      if (!cfg_.walls.empty()) wall_acc_.assign(n_real_, V{});
      const PairCount pc = cfg_.walls.empty() ? stage_rates<G, K>(P_, ns_, mats_, cfg_, n_real_, grads)
                                              : stage_rates<G, K>(P_, ns_, mats_, cfg_, n_real_, grads, &wall_acc_, wall_begin_);
      times_.pair_evaluations += static_cast<double>(pc.evaluations);
      times_.pair_both_halves += static_cast<double>(pc.both_halves);
    }
    if (solid_) stage_solid_rates<G, K>(P_, ns_, mats_, n_real_, ghost_src_, ghost_flip_, solid_scratch_);
  });
  drop_ghosts();
}

template <class G, class K>
void Solver<G, K>::extrapolate_wall(bool thermo) {
  if (cfg_.walls.empty() || cfg_.wall_model != WallModel::boundary_particles) return;
  const double volume = std::pow(cfg_.wall_spacing, D);  // docs/theory/sensor.md 2.2
  extrapolate_wall_state<D, K>(P_, ns_, n_real_, wall_begin_, wall_end_, volume, thermo);
}

template <class G, class K>
void Solver<G, K>::eos(double t) {
  stage_eos(P_, mats_, t);
  if (solid_) solid_sound_speed(P_, mats_);
}

template <class G, class K>
double Solver<G, K>::compute_dt() const {
  double dt = std::numeric_limits<double>::infinity();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(P_.size());
#pragma omp parallel for reduction(min : dt) schedule(static) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P_.active[i]) continue;
    const Material& m = mats_[static_cast<std::size_t>(P_.mat[i])];
    dt = std::min(dt, physics::particle_time_step(cfg_.cfl, P_.h[i], P_.c[i], norm(P_.v[i]),
                                                  norm(P_.dv[i]), m.alpha, m.beta, P_.mu_max[i]));
  }
  return comm::min(std::min(dt, cfg_.dt_max));  // the smallest of all ranks (docs/parallel.md)
}

template <class G, class K>
void Solver<G, K>::initialise() {
  domain_.take_share(P_);  // MPI: every rank built the whole set; keep this rank's part
  evaluate_rates(t_);
  initial_ = conservation();
  initial_.removed = 0.0;
  initial_.removed_mass = 0.0;
  initial_.removed_momentum = V{};
  dt_next_ = compute_dt();
}

template <class G, class K>
auto Solver<G, K>::conservation() const -> Conservation<D> {
  Conservation<D> c = measure(P_, P_.find_extra(solid::kFailed));
  c.removed = removed_energy_;
  c.removed_mass = removed_mass_;
  c.removed_momentum = removed_momentum_;
  c.released = released_energy(P_, mats_);
  if (comm::parallel()) {  // sums over the ranks
    std::vector<double> a = {c.mass, c.kinetic, c.internal, c.removed, c.removed_mass, c.released,
                             c.failed, c.failed_mass, static_cast<double>(c.failed_count)};
    for (int k = 0; k < D; ++k) a.push_back(c.momentum[k]), a.push_back(c.removed_momentum[k]);
    comm::sum(a.data(), a.size());
    c.mass = a[0], c.kinetic = a[1], c.internal = a[2], c.removed = a[3], c.removed_mass = a[4];
    c.released = a[5], c.failed = a[6], c.failed_mass = a[7], c.failed_count = static_cast<std::size_t>(a[8]);
    for (int k = 0; k < D; ++k) c.momentum[k] = a[9 + 2 * k], c.removed_momentum[k] = a[10 + 2 * k];
  }
  return c;
}

template <class G, class K>
double Solver<G, K>::energy_error() const {
  const double e0 = initial_.total();
  const double scale = std::abs(e0) > 0.0 ? std::abs(e0) : 1.0;
  return (conservation().total() - e0) / scale;
}

template <class G, class K>
void Solver<G, K>::deactivate_outside(bool book_step_start) {
  auto inside = [&](std::size_t i) {  // NaN: outside
    bool in = true;
    for (int k = 0; k < D; ++k) in = in && P_.x[i][k] >= box_lo_[k] && P_.x[i][k] <= box_hi_[k];
    return in;
  };
  // the threads look for a leaver first (most steps have none); the booking
  // below stays serial, so its sums come in the same order on any thread count
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  int any = 0;
#pragma omp parallel for reduction(| : any) schedule(static) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (P_.active[i] && !inside(static_cast<std::size_t>(i))) any = 1;
  if (!any) return;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!P_.active[i]) continue;
    if (!inside(i)) {
      P_.active[i] = 0;
      // A leaver takes no part in the next rate evaluation, so its predicted
      // velocity (which includes a half kick no neighbour balances) would leak
      // momentum: book the velocity and energy already paid for by pair forces
      // (leapfrog: after the first half kick; predictor: the step's start).
      if (book_step_start) {
        P_.v[i] = v0_[i];
        P_.e[i] = e0_[i];
      }
      ++deactivated_;
      removed_energy_ += P_.m[i] * (0.5 * norm2(P_.v[i]) + P_.e[i]);
      removed_mass_ += P_.m[i];
      removed_momentum_ += P_.m[i] * P_.v[i];
    }
  }
}

template <class G, class K>
void Solver<G, K>::step_leapfrog(double dt) {
  // kick-drift-kick; the rates at the start are those of the previous step
  const std::size_t n = P_.size();
  const bool cont = cfg_.density == DensityModel::continuity;
  const bool benz = cfg_.h_model == physics::HModel::benz;
  timed(5, [&] {
#pragma omp parallel for schedule(static) if (n > kOmpMinParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!P_.active[i]) continue;
      v0_[i] = P_.v[i] + 0.5 * dt * P_.dv[i];  // half-step values
      e0_[i] = P_.e[i] + 0.5 * dt * P_.de[i];
      rho0_[i] = P_.rho[i] + 0.5 * dt * P_.drho[i];
      h0_[i] = P_.h[i] + 0.5 * dt * P_.dh[i];
      P_.x[i] += dt * v0_[i];
      // predicted full-step values for the rate evaluation
      P_.v[i] = v0_[i] + 0.5 * dt * P_.dv[i];
      P_.e[i] = e0_[i] + 0.5 * dt * P_.de[i];
      if (cont) P_.rho[i] = rho0_[i] + 0.5 * dt * P_.drho[i];
      if (benz) P_.h[i] = h0_[i] + 0.5 * dt * P_.dh[i];
    }
    reflect_all();
    deactivate_outside(true);
    if (solid_) {  // half-step deviator, then the predicted one (returned, not booked)
      solid_half_step(P_, 0.5 * dt, s0_);
      solid_update(P_, mats_, &s0_, 0.5 * dt, false, dt);
    }
  });
  evaluate_rates(t_ + dt);
  timed(5, [&] {
#pragma omp parallel for schedule(static) if (n > kOmpMinParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!P_.active[i]) continue;
      P_.v[i] = v0_[i] + 0.5 * dt * P_.dv[i];
      P_.e[i] = e0_[i] + 0.5 * dt * P_.de[i];
      if (cont) P_.rho[i] = rho0_[i] + 0.5 * dt * P_.drho[i];
      // clamped here too, not only before the next rate evaluation: the time
      // step, the snapshots and the sensor read this h (docs/deck.md, h_max)
      if (benz) P_.h[i] = physics::clamp_h(h0_[i] + 0.5 * dt * P_.dh[i], cfg_.h_min, cfg_.h_max);
    }
    if (solid_) solid_update(P_, mats_, &s0_, 0.5 * dt, true, dt);
  });
}

template <class G, class K>
void Solver<G, K>::step_predictor_corrector(double dt) {
  // midpoint predictor-corrector (Monaghan 1989, J. Comput. Phys. 82, 1)
  const std::size_t n = P_.size();
  const bool cont = cfg_.density == DensityModel::continuity;
  const bool benz = cfg_.h_model == physics::HModel::benz;
  timed(5, [&] {
#pragma omp parallel for schedule(static) if (n > kOmpMinParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!P_.active[i]) continue;
      x0_[i] = P_.x[i]; v0_[i] = P_.v[i]; e0_[i] = P_.e[i]; rho0_[i] = P_.rho[i]; h0_[i] = P_.h[i];
      P_.x[i] += 0.5 * dt * P_.v[i];
      P_.v[i] += 0.5 * dt * P_.dv[i];
      P_.e[i] += 0.5 * dt * P_.de[i];
      if (cont) P_.rho[i] += 0.5 * dt * P_.drho[i];
      if (benz) P_.h[i] += 0.5 * dt * P_.dh[i];
    }
    reflect_all();
    deactivate_outside(true);
    if (solid_) {
      solid_copy(P_, s0_);
      solid_update(P_, mats_, &s0_, 0.5 * dt, false, dt);
    }
  });
  evaluate_rates(t_ + 0.5 * dt);  // midpoint state, midpoint time (burn)
  timed(5, [&] {
#pragma omp parallel for schedule(static) if (n > kOmpMinParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!P_.active[i]) continue;
      P_.x[i] = x0_[i] + dt * P_.v[i];
      P_.v[i] = v0_[i] + dt * P_.dv[i];
      P_.e[i] = e0_[i] + dt * P_.de[i];
      if (cont) P_.rho[i] = rho0_[i] + dt * P_.drho[i];
      if (benz) P_.h[i] = h0_[i] + dt * P_.dh[i];
    }
    reflect_all();
    deactivate_outside(false);
    if (solid_) solid_update(P_, mats_, &s0_, dt, true, dt);
  });
  evaluate_rates(t_ + dt);
}

template <class G, class K>
bool Solver<G, K>::check_state(double dt_used) {
  auto good = [&](std::size_t i) {
    bool ok = std::isfinite(P_.rho[i]) && P_.rho[i] > 0.0 && std::isfinite(P_.e[i]) &&
              std::isfinite(P_.p[i]) && std::isfinite(P_.h[i]) && P_.h[i] > 0.0;
    for (int k = 0; k < D; ++k) ok = ok && std::isfinite(P_.x[i][k]) && std::isfinite(P_.v[i][k]);
    return ok;
  };
  // on the threads: a count and the lowest index, the same on any thread count
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  std::size_t first = P_.size(), bad = 0;
#pragma omp parallel for reduction(+ : bad) reduction(min : first) schedule(static) if (n > kOmpMinParticles)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!P_.active[i] || good(static_cast<std::size_t>(i))) continue;
    ++bad;
    first = std::min(first, static_cast<std::size_t>(i));
  }
  if (comm::sum(static_cast<std::int64_t>(bad)) == 0) return true;
  if (bad == 0) {  // another rank has it
    share_failure(false);
    return false;
  }
  const std::size_t i = first;
  failure_ = {true,
              fmt::format("non-finite or non-positive state at step {} (t = {:.6e} s, dt = {:.3e} s): "
                          "particle id {} material '{}' at x = {} (v = {}) rho = {:.6e} e = {:.6e} "
                          "p = {:.6e} h = {:.6e}; {} particle(s) in all",
                          steps_ + 1, t_ + dt_used, dt_used, P_.id[i], mats_[static_cast<std::size_t>(P_.mat[i])].name,
                          vec_text(P_.x[i]), vec_text(P_.v[i]), P_.rho[i], P_.e[i], P_.p[i], P_.h[i], bad),
              P_.id[i]};
  share_failure(true);
  return false;
}

template <class G, class K>
bool Solver<G, K>::step() {
  // MPI: particles move to the rank that owns their place on the curve at
  // the reorder steps (every 20 steps when reordering is off)
  const int every = cfg_.reorder_every > 0 ? cfg_.reorder_every : (comm::parallel() ? 20 : 0);
  if (every > 0 && steps_ % every == 0)
    timed(0, [&] {
      domain_.migrate(P_);
      if (cfg_.reorder_every > 0) P_.permute(space_filling_curve_order<D>(P_.x, P_.active));
    });
  const std::size_t n = P_.size();
  if (v0_.size() != n) {
    v0_.resize(n); rho0_.resize(n); e0_.resize(n); h0_.resize(n);
    // leapfrog never reads x0_ (reflect_crossings skips an empty one)
    x0_.resize(cfg_.integrator == Integrator::leapfrog ? 0 : n);
  }
  if (!(dt_next_ >= cfg_.dt_min)) {
    // name the particle that sets the step
    double worst = std::numeric_limits<double>::infinity();
    std::size_t wi = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!P_.active[i]) continue;
      const double di = P_.h[i] / (P_.c[i] + norm(P_.v[i]));
      if (!(di >= worst)) { worst = di; wi = i; }
    }
    const double worst_all = comm::min(worst);  // collective: every rank calls it
    const bool mine = std::isfinite(worst) && worst == worst_all;
    if (n > 0) failure_ = {true,
                fmt::format("time step collapsed: dt = {:.3e} s < dt_min = {:.3e} s at step {} (t = {:.6e} s); "
                            "smallest h/(c+|v|) at particle id {} material '{}' at x = {} (h = {:.3e}, c = {:.3e}, "
                            "|v| = {:.3e})",
                            dt_next_, cfg_.dt_min, steps_, t_, P_.id[wi],
                            mats_[static_cast<std::size_t>(P_.mat[wi])].name, vec_text(P_.x[wi]), P_.h[wi], P_.c[wi],
                            norm(P_.v[wi])),
                P_.id[wi]};
    share_failure(mine);
    return false;
  }
  double dt = std::min(dt_next_, t_stop_ - t_);
  if (t_stop_ - t_ - dt < 1e-9 * dt) dt = t_stop_ - t_;
  backup_.copy_state_from(P_);  // the roll-back copy, without the constant fields and the rates
  const std::size_t deact_before = deactivated_;
  const std::size_t refl_before = reflected_;
  const std::size_t wall_refl_before = wall_reflected_;
  const std::size_t axis_before = axis_crossings_;
  const double removed_before = removed_energy_, removed_mass_before = removed_mass_;
  const V removed_momentum_before = removed_momentum_, wall_reflection_before = wall_reflection_impulse_;
  if (cfg_.integrator == Integrator::leapfrog) step_leapfrog(dt);
  else step_predictor_corrector(dt);

  if (cfg_.shepard_every > 0 && (steps_ + 1) % cfg_.shepard_every == 0) {
    timed(2, [&] {
      std::optional<FailedOutOfInteractions<D>> eroded;
      if (solid_) eroded.emplace(P_, false);
      // the lists of the last evaluation may not match the ghosts any more
      // (h moved in the final kick): rebuild both
      open_neighbourhood();
      ns_.build(P_.x, P_.h, P_.active, kernel::kappa, G::axisymmetric);  // one pass: no lists but in rz
      if constexpr (G::axisymmetric) stage_shepard_rz<K>(P_, ns_, cfg_);
      else stage_shepard<K>(P_, ns_);
      drop_ghosts();
    });
  }
  timed(3, [&] { eos(t_ + dt); });
  bool ok = true;
  timed(6, [&] { ok = check_state(dt); });
  if (ok) {
    const double err = energy_error();
    if (!(std::abs(err) <= cfg_.energy_error_max)) {
      // name the particle whose energy changed most in this step
      std::size_t worst = 0;
      double dmax = -1.0;
      for (std::size_t i = 0; i < std::min(P_.size(), backup_.size()); ++i) {
        if (!P_.active[i]) continue;
        const double d = std::abs(P_.m[i] * (P_.e[i] + 0.5 * norm2(P_.v[i])) -
                                  P_.m[i] * (backup_.e[i] + 0.5 * norm2(backup_.v[i])));
        if (d > dmax) dmax = d, worst = i;
      }
      const double dmax_all = comm::max(dmax);  // collective: every rank calls it
      const bool mine = dmax >= 0.0 && dmax == dmax_all;
      if (dmax >= 0.0) failure_ = {true,
                  fmt::format("energy error {:.3e} exceeds energy_error_max = {:.3e} at step {} (t = {:.6e} s); "
                              "largest change of one particle's energy in the step: {:.3e} J, particle id {} "
                              "material '{}' at x = {} (v = {}) rho = {:.6e} e = {:.6e} p = {:.6e}",
                              err, cfg_.energy_error_max, steps_ + 1, t_ + dt, dmax, P_.id[worst],
                              mats_[static_cast<std::size_t>(P_.mat[worst])].name, vec_text(P_.x[worst]),
                              vec_text(P_.v[worst]), P_.rho[worst], P_.e[worst], P_.p[worst]),
                  P_.id[worst]};
      share_failure(mine);
      ok = false;
    }
  }
  if (!ok) {
    P_.copy_state_from(backup_);  // m, dx0, mat, id: no step changes them
    // the copy does not hold the rates: evaluate them at the restored state
    // (the last good state is written with them), then restore the state
    // again, which the evaluation touches (summation density, density h)
    evaluate_rates(t_);
    P_.copy_state_from(backup_);
    deactivated_ = deact_before;
    reflected_ = refl_before;
    wall_reflected_ = wall_refl_before;
    axis_crossings_ = axis_before;
    removed_energy_ = removed_before;
    removed_mass_ = removed_mass_before;
    removed_momentum_ = removed_momentum_before;
    wall_reflection_impulse_ = wall_reflection_before;
    return false;
  }
  t_ += dt;
  ++steps_;
  dt_next_ = compute_dt();
  return true;
}

template <class G, class K>
auto Solver<G, K>::state() const -> SolverState<D> {
  SolverState<D> s;
  s.t = t_;
  s.dt_next = dt_next_;
  s.steps = steps_;
  s.deactivated = deactivated_;
  s.reflected = reflected_;
  s.wall_reflected = wall_reflected_;
  s.axis_crossings = axis_crossings_;
  s.removed_energy = removed_energy_;
  s.removed_mass = removed_mass_;
  s.removed_momentum = removed_momentum_;
  s.wall_reflection_impulse = wall_reflection_impulse_;
  s.initial = initial_;
  s.x0 = x0_; s.v0 = v0_; s.rho0 = rho0_; s.e0 = e0_; s.h0 = h0_;
  s.s0 = s0_;
  s.wall_acc = wall_acc_;
  s.times = times_;
  return s;
}

template <class G, class K>
void Solver<G, K>::restore(const SolverState<D>& s) {
  t_ = s.t;
  dt_next_ = s.dt_next;
  steps_ = s.steps;
  deactivated_ = static_cast<std::size_t>(s.deactivated);
  reflected_ = static_cast<std::size_t>(s.reflected);
  wall_reflected_ = static_cast<std::size_t>(s.wall_reflected);
  axis_crossings_ = static_cast<std::size_t>(s.axis_crossings);
  removed_energy_ = s.removed_energy;
  removed_mass_ = s.removed_mass;
  removed_momentum_ = s.removed_momentum;
  wall_reflection_impulse_ = s.wall_reflection_impulse;
  initial_ = s.initial;
  x0_ = s.x0; v0_ = s.v0; rho0_ = s.rho0; e0_ = s.e0; h0_ = s.h0;
  s0_ = s.s0;
  wall_acc_ = s.wall_acc;
  times_ = s.times;
  n_real_ = P_.size();
  failure_ = {};
}

template <class G>
std::unique_ptr<SolverInterface<G::dim>> make_solver(Particles<G::dim>& particles,
                                                     std::vector<Material> materials,
                                                     NumericsConfig cfg, Vec<G::dim> box_lo,
                                                     Vec<G::dim> box_hi) {
  // RZ: the deck's kernel is the 2-D kernel of the area formulation in the
  // (r, z) plane; the ring formulation uses the tabulated ring kernel
  constexpr int KD = [] {
    if constexpr (G::axisymmetric) return G::plane_kernel_dim;
    else return G::kernel_dim;
  }();
  if (cfg.kernel == kernel::KernelType::wendland_c2)
    return std::make_unique<Solver<G, kernel::WendlandC2<KD>>>(particles, std::move(materials), cfg,
                                                              box_lo, box_hi);
  return std::make_unique<Solver<G, kernel::CubicSpline<KD>>>(particles, std::move(materials), cfg,
                                                             box_lo, box_hi);
}

template std::unique_ptr<SolverInterface<1>> make_solver<Geom1D>(Particles<1>&, std::vector<Material>,
                                                                 NumericsConfig, Vec<1>, Vec<1>);
template std::unique_ptr<SolverInterface<2>> make_solver<Geom2D>(Particles<2>&, std::vector<Material>,
                                                                 NumericsConfig, Vec<2>, Vec<2>);
template std::unique_ptr<SolverInterface<2>> make_solver<GeomRZ>(Particles<2>&, std::vector<Material>,
                                                                 NumericsConfig, Vec<2>, Vec<2>);
template std::unique_ptr<SolverInterface<3>> make_solver<Geom3D>(Particles<3>&, std::vector<Material>,
                                                                 NumericsConfig, Vec<3>, Vec<3>);

}  // namespace blastsph
