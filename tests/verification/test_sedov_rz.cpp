// Verification: the 3-D Sedov-Taylor blast in RZ (cases/sedov-rz/case.toml)
// against the similarity solution (theory/sedov.hpp, n = 3, gamma = 1.4,
// E = 1 J, rho0 = 1), for both formulations (ring, area) and both axis
// treatments (dynamic_boundary, mirror), at --scale 0.5 (dx = 0.01 m, 5000
// rings; BLASTSPH_SEDOV_RZ_SCALE overrides) to t = 0.1 s, R_exact = 0.411 m.
//
// Shock radius estimator, per direction theta (angle from the +z axis;
// 0, 45, 90, 135, 180 deg): the particles within +-10 deg of theta are
// binned by their distance R = sqrt(r^2 + z^2) from the origin (bins of the
// initial spacing dx), the mean density per bin is taken, and the shock
// radius is where the binned density falls through (rho0 + peak)/2 on the
// outer flank of the peak bin (linear interpolation between the two bins).
//
// Assertions:
//  - every run finishes, with no real particle crossing the axis except for
//    ring/mirror, whose count is reported (nothing keeps its rings off the
//    axis: docs/theory/rz.md 6; 128 at scale 0.5, 1299 at scale 1);
//  - |R(theta)/R_exact - 1| < 3 % at 0, 45 and 90 deg (and 180 deg: the
//    problem is symmetric about z = 0) for all four runs (issue 4);
//  - z-momentum to round-off (the pair forces are antisymmetric in z and the
//    axis treatments act along r only): |sum m v_z| <= 1e-10 sum m |v|;
//  - total energy error below 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "blastsph/theory/sedov.hpp"
#include "verification_util.hpp"

namespace bv = blastsph::verification;
using namespace blastsph;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Shock radius along theta (deg from +z) by the binned-density estimator above.
double shock_radius(const Particles<2>& P, double theta_deg, double dx, double rho0) {
  const double half_cone = 10.0;
  const int nb = 200;
  std::vector<double> sum(nb, 0.0);
  std::vector<int> cnt(nb, 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.active[i]) continue;
    const double r = P.x[i][0], z = P.x[i][1];
    const double th = std::atan2(r, z) * 180.0 / kPi;
    if (std::abs(th - theta_deg) > half_cone) continue;
    const int b = static_cast<int>(std::hypot(r, z) / dx);
    if (b >= nb) continue;
    sum[b] += P.rho[i];
    ++cnt[b];
  }
  std::vector<double> prof(nb, -1.0);
  int k = 0;
  for (int b = 0; b < nb; ++b)
    if (cnt[b] > 0) {
      prof[b] = sum[b] / cnt[b];
      if (prof[b] > prof[k]) k = b;
    }
  const double level = 0.5 * (rho0 + prof[k]);
  int j = k;
  while (j + 1 < nb && !(prof[j + 1] >= 0.0 && prof[j + 1] < level)) ++j;
  if (j + 1 >= nb) return -1.0;
  // bins may be empty between j and j+1 only if the cone is sparse; centres
  const double rj = (j + 0.5) * dx, rk = (j + 1.5) * dx;
  return rj + (prof[j] - level) / (prof[j] - prof[j + 1]) * (rk - rj);
}

struct Combo {
  RzFormulation f;
  AxisTreatment a;
  const char* name;
};

}  // namespace

TEST(SedovRZ, ShockRadiusAtAllAnglesBothFormulations) {
  const double scale = bv::env_double("BLASTSPH_SEDOV_RZ_SCALE", 0.5);
  const Combo combos[] = {{RzFormulation::ring, AxisTreatment::dynamic_boundary, "ring/dynamic_boundary"},
                          {RzFormulation::ring, AxisTreatment::mirror, "ring/mirror"},
                          {RzFormulation::area, AxisTreatment::dynamic_boundary, "area/dynamic_boundary"},
                          {RzFormulation::area, AxisTreatment::mirror, "area/mirror"}};
  const double angles[] = {0.0, 45.0, 90.0, 135.0, 180.0};
  bv::report("header", "sedov-rz at scale " + std::to_string(scale) +
                           ": shock radius R(theta)/R_exact - 1 [%] at theta = 0, 45, 90, 135, 180 deg");
  for (const Combo& c : combos) {
    auto run = bv::run_case<GeomRZ>("cases/sedov-rz/case.toml", scale, [&](RunSpec& s) {
      s.numerics.rz_formulation = c.f;
      s.numerics.axis = c.a;
    });
    ASSERT_TRUE(run.ok) << c.name << ": " << run.sim->solver->failure().reason;
    const auto& P = run.sim->particles;
    const auto& solver = *run.sim->solver;
    const double t = solver.time();
    const theory::SedovSolution exact(1.4, 3, 1.0, 1.0);
    const double R = exact.shock_radius(t);
    const double dx = run.sim->spec.shapes[0].spacing;
    std::string line = std::string(c.name) + ":";
    char buf[96];
    for (double th : angles) {
      const double Rs = shock_radius(P, th, dx, 1.0);
      const double err = Rs / R - 1.0;
      std::snprintf(buf, sizeof buf, " %+.2f", 100.0 * err);
      line += buf;
      if (th <= 90.0 || th == 180.0) {
        EXPECT_LT(std::abs(err), 0.03) << c.name << " theta = " << th;
      }
    }
    const auto mom = bv::momentum_budget(P);
    std::snprintf(buf, sizeof buf, "; R_exact %.4f m; axis crossings %zu; energy error %.2e; %lld steps; %.1f s",
                  R, solver.axis_crossings(), solver.energy_error(), static_cast<long long>(solver.steps()),
                  run.wall_s);
    line += buf;
    bv::report(std::string("sedov_rz_") + (c.f == RzFormulation::ring ? "ring_" : "area_") +
                   (c.a == AxisTreatment::mirror ? "mirror" : "dynamic_boundary"),
               line);
    if (c.a == AxisTreatment::dynamic_boundary || c.f == RzFormulation::area) {
      EXPECT_EQ(solver.axis_crossings(), 0u) << c.name;
    }
    EXPECT_LE(std::abs(mom.p[1]), 1e-10 * mom.abs_sum) << c.name;
    EXPECT_LT(std::abs(solver.energy_error()), 0.01) << c.name;
  }
}
