// squall cla --wrt gust_amplitude | mass | pitch_frequency | mode_frequency:N on an unsteady case (run_cla_unsteady.hpp): the
// complex-step derivative of dn(t) through the direct coupling against a central
// difference of two `squall run` histories with the input moved by +-1e-5 relative (1e-3
// for the pitch frequency, see below; the same steps and subiterations, so both
// differentiate the same discrete map).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
using namespace squall::program::test;

namespace {

constexpr double w0 = 0.02, mass = 540.0, pitch_hz = 8.0;
/// plunge-pitch about the quarter chord: radius of gyration 0.3 m (I = M r^2), a spring
const std::string pitch = "dof = \"plunge-pitch\"\npitch_radius_of_gyration_m = 0.3\n";

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// The small 2D case of test_restart (NACA 0012, M 0.5, 1 - cos gust), free plunge.
std::string gust_case(double amplitude, double mass_kg, const std::string& method = "direct",
                      const std::string& dynamics = "") {
  std::ostringstream s;
  s << "[grid]\ngenerator = \"naca n_around=32 n_normal=12 farfield=10 first_cell=0.01\"\n"
    << "[flow]\nmach = 0.5\nalpha_deg = 0.0\n[numerics]\ncfl = 100.0\niterations = 300\nresidual_drop = 12.0\n"
    << "[unsteady]\ndt = 0.2\nsteps = 15\ncheckpoint_every = 0\n"
    << "[gust]\ntype = \"one-minus-cosine\"\namplitude = " << num(amplitude) << "\ngradient_lengths = 1.0\nfront_x = 0.0\n"
    << "[dynamics]\nmethod = \"" << method << "\"\nmass_kg = " << num(mass_kg) << "\n"
    << dynamics << "[run]\nanalysis = \"unsteady\"\n";
  return s.str();
}

/// Column `name` of a CSV file with a header line.
std::vector<double> column(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int at = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i)
    if (cell == name) at = i;
  REQUIRE(at >= 0);
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i)
      if (i == at) v.push_back(std::stod(cell));
  }
  return v;
}


}  // namespace

