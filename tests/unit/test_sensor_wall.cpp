// The rigid wall of finite extent and its sensor (solver/ghosts.hpp walls,
// driver/sensor_recorder.hpp, docs/theory/sensor.md): the force on the wall is
// the ghost-on-real pair force, negated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "blastsph/driver/sensor_recorder.hpp"
#include "blastsph/driver/simulation.hpp"
#include "blastsph/scene/run_spec.hpp"
#include "blastsph/theory/riemann_exact.hpp"

namespace {

using namespace blastsph;

// A gas column [0, L] x [0, L] x [0, H] closed by symmetry planes on its four
// sides, the wall z = 0 below it. The wall is 3 L wide so that it also
// mirrors the symmetry ghosts (the edge images a closed column needs); with
// 3 x 3 cells the middle cell is the column's footprint.
std::string column_deck(double dx, int n_side, double height, double vz, double t_end, const std::string& top,
                        const std::string& wall_extra = "", const std::string& numerics_extra = "") {
  const double L = n_side * dx;
  return fmt::format(R"(units = "SI"
geometry = "3d"
[domain]
min = [{lo}, {lo}, -0.1]
max = [{hi}, {hi}, {dom_top}]
[[materials]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
[[shapes]]
type = "box"
material = "gas"
min = [0, 0, 0]
max = [{L}, {L}, {H}]
spacing = {dx}
density = 1.0
pressure = 1.0
velocity = [0, 0, {vz}]
[[symmetry_planes]]
axis = "x"
position = 0
[[symmetry_planes]]
axis = "x"
position = {L}
side = "below"
[[symmetry_planes]]
axis = "y"
position = 0
[[symmetry_planes]]
axis = "y"
position = {L}
side = "below"
{top}
[wall]
center = [{c}, {c}, 0]
normal = [0, 0, 1]
size = [{W}, {W}]
nx = 3
ny = 3
{wall_extra}
[numerics]
t_end = {t_end}
{numerics_extra}
[output]
vtu = false
)",
                     fmt::arg("lo", -L), fmt::arg("hi", 2 * L), fmt::arg("dom_top", 2 * height), fmt::arg("L", L),
                     fmt::arg("H", height), fmt::arg("dx", dx), fmt::arg("vz", vz), fmt::arg("top", top),
                     fmt::arg("c", 0.5 * L), fmt::arg("W", 3 * L), fmt::arg("t_end", t_end),
                     fmt::arg("wall_extra", wall_extra), fmt::arg("numerics_extra", numerics_extra));
}


// The planar reflection of PlanarShockReflectsWithExactPressure (both wall
// models): gas (rho, p) = (1, 1), gamma 1.4, at u = -1 onto the wall z = 0,
// 4 x 4 x 120 particles; returns the wall pressure averaged over the second
// half of the run (after the start-up transient) and p* of the exact
// symmetric Riemann problem (rho, +1, p) | (rho, -1, p) (Toro ch. 4). The free
// top sends a rarefaction down at |u| + c = 2.18: at t_end it has come 0.26
// from the top, far above the reflected shock (< 0.05 from the wall).
struct Reflection {
  double p_mean = 0.0, p_star = 0.0, energy_error = 0.0;
  std::size_t reflected = 0;
};
Reflection planar_reflection(const std::string& wall_extra, const std::string& numerics_extra = "") {
  const double dx = 0.005;
  const int n = 4;
  const double L = n * dx, H = 0.6, t_end = 0.12;
  ParsedDeck pd = parse_run_spec(column_deck(dx, n, H, -1.0, t_end, "", wall_extra, numerics_extra), "shock.toml");
  Simulation<Geom3D> sim(pd.spec);
  sim.solver->initialise();
  SensorRecorder<3> sensor(pd.spec);
  double sum = 0.0, tsum = 0.0, t_prev = 0.0, p_prev = 0.0;
  while (!sim.solver->finished()) {
    if (!sim.solver->step()) throw std::runtime_error(sim.solver->failure().reason);
    const double t = sim.solver->time();
    sensor.record(t, sim.particles, *sim.solver->wall_accelerations());
    const double p = -sensor.force()[2] / (L * L);
    if (t_prev >= 0.5 * t_end) {
      sum += 0.5 * (p + p_prev) * (t - t_prev);
      tsum += t - t_prev;
    }
    t_prev = t;
    p_prev = p;
  }
  const theory::ExactRiemann exact({1.0, 1.0, 1.0, 1.4}, {1.0, -1.0, 1.0, 1.4}, 0.0);
  return {sum / tsum, exact.p_star(), sim.solver->energy_error(), sim.solver->wall_reflected()};
}

// Gas at rest in the 8 x 8 x 8 column of spacing kRestDx, closed on top as
// well (nothing should move, the pressure stays 1).
constexpr double kRestDx = 0.01;
constexpr int kRestN = 8;
constexpr double kRestL = kRestN * kRestDx;
ParsedDeck rest_column(const std::string& wall_extra, const std::string& numerics_extra, const char* name) {
  return parse_run_spec(column_deck(kRestDx, kRestN, kRestL, 0.0, 1.0,
                                    "[[symmetry_planes]]\naxis = \"z\"\nposition = " + fmt::format("{}", kRestL) +
                                        "\nside = \"below\"",
                                    wall_extra, numerics_extra),
                        name);
}

}  // namespace

