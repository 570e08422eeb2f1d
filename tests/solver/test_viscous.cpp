/// \file
/// \brief Tests of solver/viscous.hpp and gas/viscosity.hpp: the thin-layer flux kernel
/// (consistency, the exact flux of linear profiles, rotational invariance, complex step
/// versus finite differences, batch lanes), the no-slip ghost state, and planar
/// compressible Couette flow with Sutherland's law against its closed form, converging
/// at second order; the block residual against the face-by-face kernel.

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <utility>
#include <vector>

#include "mapped_grid.hpp"
#include "scalar_types.hpp"
#include "squall/gas/viscosity.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/solver/steady_solver.hpp"
#include "squall/solver/viscous.hpp"

using namespace squall;
using namespace squall::test;

namespace {

template <int Dim>
state<double, Dim> prim(double rho, std::array<double, 3> v, double p) {
  state<double, Dim> w;
  w[0] = rho;
  for (int d = 0; d < Dim; ++d) w[1 + d] = v[d];
  w[Dim + 1] = p;
  return w;
}

template <int Dim>
vec<double, Dim> vec_of(std::array<double, 3> a) {
  vec<double, Dim> r;
  for (int d = 0; d < Dim; ++d) r[d] = a[d];
  return r;
}

viscous_coefficients coefficients(double re = 1000.0, double mach = 0.5) {
  viscous_settings s;
  s.model = viscous_model::laminar;
  s.reynolds = re;
  return viscous_coefficients::from(s, ideal_gas{}, mach);
}

template <class T, int Dim>
state<T, Dim> cast_state(const state<double, Dim>& w) {
  return broadcast<T>(w);
}

}  // namespace

TEST_CASE("Sutherland's law: 1/Re at the free stream, the SI law's ratio elsewhere") {
  viscosity_law law;
  law.reynolds = 2.5e6;
  law.T_inf = 216.65;
  CHECK(law.mu(1.0) == doctest::Approx(1.0 / 2.5e6).epsilon(1e-14));
  for (double T : {150.0, 216.65, 300.0, 600.0}) {
    const double ratio = sutherland_viscosity(T) / sutherland_viscosity(law.T_inf);
    CHECK(law.mu(T / law.T_inf) * law.reynolds == doctest::Approx(ratio).epsilon(1e-13));
  }
  law.type = viscosity_law_type::constant;
  CHECK(law.mu(3.0) == doctest::Approx(1.0 / 2.5e6));
  // complex step: d mu / d theta = mu (1.5 / theta - 1 / (theta + s))
  law.type = viscosity_law_type::sutherland;
  const double h = 1e-30, th = 1.3, s = isa::sutherland_S / law.T_inf;
  const auto mc = law.mu(std::complex<double>(th, h));
  CHECK(mc.imag() / h == doctest::Approx(law.mu(th) * (1.5 / th - 1.0 / (th + s))).epsilon(1e-12));
}

