// The first-order block-Jacobian preconditioner of the Newton-Krylov steps
// (solver/roe_jacobian.hpp, nk.preconditioner roe_ilu / roe_sgs): the assembled matrix
// against the complex-step Jacobian of the solver's own first-order residual (its halos
// and boundary conditions), its ILU(0) / Gauss-Seidel solve against a dense solve, the
// Krylov steps it saves on the dense tiny-mesh check of test_newton_krylov, and the
// Newton step's fallback to an LU-SGS update.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <random>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/split.hpp"
#include "squall/solver/steady_solver.hpp"
#include "dense_view.hpp"
#include "naca_tiny_grid.hpp"

using namespace squall;

namespace {

using cplx = std::complex<double>;

using test::unknown;
using test::unknowns;
using test::to_eigen;
using test::from_eigen;

/// The dense matrix of the assembled preconditioner matrix A (interfaces coupled), by columns.
template <int Dim>
Eigen::MatrixXd assembled(euler_solver<Dim>& s, const std::vector<unknown>& un) {
  const int n = int(un.size());
  auto x = s.krylov_zero(), y = s.krylov_zero();
  Eigen::MatrixXd A(n, n);
  for (int c = 0; c < n; ++c) {
    const auto& e = un[std::size_t(c)];
    x[e.b](e.v, e.p) = 1.0;
    for (std::size_t b = 0; b < s.blocks().size(); ++b) s.preconditioner_matrix().multiply(b, s.blocks()[b], x, y[b]);
    x[e.b](e.v, e.p) = 0.0;
    A.col(c) = to_eigen<Dim>(un, y);
  }
  return A;
}

/// A three-dimensional box of 4 x 3 x 2 randomly perturbed cells in two blocks (an
/// interface at i = 2), far field on the x and y = 1 faces, slip walls at y = 0 and z = 0,
/// a symmetry plane at z = 0.6, and a random state about M 0.8 (every face's flux and
/// ghost away from the uniform state: inflow and outflow far-field faces).
template <class Real>
euler_solver<3, Real> box_solver(flux_type flux, steady_settings st = {}) {
  const auto g = split_grid(perturbed_box<3>({0.0, 0.0, 0.0}, {1.0, 0.8, 0.6}, {4, 3, 2}, perturbation::random, 0.15, 3,
                                             {bc_type::farfield, bc_type::farfield, bc_type::wall, bc_type::farfield,
                                              bc_type::wall, bc_type::symmetry}),
                            {2, 1, 1});
  discretisation d;
  d.flux = flux;
  d.order = 1;
  euler_solver<3, Real> s(convert_blocks<Real>(g.blocks), g.patches, {Real(0.8), Real(0.1)}, d, st);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto winf = s.free_stream().primitive(s.gas());
  for (std::size_t b = 0; b < s.blocks().size(); ++b)
    s.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
      auto w = winf;
      w[0] *= Real(1.0 + 0.15 * u(gen));
      for (int c = 1; c <= 3; ++c) w[std::size_t(c)] += Real(0.3 * u(gen));
      w[4] *= Real(1.0 + 0.15 * u(gen));
      s.q(b).set(p, s.gas().template to_conservative<3>(w));
    });
  return s;
}

}  // namespace

