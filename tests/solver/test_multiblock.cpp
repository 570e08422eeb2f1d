// One grid as one block and split into many: the converged solutions agree (the halo
// links carry the flux stencil across cuts exactly; only the LU-SGS path differs).
#include <doctest/doctest.h>

#include <cstring>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/split.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;

namespace {

template <int Dim>
force_coefficients<double> converge(const generated_grid<Dim>& g, double mach, double alpha_deg, int max_it,
                                    double& drop) {
  discretisation disc;
  disc.flux = flux_type::roe;
  steady_settings st;
  st.cfl = 200.0;
  euler_solver<Dim> s(g.blocks, g.patches, {mach, alpha_deg * M_PI / 180.0}, disc, st);
  double r0 = 0.0;
  for (int it = 1; it <= max_it; ++it) {
    const double r = s.iterate();
    if (it == 1) r0 = r;
    drop = std::log10(r0 / r);
    if (drop > 11.0) break;
  }
  reference_values<Dim> ref;
  ref.moment_centre[0] = 0.25;
  return s.forces(ref);
}

}  // namespace

TEST_CASE("a NACA 0012 O-grid split into 8 blocks converges to the single-block solution") {
  naca_ogrid_spec sp;
  sp.n_around = 64;
  sp.n_normal = 32;
  sp.farfield = 20.0;
  sp.first_cell = 4e-3;
  const auto one = naca4_ogrid(naca4::from_digits("0012"), sp);
  auto many = split_block(one, 0, 0, 4);  // 4 pieces around the airfoil
  for (int b = 3; b >= 0; --b) many = split_block(many, b, 1, 2);  // and 2 across
  REQUIRE(many.blocks.size() == 8);
  double d1 = 0.0, d8 = 0.0;
  const auto c1 = converge<2>(one, 0.5, 2.0, 3000, d1);
  const auto c8 = converge<2>(many, 0.5, 2.0, 3000, d8);
  MESSAGE("1 block: CL " << c1.CL << " CD " << c1.CD << " CM " << c1.CM << " (drop " << d1 << ")");
  MESSAGE("8 blocks: CL " << c8.CL << " CD " << c8.CD << " CM " << c8.CM << " (drop " << d8 << ")");
  MESSAGE("differences: CL " << c1.CL - c8.CL << ", CD " << c1.CD - c8.CD << ", CM " << c1.CM - c8.CM);
  CHECK(d1 > 11.0);
  CHECK(d8 > 11.0);
  CHECK(std::fabs(c1.CL - c8.CL) < 1e-10);
  CHECK(std::fabs(c1.CD - c8.CD) < 1e-10);
  CHECK(std::fabs(c1.CM - c8.CM) < 1e-10);
}

TEST_CASE("a 3D ramp split along every direction gives the single-block solution") {
  ramp_spec sp;
  sp.ni = 24;
  sp.nj = 12;
  const auto one = compression_ramp_3d(sp, 4, 0.2);
  auto many = split_block(one, 0, 0, 3);
  many = split_block(many, 1, 1, 2);
  many = split_block(many, 0, 2, 2);
  double d1 = 0.0, dn = 0.0;
  const auto c1 = converge<3>(one, 2.0, 0.0, 2000, d1);
  const auto cn = converge<3>(many, 2.0, 0.0, 2000, dn);
  // the extruded ramp's "up" is y: its normal force is CY
  MESSAGE(many.blocks.size() << " blocks: CY " << cn.CY << " CD " << cn.CD << " vs " << c1.CY << " " << c1.CD
                             << " (drops " << dn << ", " << d1 << ")");
  CHECK(d1 > 11.0);
  CHECK(dn > 11.0);
  CHECK(std::fabs(c1.CY) > 0.1);
  CHECK(std::fabs(c1.CY - cn.CY) < 1e-10);
  CHECK(std::fabs(c1.CD - cn.CD) < 1e-10);
  // CL is normal to the stream in x-z (zero here) and CM the moment about y: the drag's
  // arm is the half depth, so CM is not zero and must agree as well
  MESSAGE("CL " << cn.CL << " vs " << c1.CL << ", CM " << cn.CM << " vs " << c1.CM);
  CHECK(std::fabs(c1.CM) > 1e-3);
  CHECK(std::fabs(c1.CL - cn.CL) < 1e-10);
  CHECK(std::fabs(c1.CM - cn.CM) < 1e-10);
}

TEST_CASE("r(b) holds the R whose norm iterate() returned, per block, when R is kept") {
  // the M 0.9 stall probe (bench/sst_m0p9_probe.cpp) reads where the residual sits from it
  ramp_spec sp;
  sp.ni = 12;
  sp.nj = 6;
  auto g = split_block(compression_ramp_3d(sp, 3, 0.2), 0, 0, 2);
  euler_solver<3> s(g.blocks, g.patches, {2.0, 0.0}, discretisation{}, steady_settings{});
  s.keep_residual(true);
  for (int it = 0; it < 3; ++it) {
    const double r = s.iterate();
    double sum = 0.0;
    for (std::size_t b = 0; b < s.blocks().size(); ++b)
      s.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        const double x = s.r(b)(0, p) / s.blocks()[b].volume(p);
        sum += x * x;
      });
    CHECK(r > 0.0);
    CHECK(std::sqrt(sum / double(s.n_cells())) == doctest::Approx(r).epsilon(1e-13));
  }
}

TEST_CASE("dQ written over R: the iterations, norms and divergence errors of a solver keeping R, bit for bit") {
  ramp_spec sp;
  sp.ni = 12;
  sp.nj = 6;
  auto g = split_block(compression_ramp_3d(sp, 3, 0.2), 0, 0, 2);
  euler_solver<3> kept(g.blocks, g.patches, {2.0, 0.0}, discretisation{}, steady_settings{});
  euler_solver<3> over(g.blocks, g.patches, {2.0, 0.0}, discretisation{}, steady_settings{});
  kept.keep_residual(true);
  CHECK(kept.keeps_residual());
  CHECK(!over.keeps_residual());
  for (int it = 0; it < 4; ++it) CHECK(kept.iterate() == over.iterate());
  for (std::size_t b = 0; b < g.blocks.size(); ++b) CHECK(kept.q(b) == over.q(b));
  CHECK_THROWS_AS((void)over.r(0), std::logic_error);  // its storage holds dQ now
  CHECK_THROWS_AS((void)over.residual_max(), std::logic_error);
  CHECK(kept.residual_max() > 0.0);
  over.residual();
  kept.residual();
  for (std::size_t b = 0; b < g.blocks.size(); ++b) CHECK(kept.r(b) == over.r(b));
  // a negative density in the second block: R is not finite there, and the error (found
  // in an R recomputed after the sweeps overwrote it) names the same cell
  for (auto* s : {&kept, &over}) s->q(1)(0, g.blocks[1].idx(2, 1, 1)) = -1.0;
  std::string what[2];
  int block[2] = {-1, -1};
  for (int m = 0; m < 2; ++m) try {
      (m == 0 ? kept : over).iterate();
    } catch (const divergence_error& e) {
      what[m] = e.what();
      block[m] = e.block;
    }
  MESSAGE(what[1]);
  CHECK(what[1].find("the residual is not finite") != std::string::npos);
  CHECK(what[0] == what[1]);
  CHECK(block[0] == 1);
  CHECK(block[1] == 1);
  for (std::size_t b = 0; b < g.blocks.size(); ++b) {  // bitwise: R holds NaNs now
    const auto x = kept.r(b).raw(), y = over.r(b).raw();
    CHECK(std::memcmp(x.data(), y.data(), x.size_bytes()) == 0);
  }
}
