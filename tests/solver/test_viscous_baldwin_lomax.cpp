/// \file
/// \brief Tests of turbulence/baldwin_lomax.hpp: Green-Gauss vorticity exact for linear
/// velocity fields on curvilinear grids, the inner layer's mixing length on a
/// law-of-the-wall profile (mu_t / mu = kappa y+ D^2 where du+/dy+ = 1 / (kappa y+)),
/// the outer layer's Clauser form beyond the crossover, and mu_t = 0 on the wall face.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mapped_grid.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/solver/steady_solver.hpp"
#include "squall/turbulence/baldwin_lomax.hpp"

using namespace squall;

TEST_CASE(
    "Green-Gauss vorticity of a linear velocity field converges at second order on a curvilinear "
    "grid") {
  // u = A x + c. Face means of the two cell values are the field at the midpoint of the
  // centres, not at the face centre, so the gradient is exact only on uniform grids and
  // second order on smooth ones (a 12 % stretching ratio gives 0.4 %).
  auto error = [](auto dim_tag, int m) {
    constexpr int Dim = decltype(dim_tag)::value;
    std::array<int, 3> n{3 * m, 3 * m, Dim == 3 ? 3 * m : 1};
    svec<double, Dim> lo{}, len{};
    for (int d = 0; d < Dim; ++d) len[d] = 1.0;
    const auto B = test::mapped_block<Dim>(n, lo, len, 0.04);
    const double A[3][3] = {{0.3, -1.2, 0.4}, {0.7, 0.1, -0.5}, {0.2, 0.9, -0.4}};
    cell_field<double, n_vars<Dim>> w(B.n_padded(), 1.0);
    const int nk = Dim == 3 ? n[2] : 1;
    // interior and the face halos (the stencil of vorticity_magnitude)
    for (int k = -(Dim == 3); k < nk + (Dim == 3); ++k)
      for (int j = -1; j <= n[1]; ++j)
        for (int i = -1; i <= n[0]; ++i) {
          const int out =
              (i < 0 || i >= n[0]) + (j < 0 || j >= n[1]) + (Dim == 3 && (k < 0 || k >= nk));
          if (out > 1) continue;
          // halo centres by reflection of the interior ones through the face
          std::array<int, 3> c{std::clamp(i, 0, n[0] - 1), std::clamp(j, 0, n[1] - 1),
                               std::clamp(k, 0, nk - 1)};
          auto x = B.cell_centre(c[0], c[1], c[2]);
          if (out == 1) {
            int d = (i < 0 || i >= n[0]) ? 0 : (j < 0 || j >= n[1]) ? 1 : 2;
            std::array<int, 3> f = c;
            if ((d == 0 && i >= n[0]) || (d == 1 && j >= n[1]) || (d == 2 && k >= nk)) f[d] += 1;
            const auto xf = B.face_centre(d, f[0], f[1], f[2]);
            for (int e = 0; e < Dim; ++e) x[e] = 2.0 * xf[e] - x[e];
          }
          const std::ptrdiff_t p = B.idx(i, j, k);
          for (int a = 0; a < Dim; ++a) {
            double u = 0.1 * a;
            for (int b = 0; b < Dim; ++b) u += A[a][b] * x[b];
            w(1 + a, p) = u;
          }
        }
    std::vector<double> om;
    vorticity_magnitude<Dim>(B, w, om);
    double expect;
    if constexpr (Dim == 2) {
      expect = std::fabs(A[1][0] - A[0][1]);
    } else {
      const double o0 = A[2][1] - A[1][2], o1 = A[0][2] - A[2][0], o2 = A[1][0] - A[0][1];
      expect = std::sqrt(o0 * o0 + o1 * o1 + o2 * o2);
    }
    double worst = 0.0;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          worst = std::max(worst, std::fabs(om[B.idx(i, j, k)] / expect - 1.0));
    return worst;
  };
  for (int dim : {2, 3}) {
    double e[3];
    for (int m = 1; m <= 3; ++m)
      e[m - 1] = dim == 2 ? error(std::integral_constant<int, 2>{}, 1 << m)
                          : error(std::integral_constant<int, 3>{}, 1 << m);
    const double o1 = std::log2(e[0] / e[1]), o2 = std::log2(e[1] / e[2]);
    MESSAGE(dim << "D: relative max errors " << e[0] << ", " << e[1] << ", " << e[2] << ": orders "
                << o1 << ", " << o2);
    CHECK(o2 > 1.8);
    CHECK(e[2] < 0.01);
  }
}

