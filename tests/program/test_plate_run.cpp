/// \file
/// \brief dof = "modal" with the built-in plate model ([dynamics.plate]) through the
/// whole program flow (`squall run`) on a 3D wing: the ONERA M6 planform on the tiny
/// M6 grid (1 920 cells). A very heavy, very stiff plate must fly as the rigid airplane
/// (dof = "plunge") to a tight tolerance, and its first mode must vibrate at the plate
/// model's frequency as the Eq. 6 integrator (BDF2 at phi = 0.5) renders it, which is
/// 0.45 % below the exact frequency at omega dt = 0.118: the fit is held to a tenth of that.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "program_test_utils.hpp"
#include "squall/dynamics/plate_modes.hpp"
#include "squall/gas/atmosphere.hpp"
#include "squall/mesh/generators.hpp"
#include "vibration_fit.hpp"

using namespace squall;
using namespace squall::program::test;
namespace fs = std::filesystem;

namespace {

constexpr double metres_per_unit = oneram6_planform::root_chord_m;  // grid unit = root chord 0.8059 m
constexpr double dt = 0.2;
constexpr int steps = 300;  // 60 c / V: five periods of the first plate mode

// The plate: the M6 planform, 2 cm thick, 3e8 kg/m^3 and 1.6e16 Pa: f1 = 17.9 Hz
// (omega c / V = 0.59 at M 0.5, 8000 m) and C = rho S c / (2 M1) = 2.1e-7, so the
// wing deflects by ~1e-8 c and the flow cannot tell it from the rigid one.
constexpr double plate_E = 1.6e16, plate_rho = 3e8, plate_h = 0.02, plate_nu = 0.3;

std::string plate_case(const std::string& dynamics) {
  std::ostringstream s;
  s.precision(17);
  s << "[grid]\ngenerator = \"oneram6 level=tiny\"\nmeters_per_unit = " << metres_per_unit << "\n"
    << "[reference]\nlength = 1.0\narea = " << oneram6_planform::area() << "\nmoment_center = [0.25, 0.0, 0.0]\n"
    << "[flow]\nmach = 0.5\nalpha_deg = 2.0\naltitude_m = 8000.0\n"
    << "[numerics]\ncfl = 50.0\niterations = 400\nresidual_drop = 8.0\n"
    << "[unsteady]\ndt = " << dt << "\nsteps = " << steps << "\nsubiterations = 3\n"
    << "[gust]\ntype = \"one-minus-cosine\"\namplitude = 0.02\ngradient_lengths = 1.0\nfront_x = 0.0\n"
    << "[dynamics]\nmethod = \"direct\"\ntrim_cl = 0.15\n" << dynamics << "[run]\nanalysis = \"unsteady\"\n";
  return s.str();
}

std::string plate_table() {
  std::ostringstream s;
  s.precision(17);
  s << "[dynamics.plate]\nroot_chord = 1.0\ntip_chord = " << oneram6_planform::tip_chord()
    << "\nsemispan = " << oneram6_planform::semispan << "\nle_sweep_deg = " << oneram6_planform::le_sweep_deg
    << "\nroot_le_x = 0.0\nthickness_m = " << plate_h << "\nyoungs_modulus_pa = " << plate_E
    << "\npoisson = " << plate_nu << "\ndensity_kg_m3 = " << plate_rho << "\nmodes = 2\n";
  return s.str();
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

double max_abs_deviation(const std::vector<double>& a, double ref) {
  double d = 0.0;
  for (double v : a) d = std::max(d, std::fabs(v - ref));
  return d;
}

}  // namespace

TEST_CASE("plate-model run on a 3D wing: the heavy, stiff plate flies as the rigid wing and vibrates at its mode's BDF2 frequency") {
  scratch_cleanup cleanup;
  const auto dir = scratch_dir("plate_run");
  write_text(dir / "plate.toml", plate_case("dof = \"modal\"\n") + plate_table());
  write_text(dir / "rigid.toml", plate_case("dof = \"plunge\"\n"));
  auto r = cli({"run", (dir / "plate.toml").string(), "--out", (dir / "plate").string(), "--force"});
  REQUIRE_MESSAGE(r.status == 0, r.out << r.err);
  CHECK(r.out.find("elastic modes of the plate model: 2 modes") != std::string::npos);
  r = cli({"run", (dir / "rigid.toml").string(), "--out", (dir / "rigid").string(), "--force"});
  REQUIRE_MESSAGE(r.status == 0, r.out << r.err);

  std::vector<std::string> nm, nr;
  const auto m = csv_columns(read_text(dir / "plate" / "history.csv"), nm);
  const auto g = csv_columns(read_text(dir / "rigid" / "history.csv"), nr);
  // design.md: the rigid columns, then q1..qn, q1dot..qndot (q1 the plunge z / c)
  const std::vector<std::string> expected{"t",  "w_gust", "z",  "zdot", "alpha_motion", "dn", "CL",    "CD",    "CM",
                                          "CN", "CA",     "q1", "q2",   "q3",           "q1dot", "q2dot", "q3dot"};
  CHECK(nm == expected);
  REQUIRE(column(m, nm, "t").size() == std::size_t(steps + 1));
  REQUIRE(column(g, nr, "t").size() == std::size_t(steps + 1));
  CHECK(column(m, nm, "q1") == column(m, nm, "z"));

  // 1. the rigid run's history: a deflection of ~1e-8 c changes the lift by ~1e-8; the
  // two runs go through different couplings (rigid vs rigid + elastic), so a wrong
  // generalised force, a plate mode pushing the plunge or a grid moved twice would show
  // at the size of the gust response itself
  const double cl0 = column(g, nr, "CL").front();
  const double dz = max_abs_difference(column(m, nm, "z"), column(g, nr, "z"));
  const double dcl = max_abs_difference(column(m, nm, "CL"), column(g, nr, "CL"));
  const double dcm = max_abs_difference(column(m, nm, "CM"), column(g, nr, "CM"));
  const double zmax = max_abs_deviation(column(g, nr, "z"), 0.0);
  const double clmax = max_abs_deviation(column(g, nr, "CL"), cl0);
  const double cmmax = max_abs_deviation(column(g, nr, "CM"), column(g, nr, "CM").front());
  const auto q = column(m, nm, "q2");
  const double qmax = max_abs_deviation(q, 0.0);
  MESSAGE("rigid run: largest z " << zmax << ", CL - CL0 " << clmax << "; plate run differs by z " << dz << ", CL " << dcl
                                  << ", CM " << dcm << "; largest elastic q2 " << qmax << ", q3 "
                                  << max_abs_deviation(column(m, nm, "q3"), 0.0));
  CHECK(zmax > 1e-3);
  CHECK(clmax > 1e-2);
  CHECK(qmax > 0.0);
  CHECK(qmax < 1e-6);
  CHECK(dz < 1e-6 * zmax);
  CHECK(dcl < 1e-6 * clmax);
  CHECK(dcm < 1e-6 * cmmax);

  // 2. after the gust (2 chords long, off the wing by t ~ 3.5) the plate vibrates about a
  // slowly varying static deflection (the plunging wing's load still changes): fit q =
  // a + b t + c t^2 + A cos(w t) + B sin(w t) over t > 20 for trial w, 1e-4 apart
  const auto atm = isa_atmosphere(8000.0);
  const double V = 0.5 * atm.speed_of_sound_m_s, c = metres_per_unit;
  const dynamics::trapezoidal_planform pf{c, oneram6_planform::tip_chord() * c, oneram6_planform::semispan * c,
                                          oneram6_planform::le_sweep_deg * std::numbers::pi / 180.0, 0.0};
  const auto pm = dynamics::compute_plate_modes(pf, dynamics::plate_material::isotropic(plate_E, plate_nu, plate_rho),
                                                dynamics::uniform_thickness(plate_h), 2);
  const double w_mode = pm.omega(0) * c / V;
  // BDF2 on y' = i w y: (3/2 - i w dt) z^2 - 2 z + 1/2 = 0, principal root z = e^{i w_h dt} |z|
  const std::complex<double> iwh(0.0, w_mode * dt);
  const auto zroot = (2.0 + std::sqrt(1.0 + 2.0 * iwh)) / (3.0 - 2.0 * iwh);
  const double w_bdf2 = std::arg(zroot) / dt;
  const auto t = column(m, nm, "t");
  std::vector<double> q_scaled(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) q_scaled[k] = q[k] / qmax;
  const auto fit = fit_vibration(t, q_scaled, 20.0, w_mode, 1e-4);
  const double best = fit.omega, best_misfit = fit.rms;
  MESSAGE("plate mode 1: " << pm.frequency_hz(0) << " Hz, w c / V = " << w_mode << "; BDF2 renders it at " << w_bdf2
                           << " (ratio " << w_bdf2 / w_mode << "); fitted " << best << " (ratio to BDF2 " << best / w_bdf2
                           << ", RMS misfit " << best_misfit << " of the peak q)");
  CHECK(w_mode * dt == doctest::Approx(0.118).epsilon(0.02));  // the setting the comment's 0.46 % is for
  CHECK(std::fabs(best / w_bdf2 - 1.0) < 4.6e-4);
  CHECK(best_misfit < 0.05);
}
