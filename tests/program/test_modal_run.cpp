/// \file
/// \brief dof = "modal" in the program (run_unsteady.hpp, case_modes.hpp): elastic modes
/// from a modes file next to the rigid plunge, history.csv's q and q-dot columns, a
/// heavy and stiff wing that reproduces the rigid airplane, its free vibration at the
/// file's frequency, the restart of a modal run, and the plate model's modes as the
/// case builds them.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "case_modes.hpp"
#include "case_parser.hpp"
#include "cli_runner.hpp"
#include "program_test_utils.hpp"
#include "squall/gas/atmosphere.hpp"
#include "vibration_fit.hpp"

using namespace squall;
using namespace squall::program;
using namespace squall::program::test;
namespace fs = std::filesystem;

namespace {

/// The small 2D unsteady case of test_restart, with `dynamics` as its [dynamics] body.
std::string modal_case(int steps, int every, const std::string& dynamics) {
  std::ostringstream s;
  s << "[grid]\ngenerator = \"naca n_around=32 n_normal=12 farfield=10 first_cell=0.01\"\n"
    << "[flow]\nmach = 0.5\nalpha_deg = 0.0\n[numerics]\ncfl = 100.0\niterations = 100\n"
    << "[unsteady]\ndt = 0.2\nsteps = " << steps << "\ncheckpoint_every = " << every << "\n"
    << "[gust]\ntype = \"one-minus-cosine\"\namplitude = 0.02\ngradient_lengths = 1.0\nfront_x = 0.0\n"
    << "[dynamics]\nmethod = \"direct\"\ntrim_cl = 0.3\n" << dynamics << "[run]\nanalysis = \"unsteady\"\n";
  return s.str();
}

}  // namespace

TEST_CASE("modal run: a heavy, stiff wing flies as the rigid airplane and vibrates at its own frequency") {
  scratch_cleanup cleanup;
  const auto dir = scratch_dir("modal");
  // 10 Hz, 1e4 kg: C = rho S c / (2 M) ~ 3e-5, so the wing's deflection is ~1e-5 c
  write_text(dir / "wing.modes", camber_modes(10.0, 1e4));
  const int steps = 500;  // 100 c / V_inf: six and a half periods of the mode
  write_text(dir / "modal.toml", modal_case(steps, 0, "dof = \"modal\"\nmodes = \"wing.modes\"\n"));
  write_text(dir / "rigid.toml", modal_case(steps, 0, "dof = \"plunge\"\n"));
  auto r = cli({"run", (dir / "modal.toml").string(), "--out", (dir / "modal").string(), "--force"});
  REQUIRE_MESSAGE(r.status == 0, r.out << r.err);
  CHECK(r.out.find("elastic modes from") != std::string::npos);
  r = cli({"run", (dir / "rigid.toml").string(), "--out", (dir / "rigid").string(), "--force"});
  REQUIRE_MESSAGE(r.status == 0, r.out << r.err);

  std::vector<std::string> nm, nr;
  const auto m = csv_columns(read_text(dir / "modal" / "history.csv"), nm);
  const auto g = csv_columns(read_text(dir / "rigid" / "history.csv"), nr);
  const std::vector<std::string> expected{"t",  "w_gust", "z",  "zdot", "alpha_motion", "dn",   "CL",
                                          "CD", "CM",     "CN", "CA",   "q1",           "q2",   "q1dot", "q2dot"};
  CHECK(nm == expected);
  REQUIRE(column(m, nm, "t").size() == std::size_t(steps + 1));
  CHECK(column(m, nm, "q1") == column(m, nm, "z"));
  CHECK(column(m, nm, "q1dot") == column(m, nm, "zdot"));

  // 1. the rigid motion: the plunge of the heavy, stiff wing is the rigid airplane's
  const auto zm = column(m, nm, "z"), zr = column(g, nr, "z"), q = column(m, nm, "q2"), qd = column(m, nm, "q2dot");
  double dz = 0.0, zmax = 0.0, qmax = 0.0;
  for (std::size_t k = 0; k < zm.size(); ++k) {
    dz = std::max(dz, std::fabs(zm[k] - zr[k]));
    zmax = std::max(zmax, std::fabs(zr[k]));
    qmax = std::max(qmax, std::fabs(q[k]));
  }
  MESSAGE("largest plunge " << zmax << ", largest difference from the rigid run " << dz << ", largest elastic q " << qmax);
  CHECK(zmax > 1e-3);
  CHECK(qmax > 0.0);
  CHECK(qmax < 1e-4);
  // the deflection (q ~ 1e-5 c) changes the lift by O(q): the plunge agrees to 1e-3 of its size
  CHECK(dz < 1e-3 * zmax);

  // 2. after the gust (1 chord long, past the airfoil by t = 3) and its wake's transient,
  // the wing vibrates freely about a slowly varying static deflection (the plunging
  // airplane's lift still changes): q = a + b t + c t^2 + A cos(w t) + B sin(w t) is
  // fitted by least squares over t > 20 for each trial w, and the best w must be the
  // mode's, 2 pi 10 Hz in V_inf / c
  const auto t = column(m, nm, "t");
  const auto atm = isa_atmosphere(8000.0);
  const double V = 0.5 * atm.speed_of_sound_m_s, w_mode = 2.0 * std::numbers::pi * 10.0 / V;  // c = 1 m
  const auto fit = fit_vibration(t, q, 20.0, w_mode, 1e-3);
  const double best = fit.omega, best_misfit = fit.rms;
  MESSAGE("free-vibration frequency " << best << " V_inf/c, the mode's " << w_mode << " (ratio " << best / w_mode
                                      << ", fit residual " << best_misfit << " for q up to " << qmax << ")");
  // the Eq. 6 scheme alone runs 0.22 % slow at omega dt = 0.08 (its period error,
  // measured on the free oscillator); the air adds a stiffness and damping of order C
  // ~ 1e-5; the trial frequencies are 0.1 % apart: within 0.5 %
  CHECK(std::fabs(best / w_mode - 1.0) < 5e-3);
  CHECK(best_misfit < 0.1 * qmax);  // the fit describes q (RMS misfit < 10 % of its peak)
}

