// The sampled modal deformation (mesh/grid_motion.hpp block_deformation_samples, built by
// modal_deformation.hpp modal_field) against the mode shapes evaluated directly at every
// node and face centre, here, with the wall distance, the decay, the modal sum and the
// pitch and plunge of the deformed grid written out again; and the per-point path (the
// motion's position and velocity functions) against the samples, bit for bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/modal_deformation.hpp"

using namespace squall;

namespace {

template <int Dim>
generated_grid<Dim> plate_grid() {
  biconvex_spec sp;
  sp.thickness = 0.0;  // a flat plate: its wall nodes are the nodes on y = 0, 0 <= x <= 1
  sp.n_upstream = 4;
  sp.n_chord = 8;
  sp.n_downstream = 4;
  sp.n_normal = 6;
  if constexpr (Dim == 2) {
    return biconvex_hgrid(sp);
  } else {
    return extrude(biconvex_hgrid(sp), 3, 0.5);
  }
}

// three modes: every component varies; one component zero everywhere; one mode with a zero
// amplitude (skipped by the sum)
template <int Dim>
std::vector<mode_shape<Dim>> shapes() {
  using v = svec<double, Dim>;
  std::vector<mode_shape<Dim>> s;
  s.push_back([](const v& x) {
    v u;
    for (int c = 0; c < Dim; ++c) u[c] = 0.1 * (c + 1) * x[0] * x[0] + 0.05 * x[Dim - 1];
    return u;
  });
  s.push_back([](const v& x) {
    v u{};
    u[Dim - 1] = std::sin(x[0]) + 0.2 * x[1];
    return u;
  });
  s.push_back([](const v& x) {
    v u{};
    u[0] = x[1];
    return u;
  });
  return s;
}

template <int Dim, class T>
struct run {
  static constexpr double L = 1.5, R = 0.8, w_pitch = 0.7;
  generated_grid<Dim> g = plate_grid<Dim>();
  std::vector<block<Dim, T>> blocks;
  // plunge, pitch, then the three elastic amplitudes (the last zero); rates likewise
  std::vector<T> q{0.01, 0.05, 0.02, -0.015, 0.0}, qdot{0.003, 0.02, -0.004, 0.001, 0.002};
  svec<double, Dim> centre{}, up{};

  explicit run(double step) {
    if constexpr (!std::is_same_v<T, double>) q[2] += T(0.0, step);  // a complex step in the first elastic amplitude
    centre[0] = 0.25;
    up[0] = -std::sin(0.1);
    up[Dim - 1] = std::cos(0.1);
    for (const auto& B : g.blocks) {
      block<Dim, T> b({B.n(0), B.n(1), Dim == 3 ? B.n(2) : 1}, B.name());
      for (std::size_t p = 0; p < B.n_nodes(); ++p)
        for (int c = 0; c < Dim; ++c) b.coords(c)[p] = T(B.coords(c)[p]);
      blocks.push_back(std::move(b));
    }
  }

  node_motion<Dim, T> motion() const {
    const auto dist = std::make_shared<const wall_distance<Dim>>(g.blocks, g.patches);
    rigid_motion<Dim, T> m;
    m.centre = broadcast<T>(centre);
    m.direction = broadcast<T>(up);
    const run* self = this;
    m.stroke = [self](double) { return self->q[0] * T(L); };
    m.stroke_rate = [self](double) { return self->qdot[0]; };
    m.angle = [self](double) { return self->q[1]; };
    m.angle_rate = [self](double) { return self->qdot[1] * T(w_pitch); };
    auto d = modal_field<Dim, T>(shapes<Dim>(), dist, R, T(L), 2, [self]() -> const auto& { return self->q; },
                                 [self]() -> const auto& { return self->qdot; });
    return node_motion<Dim, T>(std::move(d), std::move(m));
  }

