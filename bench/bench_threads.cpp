/// \file
/// \brief Threads over blocks (core/parallel.hpp used by solver/steady_solver.hpp): wall
/// time of one LU-SGS iteration (euler_solver::iterate) of a 3D multiblock grid on 1 and
/// 2 threads, and of the primitive-variable and halo pass alone
/// (euler_solver::update_primitive: interior conversion, halo copies across the 1-to-1
/// interfaces, boundary conditions), whose share of the iteration the report quotes.
///
/// Grids: a box of 96 x 80 x 66 = 506,880 cells cut into 5 x 3 x 2 = 30 blocks (the
/// paper's block count, issue 3's benchmark size) and 64^3 = 262,144 cells in 2^3 = 8
/// blocks and in one block (fewer blocks than threads: the threads work inside it); sinusoidally perturbed nodes (all face vectors have three components), far
/// field on the outer faces, M 0.8 at 2 degrees, third-order Roe with van Albada, CFL 5,
/// and a smooth 5 % perturbation of the free stream so fluxes and limiter do real work.
/// Argument: the thread count. Times are wall clock (UseRealTime), since CPU time sums
/// over threads. Counter us_per_cell: wall microseconds per cell per iteration.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "multiblock_case.hpp"
#include "squall/core/parallel.hpp"

namespace {

using namespace squall;
using squall::bench::make_multiblock;

void set_counters(benchmark::State& st, std::size_t n_cells, std::size_t n_blocks) {
  st.counters["us_per_cell"] = benchmark::Counter(
      double(n_cells) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["threads"] = double(max_threads());
  st.counters["blocks"] = double(n_blocks);
}

template <int Cells0, int Cells1, int Cells2, int P0, int P1, int P2>
void iterate_multiblock(benchmark::State& st) {
  const int saved = max_threads();
  set_threads(int(st.range(0)));
  auto s = make_multiblock({Cells0, Cells1, Cells2}, {P0, P1, P2});
  s.iterate();  // warm the caches and the allocations
  for (auto _ : st) {
    double res = s.iterate();
    benchmark::DoNotOptimize(res);
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells(), s.blocks().size());
  set_threads(saved);
}

template <int Cells0, int Cells1, int Cells2, int P0, int P1, int P2>
void halos_multiblock(benchmark::State& st) {
  const int saved = max_threads();
  set_threads(int(st.range(0)));
  auto s = make_multiblock({Cells0, Cells1, Cells2}, {P0, P1, P2});
  s.update_primitive();
  for (auto _ : st) {
    s.update_primitive();
    benchmark::DoNotOptimize(s.w(0).raw().data());
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells(), s.blocks().size());
  set_threads(saved);
}

}  // namespace

// 506,880 cells in 30 blocks; 262,144 cells in 8 blocks (threads over blocks) and in
// one block (threads inside it: slabs of k for the residual and cell passes, the LU-SGS pipeline)
BENCHMARK(iterate_multiblock<96, 80, 66, 5, 3, 2>)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(iterate_multiblock<64, 64, 64, 2, 2, 2>)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(iterate_multiblock<64, 64, 64, 1, 1, 1>)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(halos_multiblock<96, 80, 66, 5, 3, 2>)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
