// Complex-step derivatives of the whole steady solver (design.md, "The genericity rule";
// house style 4 and 11): euler_solver<2, std::complex<double>> run at alpha + i h gives
// dC/dalpha = Im C / h, which must agree with a central finite difference of two real
// runs, and its real part must be the real run. Also free-stream preservation with
// complex storage (complex alpha and complex, perturbed grid nodes).
//
// Finite-difference step. The discrete steady solution is only piecewise smooth in alpha:
// |lambda_0| in Roe's dissipation (and the HLLEW wave-speed max/min, the van Albada clip)
// has a kink wherever its argument crosses zero, and near a slip wall the Roe-averaged
// normal velocity of the first j-faces is close to zero on many faces. The complex step
// is the exact derivative of the branch the real point is on; a central difference of
// step dh agrees with it only when no kink lies within dh of alpha. Measured (linearised
// distance of the nearest |lambda_0| = 0 from alpha; agreement of FD against CS in CL):
//   biconvex M 2:     nearest kink 2.3e-6 rad; FD 1e-3: 1.7e-5, 1e-4 .. 1e-5: 2e-7,
//                     1e-6: 4e-11.
//   NACA 0012 M 0.8:  nearest kink 2.7e-7 rad; FD 1e-4 .. 1e-6: 1e-5, 3e-7: 8e-7,
//                     1e-7: 1.3e-9, 1e-8: 3e-9, 1e-9: 5e-8 (convergence noise).
// So the steps below are 1e-6 (supersonic) and 1e-7 (transonic): the smooth truncation
// error is then below 1e-12 and the convergence error (real runs converged to ~1e-15 in
// CL) about 1e-15 / (2 dh), a few 1e-9 relative.
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <random>

#include "complex_step_checks.hpp"
#include "mapped_grid.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;
using squall::test::cplx;
using squall::test::cs_step;

namespace {

using test::farfield_all;

/// Largest |Re R / V| and |Im R / V| / h over interior cells and variables.
template <int Dim>
std::array<double, 2> residual_max_parts(const euler_solver<Dim, cplx>& s) {
  std::array<double, 2> m{0.0, 0.0};
  s.each_cell(0, [&](std::ptrdiff_t p, int, int, int) {
    for (std::size_t v = 0; v < n_vars<Dim>; ++v) {
      const cplx x = s.r(0)(v, p) / s.blocks()[0].volume(p);
      m[0] = std::max(m[0], std::fabs(x.real()));
      m[1] = std::max(m[1], std::fabs(x.imag()) / cs_step);
    }
  });
  return m;
}

template <int Dim>
void check_complex_freestream(flux_type flux, int order) {
  const std::array<int, 3> n{9, 7, 5};
  svec<double, Dim> lo{}, len{};
  for (int c = 0; c < Dim; ++c) len[c] = 1.0;
  discretisation disc;
  disc.flux = flux;
  disc.order = order;
  const cplx mach(0.8, 0.3 * cs_step), alpha(10.0 * M_PI / 180.0, cs_step);
  // complex alpha and Mach on a perturbed double grid
  {
    auto blocks = convert_blocks<cplx>(std::vector<block<Dim>>{test::mapped_block<Dim>(n, lo, len, 0.04, 0.3, 7)});
    euler_solver<Dim, cplx> s(blocks, farfield_all<Dim>(), {mach, alpha}, disc);
    s.residual();
    const auto m = residual_max_parts(s);
    CHECK(s.residual_max() < 1e-12);
    CHECK(m[0] < 1e-12);
    CHECK(m[1] < 1e-12);
  }
  // ... and with complex node perturbations (a shape derivative): metrics in complex
  {
    block<Dim, cplx> B(test::mapped_block<Dim>(n, lo, len, 0.04, 0.3, 7));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int c = 0; c < Dim; ++c)
      for (auto& x : B.coords(c)) x += cplx(0.0, 0.1 * cs_step * u(rng));
    B.compute_metrics();
    euler_solver<Dim, cplx> s({B}, farfield_all<Dim>(), {mach, alpha}, disc);
    s.residual();
    const auto m = residual_max_parts(s);
    CHECK(m[0] < 1e-12);
    CHECK(m[1] < 1e-12);
  }
}

}  // namespace

