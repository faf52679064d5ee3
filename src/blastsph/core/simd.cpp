#include "blastsph/core/simd.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace blastsph {

bool cpu_has_avx512() {
#ifdef BLASTSPH_HAVE_AVX512
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  }();
  return yes;
#else
  return false;
#endif
}

namespace {
/// Whether the environment variable `name` is "off".
bool env_off(const char* name) {
  const char* env = std::getenv(name);
  return env && std::strcmp(env, "off") == 0;
}

std::atomic<bool>& avx512_flag() {
  static std::atomic<bool> on{cpu_has_avx512() && !env_off("BLASTSPH_SIMD")};
  return on;
}

std::atomic<bool>& cluster_flag() {
  static std::atomic<bool> on{!env_off("BLASTSPH_CLUSTERS")};
  return on;
}
}  // namespace

bool use_avx512() { return avx512_flag().load(std::memory_order_relaxed); }

void set_avx512(bool on) { avx512_flag().store(on && cpu_has_avx512(), std::memory_order_relaxed); }

bool use_cluster_pairs() { return cluster_flag().load(std::memory_order_relaxed); }

void set_cluster_pairs(bool on) { cluster_flag().store(on, std::memory_order_relaxed); }

}  // namespace blastsph
