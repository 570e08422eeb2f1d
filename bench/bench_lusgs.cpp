/// \file
/// \brief Benchmarks of the steady solver's inner loop (solver/steady_solver.hpp,
/// residual.hpp, lusgs.hpp) on one 3D block: a full LU-SGS pseudo-time iteration
/// (euler_solver::iterate: primitive variables, halos and boundary conditions, the
/// third-order Roe residual, both sweeps, the update) and the residual alone
/// (euler_solver::residual). Grids of 64^3 and 32^3 cells, mildly perturbed from
/// Cartesian so that every face vector has all components; the flow is a free stream
/// with a smooth perturbation, so the fluxes, the limiter and the far-field boundary
/// condition do real work. Counters: us_per_cell, CPU microseconds per cell per iteration
/// (Counter::kIsIterationInvariantRate | kInvert on n_cells * 1e-6 gives
/// cpu_time / (iterations * n_cells * 1e-6); the console reporter appends "s" to every
/// inverted rate, so "0.57s" there means 0.57 us per cell), and items per second (cells).


#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <vector>

#include "bench_problem.hpp"
#include "machine_peak.hpp"
#include "squall/solver/lusgs.hpp"

namespace {

using namespace squall;
using namespace squall::bench;

/// One full LU-SGS iteration (residual, forward and backward sweeps, update) per pass;
/// Real = std::complex<double>: the same iteration of a complex-step run (issue 9: at
/// most 3 times the real one).
template <class Real = double>
void lusgs_iteration_euler3d(benchmark::State& st) {
  auto s = make_solver<Real>(int(st.range(0)));
  for (int it = 0; it < 2; ++it) s.iterate();  // warm the caches and the allocations
  for (auto _ : st) {
    double res = s.iterate();
    benchmark::DoNotOptimize(res);
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
}

/// Bytes per interior cell the residual's passes must stream at the least, each array
/// once per pass (doubles): the primitive pass reads Q and writes W (5 + 5); each of the
/// 3 face directions reads W (5) and the face vectors (3) and writes the face radii (1);
/// R is written by the i faces (5) and read and written by the j and k faces (10 + 10).
/// Halos, boundary faces and the MUSCL neighbours' reuse within cache are left out, so
/// this is a lower bound on the traffic.
constexpr double residual_bytes_per_cell = 8.0 * (10 + 3 * 9 + 5 + 20);

/// The inviscid residual alone (primitives, halos, boundary conditions, fluxes);
/// `fraction_of_triad`: residual_bytes_per_cell at the measured rate over the triad
/// bandwidth measured in the same process (machine_peak.hpp).
void inviscid_residual_euler3d(benchmark::State& st) {
  auto s = make_solver(int(st.range(0)));
  s.residual();
  for (auto _ : st) {
    s.residual();
    benchmark::DoNotOptimize(s.r(0).raw().data());
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
  const double bytes = residual_bytes_per_cell * double(s.n_cells()) * double(st.iterations());
  st.counters["bytes_per_cell"] = residual_bytes_per_cell;
  st.counters["fraction_of_triad"] =
      benchmark::Counter(bytes / triad_peak_bytes_per_second(), benchmark::Counter::kIsRate);
}

/// Both LU-SGS sweeps alone (lusgs_sweeps) on the 64^3 problem's block and state: face
/// spectral radii |u.S| + c|S| of the free stream, D at CFL 5, a right-hand side of
/// 1e-3 of the state's scale.
void lusgs_sweeps_euler3d(benchmark::State& st) {
  auto s = make_solver(int(st.range(0)));
  const auto& B = s.blocks()[0];
  const auto& q = s.q(0);
  const std::size_t np = B.n_padded();
  const ideal_gas gas;
  std::array<std::vector<double>, 3> lam;
  std::vector<double> diag(np, 1.0);
  cell_field<double, 5> rhs(np), dq(np);
  const auto w_inf = s.free_stream().primitive(gas);
  for (int d = 0; d < 3; ++d) {
    lam[d].assign(np, 0.0);
    for (std::size_t p = 0; p < np; ++p) lam[d][p] = gas.max_wave_speed_w<3>(w_inf, B.face_vector(d, std::ptrdiff_t(p)), 0.0);
  }
  s.each_cell(0, [&](std::ptrdiff_t p, int, int, int) {
    double sum = 0.0;
    for (int d = 0; d < 3; ++d) sum += lam[d][std::size_t(p)] + lam[d][std::size_t(p + B.stride(d))];
    diag[std::size_t(p)] = 0.5 * sum * (1.0 / 5.0 + 1.0);
    for (std::size_t v = 0; v < 5; ++v) rhs(v, p) = 1e-3 * q(v, p) * std::sin(0.01 * double(p) + double(v));
  });
  for (auto _ : st) {
    lusgs_sweeps<3>(gas, B, q, lam, diag, rhs, dq, 1.0, nullptr, true);
    benchmark::DoNotOptimize(dq.raw().data());
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
}

}  // namespace

BENCHMARK(lusgs_iteration_euler3d<>)->Name("lusgs_iteration_euler3d")->Arg(64)->Arg(32)->Unit(benchmark::kMillisecond);
/// The linearity curve of issue 9: one block of n^3 cells from 1.06e4 (22^3) to 1e6 (100^3).
BENCHMARK(lusgs_iteration_euler3d<>)
    ->Name("lusgs_iteration_euler3d_size")
    ->Arg(22)
    ->Arg(32)
    ->Arg(46)
    ->Arg(64)
    ->Arg(80)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond);
/// Complex step against real on one 40^3 block (the ratio is issue 9's complex-step cost).
BENCHMARK(lusgs_iteration_euler3d<double>)->Name("lusgs_iteration_euler3d_real")->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(lusgs_iteration_euler3d<std::complex<double>>)
    ->Name("lusgs_iteration_euler3d_complex")
    ->Arg(40)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(inviscid_residual_euler3d)->Arg(64)->Arg(32)->Unit(benchmark::kMillisecond);
BENCHMARK(lusgs_sweeps_euler3d)->Arg(64)->Unit(benchmark::kMillisecond);
