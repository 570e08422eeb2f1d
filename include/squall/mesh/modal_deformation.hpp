#pragma once
/// \file
/// \brief Grid deformation by elastic modes (Eq. 4, w = sum phi_i q_i): every node moves by
///   dx(x0) = L f(d(x0) / R) sum_i q_i u_i(x0),
/// u_i the mode's displacement per unit q_i (reference lengths, a vector: the plate
/// model's phi_i(x, y) e_up, or any field), d the node's distance from the wall on the
/// undisplaced grid, R the decay radius and f(s) = 1 - 3 s^2 + 2 s^3 (s < 1, else 0) a
/// C1 decay from 1 on the wall to 0 at R: the wall follows the modes exactly, the far
/// field stays put, and the displacement gradient is at most 1.5 max|dx| / R, so cells
/// stay valid while the deflection is small against R (block::compute_metrics throws
/// std::domain_error naming block and cell when one folds).
/// Node velocities are the same sum with q_i' (V_inf units). The mode shapes are
/// evaluated at the node itself (a Kirchhoff plate moves through its thickness as one),
/// so shapes must be defined off the wall too (the plate model extrapolates).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/mesh/block.hpp"
#include "squall/mesh/grid_motion.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/boundary_conditions.hpp"

namespace squall {

/// \brief Displacement per unit modal coordinate at a reference point (grid units in,
/// reference lengths out).
template <int Dim>
using mode_shape = std::function<svec<double, Dim>(const svec<double, Dim>&)>;

/// \brief The decay f(s) = 1 - 3 s^2 + 2 s^3 on [0, 1], 0 beyond.
inline double modal_decay(double s) { return s >= 1.0 ? 0.0 : 1.0 - s * s * (3.0 - 2.0 * s); }

/// \brief Distance from the wall nodes of the undisplaced grid: asked once per reference
/// point, when the solver samples the deformation (grid_motion.hpp), and exact: the
/// nearest node's distance, found in a k-d tree (Friedman, Bentley & Finkel 1977) over
/// the distinct wall nodes instead of a scan of them all (the scan was most of a flexible
/// SST run's set-up). A subtree is skipped only when the squared distance to its
/// splitting plane already exceeds the best one: every node in it is at least that far
/// in the rounded arithmetic too (rounding is monotonic), so the minimum, and the
/// distance returned, are the scan's to the bit.
template <int Dim>
class wall_distance {
 public:
  /// \brief The wall nodes of `blocks` (their real parts: a complex-step run's
  /// undisplaced grid is real).
  template <class Real>
  wall_distance(const std::vector<block<Dim, Real>>& blocks, const std::vector<bc_patch>& patches) {
    for (const auto& p : patches) {
      if (p.type != bc_type::wall) continue;
      const auto& B = blocks.at(std::size_t(p.block));
      const auto t = tangential_dirs(p.face.dir);
      for_each_patch_cell(B, p, [&](const std::array<int, 3>&, const std::array<int, 3>& fc) {
        for (int b = 0; b <= (Dim == 3 ? 1 : 0); ++b)
          for (int a = 0; a <= 1; ++a) {
            auto n = fc;
            n[t[0]] += a;
            n[t[1]] += b;
            m_points.push_back(real_point<Dim>(B.node(n[0], n[1], n[2])));
          }
      });
    }
    if (m_points.empty()) throw std::invalid_argument("wall_distance: the grid has no wall patch");
    // a node shared by n wall faces was listed n times
    std::sort(m_points.begin(), m_points.end());
    m_points.erase(std::unique(m_points.begin(), m_points.end()), m_points.end());
    m_axis.assign(m_points.size(), 0);
    build(0, m_points.size());
  }

  /// \brief Distance of x from the nearest wall node.
  double operator()(const svec<double, Dim>& x) const {
    double best = std::numeric_limits<double>::infinity();
    nearest(x, 0, m_points.size(), best);
    return std::sqrt(best);
  }

  /// \brief The distinct wall nodes.
  std::size_t size() const { return m_points.size(); }

 private:
  static constexpr std::size_t leaf = 8;

  static double distance2(const svec<double, Dim>& x, const svec<double, Dim>& w) {
    double s = 0.0;
    for (int c = 0; c < Dim; ++c) s += (x[c] - w[c]) * (x[c] - w[c]);
    return s;
  }

