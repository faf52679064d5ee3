#pragma once
/// \file simd.hpp
/// AVX-512 forms of the hot loops (the neighbour query's row scan, the
/// block-symmetric pair sums; docs/performance.md, "Vector loops") are
/// compiled into every x86-64 build with GCC or Clang, each function marked
/// for the AVX-512 instruction set, and chosen at run time when the CPU has
/// it: a portable (package) build runs them on a machine that has AVX-512
/// and the scalar loops elsewhere. Setting the environment variable
/// BLASTSPH_SIMD=off forces the scalar loops (for comparisons; results
/// agree to rounding, the sums coming in another order).
#if (defined(__x86_64__) || defined(_M_X64)) && (defined(__GNUC__) || defined(__clang__))
// GCC 12's AVX-512 headers trip -W(maybe-)uninitialized on their own
// _mm512_undefined_pd (a self-initialised value; GCC bug 105593): silenced
// for the header's lines only
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#define BLASTSPH_HAVE_AVX512 1
#define BLASTSPH_AVX512 __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,avx2,fma,popcnt")))
#endif

namespace blastsph {

/// True when the AVX-512 loops are compiled in, the CPU has AVX-512F/VL/BW/DQ
/// and BLASTSPH_SIMD is not "off" (decided at the first call), unless
/// set_avx512(false) was called since.
bool use_avx512();

/// Whether the CPU can run the AVX-512 loops at all (compiled in, CPU flags).
bool cpu_has_avx512();

/// Turn the AVX-512 loops off (false) or back on (true, only where
/// cpu_has_avx512()): for tests and benchmarks that compare the two forms.
/// Takes effect at the next neighbour build and force stage.
void set_avx512(bool on);

/// Whether the 3D fluid's vector force loop takes clusters of eight
/// particles (solver/cluster_pairs_avx512.hpp) rather than one particle at
/// a time (solver/block_pairs_avx512.hpp): true unless BLASTSPH_CLUSTERS=off
/// was in the environment or set_cluster_pairs(false) was called; only
/// where the AVX-512 loops run (use_avx512()).
bool use_cluster_pairs();
void set_cluster_pairs(bool on);

}  // namespace blastsph