TEST(SensorWall, GasAtRestPushesWithPTimesArea) {
  const double L = kRestL;
  // the middle cell is exactly the column's footprint with map = "cell"
  ParsedDeck pd = rest_column("map = \"cell\"", "", "rest.toml");
  ASSERT_TRUE(pd.spec.wall.has_value());
  Simulation<Geom3D> sim(pd.spec);
  sim.solver->initialise();
  ASSERT_NE(sim.solver->wall_accelerations(), nullptr);
  SensorRecorder<3> sensor(pd.spec);
  ASSERT_TRUE(sensor.enabled());
  sensor.record(0.0, sim.particles, *sim.solver->wall_accelerations());
  // p A with p = 1, A = L^2. Tolerance 3 %: the mirrored lattice continues the
  // real one, so the only error is the kernel sum of the discrete lattice
  // (a fraction of a percent at h = 1.3 dx)
  std::cout << fmt::format("at rest, t = 0: -R_z / (p A) = {:.5f}, R_x = {:.2e}, R_y = {:.2e}, middle cell P = {:.5f}\n",
                           -sensor.force()[2] / (L * L), sensor.force()[0], sensor.force()[1],
                           sensor.cell_pressure()[4]);
  EXPECT_NEAR(sensor.force()[2], -L * L, 0.03 * L * L);
  EXPECT_NEAR(sensor.force()[0], 0.0, 1e-9 * L * L);  // frictionless: mirror pairs cancel in-plane
  EXPECT_NEAR(sensor.force()[1], 0.0, 1e-9 * L * L);
  // middle cell (the footprint): P = R / A_cell where A_cell = L^2 = A
  EXPECT_NEAR(sensor.cell_pressure()[4], 1.0, 0.03);
  // moment about the column axis point (L/2, L/2, 0): the pressure is
  // uniform, so M vanishes (lattice symmetric about the centre)
  EXPECT_NEAR(sensor.moment()[0], 0.0, 1e-9 * L * L * L);
  EXPECT_NEAR(sensor.moment()[1], 0.0, 1e-9 * L * L * L);
  // 20 steps: the gas stays at rest. |v| < 1e-6 c: the set-up is in
  // equilibrium to round-off apart from the lattice kernel-sum error
  for (int s = 0; s < 20; ++s) ASSERT_TRUE(sim.solver->step()) << sim.solver->failure().reason;
  double vmax = 0.0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i) vmax = std::max(vmax, norm(sim.particles.v[i]));
  EXPECT_LT(vmax, 1e-6 * std::sqrt(1.4)) << "max |v| " << vmax;
  sensor.record(sim.solver->time(), sim.particles, *sim.solver->wall_accelerations());
  std::cout << fmt::format("at rest, 20 steps: max |v| = {:.2e} (c = 1.18), -R_z / (p A) = {:.5f}\n", vmax,
                           -sensor.force()[2] / (L * L));
  EXPECT_NEAR(sensor.force()[2], -L * L, 0.03 * L * L);
  EXPECT_EQ(sim.solver->wall_reflected(), 0u);
}

