// Halo exchange under every relative index orientation (issue 3, part 1): a grid of three
// blocks, A = [0,1]^d, B and C stacked beside it (A's imax face is matched partly to B,
// partly to C, and B meets C on a whole face; A, B and C meet along one edge), with
// periodic self-matching (3D: every block along z; 2D: block A along y). One block is
// re-indexed in each right-handed orientation and the residual R(Q) of a non-uniform
// state, and the converged steady solution, must equal the original grid's cell by cell
// after mapping back. Left-handed re-indexings (24 of 48 in 3D, 4 of 8 in 2D) give
// negative volumes, which block::compute_metrics refuses, and two right-handed blocks can
// only meet in a right-handed relative orientation (the map between their index frames
// preserves orientation), so the 24 (3D) and 4 (2D) are every case a valid grid can hold.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "mapped_grid.hpp"
#include "reindex.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;
using test::orientation;

namespace {

template <int Dim>
struct three_blocks {
  std::vector<block<Dim>> blocks;
  std::vector<bc_patch> patches;
  std::vector<periodic_pair<Dim>> periodic;
};

template <int Dim>
three_blocks<Dim> make_grid() {
  constexpr double a = 0.03;
  three_blocks<Dim> g;
  const int nz = 3;
  if constexpr (Dim == 3) {
    g.blocks = {test::mapped_block<3>({4, 4, nz}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, a),
                test::mapped_block<3>({3, 2, nz}, {1.0, 0.0, 0.0}, {1.0, 0.5, 1.0}, a),
                test::mapped_block<3>({3, 2, nz}, {1.0, 0.5, 0.0}, {1.0, 0.5, 1.0}, a)};
    for (int b = 0; b < 3; ++b) g.periodic.push_back({b, {2, 0}, b, {2, 1}, {0.0, 0.0, 1.0}});
    for (int b : {0, 1}) g.patches.push_back({b, {1, 0}, {{{0, -1}, {0, -1}}}, bc_type::wall});
  } else {
    g.blocks = {test::mapped_block<2>({4, 4, 1}, {0.0, 0.0}, {1.0, 1.0}, a),
                test::mapped_block<2>({3, 2, 1}, {1.0, 0.0}, {1.0, 0.5}, a),
                test::mapped_block<2>({3, 2, 1}, {1.0, 0.5}, {1.0, 0.5}, a)};
    g.periodic.push_back({0, {1, 0}, 0, {1, 1}, {0.0, 1.0}});  // A self-matched along y
    g.patches.push_back({1, {1, 0}, {{{0, -1}, {0, -1}}}, bc_type::wall});
  }
  g.patches.push_back({0, {0, 0}, {{{0, -1}, {0, -1}}}, bc_type::farfield});
  for (int b : {1, 2}) g.patches.push_back({b, {0, 1}, {{{0, -1}, {0, -1}}}, bc_type::extrapolate});
  g.patches.push_back({2, {1, 1}, {{{0, -1}, {0, -1}}}, bc_type::symmetry});
  if constexpr (Dim == 3) g.patches.push_back({0, {1, 1}, {{{0, -1}, {0, -1}}}, bc_type::symmetry});
  return g;
}

block_face reindex_face(block_face f, const orientation& o, int dim) {
  for (int a = 0; a < dim; ++a)
    if (o.perm[a] == f.dir) return {a, o.flip[a] ? 1 - f.side : f.side};
  return f;
}

/// The grid with block `rb` re-indexed by o (its patches and periodic faces follow).
template <int Dim>
three_blocks<Dim> reindexed(const three_blocks<Dim>& g, int rb, const orientation& o) {
  three_blocks<Dim> r = g;
  const auto n_old = g.blocks[rb].n_cells();
  r.blocks[rb] = test::reindex(g.blocks[rb], o);
  for (auto& p : r.patches)
    if (p.block == rb) p = test::reindex_patch<Dim>(p, o, n_old);
  for (auto& pp : r.periodic) {
    if (pp.block_from == rb) pp.from = reindex_face(pp.from, o, Dim);
    if (pp.block_to == rb) pp.to = reindex_face(pp.to, o, Dim);
  }
  return r;
}

template <int Dim>
euler_solver<Dim> solver_of(const three_blocks<Dim>& g, flux_type flux) {
  discretisation disc;
  disc.flux = flux;
  steady_settings st;
  st.cfl = 50.0;
  st.cfl_ramp_iterations = 20;
  return euler_solver<Dim>(g.blocks, g.patches, {2.0, 0.1}, disc, st, ideal_gas{}, g.periodic);
}

/// A smooth non-uniform conserved state at x (density, velocity and pressure all vary).
template <int Dim>
state<double, Dim> smooth_state(const svec<double, Dim>& x) {
  svec<double, Dim + 2> w;
  const double s = std::sin(2.0 * M_PI * x[0]) * std::cos(2.0 * M_PI * x[1]) * (Dim == 3 ? std::cos(2.0 * M_PI * x[Dim - 1]) : 1.0);
  w[0] = 1.0 + 0.2 * s;
  w[1] = 1.0 + 0.1 * std::cos(3.0 * x[1]);
  w[2] = 0.2 * std::sin(2.0 * M_PI * x[0]);
  if (Dim == 3) w[3] = 0.1 * s;
  w[Dim + 1] = 1.0 / 5.6 * (1.0 + 0.3 * std::cos(2.0 * M_PI * x[0]) * std::sin(2.0 * M_PI * x[1]));
  return ideal_gas{}.to_conservative<Dim>(w);
}

/// Largest |a - b| over every cell and variable of `field` (q or r), with re-indexed block
/// rb mapped back to the original's cells, relative to the largest |a|.
template <int Dim, class Get>
double max_difference(const three_blocks<Dim>& g, const euler_solver<Dim>& s0, const euler_solver<Dim>& s1,
                      int rb, const orientation& o, Get field) {
  double diff = 0.0, scale = 0.0;
  for (int b = 0; b < 3; ++b) {
    const auto& B1 = s1.blocks()[b];
    const auto n_old = g.blocks[b].n_cells();
    s1.each_cell(b, [&](std::ptrdiff_t p1, int i, int j, int k) {
      const auto c0 = b == rb ? test::old_index<Dim>(o, n_old, {i, j, k}) : std::array<int, 3>{i, j, k};
      const std::ptrdiff_t p0 = g.blocks[b].idx(c0);
      for (std::size_t v = 0; v < n_vars<Dim>; ++v) {
        const double x0 = field(s0, b, v, p0), x1 = field(s1, b, v, p1);
        diff = std::max(diff, std::fabs(x0 - x1));
        scale = std::max(scale, std::fabs(x0));
      }
      (void)B1;
    });
  }
  return diff / scale;
}

/// Every halo link's donor is the cell that continues the block across the face: the
/// first layer's donor has a face whose centre is the shared face's centre (less the
/// periodic offset), and the second layer's donor is the neighbour of the first's, one
/// cell further from that face. A wrong layer, a tangential shift or a mirrored range
/// fails one of the two. Returns the number of links checked.
template <int Dim>
std::size_t check_link_geometry(const three_blocks<Dim>& g, const std::vector<halo_link>& links) {
  auto unpad = [](const block<Dim>& B, std::ptrdiff_t p) {
    std::array<int, 3> c{int(p % B.extent(0)) - 2, int((p / B.extent(0)) % B.extent(1)) - 2, 0};
    if (Dim == 3) c[2] = int(p / (std::ptrdiff_t(B.extent(0)) * B.extent(1))) - 2;
    return c;
  };
  std::map<std::pair<int, std::ptrdiff_t>, const halo_link*> by_ghost;
  for (const auto& l : links) by_ghost[{l.block, l.ghost}] = &l;
  std::size_t n_bad = 0;
  for (const auto& l : links) {
    const auto& A = g.blocks[l.block];
    const auto& D = g.blocks[l.donor_block];
    const auto gc = unpad(A, l.ghost), dc = unpad(D, l.donor);
    int d = -1, layer = 0, side = 0;
    for (int e = 0; e < Dim; ++e)
      if (gc[e] < 0 || gc[e] >= A.n(e)) d = e, side = gc[e] < 0 ? 0 : 1, layer = gc[e] < 0 ? -gc[e] - 1 : gc[e] - A.n(e);
    REQUIRE(d >= 0);
    auto c = gc;
    c[d] = side == 0 ? 0 : A.n(d) - 1;
    auto fi = c;
    fi[d] += side;
    svec<double, Dim> shift{};
    for (const auto& pp : g.periodic) {
      if (pp.block_from == l.block && pp.from == block_face{d, side}) shift = pp.offset;
      if (pp.block_to == l.block && pp.to == block_face{d, side}) shift = -1.0 * pp.offset;
    }
    const auto xf = A.face_centre(d, fi[0], fi[1], fi[2]) + shift;  // the shared face, in D's frame
    double nearest_face = 1e300;
    for (int e = 0; e < Dim; ++e)
      for (int s = 0; s < 2; ++s) {
        auto q = dc;
        q[e] += s;
        nearest_face = std::min(nearest_face, norm(D.face_centre(e, q[0], q[1], q[2]) - xf));
      }
    bool ok = true;
    if (layer == 0) {
      ok = nearest_face < 1e-12;
    } else {
      auto g0 = gc;
      g0[d] += side == 0 ? 1 : -1;
      const auto it = by_ghost.find({l.block, A.idx(g0)});
      ok = it != by_ghost.end() && it->second->donor_block == l.donor_block;
      if (ok) {
        const auto d0 = unpad(D, it->second->donor);
        int dist = 0;
        for (int e = 0; e < Dim; ++e) dist += std::abs(d0[e] - dc[e]);
        ok = dist == 1 && norm(D.cell_centre(dc[0], dc[1], dc[2]) - xf) > norm(D.cell_centre(d0[0], d0[1], d0[2]) - xf);
      }
    }
    if (!ok) ++n_bad;
  }
  CHECK(n_bad == 0);
  return links.size();
}

template <int Dim>
void check_residuals(flux_type flux) {
  const auto g = make_grid<Dim>();
  auto s0 = solver_of<Dim>(g, flux);
  for (int b = 0; b < 3; ++b)
    s0.each_cell(b, [&](std::ptrdiff_t p, int i, int j, int k) {
      s0.q(b).set(p, smooth_state<Dim>(g.blocks[b].cell_centre(i, j, k)));
    });
  s0.residual();
  // two layers on every face cell not patched: A's imax goes to B and C, B and C's imin
  // to A, B's jmax to C's jmin, and the periodic faces (3D: every kmin and kmax; 2D: A's
  // jmin and jmax)
  const std::size_t n_links = Dim == 3 ? 2 * (12 + 6 + 6 + 9 + 9 + 2 * 16 + 2 * 6 + 2 * 6) : 2 * (4 + 2 + 2 + 3 + 3 + 2 * 4);
  CHECK(check_link_geometry(g, s0.links()) == n_links);
  const auto R = [](const euler_solver<Dim>& s, int b, std::size_t v, std::ptrdiff_t p) { return s.r(b)(v, p); };
  // Edge and corner halos (outside the block along two or three directions) are never
  // filled: no stencil reads them (the fluxes are one-dimensional along each index
  // direction and the thin-layer terms wall-normal). Poisoned with NaN, R is unchanged.
  {
    std::vector<std::vector<double>> r0(3);
    for (int b = 0; b < 3; ++b) r0[b].assign(s0.r(b).raw().begin(), s0.r(b).raw().end());
    for (int b = 0; b < 3; ++b) {
      const auto& B = g.blocks[b];
      auto& w = const_cast<typename euler_solver<Dim>::field_type&>(s0.w(b));
      const int k0 = Dim == 3 ? -2 : 0, k1 = Dim == 3 ? B.n(2) + 2 : 1;
      for (int k = k0; k < k1; ++k)
        for (int j = -2; j < B.n(1) + 2; ++j)
          for (int i = -2; i < B.n(0) + 2; ++i) {
            const int out = (i < 0 || i >= B.n(0)) + (j < 0 || j >= B.n(1)) + (Dim == 3 && (k < 0 || k >= B.n(2)));
            if (out >= 2)
              for (std::size_t v = 0; v < n_vars<Dim>; ++v) w(v, B.idx(i, j, k)) = std::nan("");
          }
    }
    s0.residual();
    for (int b = 0; b < 3; ++b) CHECK(std::ranges::equal(s0.r(b).raw(), r0[b]));
  }
  int n_right = 0, n_left = 0;
  double worst = 0.0;
  for (const auto& o : test::all_orientations<Dim>()) {
    if (o.handedness(Dim) < 0) {
      ++n_left;
      CHECK_THROWS_AS(test::reindex(g.blocks[1], o), std::domain_error);  // negative volumes
      continue;
    }
    ++n_right;
    for (int rb = 0; rb < 3; ++rb) {
      const auto g1 = reindexed(g, rb, o);
      auto s1 = solver_of<Dim>(g1, flux);
      for (int b = 0; b < 3; ++b) {
        const auto n_old = g.blocks[b].n_cells();
        s1.each_cell(b, [&](std::ptrdiff_t p1, int i, int j, int k) {
          const auto c0 = b == rb ? test::old_index<Dim>(o, n_old, {i, j, k}) : std::array<int, 3>{i, j, k};
          s1.q(b).set(p1, s0.q(b).get(g.blocks[b].idx(c0)));
        });
      }
      s1.residual();
      CHECK(check_link_geometry(g1, s1.links()) == s0.links().size());
      const double d = max_difference<Dim>(g, s0, s1, rb, o, R);
      worst = std::max(worst, d);
      INFO("block " << rb + 1 << " re-indexed as perm " << o.perm[0] << o.perm[1] << o.perm[2] << " flips "
                    << o.flip[0] << o.flip[1] << o.flip[2]);
      CHECK(s1.links().size() == s0.links().size());
      CHECK(d < 1e-12);
    }
  }
  CHECK(n_right == (Dim == 3 ? 24 : 4));
  CHECK(n_left == (Dim == 3 ? 24 : 4));
  MESSAGE(Dim << "D, " << n_right << " right-handed orientations x 3 blocks: largest relative residual difference "
              << worst);
}

}  // namespace

