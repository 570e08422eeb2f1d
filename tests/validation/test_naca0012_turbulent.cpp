// NACA 0012, M 0.15, Re 6e6 per chord, fully turbulent (Baldwin-Lomax, thin-layer
// Navier-Stokes) against Ladson's experiment (NASA TM 4074, 1988; tripped transition,
// three grit sizes) in shared/reference/naca0012_ladson_exp_clcd_M0p15.csv.
//
// Grid: naca4_ogrid (algebraic O-grid, geometric wall spacing), the NACA 0012 with the
// closed (sharp) trailing edge of the -0.1036 quartic coefficient at unit chord (NASA
// TMR closes it instead by scaling the open-edge section to chord 1.00893); 192 cells
// around (cosine clustering at both edges), 96 out to a far-field circle 100 chords from
// mid-chord (stretching 1.17), first cell 5e-6 chords: first-cell-centre y+ 0.6 on
// average, at most 0.85 / 1.24 / 1.88 at alpha 0 / 4 / 10. 18 432 cells.
//
// The reference value at an angle is the mean over the three grit zones of the
// experiment, each interpolated linearly in alpha; the lift slope is the least-squares
// slope of all experimental points with |alpha| <= 10.2 deg. Alpha 0 starts from the free
// stream, 4.06 from the alpha 0 solution, 10.13 from the 4.06 one (the boundary-layer
// growth is the slow part of the transient: about 18 000 LU-SGS iterations from the
// free stream until CD moves by less than 0.1 % per 1000).
//
// Upwind flux: the default modified HLLEW (Roe on these isentropic faces) with Rieper's
// low-Mach fix (discretisation::low_mach_fix, roe.hpp). Without it Roe's acoustic
// dissipation, O(1/M) too large at M 0.15, adds spurious pressure drag (the Euler check
// test_low_mach_euler: 0.0220 -> 0.00157 on 64^2 at alpha 0).
//
// Measured with the fix, before the wake form (the wake cells then took the values of
// the wall lines fanning out of the trailing edge, thin-layer terms along j only; 18
// Dec, nice 10 at load average 8-10 on 2 cores: 477 + 540 + 515 s = 25.5 min):
//   alpha  0   : CL -0.00000              CD 0.00820 (Ladson 0.00808, +1.5 %), friction 0.00685
//   alpha  4.06: CL 0.4561 (0.4348, +4.9 %) CD 0.00902 (0.00838, +7.6 %),  friction 0.00673
//   alpha 10.13: CL 1.1123 (1.0760, +3.4 %) CD 0.01449 (0.01180, +22.9 %), friction 0.00608
//   lift slope 0..10 deg 0.1098 / deg against Ladson's 0.1079 (+1.8 %).
// With Baldwin-Lomax's wake form on the O-grid cut (the i-lines across the wake behind
// the trailing edge, both layers with D = 1, and the thin-layer terms across the cut;
// 18 Dec, nice 10 at load average 2-3: 167 + 89 + 68 s), the numbers of the test now:
//   alpha  0   : CL 0.00002               CD 0.00822 (+1.8 %),  friction 0.00685
//   alpha  4.06: CL 0.4560 (+4.9 %)       CD 0.00905 (+8.0 %),  friction 0.00673
//   alpha 10.13: CL 1.1140 (+3.5 %)       CD 0.01459 (+23.7 %), friction 0.00609
//   lift slope 0..10 deg 0.1100 / deg (+2.0 %). The wake adds 0.2 to 0.7 % of drag,
//   all of it pressure drag (friction unchanged), and 0.2 % of lift at 10 deg; the outer
//   layer alone in the wake (no inner layer) gave CD 0.00824 / 0.00906 / 0.01459; the
//   thin-layer terms across the cut with the wake cells left to the wall lines (no wake
//   form) CD 0.00830 / 0.00908 / 0.01450, CL 0.4555 / 1.1116. The 10 deg miss is not
//   the wake's.
// Without the fix (15 Dec): CD +12.1 / +18.5 / +33 %, CL +4.6 / +3.1 %. The fix brings CD
// within 15 % at 0 and 4 deg; at 10 deg the pressure drag (CD minus friction: 0.0084)
// still misses, reported, not loosened.
//
// Grid: 256 x 128 (same first cell and far field), alpha 4.06 from the free stream with
// the fix, 30 000 iterations (6.6 orders, CD settled to 0.01 % per 1000): CL 0.4582
// (+5.4 %), CD 0.00883 (+5.4 %), friction 0.00673; against 0.00899 (the geometric limit
// below) on 192 x 96: the pressure part 0.0023 -> 0.0021, friction unchanged. Alpha
// 10.13 on 256 x 128 from the free stream, 25 000 iterations: CL 1.1192 (+4.0 %), CD
// 0.01343 (+13.8 %), friction 0.00616, against 0.01449 on 192 x 96: the 10 deg miss is
// mostly the grid. There the residual stalls at 3.4 orders from 14 000 iterations on,
// its largest value in the trailing-edge wall cells (i = 0 / n - 1, j = 0), while CL
// wiggles by 3e-4: chatter at the sharp trailing edge (limiter or the Baldwin-Lomax
// search where the two boundary layers meet), not seen at 4.06 deg.
//
// Convergence (CD every 1000 iterations): alpha 0 from the free stream 0.01871, 0.01355,
// 0.01134, 0.01020, ..., 0.00832 (12 000), 0.00828, 0.00825, 0.00823, 0.00822, 0.00821,
// 0.00820 (18 000, settled, 6.5 orders); alpha 4.06 from alpha 0: 0.01099, 0.00987,
// 0.00951, 0.00931, 0.00920, 0.00913, 0.00908, 0.00906, 0.00903, 0.00902 (10 000 cap,
// 4.8 orders, CL still rising 0.15 % per 1000); alpha 10.13 from 4.06: 0.02375, 0.01808,
// 0.01640, 0.01565, ..., 0.01464 (8000), 0.01455, 0.01449 (cap, 4.8 orders). The histories
// are monotone and their successive differences fall by a constant factor (0.7 per 1000
// for CD, 0.8 for CL at 4 deg): one slow mode, not a limit cycle of the Baldwin-Lomax
// search or the limiter; the geometric limits are CD 0.00818 / 0.00899 / 0.01448 and
// CL 0.459 at 4.06 deg (+5.6 %, over the 5 % target once converged). The slow mode is the
// boundary layer's development (on a 96 x 48 grid at 4.06 deg the friction part carries
// the drift: 0.0142 -> 0.0068 over 6000 iterations, the pressure part stays near 0.0039)
// with local time steps set by the wall-normal eigenvalues of cells of aspect ratio up to
// 1e4; the largest residual sits in the wall cells. CFL 100, 1000 and 10 000 give the same
// history on a 96 x 48 grid (LU-SGS's diagonal, not the CFL, limits the step), so a larger
// CFL does not help; a wall-normal line-implicit or preconditioned (Weiss-Smith) scheme
// would be the remedy.
#include <doctest/doctest.h>