TEST(SensorWall, MomentAboutAnOffsetCentre) {
  // the same column at rest, the sensor centre moved by (e_x, e_y) = (0.02,
  // -0.01) (the 3 L plate still covers every ghost): M = r x R with r the
  // column centre relative to the sensor centre, M_x = r_y R_z, M_y = -r_x R_z
  // (the in-plane forces cancel to round-off, so 1e-9 relative)
  const double dx = 0.01;
  const int n = 8;
  const double L = n * dx, ex = 0.02, ey = -0.01;
  std::string d = column_deck(dx, n, L, 0.0, 1.0,
                              "[[symmetry_planes]]\naxis = \"z\"\nposition = " + fmt::format("{}", L) +
                                  "\nside = \"below\"");
  const std::string c0 = fmt::format("center = [{}, {}, 0]", 0.5 * L, 0.5 * L);
  d.replace(d.find(c0), c0.size(), fmt::format("center = [{}, {}, 0]", 0.5 * L + ex, 0.5 * L + ey));
  ParsedDeck pd = parse_run_spec(d, "offset.toml");
  Simulation<Geom3D> sim(pd.spec);
  sim.solver->initialise();
  SensorRecorder<3> sensor(pd.spec);
  sensor.record(0.0, sim.particles, *sim.solver->wall_accelerations());
  const double Rz = sensor.force()[2];
  EXPECT_NEAR(Rz, -L * L, 0.03 * L * L);
  EXPECT_NEAR(sensor.moment()[0], -ey * Rz, 1e-9 * std::abs(Rz) * L);
  EXPECT_NEAR(sensor.moment()[1], ex * Rz, 1e-9 * std::abs(Rz) * L);
  EXPECT_NEAR(sensor.moment()[2], 0.0, 1e-9 * std::abs(Rz) * L);
}

TEST(SensorWall, PlanarShockReflectsWithExactPressure) {
  const Reflection r = planar_reflection("");
  // 5 %: the issue's tolerance for a resolved planar reflection (wall heating
  // disturbs the density next to the wall, not the pressure)
  EXPECT_NEAR(r.p_mean / r.p_star, 1.0, 0.05) << "wall pressure " << r.p_mean << " exact " << r.p_star;
  RecordProperty("wall_pressure_over_exact", fmt::format("{:.4f}", r.p_mean / r.p_star));
  std::cout << fmt::format("reflected pressure: SPH wall mean {:.5f}, exact p* {:.5f}, ratio {:.4f}\n", r.p_mean,
                           r.p_star, r.p_mean / r.p_star);
}

// The second wall model, fixed boundary particles with the fluid's pressure
// extrapolated onto them (docs/theory/sensor.md 2.2; Adami, Hu & Adams 2012):
// the same two checks as the mirror wall, same tolerances.
TEST(SensorWallBoundaryParticles, GasAtRestStaysAtRest) {
  const double L = kRestL;
  ParsedDeck pd = rest_column("model = \"boundary_particles\"", "", "rest_bp.toml");
  ASSERT_EQ(pd.spec.numerics.wall_model, WallModel::boundary_particles);
  Simulation<Geom3D> sim(pd.spec);
  sim.solver->initialise();
  SensorRecorder<3> sensor(pd.spec);
  sensor.record(0.0, sim.particles, *sim.solver->wall_accelerations());
  const double push0 = -sensor.force()[2] / (L * L);
  // 40 steps (about 1.5 sound crossings of h): with the extrapolated wall
  // pressure the first layer is pushed by the pressure it has, so the gas is
  // in equilibrium up to the kernel sums of a half-space lattice: max |v|
  // below 1 % of c (the mirror wall: 1e-6 c, being an exact image)
  for (int s = 0; s < 40; ++s) ASSERT_TRUE(sim.solver->step()) << sim.solver->failure().reason;
  double vmax = 0.0;
  for (std::size_t i = 0; i < sim.particles.size(); ++i) vmax = std::max(vmax, norm(sim.particles.v[i]));
  sensor.record(sim.solver->time(), sim.particles, *sim.solver->wall_accelerations());
  const double push = -sensor.force()[2] / (L * L);
  std::cout << fmt::format("boundary particles at rest: -R_z / (p A) = {:.5f} at t = 0, {:.5f} after 40 steps; "
                           "max |v| = {:.2e} (c = 1.18); energy error {:.2e}\n",
                           push0, push, vmax, sim.solver->energy_error());
  EXPECT_NEAR(push0, 1.0, 0.03);
  EXPECT_NEAR(push, 1.0, 0.03);
  EXPECT_LT(vmax, 0.01 * std::sqrt(1.4));
  EXPECT_NEAR(sensor.force()[0], 0.0, 1e-9 * L * L);
  EXPECT_NEAR(sensor.force()[1], 0.0, 1e-9 * L * L);
}