TEST_CASE("modal run: restarted from its checkpoint and extended, the history equals the longer run byte for byte") {
  scratch_cleanup cleanup;
  const auto dir = scratch_dir("modal_restart");
  write_text(dir / "wing.modes", camber_modes(10.0, 50.0));
  const std::string dyn = "dof = \"modal\"\nmodes = \"wing.modes\"\ndamping = 0.02\n";
  write_text(dir / "long.toml", modal_case(16, 4, dyn));
  write_text(dir / "short.toml", modal_case(9, 4, dyn));
  auto r = cli({"run", (dir / "long.toml").string(), "--out", (dir / "long").string(), "--force"});
  REQUIRE_MESSAGE(r.status == 0, r.out << r.err);
  r = cli({"run", (dir / "short.toml").string(), "--out", (dir / "short").string(), "--force"});
  REQUIRE(r.status == 0);
  r = cli({"run", (dir / "long.toml").string(), "--out", (dir / "short").string(), "--restart",
           (dir / "short" / "checkpoint.bin").string()});
  REQUIRE_MESSAGE(r.status == 0, r.out << r.err);
  CHECK(r.out.find("restarting after step 9") != std::string::npos);
  CHECK(read_text(dir / "short" / "history.csv") == read_text(dir / "long" / "history.csv"));
  // a checkpoint of another mode count is refused
  write_text(dir / "two.modes", camber_modes(10.0, 50.0) + "mode 2 frequency_hz 30 generalised_mass 50\n" + [] {
    std::string s;
    for (int i = 0; i <= 8; ++i) s += "0 " + std::to_string(i / 8.0) + " 0\n";
    return s;
  }());
  write_text(dir / "two.toml", modal_case(16, 4, "dof = \"modal\"\nmodes = \"two.modes\"\n"));
  r = cli({"run", (dir / "two.toml").string(), "--out", (dir / "short").string(), "--restart",
           (dir / "short" / "checkpoint.bin").string()});
  CHECK(r.status == 2);
}

TEST_CASE("modal run: bad modes input is exit 2 with the file and line") {
  scratch_cleanup cleanup;
  const auto dir = scratch_dir("modal_bad");
  write_text(dir / "bad.modes", "squall-modes 1\nunits grid\nnormalisation generalised-mass\nnodes 2\n0 0 0\n1 0\n");
  write_text(dir / "bad.toml", modal_case(4, 0, "dof = \"modal\"\nmodes = \"bad.modes\"\n"));
  auto r = cli({"run", (dir / "bad.toml").string(), "--out", (dir / "o").string(), "--force"});
  CHECK(r.status == 2);
  CHECK(r.err.find("bad.modes: line 6: \"1 0\": expected the coordinates x y z of node 2 of 2") != std::string::npos);
  write_text(dir / "z.modes", camber_modes(10.0, 50.0) + "");
  {  // a 3D mode shape in a 2D case
    std::string t = camber_modes(10.0, 50.0);
    t.replace(t.rfind("0\n"), 2, "0.1\n");
    write_text(dir / "z.modes", t);
  }
  write_text(dir / "z.toml", modal_case(4, 0, "dof = \"modal\"\nmodes = \"z.modes\"\n"));
  r = cli({"run", (dir / "z.toml").string(), "--out", (dir / "o").string(), "--force"});
  CHECK(r.status == 2);
  CHECK(r.err.find("dz != 0 in a 2D case") != std::string::npos);
  write_text(dir / "d.toml", modal_case(4, 0, "dof = \"modal\"\nmodes = \"wing.modes\"\ndamping = [0.1, 0.2]\n"));
  write_text(dir / "wing.modes", camber_modes(10.0, 50.0));
  r = cli({"run", (dir / "d.toml").string(), "--out", (dir / "o").string(), "--force"});
  CHECK(r.status == 2);
  CHECK(r.err.find("[dynamics] damping has 2 values: expected one, or one per elastic mode (1)") != std::string::npos);
  // the model methods stay rigid
  write_text(dir / "m.toml", modal_case(4, 0, "dof = \"modal\"\nmodes = \"wing.modes\"\n"));
  std::string t = read_text(dir / "m.toml");
  t.replace(t.find("\"direct\""), 8, "\"unsteady-model\"");
  write_text(dir / "m.toml", t);
  r = cli({"run", (dir / "m.toml").string(), "--out", (dir / "o").string(), "--force"});
  CHECK(r.status == 4);
}

