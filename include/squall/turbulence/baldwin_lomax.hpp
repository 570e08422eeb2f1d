#pragma once
/// \file
/// \brief Baldwin-Lomax algebraic eddy viscosity (Baldwin & Lomax, AIAA 78-257, 1978),
/// evaluated along the grid lines that leave each wall face, as the seed paper's
/// thin-layer solver does.
///
/// On a line leaving a wall face, with y the normal distance from the wall, |omega| the
/// vorticity magnitude, y+ = y sqrt(rho_w tau_w) / mu_w and D = 1 - exp(-y+ / A+):
///   inner  mu_t = rho (kappa y D)^2 |omega|,
///   outer  mu_t = rho K C_cp F_wake F_kleb(y),
///   F(y) = y |omega| D, F_max = max F at y_max (the vertex of the parabola through the
///          largest cell value and its neighbours),
///   F_wake = min(y_max F_max, C_wk y_max u_dif^2 / F_max),
///   F_kleb = [1 + 5.5 (C_kleb y / y_max)^6]^(-1),
/// u_dif the largest speed on the line relative to the wall; the inner value holds up
/// to the first point where it exceeds the outer one (the crossover), the outer value
/// beyond. Constants kappa = 0.4, A+ = 26, K = 0.0168, C_cp = 1.6, C_kleb = 0.3,
/// C_wk = 0.25. Fully turbulent: the original's transition switch (C_mutm) is not
/// applied. A cell on lines from several walls takes the value from the nearest wall.
///
/// Wakes (the paper's wake form: in wakes the exponential term of F is zero and u_dif
/// = u_max - u_min, u_min being zero only for boundary layers; Baldwin & Lomax 1978,
/// also Cebeci, Computational Fluid Dynamics for Engineers, Eq. 3.2.12): on the lines
/// crossing a wake centreline (baldwin_lomax_wake: a symmetry plane continuing a wall,
/// the plate's wake; the cut of an O-grid, whose i-lines cross the wake behind the
/// trailing edge, both halves joined into one profile), with y the distance from the
/// centre (the plane, or the minimum-speed point of the joined line),
///   D = 1 (no wall, no y+): F(y) = y |omega|, inner mu_t = rho (kappa y)^2 |omega|,
///   u_dif = max speed - min speed, outer and crossover as above (from the centre
///   outwards on each side).
/// A wake line stops at the first cell nearer a wall than the centreline; a cell on
/// wall and wake lines takes the nearer origin's value (the wall-to-wake blend at the
/// trailing edge). The thin-layer terms also act across a cut (viscous_state). Lines
/// stay inside one block: a wake between two blocks (the wing-plane sheet behind the
/// SST grid's wing, a C-grid split at the cut) is not joined, a one-block C-grid's cut
/// (two parts of one face) is not found, and a wake block without a wall gets
/// mu_t = 0; the 2D viscous test grids (the one-block O-grid airfoils and plate) have
/// none of these layouts.
///
/// Complex-step safety: every decision (the F_max search, the crossover, the minimum
/// in F_wake, which wall is nearest, where a wake line stops, its slowest cell, whether
/// the flow leaves along a centreline) is taken on real parts and the chosen values carry
/// their imaginary parts; exp and sqrt are analytic where they are evaluated.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <type_traits>
#include <utility>
#include <vector>

#include "squall/core/scalar.hpp"
#include "squall/core/simd_access.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/gas/ideal_gas.hpp"
#include "squall/mesh/block.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/boundary_conditions.hpp"
#include "squall/solver/field.hpp"

