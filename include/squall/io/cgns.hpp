#pragma once
/// \file
/// \brief CGNS structured grids (CGNS SIDS, https://cgns.github.io/): the zones of the
/// first base as blocks, their ZoneBC_t as boundary patches and their
/// GridConnectivity1to1_t records, which are cross-checked against the interfaces squall
/// finds itself by matching points (mesh/interface.hpp). Needs libcgns (built with HDF5);
/// the program and tests define SQUALL_HAS_CGNS when they link it. Every problem with a
/// file is a cgns_error (an input_error) naming the file, the zone and what was expected.

#include <cgnslib.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "squall/io/grid_format.hpp"
#include "squall/io/input_error.hpp"
#include "squall/io/plot3d.hpp"
#include "squall/mesh/block.hpp"
#include "squall/mesh/interface.hpp"
#include "squall/solver/boundary.hpp"

namespace squall {

/// \brief A CGNS file squall cannot use: not CGNS, unstructured, missing coordinates,
/// unknown boundary type, connectivity disagreeing with the grid's points.
class cgns_error : public input_error {
 public:
  using input_error::input_error;
};

/// \brief One GridConnectivity1to1_t record: 1-based vertex ranges {begin, end} as
/// written (the donor range may run backwards) and the SIDS transform.
struct cgns_connection {
  int zone = 0;   ///< 0-based block of the record
  int donor = 0;  ///< 0-based donor block
  std::string name;
  std::array<std::array<int, 3>, 2> range{{{1, 1, 1}, {1, 1, 1}}};  ///< {begin, end}, k = 1 in 2D
  std::array<std::array<int, 3>, 2> donor_range{{{1, 1, 1}, {1, 1, 1}}};
  std::array<int, 3> transform{1, 2, 3};  ///< +-1..+-Dim: index a maps to donor |t_a| - 1
};

/// \brief A structured CGNS grid: blocks (named after the zones), patches from the
/// ZoneBC_t nodes, and the file's 1-to-1 connectivity records.
template <int Dim>
struct cgns_grid {
  std::vector<block<Dim>> blocks;
  std::vector<bc_patch> patches;
  std::vector<cgns_connection> connections;
};

namespace detail::cgns {

/// Open file, closed by the destructor (also on a throw).
class file {
 public:
  file(const std::filesystem::path& path, int mode) : m_name(path.string()) {
    if (cg_open(m_name.c_str(), mode, &m_fn) != CG_OK)
      throw cgns_error(m_name, "", std::string("cannot open as CGNS: ") + cg_get_error());
  }
  file(const file&) = delete;
  file& operator=(const file&) = delete;
  ~file() { close(); }
  int fn() const { return m_fn; }
  /// Close now and report a failure (the write is only complete after cg_close).
  void close() {
    if (m_fn < 0) return;
    const int ier = cg_close(m_fn);
    m_fn = -1;
    if (ier != CG_OK && std::uncaught_exceptions() == 0)
      throw cgns_error(m_name, "", std::string("closing the file failed: ") + cg_get_error());
  }

