// Complex-step derivatives through the elastic direct couplings (issue 8, part 3): the
// flow, the modal grid deformation (Eq. 4) with its GCL source, the generalised forces
// and the Eq. 6 stepper in std::complex<double>, the reduced frequency w = omega c /
// V_inf of an elastic mode carrying i h (it enters the modal stiffness w^2). Im / h of
// the histories must equal central finite differences of two real runs with the same
// steps and subiterations (both differentiate the same discrete map), and Re must be the
// real run.
//
// Case: the supersonic biconvex cruise of test_coupled_complex_step (biconvex_cruise.hpp)
// in a 1 - cos gust of H = 2 chords, 40 steps of dt = 0.1, three subiterations; one
// camber mode u = (0, (x - 0.25)^2) (x clamped to the chord) of w = 0.8, C = 0.05, 2 %
// damping, deforming the grid within 1.5 chords of the wall. Reference: fourth-order
// central differences at relative step 1e-3 (see the test for why).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <complex>
#include <iomanip>
#include <vector>

#include "coupling/biconvex_cruise.hpp"
#include "squall/coupling/rigid_elastic_coupling.hpp"
#include "squall/gust/gust_field.hpp"
#include "squall/gust/profiles.hpp"
#include "squall/solver/complex_step.hpp"

using namespace squall;
using squall::test::relative_gap;

namespace {

using cplx = std::complex<double>;
constexpr double h_cs = 1e-30, C1 = 0.1, w0 = 0.02, gradient = 2.0, dt = 0.1, decay = 1.5;
constexpr double omega_base = 0.8, C_mode = 0.05, zeta = 0.02;
constexpr int steps = 40, subiterations = 3;

/// The histories of one run: plunge z, its acceleration z'' (C2 dn), the mode's q and
/// its generalised force Cq (rigid + elastic), or q, q' and Cq (elastic only: z = q').
template <class Real>
struct histories {
  std::vector<Real> z, a, q, cq;
};

/// One coupled run with the mode's reduced frequency `omega`: with the free plunge
/// (direct_rigid_elastic_coupling) or the mode alone (direct_modal_coupling).
template <class Real>
histories<Real> run(const test::biconvex_cruise& bc, Real omega, bool with_plunge) {
  auto flow = bc.start<Real>();
  const Real cl0 = flow.forces(bc.ref).CL;
  const auto field = make_gust_field<2>(one_minus_cosine_gust<Real>{Real(w0), Real(gradient)}, Real(bc.alpha),
                                        Real(0.0), svec<Real, 2>{Real(0.25), Real(0.0)});
  flow.set_gust([field](const svec<Real, 2>& x, double t) { return field.velocity(x, t); });
  elastic_mode<2, Real> mode;
  mode.shape = [](const svec<double, 2>& x) {
    const double s = std::clamp(x[0], 0.0, 1.0) - 0.25;
    return svec<double, 2>{0.0, s * s};
  };
  mode.C = Real(C_mode);
  mode.omega = omega;
  mode.zeta = Real(zeta);
  histories<Real> r;
  if (with_plunge) {
    basic_rigid_section_parameters<Real> p;
    p.plunge.C = Real(C1);
    p.plunge.c0 = cl0;
    direct_rigid_elastic_coupling<2, euler_solver<2, Real>> c(flow, p, {mode}, bc.ref, decay);
    for (int n = 0; n < steps; ++n) {
      c.step(dt, subiterations, 0.5);
      r.z.push_back(c.z());
      r.a.push_back(c.zddot());
      r.q.push_back(c.q(0));
      r.cq.push_back(c.generalised_forces()[0]);
    }
  } else {
    direct_modal_coupling<2, euler_solver<2, Real>> c(flow, {mode}, bc.ref, decay);
    for (int n = 0; n < steps; ++n) {
      c.step(dt, subiterations, 0.5);
      r.z.push_back(c.state().qdot[0]);
      r.a.push_back(c.coefficients().CL);
      r.q.push_back(c.state().q[0]);
      r.cq.push_back(c.generalised_forces()[0]);
    }
  }
  return r;
}

}  // namespace

