// Threads inside one block give the same bits as one thread (core/parallel.hpp's rule):
// the inviscid residual R and the face radii (residual.hpp, slabs of k, of j in 2D), dQ
// of the LU-SGS sweeps (lusgs.hpp, pipelined over ranges of j) and the residual history
// and state of the solver's iterations (steady_solver.hpp: the cell passes by slabs too)
// compared with == on 1, 2 and 3 threads. The sizes make the slabs uneven (5 planes on 2
// and 3 threads: 3 + 2, 2 + 2 + 1) and give fewer planes and rows than threads (k and j
// of 2 on 3 threads, a single k plane), where some threads get no slab.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "squall/core/parallel.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;

namespace {

/// A box with randomly moved nodes (every face vector has all components), far field
/// all round, M 0.8 at 2 degrees, third-order Roe, and a smooth 5 % disturbance of the
/// free stream so that fluxes, limiter and the sweeps' increments do real work.
template <int Dim>
euler_solver<Dim> make_case(const std::array<int, Dim>& cells) {
  svec<double, Dim> lo{}, hi{};
  for (int d = 0; d < Dim; ++d) hi[d] = 1.0 + 0.25 * d;
  const auto g = perturbed_box<Dim>(lo, hi, cells, perturbation::random, 0.15, 7);
  discretisation disc;
  disc.flux = flux_type::roe;
  steady_settings set;
  set.cfl = set.cfl_start = 5.0;
  euler_solver<Dim> s(g.blocks, g.patches, {0.8, 2.0 * M_PI / 180.0}, disc, set);
  const auto w_inf = s.free_stream().primitive(s.gas());
  const auto& B = s.blocks()[0];
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int k) {
    const auto x = B.cell_centre(i, j, k);
    const double z = Dim == 3 ? x[Dim - 1] : 0.3;
    const double f = 0.05 * std::sin(2.0 * M_PI * x[0]) * std::sin(2.0 * M_PI * x[1]) * std::cos(2.0 * M_PI * z + 0.4);
    auto w = w_inf;
    w[0] *= 1.0 + f;
    w[1] += f;
    w[2] -= 0.5 * f;
    w[Dim + 1] *= 1.0 + 1.4 * f;
    s.q(0).set(p, s.gas().template to_conservative<Dim>(w));
  });
  return s;
}

struct record {
  std::vector<double> r, lam, dq;  ///< one residual and LU-SGS step of the kernels
  std::vector<double> history;     ///< iterate()'s residual norms
  std::vector<double> q;           ///< the state after the iterations
};

template <int Dim>
record run(const std::array<int, Dim>& cells, int threads) {
  set_threads(threads);
  if (openmp_enabled) REQUIRE(max_threads() == threads);
  auto s = make_case<Dim>(cells);
  record out;
  // the kernels on the disturbed state: R, the radii, then dQ from -R with D from the radii
  s.update_primitive();  // W and the halos (interfaces, boundary conditions)
  const auto& B = s.blocks()[0];
  cell_field<double, n_vars<Dim>> r(B.n_padded()), dq(B.n_padded());
  std::array<std::vector<double>, Dim> lam;
  inviscid_residual<Dim>(s.gas(), B, s.w(0), s.disc(), r, lam);
  std::vector<double> diag(B.n_padded(), 1.0);
  s.each_cell(0, [&](std::ptrdiff_t p, int, int, int) {
    double sum = 0.0;
    for (int d = 0; d < Dim; ++d) sum += lam[std::size_t(d)][std::size_t(p)] + lam[std::size_t(d)][std::size_t(p + B.stride(d))];
    diag[std::size_t(p)] = 0.5 * sum * (1.0 / 5.0 + 1.0);  // V/dt at CFL 5 plus the radii, omega 1
  });
  lusgs_sweeps<Dim>(s.gas(), B, s.q(0), lam, diag, r, dq, 1.0, nullptr, true);
  out.r.assign(r.raw().begin(), r.raw().end());
  for (const auto& l : lam) out.lam.insert(out.lam.end(), l.begin(), l.end());
  out.dq.assign(dq.raw().begin(), dq.raw().end());
  // the solver's iterations (dQ written over R: its own sweeps, check and update)
  for (int it = 0; it < 8; ++it) out.history.push_back(s.iterate());
  out.q.assign(s.q(0).raw().begin(), s.q(0).raw().end());
  return out;
}