TEST_CASE_TEMPLATE("thin-layer flux: uniform state, linear shear and heat conduction, 2D and 3D", T,
                   SQUALL_SCALAR_TYPES) {
  const auto c = coefficients(100.0, 0.5);
  // uniform state: no flux, positive nu
  {
    const auto w = cast_state<T, 3>(prim<3>(1.1, {0.3, -0.2, 0.4}, 2.9));
    const auto f = thin_layer_flux<3>(c, w, w, T(0.01), T(0.01),
                                      broadcast<T>(vec_of<3>({0.2, 1.0, 0.1})), T(0.5));
    for (auto x : f.flux) CHECK(lane(x) == doctest::Approx(0.0).scale(1.0));
    CHECK(lane(f.nu) > 0.0);
  }
  // Couette shear on a Cartesian face: S = (0, A), volume V = A h, du = (U, 0):
  // tau_xy A = mu U / h A, energy u_f tau A; with a temperature jump the heat flux
  // is mu / Pr cp dT / h A.
  {
    const double A = 0.3, h = 0.05, U = 0.2, mu_t = 0.002;
    const auto wl = prim<2>(1.0, {0.0, 0.0}, 2.857142857142857);
    const auto wr = prim<2>(1.0, {U, 0.0}, 2.857142857142857);
    const auto f = thin_layer_flux<2>(c, cast_state<T, 2>(wl), cast_state<T, 2>(wr), T(mu_t),
                                      T(mu_t), broadcast<T>(vec_of<2>({0.0, A})), T(A * h));
    const double mu = c.mu<2>(wl);
    CHECK(lane(f.flux[0]) == 0.0);
    CHECK(lane(f.flux[1]) == doctest::Approx((mu + mu_t) * U / h * A).epsilon(1e-13));
    CHECK(lane(f.flux[2]) == doctest::Approx(0.0).scale(1.0));
    CHECK(lane(f.flux[3]) == doctest::Approx(0.5 * U * (mu + mu_t) * U / h * A).epsilon(1e-13));
    // normal stress: du = (0, V) gives 4/3 mu V / h A
    const auto wn = prim<2>(1.0, {0.0, U}, 2.857142857142857);
    const auto fn = thin_layer_flux<2>(c, cast_state<T, 2>(wl), cast_state<T, 2>(wn), T(0.0),
                                       T(0.0), broadcast<T>(vec_of<2>({0.0, A})), T(A * h));
    CHECK(lane(fn.flux[2]) == doctest::Approx(4.0 / 3.0 * mu * U / h * A).epsilon(1e-13));
    // conduction at rest: rho varies at fixed p, h = gamma/(gamma-1) p/rho
    const auto wt = prim<2>(0.9, {0.0, 0.0}, 2.857142857142857);
    const auto ft = thin_layer_flux<2>(c, cast_state<T, 2>(wl), cast_state<T, 2>(wt), T(0.0),
                                       T(0.0), broadcast<T>(vec_of<2>({0.0, A})), T(A * h));
    const double mu_m = 0.5 * (c.mu<2>(wl) + c.mu<2>(wt));
    const double dh = 3.5 * (wt[3] / wt[0] - wl[3] / wl[0]);
    CHECK(lane(ft.flux[3]) == doctest::Approx(mu_m / 0.72 * dh / h * A).epsilon(1e-13));
  }
}

TEST_CASE("thin-layer flux: rotational invariance in 3D") {
  const auto c = coefficients(500.0, 0.8);
  const auto wl = prim<3>(1.0, {0.3, -0.2, 0.1}, 1.0 / (1.4 * 0.64));
  const auto wr = prim<3>(0.9, {0.1, 0.25, -0.3}, 1.1 / (1.4 * 0.64));
  const auto S = vec_of<3>({0.7, 0.4, -0.2});
  // rotation about (1, 2, 3) / |.| by 0.7 rad (Rodrigues)
  const double a = 0.7, n0 = 1.0 / std::sqrt(14.0);
  const double k[3] = {n0, 2.0 * n0, 3.0 * n0};
  double R[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double K = (i == j) ? 0.0 : ((i + 1) % 3 == j ? -k[3 - i - j] : k[3 - i - j]);
      R[i][j] = (i == j ? std::cos(a) : 0.0) + std::sin(a) * K + (1.0 - std::cos(a)) * k[i] * k[j];
    }
  auto rot = [&](const vec<double, 3>& v) {
    vec<double, 3> r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i] += R[i][j] * v[j];
    return r;
  };
  auto rot_state = [&](state<double, 3> w) {
    const auto v = rot({w[1], w[2], w[3]});
    for (int d = 0; d < 3; ++d) w[1 + d] = v[d];
    return w;
  };
  const auto f = thin_layer_flux<3>(c, wl, wr, 0.001, 0.003, S, 0.2);
  const auto g = thin_layer_flux<3>(c, rot_state(wl), rot_state(wr), 0.001, 0.003, rot(S), 0.2);
  const auto fm = rot({f.flux[1], f.flux[2], f.flux[3]});
  CHECK(g.flux[0] == 0.0);
  for (int d = 0; d < 3; ++d) CHECK(g.flux[1 + d] == doctest::Approx(fm[d]).epsilon(1e-12));
  CHECK(g.flux[4] == doctest::Approx(f.flux[4]).epsilon(1e-12));
  CHECK(g.nu == doctest::Approx(f.nu).epsilon(1e-12));
}

