#pragma once
// A random particle cloud for the neighbour-search tests: n points uniform
// in the unit cube, h = h_of(u) for a uniform u in [0, 1) drawn after each
// point's coordinates, particle i inactive when i % every == at.
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "blastsph/core/vec.hpp"

template <int D>
struct RandomCloud {
  std::vector<blastsph::Vec<D>> x;
  std::vector<double> h;
  std::vector<int32_t> active;
};

template <int D, class HOf>
RandomCloud<D> random_cloud(std::size_t n, unsigned seed, HOf h_of, std::size_t every, std::size_t at) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomCloud<D> c{std::vector<blastsph::Vec<D>>(n), std::vector<double>(n), std::vector<int32_t>(n, 1)};
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < D; ++k) c.x[i][k] = u(rng);
    c.h[i] = h_of(u(rng));
    if (i % every == at) c.active[i] = 0;
  }
  return c;
}
