// The AVX-512 forms of the neighbour query and of the block-symmetric pair
// sums (core/simd.hpp, docs/performance.md "Vector loops") against the
// scalar loops on the same particles. The query must give the same lists
// bit for bit (same arithmetic, no fused adds), also on a lattice whose
// spacing puts neighbours exactly at the cut-off. The pair sums come in
// another order (eight partial sums) and the vector form fuses
// multiply-adds, so they agree to rounding: the test bound 1e-11 of the
// largest value of each rate over the cloud is ~10^4 times the rounding of
// ~100 terms and far below any wrong or missing term (O(1) of a term).
// Skipped on a CPU without AVX-512 (the scalar loops are then the only ones).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "blastsph/core/geometry.hpp"
#include "blastsph/core/kernel.hpp"
#include "blastsph/core/neighbours.hpp"
#include "blastsph/core/simd.hpp"
#include "blastsph/materials/material.hpp"
#include "blastsph/solver/stage_rates.hpp"
#include "random_cloud.hpp"

using namespace blastsph;

namespace {

/// Restores the process-wide choice at the end of a test.
struct SimdGuard {
  bool was = use_avx512();
  ~SimdGuard() { set_avx512(was); }
};

template <int D>
std::vector<std::vector<uint32_t>> lists(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                         const std::vector<int32_t>& active, bool simd, bool stored) {
  set_avx512(simd);
  NeighbourSearch<D> ns;
  ns.build(x, h, active, 2.0, stored);
  std::vector<std::vector<uint32_t>> out(x.size());
  std::vector<uint32_t> scratch;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto r = ns.neighbours(i, scratch);
    out[i].assign(r.begin(), r.end());
  }
  return out;
}

template <int D>
void same_lists_random(std::size_t n, unsigned seed) {
  // a tenfold spread of h: several levels
  const auto [x, h, active] = random_cloud<D>(n, seed, [](double u) { return 0.02 * std::pow(10.0, u); }, 13, 5);
  for (bool stored : {true, false}) {
    const auto a = lists<D>(x, h, active, false, stored);
    const auto b = lists<D>(x, h, active, true, stored);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(a[i], b[i]) << "particle " << i << (stored ? " (stored lists)" : " (queries)");
      pairs += a[i].size();
    }
    EXPECT_GT(pairs, 10 * n);
  }
}

}  // namespace

TEST(SimdLoops, QuerySameListsAsScalar) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  SimdGuard g;
  same_lists_random<1>(3000, 11);
  same_lists_random<2>(3000, 12);
  same_lists_random<3>(4000, 13);
}

TEST(SimdLoops, QuerySameListsOnLatticeAtTheCutOff) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  SimdGuard g;
  // cube lattice, spacing 0.1, h = 0.15: 2 h = 3 dx, so the pairs three
  // spacings apart along an axis sit at the cut-off (not neighbours when
  // r^2 rounds to >= (2h)^2, as in the scalar loop)
  std::vector<Vec<3>> x;
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 12; ++b)
      for (int c = 0; c < 12; ++c) x.push_back(Vec<3>{{0.1 * a, 0.1 * b, 0.1 * c}});
  const std::vector<double> h(x.size(), 0.15);
  const std::vector<int32_t> active(x.size(), 1);
  const auto a = lists<3>(x, h, active, false, false);
  const auto b = lists<3>(x, h, active, true, false);
  const auto ref = brute_force_neighbours<3>(x, h, 2.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(a[i], b[i]) << "particle " << i;
    std::vector<uint32_t> s = b[i];
    std::sort(s.begin(), s.end());
    ASSERT_EQ(s, ref[i]) << "particle " << i;
  }
}

TEST(SimdLoops, ClusterListsHoldEachMembersList) {
  // the cluster lists (eight consecutive particles, a bit per member) give
  // back every member's list exactly (less the j in [block start, first
  // member]), also for pairs at the cut-off (the
  // lattice of the test above, with some particles inactive and a count of
  // members that is not a multiple of 8)
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  SimdGuard g;
  set_avx512(true);
  std::vector<Vec<3>> x;
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 12; ++b)
      for (int c = 0; c < 12; ++c) x.push_back(Vec<3>{{0.1 * a, 0.1 * b, 0.1 * c}});
  const std::vector<double> h(x.size(), 0.15);
  std::vector<int32_t> active(x.size(), 1);
  for (std::size_t i = 5; i < x.size(); i += 37) active[i] = 0;
  NeighbourSearch<3> ns;
  ns.build(x, h, active, 2.0, true);
  const std::size_t n_members = x.size() - 3;
  const std::size_t block = 64;  // a force loop over blocks of 64: j in [block start, 8c] is left out
  ns.build_clusters(n_members, block);
  ASSERT_TRUE(ns.has_clusters());
  std::size_t pairs = 0;
  for (std::size_t c = 0; 8 * c < n_members; ++c) {
    std::vector<std::vector<uint32_t>> got(8);
    const auto L = ns.cluster(c);
    for (std::size_t a = 0; a < L.n; ++a) {
      ASSERT_NE(L.lanes[a], 0u);
      for (unsigned l = 0; l < 8; ++l)
        if ((L.lanes[a] >> l) & 1u) got[l].push_back(L.j[a]);
    }
    for (std::size_t l = 0; l < 8; ++l) {
      const std::size_t i = 8 * c + l;
      std::vector<uint32_t> want;
      const std::size_t c0 = 8 * c, i0 = c0 / block * block;
      if (i < n_members)
        for (const uint32_t* j = ns.begin(i); j != ns.end(i); ++j)
          if (*j < i0 || *j > c0) want.push_back(*j);
      std::sort(want.begin(), want.end());
      std::sort(got[l].begin(), got[l].end());
      ASSERT_EQ(got[l], want) << "cluster " << c << ", member " << l;
      pairs += want.size();
    }
  }
  EXPECT_GT(pairs, 25 * n_members);
}