TEST_CASE("thin-layer flux: complex step equals central differences for every input") {
  const auto c = coefficients(300.0, 0.6);
  const auto wl = prim<3>(1.0, {0.3, -0.2, 0.1}, 1.0 / (1.4 * 0.36));
  const auto wr = prim<3>(0.85, {0.1, 0.25, -0.3}, 1.2 / (1.4 * 0.36));
  const auto S = vec_of<3>({0.7, 0.4, -0.2});
  using C = std::complex<double>;
  const double h = 1e-30, e = 1e-6;
  // perturb each input in turn: 5 + 5 states, 2 eddy viscosities, 3 area, volume
  for (int q = 0; q < 16; ++q) {
    auto eval = [&](auto dx) {
      using TT = decltype(dx);
      auto l = broadcast<TT>(wl), r = broadcast<TT>(wr);
      auto s = broadcast<TT>(S);
      TT ml(0.002), mr(0.001), v(0.3);
      if (q < 5)
        l[q] += dx;
      else if (q < 10)
        r[q - 5] += dx;
      else if (q == 10)
        ml += dx;
      else if (q == 11)
        mr += dx;
      else if (q < 15)
        s[q - 12] += dx;
      else
        v += dx;
      return thin_layer_flux<3>(c, l, r, ml, mr, s, v);
    };
    const auto fc = eval(C(0.0, h));
    const auto fp = eval(e), fm = eval(-e);
    for (int v = 0; v < 5; ++v) {
      const double fd = (fp.flux[v] - fm.flux[v]) / (2.0 * e);
      CHECK(fc.flux[v].imag() / h == doctest::Approx(fd).epsilon(1e-7).scale(1e-6));
    }
    CHECK(fc.nu.imag() / h ==
          doctest::Approx((fp.nu - fm.nu) / (2.0 * e)).epsilon(1e-7).scale(1e-6));
  }
}

TEST_CASE("thin-layer flux: every batch lane equals the double kernel") {
  const auto c = coefficients(200.0, 0.4);
  state<batch_d, 2> l, r;
  std::vector<state<double, 2>> ls, rs;
  alignas(64) double buf[n_vars<2>][2][batch_d::size];
  for (std::size_t a = 0; a < batch_d::size; ++a) {
    ls.push_back(prim<2>(1.0 + 0.1 * a, {0.2 * a, -0.1, 0.0}, 4.0 + a));
    rs.push_back(prim<2>(0.9, {0.1, 0.05 * a, 0.0}, 4.2 - 0.1 * a));
    for (std::size_t v = 0; v < n_vars<2>; ++v) {
      buf[v][0][a] = ls.back()[v];
      buf[v][1][a] = rs.back()[v];
    }
  }
  for (std::size_t v = 0; v < n_vars<2>; ++v) {
    l[v] = batch_d::load_aligned(buf[v][0]);
    r[v] = batch_d::load_aligned(buf[v][1]);
  }
  const auto S = vec_of<2>({0.1, 0.8});
  const auto fb = thin_layer_flux<2>(c, l, r, batch_d(0.001), batch_d(0.0), broadcast<batch_d>(S),
                                     batch_d(0.04));
  for (std::size_t a = 0; a < batch_d::size; ++a) {
    const auto f = thin_layer_flux<2>(c, ls[a], rs[a], 0.001, 0.0, S, 0.04);
    for (std::size_t v = 0; v < n_vars<2>; ++v)
      CHECK(lane(fb.flux[v], a) == doctest::Approx(f.flux[v]).epsilon(1e-14));
    CHECK(lane(fb.nu, a) == doctest::Approx(f.nu).epsilon(1e-14));
  }
}

