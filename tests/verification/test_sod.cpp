// Verification: Sod shock tube (cases/sod/case.toml) against the exact
// Riemann solution (theory/riemann_exact.hpp; Toro 2009, ch. 4).
//
// The deck runs at --scale 0.5, 1 and 2 (563, 1125, 2250 particles; h = 2 dx)
// to t = 0.2. Measured per resolution, over the active particles with
// -0.4 < x < 0.4 (clear of the free tube ends, whose disturbances stay
// outside |x| = 0.5 until t = 0.2):
//   L1(f) = sum |f_i - f_exact(x_i, t)| V_i / sum V_i,  V_i = m_i / rho_i,
// for f = density, velocity, pressure.
//
// Assertions (docs/theory/materials.md 11 `sod`, issue 2):
// - each L1 below 1.5x the value measured when the test was written (the
//   table in cases/sod/README.md): the error of a deterministic run moves
//   only when the scheme changes, so a change that makes any wave 50 % worse
//   fails, while round-off or reordering changes pass;
// - observed density order log2(L1(s) / L1(2s)) >= 0.8 for both pairs;
// - mass exact: no particle's mass changes, none is lost (active +
//   deactivated = initial count) and initial mass = active + deactivated mass
//   to 1e-14 relative. Particles that leave the domain box [-1.5, 1.5] (the
//   free ends expanding into vacuum) are deactivated and stay in the store;
//   none of them may lie inside the analysed interval;
// - linear momentum to round-off: |sum m v_x| <= 1e-12 sum m |v| with the
//   deactivated particles (their last velocity) included, since they carry
//   away momentum that the active particles no longer hold;
// - total energy (kinetic + internal + removed) error below 0.5 %.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <omp.h>

#include "blastsph/theory/riemann_exact.hpp"
#include "verification_util.hpp"

namespace bv = blastsph::verification;
using blastsph::Geom1D;

namespace {

constexpr double kGamma = 1.4;
constexpr double kXmin = -0.4, kXmax = 0.4;

struct SodResult {
  double scale = 0.0;
  std::size_t n = 0;
  std::int64_t steps = 0;
  bool ok = false;
  double t = 0.0;
  double wall_s = 0.0;
  double l1_rho = 0.0, l1_u = 0.0, l1_p = 0.0;
  bv::MassBudget mass;
  bool masses_unchanged = true;
  std::size_t deactivated_in_region = 0;
  double px = 0.0, p_abs = 0.0;   // all particles (active + deactivated)
  double px_leaver_half_kick = 0.0;  // sum over leavers of m dt/2 a_x (see run_sod)
  double energy_error = 0.0;
};

SodResult run_sod(double scale, bool own_pressure = false) {
  SodResult r;
  r.scale = scale;
  blastsph::ParsedDeck parsed = blastsph::load_run_spec(bv::source_path("cases/sod/case.toml"), scale);
  if (own_pressure) parsed.spec.numerics.energy_equation = blastsph::EnergyEquation::own_pressure;
  const auto t0 = std::chrono::steady_clock::now();
  blastsph::Simulation<Geom1D> sim(parsed.spec);
  const auto& P = sim.particles;
  std::vector<double> m0(P.size());  // initial mass by particle id
  for (std::size_t i = 0; i < P.size(); ++i) m0[static_cast<std::size_t>(P.id[i])] = P.m[i];
  r.n = P.size();
  // Stepped here rather than with run_to_end() to book the momentum of the
  // particles that leave the domain: the leapfrog deactivates a particle
  // after the drift, with its predicted velocity v0 + dt/2 a (v0: the
  // half-step velocity), while its neighbours never get the second half of
  // the pair force that would balance the dt/2 a. The momentum the active
  // particles lose is therefore m v0 = m (v - dt/2 a) of the leaver (a stays
  // in P.dv: inactive particles get no new rates), not m v.
  std::vector<char> was_active(P.size(), 1);
  sim.solver->initialise();
  r.ok = true;
  while (!sim.solver->finished()) {
    const std::size_t deact = sim.solver->deactivated();
    const double t_before = sim.solver->time();
    if (sim.solver->steps() >= parsed.spec.numerics.max_steps || !sim.solver->step()) {
      r.ok = false;
      break;
    }
    if (sim.solver->deactivated() == deact) continue;
    const double dt = sim.solver->time() - t_before;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto id = static_cast<std::size_t>(P.id[i]);
      if (!P.active[i] && was_active[id]) {
        was_active[id] = 0;
        r.px_leaver_half_kick += 0.5 * dt * P.m[i] * P.dv[i][0];
      }
    }
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = sim.solver->steps();
  r.t = sim.solver->time();

  const blastsph::theory::ExactRiemann exact({1.0, 0.0, 1.0, kGamma}, {0.125, 0.0, 0.1, kGamma}, 0.0);
  bv::L1Sum e_rho, e_u, e_p;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.m[i] != m0[static_cast<std::size_t>(P.id[i])]) r.masses_unchanged = false;
    const double x = P.x[i][0];
    if (!P.active[i]) {
      if (x > kXmin && x < kXmax) ++r.deactivated_in_region;
      continue;
    }
    if (!(x > kXmin && x < kXmax)) continue;
    const auto s = exact.sample(x, r.t);
    const double vol = P.m[i] / P.rho[i];
    e_rho.add(P.rho[i] - s.rho, vol);
    e_u.add(P.v[i][0] - s.u, vol);
    e_p.add(P.p[i] - s.p, vol);
  }
  r.l1_rho = e_rho.value();
  r.l1_u = e_u.value();
  r.l1_p = e_p.value();
  r.mass = bv::mass_budget(P, *sim.solver);
  for (std::size_t i = 0; i < P.size(); ++i) {  // active and deactivated
    r.px += P.m[i] * P.v[i][0];
    r.p_abs += P.m[i] * std::abs(P.v[i][0]);
  }
  r.energy_error = sim.solver->energy_error();
  return r;
}

