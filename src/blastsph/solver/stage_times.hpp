#pragma once
/// \file stage_times.hpp
/// Wall-clock seconds per named stage of the step.
#include <array>

namespace blastsph {

struct StageTimes {
  static constexpr int count = 7;
  static constexpr std::array<const char*, count> names = {
      "reorder", "neighbours", "density", "eos", "rates", "integrate", "guards"};
  std::array<double, count> seconds{};
  /// Pair evaluations of the Cartesian rates stage (a pair evaluated once
  /// for both particles counts once; docs/performance.md): the work the
  /// roofline divides by.
  double pair_evaluations = 0.0;
  /// Of those, the evaluations that also added the pair's other half (an
  /// in-block pair of the block-symmetric loop): their flops include the
  /// second particle's sums (docs/performance.md, "Flops per pair").
  double pair_both_halves = 0.0;
};

}  // namespace blastsph