#include <array>
#include <iomanip>
#include <memory>
#include <sstream>

#include "validation_support.hpp"

using namespace squall;
using namespace squall::validation;

namespace {

struct ladson {
  std::map<std::string, std::vector<std::array<double, 3>>> zones;  // alpha, cl, cd

  explicit ladson(const csv_table& t) {
    const int cz = t.column("zone"), ca = t.column("alpha_deg"), cl = t.column("cl"), cd = t.column("cd");
    for (const auto& r : t.rows)
      zones[r[std::size_t(cz)]].push_back(
          {std::stod(r[std::size_t(ca)]), std::stod(r[std::size_t(cl)]), std::stod(r[std::size_t(cd)])});
    for (auto& [z, v] : zones) std::sort(v.begin(), v.end());
  }
  /// mean over the zones of column c (1 cl, 2 cd) interpolated at alpha (deg)
  double at(double alpha, int c) const {
    double sum = 0.0;
    for (const auto& [z, v] : zones) {
      std::size_t k = 1;
      while (k + 1 < v.size() && v[k][0] < alpha) ++k;
      const auto& a = v[k - 1];
      const auto& b = v[k];
      sum += a[std::size_t(c)] + (b[std::size_t(c)] - a[std::size_t(c)]) * (alpha - a[0]) / (b[0] - a[0]);
    }
    return sum / double(zones.size());
  }
  /// least-squares dCL/dalpha (per degree) over |alpha| <= a_max
  double slope(double a_max) const {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [z, v] : zones)
      for (const auto& p : v)
        if (std::fabs(p[0]) <= a_max) {
          n += 1;
          sx += p[0];
          sy += p[1];
          sxx += p[0] * p[0];
          sxy += p[0] * p[1];
        }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  }
};