// Every test of this file (each a separate ctest process) runs the three
// resolutions once. They run on one thread: with at most 2250 particles in
// 1D an OpenMP region costs more than its work, and on a loaded 2-core
// machine two threads took 33 s for the scale-2 run against 4 s for one
// (threads waiting at the barriers of the per-stage loops).
const std::array<SodResult, 3>& sod_results() {
  static const std::array<SodResult, 3> results = [] {
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    std::array<SodResult, 3> a{run_sod(0.5), run_sod(1.0), run_sod(2.0)};
    omp_set_num_threads(threads);
    std::printf("Sod shock tube, t = 0.2, L1 over -0.4 < x < 0.4 (volume-weighted)\n");
    std::printf("%6s %6s %6s %10s %10s %10s %9s %10s %8s %7s\n", "scale", "N", "steps", "L1(rho)",
                "L1(u)", "L1(p)", "deact.", "E error", "|px|/sum", "wall s");
    for (const auto& r : a)
      std::printf("%6.2f %6zu %6lld %10.3e %10.3e %10.3e %9zu %10.2e %8.1e %7.2f\n", r.scale, r.n,
                  static_cast<long long>(r.steps), r.l1_rho, r.l1_u, r.l1_p, r.mass.n_deactivated,
                  r.energy_error, std::abs(r.px) / r.p_abs, r.wall_s);
    bv::print_l1_orders(a);
    std::fflush(stdout);
    return a;
  }();
  return results;
}

// L1 errors measured when the test was written (cases/sod/README.md);
// the bounds are 1.5x these.
constexpr std::array<bv::L1Figures, 3> kMeasured{{
    {2.05e-2, 4.00e-2, 2.26e-2},  // scale 0.5
    {1.12e-2, 2.15e-2, 1.24e-2},  // scale 1
    {6.16e-3, 1.04e-2, 6.90e-3},  // scale 2
}};
constexpr double kBoundFactor = 1.5;

}  // namespace

TEST(SodVerification, RunsFinish) {
  for (const auto& r : sod_results()) {
    EXPECT_TRUE(r.ok) << "scale " << r.scale;
    EXPECT_NEAR(r.t, 0.2, 1e-12) << "scale " << r.scale;
  }
}

