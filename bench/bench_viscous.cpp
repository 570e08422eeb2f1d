/// \file
/// \brief Cost of the viscous terms (issue 4's benchmark): one LU-SGS iteration
/// (euler_solver::iterate) per cell on the same 3D block for Euler, laminar thin-layer
/// Navier-Stokes, laminar full Navier-Stokes (viscous_full.hpp) and turbulent
/// thin-layer Navier-Stokes with Baldwin-Lomax. The block: n^3 cells over the unit
/// cube, geometrically clustered towards a no-slip wall at y = 0 (first cell 1e-4,
/// stretching about 1.13 at n = 48), the x and z lines mildly perturbed so every face
/// vector has all components; far field on the other faces; M 0.5, Re 1e6 per unit
/// length, third-order modified HLLEW; the state is a boundary layer u = tanh(y / 0.05)
/// U_inf so the viscous fluxes and the eddy viscosity do real work. Counter us_per_cell
/// as in bench_lusgs.cpp (the console's "0.9s" means 0.9 us per cell). The naca_*
/// cases: the Ladson O-grid, iterations and the Baldwin-Lomax evaluation with and
/// without its wake lines.
/// wall_baldwin_lomax and wall_viscous_residual: the two viscous kernels of the turbulent
/// thin-layer iteration alone on the wall block.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "bench_problem.hpp"
#include "squall/mesh/generators.hpp"

namespace {

using namespace squall;
using namespace squall::bench;

block<3> wall_block(int n) {
  const auto y = detail::gen::geometric_points(1e-4, 1.0, n);
  block<3> B({n, n, n});
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x = double(i) / n, z = double(k) / n, yj = y[std::size_t(j)];
        const double a = 0.01 * std::sin(M_PI * yj);  // zero at the wall and the top
        B.set_node(i, j, k, {x + a * std::sin(2.0 * M_PI * z), yj, z + a * std::sin(2.0 * M_PI * x)});
      }
  B.compute_metrics();
  return B;
}

euler_solver<3> make_wall_solver(int n, viscous_model model, viscous_terms terms) {
  std::vector<bc_patch> patches;
  for (int d = 0; d < 3; ++d)
    for (int s = 0; s < 2; ++s)
      patches.push_back({0, {d, s}, {{{0, -1}, {0, -1}}}, d == 1 && s == 0 ? bc_type::wall : bc_type::farfield});
  steady_settings set;
  set.cfl = 100.0;
  set.cfl_start = 100.0;
  euler_solver<3> s({wall_block(n)}, patches, {0.5, 0.0}, discretisation{}, set);
  viscous_settings vs;
  vs.model = model;
  vs.reynolds = 1e6;
  vs.terms = terms;
  s.set_viscous(vs);
  const auto& B = s.blocks()[0];
  const auto w_inf = s.free_stream().primitive(s.gas());
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int k) {
    const auto x = B.cell_centre(i, j, k);
    auto w = w_inf;
    w[1] *= std::tanh(x[1] / 0.05);
    w[2] += 0.01 * std::sin(2.0 * M_PI * x[0]) * std::tanh(x[1] / 0.05);
    s.q(0).set(p, s.gas().to_conservative<3>(w));
  });
  return s;
}