namespace {

/// The viscous residual of block B with the thin-layer terms along every direction, face
/// by face with the double kernel (c.mu of both sides at every face), in the serial order.
template <int Dim>
void residual_face_by_face(const viscous_coefficients& c, const block<Dim>& B, const cell_field<double, n_vars<Dim>>& w,
                           const std::vector<double>& mut, cell_field<double, n_vars<Dim>>& r,
                           std::array<std::vector<double>, Dim>& lam) {
  const int nk = Dim == 3 ? B.n(2) : 1;
  for (int d = 0; d < Dim; ++d) {
    const std::ptrdiff_t s = B.stride(d);
    for (int k = 0; k < nk + (d == 2); ++k)
      for (int j = 0; j < B.n(1) + (d == 1); ++j)
        for (int i = 0; i < B.n(0) + (d == 0); ++i) {
          const std::ptrdiff_t p = B.idx(i, j, k);
          const int id = d == 0 ? i : d == 1 ? j : k;
          const auto f = thin_layer_flux<Dim>(c, w.get(p - s), w.get(p), mut[std::size_t(p - s)], mut[std::size_t(p)],
                                              B.face_vector(d, p), 0.5 * (B.volume(p - s) + B.volume(p)));
          for (std::size_t v = 0; v < n_vars<Dim>; ++v) {
            if (id > 0) r(v, p - s) -= f.flux[v];
            if (id < B.n(d)) r(v, p) += f.flux[v];
          }
          lam[std::size_t(d)][std::size_t(p)] += 2.0 * f.nu;
        }
  }
}

/// A smooth disturbance of every primitive variable and of mu_t over all of b's padded
/// cells (halos included), shifted by phase.
template <int Dim>
std::pair<cell_field<double, n_vars<Dim>>, std::vector<double>> disturbed_field(const block<Dim>& b, double phase) {
  cell_field<double, n_vars<Dim>> w(b.n_padded(), 1.0);
  std::vector<double> mut(b.n_padded(), 0.0);
  for (std::size_t p = 0; p < b.n_padded(); ++p) {
    const double x = double(p) + phase;
    state<double, Dim> s;
    s[0] = 1.0 + 0.2 * std::sin(0.37 * x);
    for (int d = 0; d < Dim; ++d) s[std::size_t(1 + d)] = 0.3 * std::cos(0.11 * x + d);
    s[Dim + 1] = (1.0 + 0.3 * std::sin(0.23 * x)) / (1.4 * 0.25);
    w.set(std::ptrdiff_t(p), s);
    mut[p] = 0.01 * (1.0 + std::sin(0.07 * x));
  }
  return {w, mut};
}

}  // namespace