TEST(SodVerification, L1ErrorsBelowBounds) { bv::expect_l1_below(sod_results(), kMeasured, kBoundFactor); }

TEST(SodVerification, DensityOrderAtLeast08) {
  const auto& r = sod_results();
  const double q1 = bv::observed_order(r[0].l1_rho, r[1].l1_rho);
  const double q2 = bv::observed_order(r[1].l1_rho, r[2].l1_rho);
  EXPECT_GE(q1, 0.8) << "scale 0.5 -> 1";
  EXPECT_GE(q2, 0.8) << "scale 1 -> 2";
  char line[96];
  std::snprintf(line, sizeof line, "density order %.3f (0.5 -> 1), %.3f (1 -> 2)", q1, q2);
  bv::report("density_order", line);
}

TEST(SodVerification, MassExact) {
  for (const auto& r : sod_results()) {
    EXPECT_TRUE(r.masses_unchanged) << "scale " << r.scale;
    EXPECT_EQ(r.deactivated_in_region, 0u) << "scale " << r.scale;
    EXPECT_LE(r.mass.relative_defect(), 1e-14)
        << "scale " << r.scale << ": initial " << r.mass.initial << " active " << r.mass.active
        << " deactivated " << r.mass.deactivated;
  }
}

// Total momentum of all particles, the deactivated ones included. While no
// particle has left, it is zero to round-off. With leavers, the solver keeps
// their predicted velocity (see run_sod), which adds dt/2 m a_x per leaver
// (1e-6 of sum m|v| here): the test then requires the momentum with that
// half kick taken out to be zero to round-off, and prints the raw defect.
// Once the solver books the half-step velocity of a leaver, the raw sum
// passes by itself.
TEST(SodVerification, MomentumToRoundOff) {
  for (const auto& r : sod_results()) {
    const double tol = 1e-12 * r.p_abs;
    const double corrected = r.px - r.px_leaver_half_kick;
    char line[200];
    std::snprintf(line, sizeof line,
                  "scale %.2f: p_x = %.3e (%zu deactivated), without the leavers' last half kick %.3e; "
                  "round-off bound %.3e",
                  r.scale, r.px, r.mass.n_deactivated, corrected, tol);
    bv::report("momentum_scale_" + std::to_string(r.scale), line);
    if (std::abs(r.px) <= tol) continue;
    EXPECT_LE(std::abs(corrected), tol) << "scale " << r.scale << ": p_x = " << r.px
                                        << ", without the leavers' half kick " << corrected;
  }
}

TEST(SodVerification, EnergyErrorBelowHalfPercent) {
  for (const auto& r : sod_results()) {
    EXPECT_LT(std::abs(r.energy_error), 5e-3) << "scale " << r.scale;
  }
}

// energy_equation = "own_pressure" (docs/theory/sph.md 7): the other
// conservative split of the pair work. Same bounds as the default form at
// scale 1 (1.5x the symmetric form's measured L1), energy error below 0.5 %
// (the form conserves the total exactly in time-continuous form, like the
// symmetric one), momentum to round-off.
TEST(SodVerification, OwnPressureEnergyForm) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SodResult r = run_sod(1.0, true);
  omp_set_num_threads(threads);
  std::printf("own_pressure, scale 1: L1 rho %.3e u %.3e p %.3e, energy error %.2e\n", r.l1_rho, r.l1_u, r.l1_p,
              r.energy_error);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.l1_rho, kBoundFactor * kMeasured[1].rho);
  EXPECT_LT(r.l1_u, kBoundFactor * kMeasured[1].u);
  EXPECT_LT(r.l1_p, kBoundFactor * kMeasured[1].p);
  EXPECT_LT(std::abs(r.energy_error), 5e-3);
  EXPECT_TRUE(std::abs(r.px) <= 1e-12 * r.p_abs || std::abs(r.px - r.px_leaver_half_kick) <= 1e-12 * r.p_abs);
}
