#pragma once
/// \file
/// \brief Ghost-cell boundary conditions on primitive variables: both halo layers of a
/// patch are set from the interior (and the free stream), so the interior flux stencil
/// needs no special case at a boundary.

#include <array>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "squall/gas/freestream.hpp"
#include "squall/gas/ideal_gas.hpp"
#include "squall/mesh/block.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/field.hpp"

namespace squall {

/// \brief Ghost state of a characteristic far-field boundary from the 1D Riemann
/// invariants R+- = v.n +- 2c/(gamma-1) normal to the face (n outward, unit), after
/// Whitfield & Janus (AIAA 84-1552) and Blazek, Computational Fluid Dynamics (2015)
/// Sec. 8.4: entropy and tangential velocity come from the side the flow enters from;
/// supersonic normal flow takes everything from upstream.
template <int Dim, class T>
state<T, Dim> farfield_state(const ideal_gas& gas, const state<T, Dim>& wi,
                             const state<T, Dim>& winf, const vec<T, Dim>& n) {
  const double g = gas.gamma;
  T vni = wi[1] * n[0], vninf = winf[1] * n[0];
  for (int d = 1; d < Dim; ++d) {
    vni += wi[1 + d] * n[d];
    vninf += winf[1 + d] * n[d];
  }
  const T ci = gas.sound_speed_w<Dim>(wi), cinf = gas.sound_speed_w<Dim>(winf);
  const T rp = vni + T(2.0 / (g - 1.0)) * ci;      // outgoing invariant
  const T rm = vninf - T(2.0 / (g - 1.0)) * cinf;  // incoming invariant
  const T vnb = T(0.5) * (rp + rm);
  const T cb = T(0.25 * (g - 1.0)) * (rp - rm);
  const auto inflow = less(vnb, T(0.0));
  // reference side for entropy and tangential velocity
  state<T, Dim> wr;
  for (std::size_t v = 0; v < n_vars<Dim>; ++v) wr[v] = select(inflow, winf[v], wi[v]);
  const T vnr = select(inflow, vninf, vni);
  // the reference side's entropy p / rho^g at the boundary's sound speed:
  // rho_b = (cb^2 / (g s))^(1/(g-1)) = rho_r (cb^2 / c_r^2)^(1/(g-1)), c_r^2 = g p_r / rho_r
  // (one pow, of a ratio near 1, not two of rho)
  state<T, Dim> wb;
  // (pow_positive: the ratio is positive for physical states, and near 1)
  wb[0] = wr[0] * pow_positive(cb * cb * wr[0] / (T(g) * wr[Dim + 1]), 1.0 / (g - 1.0));
  for (int d = 0; d < Dim; ++d) wb[1 + d] = wr[1 + d] + (vnb - vnr) * n[d];
  wb[Dim + 1] = wb[0] * cb * cb / T(g);
  // supersonic normal flow: all from upstream
  const auto super_in = less(vni, -ci) ;
  const auto super_out = greater(vni, ci);
  for (std::size_t v = 0; v < n_vars<Dim>; ++v) {
    wb[v] = select(super_in, winf[v], wb[v]);
    wb[v] = select(super_out, wi[v], wb[v]);
  }
  return wb;
}

/// \brief Mirror a primitive state in the plane with unit normal n moving at normal speed
/// vb (slip wall, symmetry): the velocity relative to the plane is reflected, so the mean
/// of the two states has no relative normal velocity.
template <int Dim, class T>
state<T, Dim> mirror_state(const state<T, Dim>& w, const vec<T, Dim>& n, const T& vb = T(0.0)) {
  T vn = w[1] * n[0];
  for (int d = 1; d < Dim; ++d) vn += w[1 + d] * n[d];
  state<T, Dim> m = w;
  for (int d = 0; d < Dim; ++d) m[1 + d] = w[1 + d] - T(2.0) * (vn - vb) * n[d];
  return m;
}

/// \brief Ghost state of a no-slip adiabatic wall moving at normal speed vb: every
/// velocity component relative to the wall velocity vb n is reversed, so the face mean
/// is the wall velocity; rho and p (hence T) are symmetric, so the wall heat flux is
/// zero. Only the normal part of the wall's velocity is known from s_dot: a tangential
/// wall motion is not imposed.
template <int Dim, class T>
state<T, Dim> no_slip_state(const state<T, Dim>& w, const vec<T, Dim>& n, const T& vb = T(0.0)) {
  state<T, Dim> m = w;
  for (int d = 0; d < Dim; ++d) m[1 + d] = T(2.0) * vb * n[d] - w[1 + d];
  return m;
}

/// \brief w with the velocity shifted by s n (changing frames along the normal).
template <int Dim, class T>
state<T, Dim> shift_normal_velocity(state<T, Dim> w, const vec<T, Dim>& n, const T& s) {
  for (int d = 0; d < Dim; ++d) w[1 + d] += s * n[d];
  return w;
}

/// \brief Everything a boundary condition may need besides the block and the field.
template <int Dim, class Real>
struct bc_context {
  const ideal_gas* gas;
  state<Real, Dim> w_inf;
  /// prescribed patches: primitive state at a point (ghost cell centre, by reflection)
  std::function<state<Real, Dim>(const svec<Real, Dim>&)> prescribed;
  /// viscous run: walls are no-slip and adiabatic (no_slip_state) instead of slip
  bool no_slip = false;
};

/// \brief The cells of patch p along its face's tangential directions t[0], t[1]
/// (tangential_dirs): lo[q] <= a <= hi[q]; an empty range (r[1] < r[0]) is the whole face,
/// and in 2D the second direction is the one cell 0.
template <int Dim>
void patch_cell_range(const std::array<int, 3>& n, const bc_patch& p, int (&lo)[2], int (&hi)[2]) {
  const auto t = tangential_dirs(p.face.dir);
  for (int q = 0; q < 2; ++q) {
    const int nt = (q == 1 && Dim == 2) ? 1 : n[t[q]];
    const auto& r = p.cells[q];
    lo[q] = (r[1] < r[0] || (q == 1 && Dim == 2)) ? 0 : r[0];
    hi[q] = (r[1] < r[0] || (q == 1 && Dim == 2)) ? nt - 1 : r[1];
  }
}

/// \brief Visit the rows of patch p along its first tangential direction t0 =
/// tangential_dirs(dir)[0] (i on faces normal to j and k): f(c, fc, a0, a1) with c the
/// interior face cell and fc its face at t0 = 0 (c[t0] = fc[t0] = 0) and a0 <= a <= a1
/// the patch's cells along t0.
template <int Dim, class Real, class F>
void for_each_patch_row(const block<Dim, Real>& B, const bc_patch& p, F&& f) {
  const auto n = B.n_cells();
  const auto t = tangential_dirs(p.face.dir);
  int lo[2], hi[2];
  patch_cell_range<Dim>(n, p, lo, hi);
  for (int b = lo[1]; b <= hi[1]; ++b) {
    std::array<int, 3> c{0, 0, 0};
    c[p.face.dir] = p.face.side == 0 ? 0 : n[p.face.dir] - 1;
    c[t[1]] = b;
    std::array<int, 3> fc = c;
    fc[p.face.dir] += p.face.side;
    f(c, fc, lo[0], hi[0]);
  }
}

/// \brief Visit the face cells of a patch, row by row (for_each_patch_row): f(interior
/// cell (i,j,k), face index cell).
template <int Dim, class Real, class F>
void for_each_patch_cell(const block<Dim, Real>& B, const bc_patch& p, F&& f) {
  const int t0 = tangential_dirs(p.face.dir)[0];
  for_each_patch_row(B, p, [&](std::array<int, 3> c, std::array<int, 3> fc, int a0, int a1) {
    for (int a = a0; a <= a1; ++a) {
      c[t0] = fc[t0] = a;
      f(c, fc);
    }
  });
}

namespace detail {

/// \brief Both ghost layers of lanes_v<T> consecutive face cells of patch p (T a batch:
/// cells along i, which is tangential to faces normal to j and k): i1 the padded index of
/// the first interior cell next to the face, f that of its face. One kernel for the
/// scalar and the batch paths. Prescribed patches are not handled here (their callback
/// takes one point at a time: apply_bc).
template <class T, int Dim, class Real>
void set_patch_ghosts(const block<Dim, Real>& B, const bc_patch& p, const bc_context<Dim, Real>& ctx,
                      cell_field<Real, n_vars<Dim>>& w,
                      std::type_identity_t<const std::array<std::vector<Real>, Dim>*> sdot,
                      std::ptrdiff_t i1, std::ptrdiff_t f) {
  const int d = p.face.dir;
  const int out = p.face.side == 0 ? -1 : 1;
  const std::ptrdiff_t s = B.stride(d) * out;  // towards the ghosts
  const std::ptrdiff_t g1 = i1 + s, g2 = i1 + 2 * s;
  const std::ptrdiff_t i2 = B.n(d) > 1 ? i1 - s : i1;
  vec<T, Dim> S;
  for (int c = 0; c < Dim; ++c) S[c] = simd_load<T>(B.face_component(d, c).data() + f);
  // A zero-area face (a grid axis, e.g. ahead of the SST nose on the subsonic grid)
  // carries no flux: its normal is taken as 0, so wall and symmetry ghosts copy the
  // interior (no NaN from 0 / 0). A positive area is used as it is.
  const T area = norm(S), safe_area = select(greater(area, T(0.0)), area, T(1.0));
  vec<T, Dim> nrm;  // outward unit normal
  for (int e = 0; e < Dim; ++e) nrm[e] = T(double(out)) * S[e] / safe_area;
  const auto w1 = load_cells<T>(w, i1), w2 = load_cells<T>(w, i2);
  // outward normal speed of the face: s_dot = x_dot . S with S along +d
  const T vb = sdot ? T(double(out)) * simd_load<T>((*sdot)[d].data() + f) / safe_area : T(0.0);
  state<T, Dim> w_inf;
  for (std::size_t v = 0; v < n_vars<Dim>; ++v) w_inf[v] = T(ctx.w_inf[v]);
  switch (p.type) {
    case bc_type::wall:
    case bc_type::symmetry:
      if (p.type == bc_type::wall && ctx.no_slip) {
        store_cells(w, g1, no_slip_state<Dim>(w1, nrm, vb));
        store_cells(w, g2, no_slip_state<Dim>(w2, nrm, vb));
        break;
      }
      store_cells(w, g1, mirror_state<Dim>(w1, nrm, vb));
      store_cells(w, g2, mirror_state<Dim>(w2, nrm, vb));
      break;
    case bc_type::farfield: {
      const auto wb = shift_normal_velocity<Dim>(
          farfield_state<Dim>(*ctx.gas, shift_normal_velocity<Dim>(w1, nrm, -vb),
                              shift_normal_velocity<Dim>(w_inf, nrm, -vb), nrm),
          nrm, vb);
      store_cells(w, g1, wb);
      store_cells(w, g2, wb);
      break;
    }
    case bc_type::supersonic_inflow:
      store_cells(w, g1, w_inf);
      store_cells(w, g2, w_inf);
      break;
    case bc_type::supersonic_outflow:
    case bc_type::extrapolate:
      store_cells(w, g1, w1);
      store_cells(w, g2, w1);
      break;
    case bc_type::prescribed:
      throw std::logic_error("set_patch_ghosts: prescribed patches go point by point (apply_bc)");
  }
}

}  // namespace detail

/// \brief Set both ghost layers of patch p in the primitive field w.
/// sdot, when given, holds the faces' normal volume rates (moving grid, field-velocity
/// gust): walls and symmetry planes then reflect the velocity relative to the face, and
/// the far field takes its characteristics relative to the moving boundary.
/// On faces normal to j or k the patch's rows along i go in batches (for_each_batch: a
/// ghost's value comes from interior cells only, so an overlapped tail batch stores the
/// same bits again); on faces normal to i, whose cells are a row apart, cell by cell.
/// The far field was 5.6 % of the headline benchmark's time cell by cell (bench/README.md,
/// session 13).
template <int Dim, class Real>
void apply_bc(const block<Dim, Real>& B, const bc_patch& p, const bc_context<Dim, Real>& ctx,
              cell_field<Real, n_vars<Dim>>& w,
              std::type_identity_t<const std::array<std::vector<Real>, Dim>*> sdot = nullptr) {
  const int d = p.face.dir;
  if (p.type == bc_type::prescribed) {
    const int out = p.face.side == 0 ? -1 : 1;
    const std::ptrdiff_t s = B.stride(d) * out;
    for_each_patch_cell(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc) {
      // ghost centres by reflecting interior centres through the face centre
      const std::ptrdiff_t i1 = B.idx(c);
      const auto xf = B.face_centre(d, fc[0], fc[1], fc[2]);
      const auto x1 = B.cell_centre(c[0], c[1], c[2]);
      auto c2 = c;
      c2[d] -= out * (B.n(d) > 1 ? 1 : 0);
      const auto x2 = B.cell_centre(c2[0], c2[1], c2[2]);
      w.set(i1 + s, ctx.prescribed(Real(2.0) * xf - x1));
      w.set(i1 + 2 * s, ctx.prescribed(Real(2.0) * xf - x2));
    });
    return;
  }
  if (d == 0) {
    for_each_patch_cell(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc) {
      detail::set_patch_ghosts<Real>(B, p, ctx, w, sdot, B.idx(c), B.idx(fc));
    });
    return;
  }
  // faces normal to j or k: the rows run along i
  for_each_patch_row(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc, int a0, int a1) {
    const std::ptrdiff_t i0 = B.idx(c), f0 = B.idx(fc);  // cell and face i = 0 of the row
    for_each_batch<Real>(a0, a1 + 1, [&](auto tag, int a, int) {
      detail::set_patch_ghosts<decltype(tag)>(B, p, ctx, w, sdot, i0 + a, f0 + a);
    });
  });
}

}  // namespace squall
