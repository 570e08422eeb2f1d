// A run whose state turns non-physical (NaN, or density or pressure <= 0) exits 3 with
// a message naming the iteration (and physical step), block and cell, and leaves the last
// good state in flow.vtm (design.md: exit statuses).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
using namespace squall::program::test;

namespace {

// The values of the cell array `name` of a block's .vts (ASCII DataArray; found by hand:
// std::regex recurses per character and overflows the stack on a large array)
std::vector<double> vts_array(const std::string& vts, const std::string& name) {
  std::vector<double> v;
  const auto at = vts.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return v;
  const auto begin = vts.find('>', at), end = vts.find("</DataArray>", at);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return v;
  std::istringstream in(vts.substr(begin + 1, end - begin - 1));
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// A 4 % biconvex airfoil at M 6 and 8 deg, third order with no limiter at CFL 1000: the
// expansion over the upper surface overshoots to a negative pressure in the third
// iteration (measured: block 2, cell (56, 1), p = -0.00129 against p_inf = 0.0198, on 1, 2
// and 3 threads alike)
const std::string steady =
    "[grid]\ngenerator = \"biconvex thickness=0.04\"\n[flow]\nmach = 6.0\nalpha_deg = 8.0\n"
    "[numerics]\ncfl = 1000\nlimiter = \"none\"\niterations = 300\n";

// M 3, alpha 0, converged start; then a sharp-edged gust of w0 = V/2 at dt 0.5 with no
// limiter: NaN in the second physical step
const std::string unsteady =
    "[grid]\ngenerator = \"biconvex thickness=0.04\"\n[flow]\nmach = 3.0\nalpha_deg = 0.0\n"
    "[numerics]\ncfl = 100\nlimiter = \"none\"\niterations = 200\nresidual_drop = 6\n"
    "[run]\nanalysis = \"unsteady\"\n[unsteady]\ndt = 0.5\nsteps = 6\nsubiterations = 3\n"
    "[dynamics]\nmethod = \"fixed\"\n[gust]\ntype = \"sharp-edged\"\namplitude = 0.5\nfront_x = -0.5\n";

/// Runs case `text` (written as NAME.toml in dir) into dir/NAME, which must exit 3 with
/// the divergence message matching `what` (its groups in m); run.log must end with that
/// message as the console printed it, after what the run printed before. Returns the
/// output folder.
std::filesystem::path run_diverging(const std::filesystem::path& dir, const std::string& name,
                                    const std::string& text, const std::regex& what, std::string& err,
                                    std::smatch& m) {
  write_text(dir / (name + ".toml"), text);
  const auto out = dir / name;
  const auto r = cli({"run", (dir / (name + ".toml")).string(), "--out", out.string()});
  CHECK(r.status == 3);
  err = r.err;
  INFO(err);
  REQUIRE(std::regex_match(err, m, what));
  const std::string log = read_text(out / "run.log");
  CHECK(log.size() > err.size());  // what the run printed before it
  CHECK(ends_with(log, err));
  return out;
}

}  // namespace

TEST_CASE("a steady run that diverges exits 3 naming iteration, block and cell, with the last good state written") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("diverged_steady");
  std::string err;
  std::smatch m;
  const std::regex what("^squall: diverged: the solution diverged at iteration ([0-9]+), block ([0-9]+) cell \\(([0-9]+),([0-9]+)\\): "
                        "density [-0-9.e]+, pressure (-[0-9.e]+|-?nan); the last good state is in (.*)\n$");
  const auto out = run_diverging(dir, "s", steady, what, err, m);
  INFO(err);
  const int it = std::stoi(m[1].str());
  CHECK(it >= 2);  // so the last good state is not the free stream
  CHECK(m[6].str() == (out / "flow.vtm").string());
  // convergence.csv holds the iterations before the bad one
  std::string header;
  const auto rows = read_csv(out / "convergence.csv", header);
  CHECK(header == "iteration,residual,CL,CD,CM");
  REQUIRE(rows.size() == std::size_t(it - 1));
  CHECK(rows.back()[0] == it - 1);
  // the last good state: both blocks, every pressure and density positive and finite, and
  // no longer the free stream (the flow has moved in it - 1 iterations)
  const std::string vtm = read_text(out / "flow.vtm");
  CHECK(vtm.find("vtkMultiBlockDataSet") != std::string::npos);
  double p_min = 1e300, p_max = -1e300;
  for (int b = 1; b <= 2; ++b) {
    const std::string vts = read_text(out / "flow_blocks" / ("block_" + std::to_string(b) + ".vts"));
    const auto p = vts_array(vts, "pressure"), rho = vts_array(vts, "density");
    REQUIRE(p.size() == 2560);
    REQUIRE(rho.size() == p.size());
    for (std::size_t c = 0; c < p.size(); ++c) {
      CHECK((std::isfinite(p[c]) && p[c] > 0.0));
      CHECK((std::isfinite(rho[c]) && rho[c] > 0.0));
      p_min = std::min(p_min, p[c]);
      p_max = std::max(p_max, p[c]);
    }
  }
  CHECK(p_max > 1.5 * p_min);
  CHECK(!read_text(out / "wall.vtm").empty());
}

TEST_CASE("an unsteady run that diverges exits 3 naming the physical step, with the history so far") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("diverged_unsteady");
  std::string err;
  std::smatch m;
  const std::regex what("^squall: diverged: the solution diverged at iteration [0-9]+, block [0-9]+ cell \\([0-9]+,[0-9]+\\): "
                        "density .*, pressure .* \\(fixed, physical step ([0-9]+)\\); the last good state is in (.*)\n$");
  const auto out = run_diverging(dir, "u", unsteady, what, err, m);
  INFO(err);
  const int step = std::stoi(m[1].str());
  CHECK(step >= 2);
  CHECK(m[2].str() == (out / "flow.vtm").string());
  // the history up to the last good step (t = 0 and each step done)
  std::string header;
  const auto rows = read_csv(out / "history_fixed.csv", header);
  CHECK(header.rfind("t,w_gust,z,zdot,alpha_motion,dn,CL,CD,CM,CN,CA", 0) == 0);
  REQUIRE(rows.size() == std::size_t(step));
  CHECK(rows.back()[0] == doctest::Approx(0.5 * (step - 1)));
  for (const auto& row : rows)
    for (const double x : row) CHECK(std::isfinite(x));
  const std::string vts = read_text(out / "flow_blocks" / "block_2.vts");
  const auto p = vts_array(vts, "pressure");
  REQUIRE(!p.empty());
  for (const double x : p) CHECK((std::isfinite(x) && x > 0.0));
  CHECK(!read_text(out / "wall.vtm").empty());
}
