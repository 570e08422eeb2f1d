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

#include <cmath>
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

/// \brief Distance from the wall nodes of the undisplaced grid (brute force: asked once
/// per reference point, when the solver samples the deformation, grid_motion.hpp).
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
  }

  /// \brief Distance of x from the nearest wall node.
  double operator()(const svec<double, Dim>& x) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : m_points) {
      double s = 0.0;
      for (int c = 0; c < Dim; ++c) s += (x[c] - w[c]) * (x[c] - w[c]);
      best = s < best ? s : best;
    }
    return std::sqrt(best);
  }

 private:
  std::vector<svec<double, Dim>> m_points;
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
