// squall cla --wrt mach: the complex step in the Mach number, against a central finite
// difference of two real runs and against Ackeret's dCL/dM = -4 alpha M / (M^2 - 1)^(3/2).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "cli_runner.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
using namespace squall::program::test;

namespace {

std::string plate(double mach) {
  char m[64];
  std::snprintf(m, sizeof m, "%.17g", mach);
  return "[grid]\ngenerator = \"biconvex thickness=0 n_upstream=4 n_chord=8 n_downstream=4 n_normal=6\"\n"
         "[flow]\nmach = " + std::string(m) + "\nalpha_deg = 1.0\n[numerics]\ncfl = 1000.0\niterations = 400\n"
         "residual_drop = 13.0\n";
}

}  // namespace

TEST_CASE("cla --wrt mach: complex step = central difference of two real runs; Ackeret's slope") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("cla-mach");
  const double M = 2.0, h = 1e-4;
  write_text(dir / "c.toml", plate(M));
  write_text(dir / "hi.toml", plate(M + h));
  write_text(dir / "lo.toml", plate(M - h));
  auto r = cli({"cla", (dir / "c.toml").string(), "--wrt", "mach", "--out", (dir / "cs").string()});
  REQUIRE(r.status == 0);
  CHECK(r.out.find("per unit Mach number: CL_mach ") != std::string::npos);
  const std::string s = read_text(dir / "cs" / "summary.json");
  CHECK(s.find("\"wrt\": \"mach\"") != std::string::npos);
  CHECK(s.find("\"CLalpha\"") == std::string::npos);
  const double dcl = json_field(s, "CLmach"), dcd = json_field(s, "CDmach"), dcm = json_field(s, "CMmach");
  REQUIRE(cli({"run", (dir / "hi.toml").string(), "--out", (dir / "hi").string()}).status == 0);
  REQUIRE(cli({"run", (dir / "lo.toml").string(), "--out", (dir / "lo").string()}).status == 0);
  const std::string hi = read_text(dir / "hi" / "summary.json"), lo = read_text(dir / "lo" / "summary.json");
  auto fd = [&](const char* k) { return (json_field(hi, k) - json_field(lo, k)) / (2.0 * h); };
  MESSAGE("dCL/dM complex step " << dcl << ", central difference " << fd("CL"));
  CHECK(dcl == doctest::Approx(fd("CL")).epsilon(1e-6));
  CHECK(dcd == doctest::Approx(fd("CD")).epsilon(1e-6));
  CHECK(dcm == doctest::Approx(fd("CM")).epsilon(1e-6));
  // linear supersonic theory (a flat plate: CL = 4 alpha / beta): -4 alpha M / beta^3 =
  // -0.0268687 per unit M at M 2, alpha 1 deg; this 8-cell chord is within 3 % of it
  const double alpha = M_PI / 180.0, beta = std::sqrt(M * M - 1.0);
  CHECK(dcl == doctest::Approx(-4.0 * alpha * M / (beta * beta * beta)).epsilon(0.03));
  // an unknown input is a usage error naming the choices
  r = cli({"cla", (dir / "c.toml").string(), "--wrt", "gamma", "--out", (dir / "x").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("--wrt gamma: expected alpha, mach, gust_amplitude, mass, pitch_frequency or mode_frequency:N") != std::string::npos);
}