namespace {

/// Reichardt's law of the wall u+(y+) (smooth through the sublayer, log law beyond).
double reichardt(double yp) {
  const double k = 0.41;
  return std::log(1.0 + k * yp) / k +
         7.8 * (1.0 - std::exp(-yp / 11.0) - yp / 11.0 * std::exp(-yp / 3.0));
}
double reichardt_slope(double yp) {
  const double k = 0.41;
  return 1.0 / (1.0 + k * yp) + 7.8 * (std::exp(-yp / 11.0) / 11.0 - std::exp(-yp / 3.0) / 11.0 +
                                       yp / 33.0 * std::exp(-yp / 3.0));
}

}  // namespace

TEST_CASE(
    "Baldwin-Lomax on a Reichardt + Coles-wake profile: inner mixing length, outer Clauser form, "
    "wall value") {
  // a column of cells over a wall: u+ = Reichardt(y+) + (2 Pi / kappa) sin^2(pi y / (2 delta))
  // up to delta, U = 1 beyond, rho = 1, uniform p, mu = 1 / Re (constant law)
  const double re = 1e6, mach = 0.3, delta = 0.03, Pi = 0.55, k41 = 0.41;
  const double mu = 1.0 / re, p_inf = 1.0 / (1.4 * mach * mach);
  double u_tau = 0.04;
  for (int it = 0; it < 100; ++it) u_tau = 1.0 / (reichardt(delta * u_tau / mu) + 2.0 * Pi / k41);
  auto u_of = [&](double y) {
    if (y >= delta) return 1.0;
    const double s = std::sin(0.5 * M_PI * y / delta);
    return u_tau * (reichardt(y * u_tau / mu) + 2.0 * Pi / k41 * s * s);
  };
  auto dudy = [&](double y) {
    if (y >= delta) return 0.0;
    return u_tau * (u_tau / mu * reichardt_slope(y * u_tau / mu) +
                    2.0 * Pi / k41 * 0.5 * M_PI / delta * std::sin(M_PI * y / delta));
  };
  const int nj = 96;
  std::vector<double> yn(nj + 1, 0.0);
  {
    double h = 2e-6;
    for (int j = 1; j <= nj; ++j, h *= 1.1) yn[std::size_t(j)] = yn[std::size_t(j) - 1] + h;
  }
  block<2> B({4, nj, 1});
  for (int j = 0; j <= nj; ++j)
    for (int i = 0; i <= 4; ++i) B.set_node(i, j, 0, {0.01 * i, yn[std::size_t(j)]});
  B.compute_metrics();
  std::vector<bc_patch> patches(2);
  patches[0].face = {1, 0};
  patches[0].type = bc_type::wall;
  patches[1].face = {1, 1};
  patches[1].type = bc_type::extrapolate;
  std::vector<periodic_pair<2>> periodic{{0, {0, 0}, 0, {0, 1}, {0.04, 0.0}}};
  euler_solver<2> s({B}, patches, {mach, 0.0}, {}, {}, ideal_gas{}, periodic);
  viscous_settings vs;
  vs.model = viscous_model::turbulent;
  vs.reynolds = re;
  vs.law = viscosity_law_type::constant;
  s.set_viscous(vs);
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int) {
    s.q(0).set(p, ideal_gas{}.to_conservative<2>(
                      state<double, 2>{1.0, u_of(B.cell_centre(i, j)[1]), 0.0, p_inf}));
  });
  s.residual();
  const auto& mut = *s.viscous().eddy_viscosity(0);
  // the model evaluated on the exact profile: F_max on a fine grid of y
  const baldwin_lomax_constants k;
  auto damp = [&](double y) { return 1.0 - std::exp(-y * u_tau / mu / k.a_plus); };
  double f_max = 0.0, y_max = 0.0;
  for (int m = 1; m <= 200000; ++m) {
    const double y = 1.5 * delta * m / 200000.0;
    const double f = y * dudy(y) * damp(y);
    if (f > f_max) {
      f_max = f;
      y_max = y;
    }
  }
  const double f_wake = std::min(y_max * f_max, k.c_wk * y_max / f_max);  // u_dif = 1
  auto inner = [&](double y) {
    const double l = k.kappa * y * damp(y);
    return l * l * dudy(y);
  };
  auto outer = [&](double y) {
    return k.clauser * k.c_cp * f_wake / (1.0 + 5.5 * std::pow(k.c_kleb * y / y_max, 6.0));
  };
  double worst_in = 0.0, worst_out = 0.0, y_cross = 0.0;
  int n_in = 0, n_out = 0;
  for (int j = 0; j < nj; ++j) {
    const double y = B.cell_centre(2, j)[1];
    if (y > delta) break;
    if (y * u_tau / mu < 1.0) continue;  // mu_t / mu < 1e-3 there
    const double mi = inner(y), mo = outer(y), m = mut[B.idx(2, j)];
    if (mi < mo) {
      worst_in = std::max(worst_in, std::fabs(m / mi - 1.0));
      ++n_in;
    } else {
      if (y_cross == 0.0) y_cross = y;
      // the crossover cell itself may sit on either side (discrete F_max)
      if (y > 1.2 * y_cross) {
        worst_out = std::max(worst_out, std::fabs(m / mo - 1.0));
        ++n_out;
      }
    }
  }
  MESSAGE("u_tau " << u_tau << ", y_max/delta " << y_max / delta << ", crossover y/delta "
                   << y_cross / delta << " (y+ " << y_cross * u_tau / mu << "); inner: " << n_in
                   << " cells, worst " << worst_in << "; outer: " << n_out << " cells, worst "
                   << worst_out);
  CHECK(n_in > 30);
  CHECK(n_out > 10);
  CHECK(worst_in < 0.01);              // wall shear from the first cell, Green-Gauss vorticity
  CHECK(worst_out < 0.02);             // F_max and y_max from the parabola through cell values
  CHECK(y_cross * u_tau / mu > 30.0);  // in the log layer
  // on the wall face the eddy viscosity vanishes: the ghost is minus the first cell
  CHECK(mut[B.idx(2, -1)] == doctest::Approx(-mut[B.idx(2, 0)]));
  CHECK(mut[B.idx(2, 0)] < 1e-3 * mu);
}

