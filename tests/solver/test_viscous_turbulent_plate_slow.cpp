/// \file
/// \brief Turbulent flat plate with Baldwin-Lomax: the NASA TMR zero-pressure-gradient
/// plate (M 0.2, Re 5e6 per unit length, plate 0 <= x <= 2) on a grid like TMR's 69 x 49
/// (64 plate cells, wall spacing 4e-6, first-cell y+ < 0.6): c_f against Karman-Schoenherr
/// (flatplate_cf_karman_schoenherr.csv, NASA TMR) at the computed Re_theta within TMR's
/// 5 % band for 4000 < Re_theta < 13000, and u+(y+) at Re_theta near 1e4 against Coles'
/// law of the wall and wake (flatplate_uplus_yplus_coles_Retheta1e4.csv). TMR has no
/// Baldwin-Lomax results for this case (flatplate_correlations.md), so the comparison is
/// with the correlations only. The plate ends at the outflow (sp.wake = 0, as TMR's), so
/// Baldwin-Lomax's wake form does not act here; with a wake region 0.5 long behind the
/// trailing edge (16 cells, symmetry plane) it changes c_f by less than 0.5 % up to
/// x = 1.87 and raises it at the last two stations by 1.4 % (x = 1.92) and 16 % (x =
/// 1.975: 3.32e-3 against 2.86e-3 with mu_t = 0 in the wake, Karman-Schoenherr 2.49e-3).

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "turbulent_plate_case.hpp"

using namespace squall;

namespace {

double interpolate(const std::vector<std::pair<double, double>>& t, double x) {
  auto it = std::lower_bound(t.begin(), t.end(), std::pair{x, -1e300});
  if (it == t.begin()) return it->second;
  if (it == t.end()) return t.back().second;
  const auto& [x1, y1] = *it;
  const auto& [x0, y0] = *(it - 1);
  return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
}

}  // namespace

TEST_CASE("turbulent flat plate, Baldwin-Lomax, M 0.2, Re 5e6: c_f against Karman-Schoenherr") {
  const std::filesystem::path dir(SQUALL_REFERENCE_DIR);
  const auto ks = test::read_two_columns((dir / "flatplate_cf_karman_schoenherr.csv").string());
  auto coles =
      test::read_two_columns((dir / "flatplate_uplus_yplus_coles_Retheta1e4.csv").string());
  std::sort(coles.begin(), coles.end());
  REQUIRE(ks.size() > 50);
  REQUIRE(coles.size() > 1000);
  // the file is the closed form: check the formula we use against it
  for (const auto& [rt, cf] : ks)
    CHECK(test::cf_karman_schoenherr(rt) == doctest::Approx(cf).epsilon(1e-5));

  flat_plate_spec sp;
  sp.upstream = 0.33;
  sp.plate = 2.0;
  sp.wake = 0.0;
  sp.height = 1.0;
  sp.n_upstream = 12;
  sp.n_plate = 64;
  sp.n_normal = 64;
  sp.first_cell = 4e-6;
  sp.le_spacing = 2e-3;
  sp.te_spacing = 5e-2;
  test::turbulent_plate tp(5e6, sp);
  double cd_prev = 0.0, change = 1.0, drop = 0.0;
  while (tp.iterations < 40000 && change > 1e-4) {
    for (int k = 0; k < 2000; ++k) drop = tp.step();
    const double cd = to_double(tp.s.forces({}, true).CD);
    change = std::fabs(cd / cd_prev - 1.0);
    cd_prev = cd;
  }
  const auto st = tp.stations();
  double e_max = 0.0, e_mean = 0.0, y_plus = 0.0;
  int n = 0;
  const test::turbulent_station* at1e4 = nullptr;
  for (const auto& q : st) {
    if (q.x > 0.05) y_plus = std::max(y_plus, q.y_plus);
    // the last 10 % of the plate meets the outflow boundary: left out
    if (q.re_theta < 4000.0 || q.re_theta > 13000.0 || q.x > 1.8) continue;
    const double e = q.cf / interpolate(ks, q.re_theta) - 1.0;
    e_max = std::max(e_max, std::fabs(e));
    e_mean += e;
    ++n;
    if (!at1e4 || std::fabs(q.re_theta - 1e4) < std::fabs(at1e4->re_theta - 1e4)) at1e4 = &q;
  }
  e_mean /= std::max(n, 1);
  REQUIRE(at1e4);
  // u+(y+) on that column, u_tau from the wall shear, nu_w from the first cell
  const auto& B = tp.s.blocks()[0];
  const auto& w = tp.s.w(0);
  const auto& c = tp.s.viscous().coefficients();
  const double tau_w = at1e4->cf * 0.5;
  const auto w1 = w.get(B.idx(at1e4->i, 0));
  const double rho_w = w1[0], nu_w = to_double(c.mu<2>(w1)) / rho_w,
               u_tau = std::sqrt(tau_w / rho_w);
  double du_max = 0.0, du_log = 0.0;
  for (int j = 0; j < B.n(1); ++j) {
    const double yp = B.cell_centre(at1e4->i, j)[1] * u_tau / nu_w;
    if (yp < 1.0) continue;
    if (yp > 3000.0) break;
    const double d = std::fabs(w(1, B.idx(at1e4->i, j)) / u_tau - interpolate(coles, yp));
    du_max = std::max(du_max, d);
    if (yp > 30.0 && yp < 300.0) du_log = std::max(du_log, d);
  }
  const double cd = to_double(tp.s.forces({}, true).CD) / 2.0;  // TMR: reference area 2
  MESSAGE(tp.iterations << " iterations, residual drop " << drop << ", last CD change " << change
                        << "; cf / cf_KS(Re_theta) - 1 over " << n
                        << " stations (4000 < Re_theta < 13000): max |.| " << e_max << ", mean "
                        << e_mean << "; first-cell y+ max " << y_plus << "; at x = " << at1e4->x
                        << " (Re_theta " << at1e4->re_theta << "): |u+ - u+_Coles| max " << du_max
                        << ", in 30 < y+ < 300 " << du_log << "; C_D (area 2) " << cd
                        << " (TMR SA finest 0.002860, not Baldwin-Lomax)");
  CHECK(change < 1e-4);
  CHECK(n > 15);
  CHECK(y_plus < 1.0);
  CHECK(e_max < 0.05);  // TMR's band
  CHECK(du_log < 1.0);
}