struct airfoil_result {
  double alpha = 0.0, cl = 0.0, cd = 0.0, cd_friction = 0.0, y_plus_max = 0.0, y_plus_mean = 0.0;
  int iterations = 0;
  double drop = 0.0, change = 0.0, seconds = 0.0;
};

generated_grid<2> grid() {
  naca_ogrid_spec sp;
  sp.n_around = 192;
  sp.n_normal = 96;
  sp.first_cell = 5e-6;
  sp.farfield = 100.0;
  return naca4_ogrid(naca4::from_digits("0012"), sp);
}

/// Converge at alpha_deg, from the free stream or from the state of `start` (the
/// previous angle: the boundary layers, whose growth is the slow part of the transient,
/// are then already there), for at most max_iterations.
std::unique_ptr<euler_solver<2>> run(double alpha_deg, const euler_solver<2>* start, int max_iterations,
                                     airfoil_result& r) {
  const auto g = grid();
  steady_settings st;
  st.cfl = 1e3;
  st.cfl_start = 2.0;
  st.cfl_ramp_iterations = 300;
  discretisation disc;
  disc.low_mach_fix = true;  // Rieper's fix of the acoustic dissipation at M 0.15 (roe.hpp)
  auto s = std::make_unique<euler_solver<2>>(g.blocks, g.patches, freestream<double, 2>{0.15, alpha_deg * M_PI / 180.0},
                                             disc, st);
  viscous_settings vs;
  vs.model = viscous_model::turbulent;
  vs.reynolds = 6e6;
  s->set_viscous(vs);
  if (start) s->q(0) = start->q(0);
  r.alpha = alpha_deg;
  const auto t0 = std::chrono::steady_clock::now();
  double res0 = 0.0, cl_prev = 0.0, cd_prev = 1.0;
  r.change = 1.0;
  // settled: CL and CD move by less than 1e-3 (relative, CL over max(|CL|, 0.1)) over 1000 iterations
  while (r.iterations < max_iterations && r.change > 1e-3) {
    for (int k = 0; k < 1000; ++k) {
      const double res = s->iterate();
      res0 = std::max(res0, res);
      r.drop = std::log10(res0 / res);
    }
    r.iterations += 1000;
    const auto c = s->forces({}, true);
    r.change = std::max(std::fabs(c.CL - cl_prev) / std::max(std::fabs(c.CL), 0.1), std::fabs(c.CD / cd_prev - 1.0));
    cl_prev = c.CL;
    cd_prev = c.CD;
    MESSAGE("alpha " << alpha_deg << " it " << r.iterations << " drop " << r.drop << " CL " << c.CL << " CD "
                     << c.CD << " change " << r.change);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto c = s->forces({}, true);
  r.cl = c.CL;
  r.cd = c.CD;
  const double a = alpha_deg * M_PI / 180.0;
  const auto& B = s->blocks()[0];
  const auto& vc = s->viscous().coefficients();
  const auto wall = wall_distribution<2>(vc, B, g.patches[0], s->w(0), {std::cos(a), std::sin(a)});
  for (const auto& w : wall) {
    r.y_plus_max = std::max(r.y_plus_max, w.y_plus);
    r.y_plus_mean += w.y_plus / double(wall.size());
  }
  // friction drag: the wall traction along the stream (unit chord, q_inf = 1/2)
  double fx = 0.0;
  for_each_patch_cell(B, g.patches[0], [&](const std::array<int, 3>&, const std::array<int, 3>& fc) {
    const auto t = wall_viscous_force<2>(vc, B, g.patches[0], s->w(0), fc);
    fx += t[0] * std::cos(a) + t[1] * std::sin(a);
  });
  r.cd_friction = fx / 0.5;
  return s;
}

}  // namespace

