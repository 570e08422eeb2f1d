#pragma once
/// \file
/// \brief The inviscid finite-volume residual R = sum over faces of F . S and the face
/// spectral radii the implicit operator and the local time step use.

#include <array>
#include <type_traits>
#include <vector>

#include "squall/core/parallel.hpp"
#include "squall/core/simd_access.hpp"
#include "squall/flux/muscl.hpp"
#include "squall/flux/numerical_flux.hpp"
#include "squall/gas/ideal_gas.hpp"
#include "squall/mesh/block.hpp"
#include "squall/solver/field.hpp"

namespace squall {

/// \brief Spatial discretisation settings.
struct discretisation {
  flux_type flux = flux_type::modified_hllew;
  int order = 3;                 ///< 1, 2 (kappa = -1) or 3 (kappa = 1/3)
  limiter_type limiter = limiter_type::van_albada;
  double entropy_fix = 0.1;      ///< Harten's delta as a fraction of the spectral radius
  /// van Albada's smoothing constant relative to the squared free-stream scales
  /// (rho_inf, V_inf, rho_inf V_inf^2): cell differences below about sqrt(1e-3) = 3 % of
  /// those scales are left unlimited. Measured on the M 2 ramp (90 x 60 cells, Roe):
  /// 1e-12 (limiting to round-off) stalls in a limit cycle after 1.3 orders; 1e-4 reaches
  /// 6.6 orders in 500 iterations, 1e-3 reaches 13 orders, with the same shock.
  double limiter_eps = 1e-3;
  /// Rieper's low-Mach fix of the upwind flux (roe.hpp's decompose): the acoustic
  /// dissipation of the normal-velocity jump scaled by min(1, local Mach)
  bool low_mach_fix = false;

