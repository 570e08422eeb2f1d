// The boundary conditions and the state check in batches (boundary_conditions.hpp's
// apply_bc on faces normal to j and k, steady_solver.hpp's states_ok): the same ghosts
// as the one-cell kernel on every patch type, face and row length (full batches, a tail
// batch overlapping the one before, rows shorter than a batch), real and complex, fixed
// and moving faces; and a non-physical new state in any lane of a row names its cell.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "squall/mesh/generators.hpp"
#include "squall/solver/boundary_conditions.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;

namespace {

using cplx = std::complex<double>;

double real_of(double x) { return x; }
double real_of(const cplx& x) { return x.real(); }
double imag_of(double) { return 0.0; }
double imag_of(const cplx& x) { return x.imag(); }

/// Block of 11 x 7 x 6 cells (rows of 11: two 4-lane batches and a tail batch
/// overlapping the second, one 8-lane batch and its tail) with randomly moved nodes, so
/// every face vector has all three components, in storage Real.
template <class Real>
block<3, Real> test_block() {
  const auto g = perturbed_box<3>({0.0, 0.0, 0.0}, {1.0, 0.8, 0.7}, {11, 7, 6}, perturbation::random, 0.2, 5);
  if constexpr (std::is_same_v<Real, double>) {
    return g.blocks[0];
  } else {
    const auto& b = g.blocks[0];
    block<3, Real> c(b.n_cells(), "box");
    for (int k = 0; k <= b.n(2); ++k)
      for (int j = 0; j <= b.n(1); ++j)
        for (int i = 0; i <= b.n(0); ++i) {
          const auto x = b.node(i, j, k);
          c.set_node(i, j, k, {Real(x[0]), Real(x[1]), Real(x[2])});
        }
    c.compute_metrics();
    return c;
  }
}

/// A primitive field on every padded cell: density 0.7-1.3, pressure 0.4-1 (sound
/// speed about 1), velocity up to 1.8 in any direction, so the far field sees inflow and
/// outflow, sub- and supersonic normal speeds; complex storage carries imaginary parts
/// of 1e-20.
template <class Real>
cell_field<Real, 5> random_field(const block<3, Real>& B, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  cell_field<Real, 5> w(B.n_padded());
  const auto part = [&](double re) {
    if constexpr (std::is_same_v<Real, cplx>) return cplx(re, 1e-20 * u(rng));
    else return re;
  };
  for (std::size_t p = 0; p < B.n_padded(); ++p) {
    w(0, std::ptrdiff_t(p)) = part(1.0 + 0.3 * u(rng));
    for (int c = 0; c < 3; ++c) w(std::size_t(1 + c), std::ptrdiff_t(p)) = part(1.8 * u(rng) / std::sqrt(3.0));
    w(4, std::ptrdiff_t(p)) = part(0.7 + 0.3 * u(rng));
  }
  return w;
}

/// Normal volume rates of every face: a moving grid.
template <class Real>
std::array<std::vector<Real>, 3> random_rates(const block<3, Real>& B) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::array<std::vector<Real>, 3> s;
  for (auto& v : s) {
    v.resize(B.n_padded());
    for (auto& x : v) x = Real(u(rng));
  }
  return s;
}