TEST_CASE("NACA 0012 M 0.15 Re 6e6 Baldwin-Lomax: CL, CD against Ladson's experiment") {
  const ladson exp(read_csv(reference_dir() / "naca0012_ladson_exp_clcd_M0p15.csv"));
  REQUIRE(exp.zones.size() == 3);
  const double slope_exp = exp.slope(10.2);
  std::vector<airfoil_result> rs(3);
  const double alphas[3] = {0.0, 4.06, 10.13};
  auto s0 = run(alphas[0], nullptr, 30000, rs[0]);
  auto s1 = run(alphas[1], s0.get(), 10000, rs[1]);
  s0.reset();
  auto s2 = run(alphas[2], s1.get(), 10000, rs[2]);
  for (const auto& r : rs) {
    const double cl_e = exp.at(r.alpha, 1), cd_e = exp.at(r.alpha, 2);
    std::ostringstream line;
    line << std::fixed << std::setprecision(5) << "alpha " << r.alpha << ": CL " << r.cl << " (Ladson " << cl_e
         << ", " << std::showpos << std::setprecision(2) << 100.0 * (r.cl / cl_e - 1.0) << " %)" << std::noshowpos
         << std::setprecision(5) << " CD " << r.cd << " (Ladson " << cd_e << ", " << std::showpos
         << std::setprecision(1) << 100.0 * (r.cd / cd_e - 1.0) << " %)" << std::noshowpos << std::setprecision(5)
         << " friction CD " << r.cd_friction << " | y+ max " << std::setprecision(2) << r.y_plus_max << " mean "
         << r.y_plus_mean << " | " << r.iterations << " iterations, drop " << r.drop << ", last change "
         << std::setprecision(5) << r.change << ", " << std::setprecision(0) << r.seconds << " s";
    MESSAGE(line.str());
  }
  const double slope = (rs[2].cl - rs[0].cl) / (rs[2].alpha - rs[0].alpha);
  const double slope4 = (rs[1].cl - rs[0].cl) / (rs[1].alpha - rs[0].alpha);
  MESSAGE("lift slope 0..10 deg " << slope << " /deg, 0..4 deg " << slope4 << " /deg; Ladson least squares "
                                  << slope_exp << " /deg (" << 100.0 * (slope / slope_exp - 1.0) << " %)");
  // The targets of the brief (Baldwin-Lomax on a good grid): CL within 5 % where it is not
  // near zero, the lift slope within 5 %, CD within 15 %; first-cell y+ about 1. Written
  // as relative errors (doctest::Approx adds its scale 1 to the magnitude).
  for (const auto& r : rs) {
    CAPTURE(r.alpha);
    if (r.alpha > 1.0) CHECK(std::fabs(r.cl / exp.at(r.alpha, 1) - 1.0) < 0.05);
    CHECK(std::fabs(r.cd / exp.at(r.alpha, 2) - 1.0) < 0.15);
    CHECK(r.y_plus_max < 2.0);
  }
  CHECK(std::fabs(slope / slope_exp - 1.0) < 0.05);
}