TEST_CASE("viscous residual: Sutherland's law once per cell gives the face-by-face residual, nothing carries over between calls") {
  // viscous_residual keeps each cell's mu for its second face (a row buffer along j and
  // k, the previous face along i); on curved 2D and 3D blocks (7 cells along i: a batch
  // and a tail) with the terms along every direction it must give the residual of the
  // face-by-face kernel (to the batch kernel's rounding), and the same bits when
  // evaluated again after a call on another state and another block.
  const auto c = coefficients(500.0, 0.5);
  auto run = [&](auto dim_tag) {
    constexpr int Dim = decltype(dim_tag)::value;
    const std::array<int, 3> n{7, 6, Dim == 3 ? 5 : 1};
    svec<double, Dim> lo{}, len{};
    for (int d = 0; d < Dim; ++d) len[d] = 1.0;
    const auto B = test::mapped_block<Dim>(n, lo, len, 0.04);
    const auto other = test::mapped_block<Dim>({5, 9, Dim == 3 ? 4 : 1}, lo, len, 0.02);
    const std::array<bool, 3> on{true, true, Dim == 3};
    auto residual = [&](const block<Dim>& b, const cell_field<double, n_vars<Dim>>& w, const std::vector<double>& mut) {
      std::pair<cell_field<double, n_vars<Dim>>, std::array<std::vector<double>, Dim>> out{
          cell_field<double, n_vars<Dim>>(b.n_padded(), 0.0), {}};
      for (auto& l : out.second) l.assign(b.n_padded(), 0.0);
      viscous_residual<Dim>(c, b, w, on, &mut, out.first, out.second);
      return out;
    };
    const auto [w, mut] = disturbed_field<Dim>(B, 0.0);
    const auto [w2, mut2] = disturbed_field<Dim>(other, 3.0);
    const auto first = residual(B, w, mut);
    cell_field<double, n_vars<Dim>> ref(B.n_padded(), 0.0);
    std::array<std::vector<double>, Dim> lam_ref;
    for (auto& l : lam_ref) l.assign(B.n_padded(), 0.0);
    residual_face_by_face<Dim>(c, B, w, mut, ref, lam_ref);
    double scale = 0.0, worst = 0.0, worst_lam = 0.0;
    for (std::size_t p = 0; p < B.n_padded(); ++p)
      for (std::size_t v = 0; v < n_vars<Dim>; ++v) scale = std::max(scale, std::fabs(ref(v, std::ptrdiff_t(p))));
    for (std::size_t p = 0; p < B.n_padded(); ++p) {
      for (std::size_t v = 0; v < n_vars<Dim>; ++v)
        worst = std::max(worst, std::fabs(first.first(v, std::ptrdiff_t(p)) - ref(v, std::ptrdiff_t(p))) / scale);
      for (int d = 0; d < Dim; ++d)
        worst_lam = std::max(worst_lam, std::fabs(first.second[std::size_t(d)][p] - lam_ref[std::size_t(d)][p]) /
                                            std::max(1e-300, std::fabs(lam_ref[std::size_t(d)][p])));
    }
    MESSAGE(Dim << "D: residual scale " << scale << ", worst difference / scale " << worst << ", face radii "
                << worst_lam);
    CHECK(scale > 0.0);
    CHECK(worst < 1e-13);
    CHECK(worst_lam < 1e-13);
    residual(other, w2, mut2);  // another block and state in between
    const auto again = residual(B, w, mut);
    int differ = 0;
    for (std::size_t p = 0; p < B.n_padded(); ++p) {
      for (std::size_t v = 0; v < n_vars<Dim>; ++v)
        differ += again.first(v, std::ptrdiff_t(p)) != first.first(v, std::ptrdiff_t(p));
      for (int d = 0; d < Dim; ++d) differ += again.second[std::size_t(d)][p] != first.second[std::size_t(d)][p];
    }
    CHECK(differ == 0);
  };
  run(std::integral_constant<int, 2>{});
  run(std::integral_constant<int, 3>{});
}

TEST_CASE("no-slip ghost: the face mean is the wall's normal velocity, rho and p symmetric") {
  const auto w = prim<3>(1.2, {0.4, -0.3, 0.2}, 0.8);
  const auto n = vec_of<3>({0.0, 0.6, 0.8});
  const double vb = 0.05;
  const auto g = no_slip_state<3>(w, n, vb);
  CHECK(g[0] == w[0]);
  CHECK(g[4] == w[4]);
  for (int d = 0; d < 3; ++d) CHECK(0.5 * (g[1 + d] + w[1 + d]) == doctest::Approx(vb * n[d]));
}

// ---- planar compressible Couette flow ----------------------------------------------------

namespace {

/// Couette flow between a fixed adiabatic wall at y = 0 and a wall at y = 1 moving at
/// u = 1 (the velocity scale) with T = T_inf, at uniform pressure p_inf and Mach number M
/// of the moving wall. Momentum gives mu du/dy = tau (constant), energy
/// d/dy(k dT/dy + tau u) = 0, so with the adiabatic wall k dT/dy = -tau u, and dividing
/// the two, cp dT = -Pr u du (for any mu(T)): T/T_inf = theta0 - Pr (gamma - 1) M^2 u^2 / 2.
/// Then y(u) = (1/tau) int_0^u mu(theta(u')) du' with tau fixed by y(1) = 1.
struct couette_exact {
  viscous_coefficients c;
  double mach, theta0;
  double tau = 0.0;

