// [gust] direction_deg (the gust's roll about the flight path) and subiterations.csv
// (the Newton subiteration residuals of every physical step, Eq. 2).
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "case_parser.hpp"
#include "cli_runner.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
using namespace squall::program::test;

namespace {

// a symmetric section at alpha 0 on a grid mirrored about y = 0: a gust from below is
// the mirror image of the same gust from above. The two blocks' LU-SGS sweeps are not
// mirror images of each other, so the two runs agree to the subiterations' convergence
// (30 of them: 5e-7 in CL, 2e-5 of the peak; 12 give 2.3e-4), not to round-off
const std::string head =
    "[grid]\ngenerator = \"biconvex thickness=0.04 n_upstream=4 n_chord=12 n_downstream=6 n_normal=8\"\n"
    "[flow]\nmach = 2.0\nalpha_deg = 0.0\n[numerics]\niterations = 300\nresidual_drop = 8.0\n"
    "[run]\nanalysis = \"unsteady\"\n[unsteady]\ndt = 0.2\nsteps = 6\nsubiterations = 30\n"
    "[dynamics]\nmethod = \"fixed\"\n[gust]\ntype = \"sharp-edged\"\namplitude = 0.02\nfront_x = -0.5\n";

}  // namespace

TEST_CASE("a gust from below is the mirror of the gust from above; 2D refuses a lateral gust") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("direction");
  write_text(dir / "up.toml", head);
  write_text(dir / "down.toml", head + "direction_deg = 180.0\n");
  write_text(dir / "side.toml", head + "direction_deg = 90.0\n");
  auto r = cli({"run", (dir / "up.toml").string(), "--out", (dir / "up").string()});
  REQUIRE(r.status == 0);
  r = cli({"run", (dir / "down.toml").string(), "--out", (dir / "down").string()});
  REQUIRE(r.status == 0);
  std::string hu, hd;
  const auto up = read_csv(dir / "up" / "history.csv", hu);
  const auto down = read_csv(dir / "down" / "history.csv", hd);
  REQUIRE(up.size() == 7);
  REQUIRE(down.size() == up.size());
  // columns t,w_gust,z,zdot,alpha_motion,dn,CL,...: w_gust is the speed along the gust's
  // own direction, the same profile both ways; the lift changes sign
  double peak = 0.0;
  for (std::size_t k = 0; k < up.size(); ++k) {
    CHECK(down[k][1] == up[k][1]);
    peak = std::max(peak, std::fabs(up[k][6]));
  }
  for (std::size_t k = 0; k < up.size(); ++k) CHECK(std::fabs(down[k][6] + up[k][6]) < 1e-4 * peak);
  CHECK(peak > 1e-2);  // the gust did reach the airfoil: the mirror check has a lift to mirror
  // a 2D grid has no lateral direction: exit 2 naming the key, before the steady start
  r = cli({"run", (dir / "side.toml").string(), "--out", (dir / "side").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("side.toml:21: [gust] direction_deg = 90:") != std::string::npos);
  CHECK(r.err.find("expected 0 (up) or 180 (down)") != std::string::npos);
  CHECK(r.out.find("steady:") == std::string::npos);
  // run.log keeps what the run printed, and ends with its error
  CHECK(read_text(dir / "up" / "run.log").find("fixed step 6/6") != std::string::npos);
  const std::string side_log = read_text(dir / "side" / "run.log");
  CHECK(side_log.rfind(r.out, 0) == 0);
  CHECK(side_log.find("squall: error: ") != std::string::npos);
  CHECK(side_log.find("[gust] direction_deg = 90: a 2D grid has only the vertical gust") != std::string::npos);
  // out of range is a parse error naming the line
  const std::string e = case_error_of(head + "direction_deg = 200.0\n");
  CHECK(e.find("case.toml:21") != std::string::npos);
  CHECK(e.find("direction_deg") != std::string::npos);
  CHECK(e.find("-180 to 180") != std::string::npos);
}

TEST_CASE("subiterations.csv holds every subiteration of every step, and the Newton iteration converges") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("subiterations");
  write_text(dir / "c.toml", head);
  const auto r = cli({"run", (dir / "c.toml").string(), "--out", (dir / "o").string()});
  REQUIRE(r.status == 0);
  CHECK(read_text(dir / "o" / "run.log") == r.out);  // the log is what the run printed
  // a flow run draws the paper's Fig. 3 beside history.png: CN, CA and CM of history.csv
  CHECK(is_png(dir / "o" / "forces.png"));
  const std::string gp = read_text(dir / "o" / "forces.gp");
  for (const char* c : {"'CN'", "'CA'", "'CM'", "'history.csv'"}) CHECK(gp.find(c) != std::string::npos);
  CHECK(r.out.find("forces.png") == std::string::npos);  // (plot_history warns naming the file)
  std::string header;
  const auto rows = read_csv(dir / "o" / "subiterations.csv", header);
  CHECK(header == "step,t,subiteration,residual");
  REQUIRE(rows.size() == 6 * 30);
  std::string hh;
  const auto hist = read_csv(dir / "o" / "history.csv", hh);
  double worst = 1e300;
  for (int n = 1; n <= 6; ++n) {
    const auto* first = &rows[std::size_t(n - 1) * 30];
    for (int s = 0; s < 30; ++s) {
      CHECK(first[s][0] == n);
      CHECK(first[s][2] == s + 1);
      CHECK(first[s][1] == hist[std::size_t(n)][0]);  // the step's time as in history.csv
      CHECK(first[s][3] > 0.0);
    }
    // each step's subiterations reduce its residual (Newton on Eq. 2); the steps the gust
    // front crosses (t >= 0.6) start far from their solution and drop most: measured
    // 0.72, 1.08 before the front and 2.79, 3.01, 2.84, 2.79 orders in it
    const double drop = std::log10(first[0][3] / first[29][3]);
    CHECK(drop > (n >= 3 ? 2.5 : 0.5));
    worst = std::min(worst, drop);
  }
  const std::string summary = read_text(dir / "o" / "summary.json");
  const auto at = summary.find("\"subiteration_drop_min\":");
  REQUIRE(at != std::string::npos);
  const double reported = std::stod(summary.substr(summary.find(':', at) + 1));
  CHECK(reported == doctest::Approx(worst).epsilon(1e-12));
}
