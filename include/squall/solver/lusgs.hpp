#pragma once
/// \file
/// \brief Matrix-free LU-SGS (Yoon & Jameson, AIAA J. 26(9), 1988).
///
/// With the flux Jacobians split as A+- = (A +- lambda I)/2, lambda the face spectral
/// radius, the implicit operator (D + L) D^-1 (D + U) dQ = -R has
///   D = V/dt + (omega/2) sum_faces lambda_f,
///   (L dQ)_i = sum over lower neighbours  1/2 (-dF_nb(S) - lambda_f dQ_nb),
///   (U dQ)_i = sum over upper neighbours  1/2 ( dF_nb(S) - lambda_f dQ_nb),
/// where S is the face's area vector (+d) and dF_nb(S) = F(Q_nb + dQ_nb).S - F(Q_nb).S,
/// so no Jacobian is ever formed. The sum of a cell's own Jacobian terms vanishes
/// because its face vectors close. Halo neighbours contribute nothing (dQ = 0 there: their
/// terms are skipped).
/// On several threads (not already inside a parallel region, and for a block of at
/// least min_parallel_cells) a 3D block is swept by the threads in a pipeline over
/// ranges of j, plane by plane, with results equal to the serial sweep's.

#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

#include "squall/core/parallel.hpp"
#include "squall/core/simd_access.hpp"
#include "squall/gas/ideal_gas.hpp"
#include "squall/mesh/block.hpp"
#include "squall/solver/field.hpp"

