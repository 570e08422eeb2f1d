#pragma once
/// \file
/// \brief Grid quality measures of a structured multiblock grid, as `squall check`
/// reports them: cell volumes, smoothness (volume ratio of face neighbours), aspect
/// ratio, skew, and at the walls the orthogonality of the grid lines leaving them and
/// the first cells' wall distance.
///
/// Definitions, per cell of every block (interior cells; the neighbours of a face are
/// the two cells of one block, so a jump across a block interface is not counted):
/// - extents e_d = x_f(d + 1/2) - x_f(d - 1/2), the vector between the centres of the
///   cell's two faces along index direction d (the face centre the mean of its nodes);
/// - volume ratio of a face: max(V_a / V_b, V_b / V_a) of the two cells it separates;
/// - aspect ratio: max |e_d| / min |e_d|;
/// - skew: the largest deviation from 90 degrees of the angle between two extents,
///   asin(|e_a . e_b| / (|e_a| |e_b|));
/// - a cell with a collapsed extent (|e_d| below 1e-12 of its largest: the
///   degenerate cells of a polar or a pointed-nose topology) is counted, not measured;
/// - at a wall face (patches of type wall): the angle between the face's unit normal n
///   and the vector from the face centre to the first cell's centre (0 for a grid line
///   leaving the wall at right angles), and the wall distance |n . (x_c - x_f)| of that
///   cell centre; faces of zero area (collapsed) are counted, not measured.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

#include "squall/mesh/block.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/boundary_conditions.hpp"

namespace squall {

/// \brief An extreme value and where it is: block and cell 0-based, direction d (0, 1,
/// 2 for i, j, k) where the measure has one, else -1.
struct quality_site {
  double value = 0.0;
  int block = -1;
  std::array<int, 3> cell{0, 0, 0};
  int dir = -1;
};

/// \brief The measures of one grid (see the file comment for each definition).
struct grid_quality {
  std::size_t cells = 0;
  quality_site min_volume{std::numeric_limits<double>::infinity()}, max_volume{-std::numeric_limits<double>::infinity()};
  // -1 (block -1) until measured: a grid of one cell has no face neighbours
  quality_site volume_ratio{-1.0};  ///< largest volume ratio of two face neighbours
  quality_site aspect_ratio{-1.0};  ///< largest aspect ratio
  quality_site skew_deg{-1.0};      ///< largest skew, degrees
  std::size_t degenerate_cells = 0;
  std::size_t wall_faces = 0, degenerate_wall_faces = 0;
  quality_site wall_angle_deg{-1.0};  ///< largest angle of the grid line off the wall
  double mean_wall_angle_deg = 0.0;
  quality_site min_wall_distance{std::numeric_limits<double>::infinity()},
      max_wall_distance{-std::numeric_limits<double>::infinity()};
};

namespace detail::quality {

template <class P>
double norm_of(const P& v) {
  double s = 0.0;
  for (const auto& c : v) s += c * c;
  return std::sqrt(s);
}
template <class P>
double dot_of(const P& a, const P& b) {
  double s = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) s += a[c] * b[c];
  return s;
}
inline void keep_max(quality_site& q, double v, int b, const std::array<int, 3>& c, int d = -1) {
  if (v > q.value) q = {v, b, c, d};
}
inline void keep_min(quality_site& q, double v, int b, const std::array<int, 3>& c, int d = -1) {
  if (v < q.value) q = {v, b, c, d};
}
inline double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace detail::quality

/// \brief The quality measures of blocks (double coordinates) with their patches.
template <int Dim>
grid_quality assess_grid_quality(const std::vector<block<Dim>>& blocks, const std::vector<bc_patch>& patches) {
  using namespace detail::quality;
  grid_quality g;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const auto& B = blocks[bi];
    const int b = int(bi);
    const auto n = B.n_cells();
    const int nk = Dim == 3 ? n[2] : 1;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const std::array<int, 3> c{i, j, k};
          const std::ptrdiff_t p = B.idx(c);
          const double v = B.volume(p);
          ++g.cells;
          keep_min(g.min_volume, v, b, c);
          keep_max(g.max_volume, v, b, c);
          for (int d = 0; d < Dim; ++d)
            if (c[d] > 0) {  // the face d - 1/2 between this cell and the one before
              const double vn = B.volume(p - B.stride(d));
              keep_max(g.volume_ratio, std::max(v / vn, vn / v), b, c, d);
            }
          std::array<svec<double, Dim>, Dim> e;
          std::array<double, Dim> len;
          double longest = 0.0;
          for (int d = 0; d < Dim; ++d) {
            std::array<int, 3> up = c;
            ++up[d];
            const auto lo = B.face_centre(d, c[0], c[1], c[2]), hi = B.face_centre(d, up[0], up[1], up[2]);
            for (int a = 0; a < Dim; ++a) e[d][a] = hi[a] - lo[a];
            len[d] = norm_of(e[d]);
            longest = std::max(longest, len[d]);
          }
          double shortest = longest;
          bool collapsed = false;
          for (int d = 0; d < Dim; ++d) {
            shortest = std::min(shortest, len[d]);
            if (!(len[d] > 1e-12 * longest)) collapsed = true;
          }
          if (collapsed) {
            ++g.degenerate_cells;
            continue;
          }
          keep_max(g.aspect_ratio, longest / shortest, b, c);
          for (int a = 0; a < Dim; ++a)
            for (int d = a + 1; d < Dim; ++d) {
              const double cosang = std::min(1.0, std::fabs(dot_of(e[a], e[d])) / (len[a] * len[d]));
              keep_max(g.skew_deg, degrees(std::asin(cosang)), b, c);
            }
        }
  }
  double angle_sum = 0.0;
  for (const auto& pt : patches) {
    if (pt.type != bc_type::wall) continue;
    const auto& B = blocks[std::size_t(pt.block)];
    const int d = pt.face.dir;
    for_each_patch_cell(B, pt, [&](const std::array<int, 3>& c, const std::array<int, 3>& fc) {
      ++g.wall_faces;
      const auto S = B.face_vector(d, B.idx(fc));
      const double area = norm_of(S);
      if (!(area > 0.0)) {
        ++g.degenerate_wall_faces;
        return;
      }
      const auto xf = B.face_centre(d, fc[0], fc[1], fc[2]), xc = B.cell_centre(c[0], c[1], c[2]);
      svec<double, Dim> r;
      for (int a = 0; a < Dim; ++a) r[a] = xc[a] - xf[a];
      const double dist = std::fabs(dot_of(S, r)) / area, rl = norm_of(r);
      const double ang = degrees(std::acos(std::min(1.0, dist / rl)));
      angle_sum += ang;
      keep_max(g.wall_angle_deg, ang, pt.block, c, d);
      keep_min(g.min_wall_distance, dist, pt.block, c, d);
      keep_max(g.max_wall_distance, dist, pt.block, c, d);
    });
  }
  const std::size_t measured = g.wall_faces - g.degenerate_wall_faces;
  if (measured > 0) g.mean_wall_angle_deg = angle_sum / double(measured);
  return g;
}

}  // namespace squall