// ---- the wall lines in batches -------------------------------------------------------------

TEST_CASE("Baldwin-Lomax wall lines: batches of neighbouring lines equal one line at a time (bit for bit when optimised)") {
  // A curved 3D block, 7 cells along i (a batch of 4 lines and 3 single ones on the walls
  // normal to j and k), walls on jmin, kmax (batched) and imin (one line at a time), a
  // flow whose boundary-layer thickness changes with i and k (each lane's F_max at its
  // own m) and a still corner (i, k <= 3: lines without shear beside lines with it in
  // one batch). baldwin_lomax must equal wall_lines run over T = double line by line,
  // in the same wall order, bit for bit.
  const std::array<int, 3> n{7, 24, 9};
  const auto B = test::mapped_block<3>(n, {0.0, 0.0, 0.0}, {1.0, 0.5, 1.0}, 0.03);
  const double p_inf = 1.0 / (1.4 * 0.25);
  cell_field<double, n_vars<3>> w(B.n_padded(), 1.0);
  for (int k = -2; k < n[2] + 2; ++k)
    for (int j = -2; j < n[1] + 2; ++j)
      for (int i = -2; i < n[0] + 2; ++i) {
        const int jj = j < 0 ? -1 - j : j;  // no-slip ghosts: the mirrored velocity, negated
        const double sg = j < 0 ? -1.0 : 1.0;
        const double t = std::tanh((jj + 0.5) / (3.0 + 0.4 * i + 0.3 * k));
        const bool still = i <= 3 && k <= 3;
        const double u = still ? 0.0 : 0.5 * t * (1.0 + 0.05 * std::sin(i + 2.0 * k));
        const double v = still ? 0.0 : 0.02 * std::sin(0.3 * jj + i);
        const double ww = still ? 0.0 : 0.05 * std::cos(0.5 * i - k) * t;
        w.set(B.idx(i, j, k), state<double, 3>{1.0 + 0.01 * std::sin(i + jj + k), sg * u, sg * v, sg * ww,
                                               p_inf * (1.0 + 0.02 * std::cos(jj))});
      }
  std::vector<bc_patch> walls(3);
  walls[0].face = {1, 0};
  walls[1].face = {2, 1};
  walls[2].face = {0, 0};
  for (auto& p : walls) p.type = bc_type::wall;
  const auto mu = [&](const state<double, 3>& s) { return 1e-5 * std::pow(s[4] / (s[0] * p_inf), 0.7); };
  const baldwin_lomax_constants k;
  std::vector<double> mut;
  baldwin_lomax<3>(B, walls, w, mu, mut, k);
  // the reference: one line at a time
  std::vector<double> om, ref(B.n_padded(), 0.0), dist(B.n_padded(), 1e300);
  vorticity_magnitude<3>(B, w, om);
  detail::bl::line_buffers<double> lb;
  for (const auto& p : walls) {
    const int out = p.face.side == 0 ? -1 : 1;
    for_each_patch_cell(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc) {
      detail::bl::wall_lines<double>(B, p.face.dir, out, c, fc, w, mu, om, k, dist, ref, lb);
    });
  }
  // Same bits needs the same FMA contractions in the two instantiations (batch and
  // double) of wall_lines, which GCC chooses per compiled copy: they agree in the
  // optimised builds (ci, release), but the sanitizers' instrumentation changes them (the
  // asan preset: 90 cells of batched lines, within 2.2e-15 relative), so
  // there the lanes are held to rounding instead.
