// CGNS grids: files made with cgnslib itself (2D and 3D, several zones, re-indexed
// neighbours, boundary conditions, 1-to-1 records whose transforms were derived by hand
// from SIDS section 8.2), read back and cross-checked; bad files refused with messages
// that name file, zone and what was expected.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <unistd.h>

#include "cgns_test_files.hpp"
#include "solver/mapped_grid.hpp"
#include "solver/reindex.hpp"
#include "squall/io/cgns.hpp"

using namespace squall;
using test::cgns_out;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::current_path() / ("cgns-scratch-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

template <int Dim>
bool same_nodes(const block<Dim>& a, const block<Dim>& b) {
  if (a.n_cells() != b.n_cells()) return false;
  for (int c = 0; c < Dim; ++c)
    if (a.coords(c) != b.coords(c)) return false;
  return true;
}

bool has_patch(const std::vector<bc_patch>& ps, const bc_patch& p) {
  return std::any_of(ps.begin(), ps.end(), [&](const bc_patch& q) {
    return q.block == p.block && q.face == p.face && q.cells == p.cells && q.type == p.type;
  });
}

/// 2D: zone A = [0,1]^2 (4 x 3 cells) and zone D, its right neighbour turned by 180
/// degrees in index space (i' = 4 - i, j' = 3 - j): A's imax meets D's imax, with
/// transform (-1, -2) both ways. `d_transform` and `d_record` spoil D's record.
struct two_zones_2d {
  block<2> A = test::mapped_block<2>({4, 3, 1}, {0.0, 0.0}, {1.0, 1.0}, 0.03);
  block<2> D;
  two_zones_2d() {
    const auto C = test::mapped_block<2>({4, 3, 1}, {1.0, 0.0}, {1.0, 1.0}, 0.03);
    D = block<2>({4, 3, 1});
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 4; ++i) D.set_node(i, j, 0, C.node(4 - i, 3 - j));
    D.compute_metrics();
  }
  void write(const std::filesystem::path& p, test::range3 a_transform = {-1, -2, 0}, bool d_record = true,
             test::range3 a_dlo = {5, 4, 0}, test::range3 a_dhi = {5, 1, 0}, int file_type = CG_FILE_HDF5) const {
    cgns_out f(p, 2, 2, file_type);
    const int za = f.zone("A", A), zd = f.zone("D", D);
    f.bc(za, "inflow", CGNS_ENUMV(BCFarfield), {1, 1}, {1, 4});
    f.bc(za, "plate", CGNS_ENUMV(BCWallInviscid), {1, 1}, {3, 1});
    f.bc(za, "mirror", CGNS_ENUMV(BCSymmetryPlane), {3, 1}, {5, 1});
    f.bc(za, "top", CGNS_ENUMV(BCInflowSupersonic), {1, 4}, {5, 4});
    f.bc(zd, "out", CGNS_ENUMV(BCOutflowSupersonic), {1, 4}, {1, 1});  // range given backwards
    f.bc(zd, "upper", CGNS_ENUMV(BCExtrapolate), {1, 1}, {5, 1});
    f.bc(zd, "lower", CGNS_ENUMV(BCWallViscous), {1, 4}, {5, 4});
    // A's node (5, j) is D's node (5, 5 - j)
    f.one_to_one(za, "A_to_D", "D", {5, 1}, {5, 4}, a_dlo, a_dhi, a_transform);
    if (d_record) f.one_to_one(zd, "D_to_A", "A", {5, 1}, {5, 4}, {5, 4}, {5, 1}, {-1, -2, 0});
  }
};

}  // namespace