TEST_CASE("complex storage: block conversion copies nodes and metrics exactly") {
  const auto g = test::biconvex_case(flux_type::roe).grid;
  const auto cb = convert_blocks<cplx>(g.blocks);
  REQUIRE(cb.size() == g.blocks.size());
  for (std::size_t b = 0; b < cb.size(); ++b) {
    const auto& B = g.blocks[b];
    const auto& C = cb[b];
    CHECK(C.name() == B.name());
    CHECK(C.n_cells() == B.n_cells());
    bool same = true;
    for (int c = 0; c < 2; ++c)
      for (std::size_t q = 0; q < B.n_nodes(); ++q) same = same && C.coords(c)[q] == cplx(B.coords(c)[q], 0.0);
    for (std::size_t p = 0; p < B.n_padded(); ++p) {
      same = same && C.volume(std::ptrdiff_t(p)) == cplx(B.volume(std::ptrdiff_t(p)), 0.0);
      for (int d = 0; d < 2; ++d)
        for (int c = 0; c < 2; ++c)
          same = same && C.face(d, c, std::ptrdiff_t(p)) == cplx(B.face(d, c, std::ptrdiff_t(p)), 0.0);
    }
    CHECK(same);
  }
}

TEST_CASE("complex storage preserves the free stream, both parts") {
  for (auto f : {flux_type::roe, flux_type::modified_hllew})
    for (int order : {1, 3}) {
      check_complex_freestream<2>(f, order);
      check_complex_freestream<3>(f, order);
    }
  // LU-SGS iterations leave the complex free stream unchanged
  std::vector<block<2>> blocks{test::mapped_block<2>({8, 8, 1}, {0.0, 0.0}, {1.0, 1.0}, 0.05, 0.3, 3)};
  euler_solver<2, cplx> s(convert_blocks<cplx>(blocks), farfield_all<2>(), {cplx(0.5), cplx(0.1, cs_step)},
                          discretisation{});
  const auto u0 = s.q(0).get(blocks[0].idx(3, 4));
  for (int it = 0; it < 5; ++it) s.iterate();
  const auto u1 = s.q(0).get(blocks[0].idx(3, 4));
  for (std::size_t v = 0; v < 4; ++v) {
    CHECK(std::fabs(u1[v].real() - u0[v].real()) < 1e-13);
    CHECK(std::fabs(u1[v].imag() - u0[v].imag()) / cs_step < 1e-12);
  }
  CHECK(s.residual_norm_imag() / cs_step < 1e-12);
}

TEST_CASE("residual_norm_imag after iterate() is the norm of the R the sweeps then wrote dQ over") {
  std::vector<block<2>> blocks{test::mapped_block<2>({8, 8, 1}, {0.0, 0.0}, {1.0, 1.0}, 0.05, 0.3, 3)};
  auto make = [&] {
    euler_solver<2, cplx> s(convert_blocks<cplx>(blocks), farfield_all<2>(), {cplx(0.5), cplx(0.1, cs_step)},
                            discretisation{});
    s.q(0)(0, blocks[0].idx(3, 4)) *= cplx(1.05, cs_step);  // a bump, with a derivative
    return s;
  };
  auto kept = make(), over = make();
  kept.keep_residual(true);
  for (int it = 0; it < 3; ++it) {
    CHECK(kept.iterate() == over.iterate());
    double sum = 0.0;
    kept.each_cell(0, [&](std::ptrdiff_t p, int, int, int) {
      const double x = (kept.r(0)(0, p) / kept.blocks()[0].volume(p)).imag();
      sum += x * x;
    });
    CHECK(over.residual_norm_imag() > 0.0);
    CHECK(over.residual_norm_imag() == std::sqrt(sum / double(kept.n_cells())));
    CHECK(kept.residual_norm_imag() == over.residual_norm_imag());
  }
  CHECK(kept.q(0) == over.q(0));
}

TEST_CASE("complex step of the steady solver: supersonic biconvex, M 2, alpha 1 deg") {
  for (auto f : {flux_type::roe, flux_type::modified_hllew})
    test::check_case<2>("biconvex M 2", test::biconvex_case(f), test::parameter::alpha, 1e-6, 1e-6, 1500);
}

TEST_CASE("complex step of the steady solver: transonic NACA 0012, M 0.8, alpha 1.25 deg") {
  // the shock on the upper side is limited (van Albada clip active) and Harten's fix and
  // the modified-HLLEW blend are active on many faces; see the file comment for the step
  test::check_case<2>("NACA 0012 M 0.8", test::naca_case(flux_type::modified_hllew), test::parameter::alpha, 1e-7,
                      1e-6, 6000);
}
