// Newton-Krylov steady solve (solver/newton_krylov.hpp, euler_solver::newton_iterate):
// FGMRES against a dense direct solve, the solver's linearised step against the dense
// matrix of the same operator on a tiny two-block mesh, and a transonic airfoil that the
// Newton-Krylov steps converge where LU-SGS alone stalls, to the same CL.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <cstdlib>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/sst_grid.hpp"
#include "squall/solver/steady_solver.hpp"
#include "dense_view.hpp"
#include "naca_tiny_grid.hpp"

using namespace squall;

namespace {

/// fgmres's vector space over Eigen vectors.
struct dense_space {
  int n;
  using vector = Eigen::VectorXd;
  vector make() const { return vector::Zero(n); }
  double dot(const vector& x, const vector& y) const { return x.dot(y); }
  void scale(vector& x, double a) const { x *= a; }
  void axpy(double a, const vector& x, vector& y) const { y += a * x; }
  void assign(vector& y, const vector& x) const { y = x; }
};

using test::naca_tiny_grid;

}  // namespace

TEST_CASE("fgmres solves a nonsymmetric system as a dense LU does, restarted or not") {
  const int n = 40;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = u(gen) + (i == j ? 6.0 + i * 0.5 : 0.0);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = u(gen);
  const Eigen::VectorXd ref = A.partialPivLu().solve(b);
  const dense_space sp{n};
  auto apply = [&](const Eigen::VectorXd& z, Eigen::VectorXd& o) { o = A * z; };
  auto jacobi = [&](const Eigen::VectorXd& v, Eigen::VectorXd& z) { z = v.cwiseQuotient(A.diagonal()); };
  std::vector<Eigen::VectorXd> work;
  Eigen::VectorXd x;
  SUBCASE("full GMRES: n steps at most") {
    x = sp.make();
    const auto r = fgmres<double>(sp, apply, jacobi, b, x, n, 1, 1e-12, work);
    CHECK(r.converged);
    CHECK(r.iterations <= n);
    CHECK((A * x - b).norm() / b.norm() < 1e-11);
    CHECK((x - ref).norm() / ref.norm() < 1e-10);
  }
  SUBCASE("restarted FGMRES(5)") {
    x = sp.make();
    const auto r = fgmres<double>(sp, apply, jacobi, b, x, 5, 60, 1e-10, work);
    CHECK(r.converged);
    CHECK(r.residual <= 1e-10);
    CHECK((A * x - b).norm() / b.norm() < 2e-10);  // the recursion's residual is the true one
    CHECK((x - ref).norm() / ref.norm() < 1e-8);
  }
  SUBCASE("a stopping tolerance is honoured, not more") {
    x = sp.make();
    const auto r = fgmres<double>(sp, apply, jacobi, b, x, 30, 1, 1e-3, work);
    CHECK(r.converged);
    CHECK((A * x - b).norm() / b.norm() <= 1e-3 * (1 + 1e-9));
    CHECK((A * x - b).norm() / b.norm() > 1e-9);  // stopped early: fewer than n steps
    CHECK(r.iterations < n);
  }
}