TEST_CASE("2D: zones, boundary conditions and 1-to-1 records of a cgnslib file") {
  const two_zones_2d g;
  const auto p = scratch("two_2d.cgns");
  g.write(p);
  CHECK(has_cgns_signature(p));
  CHECK(detect_grid_format(p) == grid_file_format::cgns);
  CHECK(cgns_dimension(p) == 2);
  const auto r = read_cgns<2>(p);
  REQUIRE(r.blocks.size() == 2);
  CHECK(r.blocks[0].name() == "A");
  CHECK(r.blocks[1].name() == "D");
  CHECK(same_nodes(r.blocks[0], g.A));
  CHECK(same_nodes(r.blocks[1], g.D));
  REQUIRE(r.patches.size() == 7);
  using P = bc_patch;
  CHECK(has_patch(r.patches, P{0, {0, 0}, {{{0, 2}, {0, -1}}}, bc_type::farfield}));
  CHECK(has_patch(r.patches, P{0, {1, 0}, {{{0, 1}, {0, -1}}}, bc_type::wall}));
  CHECK(has_patch(r.patches, P{0, {1, 0}, {{{2, 3}, {0, -1}}}, bc_type::symmetry}));
  CHECK(has_patch(r.patches, P{0, {1, 1}, {{{0, 3}, {0, -1}}}, bc_type::supersonic_inflow}));
  CHECK(has_patch(r.patches, P{1, {0, 0}, {{{0, 2}, {0, -1}}}, bc_type::supersonic_outflow}));
  CHECK(has_patch(r.patches, P{1, {1, 0}, {{{0, 3}, {0, -1}}}, bc_type::extrapolate}));
  CHECK(has_patch(r.patches, P{1, {1, 1}, {{{0, 3}, {0, -1}}}, bc_type::wall}));
  REQUIRE(r.connections.size() == 2);
  CHECK(r.connections[0].donor == 1);
  CHECK(r.connections[0].transform[0] == -1);
  CHECK(r.connections[0].transform[1] == -2);
  CHECK(r.connections[0].donor_range[0] == std::array<int, 3>{5, 4, 1});
  const auto links = find_interfaces(r.blocks, r.patches);
  CHECK(links.size() == 2u * 2 * 3);
  CHECK_NOTHROW(check_cgns_connectivity(p.string(), r, links));
}

TEST_CASE("2D: the same grid in an ADF container (cgnslib 3.4's signature, high bits set) is read alike") {
  const two_zones_2d g;
  const auto p = scratch("two_2d.adf.cgns");
  g.write(p, {-1, -2, 0}, true, {5, 4, 0}, {5, 1, 0}, CG_FILE_ADF);
  std::ifstream raw(p, std::ios::binary);
  char head[4] = {};
  raw.read(head, 4);
  // what this libcgns writes: "@(#)" with the high bit of each byte set
  CHECK((static_cast<unsigned char>(head[0]) & 0x7fu) == '@');
  CHECK(has_cgns_signature(p));
  CHECK(detect_grid_format(p) == grid_file_format::cgns);
  CHECK(cgns_dimension(p) == 2);
  const auto r = read_cgns<2>(p);
  REQUIRE(r.blocks.size() == 2);
  CHECK(same_nodes(r.blocks[0], g.A));
  CHECK(same_nodes(r.blocks[1], g.D));
  CHECK(r.patches.size() == 7);
  CHECK(r.connections.size() == 2);
  REQUIRE(cg_set_file_type(CG_FILE_HDF5) == CG_OK);
}

