/// \file
/// \brief The command line: parsing, and run_cli's exit statuses and messages (command_line.hpp, cli.hpp).

#include <doctest/doctest.h>

#include <algorithm>

#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "cli_runner.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
using namespace squall::program::test;
namespace fs = std::filesystem;

namespace {
cli_options parse(std::vector<std::string> args) { return parse_command_line(args); }
std::string usage_message(std::vector<std::string> args) {
  try {
    parse(args);
  } catch (const usage_error& e) {
    return e.what();
  }
  FAIL("no usage_error");
  return {};
}
}  // namespace

TEST_CASE("parse_command_line: commands and options") {
  auto o = parse({"run", "c.toml", "--out", "o", "--threads=4", "--restart", "ck.bin", "--force"});
  CHECK(o.command == "run");
  CHECK(o.case_spec == "c.toml");
  CHECK(o.out == fs::path("o"));
  CHECK(o.threads == 4);
  CHECK(o.restart == fs::path("ck.bin"));
  CHECK(o.force);
  o = parse({"run"});
  CHECK(o.case_spec.empty());
  CHECK_FALSE(o.out);
  CHECK(o.threads == 0);
  CHECK_FALSE(o.force);
  o = parse({"grid", "wedge", "ni=65", "nj=33", "--out", "g.xyz"});
  CHECK(o.grid_kind == "wedge");
  CHECK(o.grid_params == std::map<std::string, std::string>{{"ni", "65"}, {"nj", "33"}});
  CHECK(parse({"--help"}).command == "help");
  CHECK(parse({"run", "--help"}).command == "help");
  CHECK(parse({"--version"}).command == "version");
  CHECK(parse({"check", "builtin:x"}).case_spec == "builtin:x");
}

TEST_CASE("parse_command_line: errors name the argument") {
  CHECK(usage_message({"frob"}) == "unknown command frob; expected run, check, cla, grid or list");
  CHECK(usage_message({"--frob"}) == "unknown option --frob (a command comes first)");
  CHECK(usage_message({"run", "--frob"}).find("run: unknown option --frob; expected --out") == 0);
  CHECK(usage_message({"check", "--out", "x", "c.toml"}) == "check: unknown option --out (it takes none)");
  CHECK(usage_message({"run", "--threads", "zero"}) == "--threads zero: expected a thread count 1 .. 4096");
  CHECK(usage_message({"run", "--threads", "0"}) == "--threads 0: expected a thread count 1 .. 4096");
  CHECK(usage_message({"run", "--out"}) == "--out needs a value");
  CHECK(usage_message({"run", "--out=", "c"}) == "--out needs a non-empty value");
  CHECK(usage_message({"run", "--out", "a", "--out", "b"}) == "--out given twice");
  CHECK(usage_message({"run", "--force=yes"}) == "--force takes no value");
  CHECK(usage_message({"run", "a.toml", "b.toml"}) == "run: unexpected argument b.toml");
  CHECK(usage_message({"check"}) == "check needs a case file (CASE.toml or builtin:NAME)");
  CHECK(usage_message({"list", "x"}) == "list: unexpected argument x");
  CHECK(usage_message({"grid", "--out", "g"}) == "grid needs a grid KIND");
  CHECK(usage_message({"grid", "wedge"}) == "grid needs --out FILE");
  CHECK(usage_message({"grid", "wedge", "ni", "--out", "g"}) == "grid parameter ni: expected key=value");
  CHECK(usage_message({"grid", "wedge", "n=1", "n=2", "--out", "g"}) == "grid parameter n given twice");
}

