#pragma once
/// \file
/// \brief `squall check`'s grid part: read the case's PLOT3D grid (io/plot3d.hpp, which
/// validates coordinates and cell volumes), check the [[boundary]] patches against its
/// blocks, and print what it holds. Interfaces and unpatched faces are checked by the
/// multiblock connectivity once it exists.

#include <array>
#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "case_checks.hpp"
#include "case_config.hpp"
#include "case_grid.hpp"
#include "squall/io/plot3d.hpp"
#include "squall/mesh/grid_quality.hpp"
#include "squall/mesh/interface.hpp"

namespace squall::program {

/// \brief What check_grid found.
struct grid_overview {
  int dim = 3;
  plot3d_format format;
  std::vector<std::array<int, 3>> n_cells;  ///< per block (k = 1 in 2D)
  std::size_t total_cells = 0;
};

/// \brief One line per block: points and cells.
inline void print_blocks(const grid_overview& g, std::ostream& out) {
  for (std::size_t b = 0; b < g.n_cells.size(); ++b) {
    const auto& n = g.n_cells[b];
    out << "  block " << b + 1 << ": " << n[0] + 1 << " x " << n[1] + 1;
    if (g.dim == 3) out << " x " << n[2] + 1;
    out << " points, " << n[0] << " x " << n[1];
    if (g.dim == 3) out << " x " << n[2];
    out << " cells\n";
  }
}

/// \brief The grid quality lines of `squall check` (mesh/grid_quality.hpp for the
/// definitions); blocks and cells 1-based as everywhere in the program's messages.
inline void print_grid_quality(const grid_quality& q, int dim, std::ostream& out) {
  const auto where = [&](const quality_site& s) {
    std::ostringstream w;
    if (s.block < 0) return std::string("none measured");
    w << "block " << s.block + 1 << ", cell (" << s.cell[0] + 1 << ", " << s.cell[1] + 1;
    if (dim == 3) w << ", " << s.cell[2] + 1;
    w << ")";
    if (s.dir >= 0) w << (s.dir == 0 ? ", along i" : s.dir == 1 ? ", along j" : ", along k");
    return w.str();
  };
  const auto old = out.flags();
  const auto prec = out.precision(4);
  out << "  grid quality (face-centre extents; ratios within blocks):\n";
  out << "    cell volumes " << q.min_volume.value << " .. " << q.max_volume.value << " (smallest: "
      << where(q.min_volume) << ")\n";
  out << "    smoothness: largest volume ratio of face neighbours " << q.volume_ratio.value << " ("
      << where(q.volume_ratio) << ")\n";
  out << "    largest aspect ratio " << q.aspect_ratio.value << " (" << where(q.aspect_ratio) << ")\n";
  out << "    largest skew " << q.skew_deg.value << " deg from orthogonal (" << where(q.skew_deg) << ")\n";
  if (q.degenerate_cells > 0)
    out << "    " << q.degenerate_cells << " cells with a collapsed extent (not measured)\n";
  if (q.wall_faces == 0) {
    out << "    no wall faces\n";
  } else {
    out << "    wall: " << q.wall_faces << " faces";
    if (q.degenerate_wall_faces > 0) out << " (" << q.degenerate_wall_faces << " of zero area, not measured)";
    if (q.wall_faces > q.degenerate_wall_faces) {
      out << "; grid line off the wall " << q.mean_wall_angle_deg << " deg from the normal on average, "
          << q.wall_angle_deg.value << " at most (" << where(q.wall_angle_deg) << "); first cell centres "
          << q.min_wall_distance.value << " .. " << q.max_wall_distance.value << " from the wall";
    }
    out << "\n";
  }
  out.precision(prec);
  out.flags(old);
}

/// \brief Read and check the grid of `cfg`, print a summary on `out`; throws
/// squall::input_error (grid file) or case_error (a patch that does not fit).
inline grid_overview check_grid(const case_config& cfg, std::ostream& out) {
  grid_overview g;
  const auto grid = load_case_grid(cfg);
  g.dim = grid.index() == 0 ? 2 : 3;
  std::visit(
      [&](const auto& gg) {
        for (const auto& b : gg.blocks) {
          g.n_cells.push_back(b.n_cells());
          g.total_cells += b.n_interior();
        }
      },
      grid);
  // 1-to-1 interfaces and faces left neither patched nor matched
  std::size_t links = 0;
  std::visit(
      [&](const auto& gg) {
        try {
          links = find_interfaces(gg.blocks, gg.patches).size();
        } catch (const interface_error& e) {
          throw input_error(grid_source(cfg), "", std::string("grid connectivity:\n") + e.what());
        }
      },
      grid);
  const grid_quality quality =
      std::visit([](const auto& gg) { return assess_grid_quality(gg.blocks, gg.patches); }, grid);
  if (!cfg.grid.generator.empty()) {
    out << "grid from generator \"" << cfg.grid.generator << "\": " << g.dim << "D, " << g.n_cells.size()
        << " block" << (g.n_cells.size() == 1 ? "" : "s") << ", " << g.total_cells << " cells\n";
    print_blocks(g, out);
    out << "  " << links / 2 << " interface cell faces matched point by point\n";
    print_grid_quality(quality, g.dim, out);
    return g;
  }
  if (case_grid_is_cgns(cfg)) {
    out << "grid " << cfg.grid.file.string() << ": " << g.dim << "D, " << g.n_cells.size() << " block"
        << (g.n_cells.size() == 1 ? "" : "s") << ", " << g.total_cells << " cells; CGNS structured zones, "
        << std::visit([](const auto& gg) { return gg.patches.size(); }, grid) << " boundary patches\n";
    print_blocks(g, out);
    out << "  " << links / 2 << " interface cell faces matched point by point\n";
    print_grid_quality(quality, g.dim, out);
    return g;
  }
  g.format = inspect_plot3d(cfg.grid.file).format;

  const auto& f = g.format;
  out << "grid " << cfg.grid.file.string() << ": " << g.dim << "D, " << g.n_cells.size() << " block"
      << (g.n_cells.size() == 1 ? "" : "s") << ", " << g.total_cells << " cells; PLOT3D "
      << (f.encoding == plot3d_encoding::formatted ? "formatted"
          : f.encoding == plot3d_encoding::unformatted ? "Fortran unformatted"
                                                        : "raw binary")
      << (f.multi_block ? " multi-block" : " single-block");
  if (f.encoding != plot3d_encoding::formatted)
    out << ", " << f.real_bytes * 8 << "-bit reals, " << (f.big_endian ? "big" : "little") << "-endian";
  if (f.iblank) out << ", with iblank";
  out << "\n";
  print_blocks(g, out);
  out << "  " << links / 2 << " interface cell faces matched point by point\n";
  print_grid_quality(quality, g.dim, out);
  return g;
}

}  // namespace squall::program
