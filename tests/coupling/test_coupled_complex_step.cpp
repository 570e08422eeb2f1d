// Complex-step derivatives through the coupled unsteady response (issue 8, part 3): the
// direct coupling (Sec. 3.1) of the flow and the plunging rigid airplane, run with
// std::complex<double> storage (flow, moving grid and its GCL source, gust field, Eq. 6
// stepper), a complex step i h in one input. Im z(t) / h and Im z''(t) / h (z'' = C1
// (CL - CL0) = C2 dn) must equal central finite differences of two real runs with the
// same steps and subiterations: both differentiate the same discrete map, so the
// agreement measures the finite difference's truncation and round-off, not the
// subiteration convergence. Inputs: the gust amplitude W0 / V_inf, the airplane mass
// (through C1 = rho S c / (2 M)) of the free plunge, and the reduced frequency of a
// plunge spring (omega c / V_inf = 0.3, the one-mode form of a modal frequency).
//
// Case: the supersonic biconvex (5 %, M 2, alpha 1 deg, 60 x 20 cells) of the steady
// complex-step tests, in a 1 - cos gust of H = 2 chords, 40 steps of dt = 0.1, three
// subiterations per step. The finite-difference steps are relative 1e-5 (truncation
// ~1e-10; round-off ~1e-16 / 1e-5).
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "coupling/biconvex_cruise.hpp"
#include "solver/mapped_grid.hpp"
#include "squall/coupling/direct_coupling.hpp"
#include "squall/gust/gust_field.hpp"
#include "squall/gust/profiles.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/solver/complex_step.hpp"

using namespace squall;
using squall::test::relative_gap;

namespace {

using cplx = std::complex<double>;
constexpr double h_cs = 1e-30;
constexpr double C1_base = 0.1, w0_base = 0.02, gradient = 2.0;
constexpr double dt = 0.1;
constexpr int steps = 40, subiterations = 3;

/// The inputs the response is differentiated by.
enum class input { gust_amplitude, mass, spring_frequency };

/// The scalar inputs of a run, in the run's scalar: the host-side struct of the
/// generic complex-step hook (solver/complex_step.hpp), which seeds any member.
template <class T>
struct coupled_inputs {
  T w0;     ///< gust amplitude W0 / V_inf
  T mass;   ///< airplane mass over its base value: C1 = C1_base / mass
  T omega;  ///< reduced frequency of a plunge spring
};
constexpr double spring = 0.3;  ///< the plunge spring (reduced omega) of the frequency runs

struct cruise_case : test::biconvex_cruise {
  /// One coupled run with the inputs W0 = w0, C1 = C1_base / m (m the mass over its
  /// base value), plunge spring omega: the histories z(t) and z''(t).
  template <class Real>
  std::pair<std::vector<Real>, std::vector<Real>> run(const coupled_inputs<Real>& in) const {
    auto flow = start<Real>();
    const Real cl0 = flow.forces(ref).CL;
    const auto field = make_gust_field<2>(one_minus_cosine_gust<Real>{in.w0, Real(gradient)}, Real(alpha), Real(0.0),
                                          svec<Real, 2>{Real(0.25), Real(0.0)});
    flow.set_gust([field](const svec<Real, 2>& x, double t) { return field.velocity(x, t); });
    basic_rigid_section_parameters<Real> p;
    p.plunge.C = Real(C1_base) / in.mass;
    p.plunge.c0 = cl0;
    p.plunge.omega = in.omega;
    p.plunge.zeta = Real(0.0);
    direct_rigid_coupling<2, euler_solver<2, Real>> c(flow, p, ref, 0.5);
    std::pair<std::vector<Real>, std::vector<Real>> r;
    for (int n = 0; n < steps; ++n) {
      c.step(dt, subiterations, 0.5);
      r.first.push_back(c.z());
      r.second.push_back(c.zddot());
    }
    return r;
  }
};

/// The inputs of a run; the spring is only in the frequency runs (d/domega = 0 at 0).
template <class T>
coupled_inputs<T> base_inputs(input x) {
  return {T(w0_base), T(1.0), T(x == input::spring_frequency ? spring : 0.0)};
}
template <class T>
T coupled_inputs<T>::*member(input x) {
  return x == input::gust_amplitude ? &coupled_inputs<T>::w0
         : x == input::mass         ? &coupled_inputs<T>::mass
                                    : &coupled_inputs<T>::omega;
}

const char* name_of(input x) {
  return x == input::gust_amplitude ? "gust amplitude" : x == input::mass ? "mass" : "spring frequency";
}


std::size_t peak_index(const std::vector<double>& v) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[k]) k = i;
  return k;
}

}  // namespace