TEST_CASE("cla --wrt gust_amplitude, mass, pitch_frequency: d dn(t) / dX by complex step = central difference") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("cla-unsteady");
  struct input {
    const char* name;
    double base;
    bool pitch;   ///< plunge-pitch (else plunge)
    double step;  ///< relative finite-difference step
  };
  // dn depends weakly on the pitch spring here (|d dn / df| ~ 4e-6 per Hz against dn ~
  // 0.08), so its difference is round-off bound below a relative step of 1e-3: measured
  // 5.6e-5 (step 1e-6), 5e-6 (1e-5), 3.9e-7 (1e-4), 8.8e-8 (1e-3), 6e-6 (1e-2, truncation)
  for (const input x : {input{"gust_amplitude", w0, false, 1e-5}, input{"mass", mass, false, 1e-5},
                        input{"mass", mass, true, 1e-5}, input{"pitch_frequency", pitch_hz, true, 1e-3}}) {
    const std::string nm = x.name, tag = nm + (x.pitch ? "_pitch" : "");
    CAPTURE(tag);
    const double dx = x.step * x.base;
    auto case_at = [&](double delta) {
      const double f = pitch_hz + (nm == "pitch_frequency" ? delta : 0.0);
      const std::string dyn = x.pitch ? pitch + "pitch_frequency_hz = " + num(f) + "\n" : "";
      return gust_case(w0 + (nm == "gust_amplitude" ? delta : 0.0), mass + (nm == "mass" ? delta : 0.0), "direct", dyn);
    };
    write_text(dir / (tag + ".toml"), case_at(0.0));
    write_text(dir / (tag + "_hi.toml"), case_at(dx));
    write_text(dir / (tag + "_lo.toml"), case_at(-dx));
    const auto cs_dir = dir / (tag + "_cs");
    const auto r = cli({"cla", (dir / (tag + ".toml")).string(), "--wrt", nm, "--out", cs_dir.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    REQUIRE(cli({"run", (dir / (tag + "_hi.toml")).string(), "--out", (dir / (tag + "_hi")).string()}).status == 0);
    REQUIRE(cli({"run", (dir / (tag + "_lo.toml")).string(), "--out", (dir / (tag + "_lo")).string()}).status == 0);
    const std::string sens = read_text(cs_dir / "sensitivity.csv");
    const auto d_cs = column(sens, "ddn_d" + nm), dn = column(sens, "dn");
    const auto hi = column(read_text(dir / (tag + "_hi") / "history.csv"), "dn");
    const auto lo = column(read_text(dir / (tag + "_lo") / "history.csv"), "dn");
    REQUIRE(d_cs.size() == hi.size());
    double gap = 0.0, big = 0.0, mid = 0.0, top = 0.0;
    for (std::size_t k = 0; k < hi.size(); ++k) {
      gap = std::max(gap, std::fabs(d_cs[k] - (hi[k] - lo[k]) / (2.0 * dx)));
      big = std::max(big, std::fabs(d_cs[k]));
      mid = std::max(mid, std::fabs(dn[k] - 0.5 * (hi[k] + lo[k])));  // the real part is the real run
      top = std::max(top, std::fabs(dn[k]));
    }
    const std::string s = read_text(cs_dir / "summary.json");
    const double peak = json_field(s, "dn_peak"), peak_d = json_field(s, "dn_peak_deriv");
    std::size_t kp = 0;
    for (std::size_t k = 0; k < hi.size(); ++k)
      if (hi[k] + lo[k] > hi[kp] + lo[kp]) kp = k;
    MESSAGE(tag << ": d dn / dX complex step vs central difference " << gap / big << " relative (largest |d dn/dX| "
               << big << "); real part vs the runs' mean " << mid / top << "; dn_peak " << peak << ", dn_peak_deriv "
               << peak_d << " (FD at its step " << (hi[kp] - lo[kp]) / (2.0 * dx) << ")");
    CHECK(big > 0.0);
    CHECK(gap < 1e-6 * big);
    CHECK(mid < 1e-8 * top);
    CHECK(peak == doctest::Approx(dn[kp]).epsilon(1e-12));
    // at the peak, to the history's measure (the pitch spring's d dn / df is 70 times
    // smaller at the peak than its largest)
    CHECK(std::fabs(peak_d - (hi[kp] - lo[kp]) / (2.0 * dx)) < 1e-6 * big);
    CHECK(s.find("\"wrt\": \"" + nm + "\"") != std::string::npos);
  }
  // the inputs of the response need an unsteady direct-coupling case
  write_text(dir / "fixed.toml", gust_case(w0, mass, "fixed"));
  auto r = cli({"cla", (dir / "fixed.toml").string(), "--wrt", "mass", "--out", (dir / "x1").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("[dynamics] method") != std::string::npos);
  write_text(dir / "steady.toml", "[grid]\ngenerator = \"biconvex n_upstream=4 n_chord=8 n_downstream=4 n_normal=6\"\n"
                                  "[flow]\nmach = 2.0\n");
  r = cli({"cla", (dir / "steady.toml").string(), "--wrt", "gust_amplitude", "--out", (dir / "x2").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("expected analysis = \"unsteady\"") != std::string::npos);
  r = cli({"cla", (dir / "gust_amplitude.toml").string(), "--wrt", "pitch_frequency", "--out", (dir / "x3").string()});
  CHECK(r.status == 2);
  CHECK(r.err.find("expected dof = \"plunge-pitch\"") != std::string::npos);
}

TEST_CASE("cla --wrt mode_frequency:N and gust_amplitude on a modal case: d dn(t), d q(t) = central difference") {
  // the free plunge with one elastic camber mode of a modes file (10 Hz: reduced
  // frequency 0.41; 5 kg per unit deflection: C = 1.7e-2), the frequency moved in the
  // file for the real runs. The frequency's difference is round-off bound below a
  // relative step of 1e-4 (d dn / df ~ 1e-4 per Hz against dn ~ 0.08), measured on this
  // grid at alpha 1 deg: 1.3e-7 (step 1e-5), 1.5e-8 (1e-4), 1.8e-7 (1e-3, truncation)
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("cla-modal");
  constexpr double hz = 10.0, kg = 5.0;
  const std::string dyn = "dof = \"modal\"\nmodes = \"wing.modes\"\n";
  struct input {
    const char* wrt;   ///< the --wrt value
    const char* name;  ///< its name in sensitivity.csv's columns
    double base;
    double step;  ///< relative finite-difference step
  };
  for (const input x : {input{"mode_frequency:1", "mode_frequency", hz, 1e-4},
                        input{"gust_amplitude", "gust_amplitude", w0, 1e-5}}) {
    const std::string nm = x.name;
    CAPTURE(nm);
    const double dx = x.step * x.base;
    const bool freq = nm == "mode_frequency";
    for (const auto& [tag, delta] : {std::pair<std::string, double>{"", 0.0}, {"_hi", dx}, {"_lo", -dx}}) {
      const auto sub = dir / (nm + tag);
      std::filesystem::create_directories(sub);
      write_text(sub / "wing.modes", camber_modes(hz + (freq ? delta : 0.0), kg));
      write_text(sub / "case.toml", gust_case(w0 + (freq ? 0.0 : delta), mass, "direct", dyn));
    }
    const auto cs_dir = dir / (nm + "_cs");
    auto r = cli({"cla", (dir / nm / "case.toml").string(), "--wrt", x.wrt, "--out", cs_dir.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    for (const char* tag : {"_hi", "_lo"}) {
      r = cli({"run", (dir / (nm + tag) / "case.toml").string(), "--out", (dir / (nm + tag) / "out").string()});
      REQUIRE(r.status == 0);
    }
    const std::string sens = read_text(cs_dir / "sensitivity.csv");
    const std::string hi = read_text(dir / (nm + "_hi") / "out" / "history.csv");
    const std::string lo = read_text(dir / (nm + "_lo") / "out" / "history.csv");
    double worst = 0.0, dn_gap = 0.0;
    for (const std::string q : {"dn", "q2"}) {  // q2: the elastic mode (q1 is the plunge)
      const auto d_cs = column(sens, "d" + q + "_d" + nm), v = column(sens, q);
      const auto h = column(hi, q), l = column(lo, q);
      REQUIRE(d_cs.size() == h.size());
      double gap = 0.0, big = 0.0, mid = 0.0, top = 0.0;
      for (std::size_t k = 0; k < h.size(); ++k) {
        gap = std::max(gap, std::fabs(d_cs[k] - (h[k] - l[k]) / (2.0 * dx)));
        big = std::max(big, std::fabs(d_cs[k]));
        mid = std::max(mid, std::fabs(v[k] - 0.5 * (h[k] + l[k])));
        top = std::max(top, std::fabs(v[k]));
      }
      MESSAGE(nm << ": d " << q << " / dX complex step vs central difference " << gap / big << " relative (largest "
                 << big << "); real part vs the runs' mean " << mid / top);
      CHECK(big > 0.0);
      CHECK(mid < 1e-8 * top);
      worst = std::max(worst, gap / big);
      if (q == "dn") dn_gap = gap;
    }
    CHECK(worst < 2e-7);  // measured 3.5e-8 (mode_frequency, step 1e-4), 1.1e-9 (gust_amplitude, 1e-5)
    const std::string s = read_text(cs_dir / "summary.json");
    CHECK(json_field(s, "elastic_modes") == 1.0);
    if (freq) {
      CHECK(json_field(s, "mode") == 1.0);
      CHECK(json_field(s, "mode_frequency_hz") == doctest::Approx(hz).epsilon(1e-12));
    }
    const auto dn_h = column(hi, "dn"), dn_l = column(lo, "dn");
    std::size_t kp = 0;
    for (std::size_t k = 0; k < dn_h.size(); ++k)
      if (dn_h[k] + dn_l[k] > dn_h[kp] + dn_l[kp]) kp = k;
    const double fd = (dn_h[kp] - dn_l[kp]) / (2.0 * dx), peak_d = json_field(s, "dn_peak_deriv");
    MESSAGE(nm << ": dn_peak_deriv " << peak_d << ", FD at its step " << fd);
    // to 1e-6 of itself, or to the central difference's own error over the dn history
    // (measured above: about 2e-12 for mode_frequency, whose peak derivative is 1.6e-6, so
    // rounding in the two runs is 1e-6 of it there; session 9)
    CHECK(std::fabs(peak_d - fd) <= std::max(1e-6 * std::fabs(fd), dn_gap));
  }
  // bad inputs: no mode, a mode out of range, a mode number on an input without modes,
  // the frequency of a case without elastic modes
  const auto modal = (dir / "mode_frequency" / "case.toml").string();
  auto bad = [&](const std::string& toml, const std::string& wrt, const std::string& expected) {
    CAPTURE(wrt);
    const auto r = cli({"cla", toml, "--wrt", wrt, "--out", (dir / "bad").string(), "--force"});
    CHECK(r.status == 2);
    CHECK_MESSAGE(r.err.find(expected) != std::string::npos, r.err);
  };
  bad(modal, "mode_frequency", "--wrt mode_frequency: expected mode_frequency:N, N the elastic mode");
  bad(modal, "mode_frequency:0", "expected mode_frequency:N");
  bad(modal, "mode_frequency:x", "expected mode_frequency:N");
  bad(modal, "mode_frequency:2", "--wrt mode_frequency:2: the case has 1 elastic mode (expected mode_frequency:1 .. "
                                 "mode_frequency:1)");
  bad(modal, "mass:1", "--wrt mass:1: mass takes no mode number");
  write_text(dir / "plunge.toml", gust_case(w0, mass));
  bad((dir / "plunge.toml").string(), "mode_frequency:1", "needs elastic modes: expected dof = \"modal\"");

  // a tabulated gust (the 1 - cos of gust_case, sampled every 0.05 chords) runs in
  // complex too: d dn / d mass against the central difference; it has no amplitude
  std::ostringstream table;
  table.precision(17);
  table << "s,w\n";
  for (int i = 0; i <= 20; ++i) table << 0.05 * i << "," << 0.5 * w0 * (1.0 - std::cos(2.0 * M_PI * 0.05 * i)) << "\n";
  write_text(dir / "gust.csv", table.str());
  auto tabulated = [&](double m) {
    std::string c = gust_case(w0, m);
    const std::string from = "type = \"one-minus-cosine\"\namplitude = " + num(w0) + "\ngradient_lengths = 1.0\n";
    REQUIRE(c.find(from) != std::string::npos);
    return c.replace(c.find(from), from.size(), "type = \"tabulated\"\nfile = \"gust.csv\"\n");
  };
  const double dm = 1e-5 * mass;
  write_text(dir / "tab.toml", tabulated(mass));
  write_text(dir / "tab_hi.toml", tabulated(mass + dm));
  write_text(dir / "tab_lo.toml", tabulated(mass - dm));
  auto r = cli({"cla", (dir / "tab.toml").string(), "--wrt", "mass", "--out", (dir / "tab_cs").string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(cli({"run", (dir / "tab_hi.toml").string(), "--out", (dir / "tab_hi").string()}).status == 0);
  REQUIRE(cli({"run", (dir / "tab_lo.toml").string(), "--out", (dir / "tab_lo").string()}).status == 0);
  const auto d_cs = column(read_text(dir / "tab_cs" / "sensitivity.csv"), "ddn_dmass");
  const auto hi = column(read_text(dir / "tab_hi" / "history.csv"), "dn");
  const auto lo = column(read_text(dir / "tab_lo" / "history.csv"), "dn");
  REQUIRE(d_cs.size() == hi.size());
  double gap = 0.0, big = 0.0;
  for (std::size_t k = 0; k < hi.size(); ++k) {
    gap = std::max(gap, std::fabs(d_cs[k] - (hi[k] - lo[k]) / (2.0 * dm)));
    big = std::max(big, std::fabs(d_cs[k]));
  }
  MESSAGE("tabulated gust: d dn / d mass complex step vs central difference " << gap / big << " relative (largest "
                                                                             << big << ")");
  CHECK(big > 0.0);
  CHECK(gap < 1e-6 * big);
  bad((dir / "tab.toml").string(), "gust_amplitude", "a tabulated gust has no amplitude");
}

namespace {
/// The gust case with the quasi-steady model at alpha 1 deg, its steady solutions converged
/// 11 orders (CFL 1000, up to 3000 iterations).
std::string quasi_steady_case() {
  std::string c = gust_case(w0, mass, "quasi-steady");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"alpha_deg = 0.0", "alpha_deg = 1.0"},
                                 {"cfl = 100.0", "cfl = 1000.0"}, {"iterations = 300", "iterations = 3000"},
                                 {"residual_drop = 12.0", "residual_drop = 11.0"}})
    c.replace(c.find(from), from.size(), to);
  return c;
}
}  // namespace

TEST_CASE("quasi-steady without cl_alpha: the lift slope is squall cla's complex-step CLalpha") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("cla-quasi");
  // at alpha 1 deg, the steady solutions converged 11 orders (both runs reach it)
  std::string c = quasi_steady_case();
  write_text(dir / "q.toml", c);
  auto r = cli({"run", (dir / "q.toml").string(), "--out", (dir / "run").string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("per rad (complex step at the cruise state)") != std::string::npos);
  r = cli({"cla", (dir / "q.toml").string(), "--out", (dir / "cla").string()});
  REQUIRE(r.status == 0);
  const double run_slope = json_field(read_text(dir / "run" / "summary.json"), "CLalpha");
  const double cla_slope = json_field(read_text(dir / "cla" / "summary.json"), "CLalpha");
  MESSAGE("quasi-steady CL_alpha " << run_slope << ", squall cla " << cla_slope << " per rad");
  CHECK(run_slope > 5.0);  // NACA 0012 at M 0.5: about 2 pi / beta = 7.3 on a fine grid
  CHECK(run_slope == doctest::Approx(cla_slope).epsilon(1e-8));  // measured 3e-10
}

TEST_CASE("quasi-steady after a Newton-Krylov start: the linear sensitivity solve's slope is squall cla's") {
  const scratch_cleanup cleanup;
  const auto dir = scratch_dir("cla-quasi-nk");
  // the case above; its steady start by Newton-Krylov (20 LU-SGS iterations first), so the
  // quasi-steady model's slope comes from F(x) = Im R(Q0 + i h x) / h = 0 solved with the
  // Newton steps' operator (run_steady.hpp, sensitivity_cl_alpha); the reference is squall
  // cla's complex step with LU-SGS from the free stream, both parts converged 11 orders
  std::string c = quasi_steady_case();
  write_text(dir / "q.toml", c);
  const std::string numerics = "[numerics]\n";
  REQUIRE(c.find(numerics) != std::string::npos);
  c.replace(c.find(numerics), numerics.size(), numerics + "steady_method = \"newton-krylov\"\nnewton_start = 20\n");
  write_text(dir / "nk.toml", c);
  auto r = cli({"run", (dir / "nk.toml").string(), "--out", (dir / "run").string()});
  INFO(r.out);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("linear sensitivity steps") != std::string::npos);
  CHECK(r.out.find("warning") == std::string::npos);
  r = cli({"cla", (dir / "q.toml").string(), "--out", (dir / "cla").string()});
  REQUIRE(r.status == 0);
  const double run_slope = json_field(read_text(dir / "run" / "summary.json"), "CLalpha");
  const double cla_slope = json_field(read_text(dir / "cla" / "summary.json"), "CLalpha");
  MESSAGE("sensitivity solve CL_alpha " << run_slope << ", squall cla " << cla_slope << " per rad");
  CHECK(run_slope > 5.0);
  CHECK(run_slope == doctest::Approx(cla_slope).epsilon(1e-8));
}