namespace squall {

/// \brief The model constants (Baldwin & Lomax 1978, Table 1).
struct baldwin_lomax_constants {
  double kappa = 0.4;
  double a_plus = 26.0;
  double clauser = 0.0168;  ///< K
  double c_cp = 1.6;
  double c_kleb = 0.3;
  double c_wk = 0.25;
  /// The wake form on the lines crossing wake centrelines (baldwin_lomax_wake); false:
  /// mu_t = 0 off the wall lines (the model before the wake form, for comparisons).
  bool wake_form = true;
};

/// \brief A wake centreline of a block for the wake form of Baldwin-Lomax: the block
/// face (part) the lines crossing the wake start from, the lines running normal to it.
///  - one-sided (cut = false): a symmetry patch on the face of a wall patch, next to it:
///    the mirror plane of a plate's or symmetric body's wake (flat_plate_grid);
///  - two-sided (cut = true): the block's two faces of direction face.dir coincide cell
///    by cell, the O-grid cut of ogrid_block; the line from side 0 and the one from
///    side 1 at the same tangential indices are the two halves of one profile.
/// The wake is downstream of the wall along index direction `along` (sign `sign`): from
/// the wall's edge into the symmetry patch, or away from the wall along the cut. Only
/// when the flow goes that way (checked on every evaluation) is the wake form used, so
/// the mirror plane ahead of a plate's leading edge (or a cut ahead of a blunt body)
/// keeps mu_t = 0.
struct baldwin_lomax_wake {
  bc_patch patch;  ///< the centreline face (side 0 of the cut when cut)
  bool cut = false;
  int along = 0;
  int sign = 1;
};

/// \brief The wake centrelines of block b (see baldwin_lomax_wake) among its patches.
template <int Dim, class Real>
std::vector<baldwin_lomax_wake> baldwin_lomax_wakes(const block<Dim, Real>& B, int b,
                                                   const std::vector<bc_patch>& patches) {
  const auto n = B.n_cells();
  auto range = [&](const bc_patch& p, int q) {  // cell range of tangential slot q
    const int t = tangential_dirs(p.face.dir)[std::size_t(q)];
    if (t >= Dim) return std::array<int, 2>{0, 0};
    const auto& r = p.cells[std::size_t(q)];
    return r[1] < r[0] ? std::array<int, 2>{0, n[t] - 1} : r;
  };
  std::vector<baldwin_lomax_wake> out;
  std::vector<const bc_patch*> walls;
  for (const auto& p : patches)
    if (p.block == b && p.type == bc_type::wall) walls.push_back(&p);
  if (walls.empty()) return out;
  // one-sided: a symmetry patch continuing a wall on the same face
  for (const auto& p : patches) {
    if (p.block != b || p.type != bc_type::symmetry) continue;
    for (const bc_patch* q : walls) {
      if (!(q->face == p.face)) continue;
      for (int a = 0; a < Dim - 1; ++a) {
        const int o = 1 - a;  // the other tangential slot (3D) must overlap
        const auto pa = range(p, a), qa = range(*q, a), po = range(p, o), qo = range(*q, o);
        if (po[0] > qo[1] || qo[0] > po[1]) continue;
        const int t = tangential_dirs(p.face.dir)[std::size_t(a)];
        if (pa[0] == qa[1] + 1) out.push_back({p, false, t, 1});
        if (pa[1] == qa[0] - 1) out.push_back({p, false, t, -1});
      }
    }
  }
  // two-sided: a face pair of the block that coincides (an O-grid cut), away from a
  // wall on another face
  for (int d = 0; d < Dim; ++d) {
    const bc_patch* w = nullptr;
    for (const bc_patch* q : walls)
      if (q->face.dir != d) w = q;
    if (!w) continue;
    // the points of both faces coincide to 1e-6 of the adjacent cell's half width
    // (interface.hpp's matching tolerance)
    bool cut = true;
    const auto t = tangential_dirs(d);
    const int nb = Dim == 3 ? n[t[1]] : 1;
    for (int bb = 0; bb < nb; ++bb)
      for (int aa = 0; aa < n[t[0]]; ++aa) {
        std::array<int, 3> f0{0, 0, 0};
        f0[t[0]] = aa;
        if (Dim == 3) f0[t[1]] = bb;
        std::array<int, 3> f1 = f0;
        f1[d] = n[d];
        const auto x0 = B.face_centre(d, f0[0], f0[1], f0[2]);
        const auto x1 = B.face_centre(d, f1[0], f1[1], f1[2]);
        const auto xc = B.cell_centre(f0[0], f0[1], f0[2]);
        double gap = 0.0, half = 0.0;
        for (int e = 0; e < Dim; ++e) {
          gap = std::max(gap, std::fabs(to_double(x0[e]) - to_double(x1[e])));
          half = std::max(half, std::fabs(to_double(x0[e]) - to_double(xc[e])));
        }
        cut = cut && gap <= 1e-6 * half;
      }
    if (!cut) continue;
    bc_patch f;
    f.block = b;
    f.face = {d, 0};
    f.type = bc_type::symmetry;  // unused: only the face and the cell range matter
    out.push_back({f, true, w->face.dir, w->face.side == 0 ? 1 : -1});
  }
  return out;
}

namespace detail::bl {

inline double exp_(double x) { return std::exp(x); }
inline std::complex<double> exp_(const std::complex<double>& x) { return std::exp(x); }

/// The parabola through (y[m-1], F[m-1]), (y[m], F[m]), (y[m+1], F[m+1]): its second
/// divided difference a (curvature / 2) and its vertex y_s, F(y_s) (meaningful for a
/// != 0).
template <class Real>
struct parabola {
  Real a, y_s, f_s;
};
template <class Real>
parabola<Real> parabola_of(const Real& y0, const Real& y1, const Real& y2, const Real& f0, const Real& f1,
                           const Real& f2) {
  const Real d01 = (f1 - f0) / (y1 - y0);
  const Real a = ((f2 - f1) / (y2 - y1) - d01) / (y2 - y0);
  const Real ys = Real(0.5) * (y0 + y1) - d01 / (Real(2.0) * a);
  return {a, ys, f0 + d01 * (ys - y0) + a * (ys - y0) * (ys - y1)};
}
template <class Real>
parabola<Real> parabola_at(const std::vector<Real>& y, const std::vector<Real>& F, std::size_t m) {
  return parabola_of(y[m - 1], y[m], y[m + 1], F[m - 1], F[m], F[m + 1]);
}

/// (y_max, F_max): the vertex of the parabola through the largest F (at m of a line of
/// n values y(i), F(i)) and its two neighbours, y_max to second order instead of to the
/// nearest cell centre; the cell values where the three are not concave, not monotone
/// in y (a wake's centre) or m is an end of the line.
template <class Real, class Y, class G>
std::pair<Real, Real> peak_of(Y&& y, G&& F, std::size_t m, std::size_t n) {
  if (m > 0 && m + 1 < n && to_double(y(m) - y(m - 1)) * to_double(y(m + 1) - y(m)) > 0.0) {
    const auto pb = parabola_of<Real>(y(m - 1), y(m), y(m + 1), F(m - 1), F(m), F(m + 1));
    if (less(pb.a, Real(0.0))) return {pb.y_s, pb.f_s};
  }
  return {y(m), F(m)};
}
template <class Real>
std::pair<Real, Real> peak(const std::vector<Real>& y, const std::vector<Real>& F, std::size_t m) {
  return peak_of<Real>([&](std::size_t i) { return y[i]; }, [&](std::size_t i) { return F[i]; }, m, y.size());
}

/// The inner and outer eddy viscosities at distance y with mixing length l (Eq. of the
/// file comment: rho l^2 |omega|, and rho K C_cp F_wake F_kleb(y)), for wall and wake
/// lines alike.
template <class Real>
std::pair<Real, Real> layers(const baldwin_lomax_constants& k, const Real& rho, const Real& l, const Real& om,
                             const Real& y, const Real& y_max, const Real& f_wake) {
  const Real inner = rho * l * l * om;
  const Real r = Real(k.c_kleb) * y / y_max, r2 = r * r;
  const Real r6 = r2 * r2 * r2;  // (C_kleb y / y_max)^6 by products: pow costs more
  return {inner, rho * Real(k.clauser * k.c_cp) * f_wake / (Real(1.0) + Real(5.5) * r6)};
}

/// The value v at cell c from an origin at distance y, unless a nearer origin set it.
template <class Real>
void claim(std::vector<double>& dist, std::vector<Real>& mut, std::size_t c, double y, const Real& v) {
  if (y < dist[c]) {
    dist[c] = y;
    mut[c] = v;
  }
}


// ---- the wall lines, several at once ------------------------------------------------
// Neighbouring lines of a wall normal to j or k are contiguous along i, so the line
// kernel below runs on xsimd batches, one line per lane, with each lane's operations
// those of the one-line kernel (T = Real): the same bits whichever way a line runs.
// What differs per lane (the largest F, the parabola through it) is taken lane by lane.

/// The lanes of x as plain values (double lanes for a batch; x itself for a scalar),
/// through simd_store / simd_load (core/simd_access.hpp) as every kernel's loads.
template <class T>
using lane_value_t = std::conditional_t<is_batch_v<T>, double, T>;
template <class T>
std::array<lane_value_t<T>, lanes_v<T>> lanes_of(const T& x) {
  std::array<lane_value_t<T>, lanes_v<T>> a;
  simd_store(a.data(), x);
  return a;
}
template <class T>
T from_lanes(const std::array<lane_value_t<T>, lanes_v<T>>& a) {
  return simd_load<T>(a.data());
}

inline bool mask_or(bool a, bool b) { return a || b; }
template <class A>
xsimd::batch_bool<double, A> mask_or(const xsimd::batch_bool<double, A>& a, const xsimd::batch_bool<double, A>& b) {
  return a | b;
}

/// The van Driest damping D = 1 - exp(x), x = -y+ / A+, with the C library's exp lane
/// by lane (xsimd's exp rounds differently). Where x < -38 (every lane of a batch),
/// exp(x) < 3.2e-17 < 2^-54, half the spacing of the doubles below 1, so 1 - exp(x)
/// rounds to 1 exactly and exp is skipped: the same bits (doubles only; a complex step
/// keeps exp for its imaginary part).
template <class T>
T van_driest(const T& x) {
  if constexpr (is_batch_v<T>) {
    if (xsimd::all(x < T(-38.0))) return T(1.0);
    auto a = lanes_of(x);
    for (auto& v : a) v = std::exp(v);
    return T(1.0) - from_lanes<T>(a);
  } else if constexpr (std::is_same_v<T, double>) {
    if (x < -38.0) return 1.0;
    return 1.0 - std::exp(x);
  } else {
    return T(1.0) - exp_(x);
  }
}

/// claim for the lanes of a batch (consecutive cells from c) or one cell.
template <class T, class Real>
void claim_lanes(std::vector<double>& dist, std::vector<Real>& mut, std::ptrdiff_t c, const T& y, const T& v) {
  if constexpr (is_batch_v<T>) {
    static_assert(std::is_same_v<Real, double>, "batches of wall lines are for double blocks");
    const T dc = T::load_unaligned(dist.data() + c);
    const auto nearer = y < dc;
    select(nearer, y, dc).store_unaligned(dist.data() + c);
    select(nearer, v, T::load_unaligned(mut.data() + c)).store_unaligned(mut.data() + c);
  } else {
    claim(dist, mut, std::size_t(c), to_double(y), v);
  }
}

/// The per-cell values of the lines in work (kept between lines: no allocation per line).
template <class T>
struct line_buffers {
  std::vector<T> y, rho, om, speed2, damp, F;
  void resize(std::size_t n) {
    for (auto* v : {&y, &rho, &om, &speed2, &damp, &F}) v->resize(n);
  }
};

/// mu_t on the lines leaving wall face fc (cell c) of direction d (out: -1 on a min
/// face) and, for a batch T, the lanes_v<T> - 1 faces after it along i, claimed into
/// mut where no nearer wall's line was (baldwin_lomax's wall pass).
template <class T, int Dim, class Real, class MuFn>
void wall_lines(const block<Dim, Real>& B, int d, int out, const std::array<int, 3>& c,
                const std::array<int, 3>& fc, const cell_field<Real, n_vars<Dim>>& w, MuFn& mu,
                const std::vector<Real>& om, const baldwin_lomax_constants& k, std::vector<double>& dist,
                std::vector<Real>& mut, line_buffers<T>& lb) {
  constexpr std::size_t L = lanes_v<T>;
  const std::ptrdiff_t s = B.stride(d) * out;  // towards the wall / ghosts
  const std::size_t nline = std::size_t(B.n(d));
  const std::ptrdiff_t i1 = B.idx(c), fp = B.idx(fc);
  auto node = [&](int i, int j, int kk) {
    vec<T, Dim> x;
    const std::size_t q = B.node_idx(i, j, kk);
    for (int e = 0; e < Dim; ++e) x[e] = simd_load<T>(B.coords(e).data() + q);
    return x;
  };
  // wall: unit normal into the fluid, face centre (block::face_centre's sum), face velocity
  vec<T, Dim> S;
  for (int e = 0; e < Dim; ++e) S[e] = simd_load<T>(B.face_component(d, e).data() + fp);
  const T area = norm(S);
  vec<T, Dim> nrm;
  for (int e = 0; e < Dim; ++e) nrm[e] = T(double(-out)) * S[e] / area;
  vec<T, Dim> xf;
  {
    const auto corners = B.face_nodes(d, fc[0], fc[1], fc[2]);
    constexpr int nc = Dim == 3 ? 4 : 2;
    for (auto& x : xf) x = T(0.0);
    for (int a = 0; a < nc; ++a) xf += node(corners[a][0], corners[a][1], corners[a][2]);
    xf = T(1.0 / nc) * xf;
  }
  vec<T, Dim> uw;
  for (int e = 0; e < Dim; ++e)
    uw[e] = T(0.5) * (simd_load<T>(w.data(std::size_t(1 + e)) + i1) + simd_load<T>(w.data(std::size_t(1 + e)) + i1 + s));
  // wall shear from the first cell: mu_w |u_t - u_w,t| / y_1
  const auto w1 = load_cells<T>(w, i1);
  vec<T, Dim> du;
  for (int e = 0; e < Dim; ++e) du[e] = w1[1 + e] - uw[e];
  const T dun = dot(du, nrm);
  for (int e = 0; e < Dim; ++e) du[e] -= dun * nrm[e];
  lb.resize(nline);
  for (std::size_t m = 0; m < nline; ++m) {
    std::array<int, 3> cm = c;
    cm[d] -= out * int(m);
    const std::ptrdiff_t pm = i1 - std::ptrdiff_t(m) * s;
    // the cell centre: the mean of its nodes in block::cell_centre's order
    vec<T, Dim> xc;
    for (auto& x : xc) x = T(0.0);
    for (int kc = 0; kc < (Dim == 3 ? 2 : 1); ++kc)
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) xc += node(cm[0] + a, cm[1] + b, cm[2] + kc);
    xc = T(1.0 / (Dim == 3 ? 8 : 4)) * xc;
    T ym(0.0);
    for (int e = 0; e < Dim; ++e) ym += (xc[e] - xf[e]) * nrm[e];
    lb.y[m] = abs(ym);
    lb.rho[m] = simd_load<T>(w.data(0) + pm);
    T sp(0.0);
    for (int e = 0; e < Dim; ++e) {
      const T u = simd_load<T>(w.data(std::size_t(1 + e)) + pm);
      sp += (u - uw[e]) * (u - uw[e]);
    }
    lb.speed2[m] = sp;
    lb.om[m] = simd_load<T>(om.data() + pm);
  }
  std::array<lane_value_t<T>, L> mu_l;  // mu(w) takes one state: lane by lane (once per line)
  for (std::size_t l = 0; l < L; ++l) mu_l[l] = mu(w.get(i1 + std::ptrdiff_t(l)));
  const T mu_w = from_lanes<T>(mu_l);
  const T tau_w = mu_w * sqrt(dot(du, du)) / lb.y[0];
  const T yplus_scale = sqrt(w1[0] * tau_w) / mu_w;  // y+ = y sqrt(rho_w tau_w) / mu_w
  // F(y), its maximum (the first of equal ones) and the largest speed: the square root of
  // the largest square (sqrt is monotone: the bits of the largest root; a complex step
  // takes the first of equal real parts of the squares, not of the roots)
  using index_type = std::conditional_t<is_batch_v<T>, T, std::size_t>;  // exact in double lanes
  index_type m_max(0);
  T f_top(0.0);  // F at m_max
  T u2_dif = lb.speed2[0];
  for (std::size_t m = 0; m < nline; ++m) {
    lb.damp[m] = van_driest(-lb.y[m] * yplus_scale / T(k.a_plus));
    lb.F[m] = lb.y[m] * lb.om[m] * lb.damp[m];
    if (m == 0) {
      f_top = lb.F[0];
    } else {
      const auto g = greater(lb.F[m], f_top);
      f_top = select(g, lb.F[m], f_top);
      if constexpr (is_batch_v<T>)
        m_max = select(g, T(double(m)), m_max);
      else if (g)
        m_max = m;
    }
    u2_dif = max(u2_dif, lb.speed2[m]);
  }
  const T u_dif = sqrt(u2_dif);
  // the parabola through each line's peak (lane by lane: the peaks are at different m)
  std::array<lane_value_t<T>, L> ym_l, fm_l;
  {
    std::array<std::size_t, L> mm;
    if constexpr (is_batch_v<T>) {
      const auto md = lanes_of(m_max);
      for (std::size_t l = 0; l < L; ++l) mm[l] = std::size_t(md[l]);
    } else {
      mm[0] = m_max;
    }
    std::array<std::array<lane_value_t<T>, L>, 3> yl, fl;
    for (std::size_t l = 0; l < L; ++l) {
      const std::size_t m = mm[l];
      const std::size_t m0 = m > 0 ? m - 1 : 0;
      for (std::size_t q = 0; q < 3; ++q) {  // the line's values at m - 1, m, m + 1 where they exist
        const std::size_t mq = std::min(m0 + q, nline - 1);
        yl[q] = lanes_of(lb.y[mq]);
        fl[q] = lanes_of(lb.F[mq]);
      }
      const auto at = [&](const std::array<std::array<lane_value_t<T>, L>, 3>& v) {
        return [&v, m0, l](std::size_t i) { return v[i - m0][l]; };
      };
      const auto [ymax, fmax] = peak_of<lane_value_t<T>>(at(yl), at(fl), m, nline);
      ym_l[l] = ymax;
      fm_l[l] = fmax;
    }
  }
  const T y_max = from_lanes<T>(ym_l), f_max = from_lanes<T>(fm_l);
  const auto shear = greater(f_max, T(0.0));  // none on a line: mu_t 0 where it is nearest
  const T f_wake = min(y_max * f_max, T(k.c_wk) * y_max * u_dif * u_dif / f_max);
  auto outer = greater(T(0.0), T(0.0));  // false in every lane
  for (std::size_t m = 0; m < nline; ++m) {
    const T l = T(k.kappa) * lb.y[m] * lb.damp[m];
    const auto [inner, outer_v] = layers(k, lb.rho[m], l, lb.om[m], lb.y[m], y_max, f_wake);
    outer = mask_or(outer, greater(inner, outer_v));
    claim_lanes(dist, mut, i1 - std::ptrdiff_t(m) * s, lb.y[m], select(shear, select(outer, outer_v, inner), T(0.0)));
  }
}

}  // namespace detail::bl