TEST_CASE("the Newton step's linear solve on two blocks equals the dense solve of (V/dt + dR/dQ)") {
  steady_settings st;
  st.cfl = 50.0;
  st.cfl_start = 2.0;
  st.cfl_ramp_iterations = 20;
  st.nk.krylov_dim = 60;
  st.nk.max_cycles = 20;
  st.nk.preconditioner = newton_preconditioner::lusgs;  // the LU-SGS sweeps (test_roe_jacobian: the Roe ILU)
  auto s = naca_tiny_grid(12, 6, st);
  for (int it = 0; it < 40; ++it) s.iterate();  // a non-uniform state: the operator is the full one
  s.linearise();
  s.set_pseudo_time(st.cfl);
  // the unknowns: interior cells of both blocks, every variable
  const auto un = test::unknowns(s);
  const int n = int(un.size());
  REQUIRE(n == 12 * 6 * 4);
  auto z = s.krylov_zero(), o = s.krylov_zero();
  // the dense matrix of the operator, column by column from unit vectors
  auto dense = [&]() {
    Eigen::MatrixXd M(n, n);
    for (int c = 0; c < n; ++c) {
      const auto& e = un[std::size_t(c)];
      z[e.b](e.v, e.p) = 1.0;
      s.apply_linearised(z, o);
      z[e.b](e.v, e.p) = 0.0;
      M.col(c) = test::to_eigen<2>(un, o);
    }
    return M;
  };
  const Eigen::MatrixXd A = dense();
  // the halos carry the other block's cells: the matrix couples the two blocks
  double coupling = 0.0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      if (un[std::size_t(r)].b != un[std::size_t(c)].b) coupling = std::max(coupling, std::fabs(A(r, c)));
  CHECK(coupling > 1e-3 * A.cwiseAbs().maxCoeff());
  auto bk = s.krylov_zero(), x = s.krylov_zero();
  Eigen::VectorXd b(n);
  for (int r = 0; r < n; ++r) b(r) = std::sin(1.0 + 3.0 * r);  // any right-hand side
  test::from_eigen<2>(un, b, bk);
  const Eigen::VectorXd ref = A.partialPivLu().solve(b);
  const auto to_eigen = [&](const euler_solver<2>::krylov_vector& f) { return test::to_eigen<2>(un, f); };
  SUBCASE("FGMRES over the solver's blocks with the LU-SGS preconditioner, on the dense matrix") {
    // the Krylov solve itself: the solver's vector space and preconditioner, the
    // operator the matrix (exactly linear), to the tolerance of a direct solve
    const euler_solver<2>::krylov_space sp{&s};
    std::vector<euler_solver<2>::krylov_vector> work;
    auto apply = [&](const euler_solver<2>::krylov_vector& zz, euler_solver<2>::krylov_vector& oo) {
      test::from_eigen<2>(un, A * to_eigen(zz), oo);
    };
    auto pre = [&](const euler_solver<2>::krylov_vector& v, euler_solver<2>::krylov_vector& zz) {
      s.precondition_linearised(v, zz);
    };
    const auto r = fgmres<double>(sp, apply, pre, bk, x, 60, 20, 1e-11, work);
    const Eigen::VectorXd xv = to_eigen(x);
    MESSAGE("dense operator: Krylov steps " << r.iterations << ", error " << (xv - ref).norm() / ref.norm());
    CHECK(r.converged);
    CHECK((A * xv - b).norm() / b.norm() < 2e-11);
    CHECK((xv - ref).norm() / ref.norm() < 1e-8);
    // preconditioned: fewer steps than without (an identity preconditioner)
    auto none = [&](const euler_solver<2>::krylov_vector& v, euler_solver<2>::krylov_vector& zz) { sp.assign(zz, v); };
    const auto r0 = fgmres<double>(sp, apply, none, bk, x, 60, 20, 1e-11, work);
    MESSAGE("without the preconditioner: " << r0.iterations << " steps");
    CHECK(r.iterations < r0.iterations);
  }
  SUBCASE("the Jacobian-free solve: the dense residual is the finite difference's, first order in its step") {
    // the dense columns and the Krylov directions each carry an O(fd_step) truncation
    // error of the one-sided difference of a residual with limiters: the mismatch falls
    // with the step, and with it the distance to the direct solve
    auto solve = [&](double fd) {
      auto t = s.settings();
      t.nk.fd_step = fd;
      s.set_settings(t);
      const Eigen::MatrixXd Af = dense();
      const Eigen::VectorXd xf = Af.partialPivLu().solve(b);
      // solved to 1e-8: a product by the one-sided difference carries rounding of about
      // 1e-16 / fd_step relative (1e-8 at the smallest step here), so a tighter linear
      // tolerance asks for digits the operator does not have (the asan build's rounding
      // stopped at 1.6e-10 after 1200 steps for a 1e-10 target); the checks below are on
      // differences of 1e-6 and more
      const auto r = s.solve_linearised(bk, x, 1e-8);
      CHECK(r.converged);
      CHECK(r.residual <= 1e-8);
      const Eigen::VectorXd xv = to_eigen(x);
      MESSAGE("fd_step " << fd << ": Krylov steps " << r.iterations << ", dense residual "
                         << (Af * xv - b).norm() / b.norm() << ", error " << (xv - xf).norm() / xf.norm());
      return std::pair{(Af * xv - b).norm() / b.norm(), (xv - xf).norm() / xf.norm()};
    };
    const auto [r7, e7] = solve(1e-7);
    const auto [r6, e6] = solve(1e-6);
    const auto [r8, e8] = solve(1e-8);
    CHECK(r7 < 2e-3);  // 7.2e-4 measured (4.4e-5 in x)
    CHECK(e7 < 2e-4);
    CHECK(r6 > 5.0 * r7);  // first order in the step
    CHECK(r7 > 5.0 * r8);
    CHECK(e8 < e7);
  }
}

