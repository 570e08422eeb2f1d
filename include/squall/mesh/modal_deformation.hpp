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
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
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

/// \brief A reference point's real part: mode shapes and the wall distance are real
/// functions of the undisplaced grid (a complex-step run's undisplaced nodes carry no
/// imaginary part; the step rides on the modal state).
template <int Dim, class T>
svec<double, Dim> real_point(const svec<T, Dim>& x) {
  if constexpr (std::is_same_v<T, double>) {
    return x;
  } else {
    svec<double, Dim> r;
    for (int c = 0; c < Dim; ++c) r[c] = real_part(x[c]);
    return r;
  }
}

namespace detail {
/// \brief A point's exact bits as a hash key (the caches below: the same node or face
/// centre is asked for at every grid update).
template <int Dim>
std::array<std::uint64_t, Dim> point_key(const svec<double, Dim>& x) {
  std::array<std::uint64_t, Dim> k;
  for (int c = 0; c < Dim; ++c) std::memcpy(&k[std::size_t(c)], &x[c], sizeof(double));
  return k;
}
template <int Dim>
struct point_key_hash {
  std::size_t operator()(const std::array<std::uint64_t, Dim>& k) const {
    std::size_t h = 0;
    for (auto v : k) h = h * 0x9E3779B97F4A7C15ull + (v ^ (v >> 29));
    return h;
  }
};
}  // namespace detail

/// \brief Distance from the wall nodes of the undisplaced grid (brute force, cached per
/// point: the solver asks for the same nodes and face centres at every update).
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
    const auto k = key(x);
    {
      const std::lock_guard<std::mutex> g(m_lock);  // blocks move on several threads
      if (const auto it = m_cache.find(k); it != m_cache.end()) return it->second;
    }
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : m_points) {
      double s = 0.0;
      for (int c = 0; c < Dim; ++c) s += (x[c] - w[c]) * (x[c] - w[c]);
      best = s < best ? s : best;
    }
    const double d = std::sqrt(best);
    const std::lock_guard<std::mutex> g(m_lock);
    m_cache.emplace(k, d);
    return d;
  }

 private:
  using key_hash = detail::point_key_hash<Dim>;
  static std::array<std::uint64_t, Dim> key(const svec<double, Dim>& x) { return detail::point_key<Dim>(x); }
  std::vector<svec<double, Dim>> m_points;
  mutable std::unordered_map<std::array<std::uint64_t, Dim>, double, key_hash> m_cache;
  mutable std::mutex m_lock;
};

/// \brief The mode shapes, their values cached per reference point: the grid moves
/// through the same nodes and face centres at every update (every subiteration of a
/// coupled step), and evaluating a plate mode there (its span and chord functions) cost
/// far more than the flow; the cache returns the same doubles, so the motion is bit for
/// bit what evaluating the shapes gives. Safe on several threads (blocks move
/// concurrently): readers share the lock, a miss takes it alone.
template <int Dim>
class cached_mode_shapes {
 public:
  explicit cached_mode_shapes(std::vector<mode_shape<Dim>> shapes) : m_shapes(std::move(shapes)) {}
  std::size_t size() const { return m_shapes.size(); }
  bool empty() const { return m_shapes.empty(); }
  /// \brief u_i(x0) for every mode i, Dim values each (valid while this object lives).
  const double* at(const svec<double, Dim>& x0) const {
    const auto k = key(x0);
    {
      const std::shared_lock<std::shared_mutex> g(m_lock);
      if (const auto it = m_cache.find(k); it != m_cache.end()) return it->second.data();
    }
    std::vector<double> v(m_shapes.size() * std::size_t(Dim));
    for (std::size_t i = 0; i < m_shapes.size(); ++i) {
      const auto u = m_shapes[i](x0);
      for (int c = 0; c < Dim; ++c) v[i * std::size_t(Dim) + std::size_t(c)] = u[c];
    }
    const std::unique_lock<std::shared_mutex> g(m_lock);
    return m_cache.emplace(k, std::move(v)).first->second.data();  // node-based: stays put
  }

 private:
  using key_hash = detail::point_key_hash<Dim>;
  static std::array<std::uint64_t, Dim> key(const svec<double, Dim>& x) { return detail::point_key<Dim>(x); }
  std::vector<mode_shape<Dim>> m_shapes;
  mutable std::unordered_map<std::array<std::uint64_t, Dim>, std::vector<double>, key_hash> m_cache;
  mutable std::shared_mutex m_lock;
};

/// \brief sum_i a_i u_i(x0) f(dist / R) in the scalar T of the modal state, a_i the
/// entries first .. first + n of `a` (q or q'); T = double is the plain sum.
template <int Dim, class T, class Coordinates>
svec<T, Dim> modal_sum(const Coordinates& a, std::size_t first, const cached_mode_shapes<Dim>& shapes,
                       const wall_distance<Dim>& distance, double decay_radius, const svec<double, Dim>& x0) {
  svec<T, Dim> u{};
  const double f = modal_decay(distance(x0) / decay_radius);
  if (f == 0.0) return u;
  const double* values = nullptr;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const T& ai = a[first + i];
    if (ai != T(0.0)) {
      if (!values) values = shapes.at(x0);
      svec<double, Dim> ui;
      for (int c = 0; c < Dim; ++c) ui[c] = values[i * std::size_t(Dim) + std::size_t(c)];
      u += ai * broadcast<T>(ui);
    }
  }
  return T(f) * u;
}

/// \brief The node motion of modal coordinates q(t), q'(t) read from `state` (shared with
/// the integrator): dx = L f(d / R) sum q_i u_i, velocity f(d / R) sum q_i' u_i.
/// State is any type with q and qdot indexable by mode; the motion's scalar is theirs
/// (std::complex<double> for a complex-step run).
template <int Dim, class State>
auto modal_motion(std::shared_ptr<const State> state, std::vector<mode_shape<Dim>> modes,
                  std::shared_ptr<const wall_distance<Dim>> distance, double decay_radius, double L) {
  using T = std::remove_cvref_t<decltype(state->q[0])>;
  using point = svec<T, Dim>;
  if (!(decay_radius > 0.0)) throw std::invalid_argument("modal_motion: the decay radius must be > 0");
  auto shapes = std::make_shared<const cached_mode_shapes<Dim>>(std::move(modes));
  auto sum = [state, shapes, distance, decay_radius](const point& x, bool rates) {
    return modal_sum<Dim, T>(rates ? state->qdot : state->q, 0, *shapes, *distance, decay_radius, real_point<Dim>(x));
  };
  return node_motion<Dim, T>([sum, L](const point& x, double) { return x + T(L) * sum(x, false); },
                             [sum](const point& x, double) { return sum(x, true); });
}

}  // namespace squall