TEST_CASE("the assembled first-order Jacobian is the complex-step Jacobian of the solver's first-order residual") {
  // the reference: the first-order residual of euler_solver<3, complex> (its halos filled
  // by the interface copies and apply_bc) differentiated cell by cell and variable by
  // variable; the assembled matrix minus V/dt, with the interface blocks, must match it
  // to round-off: the face Jacobians and the ghosts' dependence on the interior are exact
  for (const flux_type f : {flux_type::roe, flux_type::modified_hllew}) {
    CAPTURE(int(f));
    steady_settings st;
    st.method = steady_method::newton_krylov;
    st.nk.preconditioner = newton_preconditioner::roe_ilu;
    auto s = box_solver<double>(f, st);
    auto sc = box_solver<cplx>(f, st);
    s.linearise();
    s.set_pseudo_time(5.0);
    s.prepare_preconditioner();
    const auto un = unknowns(s);
    const int n = int(un.size());
    REQUIRE(n == 24 * 5);
    Eigen::MatrixXd A = assembled(s, un);
    for (int r = 0; r < n; ++r) A(r, r) -= s.pseudo_time_diagonal(un[std::size_t(r)].b)[std::size_t(un[std::size_t(r)].p)];
    const double h = 1e-30;
    Eigen::MatrixXd J(n, n);
    for (int c = 0; c < n; ++c) {
      const auto& e = un[std::size_t(c)];
      sc.q(e.b)(e.v, e.p) += cplx(0.0, h);
      sc.residual();
      sc.q(e.b)(e.v, e.p) -= cplx(0.0, h);
      for (int r = 0; r < n; ++r) J(r, c) = sc.r(un[std::size_t(r)].b)(un[std::size_t(r)].v, un[std::size_t(r)].p).imag() / h;
    }
    const double scale = J.cwiseAbs().maxCoeff();
    double worst = 0.0, worst_rel = 0.0, coupling = 0.0;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const double d = std::fabs(A(r, c) - J(r, c));
        worst = std::max(worst, d / scale);
        if (std::fabs(J(r, c)) > 1e-6 * scale) worst_rel = std::max(worst_rel, d / std::fabs(J(r, c)));
        if (un[std::size_t(r)].b != un[std::size_t(c)].b) coupling = std::max(coupling, std::fabs(J(r, c)));
      }
    MESSAGE("flux " << int(f) << ": largest |A - J| / max |J| " << worst << ", entrywise relative " << worst_rel);
    CHECK(coupling > 1e-2 * scale);  // the interface blocks are in the reference, and checked
    CHECK(worst < 1e-12);
    CHECK(worst_rel < 1e-9);
  }
}

TEST_CASE("the ILU(0) and Gauss-Seidel sweeps, iterated, solve the assembled matrix as a dense LU does") {
  for (const auto kind : {newton_preconditioner::roe_ilu, newton_preconditioner::roe_sgs}) {
    CAPTURE(int(kind));
    steady_settings st;
    st.method = steady_method::newton_krylov;
    st.nk.preconditioner = kind;
    auto s = box_solver<double>(flux_type::roe, st);
    s.linearise();
    s.set_pseudo_time(5.0);
    s.prepare_preconditioner();
    const auto un = unknowns(s);
    const int n = int(un.size());
    const Eigen::MatrixXd A = assembled(s, un);
    Eigen::VectorXd v(n);
    for (int r = 0; r < n; ++r) v(r) = std::sin(1.0 + 3.0 * r);
    const Eigen::VectorXd ref = A.partialPivLu().solve(v);
    auto vk = s.krylov_zero(), z = s.krylov_zero();
    from_eigen<3>(un, v, vk);
    // one sweep: each block alone (not the solution), many: converged to it (the defect
    // corrections couple the blocks through the interface blocks)
    s.precondition_linearised(vk, z);
    const double e1 = (to_eigen<3>(un, z) - ref).norm() / ref.norm();
    auto t = s.settings();
    t.nk.preconditioner_sweeps = 60;
    s.set_settings(t);
    s.precondition_linearised(vk, z);
    const double e60 = (to_eigen<3>(un, z) - ref).norm() / ref.norm();
    MESSAGE("kind " << int(kind) << ": error after 1 sweep " << e1 << ", after 60 " << e60);
    CHECK(e1 > 1e-4);
    CHECK(e60 < 1e-11);
  }
  SUBCASE("on a single line of cells ILU(0) is the exact block LU: one sweep solves") {
    // block tridiagonal: ILU(0) drops no fill-in, so M = A
    const auto g = cartesian_box<3>({0.0, 0.0, 0.0}, {1.0, 0.2, 0.2}, {7, 1, 1},
                                    {bc_type::farfield, bc_type::farfield, bc_type::wall, bc_type::farfield,
                                     bc_type::wall, bc_type::symmetry});
    discretisation d;
    d.flux = flux_type::roe;
    steady_settings st;
    st.method = steady_method::newton_krylov;
    st.nk.preconditioner = newton_preconditioner::roe_ilu;
    euler_solver<3> s(g.blocks, g.patches, {0.7, 0.05}, d, st);
    s.each_cell(0, [&](std::ptrdiff_t p, int i, int, int) {
      auto u = s.q(0).get(p);
      u[0] *= 1.0 + 0.1 * std::sin(double(i));
      s.q(0).set(p, u);
    });
    s.linearise();
    s.set_pseudo_time(20.0);
    s.prepare_preconditioner();
    const auto un = unknowns(s);
    const Eigen::MatrixXd A = assembled(s, un);
    Eigen::VectorXd v(int(un.size()));
    for (int r = 0; r < v.size(); ++r) v(r) = std::cos(0.5 + 2.0 * r);
    auto vk = s.krylov_zero(), z = s.krylov_zero();
    from_eigen<3>(un, v, vk);
    s.precondition_linearised(vk, z);
    const Eigen::VectorXd ref = A.partialPivLu().solve(v);
    CHECK((to_eigen<3>(un, z) - ref).norm() / ref.norm() < 1e-12);
  }
}

