/// \file
/// \brief `squall grid split` (grid_split.hpp): the pieces per block, the cuts, the
/// written case snippet, the solver's agreement on the original and the split grid
/// (CL, CD, CM to 1e-10 after 12 orders of residual drop) and exit status 2 for bad
/// arguments.

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "grid_split.hpp"
#include "squall/core/parallel.hpp"
#include "squall/mesh/generators.hpp"
#include "cli_runner.hpp"
#include "program_test_utils.hpp"

using namespace squall;
using namespace squall::program;
using namespace squall::program::test;

namespace {
double summary_value(const std::filesystem::path& summary, const std::string& key) {
  const std::string s = read_text(summary);
  const auto at = s.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stod(s.substr(at + key.size() + 4));
}
}  // namespace

TEST_CASE("pieces per block follow D'Hondt's rule; cuts follow the prime factors") {
  CHECK(program::detail::pieces_per_block({100, 50, 30}, 3) == std::vector<int>{1, 1, 1});
  CHECK(program::detail::pieces_per_block({100, 50, 30}, 6) == std::vector<int>{3, 2, 1});  // 33, 25, 30 cells each
  CHECK(program::detail::pieces_per_block({10, 10}, 5) == std::vector<int>{3, 2});          // ties to the lower block
  CHECK(program::detail::largest_prime_factor(30) == 5);
  CHECK(program::detail::largest_prime_factor(16) == 2);
  CHECK(program::detail::largest_prime_factor(7) == 7);
  CHECK(program::detail::largest_prime_factor(1) == 1);

  // a 3D box of 20 x 12 x 6 cells in 12 blocks: i into 3 (6, 7, 7), each piece's j into
  // 2 (6 | 6), then each piece's longest direction (i of 6 or 7; a tie goes to i) into 2
  const auto g = perturbed_box<3>({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {20, 12, 6}, perturbation::none, 0.0);
  const auto r = split_into_blocks<3>(g, 12, "box.xyz");
  REQUIRE(r.grid.blocks.size() == 12);
  std::size_t total = 0, lo = 1u << 30, hi = 0;
  for (const auto& b : r.grid.blocks) {
    total += b.n_interior();
    lo = std::min(lo, b.n_interior());
    hi = std::max(hi, b.n_interior());
  }
  CHECK(total == 20u * 12u * 6u);
  CHECK(lo == 3u * 6u * 6u);  // 6 / 2 along i
  CHECK(hi == 4u * 6u * 6u);  // 7 -> 3 + 4
  CHECK(r.origin[0].first == std::array<int, 3>{0, 0, 0});
  CHECK(r.origin[1].first == std::array<int, 3>{3, 0, 0});
  CHECK(r.origin[2].first == std::array<int, 3>{0, 6, 0});
  CHECK(r.origin[11].first == std::array<int, 3>{16, 6, 0});
  // 6 x 2 x 1 pieces: each piece face on the box's boundary keeps one patch
  CHECK(r.grid.patches.size() == 2u * 2u + 2u * 6u + 2u * 12u);
}

TEST_CASE("squall grid split: the solver gives the same CL, CD, CM on the original and the split grid") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("split");
  auto r = cli({"grid", "ramp", "ni=30", "nj=20", "--out", (dir / "ramp.xyz").string()});
  REQUIRE(r.status == 0);
  const std::string flow = "[flow]\nmach = 2.0\nalpha_deg = 0.0\n"
                           "[numerics]\ncfl = 1000.0\nresidual_drop = 12.0\niterations = 4000\n";
  write_text(dir / "case.toml", read_text(dir / "ramp.toml") + flow);

  r = cli({"grid", "split", (dir / "ramp.xyz").string(), "--blocks", "6", "--out", (dir / "split.xyz").string(),
           "--case", (dir / "case.toml").string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("1 block cut into 6") != std::string::npos);
  const std::string snippet = read_text(dir / "split.toml");
  MESSAGE(snippet);
  // i into 3 pieces of 10, each j into 2 of 10
  CHECK(snippet.find("#   block 2 = block 1 cells i 1..10, j 11..20\n") != std::string::npos);
  CHECK(snippet.find("#   block 6 = block 1 cells i 21..30, j 11..20\n") != std::string::npos);
  CHECK(snippet.find("file = \"split.xyz\"") != std::string::npos);
  CHECK(snippet.find("[[boundary]]\nblock = 6\nface = \"imax\"\ntype = \"supersonic-outflow\"") != std::string::npos);
  write_text(dir / "case_split.toml", snippet + flow);
  r = cli({"check", (dir / "case_split.toml").string()});
  INFO(r.err);
  CHECK(r.status == 0);

  r = cli({"run", (dir / "case.toml").string(), "--out", (dir / "one").string()});
  REQUIRE(r.status == 0);
  r = cli({"run", (dir / "case_split.toml").string(), "--out", (dir / "six").string(), "--threads", "2"});
  REQUIRE(r.status == 0);
  CHECK(summary_value(dir / "six" / "summary.json", "blocks") == 6.0);
  if (openmp_enabled) CHECK(summary_value(dir / "six" / "summary.json", "threads") == 2.0);  // --threads 2
  CHECK(summary_value(dir / "one" / "summary.json", "residual_drop") >= 12.0);
  CHECK(summary_value(dir / "six" / "summary.json", "residual_drop") >= 12.0);
  for (const std::string c : {"CL", "CD", "CM"}) {
    const double a = summary_value(dir / "one" / "summary.json", c);
    const double b = summary_value(dir / "six" / "summary.json", c);
    MESSAGE(c << ": 1 block " << a << ", 6 blocks " << b << ", difference " << a - b);
    CHECK(std::fabs(a) > 1e-3);
    CHECK(std::fabs(a - b) < 1e-10);
  }
}

TEST_CASE("squall grid split: bad arguments exit 2 with a message") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("split_bad");
  REQUIRE(cli({"grid", "ramp", "ni=30", "nj=20", "--out", (dir / "ramp.xyz").string()}).status == 0);
  const std::string in = (dir / "ramp.xyz").string(), out = (dir / "s.xyz").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad{
      {{"grid", "split", in, "--out", out}, "grid split needs --blocks N"},
      {{"grid", "split", in, "--blocks", "0", "--out", out}, "--blocks 0: expected a count"},
      {{"grid", "split", in, "--blocks", "two", "--out", out}, "--blocks two: expected a count"},
      {{"grid", "split", "--blocks", "4", "--out", out}, "grid split needs the input grid"},
      {{"grid", "split", in, in, "--blocks", "4", "--out", out}, "unexpected argument"},
      {{"grid", "split", in, "--blocks", "4"}, "grid split needs --out OUT"},
      {{"grid", "ramp", "--blocks", "4", "--out", out}, "--blocks and --case belong to grid split"},
      {{"grid", "split", (dir / "none.xyz").string(), "--blocks", "4", "--out", out}, "none.xyz"},
      {{"grid", "split", in, "--blocks", "601", "--out", out}, "the grid has only 600 cells"},
      {{"grid", "split", in, "--blocks", "599", "--out", out}, "block 1: --blocks: a part of 30 x 20 cells cannot"},
      {{"grid", "split", in, "--blocks", "4", "--out", out, "--case", (dir / "none.toml").string()}, "none.toml"},
      {{"grid", "split", in, "--blocks", "4", "--out", in}, "the file exists; add --force"},
  };
  for (const auto& [args, message] : bad) {
    const auto r = cli(args);
    CAPTURE(args.size());
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(message) != std::string::npos);
  }
  CHECK(!std::filesystem::exists(dir / "s.xyz"));
  CHECK(!std::filesystem::exists(dir / "s.toml"));
  // a case whose patches do not fit the grid: its line is named
  write_text(dir / "wrong.toml", "[grid]\nfile = \"ramp.xyz\"\n[[boundary]]\nblock = 2\nface = \"imin\"\n"
                                 "type = \"wall\"\n");
  const auto r = cli({"grid", "split", in, "--blocks", "4", "--out", out, "--case", (dir / "wrong.toml").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("wrong.toml:3") != std::string::npos);
}
