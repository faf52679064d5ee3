// blastsph_machine_peak: this machine's measured double-precision FMA rate and
// memory bandwidth, for bench/roofline (docs/performance.md).
//
// FMA: every thread runs kChains independent chains of a = a * b + c on
// vectors of kLanes doubles (GCC vector extension, compiled with -march=native
// so a vector is one AVX-512 or AVX2 register); enough chains to hide the FMA
// latency. 2 flops per FMA per lane.
// Bandwidth: the STREAM triad a[i] = b[i] + s c[i] (McCalpin, "Memory bandwidth
// and machine balance", 1995), 3 x 8 bytes per element counted (write-allocate
// traffic not counted, as STREAM does), arrays far larger than the caches.
// Prints one JSON object; the best of --repeats runs of each.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr int kLanes = 8;   // 512 bits; on AVX2 the compiler splits a vector in two
constexpr int kChains = 16;
using vd = double __attribute__((vector_size(kLanes * sizeof(double))));

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// returns flops per second over all threads
double fma_rate(long iters) {
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel reduction(+ : sink)
  {
    vd a[kChains];
    vd b, c;
    for (int l = 0; l < kLanes; ++l) {
      b[l] = 0.999999 + 1e-9 * omp_get_thread_num();
      c[l] = 1e-7;
    }
    for (int k = 0; k < kChains; ++k)
      for (int l = 0; l < kLanes; ++l) a[k][l] = 1.0 + 0.01 * k + 0.001 * l;
    for (long it = 0; it < iters; ++it) {
#pragma GCC unroll 16
      for (int k = 0; k < kChains; ++k) a[k] = a[k] * b + c;
      asm volatile("" : "+x"(b));  // keep the loop from being folded
    }
    for (int k = 0; k < kChains; ++k)
      for (int l = 0; l < kLanes; ++l) sink += a[k][l];
  }
  const double s = seconds_since(t0);
  if (sink == 42.0) std::puts("");  // use the result
  return 2.0 * kLanes * kChains * static_cast<double>(iters) * omp_get_max_threads() / s;
}

double triad_bandwidth(std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  const long n = static_cast<long>(a.size());
  const double s = 3.0;
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
  const double t = seconds_since(t0);
  return 3.0 * 8.0 * static_cast<double>(n) / t;
}

}  // namespace

int main(int argc, char** argv) {
  long mib = 256;  // per array
  int repeats = 5;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string a = argv[k];
    if (a == "--mib") mib = std::atol(argv[k + 1]);
    else if (a == "--repeats") repeats = std::atoi(argv[k + 1]);
  }
  double fma = 0.0, bw = 0.0;
  for (int r = 0; r < repeats; ++r) fma = std::max(fma, fma_rate(20'000'000));
  const long n = mib * 1024 * 1024 / 8;
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;  // first touch by the owning thread
  for (int r = 0; r < repeats; ++r) bw = std::max(bw, triad_bandwidth(a, b, c));
  std::printf("{\"threads\": %d, \"fma_gflops\": %.2f, \"triad_gb_per_s\": %.2f, \"array_mib\": %ld, \"repeats\": %d}\n",
              omp_get_max_threads(), fma * 1e-9, bw * 1e-9, mib, repeats);
  return a[n / 2] == 7.0 ? 0 : 1;  // b + 3 c = 7: the triad ran
}