/// \brief The box solver with the roe-ilu preconditioner lagged by 3 (the two tests below).
euler_solver<3> lagged_roe_ilu_box() {
  steady_settings st;
  st.method = steady_method::newton_krylov;
  st.nk.preconditioner = newton_preconditioner::roe_ilu;
  st.nk.jacobian_lag = 3;
  return box_solver<double>(flux_type::modified_hllew, st);
}

/// \brief V/dt of the last set_pseudo_time at every unknown, as a vector.
template <class Unknowns>
Eigen::VectorXd pseudo_time_vector(const euler_solver<3>& s, const Unknowns& un) {
  Eigen::VectorXd v(Eigen::Index(un.size()));
  for (std::size_t r = 0; r < un.size(); ++r) v(Eigen::Index(r)) = s.pseudo_time_diagonal(un[r].b)[std::size_t(un[r].p)];
  return v;
}

TEST_CASE("a lagged Jacobian keeps its face derivatives and takes the new V/dt") {
  // jacobian_lag 3: the second and third prepare_preconditioner calls only move V/dt;
  // at an unchanged state that is the fresh matrix at the new CFL (to round-off), and
  // after a change of the state it is still the old state's face derivatives
  auto s = lagged_roe_ilu_box();
  const auto un = unknowns(s);
  const auto vdt = [&]() { return pseudo_time_vector(s, un); };
  s.linearise();
  s.set_pseudo_time(5.0);
  s.prepare_preconditioner();
  const Eigen::MatrixXd J5 = assembled(s, un) - Eigen::MatrixXd(vdt().asDiagonal());
  s.set_pseudo_time(40.0);
  s.prepare_preconditioner();  // lagged
  const Eigen::MatrixXd A_lag = assembled(s, un);
  CHECK((A_lag - Eigen::MatrixXd(vdt().asDiagonal()) - J5).cwiseAbs().maxCoeff() < 1e-13 * J5.cwiseAbs().maxCoeff());
  auto t = s.settings();
  t.nk.jacobian_lag = 1;  // fresh from now on
  s.set_settings(t);
  s.prepare_preconditioner();
  CHECK((assembled(s, un) - A_lag).cwiseAbs().maxCoeff() < 1e-13 * A_lag.cwiseAbs().maxCoeff());
  // a changed state: the fresh matrix moves, the lagged one would not
  t.nk.jacobian_lag = 3;
  s.set_settings(t);
  s.q(0)(0, s.blocks()[0].idx(1, 1, 0)) *= 1.05;
  s.linearise();
  s.set_pseudo_time(40.0);
  s.prepare_preconditioner();  // the second call since the fresh one: lagged, the faces of the state before
  // (V/dt is the new state's: its face radii moved)
  const auto faces = [&]() { return Eigen::MatrixXd(assembled(s, un) - Eigen::MatrixXd(vdt().asDiagonal())); };
  CHECK((faces() - J5).cwiseAbs().maxCoeff() < 1e-13 * J5.cwiseAbs().maxCoeff());
  t.nk.jacobian_lag = 1;
  s.set_settings(t);
  s.prepare_preconditioner();
  CHECK((faces() - J5).cwiseAbs().maxCoeff() > 1e-4 * J5.cwiseAbs().maxCoeff());
}

