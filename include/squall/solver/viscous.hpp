#pragma once
/// \file
/// \brief The viscous residual of a block (thin-layer: viscous_flux.hpp; full
/// Navier-Stokes: viscous_full.hpp), the wall shear stress (skin friction, y+) and the
/// solver-side state that ties them together (settings, eddy viscosity, directions).

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "squall/core/simd_access.hpp"
#include "squall/mesh/face_lines.hpp"
#include "squall/solver/field.hpp"
#include "squall/solver/viscous_flux.hpp"
#include "squall/solver/viscous_full.hpp"
#include "squall/turbulence/baldwin_lomax.hpp"

namespace squall {

/// \brief Index directions of block b that carry viscous terms: those normal to its
/// wall patches, or every direction with all_directions.
template <int Dim>
std::array<bool, 3> viscous_directions(int b, const std::vector<bc_patch>& patches,
                                       bool all_directions) {
  std::array<bool, 3> on{false, false, false};
  for (int d = 0; d < Dim; ++d) on[d] = all_directions;
  for (const auto& p : patches)
    if (p.block == b && p.type == bc_type::wall) on[p.face.dir] = true;
  return on;
}

namespace detail {

/// \brief A thread's row of cell viscosities (viscous_residual): mu of the cells above
/// the faces i0 <= i < i1 of row id of the line set key = (d, the other index, i0, i1),
/// the cells below the next row's faces.
template <class Real>
struct mu_row {
  std::vector<Real> mu;
  std::array<int, 4> key{-1, -1, -1, -1};
  int id = -1;
};

}  // namespace detail

/// \brief Add the viscous residual -sum H_v . S of block B to r and 2 nu to the face
/// radii lam along the directions `on`; mut (padded, or null) is the eddy viscosity.
/// The halos of w (and of mut) must be filled.
template <int Dim, class Real>
void viscous_residual(const viscous_coefficients& c, const block<Dim, Real>& B,
                      const cell_field<Real, n_vars<Dim>>& w, const std::array<bool, 3>& on,
                      std::type_identity_t<const std::vector<Real>*> mut,
                      cell_field<Real, n_vars<Dim>>& r, std::array<std::vector<Real>, Dim>& lam) {
  for (int d = 0; d < Dim; ++d) {
    if (!on[d]) continue;
    const std::ptrdiff_t s = B.stride(d);
    const int nd = B.n(d);
    if (d != 0) {
      // faces along j or k: rows along i in xsimd batches (one kernel over T, as the
      // inviscid residual; a row's tail one more batch overlapping the last, whose
      // read-modify-writes keep the overlapped lanes: simd_store_from);
      // a row's faces add to distinct cells, and each cell takes its two terms in the
      // order of the line loop below (face d - 1/2 before d + 1/2)
      //
      // Sutherland's law once per cell, not once per face side: a per-thread row buffer
      // holds the cells' mu of the row below (id - 1), written by the previous row's
      // faces; a thread visits the rows of one k (j for faces along k; 2D: a chunk of i)
      // from id = 0 upwards (for_each_face_row), and every call's first row evaluates
      // both sides. mu is elementwise (no sum of products to contract), so the bits are
      // those of the per-face law.
      using B_t = simd_t<Real>;
      for_each_face_row(B, d, int(lanes_v<B_t>), [&](int j, int k, int i0, int i1) {
        const std::ptrdiff_t p0 = B.idx(0, j, k);
        const int id = d == 1 ? j : k;
        thread_local detail::mu_row<Real> row;
        const std::array<int, 4> key{d, d == 1 ? k : j, i0, i1};
        const bool below = id > 0 && row.key == key && row.id + 1 == id;
        row.mu.resize(std::size_t(i1 - i0));
        row.key = key;
        row.id = id;
        Real* mu_row = row.mu.data();
        for_each_batch<Real>(i0, i1, [&](auto tag, int i, int keep) {
          using T = decltype(tag);
          const std::ptrdiff_t p = p0 + i;
          const T zero(0.0);
          vec<T, Dim> S;
          for (int e = 0; e < Dim; ++e) S[e] = simd_load<T>(B.face_component(d, e).data() + p);
          const T vol = T(0.5) * (simd_load<T>(B.volume().data() + p - s) + simd_load<T>(B.volume().data() + p));
          const auto wl = load_cells<T>(w, p - s), wr = load_cells<T>(w, p);
          const T mu_l = below ? simd_load<T>(mu_row + (i - i0)) : c.mu<Dim>(wl);
          const T mu_r = c.mu<Dim>(wr);
          simd_store(mu_row + (i - i0), mu_r);
          const auto f = thin_layer_flux<Dim>(c, wl, wr, mu_l, mu_r, mut ? simd_load<T>(mut->data() + p - s) : zero,
                                              mut ? simd_load<T>(mut->data() + p) : zero, S, vol);
          if (id > 0)
            for (std::size_t v = 0; v < n_vars<Dim>; ++v)
              simd_store_from(r.data(v) + p - s, simd_load<T>(r.data(v) + p - s) - f.flux[v], keep);
          if (id < nd)
            for (std::size_t v = 0; v < n_vars<Dim>; ++v)
              simd_store_from(r.data(v) + p, simd_load<T>(r.data(v) + p) + f.flux[v], keep);
          simd_store_from(lam[d].data() + p, simd_load<T>(lam[d].data() + p) + T(2.0) * f.nu, keep);
        });
      });
      continue;
    }
    // faces along i (neighbours share a cell): one at a time, by lines across d on the
    // threads; a thread visits a line's faces from i = 0 upwards, so the left cell's mu is
    // the previous face's right one (Sutherland's law once per cell; each line starts afresh)
    for_each_face_lines(B, d, [&](int i, int j, int k, std::ptrdiff_t p) {
      const int id = d == 0 ? i : d == 1 ? j : k;
      const Real zero(0.0);
      thread_local std::ptrdiff_t last_p = -1;
      thread_local Real last_mu{};
      const auto wl = w.get(p - s), wr = w.get(p);
      const Real mu_l = id > 0 && last_p == p - s ? last_mu : c.mu<Dim>(wl);
      const Real mu_r = c.mu<Dim>(wr);
      last_p = p;
      last_mu = mu_r;
      const auto f = thin_layer_flux<Dim>(c, wl, wr, mu_l, mu_r, mut ? (*mut)[p - s] : zero,
                                          mut ? (*mut)[p] : zero, B.face_vector(d, p),
                                          Real(0.5) * (B.volume(p - s) + B.volume(p)));
      if (id > 0)
        for (std::size_t v = 0; v < n_vars<Dim>; ++v) r(v, p - s) -= f.flux[v];
      if (id < nd)
        for (std::size_t v = 0; v < n_vars<Dim>; ++v) r(v, p) += f.flux[v];
      lam[d][p] += Real(2.0) * f.nu;
    });
  }
}

/// \brief Viscous traction on the body from wall face fc of patch p (force per face,
/// dimensionless with rho_inf V_inf^2 L^2): the momentum part of H_v . S, signed like
/// the pressure force of forces.hpp (S points into the fluid on a min face). The eddy
/// viscosity vanishes at a wall, so only mu enters.
template <int Dim, class Real>
vec<Real, Dim> wall_viscous_force(const viscous_coefficients& c, const block<Dim, Real>& B,
                                  const bc_patch& p, const cell_field<Real, n_vars<Dim>>& w,
                                  const std::array<int, 3>& fc) {
  const int d = p.face.dir;
  const std::ptrdiff_t fp = B.idx(fc), s = B.stride(d);
  const Real zero(0.0);
  const auto f = thin_layer_flux<Dim>(c, w.get(fp - s), w.get(fp), zero, zero, B.face_vector(d, fp),
                                      Real(0.5) * (B.volume(fp - s) + B.volume(fp)));
  // body force = -((F - H_v) . S - p_inf S) on a min face: the viscous part is +H_v . S
  const Real sgn(p.face.side == 0 ? 1.0 : -1.0);
  vec<Real, Dim> t;
  for (int e = 0; e < Dim; ++e) t[e] = sgn * f.flux[1 + e];
  return t;
}

/// \brief Wall quantities at one wall face: position, pressure and skin-friction
/// coefficients and the first cell's y+.
template <int Dim>
struct wall_sample {
  svec<double, Dim> x{};  ///< face centre (grid units)
  double cp = 0.0;        ///< (p_1 - p_inf) / q_inf, p_1 the first cell's pressure
  double cf = 0.0;        ///< tau_w / q_inf, signed along the stream direction on the wall
  double tau_w = 0.0;     ///< |tangential wall shear| (rho_inf V_inf^2)
  double y_plus = 0.0;    ///< first cell centre: y u_tau rho_w / mu_w
  double y1 = 0.0;        ///< first cell centre's distance from the wall face
};

/// \brief cf, cp and y+ along wall patch p, one sample per face in the patch's loop order
/// (first tangential direction fastest); w's halos must be filled (euler_solver::forces
/// with refresh does it). stream: the direction that gives cf its sign (free stream).
template <int Dim, class Real>
std::vector<wall_sample<Dim>> wall_distribution(const viscous_coefficients& c,
                                                const block<Dim, Real>& B, const bc_patch& p,
                                                const cell_field<Real, n_vars<Dim>>& w,
                                                const vec<double, Dim>& stream) {
  std::vector<wall_sample<Dim>> out;
  const double q_inf = 0.5;
  for_each_patch_cell(B, p, [&](const std::array<int, 3>& cc, const std::array<int, 3>& fc) {
    const auto t = wall_viscous_force<Dim>(c, B, p, w, fc);
    const auto Sv = B.face_vector(p.face.dir, B.idx(fc));
    const auto xf = B.face_centre(p.face.dir, fc[0], fc[1], fc[2]);
    const auto xc = B.cell_centre(cc[0], cc[1], cc[2]);
    double area2 = 0.0;
    for (int e = 0; e < Dim; ++e) area2 += to_double(Sv[e]) * to_double(Sv[e]);
    const double area = std::sqrt(area2);
    vec<double, Dim> n, tr;
    double tn = 0.0, dist = 0.0;
    for (int e = 0; e < Dim; ++e) {
      n[e] = to_double(Sv[e]) / area;
      tr[e] = to_double(t[e]) / area;
      tn += tr[e] * n[e];
      dist += (to_double(xc[e]) - to_double(xf[e])) * n[e];
    }
    double tt2 = 0.0, along = 0.0;
    for (int e = 0; e < Dim; ++e) {
      const double tt = tr[e] - tn * n[e];
      tt2 += tt * tt;
      along += tt * stream[e];
    }
    const auto w1 = w.get(B.idx(cc));
    wall_sample<Dim> sm;
    for (int e = 0; e < Dim; ++e) sm.x[e] = to_double(xf[e]);
    sm.tau_w = std::sqrt(tt2);
    sm.cf = (along < 0.0 ? -1.0 : 1.0) * sm.tau_w / q_inf;
    sm.cp = (to_double(w1[Dim + 1]) - c.p_inf) / q_inf;
    sm.y1 = std::fabs(dist);
    const double rho = to_double(w1[0]), mu = to_double(c.mu<Dim>(w1));
    sm.y_plus = sm.y1 * std::sqrt(sm.tau_w / rho) * rho / mu;
    out.push_back(sm);
  });
  return out;
}

/// \brief The viscous part of a solver: settings, kernel constants, the directions of
/// each block and the eddy viscosity fields (turbulent model).
template <int Dim, class Real>
class viscous_state {
 public:
  viscous_state() = default;
  viscous_state(const viscous_settings& s, const ideal_gas& gas, double mach,
                const std::vector<block<Dim, Real>>& blocks, const std::vector<bc_patch>& patches)
      : m_set(s) {
    if (s.model == viscous_model::none) return;
    m_coef = viscous_coefficients::from(s, gas, mach);
    m_on.resize(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b)
      m_on[b] = viscous_directions<Dim>(int(b), patches,
                                        s.all_directions || s.terms == viscous_terms::full);
    if (s.model == viscous_model::turbulent) {
      m_mut.resize(blocks.size());
      m_walls.resize(blocks.size());
      for (std::size_t b = 0; b < blocks.size(); ++b)
        m_mut[b].assign(blocks[b].n_padded(), Real(0.0));
      for (const auto& p : patches)
        if (p.type == bc_type::wall) m_walls[std::size_t(p.block)].push_back(p);
      // wake centrelines (Baldwin-Lomax's wake form); the thin-layer terms also act
      // across a cut's wake (the i direction of an O-grid), or the wake's eddy
      // viscosity would only diffuse along it
      m_wakes.resize(blocks.size());
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        m_wakes[b] = baldwin_lomax_wakes<Dim>(blocks[b], int(b), patches);
        for (const auto& wk : m_wakes[b])
          if (wk.cut) m_on[b][std::size_t(wk.patch.face.dir)] = true;
      }
    }
  }

