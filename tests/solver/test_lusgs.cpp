// lusgs_sweeps (solver/lusgs.hpp) against two independent results on a curvilinear,
// jittered block with a non-uniform state, moving faces (s_dot) and lines whose length
// is not a multiple of the batch width (a lane-by-lane tail):
//  - the sweeps as they were written before session 8 (a copy below, line by line,
//    no prefetches, dq_{i-1} reloaded from the field): the same arithmetic, so the
//    same values to rounding;
//  - the system the sweeps solve, (D + L) D^-1 (D + U) dq = rhs with the matrix-free
//    off-diagonal terms of Yoon & Jameson (1988): y = (D + U) dq and dq* = D^-1 y
//    evaluated from the result, then (D + L) dq* - rhs, cell by cell.
// Real and std::complex<double> (the complex-step runs), 2D and 3D, on 1 and 2 threads
// (the hyperplane order inside one block gives the same bits).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "mapped_grid.hpp"
#include "squall/core/parallel.hpp"
#include "squall/solver/lusgs.hpp"

using namespace squall;

namespace {

/// lusgs.hpp's conservative_flux as it was before session 8 (p from rho E - |m|^2/(2 rho)).
template <int Dim, class T>
state<T, Dim> reference_flux(const ideal_gas& gas, const state<T, Dim>& u, const vec<T, Dim>& S, const T& s_dot) {
  const T inv_rho = T(1.0) / u[0];
  T ms = u[1] * S[0], m2 = u[1] * u[1];
  for (int d = 1; d < Dim; ++d) {
    ms += u[1 + d] * S[d];
    m2 += u[1 + d] * u[1 + d];
  }
  const T p = T(gas.gamma - 1.0) * (u[Dim + 1] - T(0.5) * m2 * inv_rho);
  const T theta = ms * inv_rho - s_dot;
  state<T, Dim> f;
  f[0] = u[0] * theta;
  for (int d = 0; d < Dim; ++d) f[1 + d] = u[1 + d] * theta + p * S[d];
  f[Dim + 1] = (u[Dim + 1] + p) * theta + p * s_dot;
  return f;
}

/// The sweeps of commit 4d03424 (serial order), kept as the reference.
template <int Dim, class Real>
void reference_sweeps(const ideal_gas& gas, const block<Dim, Real>& B, const cell_field<Real, n_vars<Dim>>& q,
                      const std::array<std::vector<Real>, Dim>& lam, const std::vector<Real>& diag,
                      const cell_field<Real, n_vars<Dim>>& rhs, cell_field<Real, n_vars<Dim>>& dq, double offdiag_scale,
                      const std::array<std::vector<Real>, Dim>* sdot) {
  constexpr std::size_t N = n_vars<Dim>;
  const int ni = B.n(0), nj = B.n(1), nk = Dim == 3 ? B.n(2) : 1;
  const int nn[3] = {ni, nj, nk};
  const Real half(0.5 * offdiag_scale);
  const auto face = [&](int d, std::ptrdiff_t pf) {
    vec<Real, Dim> S;
    for (int c = 0; c < Dim; ++c) S[c] = B.face_component(d, c)[std::size_t(pf)];
    return S;
  };
  const auto rate = [&](int d, std::ptrdiff_t pf) { return sdot ? (*sdot)[d][std::size_t(pf)] : Real(0.0); };
  const auto cell = [&](int i, int j, int k, bool forward) {
    const std::ptrdiff_t p = B.idx(i, j, k), sg = forward ? -1 : 1;
    const int id[3] = {i, j, k};
    state<Real, Dim> acc;
    for (std::size_t v = 0; v < N; ++v) acc[v] = forward ? rhs(v, p) : Real(0.0);
    for (int d = 0; d < Dim; ++d) {
      if (forward ? id[d] == 0 : id[d] == nn[d] - 1) continue;
      const std::ptrdiff_t nb = p + sg * B.stride(d), pf = forward ? p : nb;
      const auto qn = q.get(nb), dqn = dq.get(nb);
      const auto S = face(d, pf);
      const Real sd = rate(d, pf);
      const auto df = reference_flux<Dim>(gas, qn + dqn, S, sd) - reference_flux<Dim>(gas, qn, S, sd);
      const Real lm = lam[d][std::size_t(pf)];
      for (std::size_t v = 0; v < N; ++v) acc[v] += half * (forward ? df[v] + lm * dqn[v] : df[v] - lm * dqn[v]);
    }
    const Real inv = Real(1.0) / diag[std::size_t(p)];
    for (std::size_t v = 0; v < N; ++v) {
      if (forward) dq(v, p) = acc[v] * inv;
      else dq(v, p) -= acc[v] * inv;
    }
  };
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) cell(i, j, k, true);
  for (int k = nk - 1; k >= 0; --k)
    for (int j = nj - 1; j >= 0; --j)
      for (int i = ni - 1; i >= 0; --i) cell(i, j, k, false);
}

