#pragma once
/// \file
/// \brief 1-to-1 block interfaces found by matching face points, as halo links: each
/// halo cell next to an interface takes its value from a donor cell of the same or
/// another block. One mechanism serves every relative orientation, partial faces,
/// blocks matched to themselves (O- and C-grid cuts) and, with a translation,
/// periodic pairs: the links are found cell by cell from coinciding face corners.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "squall/mesh/block.hpp"
#include "squall/solver/boundary.hpp"

namespace squall {

/// \brief One halo cell filled from one donor cell (padded indices).
struct halo_link {
  int block;
  std::ptrdiff_t ghost;
  int donor_block;
  std::ptrdiff_t donor;
};

/// \brief A boundary face cell (the cell next to a block face), by block, face and
/// its two tangential cell indices.
struct face_cell {
  int block;
  block_face face;
  std::array<int, 3> cell;  ///< interior cell adjacent to the face
};

/// \brief Raised when face parts are neither patched nor matched, or nearly match.
struct interface_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {

/// Cell index (i,j,k) of the interior cell touching face f at tangential indices a, b.
inline std::array<int, 3> face_cell_index(const std::array<int, 3>& n, block_face f, int a, int b) {
  std::array<int, 3> c{0, 0, 0};
  const auto t = tangential_dirs(f.dir);
  c[f.dir] = f.side == 0 ? 0 : n[f.dir] - 1;
  c[t[0]] = a;
  c[t[1]] = b;
  return c;
}

template <int Dim>
bool patch_covers(const bc_patch& p, int blk, block_face f, const std::array<int, 3>& c) {
  if (p.block != blk || !(p.face == f)) return false;
  const auto t = tangential_dirs(f.dir);
  for (int q = 0; q < Dim - 1; ++q) {
    const auto& r = p.cells[q];
    if (r[1] < r[0]) continue;  // whole face along this direction
    if (c[t[q]] < r[0] || c[t[q]] > r[1]) return false;
  }
  return true;
}

}  // namespace detail

/// \brief A pair of faces related by a translation (periodic boundaries): points x on
/// face `from` coincide with x + offset on face `to`.
template <int Dim>
struct periodic_pair {
  int block_from;
  block_face from;
  int block_to;
  block_face to;
  svec<double, Dim> offset;
};

/// \brief Find the halo links of every face cell not covered by a patch.
///
/// Each uncovered face cell is matched to the uncovered face cell of any block whose
/// corner points coincide with its own (as a set) to within rel_tol times the face's
/// size. The two halo layers of the face cell are filled from the donor's face cell and
/// the next cell inward. Throws interface_error naming block, face and cell range for
/// faces that are neither patched nor matched, and for near misses.
template <int Dim, class Real>
std::vector<halo_link> find_interfaces(const std::vector<block<Dim, Real>>& blocks,
                                       const std::vector<bc_patch>& patches,
                                       double rel_tol = 1e-6,
                                       const std::vector<periodic_pair<Dim>>& periodic = {}) {
  constexpr int nc = Dim == 3 ? 4 : 2;
  struct cand {
    face_cell fc;
    std::array<svec<double, Dim>, nc> corners;
    svec<double, Dim> centre;
    double size;
  };
  std::vector<cand> cands;
  double hmin = std::numeric_limits<double>::max();
  for (int b = 0; b < int(blocks.size()); ++b) {
    const auto& B = blocks[b];
    const auto n = B.n_cells();
    for (int d = 0; d < Dim; ++d)
      for (int s = 0; s < 2; ++s) {
        const block_face f{d, s};
        const auto t = tangential_dirs(d);
        const int na = n[t[0]], nb = Dim == 3 ? n[t[1]] : 1;
        for (int bb = 0; bb < nb; ++bb)
          for (int a = 0; a < na; ++a) {
            const auto c = detail::face_cell_index(n, f, a, bb);
            bool covered = false;
            for (const auto& p : patches)
              if (detail::patch_covers<Dim>(p, b, f, c)) { covered = true; break; }
            if (covered) continue;
            cand k{{b, f, c}, {}, {}, 0.0};
            auto fi = c;
            fi[d] += s;  // face index along d
            const auto fn = B.face_nodes(d, fi[0], fi[1], fi[2]);
            svec<double, Dim> sum{};
            for (int q = 0; q < nc; ++q) {
              const auto x = B.node(fn[q][0], fn[q][1], fn[q][2]);
              for (int e = 0; e < Dim; ++e) k.corners[q][e] = to_double(x[e]);
              sum += k.corners[q];
            }
            k.centre = (1.0 / nc) * sum;
            double h = 0.0;
            for (int q = 0; q < nc; ++q) h = std::max(h, norm(k.corners[q] - k.centre));
            k.size = h;
            if (h > 0.0) hmin = std::min(hmin, h);
            cands.push_back(k);
          }
      }
  }
  if (cands.empty()) return {};
  // Spatial hash on face centres with buckets of the smallest face size.
  const double hb = hmin > 0.0 && hmin < std::numeric_limits<double>::max() ? hmin : 1.0;
  // Bucket indices are clamped to +-2^62 (NaN to 0): a damaged grid's far-off or
  // non-finite node (found by fuzzing the CGNS reader: a coordinate of 1e300) would
  // otherwise overflow the conversion to an integer (undefined behaviour). Such faces land
  // in the end buckets; the corner comparison below still decides every match.
  auto key_of = [&](const svec<double, Dim>& x, std::array<long long, 3>& q) {
    constexpr double lim = 4611686018427387904.0;  // 2^62
    for (int e = 0; e < 3; ++e) {
      const double v = e < Dim ? std::floor(x[e] / hb) : 0.0;
      q[e] = v >= -lim && v <= lim ? (long long)v : v > lim ? (long long)lim : v < -lim ? -(long long)lim : 0;
    }
  };
  auto hash = [](const std::array<long long, 3>& q) {
    return std::uint64_t(q[0]) * 73856093ULL ^ std::uint64_t(q[1]) * 19349663ULL ^
           std::uint64_t(q[2]) * 83492791ULL;
  };
  std::unordered_multimap<std::uint64_t, int> grid;
  grid.reserve(cands.size() * 2);
  for (int c = 0; c < int(cands.size()); ++c) {
    std::array<long long, 3> q;
    key_of(cands[c].centre, q);
    grid.emplace(hash(q), c);
  }
  auto offset_for = [&](const face_cell& fc) -> std::optional<svec<double, Dim>> {
    for (const auto& pp : periodic) {
      if (pp.block_from == fc.block && pp.from == fc.face) return pp.offset;
      if (pp.block_to == fc.block && pp.to == fc.face) return -1.0 * pp.offset;
    }
    return std::nullopt;
  };
  std::vector<int> match(cands.size(), -1);
  std::vector<double> nearest(cands.size(), std::numeric_limits<double>::max());
  for (int c = 0; c < int(cands.size()); ++c) {
    const auto& A = cands[c];
    svec<double, Dim> shift{};
    if (auto o = offset_for(A.fc)) shift = *o;
    const auto x = A.centre + shift;
    std::array<long long, 3> q0;
    key_of(x, q0);
    // Buckets searched around the centre: far enough to find a near miss (1e-3 of the
    // face's size) for the message; at most 16, so that a damaged grid's huge face cannot
    // make the search unbounded (a hang) or overflow the conversion. Matches to rel_tol are
    // still found for faces up to 1.6e7 times the smallest; the near misses of faces over
    // 16 000 times it are then reported as unmatched faces.
    const double want = std::ceil(A.size * 1e-3 / hb) + 1.0;
    const int reach = want >= 1.0 && want <= 16.0 ? int(want) : want > 16.0 ? 16 : 1;
    const int rz = Dim == 3 ? reach : 0;
    for (int dz = -rz; dz <= rz && match[c] < 0; ++dz)
      for (int dy = -reach; dy <= reach && match[c] < 0; ++dy)
        for (int dx = -reach; dx <= reach && match[c] < 0; ++dx) {
          const std::array<long long, 3> q{q0[0] + dx, q0[1] + dy, q0[2] + dz};
          auto [lo, hi] = grid.equal_range(hash(q));
          for (auto it = lo; it != hi; ++it) {
            const int o = it->second;
            if (o == c) continue;
            const auto& B = cands[o];
            // every corner of A (shifted) must coincide with some corner of B
            double worst = 0.0;
            for (int qa = 0; qa < nc; ++qa) {
              double best = std::numeric_limits<double>::max();
              for (int qb = 0; qb < nc; ++qb)
                best = std::min(best, norm(A.corners[qa] + shift - B.corners[qb]));
              worst = std::max(worst, best);
            }
            const double scale = std::min(A.size, B.size);
            nearest[c] = std::min(nearest[c], worst / scale);
            if (worst <= rel_tol * scale) {
              match[c] = o;
              break;
            }
          }
        }
  }
  // Report unmatched face cells grouped by block face.
  std::string err;
  for (int c = 0; c < int(cands.size()); ++c) {
    if (match[c] != -1) continue;  // matched, or reported with an earlier cell of its face
    const auto& A = cands[c];
    const auto t = tangential_dirs(A.fc.face.dir);
    int lo[2] = {A.fc.cell[t[0]], Dim == 3 ? A.fc.cell[t[1]] : 0}, hi[2] = {lo[0], lo[1]};
    int count = 0;
    bool near = nearest[c] < 1e-2;
    for (int o = c; o < int(cands.size()); ++o) {
      const auto& B = cands[o];
      if (match[o] != -1 || B.fc.block != A.fc.block || !(B.fc.face == A.fc.face)) continue;
      for (int q = 0; q < Dim - 1; ++q) {
        lo[q] = std::min(lo[q], B.fc.cell[t[q]]);
        hi[q] = std::max(hi[q], B.fc.cell[t[q]]);
      }
      near = near || nearest[o] < 1e-2;
      match[o] = -2;  // reported
      ++count;
    }
    static const char* dn = "ijk";
    err += "block " + std::to_string(A.fc.block + 1) + " face " + face_name(A.fc.face) + ", cells ";
    for (int q = 0; q < Dim - 1; ++q)
      err += std::string(q ? ", " : "") + dn[t[q]] + " " + std::to_string(lo[q] + 1) + ".." +
             std::to_string(hi[q] + 1);
    err += " (" + std::to_string(count) + " faces): " +
           (near ? "nearly matches another face but the points are further apart than the tolerance"
                 : "neither covered by a boundary patch nor matched point by point to a block face") +
           "\n";
  }
  if (!err.empty()) throw interface_error(err);

  std::vector<halo_link> links;
  links.reserve(cands.size() * 2);
  for (int c = 0; c < int(cands.size()); ++c) {
    const auto& A = cands[c].fc;
    const auto& D = cands[match[c]].fc;
    const auto& BA = blocks[A.block];
    const auto& BD = blocks[D.block];
    const int outA = A.face.side == 0 ? -1 : 1;   // towards the halo of A
    const int inD = D.face.side == 0 ? 1 : -1;    // into the donor block
    for (int layer = 0; layer < block<Dim, Real>::halo; ++layer) {
      auto g = A.cell;
      g[A.face.dir] += outA * (layer + 1);
      auto dc = D.cell;
      dc[D.face.dir] += inD * std::min(layer, BD.n(D.face.dir) - 1);
      links.push_back({A.block, BA.idx(g), D.block, BD.idx(dc)});
    }
  }
  return links;
}

}  // namespace squall
