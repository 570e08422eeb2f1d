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
/// F = (m.S - rho s_dot, m theta + p S, (rho E + p) theta + p s_dot). The sweeps take both
/// terms of an increment from it, so dq = 0 gives a zero increment exactly. Written for
/// a short chain after the one division (the sweeps' i recursion waits on it: each of p
/// and rho E + p is one FMA after 1/rho, the mass flux none). Always inlined: the sweeps'
/// hot loop (out of line, its batches go through memory).
template <int Dim, class T>
[[gnu::always_inline]] inline state<T, Dim> conservative_flux(const ideal_gas& gas, const state<T, Dim>& u, const vec<T, Dim>& S,
                                const T& s_dot) {
  const T inv_rho = T(1.0) / u[0];
  T ms = u[1] * S[0], m2 = u[1] * u[1];
  for (int d = 1; d < Dim; ++d) {
    ms += u[1 + d] * S[d];
    m2 += u[1 + d] * u[1 + d];
  }
  // p = (gamma - 1)(rho E - |m|^2 / (2 rho)), rho E + p = gamma rho E - (gamma - 1)|m|^2 / (2 rho)
  const T k = T(0.5 * (gas.gamma - 1.0)) * m2;
  const T p = T(gas.gamma - 1.0) * u[Dim + 1] - k * inv_rho;
  const T h = T(gas.gamma) * u[Dim + 1] - k * inv_rho;
  const T theta = ms * inv_rho - s_dot;
  state<T, Dim> f;
  f[0] = ms - u[0] * s_dot;
  for (int d = 0; d < Dim; ++d) f[1 + d] = u[1 + d] * theta + p * S[d];
  f[Dim + 1] = h * theta + p * s_dot;
  return f;
}