template <int Dim, class Real>
struct sweep_case {
  static constexpr std::size_t N = n_vars<Dim>;
  ideal_gas gas;
  block<Dim, Real> B;
  cell_field<Real, N> q, rhs;
  std::array<std::vector<Real>, Dim> lam, sdot;
  std::vector<Real> diag;
  double scale = 0.8;  // phi^i, the off-diagonal scale of the unsteady form

  explicit sweep_case(std::array<int, 3> n) {
    svec<double, Dim> lo{}, len{};
    for (int c = 0; c < Dim; ++c) len[c] = 1.0 + 0.25 * c;
    B = convert_blocks<Real>(std::vector<block<Dim>>{test::mapped_block<Dim>(n, lo, len, 0.04, 0.2, 7)})[0];
    const std::size_t np = B.n_padded();
    q = cell_field<Real, N>(np);
    rhs = cell_field<Real, N>(np);
    // a smooth non-uniform state in every cell (halos too: the sweeps read none of them
    // but the checks below must not divide by zero there)
    for (std::size_t p = 0; p < np; ++p) {
      const double x = 0.013 * double(p);
      state<Real, Dim> w;
      w[0] = Real(1.0 + 0.2 * std::sin(x));
      for (int d = 0; d < Dim; ++d) w[1 + d] = Real(0.7 * std::cos(x + d) + 0.1 * d);
      w[Dim + 1] = Real(0.714 * (1.0 + 0.3 * std::cos(1.7 * x)));
      if constexpr (scalar_traits<Real>::is_complex) w[1] += Real(0.0, 1e-20 * std::sin(3.0 * x));
      q.set(std::ptrdiff_t(p), gas.to_conservative<Dim>(w));
      for (std::size_t v = 0; v < N; ++v) rhs(v, std::ptrdiff_t(p)) = Real(1e-2 * std::sin(0.37 * double(p) + double(v)));
    }
    for (int d = 0; d < Dim; ++d) {
      lam[d].assign(np, Real(0.0));
      sdot[d].assign(np, Real(0.0));
      for (std::size_t p = 0; p < np; ++p) {
        const auto S = B.face_vector(d, std::ptrdiff_t(p));
        sdot[d][p] = Real(0.05 * std::sin(0.11 * double(p) + d));
        lam[d][p] = gas.max_wave_speed_w<Dim>(gas.to_primitive<Dim>(q.get(std::ptrdiff_t(p))), S, sdot[d][p]);
      }
    }
    diag.assign(np, Real(1.0));
    for (int k = 0; k < (Dim == 3 ? B.n(2) : 1); ++k)
      for (int j = 0; j < B.n(1); ++j)
        for (int i = 0; i < B.n(0); ++i) {
          const std::ptrdiff_t p = B.idx(i, j, k);
          Real sum(0.0);
          for (int d = 0; d < Dim; ++d) sum += lam[d][std::size_t(p)] + lam[d][std::size_t(p + B.stride(d))];
          diag[std::size_t(p)] = Real(0.5) * sum * Real(1.0 / 3.0 + 1.0);  // CFL 3
        }
  }

  template <class F>
  void each_cell(F&& f) const {
    for (int k = 0; k < (Dim == 3 ? B.n(2) : 1); ++k)
      for (int j = 0; j < B.n(1); ++j)
        for (int i = 0; i < B.n(0); ++i) f(B.idx(i, j, k), std::array<int, 3>{i, j, k});
  }

  /// max over cells and variables of |(D + L) D^-1 (D + U) dq - rhs|, and of |rhs|
  std::pair<double, double> system_defect(const cell_field<Real, N>& dq) const {
    const int nn[3] = {B.n(0), B.n(1), Dim == 3 ? B.n(2) : 1};
    const Real half(0.5 * scale);
    // the off-diagonal sum of cell p over its lower (upper) neighbours' x
    const auto offdiag = [&](const cell_field<Real, N>& x, std::ptrdiff_t p, const std::array<int, 3>& id, bool lower) {
      state<Real, Dim> s{};
      for (int d = 0; d < Dim; ++d) {
        if (lower ? id[d] == 0 : id[d] == nn[d] - 1) continue;
        const std::ptrdiff_t nb = lower ? p - B.stride(d) : p + B.stride(d), pf = lower ? p : nb;
        vec<Real, Dim> S;
        for (int c = 0; c < Dim; ++c) S[c] = B.face_component(d, c)[std::size_t(pf)];
        const Real sd = sdot[d][std::size_t(pf)], lm = lam[d][std::size_t(pf)];
        const auto qn = q.get(nb), xn = x.get(nb);
        // dF = F(q + x).S - F(q).S from the gas's own flux (primitive route), not the sweeps'
        const auto df = gas.flux<Dim>(qn + xn, S, sd) - gas.flux<Dim>(qn, S, sd);
        for (std::size_t v = 0; v < N; ++v) s[v] += lower ? -half * (df[v] + lm * xn[v]) : half * (df[v] - lm * xn[v]);
      }
      return s;
    };
    cell_field<Real, N> star(B.n_padded());  // dq* = D^-1 (D + U) dq
    each_cell([&](std::ptrdiff_t p, const std::array<int, 3>& id) {
      const auto u = offdiag(dq, p, id, false);
      for (std::size_t v = 0; v < N; ++v) star(v, p) = dq(v, p) + u[v] / diag[std::size_t(p)];
    });
    double defect = 0.0, size = 0.0;
    each_cell([&](std::ptrdiff_t p, const std::array<int, 3>& id) {
      const auto l = offdiag(star, p, id, true);
      for (std::size_t v = 0; v < N; ++v) {
        defect = std::max(defect, std::abs(diag[std::size_t(p)] * star(v, p) + l[v] - rhs(v, p)));
        size = std::max(size, std::abs(rhs(v, p)));
      }
    });
    return {defect, size};
  }
};

