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
template <std::size_t MaxStreams>
struct prefetch_list {
  std::array<const char*, MaxStreams> at{};
  std::size_t n_streams = 0, lines = 0;
  template <class Real>
  void add(const Real* x) { at[n_streams++] = reinterpret_cast<const char*>(x); }
  void issue(std::size_t s) const {
    for (std::size_t l = 0; l < lines; ++l) __builtin_prefetch(at[s] + 64 * l, 0, 3);
  }
};
/// \brief The most streams of a group step of G lines: per line q, dq, rhs and each
/// direction's face vector and radius, D's radii; q and dq of one line's k-neighbours.
constexpr std::size_t sweep_streams(int dim, int g) {
  const std::size_t n = std::size_t(dim) + 2;
  return std::size_t(g) * (3 * n + std::size_t(dim) * (dim + 1) + std::size_t(dim)) + 2 * n;
}

/// \brief Issues a prefetch_list's streams evenly over `units` calls of tick() (after
/// tick n, floor(n n_streams / units) of them; no division).
template <class List>
struct prefetch_spread {
  const List& list;
  std::size_t units, issued = 0, acc = 0;
  void tick() {
    for (acc += list.n_streams; acc >= units; acc -= units) list.issue(issued++);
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
/// in its line's batched pass, before the recursion writes any of its cells, and no cell
/// reads another's rhs.
///
/// By i-lines, G at a time. A line's terms from the neighbouring lines along j and k
/// (final already) and F(q) of its i-neighbours go in batches along i
/// (core/simd_access.hpp). The recursion along i, dq_i from dq_{i-1}, runs G lines in the
/// G lanes of one batch (3D; G = 1 in 2D, whose lines depend each on the one before):
/// lines (s - g, k0 + g), g = 0 .. G - 1, are independent (each needs its lower
/// neighbours (s - g - 1, k0 + g) and (s - g, k0 + g - 1), lines of step s - 1), so a
/// group of G planes is swept in steps s, skewed by a line per plane, and the lanes read
/// their rows G cells at a time through load_transposed. Each line's arithmetic is the
/// same in any lane, so the results do not depend on which lines share a batch.
template <int Dim, class Real, class Diag>
void lusgs_sweeps(const ideal_gas& gas, const block<Dim, Real>& B,
                  const cell_field<Real, n_vars<Dim>>& q, const std::array<std::vector<Real>, Dim>& lam,
                  const Diag& diag, const cell_field<Real, n_vars<Dim>>& rhs,
                  cell_field<Real, n_vars<Dim>>& dq, double offdiag_scale = 1.0,
                  std::type_identity_t<const std::array<std::vector<Real>, Dim>*> sdot = nullptr,
                  bool negate_rhs = false) {
  constexpr std::size_t N = n_vars<Dim>;
  constexpr bool diag_fn = !std::is_same_v<Diag, std::vector<Real>>;
  // the recursion's batch: G lines in its lanes
  using TG = std::conditional_t<Dim == 3, simd_t<Real>, Real>;
  constexpr int G = int(lanes_v<TG>);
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
  // Per line of a group: c (N rows), h = phi/(2D), h lambda_i, each row W long with G
  // cells of room either side (the recursion reads whole groups of G cells).
  const std::size_t W = std::size_t(ni) + 2 * G, per_line = (N + 2) * W;
  // The batched pass of line (j, k) into its rows: everything but the i-neighbour's dq,
  // so the recursion is dq_i = c + h lambda_i dq_nb +- h F(q_nb + dq_nb).S, c = a -+ h
  // F(q_nb).S, with
  //   forward:  a = (rhs + sum_{j,k} 1/2 (dF + lambda dq_nb)) / D,
  //   backward: a = dq_i - (sum_{j,k} 1/2 (dF - lambda dq_nb)) / D,
  // 1/D and c taken here in batches (the recursion's chain keeps the flux's one
  // division; c lane by lane in the recursion was 4 % of the 30-block grid's
  // instructions: bench/README.md, session 12); a_first: a of the line's first cell, whose
  // dq it is (no i-neighbour). The row's tail is one more batch overlapping the last:
  // every store here is of values computed from what the pass does not write, so the
  // overlapped cells get their bits again. (One compiled copy per direction for every
  // line, lane and thread: the same bits whichever lines share a group.)
  const auto line_pass = [&]<bool Fwd, class Spread>(std::bool_constant<Fwd>, int j, int k, Real* rows, Real* a_first,
                                        int a_stride, Spread& spread) SQUALL_ONE_COPY {
    Real* c_b = rows + G;
    Real* h_b = c_b + N * W;
    Real* hl_b = h_b + W;
    const std::ptrdiff_t p0 = B.idx(0, j, k);
    const int id[3] = {0, j, k};
    constexpr std::ptrdiff_t sg = Fwd ? -1 : 1;
    const int i_first = Fwd ? 0 : ni - 1;
    for_each_batch<Real>(0, ni, [&](auto tag, int i, int) {
      using T = decltype(tag);
      constexpr int L = int(lanes_v<T>);
      const std::type_identity<T> t;
      const std::ptrdiff_t p = p0 + i;
      spread.tick();
      state<T, Dim> acc;
      if constexpr (Fwd) {
        acc = load_cells<T>(rhs, p);
        if (negate_rhs)
          for (auto& a : acc) a = -a;
      } else
        for (auto& a : acc) a = T(0.0);
      for (int d = 1; d < Dim; ++d) {
        if (Fwd ? id[d] == 0 : id[d] == nn[d] - 1) continue;
        const std::ptrdiff_t nb = p + sg * B.stride(d), pf = Fwd ? p : nb;
        const auto qn = load_cells<T>(q, nb), dqn = load_cells<T>(dq, nb);
        const auto S = face(t, d, pf);
        const T sd = rate(t, d, pf);
        const auto df = conservative_flux<Dim>(gas, qn + dqn, S, sd) - conservative_flux<Dim>(gas, qn, S, sd);
        const T lm = simd_load<T>(lam[d].data() + pf);
        for (std::size_t v = 0; v < N; ++v) acc[v] += T(half) * (Fwd ? df[v] + lm * dqn[v] : df[v] - lm * dqn[v]);
      }
      T dp;
      if constexpr (diag_fn) dp = diag(t, p);
      else dp = simd_load<T>(diag.data() + p);
      const T inv = T(1.0) / dp;
      state<T, Dim> a;
      if constexpr (Fwd)
        for (std::size_t v = 0; v < N; ++v) a[v] = acc[v] * inv;
      else
        for (std::size_t v = 0; v < N; ++v) a[v] = simd_load<T>(dq.data(v) + p) - acc[v] * inv;
      if (i <= i_first && i_first < i + L) {  // the line's first cell's a, from its lane
        Real lane[N][L];
        for (std::size_t v = 0; v < N; ++v) {
          simd_store(lane[v], a[v]);
          a_first[v * std::size_t(a_stride)] = lane[v][i_first - i];
        }
      }
      // F(q_nb).S of the i-neighbour (a halo value at the line's first cell: unused)
      const std::ptrdiff_t nb = p + sg, pf = Fwd ? p : nb;
      const auto f0 = conservative_flux<Dim>(gas, load_cells<T>(q, nb), face(t, 0, pf), rate(t, 0, pf));
      const T h = T(half) * inv;
      for (std::size_t v = 0; v < N; ++v) simd_store(c_b + v * W + i, Fwd ? a[v] - h * f0[v] : a[v] + h * f0[v]);
      simd_store(h_b + i, h);
      simd_store(hl_b + i, h * simd_load<T>(lam[0].data() + pf));
    });
  };
  // The lines of group step s of the planes from k0 (forward: line (s - g, k0 + g) in
  // lane g; backward, mirrored: (s + g, k0 - g)), those inside j0 <= j < j1, 0 <= k < nk.
  struct lanes_of_step {
    int j[G], k[G];
    bool valid[G];
    int first = -1;  // a valid lane (-1: none)
  };
  const auto step_lines = [&](bool fwd, int s, int k0, int j0, int j1) {
    lanes_of_step l;
    for (int g = 0; g < G; ++g) {
      l.j[g] = fwd ? s - g : s + g;
      l.k[g] = fwd ? k0 + g : k0 - g;
      l.valid[g] = l.j[g] >= j0 && l.j[g] < j1 && l.k[g] >= 0 && l.k[g] < nk;
      if (l.valid[g] && l.first < 0) l.first = g;
    }
    return l;
  };
  // The operands the lines of a group step read from memory not touched by the step
  // before it (forward: step s + 1, or the next group's first step; backward: s - 1, or
  // the group below's first): their own cells' q, dq and rhs, face vectors and radii
  // (and D's), and lane 0's q and dq of its k-neighbours (lane g's are lane g - 1's of
  // this step). Prefetched while this step's batched passes and recursion run (without
  // it the batched pass waits on their loads: bench/README.md, session 8; during the
  // recursion alone, now a third of a step, they came too late: session 14), issue(s) a
  // stream at a time. Only a hint (no effect on the results).
  using prefetch_t = detail::prefetch_list<detail::sweep_streams(Dim, G)>;
  const auto prefetch_next = [&](bool fwd, int s, int k0, int j0, int j1) {
    prefetch_t L;
    int sn = fwd ? s + 1 : s - 1, kn = k0;
    if (fwd ? sn >= j1 + G - 1 : sn <= j0 - G) {
      sn = fwd ? j0 : j1 - 1;
      kn = fwd ? k0 + G : k0 - G;
    }
    const auto next = step_lines(fwd, sn, kn, j0, j1);
    if (next.first < 0) return L;
    const std::ptrdiff_t sk = fwd ? -1 : 1;
    for (int g = 0; g < G; ++g) {
      if (!next.valid[g]) continue;
      const std::ptrdiff_t p = B.idx(-1, next.j[g], next.k[g]);  // from the halo cell i = -1
      for (std::size_t v = 0; v < N; ++v) {
        L.add(q.data(v) + p);
        L.add(dq.data(v) + p);
        if (fwd && rhs.data(0) != dq.data(0)) L.add(rhs.data(v) + p);  // (dQ over R: the same lines)
        if (Dim == 3 && g == 0 && next.k[g] + sk >= 0 && next.k[g] + sk < nk) {
          L.add(q.data(v) + p + sk * B.stride(Dim - 1));
          L.add(dq.data(v) + p + sk * B.stride(Dim - 1));
        }
      }
      for (int d = 0; d < Dim; ++d) {
        const std::ptrdiff_t pd = fwd || d == 0 ? p : p + B.stride(d);
        for (int c = 0; c < Dim; ++c) L.add(B.face_component(d, c).data() + pd);
        L.add(lam[d].data() + pd);
      }
      if constexpr (!diag_fn) L.add(diag.data() + p);
      else  // D's radii of the faces the loop above did not take: forward the upper, backward the lower
        for (int d = 1; d < Dim; ++d) L.add(lam[d].data() + p + (fwd ? B.stride(d) : 0));
    }
    L.lines = (std::size_t(ni + 3) * sizeof(Real) + 63) / 64 + 1;
    return L;
  };
  // Group step s: the batched pass of each of its lines, then the recursion along i of
  // all of them at once, G cells of each line per round (load_transposed: round m holds
  // the cells n = mG .. mG + G - 1 in sweep order, n = i forward, ni - 1 - i backward);
  // its chain dq_{n-1} -> F(q_{n-1} + dq_{n-1}).S (one division) -> dq_n bounds it (one
  // fused multiply-add after the flux). A lane with no line runs a copy of a valid lane's and stores nothing;
  // cells beyond a line's end (its last round) are computed from the halo and the next
  // row's cells and not stored.
  const auto group = [&]<bool Fwd>(std::bool_constant<Fwd> dir, int s, int k0, int j0, int j1) SQUALL_ONE_COPY {
    const auto ln = step_lines(Fwd, s, k0, j0, j1);
    if (ln.first < 0) return;
    thread_local std::vector<Real> buf;
    buf.resize(per_line * G);
    alignas(64) Real a_first[N][G];
    std::ptrdiff_t p0[G];
    // the next step's operands, spread over this step's batched passes and rounds
    const auto pf = prefetch_next(Fwd, s, k0, j0, j1);
    constexpr int LB = int(lanes_v<simd_t<Real>>);
    const int rounds = (ni + G - 1) / G, batches = ni >= LB ? (ni + LB - 1) / LB : ni;
    int n_lines = 0;
    for (int g = 0; g < G; ++g) n_lines += ln.valid[g];
    detail::prefetch_spread<prefetch_t> spread{pf, std::size_t(n_lines * batches + rounds)};
    for (int g = 0; g < G; ++g) {
      const int gv = ln.valid[g] ? g : ln.first;
      p0[g] = B.idx(0, ln.j[gv], ln.k[gv]);
      if (ln.valid[g]) line_pass(dir, ln.j[g], ln.k[g], buf.data() + std::size_t(g) * per_line, &a_first[0][g], G, spread);
    }
    // rows of the valid lanes (an invalid lane reads the first valid lane's)
    const Real* r_c[N][G];
    const Real* r_q[N][G];
    const Real* r_h[G];
    const Real* r_hl[G];
    const Real* r_S[Dim][G];
    const Real* r_sd[G];
    constexpr std::ptrdiff_t sg = Fwd ? -1 : 1, sf = Fwd ? 0 : 1;  // the i-neighbour; its face
    for (int g = 0; g < G; ++g) {
      const int gv = ln.valid[g] ? g : ln.first;
      const Real* rows = buf.data() + std::size_t(gv) * per_line + G;
      for (std::size_t v = 0; v < N; ++v) {
        r_c[v][g] = rows + v * W;
        r_q[v][g] = q.data(v) + p0[g] + sg;
      }
      r_h[g] = rows + N * W;
      r_hl[g] = rows + (N + 1) * W;
      for (int c = 0; c < Dim; ++c) r_S[c][g] = B.face_component(0, c).data() + p0[g] + sf;
      r_sd[g] = sdot ? (*sdot)[0].data() + p0[g] + sf : nullptr;
    }
    state<TG, Dim> dqn;  // dq of the cell before, carried in registers; at first the lines' first cells'
    for (std::size_t v = 0; v < N; ++v) dqn[v] = simd_load<TG>(a_first[v]);
    for (int m = 0; m < rounds; ++m) {
      spread.tick();
      // the round's cells i = pos .. pos + G - 1 (sweep order: forward s, backward G - 1 - s)
      const std::ptrdiff_t pos = Fwd ? m * G : ni - (m + 1) * G;
      TG c[N][G], qn[N][G], h[G], hl[G], S[Dim][G], sd[G];
      for (std::size_t v = 0; v < N; ++v) {
        load_transposed(r_c[v], pos, c[v]);
        load_transposed(r_q[v], pos, qn[v]);
      }
      load_transposed(r_h, pos, h);
      load_transposed(r_hl, pos, hl);
      for (int d = 0; d < Dim; ++d) load_transposed(r_S[d], pos, S[d]);
      if (sdot) load_transposed(r_sd, pos, sd);
      else
        for (auto& x : sd) x = TG(0.0);
      TG out[N][G];
      const int n_here = std::min(G, ni - m * G);
      if (m == 0)
        for (std::size_t v = 0; v < N; ++v) out[v][Fwd ? 0 : G - 1] = dqn[v];
      for (int r = m == 0 ? 1 : 0; r < n_here; ++r) {
        const int x = Fwd ? r : G - 1 - r;
        state<TG, Dim> u;
        vec<TG, Dim> Sx;
        for (std::size_t v = 0; v < N; ++v) u[v] = qn[v][x] + dqn[v];
        for (int d = 0; d < Dim; ++d) Sx[d] = S[d][x];
        const auto fn = conservative_flux<Dim>(gas, u, Sx, sd[x]);
        for (std::size_t v = 0; v < N; ++v) {
          const TG b = c[v][x] + hl[x] * dqn[v];
          dqn[v] = Fwd ? b + h[x] * fn[v] : b - h[x] * fn[v];
          out[v][x] = dqn[v];
        }
      }
      for (int r = n_here; r < G; ++r)  // beyond the line's end: not stored
        for (std::size_t v = 0; v < N; ++v) out[v][Fwd ? r : G - 1 - r] = TG(0.0);
      // back into the lines' rows: cells pos .. pos + G - 1 of each valid lane, those
      // inside the line only
      const bool whole = pos >= 0 && pos + G <= ni;
      alignas(64) Real spill[N][G][G];
      for (std::size_t v = 0; v < N; ++v) {
        Real* to[G];
        for (int g = 0; g < G; ++g) to[g] = whole && ln.valid[g] ? dq.data(v) + p0[g] + pos : spill[v][g];
        store_transposed(to, out[v]);
      }
      if (!whole) {
        const int lo = int(std::max<std::ptrdiff_t>(pos, 0)), hi = int(std::min<std::ptrdiff_t>(pos + G, ni));
        for (int g = 0; g < G; ++g)
          if (ln.valid[g])
            for (std::size_t v = 0; v < N; ++v)
              for (int i = lo; i < hi; ++i) dq(v, p0[g] + i) = spill[v][g][i - pos];
      }
    }
  };
  // Threads inside the block, pipelined (one parallel region, no barrier per plane):
  // thread t of n owns the lines j0 <= j < j1 of every plane k (even_part of j) and
  // sweeps them in group steps. Forward, its first line of plane k, (j0, k), reads
  // thread t - 1's (j0 - 1, k): before a step whose lanes start plane k it waits until
  // thread t - 1 has finished plane k; its lines of plane k - 1 and of lower j are its
  // own, done before (earlier steps). Backward, mirrored: planes from nk - 1 down, after
  // thread t + 1's part of the same plane; the last thread starts it only after its
  // forward sweep, i.e. after every thread's (each waited for the one before), so no
  // forward line reads a dq the backward sweep changed. Each line computes exactly what
  // the serial sweep does from the same neighbour values: the same bits on any thread
  // count. Progress (planes done: forward, then nk + planes backward) is published with
  // release after the step that ends a plane and awaited with acquire (pipeline_flags,
  // one cache line per thread). The serial sweep is the same code as a team of one (t =
  // 0 of n = 1: all of j, no waits), not a second loop nest.
  const int team = Dim == 3 && nj > 1 && worth_threads(B.n_interior()) ? std::min(max_threads(), nj) : 1;
  pipeline_flags done(team);
  parallel_team(team, [&](int t, int n) {
    const auto [j0, j1] = even_part(nj, n, t);
    try {
      // (team <= nj: every thread has lines)
      for (int k0 = 0; k0 < nk; k0 += G)
        for (int s = j0; s < j1 + G - 1; ++s) {
          // lane s - j0 starts plane k0 + s - j0 at line j0; lane s - j1 + 1 ends its plane
          if (t > 0) done.wait(t - 1, std::min(k0 + std::min(s - j0, G - 1) + 1, nk));
          group(std::true_type{}, s, k0, j0, j1);
          if (s >= j1 - 1) done.publish(t, std::min(k0 + s - (j1 - 1) + 1, nk));
        }
      for (int k0 = nk - 1; k0 >= 0; k0 -= G)
        for (int s = j1 - 1; s > j0 - G; --s) {
          if (t < n - 1) done.wait(t + 1, nk + std::min(nk - k0 + std::min(j1 - 1 - s, G - 1), nk));
          group(std::false_type{}, s, k0, j0, j1);
          if (s <= j0) done.publish(t, nk + std::min(nk - k0 + (j0 - s), nk));
        }
    } catch (...) {
      done.fail(t);  // the others must not wait for it
      throw;
    }
  });
}

}  // namespace squall