TEST_CASE("complex step in an elastic mode's frequency: the coupled histories against central differences") {
  const test::biconvex_cruise bc;
  for (const bool with_plunge : {true, false}) {
    const std::string what = with_plunge ? "plunge + elastic mode" : "elastic mode alone";
    CAPTURE(what);
    auto t0 = std::chrono::steady_clock::now();
    const auto base = run<double>(bc, omega_base, with_plunge);
    const double real_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    const auto cs = run<cplx>(bc, cplx(omega_base, h_cs), with_plunge);
    const double complex_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string names[] = {with_plunge ? "z" : "q'", with_plunge ? "z''" : "CL", "q", "Cq"};
    auto member = [](auto& h, int k) -> auto& { return k == 0 ? h.z : k == 1 ? h.a : k == 2 ? h.q : h.cq; };
    // Re vs the real run
    double real_gap = 0.0;
    for (int k = 0; k < 4; ++k) real_gap = std::max(real_gap, relative_gap(split(member(cs, k), h_cs).value, member(base, k)));
    MESSAGE(what << ": real part vs the real run " << real_gap << "; complex run " << complex_s << " s = "
                 << complex_s / real_s << " real runs");
    CHECK(real_gap < 1e-13);
    // Im / h vs finite differences of real runs. The flow's histories depend on w only
    // through the small deflection (|d z / dw| ~ 1e-2 |z|), so a second-order central
    // difference is round-off bound at relative steps <= 1e-4 (1e-14 |z| / (2 dw), about
    // 1e-8 of the derivative there, and its size moves with the rounding of the real
    // runs: 1.2e-8 and 3.3e-8 on two builds of equal kernels) and truncation bound above
    // (2.6e-7 at 1e-3). The reference is therefore the fourth-order central difference
    // (8 [f(w + d) - f(w - d)] - [f(w + 2d) - f(w - 2d)]) / (12 d) at relative d = 1e-3:
    // truncation O(d^4), round-off 1e-14 / (1e-3 1e-2), about 1e-9. The second-order
    // difference at 1e-4 is reported beside it.
    const double dx = 1e-3 * omega_base, dx2 = 1e-4 * omega_base;
    const auto p1 = run<double>(bc, omega_base + dx, with_plunge), m1 = run<double>(bc, omega_base - dx, with_plunge);
    const auto p2 = run<double>(bc, omega_base + 2.0 * dx, with_plunge),
               m2 = run<double>(bc, omega_base - 2.0 * dx, with_plunge);
    const auto ps = run<double>(bc, omega_base + dx2, with_plunge), ms = run<double>(bc, omega_base - dx2, with_plunge);
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      std::vector<double> fd4, fd2;
      for (int n = 0; n < steps; ++n) {
        fd4.push_back((8.0 * (member(p1, k)[n] - member(m1, k)[n]) - (member(p2, k)[n] - member(m2, k)[n])) /
                      (12.0 * dx));
        fd2.push_back((member(ps, k)[n] - member(ms, k)[n]) / (2.0 * dx2));
      }
      const auto d = split(member(cs, k), h_cs).derivative;
      const double g = relative_gap(d, fd4), g2 = relative_gap(d, fd2), big = std::fabs(fd4.back());
      worst = std::max(worst, g);
      MESSAGE(std::setprecision(3) << what << ": d" << names[k] << "/dw complex step vs fourth-order difference (1e-3) "
                                   << g << ", vs central difference (1e-4) " << g2 << " relative (|FD| at the end "
                                   << big << ")");
      CHECK(big > 1e-6);  // the frequency does move every history
      // the mode's own q carries the derivative at O(1): no 1e-2 loss of digits
      if (k == 2) CHECK(g < 1e-10);  // measured 6.8e-12 (plunge + mode), 1.0e-11 (mode alone)
    }
    CHECK(worst < 1e-8);  // measured 1.7e-9 (z'', plunge + mode), 1.0e-9 (CL, mode alone)
  }
}