/// apply_bc against detail::set_patch_ghosts one cell at a time on the same input: each
/// value to 1e-14 of the field's size (real parts; imaginary parts to 1e-14 of theirs),
/// every other value (interior, other faces' ghosts) bit for bit.
template <class Real>
void check_patches(bool moving) {
  CAPTURE(moving);
  const auto B = test_block<Real>();
  const auto rates = random_rates(B);
  const auto* sdot = moving ? &rates : nullptr;
  bc_context<3, Real> ctx;
  const ideal_gas gas;
  ctx.gas = &gas;
  ctx.w_inf = {Real(1.0), Real(0.8), Real(0.05), Real(-0.1), Real(1.0 / 1.4)};
  const std::array<bc_type, 6> types{bc_type::wall, bc_type::symmetry, bc_type::farfield,
                                     bc_type::supersonic_inflow, bc_type::supersonic_outflow, bc_type::extrapolate};
  // whole faces, and a part of 3 x 2 cells (rows shorter than a 4-lane batch)
  const std::array<std::array<std::array<int, 2>, 2>, 2> ranges{{{{{0, -1}, {0, -1}}}, {{{2, 4}, {1, 2}}}}};
  int checked = 0;
  for (const bc_type t : types)
    for (const bool no_slip : {false, true}) {
      if (no_slip && t != bc_type::wall) continue;
      ctx.no_slip = no_slip;
      for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side)
          for (const auto& r : ranges) {
            CAPTURE(int(t));
            CAPTURE(no_slip);
            CAPTURE(d);
            CAPTURE(side);
            CAPTURE(r[0][0]);
            const bc_patch p{0, {d, side}, r, t};
            const auto w0 = random_field(B, 3 + std::uint64_t(d));
            auto batched = w0, one = w0;
            apply_bc(B, p, ctx, batched, sdot);
            for_each_patch_cell(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc) {
              detail::set_patch_ghosts<Real>(B, p, ctx, one, sdot, B.idx(c), B.idx(fc));
            });
            double worst = 0.0, worst_im = 0.0;
            std::size_t changed = 0, other = 0;
            for (std::size_t v = 0; v < 5; ++v)
              for (std::size_t q = 0; q < B.n_padded(); ++q) {
                const auto x = batched(v, std::ptrdiff_t(q)), y = one(v, std::ptrdiff_t(q));
                const auto x0 = w0(v, std::ptrdiff_t(q));
                if (y != x0) {
                  ++changed;
                  worst = std::max(worst, std::fabs(real_of(x) - real_of(y)));
                  worst_im = std::max(worst_im, std::fabs(imag_of(x) - imag_of(y)) * 1e20);
                } else if (x != y) {
                  ++other;
                }
              }
            CHECK(changed > 0);     // the one-cell kernel wrote the ghosts
            CHECK(other == 0);      // the batches wrote nothing else
            CHECK(worst <= 1e-14);  // field values are O(1)
            CHECK(worst_im <= 1e-14);
            ++checked;
          }
    }
  CHECK(checked == 7 * 6 * 2);
}

/// A box of ni x 6 x 5 cells with far field all round at M 0.8, a pair of cells flying
/// apart along direction dir (0: i, 1: j) at low pressure, from (i, 2, 2): the first
/// update makes the pressure negative there (at CFL 2 nowhere else). Returns the
/// divergence message.
std::string diverge_at(int ni, int i, int dir) {
  const auto g = perturbed_box<3>({0.0, 0.0, 0.0}, {1.0, 0.8, 0.7}, {ni, 6, 5}, perturbation::random, 0.15, 7);
  steady_settings set;
  set.cfl = set.cfl_start = 2.0;
  euler_solver<3> s(g.blocks, g.patches, {0.8, 0.0}, discretisation{}, set);
  s.each_cell(0, [&](std::ptrdiff_t p, int ci, int cj, int ck) {
    const int c[3] = {ci, cj, ck}, at[3] = {i, 2, 2};
    if (c[1 - dir] == at[1 - dir] && ck == 2 && (c[dir] == at[dir] || c[dir] == at[dir] + 1)) {
      auto w = s.free_stream().primitive(s.gas());
      w[std::size_t(1 + dir)] = c[dir] == at[dir] ? -3.0 : 3.0;
      w[4] *= 1e-3;
      s.q(0).set(p, s.gas().to_conservative<3>(w));
    }
  });
  try {
    for (int it = 0; it < 3; ++it) s.iterate();
  } catch (const divergence_error& e) {
    return e.what();
  }
  return "no divergence";
}

}  // namespace

TEST_CASE("boundary conditions in batches give the one-cell kernel's ghosts") {
  SUBCASE("double, fixed faces") { check_patches<double>(false); }
  SUBCASE("double, moving faces") { check_patches<double>(true); }
  SUBCASE("complex, fixed faces") { check_patches<cplx>(false); }
  SUBCASE("complex, moving faces") { check_patches<cplx>(true); }
}

TEST_CASE("a non-physical new state in any lane of a row is caught and named") {
  // rows of 11: on 4 lanes batches at i = 0, 4 and the tail at 7 (lanes 8-10 new), on 8
  // at 0 and the tail at 3; rows of 3 go cell by cell (the pair along j there: along i
  // the far field at both ends takes the disturbance out)
  for (const auto& [ni, i, dir] : std::array<std::array<int, 3>, 7>{
           {{11, 1, 0}, {11, 3, 0}, {11, 4, 0}, {11, 6, 0}, {11, 8, 0}, {3, 0, 1}, {3, 2, 1}}}) {
    CAPTURE(ni);
    CAPTURE(i);
    const std::string what = diverge_at(ni, i, dir);
    // one of the two cells (1-based), at the first update: a lane the check missed would
    // diverge later, or as a residual that is not finite
    const auto named = [&](int ci, int cj) {
      return what.find("at iteration 1, block 1 cell (" + std::to_string(ci + 1) + "," + std::to_string(cj + 1) +
                       ",3):") != std::string::npos;
    };
    CHECK_MESSAGE((named(i, 2) || (dir == 0 ? named(i + 1, 2) : named(i, 3))), what);
  }
}