  // ---- the same motion written out again, from the shapes themselves ----
  double distance(const svec<double, Dim>& x) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& B : g.blocks)
      for (std::size_t p = 0; p < B.n_nodes(); ++p) {
        const double xw = B.coords(0)[p], yw = B.coords(1)[p];
        if (yw != 0.0 || xw < 0.0 || xw > 1.0) continue;
        double s = 0.0;
        for (int c = 0; c < Dim; ++c) s += (x[c] - B.coords(c)[p]) * (x[c] - B.coords(c)[p]);
        best = std::min(best, s);
      }
    return std::sqrt(best);
  }
  // w sum a_k phi_k with a the elastic entries of q or qdot
  svec<T, Dim> elastic(const svec<double, Dim>& x, const std::vector<T>& a) const {
    const double s = distance(x) / R;
    const double w = s < 1.0 ? 1.0 - 3.0 * s * s + 2.0 * s * s * s : 0.0;
    svec<T, Dim> u{};
    const auto phi = shapes<Dim>();
    for (std::size_t k = 0; k < phi.size(); ++k) {
      const auto p = phi[k](x);
      for (int c = 0; c < Dim; ++c) u[c] += a[2 + k] * T(w * p[c]);
    }
    return u;
  }
  svec<T, Dim> turn(const svec<T, Dim>& r) const {
    using std::cos, std::sin;
    auto o = r;
    o[0] = cos(q[1]) * r[0] + sin(q[1]) * r[Dim - 1];
    o[Dim - 1] = cos(q[1]) * r[Dim - 1] - sin(q[1]) * r[0];
    return o;
  }
  svec<T, Dim> expected_position(const svec<double, Dim>& x0) const {
    const auto d = elastic(x0, q);
    svec<T, Dim> r;
    for (int c = 0; c < Dim; ++c) r[c] = T(x0[c]) + T(L) * d[c] - T(centre[c]);
    const auto o = turn(r);
    svec<T, Dim> x;
    for (int c = 0; c < Dim; ++c) x[c] = T(centre[c]) + o[c] + q[0] * T(L) * T(up[c]);
    return x;
  }
  svec<T, Dim> expected_velocity(const svec<double, Dim>& x0) const {
    using std::cos, std::sin;
    const auto d = elastic(x0, q);
    svec<T, Dim> r;
    for (int c = 0; c < Dim; ++c) r[c] = T(x0[c]) + T(L) * d[c] - T(centre[c]);
    auto v = turn(elastic(x0, qdot));
    // theta' dR/dtheta r
    const T w = qdot[1] * T(w_pitch), th = q[1];
    v[0] += w * (-sin(th) * r[0] + cos(th) * r[Dim - 1]);
    v[Dim - 1] += w * (-sin(th) * r[Dim - 1] - cos(th) * r[0]);
    for (int c = 0; c < Dim; ++c) v[c] += qdot[0] * T(up[c]);
    return v;
  }
};

template <int Dim>
void check_against_shapes() {
  using T = double;
  run<Dim, T> r(0.0);
  const auto m = r.motion();
  const auto at = m.at(0.0);
  double err_x = 0.0, err_v = 0.0, err_px = 0.0, err_pv = 0.0;
  std::size_t moved = 0, still = 0;
  for (const auto& B : r.blocks) {
    const block_deformation_samples<Dim> S(*m.deformation, B);
    const int nk = Dim == 3 ? B.n(2) : 0;
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= B.n(1); ++j)
        for (int i = 0; i <= B.n(0); ++i) {
          const auto x0 = B.node(i, j, k);
          const auto x = at.position(x0, S.nodes, B.node_idx(i, j, k));
          const auto v = at.velocity(x0, S.nodes, B.node_idx(i, j, k));
          const auto xe = r.expected_position(x0), ve = r.expected_velocity(x0);
          for (int c = 0; c < Dim; ++c) {
            err_x = std::max(err_x, std::fabs(x[c] - xe[c]));
            err_v = std::max(err_v, std::fabs(v[c] - ve[c]));
          }
          // the per-point path (sampling at x0 alone): the samples' arithmetic, compiled
          // elsewhere (the compiler may contract a product and a sum there and not here)
          const auto xp = m.position(x0, 0.0), vp = m.velocity(x0, 0.0);
          for (int c = 0; c < Dim; ++c) {
            err_px = std::max(err_px, std::fabs(x[c] - xp[c]));
            err_pv = std::max(err_pv, std::fabs(v[c] - vp[c]));
          }
          (S.nodes.weight(B.node_idx(i, j, k)) > 0.0 ? moved : still) += 1;
        }
    for (int d = 0; d < Dim; ++d) {
      const int ie = B.n(0) + (d == 0), je = B.n(1) + (d == 1), ke = Dim == 3 ? B.n(2) + (d == 2) : 1;
      REQUIRE(S.faces[std::size_t(d)].size() == std::size_t(ie) * je * ke);
      for (int k = 0; k < ke; ++k)
        for (int j = 0; j < je; ++j)
          for (int i = 0; i < ie; ++i) {
            const auto x0 = B.face_centre(d, i, j, k);
            const auto v = at.velocity(x0, S.faces[std::size_t(d)], face_number(B, d, i, j, k));
            const auto ve = r.expected_velocity(x0);
            const auto vp = m.velocity(x0, 0.0);
            for (int c = 0; c < Dim; ++c) {
              err_v = std::max(err_v, std::fabs(v[c] - ve[c]));
              err_pv = std::max(err_pv, std::fabs(v[c] - vp[c]));
            }
          }
    }
    // move_block with the samples and without (it samples the block itself): the same nodes
    block<Dim, T> a = B, b = B;
    move_block(B, m, 0.0, a, &S.nodes);
    move_block(B, m, 0.0, b);
    for (int c = 0; c < Dim; ++c) CHECK(a.coords(c) == b.coords(c));
  }
  MESSAGE(Dim << "D: " << moved << " nodes within the decay radius, " << still << " beyond; largest differences from "
              << "the shapes evaluated here: position " << err_x << ", velocity " << err_v
              << "; from the per-point path: " << err_px << ", " << err_pv);
  CHECK(moved > 50);
  CHECK(still > 50);
  CHECK(err_x < 1e-15);
  CHECK(err_v < 1e-15);
  CHECK(err_px < 1e-15);
  CHECK(err_pv < 1e-15);
}

}  // namespace