 private:
  std::string m_name;
  int m_fn = -1;
};

inline void check(int ier, const std::string& file, const std::string& where, const std::string& what) {
  if (ier != CG_OK) throw cgns_error(file, where, what + ": " + cg_get_error());
}

inline std::string zone_loc(const std::string& zone, int b) {
  return "zone '" + zone + "' (block " + std::to_string(b + 1) + ")";
}

inline std::string range_text(const std::array<std::array<int, 3>, 2>& r, int dim) {
  auto pt = [dim](const std::array<int, 3>& p) {
    std::string s = "(" + std::to_string(p[0]) + "," + std::to_string(p[1]);
    if (dim == 3) s += "," + std::to_string(p[2]);
    return s + ")";
  };
  return pt(r[0]) + "-" + pt(r[1]);
}

/// Mapping of BCType_t to squall's types: walls of every kind (squall's viscous wall is
/// adiabatic no-slip), far field, symmetry, supersonic in/outflow, extrapolation.
inline std::optional<bc_type> bc_of(CGNS_ENUMT(BCType_t) t) {
  switch (t) {
    case CGNS_ENUMV(BCWall):
    case CGNS_ENUMV(BCWallInviscid):
    case CGNS_ENUMV(BCWallViscous):
    case CGNS_ENUMV(BCWallViscousHeatFlux):
    case CGNS_ENUMV(BCWallViscousIsothermal):
      return bc_type::wall;
    case CGNS_ENUMV(BCFarfield): return bc_type::farfield;
    case CGNS_ENUMV(BCSymmetryPlane): return bc_type::symmetry;
    case CGNS_ENUMV(BCInflowSupersonic): return bc_type::supersonic_inflow;
    case CGNS_ENUMV(BCOutflowSupersonic): return bc_type::supersonic_outflow;
    case CGNS_ENUMV(BCExtrapolate): return bc_type::extrapolate;
    default: return std::nullopt;
  }
}

/// The BCType_t of a FamilySpecified BC: its FamilyName's Family_t FamilyBC (how
/// Pointwise and ICEM write boundary conditions).
inline CGNS_ENUMT(BCType_t) family_bc(int fn, int B, int z, int bc, const std::string& file, const std::string& where) {
  char fam[64] = {};
  check(cg_goto(fn, B, "Zone_t", z, "ZoneBC_t", 1, "BC_t", bc, "end"), file, where, "reading the BC");
  if (cg_famname_read(fam) != CG_OK)
    throw cgns_error(file, where, "type FamilySpecified without a FamilyName (expected the family that gives the type)");
  int nf = 0;
  check(cg_nfamilies(fn, B, &nf), file, where, "reading the families");
  for (int f = 1; f <= nf; ++f) {
    char fname[64] = {};
    int nboco = 0, ngeo = 0;
    check(cg_family_read(fn, B, f, fname, &nboco, &ngeo), file, where, "reading family " + std::to_string(f));
    if (std::string(fname) != fam) continue;
    if (nboco < 1)
      throw cgns_error(file, where, std::string("family '") + fam + "' has no FamilyBC (expected the boundary type there)");
    char bname[64] = {};
    CGNS_ENUMT(BCType_t) t;
    check(cg_fambc_read(fn, B, f, 1, bname, &t), file, where, std::string("reading the FamilyBC of '") + fam + "'");
    return t;
  }
  throw cgns_error(file, where, std::string("family '") + fam + "' is not a Family_t of the base");
}

/// The face a vertex range lies on (exactly one index constant, at 1 or N) and the cell
/// ranges it covers on the face's tangential directions. Empty message when it fits.
template <int Dim>
std::string face_of_range(const std::array<std::array<int, 3>, 2>& r, const std::array<int, 3>& nv,
                          block_face& f, std::array<std::array<int, 2>, 2>& cells) {
  int n_const = 0;
  for (int d = 0; d < Dim; ++d) {
    const int lo = std::min(r[0][d], r[1][d]), hi = std::max(r[0][d], r[1][d]);
    if (lo < 1 || hi > nv[d])
      return std::string("index ") + "ijk"[d] + " runs " + std::to_string(lo) + ".." + std::to_string(hi) +
             ", outside the zone's 1.." + std::to_string(nv[d]);
    if (lo == hi) {
      ++n_const;
      if (lo != 1 && lo != nv[d])
        return std::string("index ") + "ijk"[d] + " is constant at " + std::to_string(lo) +
               ", which is not a zone face (expected 1 or " + std::to_string(nv[d]) + ")";
      f = {d, lo == 1 ? 0 : 1};
    }
  }
  if (n_const != 1)
    return "the range has " + std::to_string(n_const) +
           " constant indices; expected a face range (exactly one index constant)";
  const auto t = tangential_dirs(f.dir);
  cells = {{{0, -1}, {0, -1}}};
  for (int q = 0; q < Dim - 1; ++q) {
    const int lo = std::min(r[0][t[q]], r[1][t[q]]), hi = std::max(r[0][t[q]], r[1][t[q]]);
    cells[q] = {lo - 1, hi - 2};  // points lo..hi cover cells lo-1 .. hi-2 (0-based)
  }
  return {};
}

/// 0-based (i, j, k) of a padded index of B.
template <int Dim>
std::array<int, 3> unpad(const block<Dim>& B, std::ptrdiff_t p) {
  const int h = block<Dim>::halo;
  std::array<int, 3> c{int(p % B.extent(0)) - h, int((p / B.extent(0)) % B.extent(1)) - h, 0};
  if constexpr (Dim == 3) c[2] = int(p / (std::ptrdiff_t(B.extent(0)) * B.extent(1))) - h;
  return c;
}

inline std::string cell_text(const std::array<int, 3>& c, int dim) {
  return "(" + std::to_string(c[0] + 1) + "," + std::to_string(c[1] + 1) +
         (dim == 3 ? "," + std::to_string(c[2] + 1) : std::string()) + ")";
}

}  // namespace detail::cgns

namespace detail::cgns {

/// \brief The open file of a grid: the signature checked first (cg_open on a file that
/// is neither HDF5 nor ADF prints to stderr and can take long), then opened for reading.
inline file open_grid(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::exists(path)) throw cgns_error(name, "", "no such file");
  if (!has_cgns_signature(path))
    throw cgns_error(name, "", "not a CGNS file (expected the HDF5 or ADF signature at its start)");
  return file(path, CG_MODE_READ);  // guaranteed elision: file is not movable
}

/// \brief Base 1 of an open file: its name, CellDimension (checked: 2 or 3) and
/// PhysicalDimension.
struct base_info {
  std::string name;
  int cell_dim = 0, phys_dim = 0;
};
inline base_info read_base(int fn, const std::string& name) {
  int nb = 0;
  check(cg_nbases(fn, &nb), name, "", "reading the bases");
  if (nb < 1) throw cgns_error(name, "", "the file has no CGNSBase_t (expected one with the grid's zones)");
  char bname[64] = {};
  int cell_dim = 0, phys_dim = 0;
  check(cg_base_read(fn, 1, bname, &cell_dim, &phys_dim), name, "base 1", "reading the base");
  if (cell_dim != 2 && cell_dim != 3)
    throw cgns_error(name, std::string("base '") + bname + "'",
                     "CellDimension " + std::to_string(cell_dim) + " (expected 2 or 3)");
  return {bname, cell_dim, phys_dim};
}

}  // namespace detail::cgns