namespace squall {

/// \brief Physical-flux increment F(q + dq).S - F(q).S through a face moving at s_dot.
template <int Dim, class Real>
state<Real, Dim> flux_increment(const ideal_gas& gas, const state<Real, Dim>& q,
                                const state<Real, Dim>& dq, const vec<Real, Dim>& S,
                                const Real& s_dot) {
  return gas.flux<Dim>(q + dq, S, s_dot) - gas.flux<Dim>(q, S, s_dot);
}

/// \brief Physical flux F(u).S - u s_dot from conserved variables in one pass (no
/// primitive/conservative round trip): theta = m.S / rho - s_dot,
/// F = (rho theta, m theta + p S, (rho E + p) theta + p s_dot). The sweeps take both
/// terms of an increment from it, so dq = 0 gives a zero increment exactly. Always
/// inlined: the sweeps' hot loop (out of line, its batches go through memory).
template <int Dim, class T>
[[gnu::always_inline]] inline state<T, Dim> conservative_flux(const ideal_gas& gas, const state<T, Dim>& u, const vec<T, Dim>& S,
                                const T& s_dot) {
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

/// \brief Solve (D + L) D^-1 (D + U) dq = rhs (negate_rhs: = -rhs, the steady
/// iteration's -R without a pass negating R and one restoring it) on one block; diag
/// holds D per padded cell, or computes it: diag(std::type_identity<T>{}, p) gives D of
/// lanes_v<T> cells from padded index p (the steady solver's, from the face radii, so
/// D is not stored: bench/README.md, session 7); the off-diagonal terms are scaled by offdiag_scale (phi^i =
/// 1/(1+phi) in Eq. 2). Only the interior of dq is written (each cell by the forward
/// sweep before any cell reads it); its halos are never read. rhs and dq may be the same
/// field (the steady solver writes dQ over R): the forward sweep reads a cell's rhs only
/// in its line's batched pass, before the line's recursion writes any of its cells, and
/// no cell reads another's rhs.
///
/// By i-lines: a line's terms from the neighbouring lines along j and k (final already)
/// and F(q) of its i-neighbours go in batches along i (core/simd_access.hpp); only the
/// recursion along i itself, dq_i from dq_{i-1}, is lane by lane.
template <int Dim, class Real, class Diag>
void lusgs_sweeps(const ideal_gas& gas, const block<Dim, Real>& B,
                  const cell_field<Real, n_vars<Dim>>& q, const std::array<std::vector<Real>, Dim>& lam,
                  const Diag& diag, const cell_field<Real, n_vars<Dim>>& rhs,
                  cell_field<Real, n_vars<Dim>>& dq, double offdiag_scale = 1.0,
                  std::type_identity_t<const std::array<std::vector<Real>, Dim>*> sdot = nullptr,
                  bool negate_rhs = false) {
  constexpr std::size_t N = n_vars<Dim>;
  constexpr bool diag_fn = !std::is_same_v<Diag, std::vector<Real>>;
  const int ni = B.n(0), nj = B.n(1), nk = Dim == 3 ? B.n(2) : 1;
  const int nn[3] = {ni, nj, nk};
  const Real half(0.5 * offdiag_scale);  // phi^i / 2 in the unsteady form (Eq. 2)
  const auto face = [&]<class T>(std::type_identity<T>, int d, std::ptrdiff_t pf) {
    vec<T, Dim> S;
    for (int c = 0; c < Dim; ++c) S[c] = simd_load<T>(B.face_component(d, c).data() + pf);
    return S;
  };
  const auto rate = [&]<class T>(std::type_identity<T>, int d, std::ptrdiff_t pf) {
    return sdot ? simd_load<T>((*sdot)[d].data() + pf) : T(0.0);
  };
  // line (j, k): forward (lower) sweep, cell (i,j,k) needs the final dq of its lower
  // neighbours, acc = rhs + sum 1/2 (dF_nb(S) + lam dq_nb), dq = acc / D; backward
  // (upper) sweep with the upper neighbours, acc = sum 1/2 (dF_nb(S) - lam dq_nb),
  // dq -= acc / D. Face of the lower neighbour: the cell's own; of the upper: the neighbour's.
  const auto line = [&](int j, int k, bool forward) {
    thread_local std::vector<Real> buf;  // the line's acc, F(q_nb).S and D along i
    buf.resize((2 * N + 1) * std::size_t(ni));
    Real* acc_b = buf.data();
    Real* f0_b = buf.data() + N * std::size_t(ni);
    Real* d_b = buf.data() + 2 * N * std::size_t(ni);
    const std::ptrdiff_t p0 = B.idx(0, j, k);
    const int id[3] = {0, j, k};
    const std::ptrdiff_t sg = forward ? -1 : 1;
    for_each_batch<Real>(0, ni, [&](auto tag, int i) {
      using T = decltype(tag);
      const std::type_identity<T> t;
      const std::ptrdiff_t p = p0 + i;
      state<T, Dim> acc;
      if (forward) {
        acc = load_cells<T>(rhs, p);
        if (negate_rhs)
          for (auto& a : acc) a = -a;
      } else
        for (auto& a : acc) a = T(0.0);
      for (int d = 1; d < Dim; ++d) {
        if (forward ? id[d] == 0 : id[d] == nn[d] - 1) continue;
        const std::ptrdiff_t nb = p + sg * B.stride(d), pf = forward ? p : nb;
        const auto qn = load_cells<T>(q, nb), dqn = load_cells<T>(dq, nb);
        const auto S = face(t, d, pf);
        const T sd = rate(t, d, pf);
        const auto df = conservative_flux<Dim>(gas, qn + dqn, S, sd) - conservative_flux<Dim>(gas, qn, S, sd);
        const T lm = simd_load<T>(lam[d].data() + pf);
        for (std::size_t v = 0; v < N; ++v)
          acc[v] += T(half) * (forward ? df[v] + lm * dqn[v] : df[v] - lm * dqn[v]);
      }
      // F(q_nb).S of the i-neighbour (a halo value at the line's first cell: unused)
      const std::ptrdiff_t nb = p + sg, pf = forward ? p : nb;
      const auto f0 = conservative_flux<Dim>(gas, load_cells<T>(q, nb), face(t, 0, pf), rate(t, 0, pf));
      for (std::size_t v = 0; v < N; ++v) {
        simd_store(acc_b + v * ni + i, acc[v]);
        simd_store(f0_b + v * ni + i, f0[v]);
      }
      if constexpr (diag_fn) simd_store(d_b + i, diag(t, p));
    });
    const std::type_identity<Real> t;
    const auto cell = [&](int i, bool has_nb) {
      const std::ptrdiff_t p = p0 + i;
      state<Real, Dim> acc;
      for (std::size_t v = 0; v < N; ++v) acc[v] = acc_b[v * ni + i];
      if (has_nb) {
        const std::ptrdiff_t nb = p + sg, pf = forward ? p : nb;
        const auto dqn = dq.get(nb);
        const auto fn = conservative_flux<Dim>(gas, q.get(nb) + dqn, face(t, 0, pf), rate(t, 0, pf));
        const Real lm = lam[0][pf];
        for (std::size_t v = 0; v < N; ++v)
          acc[v] += half * (forward ? (fn[v] - f0_b[v * ni + i]) + lm * dqn[v]
                                    : (fn[v] - f0_b[v * ni + i]) - lm * dqn[v]);
      }
      Real dp;
      if constexpr (diag_fn) dp = d_b[i];
      else dp = diag[std::size_t(p)];
      const Real inv = Real(1.0) / dp;
      if (forward)
        for (std::size_t v = 0; v < N; ++v) dq(v, p) = acc[v] * inv;
      else
        for (std::size_t v = 0; v < N; ++v) dq(v, p) -= acc[v] * inv;
    };
    if (forward)
      for (int i = 0; i < ni; ++i) cell(i, i > 0);
    else
      for (int i = ni - 1; i >= 0; --i) cell(i, i < ni - 1);
  };
  if (Dim == 3 && nj > 1 && worth_threads(B.n_interior())) {
    // threads inside the block, pipelined (one parallel region, no barrier per plane):
    // thread t of n owns the lines j0 <= j < j1 of every plane k (even_part of j) and
    // sweeps them in the serial order. Forward, it starts its part of plane k once thread
    // t - 1 has finished its part of plane k (line (j0 - 1, k) is read); its lines of
    // plane k - 1 and of lower j are its own, done before. Backward, mirrored: planes
    // from nk - 1 down, after thread t + 1's part of the same plane; the last thread
    // starts it only after its forward sweep, i.e. after every thread's (each waited for
    // the one before), so no forward line reads a dq the backward sweep changed. Each
    // line computes exactly what the serial sweep does from the same neighbour values:
    // the same bits on any thread count. Progress (steps done: planes forward, then nk +
    // planes backward) is published with release and awaited with acquire
    // (pipeline_flags, one cache line per thread).
    const int team = std::min(max_threads(), nj);
    pipeline_flags done(team);
    parallel_team(team, [&](int t, int n) {
      const auto [j0, j1] = even_part(nj, n, t);
      try {
        for (int k = 0; k < nk; ++k) {
          if (t > 0) done.wait(t - 1, k + 1);
          for (int j = j0; j < j1; ++j) line(j, k, true);
          done.publish(t, k + 1);
        }
        for (int k = nk - 1; k >= 0; --k) {
          if (t < n - 1) done.wait(t + 1, 2 * nk - k);
          for (int j = j1 - 1; j >= j0; --j) line(j, k, false);
          done.publish(t, 2 * nk - k);
        }
      } catch (...) {
        done.fail(t);  // the others must not wait for it
        throw;
      }
    });
    return;
  }
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j) line(j, k, true);
  for (int k = nk - 1; k >= 0; --k)
    for (int j = nj - 1; j >= 0; --j) line(j, k, false);
}

}  // namespace squall