/// \brief Vorticity magnitude at the interior cell centres of B (padded storage) from
/// Green-Gauss gradients with face means of the velocity; w's halos must be filled.
/// Rows along i in xsimd batches (one kernel over T: batches of double or complex steps,
/// a row's tail one more batch overlapping the last).
template <int Dim, class Real>
void vorticity_magnitude(const block<Dim, Real>& B, const cell_field<Real, n_vars<Dim>>& w,
                         std::vector<Real>& om) {
  om.assign(B.n_padded(), Real(0.0));
  const int nk = Dim == 3 ? B.n(2) : 1;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < B.n(1); ++j) {
      const std::ptrdiff_t p0 = B.idx(0, j, k);
      for_each_batch<Real>(0, B.n(0), [&](auto tag, int i, int) {
        using T = decltype(tag);
        const std::ptrdiff_t p = p0 + i;
        // g[a][b] = d u_a / d x_b
        std::array<std::array<T, 3>, 3> g;
        for (auto& row : g) row.fill(T(0.0));
        for (int d = 0; d < Dim; ++d) {
          const std::ptrdiff_t s = B.stride(d);
          for (int a = 0; a < Dim; ++a) {
            const Real* u = w.data(std::size_t(1 + a));
            const T uc = simd_load<T>(u + p);
            const T ulo = T(0.5) * (simd_load<T>(u + p - s) + uc);
            const T uhi = T(0.5) * (uc + simd_load<T>(u + p + s));
            for (int b = 0; b < Dim; ++b) {
              const Real* S = B.face_component(d, b).data();
              g[a][b] += uhi * simd_load<T>(S + p + s) - ulo * simd_load<T>(S + p);
            }
          }
        }
        const T inv = T(1.0) / simd_load<T>(B.volume().data() + p);
        if constexpr (Dim == 2) {
          simd_store(om.data() + p, T(abs((g[1][0] - g[0][1]) * inv)));
        } else {
          const T o0 = g[2][1] - g[1][2], o1 = g[0][2] - g[2][0], o2 = g[1][0] - g[0][1];
          simd_store(om.data() + p, T(sqrt(o0 * o0 + o1 * o1 + o2 * o2) * inv));
        }
      });
    }
}