  couette_exact(const viscous_coefficients& cc, double m) : c(cc), mach(m) {
    theta0 = 1.0 + c.prandtl * (c.gamma - 1.0) * m * m / 2.0;
    tau = integral(1.0);
  }
  double theta(double u) const {
    return theta0 - c.prandtl * (c.gamma - 1.0) * mach * mach * u * u / 2.0;
  }
  /// int_0^u mu du' by 64-interval composite Simpson (error ~1e-13 here).
  double integral(double u) const {
    const int n = 64;
    const double h = u / n;
    double s = c.law.mu(theta(0.0)) + c.law.mu(theta(u));
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * c.law.mu(theta(i * h));
    return s * h / 3.0;
  }
  /// u at height y (Newton on y(u) = y; also beyond y = 1 for ghost cells).
  double u_at(double y) const {
    double u = y;
    for (int it = 0; it < 50; ++it) {
      const double f = integral(u) / tau - y;
      u -= f / (c.law.mu(theta(u)) / tau);
      if (std::fabs(f) < 1e-15) break;
    }
    return u;
  }
  state<double, 2> primitive(double y) const {
    const double u = u_at(y), th = theta(u);
    return {1.0 / th, u, 0.0, c.p_inf};  // p = p_inf, rho = p / (theta p_inf)
  }
};

struct couette_result {
  double err_u = 0.0, err_theta = 0.0, err_tau = 0.0, drop = 0.0;
  int iterations = 0;
};

template <int Dim = 2>
couette_result run_couette(int nj, double stretch, viscous_terms terms = viscous_terms::thin_layer) {
  const double mach = 0.8;
  viscous_settings vs;
  vs.model = viscous_model::laminar;
  vs.reynolds = 50.0;
  vs.T_inf = 250.0;
  vs.terms = terms;
  const auto c = viscous_coefficients::from(vs, ideal_gas{}, mach);
  const couette_exact ex(c, mach);
  // y nodes: uniform (stretch = 0) or smoothly clustered at the fixed wall; 3D: two
  // cells along z, periodic
  block<Dim> B({4, nj, 2});
  for (int k = 0; k <= (Dim == 3 ? 2 : 0); ++k)
    for (int j = 0; j <= nj; ++j) {
      const double eta = double(j) / nj;
      const double y = eta + stretch * eta * (eta - 1.0);  // stretch < 1: monotone
      for (int i = 0; i <= 4; ++i) {
        svec<double, Dim> x{};
        x[0] = 0.25 * i;
        x[1] = y;
        if constexpr (Dim == 3) x[2] = 0.3 * k;
        B.set_node(i, j, k, x);
      }
    }
  B.compute_metrics();
  std::vector<bc_patch> patches(2);
  patches[0].face = {1, 0};
  patches[0].type = bc_type::wall;
  patches[1].face = {1, 1};
  patches[1].type = bc_type::prescribed;
  std::vector<periodic_pair<Dim>> periodic;
  {
    svec<double, Dim> off{};
    off[0] = 1.0;
    periodic.push_back({0, {0, 0}, 0, {0, 1}, off});
    if constexpr (Dim == 3) {
      svec<double, Dim> offz{};
      offz[2] = 0.6;
      periodic.push_back({0, {2, 0}, 0, {2, 1}, offz});
    }
  }
  discretisation disc;
  disc.flux = flux_type::roe;
  disc.limiter = limiter_type::none;
  steady_settings st;
  st.cfl = 1e6;
  st.cfl_start = 10.0;
  st.cfl_ramp_iterations = 20;
  euler_solver<Dim> s({B}, patches, {mach, 0.0}, disc, st, ideal_gas{}, periodic);
  s.set_viscous(vs);
  s.keep_residual(true);  // residual_max() after iterate() below
  auto lift = [](const state<double, 2>& w2) {  // (rho, u, v, p) -> Dim
    state<double, Dim> w{};
    w[0] = w2[0];
    w[1] = w2[1];
    w[Dim + 1] = w2[3];
    return w;
  };
  s.set_prescribed([&](const svec<double, Dim>& x) { return lift(ex.primitive(x[1])); });
  // start from the linear profile at uniform temperature
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int k) {
    const double y = B.cell_centre(i, j, k)[1];
    s.q(0).set(p, ideal_gas{}.to_conservative<Dim>(lift(state<double, 2>{1.0, y, 0.0, c.p_inf})));
  });
  couette_result r;
  double res0 = 0.0;
  for (int it = 1; it <= 20000; ++it) {
    s.iterate();
    const double res = s.residual_max();  // the density residual is zero here (v = 0)
    if (it == 1) res0 = res;
    r.iterations = it;
    r.drop = std::log10(res0 / res);
    if (r.drop > 10.0) break;
  }
  double su = 0.0, st2 = 0.0;
  s.each_cell(0, [&](std::ptrdiff_t p, int i, int j, int k) {
    const auto w = ideal_gas{}.to_primitive<Dim>(s.q(0).get(p));
    const auto we = ex.primitive(B.cell_centre(i, j, k)[1]);
    su += std::pow(w[1] - we[1], 2);
    st2 += std::pow(c.theta<Dim>(w) - ex.theta(we[1]), 2);
  });
  r.err_u = std::sqrt(su / double(s.n_cells()));
  r.err_theta = std::sqrt(st2 / double(s.n_cells()));
  s.forces({}, true);
  vec<double, Dim> stream{};
  stream[0] = 1.0;
  const auto wall = wall_distribution<Dim>(c, s.blocks()[0], patches[0], s.w(0), stream);
  double et = 0.0;
  for (const auto& sm : wall) et = std::max(et, std::fabs(sm.tau_w - ex.tau));
  r.err_tau = et / ex.tau;
  return r;
}

}  // namespace

