#pragma once
/// \file
/// \brief The small flat-plate problem of the viscous complex-step tests (test_viscous,
/// test_viscous_full): the residual and drag of a boundary-layer-like state with one
/// cell's variable moved by dx (double or complex), and the comparison of the complex
/// step against central finite differences.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <utility>
#include <vector>

#include "squall/mesh/plate_grid.hpp"
#include "squall/solver/steady_solver.hpp"

namespace squall::test {

/// \brief Residual and CD on a 12 x 6 plate grid (nodes sheared by x += shear y +
/// 0.05 sin(3 x) y when shear != 0), laminar or turbulent with the given viscous terms,
/// the state of cell (i0, j0), variable v0, moved by dx; inspect (when given) sees the
/// solver after the residual.
template <class Real>
std::pair<std::vector<Real>, Real> plate_residual(int i0, int j0, int v0, Real dx, viscous_model model,
                                                  viscous_terms terms = viscous_terms::thin_layer,
                                                  double shear = 0.0,
                                                  const std::function<void(const euler_solver<2, Real>&)>& inspect = {}) {
  flat_plate_spec sp;
  sp.n_upstream = 3;
  sp.n_plate = 6;
  sp.n_wake = 3;
  sp.n_normal = 6;
  sp.first_cell = 0.01;
  sp.le_spacing = 0.05;
  sp.te_spacing = 0.1;
  auto g = flat_plate_grid(sp);
  if (shear != 0.0) {
    auto& Bd = g.blocks[0];
    for (int j = 0; j <= Bd.n(1); ++j)
      for (int i = 0; i <= Bd.n(0); ++i) {
        auto x = Bd.node(i, j);
        x[0] += shear * x[1] + 0.05 * std::sin(3.0 * x[0]) * x[1];
        Bd.set_node(i, j, 0, x);
      }
    Bd.compute_metrics();
  }
  euler_solver<2, Real> s(convert_blocks<Real>(g.blocks), g.patches, {Real(0.3), Real(0.0)}, discretisation{});
  viscous_settings vs;
  vs.model = model;
  vs.reynolds = 500.0;
  vs.terms = terms;
  s.set_viscous(vs);
  const auto& B = s.blocks()[0];
  const ideal_gas gas;
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int) {
    const auto x = B.cell_centre(i, j);
    const double xr = to_double(x[0]), yr = to_double(x[1]);
    state<Real, 2> w{Real(1.0 + 0.1 * yr), Real(std::tanh(yr / 0.05) * (1.0 + 0.05 * xr)), Real(0.02 * xr),
                     Real(1.0 / (1.4 * 0.09) * (1.0 + 0.01 * xr))};
    if (i == i0 && j == j0) w[v0] += dx;
    s.q(0).set(p, gas.to_conservative<2>(w));
  });
  s.residual();
  if (inspect) inspect(s);
  std::vector<Real> r(s.r(0).raw().begin(), s.r(0).raw().end());
  reference_values<2> ref;
  return {r, s.forces(ref, true).CD};
}

/// \brief Complex step (h 1e-30) against central differences (e 1e-6) of f(dx) =
/// (residual, CD) for one perturbed input: the largest residual discrepancy below 1e-7
/// of the largest derivative, the CD one below 1e-10 (FD round-off ~ 1e-16 CD / e).
template <class F>
void check_complex_step(F&& f) {
  using C = std::complex<double>;
  const double h = 1e-30, e = 1e-6;
  const auto [rc, cdc] = f(C(0.0, h));
  const auto [rp, cdp] = f(e);
  const auto [rm, cdm] = f(-e);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < rc.size(); ++k) {
    const double fd = (rp[k] - rm[k]) / (2.0 * e);
    worst = std::max(worst, std::fabs(rc[k].imag() / h - fd));
    scale = std::max(scale, std::fabs(fd));
  }
  CHECK(scale > 0.0);
  CHECK(worst < 1e-7 * scale);
  CHECK(std::fabs(cdc.imag() / h - (cdp - cdm) / (2.0 * e)) < 1e-10);
}

}  // namespace squall::test