TEST_CASE("modal deformation samples: positions and velocities of every node and face centre are the mode shapes' (2D)") {
  check_against_shapes<2>();
}

TEST_CASE("modal deformation samples: positions and velocities of every node and face centre are the mode shapes' (3D)") {
  check_against_shapes<3>();
}

TEST_CASE("modal deformation samples in complex arithmetic: real parts are the double motion's, Im / h its derivative") {
  constexpr int Dim = 3;
  using C = std::complex<double>;
  const double h = 1e-30;
  run<Dim, double> rd(0.0);
  run<Dim, C> rc(h);
  const auto md = rd.motion();
  const auto mc = rc.motion();
  const auto ad = md.at(0.0);
  const auto ac = mc.at(0.0);
  double err_re = 0.0, err_im = 0.0;
  for (std::size_t b = 0; b < rd.blocks.size(); ++b) {
    const auto& B = rd.blocks[b];
    const block_deformation_samples<Dim> Sd(*md.deformation, B), Sc(*mc.deformation, rc.blocks[b]);
    for (int k = 0; k <= B.n(2); ++k)
      for (int j = 0; j <= B.n(1); ++j)
        for (int i = 0; i <= B.n(0); ++i) {
          const std::size_t p = B.node_idx(i, j, k);
          const auto x = ad.position(B.node(i, j, k), Sd.nodes, p);
          const auto z = ac.position(rc.blocks[b].node(i, j, k), Sc.nodes, p);
          // d x / d q_e1 = R(theta) L w phi_1: the rotation of the first mode's displacement
          svec<C, Dim> e1{};
          const auto phi = shapes<Dim>()[0](B.node(i, j, k));
          const double s = rd.distance(B.node(i, j, k)) / run<Dim, double>::R;
          const double w = s < 1.0 ? 1.0 - 3.0 * s * s + 2.0 * s * s * s : 0.0;
          for (int c = 0; c < Dim; ++c) e1[c] = C(run<Dim, double>::L * w * phi[c]);
          const auto de = rc.turn(e1);
          for (int c = 0; c < Dim; ++c) {
            err_re = std::max(err_re, std::fabs(z[c].real() - x[c]));
            err_im = std::max(err_im, std::fabs(z[c].imag() / h - de[c].real()));
          }
        }
  }
  MESSAGE("complex step: real parts within " << err_re << " of the double motion, Im / h within " << err_im
                                             << " of R L w phi_1");
  CHECK(err_re < 1e-15);
  CHECK(err_im < 1e-14);
}

TEST_CASE("wall distance: the k-d tree's nearest wall node is the scan's, to the bit") {
  biconvex_spec sp;
  sp.thickness = 0.06;  // a curved wall
  const auto g = extrude(biconvex_hgrid(sp), 5, 0.8);
  const wall_distance<3> dist(g.blocks, g.patches);
  // the wall nodes, each once, by a scan of the lower block's jmax and the upper's jmin
  std::vector<svec<double, 3>> wall;
  for (const auto& p : g.patches) {
    if (p.type != bc_type::wall) continue;
    const auto& B = g.blocks[std::size_t(p.block)];
    const int j = p.face.side == 0 ? 0 : B.n(1);
    for (int k = 0; k <= B.n(2); ++k)
      for (int i = p.cells[0][0]; i <= p.cells[0][1] + 1; ++i) wall.push_back(B.node(i, j, k));
  }
  std::sort(wall.begin(), wall.end());
  wall.erase(std::unique(wall.begin(), wall.end()), wall.end());
  CHECK(dist.size() == wall.size());
  auto scan = [&](const svec<double, 3>& x) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : wall) {
      double s = 0.0;
      for (int c = 0; c < 3; ++c) s += (x[c] - w[c]) * (x[c] - w[c]);
      best = s < best ? s : best;
    }
    return std::sqrt(best);
  };
  // every grid node, and points on a lattice through and beyond the domain
  std::size_t n = 0, differ = 0;
  for (const auto& B : g.blocks)
    for (std::size_t p = 0; p < B.n_nodes(); ++p, ++n) {
      const svec<double, 3> x{B.coords(0)[p], B.coords(1)[p], B.coords(2)[p]};
      differ += dist(x) != scan(x);
    }
  for (int a = 0; a < 13; ++a)
    for (int b = 0; b < 11; ++b)
      for (int c = 0; c < 7; ++c, ++n) {
        const svec<double, 3> x{-1.5 + 0.29 * a, -2.5 + 0.47 * b, -0.3 + 0.23 * c};
        differ += dist(x) != scan(x);
      }
  MESSAGE(wall.size() << " wall nodes, " << n << " points, " << differ << " distances differ from the scan");
  CHECK(differ == 0);
  for (const auto& w : wall) CHECK(dist(w) == 0.0);
}
