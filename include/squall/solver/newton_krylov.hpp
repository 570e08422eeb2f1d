#pragma once
/// \file
/// \brief Settings of the Jacobian-free Newton-Krylov steady solve and the flexible GMRES
/// it uses (generic over the vector space and the scalar).
///
/// The steady solve is pseudo-transient continuation (Kelley & Keyes, SIAM J. Numer.
/// Anal. 35(2), 1998; Knoll & Keyes, J. Comput. Phys. 193, 2004): each Newton step solves
///   (V/dt_local + dR/dQ) dQ = -R(Q)
/// by FGMRES(m), the Jacobian-vector products by a one-sided finite difference of the full
/// (third-order) residual, right-preconditioned by block ILU(0) of the assembled
/// first-order Jacobian of the case's flux (roe_jacobian.hpp; the default) or by the
/// LU-SGS sweeps of the first-order implicit operator (lusgs.hpp). The LU-SGS sweeps take their flux increments as
/// F(q + dq) - F(q), so the preconditioner is not exactly linear in its input: hence the
/// flexible variant (Saad, SIAM J. Sci. Comput. 14(2), 1993, Alg. 2.2), which keeps the
/// preconditioned vectors z_j = M^-1 v_j and is correct for any z_j. The CFL number of
/// dt_local grows by switched evolution relaxation (Mulder & van Leer, J. Comput. Phys.
/// 59, 1985): CFL_n = CFL_{n-1} (R_{n-1} / R_n)^ser_exponent from the LU-SGS cfl, within
/// [cfl_start, cfl_max]; a step whose linear solve made no progress at all is an LU-SGS
/// update instead and divides the CFL by 10.
///
/// Memory: FGMRES(m) keeps 2m + 1 vectors of the state's size (m + 1 Arnoldi vectors, m
/// preconditioned ones), plus the saved state, its residual, the right-hand side and V/dt:
/// for m = 30, 64 fields of N variables per padded cell, 2.6 kB per cell in 3D double
/// (1.4 kB for m = 15).

#include <cmath>
#include <cstddef>
#include <vector>

#include "squall/core/scalar.hpp"