TEST_CASE("prepare_preconditioner's jacobian_update: faces assembles whatever the lag, pseudo_time_only keeps them") {
  // the sensitivity solve's use (run_steady.hpp): Q0 fixed, the faces once, then V/dt
  auto s = lagged_roe_ilu_box();
  const auto un = unknowns(s);
  const auto faces = [&]() {
    return Eigen::MatrixXd(assembled(s, un) - Eigen::MatrixXd(pseudo_time_vector(s, un).asDiagonal()));
  };
  using update = euler_solver<3>::jacobian_update;
  s.linearise();
  s.set_pseudo_time(5.0);
  s.prepare_preconditioner();
  const Eigen::MatrixXd J0 = faces();
  // a new state: by lag 3 the next call would keep J0's faces; `faces` assembles the new ones
  s.q(0)(0, s.blocks()[0].idx(1, 1, 0)) *= 1.05;
  s.linearise();
  s.set_pseudo_time(5.0);
  s.prepare_preconditioner(update::faces);
  const Eigen::MatrixXd J1 = faces();
  CHECK((J1 - J0).cwiseAbs().maxCoeff() > 1e-4 * J0.cwiseAbs().maxCoeff());
  // lag 1 would assemble at every call: pseudo_time_only keeps J1's faces at a new CFL
  // and at a changed state alike, and takes the new V/dt
  auto t = s.settings();
  t.nk.jacobian_lag = 1;
  s.set_settings(t);
  s.q(0)(0, s.blocks()[0].idx(1, 1, 0)) /= 1.05;
  s.linearise();
  s.set_pseudo_time(40.0);
  s.prepare_preconditioner(update::pseudo_time_only);
  CHECK((faces() - J1).cwiseAbs().maxCoeff() < 1e-13 * J1.cwiseAbs().maxCoeff());
  s.prepare_preconditioner();  // by lag 1: the faces of the state now, J0's
  CHECK((faces() - J0).cwiseAbs().maxCoeff() < 1e-13 * J0.cwiseAbs().maxCoeff());
}

using test::naca_tiny_grid;

TEST_CASE("on the dense tiny-mesh check the Roe-Jacobian preconditioners need fewer Krylov steps than LU-SGS") {
  // test_newton_krylov's check: the third-order operator (V/dt + dR/dQ) of the 12 x 6-cell
  // O-grid at CFL 50 as a dense matrix, FGMRES to 1e-11 with each preconditioner
  steady_settings st;
  st.cfl = 50.0;
  st.cfl_start = 2.0;
  st.cfl_ramp_iterations = 20;
  st.method = steady_method::newton_krylov;
  st.nk.lusgs_iterations = 1000;
  auto s = naca_tiny_grid(12, 6, st);
  for (int it = 0; it < 40; ++it) s.iterate();
  s.linearise();
  s.set_pseudo_time(st.cfl);
  const auto un = unknowns(s);
  const int n = int(un.size());
  auto z = s.krylov_zero(), o = s.krylov_zero();
  Eigen::MatrixXd A(n, n);
  for (int c = 0; c < n; ++c) {
    z[un[std::size_t(c)].b](un[std::size_t(c)].v, un[std::size_t(c)].p) = 1.0;
    s.apply_linearised(z, o);
    z[un[std::size_t(c)].b](un[std::size_t(c)].v, un[std::size_t(c)].p) = 0.0;
    A.col(c) = to_eigen<2>(un, o);
  }
  Eigen::VectorXd b(n);
  for (int r = 0; r < n; ++r) b(r) = std::sin(1.0 + 3.0 * r);
  const Eigen::VectorXd ref = A.partialPivLu().solve(b);
  auto bk = s.krylov_zero(), x = s.krylov_zero();
  from_eigen<2>(un, b, bk);
  const euler_solver<2>::krylov_space sp{&s};
  std::vector<euler_solver<2>::krylov_vector> work;
  auto apply = [&](const euler_solver<2>::krylov_vector& zz, euler_solver<2>::krylov_vector& oo) {
    from_eigen<2>(un, A * to_eigen<2>(un, zz), oo);
  };
  auto pre = [&](const euler_solver<2>::krylov_vector& v, euler_solver<2>::krylov_vector& zz) {
    s.precondition_linearised(v, zz);
  };
  // steps to 1e-11, and the smallest real part of the preconditioned operator's eigenvalues
  auto run = [&](newton_preconditioner kind, int sweeps) {
    auto t = s.settings();
    t.nk.preconditioner = kind;
    t.nk.preconditioner_sweeps = sweeps;
    s.set_settings(t);
    s.prepare_preconditioner();
    const auto r = fgmres<double>(sp, apply, pre, bk, x, 60, 20, 1e-11, work);
    CHECK(r.converged);
    CHECK((to_eigen<2>(un, x) - ref).norm() / ref.norm() < 1e-8);
    Eigen::MatrixXd AM(n, n);  // A M^-1, column by column
    for (int c = 0; c < n; ++c) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
      e(c) = 1.0;
      from_eigen<2>(un, e, o);
      pre(o, z);
      AM.col(c) = A * to_eigen<2>(un, z);
    }
    const Eigen::VectorXcd ev = AM.eigenvalues();
    double re_min = 1e300;
    for (int i = 0; i < n; ++i) re_min = std::min(re_min, ev(i).real());
    MESSAGE("preconditioner " << int(kind) << " x " << sweeps << ": " << r.iterations
                              << " Krylov steps, smallest Re(lambda(A M^-1)) " << re_min);
    return std::pair{r.iterations, re_min};
  };
  const auto [n_lusgs, re_lusgs] = run(newton_preconditioner::lusgs, 1);
  const auto [n_ilu, re_ilu] = run(newton_preconditioner::roe_ilu, 1);
  const auto [n_sgs, re_sgs] = run(newton_preconditioner::roe_sgs, 1);
  const auto [n_ilu2, re_ilu2] = run(newton_preconditioner::roe_ilu, 2);
  CHECK(n_ilu < n_lusgs);
  CHECK(n_sgs < n_lusgs);
  CHECK(n_ilu2 <= n_ilu);
  CHECK(re_ilu > re_lusgs);
  (void)re_sgs;
  (void)re_ilu2;
}