#if defined(__SANITIZE_ADDRESS__)
  const double tol = 1e-14;
#else
  const double tol = 0.0;
#endif
  int differ = 0, beyond = 0, zero = 0, positive = 0;
  double worst = 0.0;
  for (int kk = 0; kk < n[2]; ++kk)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t p = std::size_t(B.idx(i, j, kk));
        if (mut[p] != ref[p]) {
          const double rel = std::fabs(mut[p] - ref[p]) / std::fabs(ref[p]);
          ++differ;
          beyond += !(rel <= tol);  // NaN too
          worst = std::max(worst, rel);
        }
        zero += mut[p] == 0.0;
        positive += mut[p] > 0.0;
      }
  MESSAGE("cells with mu_t > 0: " << positive << ", = 0: " << zero << ", differing from one line at a time: " << differ
                                  << " (worst relative " << worst << ")");
  CHECK(beyond == 0);
  CHECK(zero > 0);              // the still corner's lines
  CHECK(positive > 7 * 24 * 6);  // the rest
}

TEST_CASE("van Driest damping: 1 - exp(x) to the bit, with exp skipped below x = -38") {
  using T = simd_t<double>;
  constexpr std::size_t L = lanes_v<T>;
  for (int m = 0; m <= 5000; ++m) {
    const double x = -50.0 * m / 5000.0;
    const double expect = 1.0 - std::exp(x);
    CHECK(detail::bl::van_driest(x) == expect);
    std::array<double, L> a;
    for (std::size_t l = 0; l < L; ++l) a[l] = x - 0.01 * double(l);  // lanes either side of -38
    const auto d = detail::bl::lanes_of(detail::bl::van_driest(T::load_unaligned(a.data())));
    for (std::size_t l = 0; l < L; ++l) CHECK(d[l] == 1.0 - std::exp(a[l]));
  }
  CHECK(1.0 - std::exp(-38.0) == 1.0);
}

// ---- the wake form ----------------------------------------------------------------------

namespace {

/// The wake form by hand for Gaussian defects u = U - dU exp(-(y/b)^2) on each side of
/// the centre: |omega| = |du/dy| = 2 dU (y / b^2) exp(-(y/b)^2), F = y |omega| peaks at
/// y = b with 2 dU / e, so the side of the larger dU gives F_max (dU_f, b_f): y_max = b_f,
/// F_max = 2 dU_f / e, u_dif = dU_f; F_wake = min(y_max F_max, C_wk y_max u_dif^2 /
/// F_max) = b_f dU_f min(2/e, C_wk e / 2); outer mu_t = rho K C_cp F_wake / (1 + 5.5
/// (C_kleb y / b_f)^6), inner (kappa y)^2 |omega| (D = 1), rho = 1; the inner value up to
/// the crossover y_c (the first y where it exceeds the outer). near: within a cell
/// spacing h of y_c (the discrete crossover may fall on either side).
struct wake_value {
  double mut;
  bool near;
};
wake_value gaussian_wake_mut(double y, double dU, double b, double dU_f, double b_f, double h) {
  const baldwin_lomax_constants k;
  const double e = std::exp(1.0);
  const double f_wake = b_f * dU_f * std::min(2.0 / e, k.c_wk * e / 2.0);
  auto outer = [&](double z) { return k.clauser * k.c_cp * f_wake / (1.0 + 5.5 * std::pow(k.c_kleb * z / b_f, 6.0)); };
  auto inner = [&](double z) { return std::pow(k.kappa * z, 2) * 2.0 * dU * z / (b * b) * std::exp(-z * z / (b * b)); };
  double yc = 0.0;
  while (inner(yc) < outer(yc) && yc < 10.0 * b) yc += 1e-5 * b;
  return {y < yc ? inner(y) : outer(y), std::fabs(y - yc) < h};
}

}  // namespace