TEST_CASE("[dynamics.plate]: keys, refusals, and the case's plate modes are the library's") {
  const std::string base = "[grid]\nfile = \"g.xyz\"\nmeters_per_unit = 0.5\n[dynamics]\ndof = \"modal\"\n";
  const std::string plate = "[dynamics.plate]\nroot_chord = 1.2\ntip_chord = 0.8\nsemispan = 3.0\nle_sweep_deg = 20\n"
                            "thickness_m = 0.01\nyoungs_modulus_pa = 7e10\npoisson = 0.33\ndensity_kg_m3 = 2700\nmodes = 3\n";
  const auto cfg = parse_case_text(base + plate, "case.toml", "/c");
  REQUIRE(cfg.dynamics.plate);
  CHECK(cfg.dynamics.plate->modes == 3);
  CHECK_THROWS_WITH_AS(parse_case_text(base, "case.toml", "/c"),
                       doctest::Contains("needs modes = \"FILE\" (the mode shapes"), case_error);
  CHECK_THROWS_WITH_AS(parse_case_text(base + "modes = \"m.modes\"\n" + plate, "case.toml", "/c"),
                       doctest::Contains("modes and [dynamics.plate] are both given"), case_error);
  std::string no_e = plate;
  no_e.erase(no_e.find("youngs_modulus_pa"), std::string("youngs_modulus_pa = 7e10\n").size());
  CHECK_THROWS_WITH_AS(parse_case_text(base + no_e, "case.toml", "/c"),
                       "case.toml:6: [dynamics.plate] youngs_modulus_pa is missing: expected a Young's modulus > 0 in Pa",
                       case_error);
  CHECK_THROWS_WITH_AS(parse_case_text(base + plate + "thickness_ratio = 0.04\n", "case.toml", "/c"),
                       doctest::Contains("expected one of thickness_m (uniform) and thickness_ratio"), case_error);
  CHECK_THROWS_WITH_AS(parse_case_text(base + "rigid_modes = \"pitch\"\n" + plate, "case.toml", "/c"),
                       doctest::Contains("[dynamics] rigid_modes = \"pitch\": expected \"plunge\" or \"plunge-pitch\""),
                       case_error);
  CHECK_THROWS_WITH_AS(parse_case_text(base + "method = \"direct\"\nrigid_modes = \"plunge-pitch\"\n" + plate, "case.toml", "/c"),
                       doctest::Contains("needs pitch_inertia_kg_m2"), case_error);

  // the modes the case builds: the plate of the planform in metres (grid units x 0.5)
  const auto plane = dynamics::rigid_airplane::from_mass(8000.0, 0.8, 2.0, 0.5, 1000.0);
  std::ostringstream log;
  const auto modes = case_elastic_modes<3>(cfg, plane, 8.0, log);
  REQUIRE(modes.size() == 3);
  const dynamics::trapezoidal_planform pf{0.6, 0.4, 1.5, 20.0 * std::numbers::pi / 180.0, 0.0};
  const auto pm = dynamics::compute_plate_modes(pf, dynamics::plate_material::isotropic(7e10, 0.33, 2700.0),
                                                dynamics::uniform_thickness(0.01), 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(modes[i].omega == doctest::Approx(pm.omega(i) * 0.5 / plane.V_inf).epsilon(1e-12));
    CHECK(modes[i].C == doctest::Approx(plane.rho_inf * 2.0 * 0.5 / (2.0 * pm.generalised_mass(i))).epsilon(1e-12));
    // shape at a grid point (grid units) = the plate's deflection at that point in metres
    CHECK(modes[i].shape({1.0, 2.0, 0.05})[2] == doctest::Approx(pm.deflection(i, 0.5, 1.0)).epsilon(1e-12));
  }
  CHECK(log.str().find("elastic modes of the plate model: 3 modes") != std::string::npos);
  // a 2D case has no plate model
  CHECK_THROWS_WITH_AS(case_elastic_modes<2>(cfg, plane, 8.0, log), doctest::Contains("needs a 3D grid"), case_error);
}