TEST_CASE("a Newton step whose linear solve makes no progress is the LU-SGS update, and SER cuts the CFL by 10") {
  // linear_tol 1: FGMRES stops at x = 0 with the linear residual 1 (no progress at all),
  // so the step must fall back: one LU-SGS iteration at the LU-SGS CFL from the same
  // state, and the next Newton step starts from a tenth of the CFL
  steady_settings st;
  st.cfl = 20.0;
  st.cfl_start = 1.0;
  st.cfl_ramp_iterations = 10;
  auto lusgs = naca_tiny_grid(16, 8, st);
  st.method = steady_method::newton_krylov;
  st.nk.lusgs_iterations = 30;
  st.nk.linear_tol = 1.0;
  auto nk = naca_tiny_grid(16, 8, st);
  for (int it = 0; it < 30; ++it) {
    const double a = lusgs.iterate(), b = nk.iterate();
    REQUIRE(a == b);  // the same LU-SGS iterations before the Newton step
  }
  const double r_lusgs = lusgs.iterate(), r_nk = nk.iterate();
  CHECK(nk.newton_fallback());
  CHECK(nk.last_krylov().residual == 1.0);
  CHECK(nk.newton_relaxation() == 1.0);  // the LU-SGS update is within max_change: unscaled
  CHECK(nk.newton_cfl() == doctest::Approx(0.1 * st.cfl).epsilon(1e-14));
  CHECK(r_nk == doctest::Approx(r_lusgs).epsilon(1e-14));
  double diff = 0.0, size = 0.0, change = 0.0;
  for (std::size_t b = 0; b < nk.blocks().size(); ++b)
    nk.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
      for (std::size_t v = 0; v < 4; ++v) {
        diff = std::max(diff, std::fabs(nk.q(b)(v, p) - lusgs.q(b)(v, p)));
        size = std::max(size, std::fabs(lusgs.q(b)(v, p)));
      }
    });
  // and the update was not nothing: the step moved the state as LU-SGS does
  auto again = naca_tiny_grid(16, 8, st);
  for (int it = 0; it < 30; ++it) again.iterate();
  for (std::size_t b = 0; b < nk.blocks().size(); ++b)
    nk.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
      for (std::size_t v = 0; v < 4; ++v) change = std::max(change, std::fabs(nk.q(b)(v, p) - again.q(b)(v, p)));
    });
  MESSAGE("fallback state vs the LU-SGS step: " << diff / size << " relative; the step changed Q by " << change / size);
  CHECK(diff <= 1e-14 * size);
  CHECK(change > 1e-6 * size);
  // with a real tolerance the same step is a Newton step
  auto t = st;
  t.nk.linear_tol = 0.05;
  again.set_settings(t);
  again.iterate();
  CHECK(!again.newton_fallback());
}