TEST(SensorWallBoundaryParticles, PlanarShockReflectsWithExactPressure) {
  const Reflection r = planar_reflection("model = \"boundary_particles\"");
  std::cout << fmt::format("boundary particles, reflected pressure: SPH wall mean {:.5f}, exact p* {:.5f}, ratio "
                           "{:.4f}; energy error {:.2e}; reflected at the wall {}\n",
                           r.p_mean, r.p_star, r.p_mean / r.p_star, r.energy_error, r.reflected);
  EXPECT_NEAR(r.p_mean / r.p_star, 1.0, 0.05) << "wall pressure " << r.p_mean << " exact " << r.p_star;
}

// The lattice of cases/sensor-75g: boundary-particle sites 1.5 times the
// particle spacing with h = 2 dx, so h / spacing = 1.33 as there (sites at
// h_max / h_factor, the products arriving with h at h_max; docs/theory/sensor.md
// 2.2). The push of gas at rest within 3 % of p A as on the particles' own
// lattice (here it is the kernel sum of an unmatched half-space lattice), the
// reflected pressure within 5 % of the exact one; the gas at rest is no
// longer an exact equilibrium (below).
TEST(SensorWallBoundaryParticles, CoarserLatticeAtTheCasesRatio) {
  const double L = kRestL;
  ParsedDeck pd = rest_column("model = \"boundary_particles\"\nspacing = " + fmt::format("{}", 1.5 * kRestDx),
                              "h_factor = 2.0", "rest_bp_coarse.toml");
  Simulation<Geom3D> sim(pd.spec);
  sim.solver->initialise();
  SensorRecorder<3> sensor(pd.spec);
  sensor.record(0.0, sim.particles, *sim.solver->wall_accelerations());
  const double push0 = -sensor.force()[2] / (L * L);
  // 300 steps, about 4 sound crossings of the column: the gas next to the
  // unmatched lattice moves, but stays below 3 % of c (measured: at most
  // 2.7 % of c over 400 steps, not growing); bound 5 % of c, and
  // the last third no more than 1.5 times the first (bounded, not unstable)
  double v_first = 0.0, v_last = 0.0;
  for (int s = 0; s < 300; ++s) {
    ASSERT_TRUE(sim.solver->step()) << sim.solver->failure().reason;
    double vm = 0.0;
    for (std::size_t i = 0; i < sim.particles.size(); ++i) vm = std::max(vm, norm(sim.particles.v[i]));
    double& window = s < 100 ? v_first : v_last;
    window = std::max(window, vm);
  }
  const double vmax = std::max(v_first, v_last);
  const Reflection r = planar_reflection("model = \"boundary_particles\"\nspacing = 0.0075", "h_factor = 2.0");
  std::cout << fmt::format("boundary particles, sites 1.5 dx, h = 2 dx: at rest -R_z / (p A) = {:.5f}, max |v| "
                           "{:.2e} (steps 1-100) {:.2e} (101-300); reflected pressure ratio {:.4f} (exact p* {:.5f}), "
                           "energy error {:.2e}\n",
                           push0, v_first, v_last, r.p_mean / r.p_star, r.p_star, r.energy_error);
  EXPECT_NEAR(push0, 1.0, 0.03);
  EXPECT_LT(vmax, 0.05 * std::sqrt(1.4));
  EXPECT_LT(v_last, 1.5 * v_first);
  EXPECT_NEAR(r.p_mean / r.p_star, 1.0, 0.05) << "wall pressure " << r.p_mean << " exact " << r.p_star;
}

TEST(SensorWall, BadNormalNamesTheKey) {
  std::string d = column_deck(0.01, 4, 0.04, 0.0, 1.0, "");
  d.replace(d.find("normal = [0, 0, 1]"), 18, "normal = [0, 1, 1]");
  try {
    parse_run_spec(d, "wall.toml");
    FAIL() << "no error";
  } catch (const io::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("wall.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wall.normal"), std::string::npos) << e.what();
  }
}