namespace {

struct Rates {
  std::vector<Vec<3>> dv;
  std::vector<double> de, drho, dh, mu;
  std::size_t evaluations = 0;
};

/// The three ways the 3D fluid's vector pair loop gets its neighbours
/// (stage_rates_blocks.hpp): a query per cluster of eight (the default run),
/// stored per-particle lists (the per-particle loop), stored cluster lists.
enum class Lists { queried, queried_per_particle, stored, clusters };

template <class K>
Rates rates(Particles<3> P, const std::vector<Material>& mats, const NumericsConfig& cfg, bool simd,
            Lists lists = Lists::queried) {
  set_avx512(simd);
  set_cluster_pairs(lists != Lists::queried_per_particle);
  NeighbourSearch<3> ns;
  ns.build(P.x, P.h, P.active, 2.0, lists == Lists::stored || lists == Lists::clusters);
  if (lists == Lists::clusters) {
    ns.build_clusters(P.size(), pair_block_size(P.size()));
    EXPECT_TRUE(ns.has_clusters());
  }
  Rates r;
  r.evaluations = stage_rates<Geom3D, K>(P, ns, mats, cfg, P.size()).evaluations;
  set_cluster_pairs(true);
  r.dv = P.dv;
  r.de = P.de;
  r.drho = P.drho;
  r.dh = P.dh;
  r.mu = P.mu_max;
  return r;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

void expect_close(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  const double tol = 1e-11 * std::max(max_abs(a), 1e-300);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], tol) << what << " of particle " << i;
}

/// A cloud of 20^3 jittered lattice points (curve ordered, as the solver
/// keeps them), random velocities (approaching and receding pairs), two
/// materials split at x = 0.5 when `two`.
template <class K>
void same_rates(InterfaceModel iface, EnergyEquation energy, bool two) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n1 = 20;
  const double dx = 1.0 / n1;
  Particles<3> P;
  P.resize(static_cast<std::size_t>(n1 * n1 * n1));
  std::size_t q = 0;
  for (int a = 0; a < n1; ++a)
    for (int b = 0; b < n1; ++b)
      for (int c = 0; c < n1; ++c, ++q) {
        P.x[q] = Vec<3>{{dx * (a + 0.2 * u(rng)), dx * (b + 0.2 * u(rng)), dx * (c + 0.2 * u(rng))}};
        P.v[q] = Vec<3>{{u(rng), u(rng), u(rng)}};
        P.h[q] = 1.3 * dx * (1.0 + 0.1 * u(rng));
        P.rho[q] = 1.0 + 0.1 * u(rng);
        P.p[q] = 1.0 + 0.5 * u(rng);
        P.c[q] = 1.0 + 0.2 * u(rng);
        P.m[q] = dx * dx * dx * (1.0 + 0.1 * u(rng));
        P.mat[q] = two && P.x[q][0] > 0.5 ? 1 : 0;
        P.active[q] = q % 31 == 7 ? 0 : 1;
      }
  P.permute(space_filling_curve_order<3>(P.x, P.active));
  std::vector<Material> mats(two ? 2 : 1);
  NumericsConfig cfg;
  cfg.interface = iface;
  cfg.energy_equation = energy;
  cfg.density = DensityModel::continuity;
  cfg.h_model = physics::HModel::benz;
  const Rates s = rates<K>(P, mats, cfg, false);
  EXPECT_GT(s.evaluations, 20 * P.size());
  EXPECT_GT(max_abs(s.mu), 0.0);  // the viscous branch was taken
  for (const Lists lists : {Lists::queried, Lists::queried_per_particle, Lists::stored, Lists::clusters}) {
    SCOPED_TRACE(lists == Lists::queried                ? "query per cluster"
                 : lists == Lists::queried_per_particle ? "query per particle"
                 : lists == Lists::stored               ? "stored lists"
                                                        : "stored cluster lists");
    const Rates v = rates<K>(P, mats, cfg, true, lists);
    EXPECT_EQ(s.evaluations, v.evaluations);
    for (int k = 0; k < 3; ++k) {
      std::vector<double> a(P.size()), b(P.size());
      for (std::size_t i = 0; i < P.size(); ++i) {
        a[i] = s.dv[i][k];
        b[i] = v.dv[i][k];
      }
      expect_close(a, b, "dv");
    }
    expect_close(s.de, v.de, "de");
    expect_close(s.drho, v.drho, "drho");
    expect_close(s.dh, v.dh, "dh");
    expect_close(s.mu, v.mu, "mu_max");
  }
}

}  // namespace

TEST(SimdLoops, PairSumsMatchScalarCubicSpline) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  SimdGuard g;
  same_rates<kernel::CubicSpline<3>>(InterfaceModel::standard, EnergyEquation::symmetric, false);
}

TEST(SimdLoops, PairSumsMatchScalarWendlandOwnPressure) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  SimdGuard g;
  same_rates<kernel::WendlandC2<3>>(InterfaceModel::standard, EnergyEquation::own_pressure, false);
}

TEST(SimdLoops, PairSumsMatchScalarWithContactPairs) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  SimdGuard g;
  // two materials, contact interface: the pairs across x = 0.5 go back to
  // the scalar contact branch
  same_rates<kernel::CubicSpline<3>>(InterfaceModel::contact, EnergyEquation::symmetric, true);
}
