#pragma once
/// \file block_sums.hpp
/// The per-particle sums of the block-symmetric force loop
/// (stage_rates_blocks.hpp) as one 64-byte record per particle of the
/// block: the acceleration components [0, D), de, the continuity sum
/// sum_j m_j/rho_j v_ij . grad W, the largest viscous mu, and padding. One
/// record per particle lets the vector loop (block_pairs_avx512.hpp) add a
/// pair's whole j half with one load, one masked add and one store.
#include <cstddef>

namespace blastsph {

constexpr std::size_t kSumStride = 8;  ///< doubles per record
constexpr std::size_t kSumDe = 3;      ///< offset of de (after up to 3 components)
constexpr std::size_t kSumCont = 4;    ///< offset of the continuity sum
constexpr std::size_t kSumMu = 5;      ///< offset of mu_max

}  // namespace blastsph