void run(benchmark::State& st, viscous_model model, viscous_terms terms) {
  auto s = make_wall_solver(int(st.range(0)), model, terms);
  for (int it = 0; it < 2; ++it) s.iterate();  // warm the caches and the allocations
  for (auto _ : st) {
    double res = s.iterate();
    benchmark::DoNotOptimize(res);
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
}

void viscous_iteration_euler(benchmark::State& st) { run(st, viscous_model::none, viscous_terms::thin_layer); }
void viscous_iteration_laminar_thin_layer(benchmark::State& st) {
  run(st, viscous_model::laminar, viscous_terms::thin_layer);
}
void viscous_iteration_laminar_full(benchmark::State& st) { run(st, viscous_model::laminar, viscous_terms::full); }
void viscous_iteration_baldwin_lomax(benchmark::State& st) {
  run(st, viscous_model::turbulent, viscous_terms::thin_layer);
}
void viscous_iteration_baldwin_lomax_full(benchmark::State& st) {
  run(st, viscous_model::turbulent, viscous_terms::full);
}

// The two viscous kernels of viscous_iteration_baldwin_lomax alone, on its wall block
// after two iterations (halos filled by a residual evaluation): the Baldwin-Lomax eddy
// viscosity (vorticity and the wall lines) and the thin-layer viscous residual.
void wall_baldwin_lomax(benchmark::State& st) {
  auto s = make_wall_solver(int(st.range(0)), viscous_model::turbulent, viscous_terms::thin_layer);
  for (int it = 0; it < 2; ++it) s.iterate();
  s.residual();
  const auto& B = s.blocks()[0];
  std::vector<bc_patch> walls;
  for (const auto& p : s.patches())
    if (p.type == bc_type::wall) walls.push_back(p);
  const auto& c = s.viscous().coefficients();
  const auto mu = [&](const state<double, 3>& w) { return c.mu<3>(w); };
  std::vector<double> mut;
  for (auto _ : st) {
    baldwin_lomax<3>(B, walls, s.w(0), mu, mut);
    benchmark::DoNotOptimize(mut.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
}
void wall_viscous_residual(benchmark::State& st) {
  auto s = make_wall_solver(int(st.range(0)), viscous_model::turbulent, viscous_terms::thin_layer);
  for (int it = 0; it < 2; ++it) s.iterate();
  s.residual();
  const auto& B = s.blocks()[0];
  cell_field<double, n_vars<3>> r(B.n_padded(), 0.0);
  std::array<std::vector<double>, 3> lam;
  for (auto& l : lam) l.assign(B.n_padded(), 0.0);
  for (auto _ : st) {
    viscous_residual<3>(s.viscous().coefficients(), B, s.w(0), s.viscous().directions(0),
                        s.viscous().eddy_viscosity(0), r, lam);
    benchmark::DoNotOptimize(r.data(0));
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
}

// The NACA 0012 O-grid of the Ladson validation (192 x 96, first cell 5e-6 chords, M
// 0.15, Re 6e6, alpha 4.06 deg) after 300 iterations from the free stream (boundary
// layers and a wake started): one iteration, Euler and Baldwin-Lomax (its O-grid cut
// adds the wake form and the thin-layer terms across the cut), and the Baldwin-Lomax
// evaluation alone with and without the wake lines.
euler_solver<2> make_naca_solver(viscous_model model) {
  naca_ogrid_spec sp;
  sp.n_around = 192;
  sp.n_normal = 96;
  sp.first_cell = 5e-6;
  sp.farfield = 100.0;
  const auto g = naca4_ogrid(naca4::from_digits("0012"), sp);
  steady_settings st;
  st.cfl = 1e3;
  st.cfl_start = 2.0;
  st.cfl_ramp_iterations = 300;
  discretisation disc;
  disc.low_mach_fix = true;
  euler_solver<2> s(g.blocks, g.patches, freestream<double, 2>{0.15, 4.06 * M_PI / 180.0}, disc, st);
  viscous_settings vs;
  vs.model = model;
  vs.reynolds = 6e6;
  s.set_viscous(vs);
  for (int it = 0; it < 300; ++it) s.iterate();
  return s;
}

void naca_iteration(benchmark::State& st, viscous_model model) {
  auto s = make_naca_solver(model);
  for (auto _ : st) {
    double res = s.iterate();
    benchmark::DoNotOptimize(res);
  }
  set_counters(st, s.n_cells());
}
void naca_iteration_euler(benchmark::State& st) { naca_iteration(st, viscous_model::none); }
void naca_iteration_baldwin_lomax(benchmark::State& st) { naca_iteration(st, viscous_model::turbulent); }

void naca_baldwin_lomax(benchmark::State& st, bool wake_lines) {
  auto s = make_naca_solver(viscous_model::turbulent);
  const auto& B = s.blocks()[0];
  std::vector<bc_patch> walls;
  for (const auto& p : s.patches())
    if (p.type == bc_type::wall) walls.push_back(p);
  const auto wakes = wake_lines ? baldwin_lomax_wakes<2>(B, 0, s.patches()) : std::vector<baldwin_lomax_wake>{};
  const auto& c = s.viscous().coefficients();
  const auto mu = [&](const state<double, 2>& w) { return c.mu<2>(w); };
  std::vector<double> mut;
  for (auto _ : st) {
    baldwin_lomax<2>(B, walls, s.w(0), mu, mut, {}, wakes);
    benchmark::DoNotOptimize(mut.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, s.n_cells());
}
void naca_baldwin_lomax_walls(benchmark::State& st) { naca_baldwin_lomax(st, false); }
void naca_baldwin_lomax_walls_and_wake(benchmark::State& st) { naca_baldwin_lomax(st, true); }

}  // namespace

BENCHMARK(naca_iteration_euler)->Unit(benchmark::kMillisecond);
BENCHMARK(naca_iteration_baldwin_lomax)->Unit(benchmark::kMillisecond);
BENCHMARK(naca_baldwin_lomax_walls)->Unit(benchmark::kMillisecond);
BENCHMARK(naca_baldwin_lomax_walls_and_wake)->Unit(benchmark::kMillisecond);
BENCHMARK(viscous_iteration_euler)->Arg(48)->Unit(benchmark::kMillisecond);
BENCHMARK(viscous_iteration_laminar_thin_layer)->Arg(48)->Unit(benchmark::kMillisecond);
BENCHMARK(viscous_iteration_laminar_full)->Arg(48)->Unit(benchmark::kMillisecond);
BENCHMARK(viscous_iteration_baldwin_lomax)->Arg(48)->Unit(benchmark::kMillisecond);
BENCHMARK(viscous_iteration_baldwin_lomax_full)->Arg(48)->Unit(benchmark::kMillisecond);
BENCHMARK(wall_baldwin_lomax)->Arg(48)->Unit(benchmark::kMillisecond);
BENCHMARK(wall_viscous_residual)->Arg(48)->Unit(benchmark::kMillisecond);