TEST_CASE("compressible Couette flow with Sutherland's law converges at second order") {
  for (double stretch : {0.0, 0.6}) {
    std::vector<couette_result> rs;
    for (int nj : {8, 16, 32}) {
      rs.push_back(run_couette(nj, stretch));
      const auto& r = rs.back();
      MESSAGE("stretch " << stretch << " nj " << nj << ": " << r.iterations << " iterations, drop "
                         << r.drop << ", L2 u " << r.err_u << ", L2 T/Tinf " << r.err_theta
                         << ", tau_w rel " << r.err_tau);
      CHECK(r.drop > 10.0);
    }
    for (std::size_t k = 1; k < rs.size(); ++k) {
      const double ou = std::log2(rs[k - 1].err_u / rs[k].err_u);
      const double ot = std::log2(rs[k - 1].err_theta / rs[k].err_theta);
      const double ow = std::log2(rs[k - 1].err_tau / rs[k].err_tau);
      MESSAGE("stretch " << stretch << " orders: u " << ou << ", T " << ot << ", tau_w " << ow);
      CHECK(ou > 1.9);
      CHECK(ot > 1.9);
      CHECK(ow > 1.9);
    }
  }
}

TEST_CASE("compressible Couette flow with the full Navier-Stokes terms: the thin-layer solution") {
  // 1D variation along j: the full terms add only fluxes through the i faces that cancel
  for (double stretch : {0.0, 0.6}) {
    const auto rt = run_couette(16, stretch);
    const auto rf = run_couette(16, stretch, viscous_terms::full);
    MESSAGE("stretch " << stretch << " full: " << rf.iterations << " iterations, L2 u " << rf.err_u << ", L2 T "
                       << rf.err_theta << ", tau_w rel " << rf.err_tau << " (thin-layer " << rt.err_u << ", "
                       << rt.err_theta << ", " << rt.err_tau << ")");
    CHECK(rf.drop > 10.0);
    CHECK(rf.err_u == doctest::Approx(rt.err_u).epsilon(1e-6));
    CHECK(rf.err_theta == doctest::Approx(rt.err_theta).epsilon(1e-6));
    CHECK(rf.err_tau == doctest::Approx(rt.err_tau).epsilon(1e-6));
  }
}

TEST_CASE("compressible Couette flow in 3D equals the 2D solution") {
  const auto r2 = run_couette<2>(8, 0.6);
  const auto r3 = run_couette<3>(8, 0.6);
  MESSAGE("3D: " << r3.iterations << " iterations, L2 u " << r3.err_u << ", tau_w rel "
                 << r3.err_tau << " (2D: " << r2.err_u << ", " << r2.err_tau << ")");
  CHECK(r3.drop > 10.0);
  CHECK(r3.err_u == doctest::Approx(r2.err_u).epsilon(1e-6));
  CHECK(r3.err_theta == doctest::Approx(r2.err_theta).epsilon(1e-6));
  CHECK(r3.err_tau == doctest::Approx(r2.err_tau).epsilon(1e-6));
}