TEST_CASE("2D: a record whose transform disagrees with the points is an error naming zones and ranges") {
  const two_zones_2d g;
  const auto p = scratch("wrong_2d.cgns");
  g.write(p, {-1, 2, 0}, true, {5, 1, 0}, {5, 4, 0});  // claims D's j runs with A's
  const auto r = read_cgns<2>(p);
  const auto links = find_interfaces(r.blocks, r.patches);
  try {
    check_cgns_connectivity(p.string(), r, links);
    FAIL("expected a cgns_error");
  } catch (const cgns_error& e) {
    const std::string m = e.what();
    MESSAGE(m);
    CHECK(m.find(p.string()) == 0);
    CHECK(m.find("zone 'A' GridConnectivity1to1 'A_to_D' PointRange (5,1)-(5,4) to zone 'D' PointRangeDonor (5,1)-(5,4)") != std::string::npos);
    CHECK(m.find("face cell (4,1) matches zone 'D' cell (4,3) by its points, but the record gives zone 'D' cell (4,1) "
                 "(2 of 3 face cells disagree)") != std::string::npos);
    CHECK(m.find("'D_to_A'") == std::string::npos);  // D's own record is right
  }
  g.write(p, {-1, -2, 0}, false);  // D's side has no record
  const auto r2 = read_cgns<2>(p);
  try {
    check_cgns_connectivity(p.string(), r2, find_interfaces(r2.blocks, r2.patches));
    FAIL("expected a cgns_error");
  } catch (const cgns_error& e) {
    const std::string m = e.what();
    MESSAGE(m);
    CHECK(m.find("zone 'D' face imax: 3 face cells (first (4,1)) match another face by their points, but no "
                 "GridConnectivity1to1 of the file describes them") != std::string::npos);
  }
}