TEST_CASE("complex step through the direct coupling: z(t) and z''(t) against central differences") {
  const cruise_case cc;
  double real_seconds = 0.0, complex_seconds = 0.0;
  for (const input x : {input::gust_amplitude, input::mass, input::spring_frequency}) {
    const std::string what = name_of(x);
    CAPTURE(what);
    auto at = [&](double delta) {
      auto in = base_inputs<double>(x);
      in.*member<double>(x) += delta;
      return cc.run<double>(in);
    };
    const double dx = 1e-5 * base_inputs<double>(x).*member<double>(x);
    const auto plus = at(dx), minus = at(-dx);
    auto t0 = std::chrono::steady_clock::now();
    const auto base = at(0.0);
    real_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // the generic hook: the complex inputs, the member that takes i h, the solve
    t0 = std::chrono::steady_clock::now();
    const auto cs = complex_step(
        base_inputs<cplx>(x), [m = member<cplx>(x)](coupled_inputs<cplx>& in, cplx s) { in.*m += s; },
        [&](const coupled_inputs<cplx>& in) { return cc.run<cplx>(in); });
    complex_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& [z_re, a_re] = cs.value;
    const auto& [dz_cs, da_cs] = cs.derivative;
    std::vector<double> dz_fd, da_fd;
    for (int k = 0; k < steps; ++k) {
      dz_fd.push_back((plus.first[k] - minus.first[k]) / (2.0 * dx));
      da_fd.push_back((plus.second[k] - minus.second[k]) / (2.0 * dx));
    }
    // the real part of the complex run is the real run
    const double real_gap = std::max(relative_gap(z_re, base.first), relative_gap(a_re, base.second));
    const double gz = relative_gap(dz_cs, dz_fd), ga = relative_gap(da_cs, da_fd);
    // the peak load factor's derivative: the derivative at the sample where it peaks
    const std::size_t kp = peak_index(base.second);
    const double peak_cs = da_cs[kp];
    const double peak_fd =
        (plus.second[peak_index(plus.second)] - minus.second[peak_index(minus.second)]) / (2.0 * dx);
    MESSAGE(std::setprecision(10) << what << ": real part vs real run " << real_gap << "; dz/dX CS vs FD " << gz
                                  << ", dz''/dX " << ga << " (|dz/dX| at the end " << std::fabs(dz_fd.back())
                                  << "); peak z'' at step " << kp + 1 << ": d/dX CS " << peak_cs << ", FD " << peak_fd);
    CHECK(real_gap < 1e-13);
    CHECK(std::fabs(dz_fd.back()) > 1e-6);  // the input does move the airplane
    CHECK(gz < 1e-6);
    CHECK(ga < 1e-6);
    CHECK(std::fabs(peak_cs - peak_fd) < 1e-6 * std::fabs(peak_fd));
  }
  MESSAGE("cost of a complex coupled run: " << complex_seconds / real_seconds << " real runs ("
                                            << complex_seconds / 3.0 << " s each)");
}

TEST_CASE("complex storage on a moving grid in a gust keeps the free stream, both parts") {
  // a pitching and plunging grid whose amplitudes carry i h, in a 1 - cos gust whose
  // amplitude carries i h, over an empty domain: the GCL source (Eq. 1) must cancel the
  // motion and the gust exactly in the real part and in the derivative (Im / h)
  std::array<int, 3> n{8, 7, 6};
  const auto blocks = convert_blocks<cplx>(std::vector<block<2>>{test::mapped_block<2>(n, {0.0, 0.0}, {1.0, 1.0}, 0.03, 0.2, 5)});
  euler_solver<2, cplx> s(blocks, test::farfield_all<2>(), {cplx(0.7), cplx(0.2)}, discretisation{});
  const cplx pitch(0.2, h_cs), plunge(0.3, h_cs), w(0.07, h_cs);
  rigid_motion<2, cplx> m;
  m.centre = {cplx(0.25), cplx(0.0)};
  m.angle = [=](double t) { return pitch * std::sin(1.5 * t); };
  m.angle_rate = [=](double t) { return pitch * 1.5 * std::cos(1.5 * t); };
  const auto up = s.free_stream().lift_direction();
  m.translation = [=](double t) { return (plunge * std::sin(t)) * up; };
  m.translation_rate = [=](double t) { return (plunge * std::cos(t)) * up; };
  s.set_motion(m);
  const auto field = make_gust_field<2>(one_minus_cosine_gust<cplx>{w, cplx(0.4)}, cplx(0.2), cplx(0.2),
                                        svec<cplx, 2>{cplx(0.0), cplx(0.0)});
  s.set_gust([field](const svec<cplx, 2>& x, double t) { return field.velocity(x, t); });
  for (int it = 0; it < 10; ++it) s.physical_step(0.1, 3, 0.5);
  const auto u = s.free_stream().conservative(s.gas());
  double re = 0.0, im = 0.0;
  s.each_cell(0, [&](std::ptrdiff_t p, int, int, int) {
    const auto q = s.q(0).get(p);
    for (std::size_t v = 0; v < q.size(); ++v) {
      re = std::max(re, std::fabs(q[v].real() - u[v].real()));
      im = std::max(im, std::fabs(q[v].imag() - u[v].imag()) / h_cs);
    }
  });
  // the nodes did move with the step: the derivative of a node position is not zero
  const double dx = std::fabs(s.blocks()[0].node(4, 4)[1].imag()) / h_cs;
  MESSAGE("complex moving grid and gust: deviation " << re << ", of the derivative " << im << "; d y_node / dX " << dx);
  CHECK(re < 1e-12);
  CHECK(im < 1e-12);
  CHECK(dx > 1e-3);
}