TEST(SensorWall, RecorderArithmeticOnKnownForces) {
  // two particles with prescribed wall accelerations: R, M about the centre,
  // the cell each falls in, running maxima and trapezoidal impulses are exact
  // sums (tolerance: round-off)
  RunSpec spec;
  spec.geometry = "3d";
  spec.dim = 3;
  WallSpec w;
  w.center = {1.0, 2.0, 0.5};
  w.axis = 2;
  w.side = +1;
  w.size[0] = 0.4;  // x in [0.8, 1.2], 2 cells of 0.2
  w.size[1] = 0.2;  // y in [1.9, 2.1], 1 cell
  w.nx = 2;
  w.ny = 1;
  w.footprint_map = false;  // each push into the cell below the particle
  spec.wall = w;
  Particles<3> P;
  P.resize(3);
  P.x[0] = Vec<3>{{0.9, 2.05, 0.51}};
  P.x[1] = Vec<3>{{1.15, 1.95, 0.52}};
  P.x[2] = Vec<3>{{1.5, 2.0, 0.51}};  // beside the plate: in R and M, no cell
  for (int i = 0; i < 3; ++i) P.m[i] = 2.0, P.active[i] = 1;
  std::vector<Vec<3>> acc = {Vec<3>{{0.0, 0.0, 3.0}}, Vec<3>{{0.5, 0.0, 1.0}}, Vec<3>{{0.0, 0.0, 0.25}}};
  SensorRecorder<3> s(spec);
  s.record(0.0, P, acc);
  // f = m a; R = -sum f
  EXPECT_DOUBLE_EQ(s.force()[0], -1.0);
  EXPECT_DOUBLE_EQ(s.force()[2], -(6.0 + 2.0 + 0.5));
  // M = sum (x - c) x (-f)
  Vec<3> M{};
  for (int i = 0; i < 3; ++i) {
    Vec<3> r, f = -(P.m[i] * acc[i]);
    for (int k = 0; k < 3; ++k) r[k] = P.x[i][k] - w.center[k];
    M += Vec<3>{{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]}};
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.moment()[k], M[k], 1e-14);
  const double A = 0.2 * 0.2;
  EXPECT_NEAR(s.cell_area(), A, 1e-15);
  EXPECT_NEAR(s.cell_pressure()[0], 6.0 / A, 1e-12);
  EXPECT_NEAR(s.cell_pressure()[1], 2.0 / A, 1e-12);
  // second sample, halved: maxima stay at t = 0, impulses are trapezoids
  for (auto& a : acc) a = 0.5 * a;
  s.record(0.1, P, acc);
  EXPECT_NEAR(s.cell_max()[0].value, 6.0 / A, 1e-12);
  EXPECT_EQ(s.cell_max()[0].time, 0.0);
  EXPECT_NEAR(s.cell_impulse()[0], 0.5 * (6.0 + 3.0) / A * 0.1, 1e-12);
  EXPECT_NEAR(s.total_impulse(), 0.5 * (8.5 + 4.25) * 0.1, 1e-12);
}

TEST(SensorWall, CrossingsPutBackOnlyOnThePlate) {
  // wall z = 0 over x, y in [0, 1], band 0.1: a particle just behind the
  // plate is mirrored; one beside it or deeper than the band is not
  SymmetryPlane pl{2, 0.0, +1};
  pl.lo[0] = 0.0, pl.hi[0] = 1.0, pl.lo[1] = 0.0, pl.hi[1] = 1.0;
  pl.band = 0.1;
  Particles<3> P;
  P.resize(3);
  P.x[0] = Vec<3>{{0.5, 0.5, -0.01}};
  P.x[1] = Vec<3>{{1.5, 0.5, -0.01}};
  P.x[2] = Vec<3>{{0.5, 0.5, -0.5}};
  for (int i = 0; i < 3; ++i) P.active[i] = 1, P.v[i] = Vec<3>{{0.0, 0.0, -1.0}}, P.h[i] = 0.01;
  EXPECT_EQ(reflect_crossings(P, {pl}), 1u);
  EXPECT_DOUBLE_EQ(P.x[0][2], 0.01);
  EXPECT_DOUBLE_EQ(P.v[0][2], 1.0);
  EXPECT_DOUBLE_EQ(P.x[1][2], -0.01);
  EXPECT_DOUBLE_EQ(P.x[2][2], -0.5);
  // ghosts: only the plate's particles near the plane are mirrored
  P.x[0] = Vec<3>{{0.5, 0.5, 0.01}};
  P.x[1] = Vec<3>{{1.5, 0.5, 0.01}};
  P.x[2] = Vec<3>{{0.5, 0.5, 0.5}};
  const auto src = append_mirror_ghosts(P, {pl}, 2.0);
  ASSERT_EQ(src.size(), 1u);
  EXPECT_EQ(src[0], 0u);
  EXPECT_DOUBLE_EQ(P.x[3][2], -0.01);
}

