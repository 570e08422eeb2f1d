#pragma once
/// \file
/// \brief Prescribed rigid motions of a grid (harmonic plunge, harmonic pitch about a
/// point, and their sum): node positions and node velocities at a time, from the
/// reference (undisplaced) nodes. Translation moves the grid without changing its
/// metrics; rotation turns the face vectors too.

#include <cmath>
#include <functional>
#include <optional>

#include "squall/core/small_vector.hpp"
#include "squall/mesh/block.hpp"

namespace squall {

/// \brief Rigid motion x(t) = c + R(theta(t)) (x0 - c) + h(t): a nose-up rotation by
/// theta in the plane of symmetry (x-z; 2D x-y) about the centre c, plus a translation h.
///
/// T is the scalar of the node positions (the solver's storage scalar): with
/// std::complex<double> the state the motion follows (a coupled plunge) may carry a
/// complex step, and the nodes, metrics and face speeds then carry its derivative.
template <int Dim, class T = double>
struct rigid_motion {
  using point = svec<T, Dim>;
  point centre{};
  std::function<point(double)> translation;       ///< h(t)
  std::function<point(double)> translation_rate;  ///< h'(t)
  std::function<T(double)> angle;                 ///< theta(t), rad, nose up
  std::function<T(double)> angle_rate;            ///< theta'(t)

  /// \brief Nose-up rotation by theta (x aft, "up" the last axis): points ahead of the
  /// centre rise, x' = x cos theta + z sin theta, z' = z cos theta - x sin theta, which
  /// raises the angle of attack by theta.
  static point rotate(const point& r, const T& theta) {
    using std::cos, std::sin;
    return rotate(r, cos(theta), sin(theta));
  }
  /// \brief The same rotation by its cosine c and sine s.
  static point rotate(const point& r, const T& c, const T& s) {
    point o = r;
    const int up = Dim - 1;
    o[0] = r[0] * c + r[up] * s;
    o[up] = r[up] * c - r[0] * s;
    return o;
  }

  /// \brief The motion at one time: its angle's cosine and sine, rate, translation and
  /// translation rate evaluated once, for the positions and velocities of every node
  /// and face of a grid at that time (per point they cost a cosine and a sine each).
  struct frame {
    point centre{}, h{}, h_rate{};
    bool rotates = false, spins = false, translates = false, drifts = false;
    T c = T(1.0), s = T(0.0), w = T(0.0);

    point position(const point& x0) const {
      point x = x0;
      if (rotates) x = centre + rotate(x0 - centre, c, s);
      if (translates) x += h;
      return x;
    }
    point velocity(const point& x0) const {
      point v{};
      if (spins) {
        // d/dt R(theta) r = theta' R'(theta) r, R' the derivative of the rotation
        const auto r = x0 - centre;
        const int up = Dim - 1;
        v[0] = w * (-r[0] * s + r[up] * c);
        v[up] = w * (-r[up] * s - r[0] * c);
      }
      if (drifts) v += h_rate;
      return v;
    }
  };

  /// \brief The motion's frame at time t (see frame).
  frame at(double t) const {
    frame f;
    f.centre = centre;
    if (angle) {
      using std::cos, std::sin;
      const T th = angle(t);
      f.rotates = true;
      f.c = cos(th);
      f.s = sin(th);
      if (angle_rate) {
        f.spins = true;
        f.w = angle_rate(t);
      }
    }
    if (translation) {
      f.translates = true;
      f.h = translation(t);
    }
    if (translation_rate) {
      f.drifts = true;
      f.h_rate = translation_rate(t);
    }
    return f;
  }

  /// \brief Position of the reference point x0 at time t.
  point position(const point& x0, double t) const { return at(t).position(x0); }

  /// \brief Velocity of the reference point x0 at time t.
  point velocity(const point& x0, double t) const { return at(t).velocity(x0); }
};

/// \brief Harmonic plunge h(t) = amplitude sin(omega t) along the unit direction e.
template <int Dim>
rigid_motion<Dim> harmonic_plunge(double amplitude, double omega, const svec<double, Dim>& e) {
  rigid_motion<Dim> m;
  m.translation = [=](double t) { return (amplitude * std::sin(omega * t)) * e; };
  m.translation_rate = [=](double t) { return (amplitude * omega * std::cos(omega * t)) * e; };
  return m;
}

/// \brief Harmonic pitch theta(t) = mean + amplitude sin(omega t) about the centre.
template <int Dim>
rigid_motion<Dim> harmonic_pitch(double mean, double amplitude, double omega, const svec<double, Dim>& centre) {
  rigid_motion<Dim> m;
  m.centre = centre;
  m.angle = [=](double t) { return mean + amplitude * std::sin(omega * t); };
  m.angle_rate = [=](double t) { return amplitude * omega * std::cos(omega * t); };
  return m;
}

/// \brief Any prescribed motion of the nodes, rigid or deforming: position and velocity
/// of the node whose reference position is x0, at time t (T as in rigid_motion).
template <int Dim, class T = double>
struct node_motion {
  using point = svec<T, Dim>;
  std::function<point(const point&, double)> position;
  std::function<point(const point&, double)> velocity;
  /// \brief Set when built from a rigid motion: at() then evaluates it once per time.
  std::optional<rigid_motion<Dim, T>> rigid;

  node_motion() = default;
  node_motion(std::function<point(const point&, double)> p, std::function<point(const point&, double)> v)
      : position(std::move(p)), velocity(std::move(v)) {}
  /// \brief A rigid motion as a node motion.
  node_motion(const rigid_motion<Dim, T>& m)  // NOLINT: implicit by design
      : position([m](const point& x, double t) { return m.position(x, t); }),
        velocity([m](const point& x, double t) { return m.velocity(x, t); }),
        rigid(m) {}

  /// \brief The motion at time t, for many points: a rigid motion's frame (one cosine
  /// and sine for the whole grid), else the two functions at t. Same values as
  /// position(x0, t) and velocity(x0, t), bit for bit.
  struct at_time {
    const node_motion* m;
    double t;
    std::optional<typename rigid_motion<Dim, T>::frame> f;
    point position(const point& x0) const { return f ? f->position(x0) : m->position(x0, t); }
    point velocity(const point& x0) const { return f ? f->velocity(x0) : m->velocity(x0, t); }
  };
  at_time at(double t) const {
    at_time a{this, t, std::nullopt};
    if (rigid) a.f = rigid->at(t);
    return a;
  }
};

/// \brief Move block B's nodes to the motion's position at t from the reference block's
/// nodes, and recompute its metrics.
template <int Dim, class T>
void move_block(const block<Dim, T>& reference, const node_motion<Dim, T>& m, double t, block<Dim, T>& B) {
  const int nk = Dim == 3 ? B.n(2) : 0;
  const auto at = m.at(t);
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= B.n(1); ++j)
      for (int i = 0; i <= B.n(0); ++i) B.set_node(i, j, k, at.position(reference.node(i, j, k)));
  B.compute_metrics();
}

}  // namespace squall
