// Spurious drag of the upwind flux at low Mach number: NACA 0012 (closed trailing edge),
// M 0.15, alpha 0, Euler, on a coarse 64 x 64 O-grid, with and without Rieper's low-Mach
// fix (roe.hpp). Subsonic inviscid flow past a closed body has zero drag (d'Alembert) and
// no total-pressure loss; both come here only from the scheme's dissipation (and the
// grid), so they measure the spurious entropy that raises the pressure drag of the
// M 0.15 turbulent case (test_naca0012_turbulent).
//
// Measured (18 Dec, default modified HLLEW = Roe here, MUSCL kappa 1/3, van Albada; far
// field 50 chords; CD, then the largest total-pressure loss of the wall cells in q_inf):
//   grid    no fix              low-Mach fix         CD ratio
//   32^2    0.1015   0.80       0.0153    0.22        6.6
//   64^2    0.0220   0.50       0.00157   0.11        14
//   128^2   0.00322  0.23       0.000097  0.054       33
// Both go to zero with the grid (the no-fix CD at about second order, the fixed one
// faster), but the fix removes most of the spurious drag on every grid. 128^2 (not in
// this test: 130 s each) stopped at 8000 iterations, 7.6 orders without the fix and only
// 3.8 with it: the fix's lower acoustic damping slows LU-SGS on the finer grid.
#include <doctest/doctest.h>

#include "validation_support.hpp"

using namespace squall;
using namespace squall::validation;

namespace {

struct spurious {
  double cd = 0.0;       ///< pressure drag (exact: 0)
  double loss_max = 0.0; ///< max over the wall cells of (p0_inf - p0) / q_inf
  run_result run;
};

spurious run(int n, bool low_mach) {
  naca_ogrid_spec sp;
  sp.n_around = sp.n_normal = n;
  sp.first_cell = 0.256 / n;
  sp.farfield = 50.0;
  const auto g = naca4_ogrid(naca4::from_digits("0012"), sp);
  discretisation disc;
  disc.low_mach_fix = low_mach;
  steady_settings st;
  st.cfl = 1e4;
  st.cfl_start = 5.0;
  st.cfl_ramp_iterations = 40;
  const double mach = 0.15;
  euler_solver<2> s(g.blocks, g.patches, {mach, 0.0}, disc, st);
  spurious r;
  r.run = converge(s, 8.0, 8000);
  r.cd = s.forces({}).CD;
  // total pressure p0 = p (1 + (gamma-1)/2 M^2)^(gamma/(gamma-1)), free stream rho = V = 1
  const ideal_gas gas;
  const double gm = gas.gamma;
  const double p_inf = 1.0 / (gm * mach * mach);
  const double p0_inf = p_inf * std::pow(1.0 + 0.5 * (gm - 1.0) * mach * mach, gm / (gm - 1.0));
  const auto& B = s.blocks()[0];
  const auto& w = s.w(0);
  for_each_patch_cell(B, g.patches[0], [&](const std::array<int, 3>& c, const std::array<int, 3>&) {
    const auto q = w.get(B.idx(c));
    const double v2 = q[1] * q[1] + q[2] * q[2];
    const double m2 = q[0] * v2 / (gm * q[3]);
    const double p0 = q[3] * std::pow(1.0 + 0.5 * (gm - 1.0) * m2, gm / (gm - 1.0));
    r.loss_max = std::max(r.loss_max, (p0_inf - p0) / 0.5);  // q_inf = 1/2
  });
  MESSAGE(n << "^2 " << (low_mach ? "low-Mach fix" : "no fix      ") << ": CD " << r.cd << ", max total-pressure loss "
            << r.loss_max << " | drop " << r.run.drop << " in " << r.run.iterations << " iterations, "
            << r.run.seconds << " s");
  return r;
}

}  // namespace

TEST_CASE("NACA 0012 M 0.15 Euler: the low-Mach fix reduces the spurious drag and total-pressure loss") {
  const auto a = run(64, false);
  const auto b = run(64, true);
  CHECK(a.run.drop >= 8.0);
  CHECK(b.run.drop >= 8.0);
  // measured: CD 0.0220 -> 0.00157 (14 x less), loss 0.50 -> 0.11 q_inf (4.6 x less)
  CHECK(b.cd < 0.003);
  CHECK(b.cd < a.cd / 5.0);
  CHECK(b.loss_max < a.loss_max / 2.5);
}