  // points [lo, hi): the median along the widest axis at mid = (lo + hi) / 2, the points
  // before it not above it and those after not below (std::nth_element), m_axis[mid] the axis
  void build(std::size_t lo, std::size_t hi) {
    if (hi - lo <= leaf) return;
    svec<double, Dim> a = m_points[lo], b = m_points[lo];
    for (std::size_t p = lo; p < hi; ++p)
      for (int c = 0; c < Dim; ++c) {
        a[c] = std::min(a[c], m_points[p][c]);
        b[c] = std::max(b[c], m_points[p][c]);
      }
    int axis = 0;
    for (int c = 1; c < Dim; ++c)
      if (b[c] - a[c] > b[axis] - a[axis]) axis = c;
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(m_points.begin() + std::ptrdiff_t(lo), m_points.begin() + std::ptrdiff_t(mid),
                     m_points.begin() + std::ptrdiff_t(hi),
                     [axis](const svec<double, Dim>& p, const svec<double, Dim>& q) { return p[axis] < q[axis]; });
    m_axis[mid] = axis;
    build(lo, mid);
    build(mid + 1, hi);
  }

  void nearest(const svec<double, Dim>& x, std::size_t lo, std::size_t hi, double& best) const {
    if (hi - lo <= leaf) {
      for (std::size_t p = lo; p < hi; ++p) {
        const double s = distance2(x, m_points[p]);
        best = s < best ? s : best;
      }
      return;
    }
    const std::size_t mid = lo + (hi - lo) / 2;
    const int axis = m_axis[mid];
    const double s = distance2(x, m_points[mid]);
    best = s < best ? s : best;
    const double off = x[axis] - m_points[mid][axis];  // to the splitting plane
    const bool below = off < 0.0;
    nearest(x, below ? lo : mid + 1, below ? mid : hi, best);
    if (off * off <= best) nearest(x, below ? mid + 1 : lo, below ? hi : mid, best);
  }

  std::vector<svec<double, Dim>> m_points;  ///< distinct, in k-d tree order
  std::vector<int> m_axis;                  ///< splitting axis, at each subtree's median
};

/// \brief Eq. 4's deformation as a field_deformation (grid_motion.hpp): fields u_i (the
/// mode shapes), weight f(d(x0) / R), amplitudes entries first + i of q() and rates of
/// qdot() (functions returning the live modal state's vectors), length L. The shapes are
/// evaluated only where the weight is not zero.
template <int Dim, class T, class Q, class Qdot>
std::shared_ptr<const field_deformation<Dim, T>> modal_field(std::vector<mode_shape<Dim>> shapes,
                                                             std::shared_ptr<const wall_distance<Dim>> distance,
                                                             double decay_radius, const T& L, std::size_t first, Q q,
                                                             Qdot qdot) {
  if (!(decay_radius > 0.0)) throw std::invalid_argument("modal_field: the decay radius must be > 0");
  if (!shapes.empty() && !distance) throw std::invalid_argument("modal_field: no wall distance");
  field_deformation<Dim, T> d;
  d.fields = shapes.size();
  d.length = L;
  d.sample = [shapes = std::move(shapes), distance, decay_radius](const svec<double, Dim>& x0, double* phi) {
    const double f = modal_decay((*distance)(x0) / decay_radius);
    if (f == 0.0) return f;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const auto u = shapes[i](x0);
      for (int c = 0; c < Dim; ++c) phi[i * std::size_t(Dim) + std::size_t(c)] = u[c];
    }
    return f;
  };
  d.amplitude = [q, first](std::size_t k, double) { return T(q()[first + k]); };
  d.rate = [qdot, first](std::size_t k, double) { return T(qdot()[first + k]); };
  return std::make_shared<const field_deformation<Dim, T>>(std::move(d));
}

/// \brief The node motion of modal coordinates q(t), q'(t) read from `state` (shared with
/// the integrator): dx = L f(d / R) sum q_i u_i, velocity f(d / R) sum q_i' u_i.
/// State is any type with q and qdot indexable by mode; the motion's scalar is theirs
/// (std::complex<double> for a complex-step run).
template <int Dim, class State>
auto modal_motion(std::shared_ptr<const State> state, std::vector<mode_shape<Dim>> modes,
                  std::shared_ptr<const wall_distance<Dim>> distance, double decay_radius, double L) {
  using T = std::remove_cvref_t<decltype(state->q[0])>;
  if (!(decay_radius > 0.0)) throw std::invalid_argument("modal_motion: the decay radius must be > 0");
  return node_motion<Dim, T>(modal_field<Dim, T>(
      std::move(modes), std::move(distance), decay_radius, T(L), 0, [state]() -> const auto& { return state->q; },
      [state]() -> const auto& { return state->qdot; }));
}

}  // namespace squall
