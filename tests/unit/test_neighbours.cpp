// Neighbour search against brute force on random clouds with varying h,
// including a 100x spread of h (expanding products next to water), and the
// space-filling-curve permutation.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "blastsph/core/neighbours.hpp"
#include "random_cloud.hpp"

using namespace blastsph;

namespace {

template <int D>
void compare_with_brute_force(std::size_t n, double h_lo, double h_hi, bool log_h, unsigned seed) {
  const auto [x, h, active] = random_cloud<D>(
      n, seed, [&](double u) { return log_h ? h_lo * std::pow(h_hi / h_lo, u) : h_lo + (h_hi - h_lo) * u; }, 17, 3);
  NeighbourSearch<D> ns;
  ns.build(x, h, active, 2.0);
  auto ref = brute_force_neighbours<D>(x, h, 2.0);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<uint32_t> got(ns.begin(i), ns.end(i));
    std::sort(got.begin(), got.end());
    std::vector<uint32_t> want;
    if (active[i])
      for (uint32_t j : ref[i])
        if (active[j]) want.push_back(j);
    ASSERT_EQ(got, want) << "particle " << i;
    pairs += got.size();
  }
  EXPECT_GT(pairs, n);  // the clouds are dense enough to have neighbours
}

}  // namespace

TEST(Neighbours, BruteForce1D) { compare_with_brute_force<1>(2000, 1e-4, 1e-3, false, 1); }
TEST(Neighbours, BruteForce2D) { compare_with_brute_force<2>(3000, 2e-3, 2e-2, false, 2); }
TEST(Neighbours, BruteForce3D) { compare_with_brute_force<3>(4000, 0.01, 0.05, false, 3); }
TEST(Neighbours, HundredfoldSpreadOfH2D) { compare_with_brute_force<2>(3000, 1e-3, 1e-1, true, 4); }
TEST(Neighbours, HundredfoldSpreadOfH3D) { compare_with_brute_force<3>(3000, 3e-3, 3e-1, true, 5); }

TEST(Neighbours, SpaceFillingCurveIsPermutationAndLocal) {
  constexpr int D = 3;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 5000;
  std::vector<Vec<D>> x(n);
  std::vector<int32_t> active(n, 1);
  for (auto& p : x)
    for (int k = 0; k < D; ++k) p[k] = u(rng);
  active[10] = 0;
  auto order = space_filling_curve_order<D>(x, active);
  std::vector<uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(sorted[k], k);
  EXPECT_EQ(order.back(), 10u);  // inactive last
  // consecutive particles along the curve are close: mean step much smaller
  // than the mean distance between random points (~0.66 in a unit cube)
  double mean_step = 0;
  for (std::size_t k = 1; k + 1 < n; ++k) mean_step += norm(x[order[k]] - x[order[k - 1]]);
  mean_step /= static_cast<double>(n - 2);
  EXPECT_LT(mean_step, 0.15);
}
