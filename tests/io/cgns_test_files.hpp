#pragma once
/// \file
/// \brief Test utility: CGNS files written directly with the cgnslib mid-level API (not
/// through squall), so the reader is tested against the library's own layout.

#include <cgnslib.h>
#include <doctest/doctest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "squall/mesh/block.hpp"

namespace squall::test {

using range3 = std::array<int, 3>;

class cgns_out {
 public:
  cgns_out(const std::filesystem::path& p, int cell_dim, int phys_dim, int file_type = CG_FILE_HDF5)
      : m_dim(cell_dim) {
    REQUIRE(cg_set_file_type(file_type) == CG_OK);
    REQUIRE(cg_open(p.string().c_str(), CG_MODE_WRITE, &m_fn) == CG_OK);
    REQUIRE(cg_base_write(m_fn, "Base", cell_dim, phys_dim, &m_B) == CG_OK);
  }
  cgns_out(const cgns_out&) = delete;
  cgns_out& operator=(const cgns_out&) = delete;
  ~cgns_out() { close(); }
  void close() {
    if (m_fn >= 0) CHECK(cg_close(m_fn) == CG_OK);
    m_fn = -1;
  }
  int fn() const { return m_fn; }
  int base() const { return m_B; }

  /// A structured zone with the block's nodes; `n_coords` < Dim leaves the last ones out.
  template <int Dim>
  int zone(const std::string& name, const block<Dim>& b, int n_coords = Dim) {
    cgsize_t size[9] = {};
    for (int d = 0; d < Dim; ++d) {
      size[d] = b.n(d) + 1;
      size[Dim + d] = b.n(d);
    }
    int Z = 0, C = 0;
    REQUIRE(cg_zone_write(m_fn, m_B, name.c_str(), size, CGNS_ENUMV(Structured), &Z) == CG_OK);
    static const char* cn[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    for (int c = 0; c < n_coords; ++c)
      REQUIRE(cg_coord_write(m_fn, m_B, Z, CGNS_ENUMV(RealDouble), cn[c], b.coords(c).data(), &C) == CG_OK);
    return Z;
  }

  void bc(int Z, const std::string& name, CGNS_ENUMT(BCType_t) type, range3 lo, range3 hi) {
    cgsize_t r[6] = {};
    for (int d = 0; d < m_dim; ++d) {
      r[d] = lo[d];
      r[m_dim + d] = hi[d];
    }
    int BC = 0;
    REQUIRE(cg_boco_write(m_fn, m_B, Z, name.c_str(), type, CGNS_ENUMV(PointRange), 2, r, &BC) == CG_OK);
  }

  void one_to_one(int Z, const std::string& name, const std::string& donor, range3 lo, range3 hi, range3 dlo,
                  range3 dhi, range3 transform) {
    cgsize_t r[6] = {}, dr[6] = {};
    for (int d = 0; d < m_dim; ++d) {
      r[d] = lo[d];
      r[m_dim + d] = hi[d];
      dr[d] = dlo[d];
      dr[m_dim + d] = dhi[d];
    }
    int I = 0;
    REQUIRE(cg_1to1_write(m_fn, m_B, Z, name.c_str(), donor.c_str(), r, dr, transform.data(), &I) == CG_OK);
  }

 private:
  int m_dim = 3;
  int m_fn = -1, m_B = 0;
};

/// Exit status and output (both streams) of a shell command.
inline std::pair<int, std::string> run_command(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

}  // namespace squall::test
