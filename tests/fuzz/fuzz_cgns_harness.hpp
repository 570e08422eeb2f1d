#pragma once
/// \file
/// \brief One input of the CGNS reader's fuzz target (fuzz_cgns.cpp, libFuzzer) and of
/// its replay in CI (tests/io/test_cgns_fuzz.cpp).
///
/// Structure-aware: the bytes do not become the file itself. Mutating HDF5 containers
/// byte by byte exercises libhdf5's parser, not squall's; what squall's reader must
/// survive is a well-formed CGNS file whose contents are wrong. So the bytes drive the
/// cgnslib writer: cell and physical dimensions, zones of any size (1 vertex too), some
/// coordinates missing, single or double precision, perturbed, folded (negative
/// volumes), NaN or huge; BCs of every type with ranges on, off and across faces, as
/// point ranges or point lists, some through families; 1-to-1 records with wrong
/// donors, ranges and transforms. The file is then read as the program reads a case's
/// grid (read_cgns, interfaces by point matching, the 1-to-1 cross-check).
///
/// The contract: the reader returns blocks with positive volumes, or throws
/// squall::input_error (cgns_error is one) naming the file. Anything else is a defect.
///
/// Speed: an HDF5 container cost some 90 ms per input to write and read (four
/// open/close cycles of libhdf5: the write, cgns_dimension, and read_cgns's own two;
/// read_cgns now opens the file once, so three), so
/// libFuzzer reached only a few per second under ASan. Seven inputs in eight are written
/// as ADF (cgnslib's other container, about 6x cheaper), the eighth (last byte = 7 mod 8)
/// as HDF5; both are read as the program reads a grid (signature check, cg_open, which
/// takes either container). The file is on /dev/shm (memory) where it exists.

#include <unistd.h>

#include <cgnslib.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "fuzz_harness.hpp"
#include "squall/io/cgns.hpp"
#include "squall/mesh/interface.hpp"

namespace squall::fuzz {

/// \brief Draws small numbers from the fuzz input; zeros once it is used up, so a short
/// input takes the common path (a valid grid) and each byte can turn one thing wrong.
class byte_source {
 public:
  byte_source(const std::uint8_t* d, std::size_t n) : m_d(d), m_n(n) {}
  unsigned byte() { return m_i < m_n ? m_d[m_i++] : 0u; }
  /// \brief A value in [0, n).
  int below(int n) { return int(byte() % unsigned(n)); }
  /// \brief A rare event: true for one value in n (never on a zero byte).
  bool one_in(int n) { return below(n) == n - 1; }

