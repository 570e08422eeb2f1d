#pragma once
/// \file
/// \brief The machine's attainable peaks on one core, as yardsticks the kernel benchmarks
/// divide by: FMA throughput of this build's widest batch (fma_peak_flops) and a
/// STREAM-style triad's bandwidth (triad_bytes_per_second). Each is measured once per
/// process, the first time it is asked for (about 0.1 s), so a benchmark's JSON carries
/// its own fraction of what the machine gave in the same run.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>
#include <xsimd/xsimd.hpp>

namespace squall::bench {

/// \brief FLOP/s of `n` rounds of 12 independent chains of xsimd::fma on this build's
/// batch (AVX2 + FMA by default, AVX-512 with -march=native): 12 chains cover the FMA
/// latency times the pipes of current x86 cores (4 cycles x 2), so the loop runs at the
/// pipes' throughput; 2 FLOPs per lane per FMA.
inline double fma_flops(std::int64_t n) {
  using B = xsimd::batch<double>;
  constexpr int chains = 12;
  B acc[chains];
  for (int c = 0; c < chains; ++c) acc[c] = B(1.0 + 1e-3 * c);
  const B a(0.999999), b(1e-7);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t r = 0; r < n; ++r)
    for (int c = 0; c < chains; ++c) acc[c] = xsimd::fma(acc[c], a, b);
  const auto t1 = std::chrono::steady_clock::now();
  for (int c = 0; c < chains; ++c) benchmark::DoNotOptimize(acc[c]);
  return double(n) * chains * 2.0 * double(B::size) / std::chrono::duration<double>(t1 - t0).count();
}

/// \brief The best of fma_flops rounds of about 1.5 ms over 0.3 s, measured once. (The
/// core's clock ramps up over the first tens of ms of load: five rounds of 6 ms taken
/// at a process's start gave 42 GFLOP/s where the fma_peak benchmark gives 72.)
inline double fma_peak_flops() {
  static const double peak = [] {
    double best = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(300))
      best = std::max(best, fma_flops(std::int64_t(1) << 20));
    return best;
  }();
  return peak;
}

/// \brief One STREAM triad a[i] = b[i] + 3 c[i] (the memory_triad_bandwidth benchmark's
/// loop as well).
inline void triad(std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  const std::size_t n = a.size();
  double* __restrict pa = a.data();
  const double* __restrict pb = b.data();
  const double* __restrict pc = c.data();
  for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + 3.0 * pc[i];
  benchmark::DoNotOptimize(a.data());
  benchmark::ClobberMemory();
}

/// \brief Bytes per second of one triad over 3 arrays of n doubles (STREAM's count: 2
/// reads and 1 write, the write-allocate read not counted).
inline double triad_bytes_per_second(std::vector<double>& a, const std::vector<double>& b,
                                     const std::vector<double>& c) {
  const std::size_t n = a.size();
  const auto t0 = std::chrono::steady_clock::now();
  triad(a, b, c);
  const auto t1 = std::chrono::steady_clock::now();
  return double(3 * n * sizeof(double)) / std::chrono::duration<double>(t1 - t0).count();
}

/// \brief The best of 10 triads over 3 x 64 MiB (far beyond the caches), measured once.
inline double triad_peak_bytes_per_second() {
  static const double peak = [] {
    const std::size_t n = std::size_t(8) << 20;
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    double best = 0.0;
    for (int k = 0; k < 10; ++k) best = std::max(best, triad_bytes_per_second(a, b, c));
    return best;
  }();
  return peak;
}

}  // namespace squall::bench
