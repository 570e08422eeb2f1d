/// \file
/// \brief gnuplot plots: PNGs made when gnuplot is there, a warning (not a failure)
/// when it is not, awkward folder names quoted (plot.hpp).

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "csv_writer.hpp"
#include "plot.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
using namespace squall::program::test;
namespace fs = std::filesystem;

namespace {

void write_convergence(const fs::path& csv) {
  std::ostringstream os;
  csv_writer w(os, {"iteration", "residual", "CL", "CD", "CM"});
  for (int i = 1; i <= 50; ++i) w.row({double(i), std::pow(10.0, -0.1 * i), 0.1 - 0.05 / i, 0.01, -0.02});
  write_text(csv, os.str());
}

/// \brief Sets an environment variable for one scope.
struct scoped_env {
  std::string name;
  std::string old;
  bool had;
  scoped_env(std::string n, const char* value) : name(std::move(n)) {
    const char* o = std::getenv(name.c_str());
    had = o != nullptr;
    if (had) old = o;
    ::setenv(name.c_str(), value, 1);
  }
  ~scoped_env() {
    if (had) ::setenv(name.c_str(), old.c_str(), 1);
    else ::unsetenv(name.c_str());
  }
};
}  // namespace

TEST_CASE("plot: quoting for the shell and for gnuplot") {
  CHECK(detail::shell_quote("a b") == "'a b'");
  CHECK(detail::shell_quote("it's") == "'it'\\''s'");
  CHECK(detail::gp_quote("it's") == "'it''s'");
  CHECK(detail::gp_quote("a\nb") == "'a b'");
}

TEST_CASE("plot: convergence and history PNGs") {
  if (png_terminal().empty()) {
    MESSAGE("gnuplot is not installed: only the missing-gnuplot path is tested");
    return;
  }
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("it's a plot");  // a space and a quote in the path
  write_convergence(dir / "convergence.csv");
  std::ostringstream warn;
  CHECK(plot_convergence(dir / "convergence.csv", dir / "convergence.png", warn));
  CHECK(warn.str().empty());
  CHECK(is_png(dir / "convergence.png"));
  const std::string script = read_text(dir / "convergence.gp");
  CHECK(script.find("'convergence.csv'") != std::string::npos);  // beside the PNG: a bare name
  CHECK(script.find("set output outfile") != std::string::npos);
  for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().string().find(".tmp.") == std::string::npos);

  std::ostringstream hist;
  csv_writer w(hist, {"t", "w_gust", "z", "CL", "CM"});
  for (int i = 0; i <= 100; ++i) w.row({0.1 * i, 0.03 * std::sin(0.3 * i), -0.01 * i, 0.1 + 0.02 * std::sin(0.3 * i), 0.0});
  write_text(dir / "history.csv", hist.str());
  const plot_panel panels[] = {{{"w_gust"}, "w / V"}, {{"z"}, "z / c"}, {{"CL", "CM", "CN"}, "coefficients"}};
  CHECK(plot_history(dir / "history.csv", dir / "history.png", panels, warn, "t", "t", "gust response"));
  CHECK(is_png(dir / "history.png"));
  CHECK(warn.str().find("has no column CN") != std::string::npos);  // skipped, warned

  std::ostringstream warn2;
  CHECK_FALSE(plot_history(dir / "history.csv", dir / "nothing.png", panels, warn2, "time"));
  CHECK(warn2.str().find("has no column time") != std::string::npos);

  // A CSV with a header but no rows: gnuplot fails, the plot is a warning.
  write_text(dir / "empty.csv", "iteration,residual,CL,CD,CM\n");
  std::ostringstream warn3;
  CHECK_FALSE(plot_convergence(dir / "empty.csv", dir / "empty.png", warn3));
  CHECK(warn3.str().find("warning: gnuplot failed") == 0);
  CHECK_FALSE(fs::exists(dir / "empty.png"));
}

TEST_CASE("plot: without gnuplot, a warning and no PNG") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("nognuplot");
  write_convergence(dir / "convergence.csv");
  const scoped_env env("SQUALL_GNUPLOT", "/nonexistent/gnuplot");
  CHECK(png_terminal().empty());
  std::ostringstream warn;
  CHECK_FALSE(plot_convergence(dir / "convergence.csv", dir / "convergence.png", warn));
  CHECK(warn.str().find("warning: gnuplot (/nonexistent/gnuplot) is not available") == 0);
  CHECK_FALSE(fs::exists(dir / "convergence.png"));
}
