/// \file
/// \brief The machine's single-core memory bandwidth (a STREAM-style triad, McCalpin),
/// the yardstick the kernel benchmarks are compared against: bytes moved per second for
/// a[i] = b[i] + s c[i] over arrays much larger than the caches (3 x 64 MiB); and its FMA
/// throughput (fma_peak).

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "machine_peak.hpp"

namespace {

void memory_triad_bandwidth(benchmark::State& state) {
  const std::size_t n = std::size_t(state.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for (auto _ : state) squall::bench::triad(a, b, c);
  // STREAM counts 3 arrays (2 reads, 1 write; the write-allocate read is not counted)
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(3 * n * sizeof(double)));
}

/// The FMA throughput of this build's batch (machine_peak.hpp): the flux benchmarks'
/// `fraction_of_peak` divides by the same measurement.
void fma_peak(benchmark::State& state) {
  double flops = 0.0;
  for (auto _ : state) flops = std::max(flops, squall::bench::fma_flops(std::int64_t(1) << 20));
  state.counters["GFLOP_per_s"] = flops * 1e-9;
  state.counters["lanes"] = double(xsimd::batch<double>::size);
}

}  // namespace

BENCHMARK(fma_peak)->Unit(benchmark::kMillisecond);
BENCHMARK(memory_triad_bandwidth)->Arg(8 << 20)->Unit(benchmark::kMillisecond);