TEST_CASE("Baldwin-Lomax wake form on Gaussian wake defects: one-sided (mirror plane) and two-sided (O-grid cut)") {
  const double p = 1.0 / (1.4 * 0.25);
  const auto mu = [](const state<double, 2>&) { return 1e-6; };
  SUBCASE("one-sided: the symmetry plane behind a plate's trailing edge") {
    // 4 x 100 uniform cells over [0, 0.04] x [0, 0.5]; jmin: wall on i = 0, 1, symmetry
    // behind it (the wake centreline), flow along +x
    const int ni = 4, nj = 100;
    const double h = 0.005, b = 0.1, U = 0.5, A = 0.3;
    block<2> B({ni, nj, 1});
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) B.set_node(i, j, 0, {0.01 * i, h * j});
    B.compute_metrics();
    std::vector<bc_patch> patches(2);
    patches[0].face = patches[1].face = {1, 0};
    patches[0].cells[0] = {0, 1};
    patches[1].cells[0] = {2, 3};
    patches[1].type = bc_type::symmetry;
    const auto wakes = baldwin_lomax_wakes<2>(B, 0, patches);
    REQUIRE(wakes.size() == 1);
    CHECK(!wakes[0].cut);
    CHECK(wakes[0].along == 0);
    CHECK(wakes[0].sign == 1);
    cell_field<double, n_vars<2>> w(B.n_padded(), 1.0);
    for (int j = -2; j < nj + 2; ++j)
      for (int i = -2; i < ni + 2; ++i) {
        const double y = std::fabs((j + 0.5) * h);  // mirror image below the plane
        w.set(B.idx(i, j), state<double, 2>{1.0, U * (1.0 - A * std::exp(-y * y / (b * b))), 0.0, p});
      }
    std::vector<double> mut;
    baldwin_lomax<2>(B, {}, w, mu, mut, {}, wakes);  // no wall line reaches these cells
    double worst = 0.0;
    int cells = 0;
    for (int j = 0; j < nj; ++j) {
      const double y = (j + 0.5) * h;
      if (y > 3.0 * b) break;
      const auto ex = gaussian_wake_mut(y, U * A, b, U * A, b, h);
      if (ex.near) continue;
      worst = std::max(worst, std::fabs(mut[B.idx(3, j)] / ex.mut - 1.0));
      ++cells;
    }
    MESSAGE("one-sided wake: " << cells << " cells, worst relative error " << worst);
    CHECK(cells >= 56);  // all but the cells at the crossover
    CHECK(worst < 0.01);
    // reversed flow: the plane is then ahead of the wall, not a wake
    for (int j = -2; j < nj + 2; ++j)
      for (int i = -2; i < ni + 2; ++i) w(1, B.idx(i, j)) = -w(1, B.idx(i, j));
    baldwin_lomax<2>(B, {}, w, mu, mut, {}, wakes);
    CHECK(mut[B.idx(3, 10)] == 0.0);
  }
  SUBCASE("two-sided: the cut of an O-grid, a deeper, wider defect on one side") {
    // an O-grid ring: a wall circle r = 20, one radial cell to r = 30, then 2 cells to
    // 30.1; the cut at theta = 0 (i = 0 and i = N meet), cells of arc 0.005 (at the
    // middle ring, r_c = 30.025) for |s| < 0.6 then growing. The wall makes the cut a
    // wake centreline and, 10 away, bounds the wake lines (the far side of the ring,
    // where the two outer streams meet, is off them). Flow radial (along the cut, away
    // from the wall), a function of the arc s = r_c theta only: u_c + dU (1 - exp(-(s /
    // b)^2)), dU = 0.15, b = 0.1 above (outer stream 0.5), dU = 0.3375, b = 0.15 below
    // (0.6875; the same curvature at the centre, so the slowest point is on the cut).
    // |omega| = r_c / r |du/ds|; the joined profile's F_max and u_dif are the lower
    // half's, y = |s| on both sides; the wall lines carry no shear (mu_t 0).
    const double R = 30.025, h = 0.005, u_c = 0.35;
    const double dU[2] = {0.15, 0.3375}, bw[2] = {0.1, 0.15};  // above, below
    std::vector<double> s;  // arc stations of one half at r = R, 0 .. pi R
    for (int m = 0; m <= 120; ++m) s.push_back(h * m);
    const auto g = detail::gen::geometric_points(h, M_PI * R - 0.6, 80);
    for (std::size_t m = 1; m < g.size(); ++m) s.push_back(0.6 + g[m]);
    const int half = int(s.size()) - 1, ni = 2 * half, nj = 3;
    std::vector<double> th(std::size_t(ni) + 1);
    for (int i = 0; i <= half; ++i) {
      th[std::size_t(i)] = s[std::size_t(i)] / R;
      th[std::size_t(ni - i)] = 2.0 * M_PI - s[std::size_t(i)] / R;
    }
    block<2> B({ni, nj, 1});
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const double r = j == 0 ? 20.0 : 29.95 + 0.05 * j, t = th[std::size_t(i % ni)];  // node N repeats node 0
        B.set_node(i, j, 0, {r * std::cos(t), -r * std::sin(t)});  // clockwise, as ogrid_block
      }
    B.compute_metrics();
    std::vector<bc_patch> patches(2);
    patches[0].face = {1, 0};
    patches[1].face = {1, 1};
    patches[1].type = bc_type::farfield;
    const auto wakes = baldwin_lomax_wakes<2>(B, 0, patches);
    REQUIRE(wakes.size() == 1);
    CHECK(wakes[0].cut);
    CHECK(wakes[0].patch.face.dir == 0);
    CHECK(wakes[0].along == 1);
    auto signed_arc = [&](int i, int j) {  // r_c theta of the cell centre, theta in (-pi, pi]
      const auto x = B.cell_centre(((i % ni) + ni) % ni, std::clamp(j, 0, nj - 1));
      return R * std::atan2(x[1], x[0]);
    };
    cell_field<double, n_vars<2>> w(B.n_padded(), 1.0);
    for (int j = -2; j < nj + 2; ++j)
      for (int i = -2; i < ni + 2; ++i) {
        const auto x = B.cell_centre(((i % ni) + ni) % ni, std::clamp(j, 0, nj - 1));
        const double sa = signed_arc(i, j), r = std::hypot(x[0], x[1]);
        const int side = sa > 0.0 ? 0 : 1;
        const double u = u_c + dU[side] * (1.0 - std::exp(-sa * sa / (bw[side] * bw[side])));
        w.set(B.idx(i, j), state<double, 2>{1.0, u * x[0] / r, u * x[1] / r, p});
      }
    std::vector<double> mut;
    baldwin_lomax<2>(B, {patches[0]}, w, mu, mut, {}, wakes);
    // the middle ring (its Green-Gauss stencil is all interior cells), both sides
    double worst = 0.0;
    int cells = 0;
    for (int i = 0; i < ni; ++i) {
      const double sa = signed_arc(i, 1);
      if (std::fabs(sa) > 2.5 * bw[1]) continue;
      const int side = sa > 0.0 ? 0 : 1;
      const auto ex = gaussian_wake_mut(std::fabs(sa), dU[side], bw[side], dU[1], bw[1], h);
      if (ex.near) continue;
      worst = std::max(worst, std::fabs(mut[B.idx(i, 1)] / ex.mut - 1.0));
      ++cells;
    }
    MESSAGE("two-sided wake: " << cells << " cells, worst relative error " << worst);
    CHECK(cells >= 75 + 75 - 6);  // |s| < 2.5 b on each side, but the cells at the crossovers
    CHECK(worst < 0.01);
    // the wake lines end where the wall is nearer: the far side keeps the (zero) wall value
    CHECK(mut[B.idx(half, 1)] == 0.0);
    // the halos across the cut hold the other side's cells
    CHECK(mut[B.idx(-1, 1)] == mut[B.idx(ni - 1, 1)]);
    CHECK(mut[B.idx(ni, 1)] == mut[B.idx(0, 1)]);
  }
}