/// \brief CellDimension (2 or 3) of the first base of a CGNS file.
inline int cgns_dimension(const std::filesystem::path& path) {
  const detail::cgns::file f = detail::cgns::open_grid(path);
  return detail::cgns::read_base(f.fn(), path.string()).cell_dim;
}

/// \brief Read the structured zones of the first base: coordinates (CoordinateX, Y and,
/// in 3D, Z, converted to double), ZoneBC_t point ranges as patches (a FamilySpecified
/// BC takes its family's FamilyBC type) and the
/// GridConnectivity1to1_t records. Metrics are computed; a zone with non-positive cell
/// volumes is refused (left-handed zones must be re-indexed).
template <int Dim>
cgns_grid<Dim> read_cgns(const std::filesystem::path& path) {
  using namespace detail::cgns;
  const std::string name = path.string();
  const file f = open_grid(path);  // one open: the dimension and the zones from it
  const int fn = f.fn(), B = 1;
  const base_info base = read_base(fn, name);
  if (base.cell_dim != Dim)
    throw cgns_error(name, "", "CellDimension " + std::to_string(base.cell_dim) + ", but a " + std::to_string(Dim) +
                                   "D grid was expected");
  const char* bname = base.name.c_str();
  if (base.phys_dim < Dim)
    throw cgns_error(name, std::string("base '") + bname + "'",
                     "PhysicalDimension " + std::to_string(base.phys_dim) + " (expected at least " + std::to_string(Dim) + ")");
  int nz = 0;
  check(cg_nzones(fn, B, &nz), name, "", "reading the zones");
  if (nz < 1) throw cgns_error(name, std::string("base '") + bname + "'", "no zones (expected structured zones)");
  cgns_grid<Dim> g;
  std::vector<std::string> zname(static_cast<std::size_t>(nz));
  std::vector<std::array<int, 3>> nvert(static_cast<std::size_t>(nz));
  // zones, coordinates
  for (int z = 1; z <= nz; ++z) {
    const int b = z - 1;
    char zn[64] = {};
    cgsize_t size[9] = {};
    CGNS_ENUMT(ZoneType_t) zt;
    check(cg_zone_type(fn, B, z, &zt), name, "zone " + std::to_string(z), "reading the zone type");
    check(cg_zone_read(fn, B, z, zn, size), name, "zone " + std::to_string(z), "reading the zone");
    zname[std::size_t(b)] = zn;
    const std::string loc = zone_loc(zn, b);
    if (zt != CGNS_ENUMV(Structured))
      throw cgns_error(name, loc, std::string("zone type ") + cg_ZoneTypeName(zt) + " (expected Structured: squall reads structured multiblock grids)");
    std::array<int, 3> nv{1, 1, 1};
    for (int d = 0; d < Dim; ++d) {
      nv[d] = int(size[d]);
      if (nv[d] < 2)
        throw cgns_error(name, loc, std::string("NVertex") + "IJK"[d] + " = " + std::to_string(nv[d]) + " (expected at least 2)");
    }
    nvert[std::size_t(b)] = nv;
    block<Dim> blk({nv[0] - 1, nv[1] - 1, nv[2] - 1}, zn);
    int nc = 0;
    check(cg_ncoords(fn, B, z, &nc), name, loc, "reading GridCoordinates");
    if (nc < 1) throw cgns_error(name, loc, "no GridCoordinates (expected CoordinateX, CoordinateY" + std::string(Dim == 3 ? ", CoordinateZ)" : ")"));
    const cgsize_t rmin[3] = {1, 1, 1}, rmax[3] = {nv[0], nv[1], nv[2]};
    static const char* cname[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    for (int c = 0; c < Dim; ++c) {
      bool present = false;
      for (int k = 1; k <= nc && !present; ++k) {
        CGNS_ENUMT(DataType_t) dt;
        char cn[64] = {};
        check(cg_coord_info(fn, B, z, k, &dt, cn), name, loc, "reading GridCoordinates");
        present = std::string(cn) == cname[c];
      }
      if (!present)
        throw cgns_error(name, loc, std::string("no ") + cname[c] + " in GridCoordinates (expected Cartesian coordinates CoordinateX, CoordinateY" +
                                        (Dim == 3 ? ", CoordinateZ)" : ")"));
      auto& x = blk.coords(c);
      check(cg_coord_read(fn, B, z, cname[c], CGNS_ENUMV(RealDouble), rmin, rmax, x.data()), name, loc,
            std::string("reading ") + cname[c]);
      for (std::size_t n = 0; n < x.size(); ++n)
        if (!std::isfinite(x[n]))
          throw cgns_error(name, loc + ", node " + std::to_string(n + 1), std::string(cname[c]) + " is not finite");
    }
    try {
      detail::p3d::checked_metrics(blk, std::size_t(b), name);
    } catch (const input_error& e) {
      throw cgns_error(name, loc, e.what());
    }
    g.blocks.push_back(std::move(blk));
  }
  // boundary conditions
  for (int z = 1; z <= nz; ++z) {
    const int b = z - 1;
    const std::string loc = zone_loc(zname[std::size_t(b)], b);
    int nbc = 0;
    check(cg_nbocos(fn, B, z, &nbc), name, loc, "reading ZoneBC");
    for (int bc = 1; bc <= nbc; ++bc) {
      char bn[64] = {};
      CGNS_ENUMT(BCType_t) bt;
      CGNS_ENUMT(PointSetType_t) pt;
      CGNS_ENUMT(DataType_t) ndt;
      cgsize_t npnts = 0, nlist = 0;
      int nidx[3] = {}, nds = 0;
      check(cg_boco_info(fn, B, z, bc, bn, &bt, &pt, &npnts, nidx, &nlist, &ndt, &nds), name, loc, "reading ZoneBC");
      const std::string bloc = loc + ", BC_t '" + bn + "'";
      if (bt == CGNS_ENUMV(FamilySpecified)) bt = family_bc(fn, B, z, bc, name, bloc);
      const auto type = bc_of(bt);
      if (!type)
        throw cgns_error(name, bloc,
                         std::string("boundary type ") + cg_BCTypeName(bt) +
                             " (expected BCWall, BCWallInviscid, BCWallViscous*, BCFarfield, BCSymmetryPlane, "
                             "BCInflowSupersonic, BCOutflowSupersonic or BCExtrapolate)");
      CGNS_ENUMT(GridLocation_t) gl = CGNS_ENUMV(Vertex);
      check(cg_boco_gridlocation_read(fn, B, z, bc, &gl), name, bloc, "reading GridLocation");
      if (pt != CGNS_ENUMV(PointRange) || npnts != 2 || gl != CGNS_ENUMV(Vertex))
        throw cgns_error(name, bloc,
                         std::string("point set ") + cg_PointSetTypeName(pt) + " at " + cg_GridLocationName(gl) +
                             " (expected a PointRange of vertices)");
      std::vector<cgsize_t> pts(2 * std::size_t(Dim));
      std::vector<double> normals(std::size_t(std::max<cgsize_t>(nlist, 0)) * Dim + 1);
      check(cg_boco_read(fn, B, z, bc, pts.data(), normals.data()), name, bloc, "reading the point range");
      std::array<std::array<int, 3>, 2> r{{{1, 1, 1}, {1, 1, 1}}};
      for (int d = 0; d < Dim; ++d) {
        r[0][d] = int(pts[std::size_t(d)]);
        r[1][d] = int(pts[std::size_t(Dim + d)]);
      }
      bc_patch p;
      p.block = b;
      p.type = *type;
      const std::string why = face_of_range<Dim>(r, nvert[std::size_t(b)], p.face, p.cells);
      if (!why.empty()) throw cgns_error(name, bloc + ", PointRange " + range_text(r, Dim), why);
      g.patches.push_back(p);
    }
  }
  // 1-to-1 connectivity records
  std::map<std::string, int> zone_index;
  for (int b = 0; b < nz; ++b) zone_index[zname[std::size_t(b)]] = b;
  for (int z = 1; z <= nz; ++z) {
    const int b = z - 1;
    const std::string loc = zone_loc(zname[std::size_t(b)], b);
    int nconn = 0;
    check(cg_nconns(fn, B, z, &nconn), name, loc, "reading ZoneGridConnectivity");
    for (int c = 1; c <= nconn; ++c) {
      char cn[64] = {}, dn[64] = {};
      CGNS_ENUMT(GridLocation_t) gl;
      CGNS_ENUMT(GridConnectivityType_t) ct;
      CGNS_ENUMT(PointSetType_t) pt, dpt;
      CGNS_ENUMT(ZoneType_t) dzt;
      CGNS_ENUMT(DataType_t) ddt;
      cgsize_t np = 0, nd = 0;
      check(cg_conn_info(fn, B, z, c, cn, &gl, &ct, &pt, &np, dn, &dzt, &dpt, &ddt, &nd), name, loc,
            "reading GridConnectivity");
      if (ct != CGNS_ENUMV(Abutting1to1))
        throw cgns_error(name, loc + ", GridConnectivity_t '" + cn + "'",
                         std::string("type ") + cg_GridConnectivityTypeName(ct) +
                             " (expected 1-to-1 connectivity: squall needs point-matched interfaces)");
    }
    int n1 = 0;
    check(cg_n1to1(fn, B, z, &n1), name, loc, "reading GridConnectivity1to1");
    for (int c = 1; c <= n1; ++c) {
      char cn[64] = {}, dn[64] = {};
      cgsize_t rr[6] = {}, dr[6] = {};
      int tr[3] = {1, 2, 3};
      check(cg_1to1_read(fn, B, z, c, cn, dn, rr, dr, tr), name, loc, "reading GridConnectivity1to1");
      cgns_connection k;
      k.zone = b;
      k.name = cn;
      const std::string cloc = loc + ", GridConnectivity1to1 '" + cn + "'";
      const auto it = zone_index.find(dn);
      if (it == zone_index.end())
        throw cgns_error(name, cloc, std::string("donor zone '") + dn + "' is not a zone of the base");
      k.donor = it->second;
      float centre[3], angle[3], shift[3];
      if (cg_1to1_periodic_read(fn, B, z, c, centre, angle, shift) == CG_OK)
        throw cgns_error(name, cloc,
                         "periodic connectivity (GridConnectivityProperty Periodic) is not read by squall; expected "
                         "1-to-1 interfaces whose points coincide");
      for (int d = 0; d < Dim; ++d) {
        k.range[0][d] = int(rr[d]);
        k.range[1][d] = int(rr[Dim + d]);
        k.donor_range[0][d] = int(dr[d]);
        k.donor_range[1][d] = int(dr[Dim + d]);
        k.transform[std::size_t(d)] = tr[d];
      }
      // a transform is a signed permutation of 1..Dim
      std::array<bool, 3> used{false, false, false};
      bool ok = true;
      for (int d = 0; d < Dim; ++d) {
        const int a = std::abs(tr[d]);
        ok = ok && a >= 1 && a <= Dim && !used[std::size_t(a - 1)];
        if (ok) used[std::size_t(a - 1)] = true;
      }
      if (!ok) throw cgns_error(name, cloc, "Transform is not a signed permutation of 1.." + std::to_string(Dim));
      block_face fa{}, fd{};
      std::array<std::array<int, 2>, 2> cells{};
      std::string why = face_of_range<Dim>(k.range, nvert[std::size_t(b)], fa, cells);
      if (!why.empty()) throw cgns_error(name, cloc + ", PointRange " + range_text(k.range, Dim), why);
      why = face_of_range<Dim>(k.donor_range, nvert[std::size_t(k.donor)], fd, cells);
      if (!why.empty())
        throw cgns_error(name, cloc + ", PointRangeDonor " + range_text(k.donor_range, Dim) + " in zone '" + dn + "'", why);
      g.connections.push_back(k);
    }
  }
  return g;
}

/// \brief Check the file's 1-to-1 records against the halo links squall matched by
/// points: each record must map every face cell of its range (through its Transform,
/// SIDS section 8.2) to the cell the points matched, and, when the file has records,
/// every matched interface face must be described by one. Throws cgns_error naming the
/// zones, record and ranges of the first disagreement of each record.
template <int Dim>
void check_cgns_connectivity(const std::string& file, const cgns_grid<Dim>& g, const std::vector<halo_link>& links) {
  using namespace detail::cgns;
  if (g.connections.empty()) return;
  auto key = [](int b, std::ptrdiff_t ghost) { return (std::uint64_t(b) << 40) ^ std::uint64_t(ghost); };
  // first-layer links only: ghost one cell outside the block along exactly one direction
  std::map<std::uint64_t, const halo_link*> first;  // ordered: "first" cells are the lowest
  for (const auto& l : links) {
    const auto c = unpad(g.blocks[std::size_t(l.block)], l.ghost);
    const auto n = g.blocks[std::size_t(l.block)].n_cells();
    bool layer0 = false;
    for (int d = 0; d < Dim; ++d) layer0 = layer0 || c[d] == -1 || c[d] == n[d];
    if (layer0) first[key(l.block, l.ghost)] = &l;
  }
  std::unordered_map<std::uint64_t, bool> described;
  std::string err;
  auto name_of = [&](int b) { return "zone '" + g.blocks[std::size_t(b)].name() + "'"; };
  for (const auto& k : g.connections) {
    const auto& A = g.blocks[std::size_t(k.zone)];
    const auto& D = g.blocks[std::size_t(k.donor)];
    std::array<int, 3> nva{A.n(0) + 1, A.n(1) + 1, Dim == 3 ? A.n(2) + 1 : 1};
    std::array<int, 3> nvd{D.n(0) + 1, D.n(1) + 1, Dim == 3 ? D.n(2) + 1 : 1};
    block_face fa{}, fd{};
    std::array<std::array<int, 2>, 2> ca{}, cd{};
    face_of_range<Dim>(k.range, nva, fa, ca);
    face_of_range<Dim>(k.donor_range, nvd, fd, cd);
    const std::string head = name_of(k.zone) + " GridConnectivity1to1 '" + k.name + "' PointRange " +
                             range_text(k.range, Dim) + " to " + name_of(k.donor) + " PointRangeDonor " +
                             range_text(k.donor_range, Dim) + ": ";
    // node index of A (1-based) -> donor node index (SIDS: Index2 = T (Index1 - Begin1) + Begin2)
    auto map_node = [&](const std::array<int, 3>& n1) {
      std::array<int, 3> n2{1, 1, 1};
      for (int a = 0; a < Dim; ++a) {
        const int t = k.transform[std::size_t(a)], e = std::abs(t) - 1;
        n2[e] = k.donor_range[0][e] + (t > 0 ? 1 : -1) * (n1[a] - k.range[0][a]);
      }
      return n2;
    };
    const auto t = tangential_dirs(fa.dir);
    const int na = ca[0][1] - ca[0][0] + 1, nb = Dim == 3 ? ca[1][1] - ca[1][0] + 1 : 1;
    std::string first_bad;
    int n_bad = 0;
    for (int q1 = 0; q1 < nb; ++q1)
      for (int q0 = 0; q0 < na; ++q0) {
        std::array<int, 3> cell{0, 0, 0};
        cell[fa.dir] = fa.side == 0 ? 0 : A.n(fa.dir) - 1;
        cell[t[0]] = ca[0][0] + q0;
        if (Dim == 3) cell[t[1]] = ca[1][0] + q1;
        // the cell's lowest and highest face corners, mapped to the donor
        std::array<int, 3> lo{1, 1, 1}, hi{1, 1, 1};
        for (int d = 0; d < Dim; ++d) {
          lo[d] = d == fa.dir ? (fa.side == 0 ? 1 : nva[d]) : cell[d] + 1;
          hi[d] = d == fa.dir ? lo[d] : cell[d] + 2;
        }
        const auto mlo = map_node(lo), mhi = map_node(hi);
        std::array<int, 3> dc{0, 0, 0};
        for (int d = 0; d < Dim; ++d)
          dc[d] = d == fd.dir ? (fd.side == 0 ? 0 : D.n(d) - 1) : std::min(mlo[d], mhi[d]) - 1;
        auto ghost = cell;
        ghost[fa.dir] += fa.side == 0 ? -1 : 1;
        const auto kk = key(k.zone, A.idx(ghost));
        described[kk] = true;
        const auto it = first.find(kk);
        std::string bad;
        if (it == first.end())
          bad = "face cell " + cell_text(cell, Dim) + " is covered by a boundary condition, not matched";
        else if (it->second->donor_block != k.donor || it->second->donor != D.idx(dc))
          bad = "face cell " + cell_text(cell, Dim) + " matches " + name_of(it->second->donor_block) + " cell " +
                cell_text(unpad(g.blocks[std::size_t(it->second->donor_block)], it->second->donor), Dim) +
                " by its points, but the record gives " + name_of(k.donor) + " cell " + cell_text(dc, Dim);
        if (!bad.empty() && n_bad++ == 0) first_bad = bad;
      }
    if (n_bad > 0)
      err += head + first_bad + " (" + std::to_string(n_bad) + " of " + std::to_string(na * nb) + " face cells disagree)\n";
  }
  // matched faces no record describes, grouped by block and face
  std::map<std::pair<int, int>, std::pair<int, std::string>> missing;
  for (const auto& [kk, l] : first) {
    if (described.count(kk)) continue;
    const auto& A = g.blocks[std::size_t(l->block)];
    const auto c = unpad(A, l->ghost);
    int d = 0, side = 0;
    for (int e = 0; e < Dim; ++e)
      if (c[e] == -1 || c[e] == A.n(e)) d = e, side = c[e] == -1 ? 0 : 1;
    auto inside = c;
    inside[d] = side == 0 ? 0 : A.n(d) - 1;
    auto& m = missing[{l->block, 2 * d + side}];
    if (m.first++ == 0) m.second = cell_text(inside, Dim);
  }
  for (const auto& [bf, m] : missing)
    err += name_of(bf.first) + " face " + face_name({bf.second / 2, bf.second % 2}) + ": " + std::to_string(m.first) +
           " face cells (first " + m.second + ") match another face by their points, but no GridConnectivity1to1 of the file describes them\n";
  if (!err.empty()) throw cgns_error(file, "", "the file's 1-to-1 connectivity disagrees with the grid's points:\n" + err);
}

}  // namespace squall