TEST_CASE("run_cli: exit statuses and messages") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("cli");
  // A 2D PLOT3D grid (formatted, multi-block): one block of 3 x 2 points.
  write_text(dir / "g.xyz", "1\n3 2\n0 1 2 0 1 2\n0 0 0 1 1 1\n");
  write_text(dir / "garbage.xyz", "not a grid\n");
  write_text(dir / "good.toml", "[grid]\nfile = \"g.xyz\"\n[numerics]\norder = 2\n"
                                "[[boundary]]\nblock = 1\nface = \"jmin\"\nrange = [[1, 3]]\ntype = \"wall\"\n");
  write_text(dir / "patch.toml", "[grid]\nfile = \"g.xyz\"\n"
                                 "[[boundary]]\nblock = 1\nface = \"jmax\"\nrange = [[1, 4]]\ntype = \"farfield\"\n");
  write_text(dir / "garbage.toml", "[grid]\nfile = \"garbage.xyz\"\n");
  write_text(dir / "bad.toml", "[grid]\nfile = \"g.xyz\"\n[numerics]\nordr = 2\n");
  write_text(dir / "nogrid.toml", "[grid]\nfile = \"missing.xyz\"\n");
  const std::string good = (dir / "good.toml").string(), bad = (dir / "bad.toml").string();

  auto r = cli({});
  CHECK(r.status == 2);
  CHECK(r.err.find("usage:") != std::string::npos);
  r = cli({"--help"});
  CHECK(r.status == 0);
  CHECK(r.out.find("squall check CASE.toml") != std::string::npos);
  r = cli({"--version"});
  CHECK(r.status == 0);
  CHECK(r.out.find("squall ") == 0);
  r = cli({"list"});
  CHECK(r.status == 0);
  r = cli({"frob"});
  CHECK(r.status == 2);
  CHECK(r.err.find("unknown command frob") != std::string::npos);

  r = cli({"check", (dir / "none.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err == "squall: error: " + (dir / "none.toml").string() + ": case file not found\n");
  // good.toml patches only jmin: check finds the faces neither patched nor matched
  r = cli({"check", good});
  CHECK(r.status == 2);
  CHECK(r.out.find("  order = 2\n") != std::string::npos);
  CHECK(r.out.find("  cfl = 10  # default\n") != std::string::npos);
  CHECK(r.err.find("block 1 face imin, cells j 1..1 (1 faces): neither covered by a boundary patch") !=
        std::string::npos);
  // a closed case runs: uniform flow past a slip wall converges at once
  write_text(dir / "closed.toml", "[grid]\nfile = \"g.xyz\"\n"
                                  "[[boundary]]\nblock = 1\nface = \"jmin\"\ntype = \"wall\"\n"
                                  "[[boundary]]\nblock = 1\nface = \"jmax\"\ntype = \"farfield\"\n"
                                  "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"farfield\"\n"
                                  "[[boundary]]\nblock = 1\nface = \"imax\"\ntype = \"farfield\"\n"
                                  "[flow]\nalpha_deg = 0.0\n");
  r = cli({"check", (dir / "closed.toml").string()});
  CHECK(r.status == 0);
  CHECK(r.out.find("ok: " + (dir / "closed.toml").string() + " is a valid case") != std::string::npos);
  CHECK(r.out.find("grid " + (dir / "g.xyz").string() + ": 2D, 1 block, 2 cells; PLOT3D formatted multi-block\n"
                   "  block 1: 3 x 2 points, 2 x 1 cells\n") != std::string::npos);
  // the grid quality lines (mesh/grid_quality.hpp): the same two cells sheared by
  // atan(1/2) = 26.57 deg, so the j-lines leave the wall at that angle
  write_text(dir / "sheared.xyz", "1\n3 2\n0 1 2 0.5 1.5 2.5\n0 0 0 1 1 1\n");
  {
    std::string text = read_text(dir / "closed.toml");
    text.replace(text.find("g.xyz"), 5, "sheared.xyz");
    write_text(dir / "sheared.toml", text);
  }
  r = cli({"check", (dir / "sheared.toml").string()});
  CHECK(r.status == 0);
  CHECK(r.out.find("  grid quality (face-centre extents; ratios within blocks):\n"
                   "    cell volumes 1 .. 1 (smallest: block 1, cell (1, 1))\n"
                   "    smoothness: largest volume ratio of face neighbours 1 (block 1, cell (2, 1), along i)\n"
                   "    largest aspect ratio 1.118 (block 1, cell (1, 1))\n"
                   "    largest skew 26.57 deg from orthogonal (block 1, cell (1, 1))\n"
                   "    wall: 2 faces; grid line off the wall 26.57 deg from the normal on average, 26.57 at most "
                   "(block 1, cell (1, 1), along j); first cell centres 0.5 .. 0.5 from the wall\n") != std::string::npos);
  r = cli({"check", (dir / "patch.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err == "squall: error: " + (dir / "patch.toml").string() +
                     ":3: [[boundary]] block 1 face jmax: range [1, 4] along i: the block has 3 points along i\n");
  r = cli({"check", (dir / "garbage.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("squall: error: " + (dir / "garbage.xyz").string() + ": ") == 0);
  r = cli({"check", bad});
  CHECK(r.status == 2);
  CHECK(r.err.find("squall: error: " + bad + ":4: [numerics] unknown key ordr (did you mean order?)") == 0);
  r = cli({"check", (dir / "nogrid.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find(":2: [grid] file = \"" + (dir / "missing.xyz").string() + "\": file not found") !=
        std::string::npos);

  // run: the output folder rule, then the solver (not written yet: status 4).
  fs::create_directories(dir / "full");
  write_text(dir / "full" / "keep.txt", "mine");
  r = cli({"run", good, "--out", (dir / "full").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("squall: error: " + (dir / "full").string() + ": the output folder exists and is not empty") == 0);
  CHECK(read_text(dir / "full" / "keep.txt") == "mine");
  // good.toml patches only jmin: the other faces are neither patched nor matched
  r = cli({"run", good, "--out", (dir / "full").string(), "--force"});
  CHECK(r.status == 2);
  CHECK(r.err.find("block 1 face imin, cells j 1..1 (1 faces): neither covered by a boundary patch") !=
        std::string::npos);
  CHECK(read_text(dir / "full" / "keep.txt") == "mine");
  r = cli({"run", (dir / "closed.toml").string(), "--out", (dir / "closed").string()});
  CHECK(r.status == 0);
  CHECK(fs::exists(dir / "closed" / "summary.json"));
  CHECK(fs::exists(dir / "closed" / "convergence.csv"));
  CHECK(fs::exists(dir / "closed" / "flow.vtm"));
  r = cli({"run", good, "--out", (dir / "new").string(), "--restart", (dir / "no.ck").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find((dir / "no.ck").string() + ": --restart: checkpoint file not found") != std::string::npos);
  r = cli({"run", bad, "--out", (dir / "new").string()});
  CHECK(r.status == 2);
  // `squall run` alone runs the default built-in case (run for real by the quick start)
  CHECK(find_builtin(default_builtin_case) != nullptr);
  r = cli({"run", "builtin:nope"});
  CHECK(r.status == 2);
  CHECK(r.err.find("builtin:nope: no such built-in case") != std::string::npos);
  // cla: the complex-step steady run writes the derivatives beside the coefficients
  write_text(dir / "plate.toml", "[grid]\ngenerator = \"biconvex thickness=0 n_upstream=4 n_chord=8 n_downstream=4 "
                                 "n_normal=6\"\n[flow]\nmach = 2.0\nalpha_deg = 1.0\n[numerics]\ncfl = 1000.0\n"
                                 "residual_drop = 10.0\n");
  r = cli({"cla", (dir / "plate.toml").string(), "--out", (dir / "cla").string()});
  CHECK(r.status == 0);
  const std::string summary = read_text(dir / "cla" / "summary.json");
  CHECK(summary.find("\"CLalpha\": 2.") != std::string::npos);  // Ackeret: 2.31 per rad
  CHECK(summary.find("\"CMalpha\"") != std::string::npos);

  write_text(dir / "g2.xyz", "mine");
  r = cli({"grid", "wedge", "--out", (dir / "g2.xyz").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("the file exists; add --force") != std::string::npos);
  CHECK(read_text(dir / "g2.xyz") == "mine");
  r = cli({"grid", "wedge", "--out", (dir / "g3.xyz").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("unknown grid kind 'wedge'; expected one of box, ramp, naca, biconvex, oneram6") != std::string::npos);
  r = cli({"grid", "ramp", "ni=30", "nj=20", "--out", (dir / "g3.xyz").string()});
  CHECK(r.status == 0);
  CHECK(read_text(dir / "g3.toml").find("face = \"jmin\"\ntype = \"wall\"") != std::string::npos);
  r = cli({"check", (dir / "g3.toml").string()});
  CHECK(r.status == 0);
  write_text(dir / "gen.toml", "[grid]\ngenerator = \"naca n_around=64 colour=red\"\n");
  r = cli({"check", (dir / "gen.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("gen.toml:2: [grid] generator = \"naca n_around=64 colour=red\": expected grid naca: unknown "
                   "parameter 'colour'") != std::string::npos);
  write_text(dir / "both.toml", "[grid]\nfile = \"g.xyz\"\ngenerator = \"ramp\"\n");
  r = cli({"check", (dir / "both.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("both.toml:3: [grid] file and generator are exclusive") != std::string::npos);
  // an unsteady run with the airplane held still: history.csv in design.md's columns
  write_text(dir / "gust.toml", "[grid]\ngenerator = \"naca n_around=32 n_normal=12 farfield=10 first_cell=0.01\"\n"
                                "[flow]\nmach = 0.5\nalpha_deg = 0.0\n[numerics]\ncfl = 100.0\niterations = 200\n"
                                "[unsteady]\ndt = 0.2\nsteps = 10\n[gust]\ntype = \"one-minus-cosine\"\n"
                                "amplitude = 0.02\ngradient_lengths = 1.0\nfront_x = 0.0\n[dynamics]\nmethod = \"fixed\"\n"
                                "[run]\nanalysis = \"unsteady\"\n");
  r = cli({"run", (dir / "gust.toml").string(), "--out", (dir / "gust").string()});
  CHECK(r.status == 0);
  const std::string hist = read_text(dir / "gust" / "history.csv");
  CHECK(hist.rfind("t,w_gust,z,zdot,alpha_motion,dn,CL,CD,CM,CN,CA\n", 0) == 0);
  CHECK(std::count(hist.begin(), hist.end(), '\n') == 12);  // header, t = 0 and 10 steps
  CHECK(read_text(dir / "gust" / "summary.json").find("\"analysis\": \"unsteady\"") != std::string::npos);
  // the three methods of the paper on the same case: the motion columns are filled
  const std::string gust_case = read_text(dir / "gust.toml");
  for (const std::string m : {"direct", "unsteady-model", "quasi-steady"}) {
    std::string text = gust_case;
    text.replace(text.find("method = \"fixed\""), 16,
                 "method = \"" + m + "\"\ntrim_cl = 0.3" + (m == "quasi-steady" ? "\ncl_alpha = 6.8" : ""));
    write_text(dir / (m + ".toml"), text);
    r = cli({"run", (dir / (m + ".toml")).string(), "--out", (dir / m).string()});
    CHECK(r.status == 0);
    const std::string sum = read_text(dir / m / "summary.json");
    CHECK(sum.find("\"method\": \"" + m + "\"") != std::string::npos);
    CHECK(sum.find("\"mass_kg\"") != std::string::npos);
    const std::string h = read_text(dir / m / "history.csv");
    CHECK(std::count(h.begin(), h.end(), '\n') == 12);
  }
  // plunge and pitch by direct coupling: the modal columns q1, q2, q1dot, q2dot follow
  {
    std::string text = gust_case;
    text.replace(text.find("method = \"fixed\""), 16,
                 "method = \"direct\"\ndof = \"plunge-pitch\"\ntrim_cl = 0.3\npitch_radius_of_gyration_m = 0.5\n"
                 "pitch_frequency_hz = 20.0");
    write_text(dir / "pitch.toml", text);
    r = cli({"run", (dir / "pitch.toml").string(), "--out", (dir / "pitch").string()});
    CHECK(r.status == 0);
    const std::string h = read_text(dir / "pitch" / "history.csv");
    CHECK(h.rfind("t,w_gust,z,zdot,alpha_motion,dn,CL,CD,CM,CN,CA,q1,q2,q1dot,q2dot\n", 0) == 0);
    CHECK(std::count(h.begin(), h.end(), '\n') == 12);
    const std::string sum = read_text(dir / "pitch" / "summary.json");
    CHECK(sum.find("\"pitch_inertia_kg_m2\"") != std::string::npos);
    CHECK(sum.find("\"theta_peak\"") != std::string::npos);
    // without the inertia: exit 2, naming the key
    text.replace(text.find("pitch_radius_of_gyration_m = 0.5\n"), 33, "");
    write_text(dir / "pitch2.toml", text);
    r = cli({"run", (dir / "pitch2.toml").string(), "--out", (dir / "pitch2").string()});
    CHECK(r.status == 2);
    CHECK(r.err.find("[dynamics] dof = \"plunge-pitch\" needs pitch_inertia_kg_m2") != std::string::npos);
  }
  write_text(dir / "modal.toml", "[grid]\ngenerator = \"naca n_around=32 n_normal=12\"\n[dynamics]\ndof = \"plunge-pitch\"\n"
                                 "method = \"unsteady-model\"\npitch_inertia_kg_m2 = 1e4\n[run]\nanalysis = \"unsteady\"\n");
  r = cli({"run", (dir / "modal.toml").string(), "--out", (dir / "modal").string()});
  CHECK(r.status == 4);
  CHECK(r.err.find("[dynamics] method = \"unsteady-model\" with dof = \"plunge-pitch\": the model methods are plunge-only") !=
        std::string::npos);
  r = cli({"grid", "ramp", "ni=1", "--out", (dir / "g4.xyz").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("ni = 1: expected a whole number from 2") != std::string::npos);
}