TEST_CASE("3D: three zones, one re-indexed (i' = j, j' = k, k' = i, i' and j' reversed)") {
  const auto A = test::mapped_block<3>({3, 2, 2}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0.03);
  const auto C = test::mapped_block<3>({3, 2, 2}, {1.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0.03);
  const auto E = test::mapped_block<3>({3, 2, 2}, {0.0, 1.0, 0.0}, {1.0, 1.0, 1.0}, 0.03);
  const test::orientation o{{1, 2, 0}, {true, true, false}};
  REQUIRE(o.handedness(3) == 1);
  const auto D = test::reindex(C, o);  // 2 x 2 x 3 cells: 3 x 3 x 4 nodes
  const auto p = scratch("three_3d.cgns");
  {
    cgns_out f(p, 3, 3);
    const int za = f.zone("A", A), zd = f.zone("D", D), ze = f.zone("E", E);
    f.bc(za, "a_in", CGNS_ENUMV(BCFarfield), {1, 1, 1}, {1, 3, 3});
    f.bc(za, "a_wall", CGNS_ENUMV(BCWall), {1, 1, 1}, {4, 1, 3});
    f.bc(za, "a_k0", CGNS_ENUMV(BCSymmetryPlane), {1, 1, 1}, {4, 3, 1});
    f.bc(za, "a_k1", CGNS_ENUMV(BCSymmetryPlane), {1, 1, 3}, {4, 3, 3});
    f.bc(zd, "d_top", CGNS_ENUMV(BCFarfield), {1, 1, 1}, {1, 3, 4});   // C's jmax
    f.bc(zd, "d_wall", CGNS_ENUMV(BCWall), {3, 1, 1}, {3, 3, 4});      // C's jmin
    f.bc(zd, "d_k0", CGNS_ENUMV(BCSymmetryPlane), {1, 1, 1}, {3, 1, 4});  // C's kmax
    f.bc(zd, "d_k1", CGNS_ENUMV(BCSymmetryPlane), {1, 3, 1}, {3, 3, 4});  // C's kmin
    f.bc(zd, "d_out", CGNS_ENUMV(BCOutflowSupersonic), {1, 1, 4}, {3, 3, 4});  // C's imax
    f.bc(ze, "e_in", CGNS_ENUMV(BCFarfield), {1, 1, 1}, {1, 3, 3});
    f.bc(ze, "e_out", CGNS_ENUMV(BCExtrapolate), {4, 1, 1}, {4, 3, 3});
    f.bc(ze, "e_top", CGNS_ENUMV(BCFarfield), {1, 3, 1}, {4, 3, 3});
    f.bc(ze, "e_k0", CGNS_ENUMV(BCSymmetryPlane), {1, 1, 1}, {4, 3, 1});
    f.bc(ze, "e_k1", CGNS_ENUMV(BCSymmetryPlane), {1, 1, 3}, {4, 3, 3});
    // A's imax node (4, j, k) is C's (1, j, k), D's (4 - j, 4 - k, 1)
    f.one_to_one(za, "A_D", "D", {4, 1, 1}, {4, 3, 3}, {3, 3, 1}, {1, 1, 1}, {3, -1, -2});
    f.one_to_one(zd, "D_A", "A", {1, 1, 1}, {3, 3, 1}, {4, 3, 3}, {4, 1, 1}, {-2, -3, 1});
    f.one_to_one(za, "A_E", "E", {1, 3, 1}, {4, 3, 3}, {1, 1, 1}, {4, 1, 3}, {1, 2, 3});
    f.one_to_one(ze, "E_A", "A", {1, 1, 1}, {4, 1, 3}, {1, 3, 1}, {4, 3, 3}, {1, 2, 3});
  }
  CHECK(cgns_dimension(p) == 3);
  const auto r = read_cgns<3>(p);
  REQUIRE(r.blocks.size() == 3);
  CHECK(same_nodes(r.blocks[0], A));
  CHECK(same_nodes(r.blocks[1], D));
  CHECK(same_nodes(r.blocks[2], E));
  CHECK(r.patches.size() == 14);
  CHECK(has_patch(r.patches, {1, {0, 1}, {{{0, 1}, {0, 2}}}, bc_type::wall}));
  CHECK(has_patch(r.patches, {1, {2, 1}, {{{0, 1}, {0, 1}}}, bc_type::supersonic_outflow}));
  CHECK(r.connections.size() == 4);
  const auto links = find_interfaces(r.blocks, r.patches);
  CHECK(links.size() == 2u * (4 + 4 + 6 + 6));  // A-D: 2 x 2 face cells a side; A-E: 3 x 2
  CHECK_NOTHROW(check_cgns_connectivity(p.string(), r, links));
}

TEST_CASE("FamilySpecified boundary conditions take their family's FamilyBC type") {
  const auto B = test::mapped_block<2>({2, 2, 1}, {0.0, 0.0}, {1.0, 1.0}, 0.0);
  const auto p = scratch("family.cgns");
  auto write = [&](bool with_fambc) {
    cgns_out f(p, 2, 2);
    int F = 0, BC = 0;
    REQUIRE(cg_family_write(f.fn(), f.base(), "Wing", &F) == CG_OK);
    if (with_fambc) REQUIRE(cg_fambc_write(f.fn(), f.base(), F, "FamBC", CGNS_ENUMV(BCWallViscous), &BC) == CG_OK);
    const int Z = f.zone("Z1", B);
    f.bc(Z, "skin", CGNS_ENUMV(FamilySpecified), {1, 1}, {3, 1});
    REQUIRE(cg_goto(f.fn(), f.base(), "Zone_t", Z, "ZoneBC_t", 1, "BC_t", 1, "end") == CG_OK);
    REQUIRE(cg_famname_write("Wing") == CG_OK);
  };
  write(true);
  const auto r = read_cgns<2>(p);
  REQUIRE(r.patches.size() == 1);
  CHECK(r.patches[0].type == bc_type::wall);
  CHECK(r.patches[0].face == block_face{1, 0});
  write(false);
  try {
    read_cgns<2>(p);
    FAIL("expected a cgns_error");
  } catch (const cgns_error& e) {
    CHECK(std::string(e.what()).find("zone 'Z1' (block 1), BC_t 'skin': family 'Wing' has no FamilyBC") != std::string::npos);
  }
}

namespace {

/// The message of the cgns_error reading `p` throws ("" when it does not throw).
std::string read_error(const std::filesystem::path& p) {
  try {
    if (cgns_dimension(p) == 2) read_cgns<2>(p);
    else read_cgns<3>(p);
  } catch (const cgns_error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("bad CGNS files: exit-2 errors naming file, zone and what was expected") {
  const auto B = test::mapped_block<2>({2, 2, 1}, {0.0, 0.0}, {1.0, 1.0}, 0.0);
  const auto p = scratch("bad.cgns");
  auto expect = [&](const std::string& what) {
    const auto m = read_error(p);
    INFO(m);
    CHECK(m.find(p.string()) == 0);
    CHECK(m.find(what) != std::string::npos);
  };
  {
    cgns_out f(p, 2, 2);
    cgsize_t size[3] = {9, 4, 0};
    int Z = 0;
    REQUIRE(cg_zone_write(f.fn(), f.base(), "tri", size, CGNS_ENUMV(Unstructured), &Z) == CG_OK);
  }
  expect("zone 'tri' (block 1): zone type Unstructured (expected Structured");
  {
    cgns_out f(p, 2, 2);
    f.zone("Z1", B, 1);
  }
  expect("zone 'Z1' (block 1): no CoordinateY in GridCoordinates (expected Cartesian coordinates CoordinateX, CoordinateY)");
  {
    cgns_out f(p, 2, 2);
    const int Z = f.zone("Z1", B);
    f.bc(Z, "in", CGNS_ENUMV(BCInflow), {1, 1}, {1, 3});
  }
  expect("zone 'Z1' (block 1), BC_t 'in': boundary type BCInflow (expected BCWall");
  {
    cgns_out f(p, 2, 2);
    const int Z = f.zone("Z1", B);
    f.bc(Z, "mid", CGNS_ENUMV(BCWall), {2, 1}, {2, 3});
  }
  expect("zone 'Z1' (block 1), BC_t 'mid', PointRange (2,1)-(2,3): index i is constant at 2, which is not a zone face");
  {
    cgns_out f(p, 2, 2);
    const int Z = f.zone("Z1", B);
    f.one_to_one(Z, "c", "nowhere", {3, 1}, {3, 3}, {1, 1}, {1, 3}, {1, 2, 0});
  }
  expect("zone 'Z1' (block 1), GridConnectivity1to1 'c': donor zone 'nowhere' is not a zone of the base");
  {
    cgns_out f(p, 2, 2);
    const int Z = f.zone("Z1", B);
    f.one_to_one(Z, "per", "Z1", {1, 1}, {1, 3}, {3, 1}, {3, 3}, {1, 2, 0});
    const float centre[3] = {0, 0, 0}, angle[3] = {0, 0, 0}, shift[3] = {1, 0, 0};
    REQUIRE(cg_1to1_periodic_write(f.fn(), f.base(), Z, 1, centre, angle, shift) == CG_OK);
  }
  expect("zone 'Z1' (block 1), GridConnectivity1to1 'per': periodic connectivity (GridConnectivityProperty Periodic) is not read");
  {
    cgns_out f(p, 2, 2);
    f.zone("Z1", B);
  }
  try {
    read_cgns<3>(p);
    FAIL("expected a cgns_error");
  } catch (const cgns_error& e) {
    CHECK(std::string(e.what()).find("CellDimension 2, but a 3D grid was expected") != std::string::npos);
  }
  // not CGNS at all, and HDF5's signature followed by rubbish
  { std::ofstream(p) << "1\n3 2\n0 1 2 0 1 2\n0 0 0 1 1 1\n"; }
  CHECK(detect_grid_format(p) == grid_file_format::plot3d);
  expect("not a CGNS file (expected the HDF5 or ADF signature at its start)");
  {
    std::ofstream o(p, std::ios::binary);
    o.write("\x89HDF\r\n\x1a\n", 8);
    for (int n = 0; n < 200; ++n) o << "rubbish ";
  }
  CHECK(detect_grid_format(p) == grid_file_format::cgns);
  expect("cannot open as CGNS");
  expect("");  // and names the file first
  std::filesystem::remove(p);
  expect("no such file");
}