TEST_CASE("2D: the residual is unchanged under every orientation of every block (Roe)") {
  check_residuals<2>(flux_type::roe);
}

TEST_CASE("3D: the residual is unchanged under every orientation of every block (Roe)") {
  check_residuals<3>(flux_type::roe);
}

TEST_CASE("3D: and with the modified HLLEW flux") { check_residuals<3>(flux_type::modified_hllew); }

TEST_CASE("the converged steady solution is unchanged under every orientation of block B") {
  auto run = []<int Dim>(std::integral_constant<int, Dim>) {
    const auto g = make_grid<Dim>();
    auto converge = [](euler_solver<Dim>& s) {
      double r0 = 0.0, drop = 0.0;
      for (int it = 1; it <= 2000 && drop < 13.0; ++it) {
        const double r = s.iterate();
        if (it == 1) r0 = r;
        drop = std::log10(r0 / r);
      }
      return drop;
    };
    auto s0 = solver_of<Dim>(g, flux_type::roe);
    const double d0 = converge(s0);
    CHECK(d0 >= 13.0);
    const auto Q = [](const euler_solver<Dim>& s, int b, std::size_t v, std::ptrdiff_t p) { return s.q(b)(v, p); };
    double worst = 0.0, variation = 0.0;
    for (int b = 0; b < 3; ++b)
      s0.each_cell(b, [&](std::ptrdiff_t p, int, int, int) { variation = std::max(variation, std::fabs(s0.q(b)(0, p) - 1.0)); });
    for (const auto& o : test::all_orientations<Dim>()) {
      if (o.handedness(Dim) < 0) continue;
      const auto g1 = reindexed(g, 1, o);
      auto s1 = solver_of<Dim>(g1, flux_type::roe);
      const double d1 = converge(s1);
      const double d = max_difference<Dim>(g, s0, s1, 1, o, Q);
      worst = std::max(worst, d);
      INFO("perm " << o.perm[0] << o.perm[1] << o.perm[2] << " flips " << o.flip[0] << o.flip[1] << o.flip[2]);
      CHECK(d1 >= 13.0);
      CHECK(d < 1e-12);
    }
    CHECK(variation > 1e-3);  // the flow is not uniform: the comparison means something
    MESSAGE(Dim << "D steady: density varies by " << variation << "; largest relative difference " << worst);
  };
  run(std::integral_constant<int, 2>{});
  run(std::integral_constant<int, 3>{});
}