TEST(SensorWall, FootprintMapSpreadsThePushOverTheKernel) {
  // the cumulative of the 1-D cubic B-spline (driver/sensor_footprint.hpp)
  EXPECT_DOUBLE_EQ(sensor::m4_cumulative(-2.5), 0.0);
  EXPECT_DOUBLE_EQ(sensor::m4_cumulative(0.0), 0.5);
  EXPECT_DOUBLE_EQ(sensor::m4_cumulative(2.0), 1.0);
  auto spline = [](double q) {
    const double s = std::abs(q);
    return s < 1.0 ? (std::pow(2.0 - s, 3) - 4.0 * std::pow(1.0 - s, 3)) / 6.0 : s < 2.0 ? std::pow(2.0 - s, 3) / 6.0 : 0.0;
  };
  for (double q : {-1.7, -0.4, 0.3, 1.0, 1.4}) {
    const double e = 1e-6;
    EXPECT_NEAR((sensor::m4_cumulative(q + e) - sensor::m4_cumulative(q - e)) / (2 * e), spline(q), 1e-8) << q;
  }
  // one particle in the middle of a 9 x 9 plate of 0.1 cells, h = 0.15: its
  // normal push is shared among the cells it reaches, symmetrically about it,
  // and the map integrates to the push; one beside the plate gives the edge
  // cells part of its push
  RunSpec spec;
  spec.geometry = "3d";
  spec.dim = 3;
  WallSpec w;
  w.center = {0.0, 0.0, 0.0};
  w.axis = 2;
  w.side = +1;
  w.size[0] = w.size[1] = 0.9;
  w.nx = w.ny = 9;
  spec.wall = w;
  Particles<3> P;
  P.resize(1);
  P.x[0] = Vec<3>{{0.0, 0.0, 0.02}};
  P.m[0] = 1.0, P.h[0] = 0.15, P.active[0] = 1;
  std::vector<Vec<3>> acc = {Vec<3>{{0.0, 0.0, 5.0}}};
  SensorRecorder<3> s(spec);
  s.record(0.0, P, acc);
  const auto& p = s.cell_pressure();
  const double A = s.cell_area();
  double sum = 0.0;
  for (double v : p) sum += v * A;
  EXPECT_NEAR(sum, 5.0, 1e-12);
  auto at = [&](int i, int j) { return p[static_cast<std::size_t>(j * 9 + i)]; };
  EXPECT_NEAR(at(3, 4), at(5, 4), 1e-12);
  EXPECT_NEAR(at(4, 3), at(4, 5), 1e-12);
  EXPECT_NEAR(at(3, 4), at(4, 3), 1e-12);
  EXPECT_NEAR(at(3, 3), at(5, 5), 1e-12);
  EXPECT_GT(at(4, 4), at(3, 4));
  EXPECT_GT(at(3, 4), at(3, 3));
  EXPECT_GT(at(1, 4), 0.0);   // the cell [-0.35, -0.25] is partly within 2 h = 0.3
  EXPECT_EQ(at(0, 4), 0.0);   // [-0.45, -0.35] is beyond it
  // the share of the middle cell is the square of the spline's integral over [-0.05, 0.05]
  const double w1 = sensor::m4_cumulative(0.05 / 0.15) - sensor::m4_cumulative(-0.05 / 0.15);
  EXPECT_NEAR(at(4, 4) * A, 5.0 * w1 * w1, 1e-12);
  // h below the cell size: the footprint is one cell wide at least (the PCS
  // assignment of Hockney & Eastwood), so the middle cell gets (F(1/2) - F(-1/2))^2
  P.h[0] = 0.01;
  s.record(0.5, P, acc);
  const double w0 = sensor::m4_cumulative(0.5) - sensor::m4_cumulative(-0.5);
  EXPECT_NEAR(s.cell_pressure()[40] * A, 5.0 * w0 * w0, 1e-12);
  P.h[0] = 0.15;
  // a particle 0.05 beside the plate's edge x = 0.45: the edge column gets
  // what of its footprint lies on the plate (the cumulative below 0.45), the
  // moment and force still count it whole
  P.x[0] = Vec<3>{{0.5, 0.0, 0.02}};
  s.record(1.0, P, acc);
  sum = 0.0;
  for (double v : s.cell_pressure()) sum += v * A;
  EXPECT_NEAR(sum, 5.0 * sensor::m4_cumulative(-0.05 / 0.15), 1e-12);
  EXPECT_NEAR(s.force()[2], -5.0, 1e-12);
}