TEST_CASE("Newton-Krylov converges the M 0.9 SST wing-body steady start 8 orders where LU-SGS crawls, to its CL") {
  // the subsonic SST grid of the M 0.9 built-in cases, coarsened to 12,096 cells in its 30
  // blocks (halos exchanged in every residual of every Jacobian product), the cases'
  // numerics (modified HLLEW, third order, van Albada, CFL 50 ramped from 1 over 50)
  sst_spec sp = sst_spec::coarse_subsonic();
  sp.n_chord = 8;
  sp.n_theta = 6;
  sp.n_upstream = 6;
  sp.n_wake = 4;
  sp.n_span_outer = 4;
  const auto g = sst_wing_body_grid(sp);
  const auto rv = sst_reference_values();
  const reference_values<3> ref{rv.length, rv.area, rv.moment_centre};
  steady_settings st;
  st.cfl = 50.0;
  st.nk.krylov_dim = 30;
  st.nk.cfl_max = 1000.0;
  auto run = [&](steady_settings set, int max_it, double& drop) {
    euler_solver<3> s(g.blocks, g.patches, freestream<double, 3>{0.9, 2.0 * M_PI / 180.0}, discretisation{}, set);
    double r0 = 0.0;
    int it = 0;
    for (it = 1; it <= max_it; ++it) {
      const double r = s.iterate();
      if (it == 1) r0 = r;
      drop = std::log10(r0 / r);
      if (drop >= 8.0) break;
    }
    MESSAGE(int(set.method) << ": " << std::min(it, max_it) << " iterations, drop " << drop << ", CL "
                            << s.forces(ref, true).CL);
    return std::pair{std::min(it, max_it), s.forces(ref, true).CL};
  };
  REQUIRE(euler_solver<3>(g.blocks, g.patches, freestream<double, 3>{0.9, 0.0}, discretisation{}, st).n_cells() == 12096);
  double d_lusgs = 0.0, d_nk = 0.0, d_long = 0.0;
  // LU-SGS alone, 1500 iterations (as many residual evaluations as the Newton run
  // below uses): 4.9 orders
  run(st, 1500, d_lusgs);
  st.method = steady_method::newton_krylov;
  const auto [n_nk, cl_nk] = run(st, 200 + 40, d_nk);  // 200 LU-SGS, then Newton steps of <= 60 products
  CHECK(d_nk >= 8.0);
  CHECK(n_nk - 200 <= 18);  // 12 Newton steps measured with roe-ilu (22 with the LU-SGS preconditioner)
  CHECK(d_lusgs < 5.5);
  // LU-SGS run on to the same 8 orders (3000 iterations): the same steady CL
  st.method = steady_method::lusgs;
  const auto [n_long, cl_long] = run(st, 4000, d_long);
  CHECK(d_long >= 8.0);
  CHECK(n_long > 2500);
  CHECK(std::fabs(cl_nk - cl_long) < 1e-6 * std::fabs(cl_long));
}
