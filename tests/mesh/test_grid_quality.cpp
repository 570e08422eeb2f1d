// Grid quality measures (mesh/grid_quality.hpp) against exact values on grids built for
// them: a box of unequal spacings, a sheared box (grid lines leaving the wall at a known
// angle), geometric stretching (a known volume ratio), a collapsed cell, in 2D and 3D.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "squall/mesh/grid_quality.hpp"

using namespace squall;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// n cells, spacing dx, dy, dz; y_j = dy (r^j - 1) / (r - 1) (r = 1: uniform); x
/// sheared by tan(theta) y, so the j-lines lean theta from the normal of the y = 0 wall.
block<3> box3(std::array<int, 3> n, double dx, double dy, double dz, double r = 1.0, double theta = 0.0) {
  block<3> B(n);
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const double y = r == 1.0 ? j * dy : dy * (std::pow(r, j) - 1.0) / (r - 1.0);
        B.set_node(i, j, k, {i * dx + std::tan(theta) * y, y, k * dz});
      }
  B.compute_metrics();
  return B;
}

bc_patch wall_jmin() { return {0, {1, 0}, {{{0, -1}, {0, -1}}}, bc_type::wall}; }

}  // namespace

TEST_CASE("a box of unequal spacings: ratio 1, no skew, aspect ratio of its spacings, walls orthogonal") {
  const auto B = box3({4, 3, 2}, 0.5, 0.1, 2.0);
  const auto q = assess_grid_quality<3>({B}, {wall_jmin(), {0, {0, 1}, {{{0, -1}, {0, -1}}}, bc_type::farfield}});
  CHECK(q.cells == 24);
  CHECK(q.min_volume.value == doctest::Approx(0.1));
  CHECK(q.max_volume.value == doctest::Approx(0.1));
  CHECK(q.volume_ratio.value == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(q.aspect_ratio.value == doctest::Approx(20.0).epsilon(1e-12));  // dz / dy
  CHECK(q.skew_deg.value < 1e-9);
  CHECK(q.degenerate_cells == 0);
  CHECK(q.wall_faces == 8);  // the jmin face only: the farfield patch is not a wall
  CHECK(q.wall_angle_deg.value < 1e-9);
  CHECK(q.min_wall_distance.value == doctest::Approx(0.05).epsilon(1e-12));  // dy / 2
  CHECK(q.max_wall_distance.value == doctest::Approx(0.05).epsilon(1e-12));
}

TEST_CASE("a sheared box: the grid lines leave the wall at the shear angle, skewed by it") {
  const double theta = 25.0 * deg;
  const auto B = box3({5, 4, 3}, 0.2, 0.2, 0.2, 1.0, theta);
  const auto q = assess_grid_quality<3>({B}, {wall_jmin()});
  CHECK(q.wall_angle_deg.value == doctest::Approx(25.0).epsilon(1e-10));
  CHECK(q.mean_wall_angle_deg == doctest::Approx(25.0).epsilon(1e-10));
  CHECK(q.skew_deg.value == doctest::Approx(25.0).epsilon(1e-10));  // angle(e_i, e_j) = 90 - theta
  CHECK(q.min_wall_distance.value == doctest::Approx(0.1).epsilon(1e-12));  // normal distance: dy / 2
  CHECK(q.volume_ratio.value == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("geometric stretching: the volume ratio is the stretching ratio, found on the j faces") {
  const auto B = box3({3, 6, 2}, 1.0, 0.01, 1.0, 1.3);
  const auto q = assess_grid_quality<3>({B}, {wall_jmin()});
  CHECK(q.volume_ratio.value == doctest::Approx(1.3).epsilon(1e-10));
  CHECK(q.volume_ratio.dir == 1);
  CHECK(q.min_volume.value == doctest::Approx(0.01).epsilon(1e-12));
  CHECK(q.min_volume.cell[1] == 0);
  CHECK(q.max_volume.cell[1] == 5);
  CHECK(q.aspect_ratio.value == doctest::Approx(100.0).epsilon(1e-10));  // the first cell: 1 / 0.01
  CHECK(q.aspect_ratio.cell[1] == 0);
  CHECK(q.min_wall_distance.value == doctest::Approx(0.005).epsilon(1e-12));
}

TEST_CASE("2D: a sheared, stretched strip, and the block of the worst value") {
  block<2> A({4, 3}), C({4, 3});
  const double theta = 10.0 * deg;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 4; ++i) {
      A.set_node(i, j, 0, {0.25 * i, 0.25 * j});
      C.set_node(i, j, 0, {2.0 + 0.25 * i + std::tan(theta) * 0.1 * j, 0.1 * j});
    }
  A.compute_metrics();
  C.compute_metrics();
  const auto q = assess_grid_quality<2>({A, C}, {{1, {1, 0}, {{{0, -1}, {0, -1}}}, bc_type::wall}});
  CHECK(q.cells == 24);
  CHECK(q.wall_faces == 4);
  CHECK(q.wall_angle_deg.value == doctest::Approx(10.0).epsilon(1e-10));
  CHECK(q.wall_angle_deg.block == 1);
  CHECK(q.skew_deg.value == doctest::Approx(10.0).epsilon(1e-10));
  CHECK(q.skew_deg.block == 1);
  CHECK(q.aspect_ratio.value == doctest::Approx(2.5 * std::cos(theta)).epsilon(1e-10));  // 0.25 / (0.1 / cos)
  CHECK(q.min_volume.block == 1);
}

TEST_CASE("a zero-area wall face (a pointed nose) is counted, not measured") {
  // wall nodes 0 and 1 moved together: cell (0, 0) becomes a triangle whose wall face
  // has zero length (still a positive volume), cell (1, 0) a quadrilateral leaning over
  block<2> B({3, 2});
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 3; ++i) B.set_node(i, j, 0, {double(i), double(j)});
  B.set_node(0, 0, 0, {0.5, 0.0});
  B.set_node(1, 0, 0, {0.5, 0.0});  // the wall face of cell (0, 0) has zero length
  B.compute_metrics();
  const auto q = assess_grid_quality<2>({B}, {{0, {1, 0}, {{{0, -1}, {0, -1}}}, bc_type::wall}});
  CHECK(q.wall_faces == 3);
  CHECK(q.degenerate_wall_faces == 1);
  CHECK(q.min_volume.value > 0.0);
  CHECK(q.degenerate_cells == 0);  // no extent collapses: the triangle's face centres stay apart
  // cell (1, 0): wall face centre (1.25, 0), cell centre (1.375, 0.5): atan(0.125 / 0.5)
  CHECK(q.wall_angle_deg.value == doctest::Approx(std::atan(0.25) / deg).epsilon(1e-12));
  CHECK(q.wall_angle_deg.cell[0] == 1);
}