namespace detail {
/// \brief Cache lines to prefetch: `lines` consecutive lines from each of the streams'
/// starts; issue(s) prefetches all of stream s. (Stream by stream: one prefetch issued
/// line by line, with a division and a remainder by `lines` each, was 19 % of the
/// sweeps' instructions on a 32^3 block; a cursor over streams and offsets and a list of
/// the addresses cost more still: bench/README.md, sessions 12 and 13.)
struct prefetch_list {
  static constexpr std::size_t max_streams = 64;
  std::array<const char*, max_streams> at{};
  std::size_t n_streams = 0, lines = 0;
  template <class Real>
  void add(const Real* x) { at[n_streams++] = reinterpret_cast<const char*>(x); }
  void issue(std::size_t s) const {
    for (std::size_t l = 0; l < lines; ++l) __builtin_prefetch(at[s] + 64 * l, 0, 3);
  }
};
}  // namespace detail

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
  // The operands a line reads from memory not touched by the line before it, for the
  // line its thread sweeps next in its lines j0 <= j < j1 of each plane (forward: j + 1,
  // or the next plane's j0; backward: j - 1, or the plane below's j1 - 1): its own
  // cells' q, dq and rhs, its face vectors and radii (and D's), q and dq of its
  // k-neighbours; issue(s) prefetches the lines of stream s. Only a hint (no
  // effect on the results).
  static_assert(5 * N + 4 * Dim + Dim <= detail::prefetch_list::max_streams);
  const auto prefetch_next = [&](int j, int k, bool forward, int j0, int j1) {
    detail::prefetch_list L;
    int jn = forward ? j + 1 : j - 1, kn = k;  // (two lines ahead: slower, bench/README.md session 8)
    if (jn == j1 || jn < j0) {
      jn = forward ? j0 : j1 - 1;
      kn = forward ? k + 1 : k - 1;
    }
    if (kn < 0 || kn >= nk) return L;
    const std::ptrdiff_t p = B.idx(-1, jn, kn), s = forward ? -1 : 1;  // from the halo cell i = -1
    for (std::size_t v = 0; v < N; ++v) {
      L.add(q.data(v) + p);
      L.add(dq.data(v) + p);
      if (forward && rhs.data(0) != dq.data(0)) L.add(rhs.data(v) + p);  // (dQ over R: the same lines)
      if (Dim == 3) {
        L.add(q.data(v) + p + s * B.stride(Dim - 1));
        L.add(dq.data(v) + p + s * B.stride(Dim - 1));
      }
    }
    for (int d = 0; d < Dim; ++d) {
      const std::ptrdiff_t pd = forward || d == 0 ? p : p + B.stride(d);
      for (int c = 0; c < Dim; ++c) L.add(B.face_component(d, c).data() + pd);
      L.add(lam[d].data() + pd);
    }
    if constexpr (!diag_fn) L.add(diag.data() + p);
    else  // D's radii of the upper faces
      for (int d = 1; d < Dim; ++d) L.add(lam[d].data() + p + B.stride(d));
    L.lines = (std::size_t(ni + 3) * sizeof(Real) + 63) / 64 + 1;
    return L;
  };
  // line (j, k): forward (lower) sweep, cell (i,j,k) needs the final dq of its lower
  // neighbours, acc = rhs + sum 1/2 (dF_nb(S) + lam dq_nb), dq = acc / D; backward
  // (upper) sweep with the upper neighbours, acc = sum 1/2 (dF_nb(S) - lam dq_nb),
  // dq -= acc / D. Face of the lower neighbour: the cell's own; of the upper: the neighbour's.
  // (one compiled copy for the serial and the pipelined sweeps: the same bits on any
  // thread count, whatever the compiler would inline; a call per line costs nothing)
  const auto line = [&](int j, int k, bool forward, int j0, int j1) SQUALL_ONE_COPY {
    // per cell of the line: c (below), h = phi/(2D), h lambda_i
    thread_local std::vector<Real> buf;
    buf.resize((N + 2) * std::size_t(ni));
    Real* c_b = buf.data();
    Real* h_b = buf.data() + N * std::size_t(ni);
    Real* hl_b = h_b + ni;
    const std::ptrdiff_t p0 = B.idx(0, j, k);
    const int id[3] = {0, j, k};
    const std::ptrdiff_t sg = forward ? -1 : 1;
    // the line's first cell has no i-neighbour: dq = a there
    const int i_first = forward ? 0 : ni - 1;
    state<Real, Dim> a_first;
    // The batched pass: everything but the i-neighbour's dq, so the recursion below is
    // dq_i = c + h lambda_i dq_nb +- h F(q_nb + dq_nb).S, c = a -+ h F(q_nb).S, with
    //   forward:  a = (rhs + sum_{j,k} 1/2 (dF + lambda dq_nb)) / D,
    //   backward: a = dq_i - (sum_{j,k} 1/2 (dF - lambda dq_nb)) / D,
    // 1/D and c taken here in batches (the recursion's chain keeps the flux's one
    // division; c lane by lane in the recursion was 4 % of the 30-block grid's
    // instructions: bench/README.md, session 12).
    // (the row's tail as one more batch overlapping the last: every store here is of
    // values computed from what the pass does not write, so the overlapped cells get
    // their bits again)
    for_each_batch<Real>(0, ni, [&](auto tag, int i, int) {
      using T = decltype(tag);
      constexpr int L = int(lanes_v<T>);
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
      T dp;
      if constexpr (diag_fn) dp = diag(t, p);
      else dp = simd_load<T>(diag.data() + p);
      const T inv = T(1.0) / dp;
      state<T, Dim> a;
      if (forward)
        for (std::size_t v = 0; v < N; ++v) a[v] = acc[v] * inv;
      else
        for (std::size_t v = 0; v < N; ++v) a[v] = simd_load<T>(dq.data(v) + p) - acc[v] * inv;
      if (i <= i_first && i_first < i + L) {  // the line's first cell's a, from its lane
        Real lane[N][L];
        for (std::size_t v = 0; v < N; ++v) {
          simd_store(lane[v], a[v]);
          a_first[v] = lane[v][i_first - i];
        }
      }
      // F(q_nb).S of the i-neighbour (a halo value at the line's first cell: unused)
      const std::ptrdiff_t nb = p + sg, pf = forward ? p : nb;
      const auto f0 = conservative_flux<Dim>(gas, load_cells<T>(q, nb), face(t, 0, pf), rate(t, 0, pf));
      const T h = T(half) * inv;
      for (std::size_t v = 0; v < N; ++v) simd_store(c_b + v * ni + i, forward ? a[v] - h * f0[v] : a[v] + h * f0[v]);
      simd_store(h_b + i, h);
      simd_store(hl_b + i, h * simd_load<T>(lam[0].data() + pf));
    });
    // The recursion along i, lane by lane: its chain dq_{i-1} -> F(q_{i-1} + dq_{i-1}).S
    // (one division) -> dq_i bounds it (one fused multiply-add after the flux), and it
    // touches only what the batched pass just brought in, so meanwhile the next line's
    // operands are prefetched (without it the batched pass waits on their loads:
    // bench/README.md, session 8), spread evenly over the cells. dq_{i-1} is carried in
    // registers.
    const auto pf = prefetch_next(j, k, forward, j0, j1);
    // the streams spread evenly over the cells: after cell n, ps = floor(n n_streams /
    // (ni - 1)) streams are issued (acc = n n_streams - ps (ni - 1), no division)
    std::size_t ps = 0, acc = 0;
    const std::type_identity<Real> t;
    state<Real, Dim> dqn = a_first;
    for (std::size_t v = 0; v < N; ++v) dq(v, p0 + i_first) = dqn[v];
    for (int n = 1; n < ni; ++n) {
      for (acc += pf.n_streams; acc >= std::size_t(ni - 1); acc -= std::size_t(ni - 1)) pf.issue(ps++);
      const int i = forward ? n : ni - 1 - n;
      const std::ptrdiff_t p = p0 + i, nb = p + sg, pf0 = forward ? p : nb;
      const auto fn = conservative_flux<Dim>(gas, q.get(nb) + dqn, face(t, 0, pf0), rate(t, 0, pf0));
      const Real h = h_b[i], hl = hl_b[i];
      for (std::size_t v = 0; v < N; ++v) {
        const Real b = c_b[v * ni + i] + hl * dqn[v];
        dqn[v] = forward ? b + h * fn[v] : b - h * fn[v];
        dq(v, p) = dqn[v];
      }
    }
  };
  // Threads inside the block, pipelined (one parallel region, no barrier per plane):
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
  // (pipeline_flags, one cache line per thread). The serial sweep is the same code as a
  // team of one (t = 0 of n = 1: all of j, no waits), not a second loop nest.
  const int team = Dim == 3 && nj > 1 && worth_threads(B.n_interior()) ? std::min(max_threads(), nj) : 1;
  pipeline_flags done(team);
  parallel_team(team, [&](int t, int n) {
    const auto [j0, j1] = even_part(nj, n, t);
    try {
      for (int k = 0; k < nk; ++k) {
        if (t > 0) done.wait(t - 1, k + 1);
        for (int j = j0; j < j1; ++j) line(j, k, true, j0, j1);
        done.publish(t, k + 1);
      }
      for (int k = nk - 1; k >= 0; --k) {
        if (t < n - 1) done.wait(t + 1, 2 * nk - k);
        for (int j = j1 - 1; j >= j0; --j) line(j, k, false, j0, j1);
        done.publish(t, 2 * nk - k);
      }
    } catch (...) {
      done.fail(t);  // the others must not wait for it
      throw;
    }
  });
}

}  // namespace squall