template <int Dim, class Real>
void check_sweeps(std::array<int, 3> n) {
  sweep_case<Dim, Real> c(n);
  const std::size_t np = c.B.n_padded();
  cell_field<Real, n_vars<Dim>> ref(np), dq(np);
  reference_sweeps<Dim>(c.gas, c.B, c.q, c.lam, c.diag, c.rhs, ref, c.scale, &c.sdot);
  lusgs_sweeps<Dim>(c.gas, c.B, c.q, c.lam, c.diag, c.rhs, dq, c.scale, &c.sdot);
  // against the reference: the same operations on the same operands (only their order
  // in memory and registers changed), so equal to a few ulps of the largest dq; the
  // recursions are contractive (D dominates), so rounding does not grow along them
  double dmax = 0.0, err = 0.0;
  c.each_cell([&](std::ptrdiff_t p, const std::array<int, 3>&) {
    for (std::size_t v = 0; v < n_vars<Dim>; ++v) {
      dmax = std::max(dmax, double(std::abs(ref(v, p))));
      err = std::max(err, double(std::abs(dq(v, p) - ref(v, p))));
    }
  });
  CHECK(dmax > 1e-4);
  CHECK(err <= 1e-14 * dmax);
  // the system solved: the defect is rounding of sums of terms of the size of D dq
  // (measured 6e-15 to 1.2e-14 of max |rhs|)
  const auto [defect, size] = c.system_defect(dq);
  CHECK(size > 1e-3);
  CHECK(defect <= 1e-13 * size);
  // negate_rhs solves for -rhs, and rhs and dq may be one field (the steady solver's
  // dQ over R): against the reference on -rhs (the flux increments are not odd in dq)
  cell_field<Real, n_vars<Dim>> minus = c.rhs, refneg(np), same = c.rhs;
  for (auto& x : minus.raw()) x = -x;
  reference_sweeps<Dim>(c.gas, c.B, c.q, c.lam, c.diag, minus, refneg, c.scale, &c.sdot);
  lusgs_sweeps<Dim>(c.gas, c.B, c.q, c.lam, c.diag, same, same, c.scale, &c.sdot, true);
  double nerr = 0.0;
  c.each_cell([&](std::ptrdiff_t p, const std::array<int, 3>&) {
    for (std::size_t v = 0; v < n_vars<Dim>; ++v) nerr = std::max(nerr, double(std::abs(same(v, p) - refneg(v, p))));
  });
  CHECK(nerr <= 1e-14 * dmax);
  // two and three threads inside the block (the pipeline over j): the same bits
  if constexpr (Dim == 3) {
    const std::size_t old_min = min_parallel_cells();
    const int old_threads = max_threads();
    min_parallel_cells() = 0;
    for (const int nt : {2, 3}) {
      set_threads(nt);
      cell_field<Real, n_vars<Dim>> dqt(np);
      lusgs_sweeps<Dim>(c.gas, c.B, c.q, c.lam, c.diag, c.rhs, dqt, c.scale, &c.sdot);
      bool same_bits = true;
      c.each_cell([&](std::ptrdiff_t p, const std::array<int, 3>&) {
        for (std::size_t v = 0; v < n_vars<Dim>; ++v) same_bits = same_bits && dqt(v, p) == dq(v, p);
      });
      CHECK(same_bits);
    }
    set_threads(old_threads);
    min_parallel_cells() = old_min;
  }
}

}  // namespace

TEST_CASE("lusgs_sweeps: 3D, real, against the reference and the system") { check_sweeps<3, double>({13, 6, 5}); }
TEST_CASE("lusgs_sweeps: 2D, real") { check_sweeps<2, double>({11, 7, 1}); }
TEST_CASE("lusgs_sweeps: 3D, complex step") { check_sweeps<3, std::complex<double>>({9, 5, 4}); }
// The recursion runs the lines of a batch's width of planes in its lanes, a batch's width
// of cells at a time: lines shorter than a batch (one round, stored in part), planes not
// a multiple of it (lanes with no line), more threads than lines per plane and batch
TEST_CASE("lusgs_sweeps: 3D, short lines, uneven groups of planes") {
  check_sweeps<3, double>({3, 5, 6});
  check_sweeps<3, double>({6, 2, 9});
  check_sweeps<3, std::complex<double>>({2, 3, 7});
}