  bool enabled() const { return m_set.model != viscous_model::none; }
  const viscous_settings& settings() const { return m_set; }
  const viscous_coefficients& coefficients() const { return m_coef; }
  /// \brief Kernel constants, or null for an inviscid run (wall_force's argument).
  const viscous_coefficients* wall_coefficients() const { return enabled() ? &m_coef : nullptr; }
  const std::array<bool, 3>& directions(std::size_t b) const { return m_on[b]; }
  /// \brief Eddy viscosity of block b (padded), or null (laminar / inviscid).
  const std::vector<Real>* eddy_viscosity(std::size_t b) const {
    return m_mut.empty() ? nullptr : &m_mut[b];
  }
  std::vector<Real>* eddy_viscosity(std::size_t b) { return m_mut.empty() ? nullptr : &m_mut[b]; }

  /// \brief Add the viscous residual of block b (thin-layer or full, as the settings say)
  /// to r[b] and 2 nu to its face radii (turbulent: its eddy viscosity is first updated
  /// from w[b], halos filled). Reads and writes block b's data only, so the solver runs
  /// it with the rest of the block's iteration (the blocks concurrently).
  void add_block_residual(std::size_t b, const std::vector<block<Dim, Real>>& blocks,
                          const std::vector<cell_field<Real, n_vars<Dim>>>& w,
                          std::vector<cell_field<Real, n_vars<Dim>>>& r,
                          std::vector<std::array<std::vector<Real>, Dim>>& lam) {
    if (!enabled()) return;
    if (m_set.model == viscous_model::turbulent) update_block_eddy_viscosity(b, blocks, w);
    if (m_set.terms == viscous_terms::full)
      full_viscous_residual<Dim>(m_coef, blocks[b], w[b], eddy_viscosity(b), r[b], lam[b]);
    else
      viscous_residual<Dim>(m_coef, blocks[b], w[b], m_on[b], eddy_viscosity(b), r[b], lam[b]);
  }

  /// \brief Baldwin-Lomax constants (defaults of the 1978 paper).
  baldwin_lomax_constants& turbulence_constants() { return m_bl; }

 private:
  /// \brief Baldwin-Lomax mu_t of block b from w[b] (halos filled): its walls and wakes.
  void update_block_eddy_viscosity(std::size_t b, const std::vector<block<Dim, Real>>& blocks,
                                   const std::vector<cell_field<Real, n_vars<Dim>>>& w) {
    const auto mu = [this](const state<Real, Dim>& ws) { return m_coef.mu<Dim>(ws); };
    baldwin_lomax<Dim>(blocks[b], m_walls[b], w[b], mu, m_mut[b], m_bl, m_wakes[b]);
  }

  viscous_settings m_set{};
  viscous_coefficients m_coef{};
  std::vector<std::array<bool, 3>> m_on;
  std::vector<std::vector<Real>> m_mut;
  std::vector<std::vector<bc_patch>> m_walls;  ///< wall patches of each block (turbulent)
  std::vector<std::vector<baldwin_lomax_wake>> m_wakes;  ///< wake centrelines of each block (turbulent)
  baldwin_lomax_constants m_bl{};
};

}  // namespace squall