/// \brief Baldwin-Lomax eddy viscosity mu_t (padded, halos included) of block B from
/// its wall patches; mu(w) gives the molecular viscosity of a primitive state. w's
/// halos must be filled (the no-slip ghosts give each wall face's velocity). Halos of
/// mu_t: minus the interior value behind walls (mu_t = 0 on the wall face), a copy of the
/// adjacent interior value elsewhere.
template <int Dim, class Real, class MuFn>
void baldwin_lomax(const block<Dim, Real>& B, const std::vector<bc_patch>& walls,
                   const cell_field<Real, n_vars<Dim>>& w, MuFn&& mu, std::vector<Real>& mut,
                   const baldwin_lomax_constants& k = {},
                   const std::vector<baldwin_lomax_wake>& wakes = {}) {
  const std::size_t np = B.n_padded();
  mut.assign(np, Real(0.0));
  // per-thread scratch kept between calls: fresh block-sized vectors every iteration
  // came from mmap and cost their page faults each time (blocks run on the threads)
  thread_local std::vector<double> dist;  // distance of the wall that set mut (real part)
  dist.assign(np, 1e300);
  thread_local std::vector<Real> om;
  vorticity_magnitude<Dim>(B, w, om);
  const auto n = B.n_cells();
  // the wall lines: for a wall normal to j or k, lanes_v neighbouring lines at a time
  // (contiguous along i) on xsimd batches (double blocks), the rest one by one; the
  // patch's cells as for_each_patch_cell visits them
  using lines_t = std::conditional_t<std::is_same_v<Real, double>, simd_t<double>, Real>;
  constexpr int L = int(lanes_v<lines_t>);
  detail::bl::line_buffers<lines_t> lb_lanes;
  detail::bl::line_buffers<Real> lb_one;
  for (const auto& p : walls) {
    const int d = p.face.dir;
    const int out = p.face.side == 0 ? -1 : 1;
    const int t0 = tangential_dirs(d)[0];
    for_each_patch_row(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc0, int a0, int a1) {
      auto lines = [&](auto tag, int a) {
        using T = decltype(tag);
        std::array<int, 3> ca = c, fc = fc0;
        ca[t0] = fc[t0] = a;
        if constexpr (is_batch_v<T>)
          detail::bl::wall_lines<T>(B, d, out, ca, fc, w, mu, om, k, dist, mut, lb_lanes);
        else
          detail::bl::wall_lines<T>(B, d, out, ca, fc, w, mu, om, k, dist, mut, lb_one);
      };
      int a = a0;
      if (L > 1 && t0 == 0)
        for (; a + L <= a1 + 1; a += L) lines(lines_t{}, a);
      for (; a <= a1; ++a) lines(Real{}, a);
    });
  }
  // wakes (Baldwin & Lomax 1978, outer formulation in wakes): on the lines crossing a
  // wake centreline, y from the centreline, F(y) = y |omega| (the exponential damping
  // term set to zero), u_dif = max speed - min speed of the profile (the min no longer
  // zero), mu_t = rho K C_cp F_wake F_kleb(y) with F_wake and F_kleb as for a wall.
  // Choices (the paper leaves them open):
  //  - the two layers as on a wall with D = 1 in both (no wall, so no y+: the paper's
  //    "exponential term set to zero"), the inner mixing length kappa y from the centre:
  //    mu_t falls to 0 at the centre of the near wake, where the two sublayers' shear
  //    still lives, and blends into the wall's inner layer at the trailing edge (the
  //    outer value alone there raised the plate's c_f at the last station by 47 %);
  //  - a two-sided wake (cut) is one profile: both halves joined across the cut, one
  //    F_max, y_max and u_dif, y measured from the minimum-speed point (the vertex of
  //    the parabola through the slowest cell and its neighbours), not from the cut: at
  //    incidence the wake leaves the O-grid's cut (a chord behind a 10 deg airfoil it
  //    lies about 0.15 chords off it), and mu_t stays continuous through the centre;
  //  - one-sided (mirror plane): y from the plane, the centre by symmetry;
  //  - a line stops at the first cell nearer a wall (along that wall's line) than to
  //    the centreline face, a half of a cut at half the block; a cell on wall and wake
  //    lines keeps the nearer origin's value, so wall and wake values meet on the cells
  //    equidistant from both (at the trailing edge the wall value holds out to about
  //    the trailing-edge cell size).
  if (k.wake_form && !wakes.empty()) {
    thread_local std::vector<double> dwall;  // the walls' distances only (scratch, as dist)
    dwall = dist;
    std::vector<Real> ys, sps, yc, F;
    std::vector<std::ptrdiff_t> cs;
    for (const auto& wk : wakes) {
      // the flow must leave the wall's edge along the centreline (real parts)
      double go = 0.0;
      for_each_patch_cell(B, wk.patch, [&](const std::array<int, 3>& c, const std::array<int, 3>&) {
        std::array<int, 3> c2 = c;
        c2[wk.along] = std::clamp(c[wk.along] + wk.sign, 0, n[wk.along] - 1);
        const auto x1 = B.cell_centre(c[0], c[1], c[2]), x2 = B.cell_centre(c2[0], c2[1], c2[2]);
        for (int e = 0; e < Dim; ++e) go += to_double(w(1 + e, B.idx(c))) * to_double(x2[e] - x1[e]);
      });
      if (!(go > 0.0)) continue;
      const int d = wk.patch.face.dir;
      for_each_patch_cell(B, wk.patch, [&](const std::array<int, 3>& c0, const std::array<int, 3>& fc0) {
        ys.clear();
        sps.clear();
        cs.clear();
        // one half: the cells from the face (side) inwards, signed distance from the
        // face centre (side 1 negative, stored far to near so the line runs across)
        auto half = [&](std::array<int, 3> c, std::array<int, 3> fc, int side) {
          const int out = side == 0 ? -1 : 1;
          const auto xf = B.face_centre(d, fc[0], fc[1], fc[2]);
          const int len = !wk.cut ? n[d] : side == 0 ? n[d] / 2 : n[d] - n[d] / 2;
          const std::size_t first = ys.size();
          for (int m = 0; m < len; ++m, c[d] -= out) {
            const std::ptrdiff_t pm = B.idx(c);
            const auto xc = B.cell_centre(c[0], c[1], c[2]);
            Real y2(0.0), sp(0.0);
            for (int e = 0; e < Dim; ++e) {
              y2 += (xc[e] - xf[e]) * (xc[e] - xf[e]);
              sp += w(1 + e, pm) * w(1 + e, pm);
            }
            const Real ym = sqrt(y2);
            if (!(to_double(ym) < dwall[std::size_t(pm)])) break;  // a wall is nearer
            ys.push_back(side == 0 ? ym : -ym);
            sps.push_back(sqrt(sp));
            cs.push_back(pm);
          }
          if (side == 1) {
            std::reverse(ys.begin() + std::ptrdiff_t(first), ys.end());
            std::reverse(sps.begin() + std::ptrdiff_t(first), sps.end());
            std::reverse(cs.begin() + std::ptrdiff_t(first), cs.end());
          }
        };
        if (wk.cut) {
          std::array<int, 3> c1 = c0, f1 = fc0;
          c1[d] = n[d] - 1;
          f1[d] = n[d];
          half(c1, f1, 1);
        }
        half(c0, fc0, 0);
        const std::size_t nl = ys.size();
        if (nl == 0) return;
        std::size_t m0 = 0, m_max = 0;
        Real u_max = sps[0];
        for (std::size_t m = 0; m < nl; ++m) {
          if (less(sps[m], sps[m0])) m0 = m;
          u_max = max(u_max, sps[m]);
        }
        Real s0(0.0);  // the centre: the plane, or the minimum-speed point of a cut
        if (wk.cut) {
          s0 = ys[m0];
          if (m0 > 0 && m0 + 1 < nl) {
            const auto pb = detail::bl::parabola_at(ys, sps, m0);
            if (greater(pb.a, Real(0.0)) && greater(pb.y_s, ys[m0 - 1]) && less(pb.y_s, ys[m0 + 1])) s0 = pb.y_s;
          }
        }
        yc.resize(nl);
        F.resize(nl);
        for (std::size_t m = 0; m < nl; ++m) {
          yc[m] = abs(ys[m] - s0);
          F[m] = yc[m] * om[std::size_t(cs[m])];
          if (greater(F[m], F[m_max])) m_max = m;
        }
        const auto [y_max, f_max] = detail::bl::peak(yc, F, m_max);
        if (!(to_double(f_max) > 0.0)) return;
        const Real u_dif = u_max - sps[m0];
        const Real f_wake = min(y_max * f_max, Real(k.c_wk) * y_max * u_dif * u_dif / f_max);
        // the two layers with D = 1, the crossover searched outwards from the centre
        // on each side (cells from `split` on lie beyond it, those before on the other
        // side)
        std::size_t split = 0;
        while (split < nl && less(ys[split], s0)) ++split;
        auto cell = [&](std::size_t m, bool& outer) {
          const std::size_t pm = std::size_t(cs[m]);
          const auto [inner, outer_v] =
              detail::bl::layers(k, w(0, cs[m]), Real(k.kappa) * yc[m], om[pm], yc[m], y_max, f_wake);
          if (!outer && greater(inner, outer_v)) outer = true;
          detail::bl::claim(dist, mut, pm, to_double(yc[m]), outer ? outer_v : inner);
        };
        bool outer = false;
        for (std::size_t m = split; m < nl; ++m) cell(m, outer);
        outer = false;
        for (std::size_t m = split; m-- > 0;) cell(m, outer);
      });
    }
  }
  // halos: copies of the adjacent interior cells, then minus them behind walls
  const int nk = Dim == 3 ? n[2] : 1;
  for (int d = 0; d < Dim; ++d)
    for (int side = 0; side < 2; ++side) {
      const int out = side == 0 ? -1 : 1;
      const std::ptrdiff_t s = B.stride(d) * out;
      const int ie = d == 0 ? 1 : n[0], je = d == 1 ? 1 : n[1], ke = d == 2 ? 1 : nk;
      for (int kk = 0; kk < ke; ++kk)
        for (int jj = 0; jj < je; ++jj)
          for (int ii = 0; ii < ie; ++ii) {
            std::array<int, 3> c{ii, jj, kk};
            c[d] = side == 0 ? 0 : n[d] - 1;
            const std::ptrdiff_t i1 = B.idx(c);
            const std::ptrdiff_t i2 = n[d] > 1 ? i1 - s : i1;
            mut[i1 + s] = mut[i1];
            mut[i1 + 2 * s] = mut[i2];
          }
    }
  // across a cut the halos are the cells on the other side (the face mean of mu_t is
  // then the same from both sides)
  for (const auto& wk : wakes) {
    if (!wk.cut) continue;
    const int d = wk.patch.face.dir;
    const std::ptrdiff_t s = B.stride(d), span = std::ptrdiff_t(n[d]) * s;
    for_each_patch_cell(B, wk.patch, [&](const std::array<int, 3>& c, const std::array<int, 3>&) {
      const std::ptrdiff_t i0 = B.idx(c);  // side 0's first cell; side 1's last is i0 + span - s
      for (std::ptrdiff_t g = 1; g <= 2; ++g) {
        mut[std::size_t(i0 - g * s)] = mut[std::size_t(i0 + span - g * s)];
        mut[std::size_t(i0 + span + (g - 1) * s)] = mut[std::size_t(i0 + (g - 1) * s)];
      }
    });
  }
  for (const auto& p : walls) {
    const int d = p.face.dir;
    const int out = p.face.side == 0 ? -1 : 1;
    const std::ptrdiff_t s = B.stride(d) * out;
    for_each_patch_cell(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>&) {
      const std::ptrdiff_t i1 = B.idx(c);
      const std::ptrdiff_t i2 = n[d] > 1 ? i1 - s : i1;
      mut[i1 + s] = -mut[i1];
      mut[i1 + 2 * s] = -mut[i2];
    });
  }
}

}  // namespace squall