namespace squall {

/// \brief Pseudo-time method of the steady iteration (euler_solver::iterate).
enum class steady_method { lusgs, newton_krylov };

/// \brief Right preconditioner of the Newton steps' FGMRES.
enum class newton_preconditioner {
  lusgs,    ///< the LU-SGS sweeps (lusgs.hpp): spectral-radius splitting, no matrix stored
  roe_ilu,  ///< block ILU(0) of the assembled first-order Jacobian of the case's flux (roe_jacobian.hpp)
  roe_sgs,  ///< symmetric block Gauss-Seidel on the same matrix
};

/// \brief Settings of the Newton-Krylov steps (used when steady_settings::method is
/// newton_krylov).
struct newton_krylov_settings {
  int lusgs_iterations = 200;  ///< LU-SGS iterations (the CFL ramp within them) before the first Newton step
  /// m of FGMRES(m): 2m + 1 state-sized vectors. 30 (with 2 cycles): on a 21,120-cell M 0.9
  /// SST grid 8 orders took 28 s of CPU, with m = 15 and 4 cycles 42 s (bench/README.md)
  int krylov_dim = 30;
  int max_cycles = 2;          ///< FGMRES restarts + 1 per Newton step
  double linear_tol = 0.05;    ///< relative reduction of the linear residual (inexact Newton forcing term)
  double cfl_max = 1000.0;     ///< SER's upper bound (the lower: steady_settings::cfl_start); 300 / 1e4 cost +14 % / 0 there
  double ser_exponent = 1.0;   ///< SER's exponent
  double fd_step = 1e-7;       ///< RMS of the finite-difference perturbation relative to 1 + RMS |Q|
  double max_change = 0.2;     ///< the Newton update is scaled so no cell's rho or p changes by more (relative)
  /// roe_ilu by default: on the M 0.9 SST start 8.3 orders in 192 s of CPU where LU-SGS
  /// preconditioning reached 2.8 (README, session 8); M 2 SST and NACA 0012 2.2x and 2.6 - 3.1x
  /// faster than with it, and faster than LU-SGS alone
  newton_preconditioner preconditioner = newton_preconditioner::roe_ilu;
  /// roe_ilu / roe_sgs: applications per preconditioning (1: each block alone; more:
  /// defect corrections with the whole matrix, the blocks coupled through their interfaces)
  int preconditioner_sweeps = 1;
  /// roe_ilu / roe_sgs: the face derivatives are assembled every jacobian_lag-th Newton
  /// step (1: every step); in between only V/dt changes and the pivots are factored again
  int jacobian_lag = 1;
};

/// \brief What an FGMRES solve reached.
struct krylov_result {
  int iterations = 0;     ///< Arnoldi steps (operator applications besides restarts)
  double residual = 0.0;  ///< final ||b - A x|| / ||b|| as the Arnoldi recursion gives it
  bool converged = false;
};

/// \brief FGMRES(m) from x = 0 for A x = b (Saad 1993, Alg. 2.2), modified Gram-Schmidt.
///
/// Space sp: `vector`, `vector make()`, `Real dot(const vector&, const vector&)`,
/// `void axpy(Real a, const vector& x, vector& y)` (y += a x), `void scale(vector&, Real)`,
/// `void assign(vector& y, const vector& x)`. A(z, out): out = A z; M(v, z): z = M^-1 v.
/// work holds the 2m + 1 vectors between calls. The dot product is bilinear (no complex
/// conjugate) and the Givens rotations use sqrt(a^2 + b^2), so with complex storage the
/// whole solve is holomorphic and a complex step rides through it; the stopping tests use
/// the real parts.
template <class Real, class Space, class Apply, class Precond>
krylov_result fgmres(const Space& sp, Apply&& A, Precond&& M, const typename Space::vector& b,
                     typename Space::vector& x, int m, int max_cycles, double tol,
                     std::vector<typename Space::vector>& work) {
  using std::sqrt;
  krylov_result out;
  if (work.size() != std::size_t(2 * m + 1)) {
    work.clear();
    for (int i = 0; i < 2 * m + 1; ++i) work.push_back(sp.make());
  }
  typename Space::vector* V = work.data();      // V[0..m]
  typename Space::vector* Z = work.data() + m + 1;  // Z[0..m-1]
  sp.scale(x, Real(0.0));
  const Real beta0 = sqrt(sp.dot(b, b));
  const double b0 = std::fabs(to_double(beta0));
  if (b0 == 0.0) {
    out.converged = true;
    return out;
  }
  const auto um = std::size_t(m);
  std::vector<Real> H((um + 1) * um, Real(0.0)), g(um + 1, Real(0.0)), c(um, Real(0.0)), s(um, Real(0.0));
  auto h = [&](int i, int j) -> Real& { return H[std::size_t(i * m + j)]; };
  for (int cycle = 0; cycle < max_cycles; ++cycle) {
    // r = b - A x (x = 0 on the first cycle)
    if (cycle == 0) {
      sp.assign(V[0], b);
    } else {
      A(x, V[0]);
      sp.scale(V[0], Real(-1.0));
      sp.axpy(Real(1.0), b, V[0]);
    }
    const Real beta = sqrt(sp.dot(V[0], V[0]));
    if (std::fabs(to_double(beta)) <= tol * b0) {
      out.residual = std::fabs(to_double(beta)) / b0;
      out.converged = true;
      return out;
    }
    sp.scale(V[0], Real(1.0) / beta);
    for (auto& gi : g) gi = Real(0.0);
    g[0] = beta;
    int k = 0;  // Arnoldi steps of this cycle
    bool done = false;
    for (int j = 0; j < m && !done; ++j) {
      M(V[j], Z[j]);
      A(Z[j], V[j + 1]);
      ++out.iterations;
      for (int i = 0; i <= j; ++i) {
        h(i, j) = sp.dot(V[j + 1], V[i]);
        sp.axpy(-h(i, j), V[i], V[j + 1]);
      }
      h(j + 1, j) = sqrt(sp.dot(V[j + 1], V[j + 1]));
      const bool breakdown = std::fabs(to_double(h(j + 1, j))) <= 1e-300;
      if (!breakdown) sp.scale(V[j + 1], Real(1.0) / h(j + 1, j));
      for (int i = 0; i < j; ++i) {  // the earlier rotations on column j
        const Real t = c[std::size_t(i)] * h(i, j) + s[std::size_t(i)] * h(i + 1, j);
        h(i + 1, j) = -s[std::size_t(i)] * h(i, j) + c[std::size_t(i)] * h(i + 1, j);
        h(i, j) = t;
      }
      const Real den = sqrt(h(j, j) * h(j, j) + h(j + 1, j) * h(j + 1, j));
      c[std::size_t(j)] = h(j, j) / den;
      s[std::size_t(j)] = h(j + 1, j) / den;
      h(j, j) = den;
      h(j + 1, j) = Real(0.0);
      g[std::size_t(j + 1)] = -s[std::size_t(j)] * g[std::size_t(j)];
      g[std::size_t(j)] = c[std::size_t(j)] * g[std::size_t(j)];
      k = j + 1;
      out.residual = std::fabs(to_double(g[std::size_t(j + 1)])) / b0;
      done = breakdown || out.residual <= tol;
    }
    // y from the triangle H y = g, then x += Z y
    std::vector<Real> y(std::size_t(k), Real(0.0));
    for (int i = k - 1; i >= 0; --i) {
      Real t = g[std::size_t(i)];
      for (int l = i + 1; l < k; ++l) t -= h(i, l) * y[std::size_t(l)];
      y[std::size_t(i)] = t / h(i, i);
    }
    for (int i = 0; i < k; ++i) sp.axpy(y[std::size_t(i)], Z[i], x);
    if (done) {
      out.converged = out.residual <= tol;
      return out;
    }
  }
  return out;
}

}  // namespace squall
