#pragma once
/// \file
/// \brief Prescribed rigid motions of a grid (harmonic plunge, harmonic pitch about a
/// point, and their sum): node positions and node velocities at a time, from the
/// reference (undisplaced) nodes. Translation moves the grid without changing its
/// metrics; rotation turns the face vectors too.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/mesh/block.hpp"

namespace squall {

/// \brief Rigid motion x(t) = c + R(theta(t)) (x0 - c) + h(t): a nose-up rotation by
/// theta in the plane of symmetry (x-z; 2D x-y) about the centre c, plus a translation h,
/// given as a vector h(t) or as a stroke s(t) along a fixed direction e, h = s e (or both).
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
  point direction{};                              ///< e of the stroke
  std::function<T(double)> stroke;                ///< s(t)
  std::function<T(double)> stroke_rate;           ///< s'(t)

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
  /// The stroke is added as x + s e at every point, as the couplings have always written
  /// a plunge (the same rounding as that expression, contracted or not).
  struct frame {
    point centre{}, h{}, h_rate{}, e{};
    bool rotates = false, spins = false, translates = false, drifts = false, strokes = false, stroke_drifts = false;
    T c = T(1.0), s = T(0.0), w = T(0.0), a = T(0.0), a_rate = T(0.0);

    point position(const point& x0) const {
      point x = x0;
      if (rotates) x = centre + rotate(x0 - centre, c, s);
      if (translates) x += h;
      if (strokes) x = x + a * e;
      return x;
    }
    point velocity(const point& x0) const {
      point v{};
      if (spins) v = spin(x0);
      return drift(v);
    }
    /// \brief v plus the translation's velocity.
    point drift(point v) const {
      if (drifts) v += h_rate;
      if (stroke_drifts) v = v + a_rate * e;
      return v;
    }
    /// \brief The rotation's part of the velocity at x0 (zero unless it spins).
    point spin(const point& x0) const {
      point v{};
      // d/dt R(theta) r = theta' R'(theta) r, R' the derivative of the rotation
      const auto r = x0 - centre;
      const int up = Dim - 1;
      v[0] = w * (-r[0] * s + r[up] * c);
      v[up] = w * (-r[up] * s - r[0] * c);
      return v;
    }
    /// \brief A displacement rate of the grid turned with it: R(theta) v (v unchanged
    /// when it does not rotate).
    point turn(const point& v) const { return rotates ? rotate(v, c, s) : v; }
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
    f.e = direction;
    if (stroke) {
      f.strokes = true;
      f.a = stroke(t);
    }
    if (stroke_rate) {
      f.stroke_drifts = true;
      f.a_rate = stroke_rate(t);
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

/// \brief A point's real part (a complex-step run's undisplaced nodes carry no imaginary
/// part; the step rides on the motion's state): fields of the reference grid are real.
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

/// \brief A deformation of the grid by n fields of the reference grid whose amplitudes
/// change in time (Eq. 4's modal sum with the decay from the wall, modal_deformation.hpp):
///   d(x0, t) = L w(x0) sum_k a_k(t) phi_k(x0),   d'(x0, t) = w(x0) sum_k a_k'(t) phi_k(x0),
/// w a scalar weight, phi_k vectors. The fields are functions of the undisplaced grid, so
/// every grid update needs them at the same points: deformation_samples evaluates them
/// once per point, and an update is then a plain loop over the points.
/// T is the scalar of the amplitudes (std::complex<double> for a complex step); the fields
/// are real.
template <int Dim, class T = double>
struct field_deformation {
  std::size_t fields = 0;  ///< n
  /// \brief w(x0); when it is not zero, phi_k(x0)[c] into phi[k Dim + c] (n Dim entries,
  /// zero on entry).
  std::function<double(const svec<double, Dim>&, double*)> sample;
  std::function<T(std::size_t, double)> amplitude;  ///< a_k(t)
  std::function<T(std::size_t, double)> rate;       ///< a_k'(t)
  T length = T(1.0);                                ///< L
};

/// \brief The fields of a field_deformation at a set of reference points, evaluated once:
/// the weight at every point and each field's component over the points as one array
/// (structure of arrays). A component that is zero at every point has no array, and a
/// point of weight 0 has no field values (it does not move).
template <int Dim>
class deformation_samples {
 public:
  deformation_samples() = default;
  /// \brief `d`'s fields at the n real points point(0), ..., point(n - 1).
  template <class T, class Point>
  deformation_samples(const field_deformation<Dim, T>& d, std::size_t n, Point&& point)
      : m_size(n), m_phi(d.fields * std::size_t(Dim)) {
    if (d.fields == 0) return;  // weight 0 everywhere
    m_w.resize(n);
    std::vector<double> phi(m_phi.size());
    for (std::size_t p = 0; p < n; ++p) {
      std::fill(phi.begin(), phi.end(), 0.0);
      m_w[p] = d.sample(point(p), phi.data());
      if (m_w[p] == 0.0) continue;
      for (std::size_t a = 0; a < phi.size(); ++a) {
        if (phi[a] == 0.0) continue;
        if (m_phi[a].empty()) m_phi[a].assign(n, 0.0);
        m_phi[a][p] = phi[a];
      }
    }
  }
  std::size_t size() const { return m_size; }
  /// \brief w at point p.
  double weight(std::size_t p) const { return m_w.empty() ? 0.0 : m_w[p]; }
  /// \brief phi_k(x_p) as a vector.
  svec<double, Dim> field(std::size_t k, std::size_t p) const {
    svec<double, Dim> u;
    for (int c = 0; c < Dim; ++c) {
      const auto& a = m_phi[k * std::size_t(Dim) + std::size_t(c)];
      u[c] = a.empty() ? 0.0 : a[p];
    }
    return u;
  }

 private:
  std::size_t m_size = 0;
  std::vector<double> m_w;                 ///< per point; empty: no fields
  std::vector<std::vector<double>> m_phi;  ///< [k Dim + c][point]; empty: zero everywhere
};

/// \brief Index of face d - 1/2 of cell (i, j, k) among block B's faces of direction d,
/// i fastest (the order of for_each_face).
template <int Dim, class T>
std::size_t face_number(const block<Dim, T>& B, int d, int i, int j, int k) {
  const std::size_t ie = std::size_t(B.n(0) + (d == 0)), je = std::size_t(B.n(1) + (d == 1));
  return std::size_t(i) + ie * (std::size_t(j) + je * std::size_t(k));
}

/// \brief `d`'s fields at block B's nodes (in node_idx order).
template <int Dim, class T>
deformation_samples<Dim> node_samples(const field_deformation<Dim, T>& d, const block<Dim, T>& B) {
  return deformation_samples<Dim>(d, B.n_nodes(), [&](std::size_t p) {
    svec<double, Dim> x;
    for (int c = 0; c < Dim; ++c) x[c] = real_part(B.coords(c)[p]);
    return x;
  });
}

/// \brief `d`'s fields at block B's centres of the faces of direction dir (in face_number
/// order).
template <int Dim, class T>
deformation_samples<Dim> face_samples(const field_deformation<Dim, T>& d, const block<Dim, T>& B, int dir) {
  const std::size_t ie = std::size_t(B.n(0) + (dir == 0)), je = std::size_t(B.n(1) + (dir == 1));
  const std::size_t ke = Dim == 3 ? std::size_t(B.n(2) + (dir == 2)) : 1;
  return deformation_samples<Dim>(d, ie * je * ke, [&](std::size_t p) {
    return real_point<Dim>(B.face_centre(dir, int(p % ie), int(p / ie % je), int(p / (ie * je))));
  });
}

/// \brief A block's samples of a deformation: its reference nodes and face centres.
template <int Dim>
struct block_deformation_samples {
  deformation_samples<Dim> nodes;
  std::array<deformation_samples<Dim>, Dim> faces;  ///< per direction

  block_deformation_samples() = default;
  template <class T>
  block_deformation_samples(const field_deformation<Dim, T>& d, const block<Dim, T>& reference)
      : nodes(node_samples(d, reference)) {
    for (int dir = 0; dir < Dim; ++dir) faces[std::size_t(dir)] = face_samples(d, reference, dir);
  }
};

/// \brief Any prescribed motion of the nodes, rigid or deforming: position and velocity
/// of the node whose reference position is x0, at time t (T as in rigid_motion).
///
/// Three forms: two functions of (x0, t); a rigid motion (its frame evaluated once per
/// time); a field_deformation, then optionally a rigid motion of the deformed grid,
///   x = c + R(theta) (x0 + d - c) + h,   x' = R(theta) d' + theta' R'(theta) (x0 + d - c) + h'
/// (the elastic modes of an airplane that also plunges and pitches).
template <int Dim, class T = double>
struct node_motion {
  using point = svec<T, Dim>;
  std::function<point(const point&, double)> position;
  std::function<point(const point&, double)> velocity;
  /// \brief Set when built from a rigid motion: at() then evaluates it once per time.
  std::optional<rigid_motion<Dim, T>> rigid;
  /// \brief Set for a deforming motion (rigid, when set too, then moves the deformed grid).
  std::shared_ptr<const field_deformation<Dim, T>> deformation;

  node_motion() = default;
  node_motion(std::function<point(const point&, double)> p, std::function<point(const point&, double)> v)
      : position(std::move(p)), velocity(std::move(v)) {}
  /// \brief A rigid motion as a node motion.
  node_motion(const rigid_motion<Dim, T>& m)  // NOLINT: implicit by design
      : position([m](const point& x, double t) { return m.position(x, t); }),
        velocity([m](const point& x, double t) { return m.velocity(x, t); }),
        rigid(m) {}
  /// \brief The deformation d, then the rigid motion r of the deformed grid (when given).
  /// position and velocity evaluate d's fields at the point asked for (for a few
  /// points); a grid update samples them once (block_deformation_samples).
  explicit node_motion(std::shared_ptr<const field_deformation<Dim, T>> d,
                       std::optional<rigid_motion<Dim, T>> r = std::nullopt)
      : rigid(std::move(r)), deformation(std::move(d)) {
    position = [d = deformation, r = rigid](const point& x, double t) { return node_motion(d, r, 0).at(t).position(x); };
    velocity = [d = deformation, r = rigid](const point& x, double t) { return node_motion(d, r, 0).at(t).velocity(x); };
  }

  /// \brief The motion at time t, for many points: a rigid motion's frame (one cosine
  /// and sine for the whole grid) and a deformation's amplitudes, else the two functions
  /// at t. The arithmetic of position(x0, t) and velocity(x0, t), compiled in another
  /// place (with FMA the compiler may contract a product and a sum in one and not in the
  /// other: an ulp; tests/mesh/test_modal_deformation.cpp).
  struct at_time {
    const node_motion* m;
    double t;
    std::optional<typename rigid_motion<Dim, T>::frame> f;
    std::vector<T> a, a_rate;  ///< a deformation's a_k(t), a_k'(t)

    point position(const point& x0) const {
      if (m->deformation) return position(x0, here(x0), 0);
      return f ? f->position(x0) : m->position(x0, t);
    }
    point velocity(const point& x0) const {
      if (m->deformation) return velocity(x0, here(x0), 0);
      return f ? f->velocity(x0) : m->velocity(x0, t);
    }
    /// \brief Position of reference point x0, point p of the deformation's samples s.
    point position(const point& x0, const deformation_samples<Dim>& s, std::size_t p) const {
      const point x = x0 + m->deformation->length * sum(s, p, a);
      return f ? f->position(x) : x;
    }
    /// \brief Velocity of reference point x0, point p of the deformation's samples s.
    point velocity(const point& x0, const deformation_samples<Dim>& s, std::size_t p) const {
      point v = sum(s, p, a_rate);
      if (!f) return v;
      v = f->turn(v);
      if (f->spins) v = v + f->spin(x0 + m->deformation->length * sum(s, p, a));
      return f->drift(v);
    }

   private:
    /// w sum_k b_k phi_k at sample p, b the amplitudes or their rates (zero ones skipped)
    point sum(const deformation_samples<Dim>& s, std::size_t p, const std::vector<T>& b) const {
      point u{};
      const double w = s.weight(p);
      if (w == 0.0) return u;
      for (std::size_t k = 0; k < b.size(); ++k)
        if (b[k] != T(0.0)) u += b[k] * broadcast<T>(s.field(k, p));
      return T(w) * u;
    }
    deformation_samples<Dim> here(const point& x0) const {
      return deformation_samples<Dim>(*m->deformation, 1, [&](std::size_t) { return real_point<Dim>(x0); });
    }
  };
  at_time at(double t) const {
    at_time a{this, t, std::nullopt, {}, {}};
    if (rigid) a.f = rigid->at(t);
    if (deformation) {
      for (std::size_t k = 0; k < deformation->fields; ++k) {
        a.a.push_back(deformation->amplitude(k, t));
        a.a_rate.push_back(deformation->rate(k, t));
      }
    }
    return a;
  }

 private:
  // the deformation and rigid motion alone, for position and velocity's evaluations
  node_motion(std::shared_ptr<const field_deformation<Dim, T>> d, std::optional<rigid_motion<Dim, T>> r, int)
      : rigid(std::move(r)), deformation(std::move(d)) {}
};

/// \brief Move block B's nodes to the motion's position at t from the reference block's
/// nodes, and recompute its metrics. A deforming motion uses `samples` (the reference
/// block's, kept by the caller across updates) or samples the block here.
template <int Dim, class T>
void move_block(const block<Dim, T>& reference, const node_motion<Dim, T>& m, double t, block<Dim, T>& B,
                const deformation_samples<Dim>* samples = nullptr) {
  const int nk = Dim == 3 ? B.n(2) : 0;
  const auto at = m.at(t);
  if (m.deformation) {
    std::optional<deformation_samples<Dim>> own;
    if (!samples) samples = &own.emplace(node_samples(*m.deformation, reference));
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= B.n(1); ++j)
        for (int i = 0; i <= B.n(0); ++i)
          B.set_node(i, j, k, at.position(reference.node(i, j, k), *samples, reference.node_idx(i, j, k)));
  } else {
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= B.n(1); ++j)
        for (int i = 0; i <= B.n(0); ++i) B.set_node(i, j, k, at.position(reference.node(i, j, k)));
  }
  B.compute_metrics();
}

}  // namespace squall