template <int Dim>
void check_threads(const std::array<int, Dim>& cells) {
  const int saved = max_threads();
  const std::size_t saved_min = min_parallel_cells();
  min_parallel_cells() = 0;  // thread these small blocks
  const auto one = run<Dim>(cells, 1);
  // the disturbance drives real fluxes and updates, and the iterations reduce it
  double rmax = 0.0, dqmax = 0.0;
  for (const double x : one.r) rmax = std::max(rmax, std::fabs(x));
  for (const double x : one.dq) dqmax = std::max(dqmax, std::fabs(x));
  CHECK(rmax > 1e-4);
  CHECK(dqmax > 1e-4);
  CHECK(one.history.back() < one.history.front());
  for (const int threads : {2, 3}) {
    CAPTURE(threads);
    const auto many = run<Dim>(cells, threads);
    CHECK(many.r == one.r);
    CHECK(many.lam == one.lam);
    CHECK(many.dq == one.dq);
    CHECK(many.history == one.history);
    CHECK(many.q == one.q);
  }
  set_threads(saved);
  min_parallel_cells() = saved_min;
}

}  // namespace

TEST_CASE("threads inside one 3D block give the bits of one thread") {
  SUBCASE("uneven slabs") { check_threads<3>({13, 7, 5}); }
  SUBCASE("fewer planes and rows than threads") { check_threads<3>({6, 2, 2}); }
  SUBCASE("one plane") { check_threads<3>({9, 5, 1}); }
}

TEST_CASE("threads inside one 2D block give the bits of one thread") {
  SUBCASE("uneven slabs") { check_threads<2>({11, 7}); }
  SUBCASE("fewer rows than threads") { check_threads<2>({9, 2}); }
}

TEST_CASE("a divergence in a lone block on several threads names the serial run's cell") {
  const int saved = max_threads();
  const std::size_t saved_min = min_parallel_cells();
  min_parallel_cells() = 0;
  std::vector<std::string> messages;
  for (const int threads : {1, 2, 3}) {
    set_threads(threads);
    auto s = make_case<3>({10, 6, 7});
    auto st = s.settings();
    st.cfl = st.cfl_start = 2.0;
    s.set_settings(st);
    // two cells flying apart at low pressure at k = 4 and at k = 6, in the upper slabs
    // of 2 and of 3 threads (7 planes: 4 + 3, 3 + 2 + 2): the first update makes the
    // pressure negative there (at CFL 2 nowhere else); each slab checks its own cells
    // and the serial check names the first in cell order
    s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int k) {
      if ((i == 3 || i == 4) && j == 2 && (k == 4 || k == 6)) {
        auto w = s.free_stream().primitive(s.gas());
        w[1] = i == 3 ? -3.0 : 3.0;
        w[4] *= 1e-3;
        s.q(0).set(p, s.gas().to_conservative<3>(w));
      }
    });
    std::string what;
    int k = -1;
    try {
      for (int it = 0; it < 5; ++it) s.iterate();
    } catch (const divergence_error& e) {
      what = e.what();
      k = e.k;
    }
    CHECK(k == 4);
    MESSAGE(threads << " threads: " << what);
    messages.push_back(what);
  }
  CHECK(messages[0].find("at iteration 1, block 1 cell") != std::string::npos);
  CHECK(messages[1] == messages[0]);
  CHECK(messages[2] == messages[0]);
  set_threads(saved);
  min_parallel_cells() = saved_min;
}