 private:
  const std::uint8_t* m_d;
  std::size_t m_n, m_i = 0;
};

namespace detail {

inline const std::array<CGNS_ENUMT(BCType_t), 12>& fuzz_bc_types() {
  static const std::array<CGNS_ENUMT(BCType_t), 12> t{
      CGNS_ENUMV(BCWall),          CGNS_ENUMV(BCWallInviscid),      CGNS_ENUMV(BCFarfield),
      CGNS_ENUMV(BCSymmetryPlane), CGNS_ENUMV(BCInflowSupersonic),  CGNS_ENUMV(BCOutflowSupersonic),
      CGNS_ENUMV(BCExtrapolate),   CGNS_ENUMV(FamilySpecified),     CGNS_ENUMV(BCInflow),
      CGNS_ENUMV(BCTypeNull),      CGNS_ENUMV(BCWallViscousHeatFlux), CGNS_ENUMV(BCDegenerateLine)};
  return t;
}

/// \brief The file the bytes describe; false when cgnslib itself refused to write it.
inline bool write_fuzz_cgns(byte_source& in, const std::string& path, bool hdf5 = true) {
  if (cg_set_file_type(hdf5 ? CG_FILE_HDF5 : CG_FILE_ADF) != CG_OK) return false;
  int fn = -1;
  if (cg_open(path.c_str(), CG_MODE_WRITE, &fn) != CG_OK) return false;
  bool ok = true;
  auto call = [&ok](int ier) { ok = ok && ier == CG_OK; };
  const int dim = 2 + in.below(2);
  const int phys = in.one_in(16) ? dim - 1 : dim;
  int B = 0;
  call(cg_base_write(fn, "Base", dim, phys, &B));
  const int nz = 1 + in.below(3);
  // zones side by side along x with common j (and k) sizes, so faces can match
  std::array<int, 3> common{2 + in.below(4), 2 + in.below(4), 2 + in.below(3)};
  int fam = 0;
  if (in.one_in(3)) {
    int F = 0, FB = 0;
    call(cg_family_write(fn, B, "walls", &F));
    call(cg_fambc_write(fn, B, F, "FamBC", detail::fuzz_bc_types()[std::size_t(in.below(12))], &FB));
    fam = F;
  }
  struct record {
    int zone;
    std::string name, donor;
    int donor_zone, side;
    std::array<cgsize_t, 6> r, dr;
    std::array<int, 3> transform;
  };
  std::vector<record> pending;
  std::vector<std::array<int, 3>> zone_nv;
  double x0 = 0.0;
  for (int z = 1; ok && z <= nz; ++z) {
    std::array<int, 3> nv = common;
    nv[0] = in.one_in(12) ? 1 : 2 + in.below(4);
    if (in.one_in(10)) nv[1 + in.below(dim - 1)] = 2 + in.below(4);
    cgsize_t size[9] = {};
    for (int d = 0; d < dim; ++d) size[d] = nv[d], size[dim + d] = std::max(nv[d] - 1, 0);
    int Z = 0;
    const std::string zn = "Zone" + std::to_string(z);
    call(cg_zone_write(fn, B, zn.c_str(), size, CGNS_ENUMV(Structured), &Z));
    if (!ok) break;
    const std::size_t n = std::size_t(nv[0]) * std::size_t(nv[1]) * std::size_t(dim == 3 ? nv[2] : 1);
    std::array<std::vector<double>, 3> x;
    for (auto& c : x) c.assign(n, 0.0);
    for (int k = 0; k < (dim == 3 ? nv[2] : 1); ++k)
      for (int j = 0; j < nv[1]; ++j)
        for (int i = 0; i < nv[0]; ++i) {
          const std::size_t p = std::size_t(i + nv[0] * (j + nv[1] * k));
          x[0][p] = x0 + 0.5 * i, x[1][p] = 0.5 * j, x[2][p] = 0.5 * k;
        }
    x0 += 0.5 * (nv[0] - 1);
    for (int m = in.one_in(4) ? 1 + in.below(3) : 0; m > 0; --m) {  // damage some nodes
      const std::size_t p = std::size_t(in.below(int(n)));
      const int c = in.below(dim);
      switch (in.below(5)) {
        case 0: x[std::size_t(c)][p] += 0.01 * (int(in.byte()) - 128) / 128.0; break;
        case 1: x[std::size_t(c)][p] = std::numeric_limits<double>::quiet_NaN(); break;
        case 2: x[std::size_t(c)][p] = 1e300; break;
        case 3: x[std::size_t(c)][p] = -x[std::size_t(c)][p]; break;
        default: x[std::size_t(c)][p] = std::numeric_limits<double>::infinity(); break;
      }
    }
    static const char* cname[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    const int ncoord = in.one_in(10) ? in.below(dim) : dim;
    const bool single = in.one_in(6);
    for (int c = 0; c < ncoord; ++c) {
      int C = 0;
      if (single) {
        std::vector<float> f(x[std::size_t(c)].begin(), x[std::size_t(c)].end());
        call(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealSingle), cname[c], f.data(), &C));
      } else {
        call(cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), cname[c], x[std::size_t(c)].data(), &C));
      }
    }
    // BCs on the outer faces (the i faces between zones are interfaces), whole faces
    // unless a byte moves a range off or across the face, drops the BC or makes it a
    // point list; then a few extra BCs anywhere
    int nbc = 0;
    auto bc = [&](int axis, int side, bool anywhere) {
      cgsize_t r[6] = {};
      for (int d = 0; d < dim; ++d) {
        r[d] = 1, r[dim + d] = nv[d];
        if (d == axis) r[d] = r[dim + d] = side ? nv[d] : 1;
        if (anywhere || in.one_in(12)) r[d] = in.below(nv[d] + 3) - 1;
        if (anywhere || in.one_in(12)) r[dim + d] = in.below(nv[d] + 3) - 1;
      }
      const auto type = detail::fuzz_bc_types()[std::size_t(in.one_in(8) ? in.below(12) : in.below(7))];
      const std::string bn = "BC" + std::to_string(++nbc);
      int BC = 0;
      if (in.one_in(16))
        call(cg_boco_write(fn, B, Z, bn.c_str(), type, CGNS_ENUMV(PointList), 2, r, &BC));
      else
        call(cg_boco_write(fn, B, Z, bn.c_str(), type, CGNS_ENUMV(PointRange), 2, r, &BC));
      if (ok && fam && type == CGNS_ENUMV(FamilySpecified) && !in.one_in(4)) {
        call(cg_goto(fn, B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"));
        call(cg_famname_write(in.one_in(5) ? "nofamily" : "walls"));
      }
    };
    for (int axis = 0; axis < dim; ++axis)
      for (int side = 0; side < 2; ++side)
        if ((axis != 0 || (side == 0 ? z == 1 : z == nz)) && !in.one_in(24)) bc(axis, side, false);
    for (int extra = in.one_in(6) ? 1 + in.below(3) : 0; ok && extra > 0; --extra) bc(in.below(dim), in.below(2), true);
    // the 1-to-1 records of the i faces shared with the neighbours, right unless a byte
    // spoils a range, the transform or the donor; sometimes one left out
    for (int side = 0; side < 2 && ok; ++side) {
      const int nb = side ? z + 1 : z - 1;
      if (nb < 1 || nb > nz || in.one_in(16)) continue;
      cgsize_t r[6] = {}, dr[6] = {};
      int tr[3] = {1, 2, 3};
      for (int d = 0; d < dim; ++d) {
        r[d] = 1, r[dim + d] = nv[d], dr[d] = 1, dr[dim + d] = nv[d];
        if (d == 0) r[d] = r[dim + d] = side ? nv[0] : 1, dr[d] = dr[dim + d] = side ? 1 : 0;  // donor's i fixed below
        if (in.one_in(12)) r[d] = in.below(nv[d] + 2);
        if (in.one_in(12)) dr[dim + d] = in.below(nv[d] + 2);
        if (in.one_in(12)) tr[d] = in.below(7) - 3;
      }
      if (!side) dr[0] = dr[dim] = -1;  // the donor's imax: filled in once its size is known
      const std::string donor = in.one_in(16) ? "Nowhere" : "Zone" + std::to_string(nb);
      pending.push_back({Z, "Conn" + std::to_string(side), donor, nb, side, {}, {}, {tr[0], tr[1], tr[2]}});
      for (int q = 0; q < 6; ++q) pending.back().r[std::size_t(q)] = r[q], pending.back().dr[std::size_t(q)] = dr[q];
    }
    zone_nv.push_back(nv);
  }
  // the records toward a lower zone need that zone's imax: known now
  for (auto& c : pending) {
    if (!ok) break;
    for (int q = 0; q < 6; ++q)
      if (c.dr[std::size_t(q)] == -1) c.dr[std::size_t(q)] = zone_nv[std::size_t(c.donor_zone - 1)][0];
    int I = 0;
    call(cg_1to1_write(fn, B, c.zone, c.name.c_str(), c.donor.c_str(), c.r.data(), c.dr.data(), c.transform.data(), &I));
  }
  call(cg_close(fn));
  return ok;
}

template <int Dim>
void read_fuzz_cgns(const std::string& path) {
  auto g = read_cgns<Dim>(path);
  std::vector<halo_link> links;
  try {
    links = find_interfaces(g.blocks, g.patches);
  } catch (const interface_error& e) {
    throw input_error(path, "", std::string("grid connectivity:\n") + e.what());
  }
  check_cgns_connectivity(path, g, links);
  check_volumes(g.blocks);
}

}  // namespace detail

/// \brief One CGNS input. Returns whether the reader accepted the file (false also when
/// cgnslib refused to write what the bytes asked for: nothing to read then).
inline bool cgns_one(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    std::error_code ec;
    const std::filesystem::path shm("/dev/shm");
    const auto dir = std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
    return (dir / ("squall-fuzz-" + std::to_string(::getpid()) + ".cgns")).string();
  }();
  // removed at exit: /dev/shm is memory, and every CI replay would leave one behind
  struct remover {
    const std::string& p;
    ~remover() {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
  };
  static const remover cleanup{path};
  byte_source in(data, size);
  const bool hdf5 = size > 0 && data[size - 1] % 8 == 7;
  if (!detail::write_fuzz_cgns(in, path, hdf5)) return false;
  try {
    if (cgns_dimension(path) == 2)
      detail::read_fuzz_cgns<2>(path);
    else
      detail::read_fuzz_cgns<3>(path);
    return true;
  } catch (const input_error&) {
  }
  return false;
}

}  // namespace squall::fuzz
