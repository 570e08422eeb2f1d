#pragma once
/// \file
/// \brief The benchmarks' common 3D test problem: n^3 cells on a mildly perturbed unit
/// cube (every face vector has all components), far field on every face, M 0.8 at
/// 2 degrees, third-order Roe, and a smooth 5 % perturbation of the free stream so the
/// fluxes, the limiter and the far-field condition do real work; and the us_per_cell
/// counter.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "squall/solver/steady_solver.hpp"

namespace squall::bench {

/// \brief n^3 cells on the unit cube, nodes moved by a smooth map of amplitude a (as a
/// fraction of the side): x_c += a prod_{e != c} sin(2 pi x_e).
inline block<3> perturbed_cube(int n, double a) {
  block<3> B({n, n, n});
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x[3] = {double(i) / n, double(j) / n, double(k) / n};
        svec<double, 3> y;
        for (int c = 0; c < 3; ++c) {
          double s = a;
          for (int e = 0; e < 3; ++e)
            if (e != c) s *= std::sin(2.0 * M_PI * x[e]);
          y[c] = x[c] + s;
        }
        B.set_node(i, j, k, y);
      }
  B.compute_metrics();
  return B;
}

/// \brief The solver of the benchmarks: far field on every face, M = 0.8 at 2 degrees,
/// third order (kappa = 1/3, van Albada limiter, the production setting), Roe flux,
/// fixed CFL 5 (no ramp), and a smooth 5 % perturbation of the free-stream state.
/// Real = std::complex<double>: the complex-step run of the same problem, alpha + i 1e-30.
template <class Real = double>
euler_solver<3, Real> make_solver(int n) {
  std::vector<bc_patch> patches;
  for (int d = 0; d < 3; ++d)
    for (int s = 0; s < 2; ++s)
      patches.push_back({0, {d, s}, {{{0, -1}, {0, -1}}}, bc_type::farfield});
  discretisation disc;
  disc.flux = flux_type::roe;
  disc.order = 3;
  steady_settings set;
  set.cfl = 5.0;
  set.cfl_start = 5.0;
  Real alpha(2.0 * M_PI / 180.0);
  if constexpr (scalar_traits<Real>::is_complex) alpha += Real(0.0, 1e-30);
  euler_solver<3, Real> s(convert_blocks<Real>(std::vector<block<3>>{perturbed_cube(n, 0.02)}), patches,
                          {Real(0.8), alpha}, disc, set);
  const auto& B = s.blocks()[0];
  const auto w_inf = s.free_stream().primitive(s.gas());
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int k) {
    const auto x = B.cell_centre(i, j, k);
    const Real f = 0.05 * std::sin(2.0 * M_PI * x[0]) * std::sin(2.0 * M_PI * x[1]) *
                     std::cos(2.0 * M_PI * x[2]);
    auto w = w_inf;
    w[0] *= 1.0 + f;
    w[1] += f;
    w[3] -= 0.5 * f;
    w[4] *= 1.0 + 1.4 * f;
    s.q(0).set(p, s.gas().template to_conservative<3>(w));
  });
  return s;
}

inline void set_counters(benchmark::State& st, std::size_t n_cells) {
  st.counters["us_per_cell"] =
      benchmark::Counter(double(n_cells) * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) *
                       static_cast<std::int64_t>(n_cells));
}

}  // namespace squall::bench