  double kappa() const { return order == 3 ? 1.0 / 3.0 : -1.0; }
};

/// \brief Left and right primitive states at face d - 1/2 of padded cell p, from the
/// four cells p - 2s, p - s, p, p + s along d (MUSCL, halos supply the outer ones).
template <int Dim, class Real>
void face_states(const cell_field<Real, n_vars<Dim>>& w, std::ptrdiff_t p, std::ptrdiff_t s,
                 const discretisation& disc, state<Real, Dim>& wl, state<Real, Dim>& wr) {
  if (disc.order == 1) {
    wl = w.get(p - s);
    wr = w.get(p);
    return;
  }
  // primitive variables are already scaled by rho_inf and V_inf (p by rho_inf V_inf^2)
  state<Real, Dim> eps;
  for (auto& e : eps) e = Real(disc.limiter_eps);
  muscl_face<Dim>(disc.limiter, disc.kappa(), w.get(p - 2 * s), w.get(p - s), w.get(p),
                  w.get(p + s), wl, wr, &eps);
}

/// \brief Numerical flux through face d - 1/2 of padded cell p (area vector S, normal
/// face velocity s_dot).
template <int Dim, class Real>
state<Real, Dim> face_flux(const ideal_gas& gas, const block<Dim, Real>& B,
                           const cell_field<Real, n_vars<Dim>>& w, int d, std::ptrdiff_t p,
                           const discretisation& disc, const Real& s_dot = Real(0.0)) {
  state<Real, Dim> wl, wr;
  face_states<Dim>(w, p, B.stride(d), disc, wl, wr);
  return numerical_flux<Dim>(disc.flux, gas, wl, wr, B.face_vector(d, p), s_dot, disc.entropy_fix,
                             disc.low_mach_fix);
}

/// \brief Loop over every face d - 1/2 along direction d: f(i, j, k, padded index).
template <int Dim, class Real, class F>
void for_each_face(const block<Dim, Real>& B, int d, F&& f) {
  const int ie = B.n(0) + (d == 0), je = B.n(1) + (d == 1);
  const int ke = Dim == 3 ? B.n(2) + (d == 2) : 1;
  for (int k = 0; k < ke; ++k)
    for (int j = 0; j < je; ++j)
      for (int i = 0; i < ie; ++i) f(i, j, k, B.idx(i, j, k));
}

/// \brief Normal volume rates s_dot = (x_dot - v_gust) . S of every face, per direction
/// (padded like the face vectors); a null pointer stands for a grid at rest.
template <int Dim, class Real>
using face_rates = std::array<std::vector<Real>, Dim>;

/// \brief Numerical flux f and spectral radius lam of the faces d - 1/2 of lanes_v<T>
/// consecutive cells from padded index p: face_flux and max_wave_speed_w of the mean
/// state, written once over T (double, xsimd batch, complex). (GCC keeps
/// detail::decompose and kappa_correction out of line here; [[gnu::flatten]] inlining
/// them was measured, bench/README.md session 5, and gained nothing beyond the noise.)
///
/// fac0, fac1 (van Albada at order 2 or 3 only; both or neither): the van Albada factors
/// of the cells p - s and p along d (van_albada_cell_factors), so a cell's factor,
/// shared by its two faces along d, is computed once; the same formula as the path
/// without them, which may round the factor differently in the last place (GCC's FMA
/// contraction depends on the context), by rounding only.
template <class T, int Dim, class Real>
void face_flux_batch(const ideal_gas& gas, const block<Dim, Real>& B,
                     const cell_field<Real, n_vars<Dim>>& w, int d, std::ptrdiff_t p,
                     const discretisation& disc, const Real* sdot, state<T, Dim>& f, T& lam,
                     const state<T, Dim>* fac0 = nullptr, const state<T, Dim>* fac1 = nullptr) {
  const std::ptrdiff_t s = B.stride(d);
  const auto wm1 = load_cells<T>(w, p - s), w0 = load_cells<T>(w, p);
  state<T, Dim> wl = wm1, wr = w0;
  if (fac0) {
    muscl_face_van_albada<Dim>(disc.kappa(), load_cells<T>(w, p - 2 * s), wm1, w0,
                               load_cells<T>(w, p + s), *fac0, *fac1, wl, wr);
  } else if (disc.order != 1) {
    // primitive variables are already scaled by rho_inf and V_inf (p by rho_inf V_inf^2)
    state<T, Dim> eps;
    for (auto& e : eps) e = T(disc.limiter_eps);
    muscl_face<Dim>(disc.limiter, disc.kappa(), load_cells<T>(w, p - 2 * s), wm1, w0,
                    load_cells<T>(w, p + s), wl, wr, &eps);
  }
  vec<T, Dim> S;
  for (int c = 0; c < Dim; ++c) S[c] = simd_load<T>(B.face_component(d, c).data() + p);
  const T sd = sdot ? simd_load<T>(sdot + p) : T(0.0);
  f = numerical_flux<Dim>(disc.flux, gas, wl, wr, S, sd, disc.entropy_fix, disc.low_mach_fix);
  lam = gas.max_wave_speed_w<Dim>(T(0.5) * (wm1 + w0), S, sd);
}

/// \brief Van Albada factors (detail::van_albada_factor, eps = disc.limiter_eps as
/// face_flux_batch's) of lanes_v<T> consecutive cells from padded index p along the
/// direction of stride s, per variable.
template <class T, int Dim, class Real>
state<T, Dim> van_albada_cell_factors(const cell_field<Real, n_vars<Dim>>& w, std::ptrdiff_t p,
                                      std::ptrdiff_t s, const discretisation& disc) {
  const auto wb = load_cells<T>(w, p - s), wc = load_cells<T>(w, p), wf = load_cells<T>(w, p + s);
  const T eps(disc.limiter_eps);
  state<T, Dim> fac;
  for (std::size_t v = 0; v < n_vars<Dim>; ++v)
    fac[v] = detail::van_albada_factor(wc[v] - wb[v], wf[v] - wc[v], eps);
  return fac;
}

/// \brief R = sum of outward fluxes of every interior cell; lam[d] = spectral radius
/// |v.S - s_dot| + c|S| of face d - 1/2 from the mean of the two cell states; sdot gives
/// the faces' normal volume rates of a moving grid (and of a field-velocity gust).
/// The halos of w must be filled (interfaces and boundary conditions) before.
///
/// The faces go by rows along i in batches (core/simd_access.hpp's for_each_batch, a
/// row's tail as one more batch overlapping the last: the SST grids' blocks are 19-20
/// cells along i): the fluxes of a row of
/// faces along i go to a row buffer, then each cell takes -F(i - 1/2) + F(i + 1/2); rows
/// along j and k add to the cells on both sides directly. Every cell takes its terms in
/// the order of the plain face loop (face d - 1/2 before d + 1/2, direction by direction).
/// The rows along i come first and set every interior cell's R (0 - F(i - 1/2), the
/// bits of adding to a zeroed R), so R is not zeroed in a pass of its own; its halos
/// are never written (they keep the zeros of the field's construction).
///
/// With van Albada (order 2 or 3) each cell's limiter factor along d is computed once
/// and serves both its faces along d (halving the limiter's divisions; the bits do not
/// depend on the thread count: every factor comes from van_albada_cell_factors): along
/// i for a row's cells -1 .. n before its faces; along j and k each row of faces
/// computes the factors of its upper cells and keeps them for the next row of faces
/// (a row buffer along j, a plane along k), the first row of a slab also those of its
/// lower cells.
template <int Dim, class Real>
void inviscid_residual(const ideal_gas& gas, const block<Dim, Real>& B,
                       const cell_field<Real, n_vars<Dim>>& w, const discretisation& disc,
                       cell_field<Real, n_vars<Dim>>& r, std::array<std::vector<Real>, Dim>& lam,
                       std::type_identity_t<const face_rates<Dim, Real>*> sdot = nullptr) {
  constexpr std::size_t N = n_vars<Dim>;
  constexpr int e = Dim - 1;  // the slabs' direction: k (j in 2D)
  // every face's entry is written below; the rest stay 0 from the first call
  for (int d = 0; d < Dim; ++d)
    if (lam[d].size() != B.n_padded()) lam[d].assign(B.n_padded(), Real(0.0));
  // the threads by slabs lo <= k < hi of cells (j in 2D), all directions in one parallel
  // region: a slab's rows along i and j are its own, and of the faces along e it
  // computes lo .. hi (the faces on both slab boundaries), adding each flux only to its
  // own cells and writing the radius of face lo .. hi - 1 (the last slab also of face
  // n_e). So every cell takes the same terms in the same order as in the serial loop
  // (one slab), and the bits do not depend on the thread count; a boundary face's
  // flux is computed twice, by the same code from the same states.
  const bool va = disc.order != 1 && disc.limiter == limiter_type::van_albada;
  parallel_parts(B.n(e), B.n_interior(), [&](int lo, int hi) {
    // van Albada factors (per thread, every entry written before it is read): along i
    // of a row's cells -1 .. n0 (variable v's at v (n0 + 2) + i + 1); along j and k of
    // the lower cells of the current row of faces (slot 0 along j, slot j along k; slot
    // q's variable v at (q N + v) n0 + i)
    thread_local std::vector<Real> fac_row, fac_lower;
    const int n0 = B.n(0);
    if (va) {
      fac_row.resize(N * std::size_t(n0 + 2));
      fac_lower.resize(N * std::size_t(n0) * std::size_t(Dim == 3 ? B.n(1) : 1));
    }
    for (int d = 0; d < Dim; ++d) {
      const std::ptrdiff_t s = B.stride(d);
      const int nd = B.n(d);
      const int own_lo = d == e ? lo : 0, own_hi = d == e ? hi : nd;  // cells of this slab along d
      const Real* sd = sdot ? (*sdot)[d].data() : nullptr;
      const int ke = Dim == 3 ? (d == e ? hi + 1 : hi) : 1, k0 = Dim == 3 ? lo : 0;
      const int je = Dim == 3 ? B.n(1) + (d == 1) : (d == e ? hi + 1 : hi), j0 = Dim == 3 ? 0 : lo;
      for (int k = k0; k < ke; ++k)
        for (int j = j0; j < je; ++j) {
          const int i0 = 0, i1 = B.n(0) + (d == 0);
          const std::ptrdiff_t p0 = B.idx(0, j, k);
          const int id = d == 1 ? j : k;
          const bool own_face = id < own_hi || own_hi == nd;  // its radius is written once
          // faces along i: the row's fluxes first (one buffer per thread: rows run on the
          // threads; every entry is written before it is read)
          thread_local std::vector<Real> row;
          if (d == 0) row.resize(N * std::size_t(i1 - i0 + 1));
          const auto rf = [&](std::size_t v, int i) -> Real* {
            return row.data() + v * std::size_t(i1 - i0 + 1) + (i - i0);
          };
          const std::size_t slot = d == 1 ? 0 : std::size_t(j);
          const auto lower = [&](std::size_t v, int i) -> Real* {
            return fac_lower.data() + (slot * N + v) * std::size_t(n0) + std::size_t(i);
          };
          const auto rowf = [&](std::size_t v, int i) -> Real* {  // cell i's (i >= -1)
            return fac_row.data() + v * std::size_t(n0 + 2) + std::size_t(i + 1);
          };
          if (va && d == 0)
            for_each_batch<Real>(-1, n0 + 1, [&](auto tag, int i, int) {
              using T = decltype(tag);
              const auto fc = van_albada_cell_factors<T, Dim>(w, p0 + i, s, disc);
              for (std::size_t v = 0; v < N; ++v) simd_store(rowf(v, i), fc[v]);
            });
          if (va && d != 0 && (d == 1 ? j == j0 : k == k0))  // a slab's first row: its lower cells'
            for_each_batch<Real>(0, n0, [&](auto tag, int i, int) {
              using T = decltype(tag);
              const auto fc = van_albada_cell_factors<T, Dim>(w, p0 + i - s, s, disc);
              for (std::size_t v = 0; v < N; ++v) simd_store(lower(v, i), fc[v]);
            });
          for_each_batch<Real>(i0, i1, [&](auto tag, int i, int keep) {
            using T = decltype(tag);
            const std::ptrdiff_t p = p0 + i;
            state<T, Dim> f;
            T lm;
            if (va) {
              state<T, Dim> f0, f1;
              if (d == 0) {
                for (std::size_t v = 0; v < N; ++v) {
                  f0[v] = simd_load<T>(rowf(v, i - 1));
                  f1[v] = simd_load<T>(rowf(v, i));
                }
              } else {
                f1 = van_albada_cell_factors<T, Dim>(w, p, s, disc);
                for (std::size_t v = 0; v < N; ++v) {
                  f0[v] = simd_load<T>(lower(v, i));
                  simd_store(lower(v, i), f1[v]);  // the next row's lower cells
                }
              }
              face_flux_batch<T, Dim>(gas, B, w, d, p, disc, sd, f, lm, &f0, &f1);
            } else {
              face_flux_batch<T, Dim>(gas, B, w, d, p, disc, sd, f, lm);
            }
            if (own_face) simd_store(lam[d].data() + p, lm);
            if (d == 0) {
              for (std::size_t v = 0; v < N; ++v) simd_store(rf(v, i), f[v]);
              return;
            }
            if (id > own_lo)
              for (std::size_t v = 0; v < N; ++v)
                simd_store_from(r.data(v) + p - s, simd_load<T>(r.data(v) + p - s) + f[v], keep);
            if (id < own_hi)
              for (std::size_t v = 0; v < N; ++v)
                simd_store_from(r.data(v) + p, simd_load<T>(r.data(v) + p) - f[v], keep);
          });
          if (d != 0) continue;
          // cells i0 .. i1 - 2 (faces i0 .. i1 - 1 of the row: i1 = n + 1): their first terms
          for_each_batch<Real>(i0, i1 - 1, [&](auto tag, int i, int) {
            using T = decltype(tag);
            const std::ptrdiff_t p = p0 + i;
            for (std::size_t v = 0; v < N; ++v)
              simd_store(r.data(v) + p,
                         (T(0.0) - simd_load<T>(rf(v, i))) + simd_load<T>(rf(v, i + 1)));
          });
        }
    }
  });
}

}  // namespace squall