// ---- the viscous residual and wall force are complex-analytic ------------------------------

#include "viscous_plate_residual.hpp"

TEST_CASE("viscous residual and wall shear: complex step equals finite differences") {
  // a wall cell (first plate column, first row), one above it and one in the wake
  // behind the plate (on a line of Baldwin-Lomax's wake form), each variable; the
  // turbulent model adds the Baldwin-Lomax eddy viscosity to the path
  for (auto model : {viscous_model::laminar, viscous_model::turbulent})
    for (auto [i0, j0] : {std::pair{3, 0}, std::pair{5, 1}, std::pair{10, 1}})
      for (int v0 = 0; v0 < 4; ++v0) {
        CAPTURE(int(model));
        CAPTURE(i0);
        CAPTURE(v0);
        check_complex_step([&, i0 = i0, j0 = j0](auto dx) { return plate_residual(i0, j0, v0, dx, model); });
      }
  // the viscous terms change the residual and the drag (they are really on)
  const auto [r0, cd0] = plate_residual<double>(0, 0, 0, 0.0, viscous_model::none);
  const auto [r1, cd1] = plate_residual<double>(0, 0, 0, 0.0, viscous_model::laminar);
  const auto [r2, cd2] = plate_residual<double>(0, 0, 0, 0.0, viscous_model::turbulent);
  CHECK(cd1 > cd0 + 1e-3);
  // the wake cell's line is a wake line (symmetry plane behind the trailing edge, i >= 9)
  plate_residual<double>(0, 0, 0, 0.0, viscous_model::turbulent, viscous_terms::thin_layer, 0.0,
                         [](const euler_solver<2>& s) {
                           const auto& mut = *s.viscous().eddy_viscosity(0);
                           CHECK(mut[std::size_t(s.blocks()[0].idx(10, 1))] > 1e-4);
                         });
  double diff = 0.0;
  for (std::size_t k = 0; k < r1.size(); ++k) diff = std::max(diff, std::fabs(r2[k] - r1[k]));
  CHECK(diff > 1e-6);
}

TEST_CASE("viscous residual: a wide 2D block's pieces on 2 and 3 threads give the serial bits") {
  // 2D faces along j go on the threads by pieces of i (for_each_face_row): 131 faces per
  // row are pieces [0, 64) and [64, 131), each ending in the serial row's overlapping
  // batch; a third piece [128, 131) would run its 3 cells one by one and round them
  // differently from the serial row's batch
  const auto c = coefficients(500.0, 0.5);
  const auto B = test::mapped_block<2>({131, 5, 1}, {0.0, 0.0}, {1.0, 0.3}, 0.04);
  const auto [w, mut] = disturbed_field<2>(B, 0.0);
  const int saved = max_threads();
  const std::size_t saved_min = min_parallel_cells();
  min_parallel_cells() = 0;
  auto residual = [&](int threads) {
    set_threads(threads);
    cell_field<double, n_vars<2>> r(B.n_padded(), 0.0);
    std::array<std::vector<double>, 2> lam;
    for (auto& l : lam) l.assign(B.n_padded(), 0.0);
    viscous_residual<2>(c, B, w, {false, true, false}, &mut, r, lam);
    std::vector<double> out(r.raw().begin(), r.raw().end());
    out.insert(out.end(), lam[1].begin(), lam[1].end());
    return out;
  };
  const auto one = residual(1);
  double big = 0.0;
  for (const double x : one) big = std::max(big, std::fabs(x));
  CHECK(big > 0.0);
  for (const int threads : {2, 3}) {
    CAPTURE(threads);
    const auto many = residual(threads);
    if (openmp_enabled) REQUIRE(max_threads() == threads);
    CHECK(many == one);
  }
  set_threads(saved);
  min_parallel_cells() = saved_min;
}
