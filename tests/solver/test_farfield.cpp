/// \file
/// \brief The characteristic far-field ghost state (boundary_conditions.hpp): the 1D
/// Riemann invariants it is built from, the entropy and tangential velocity of the side
/// the flow enters from, and the supersonic limits.

#include <doctest/doctest.h>

#include <cmath>
#include <complex>

#include "squall/solver/boundary_conditions.hpp"

using namespace squall;

namespace {

const ideal_gas gas;
const double g = gas.gamma;

double normal_velocity(const state<double, 3>& w, const vec<double, 3>& n) {
  return w[1] * n[0] + w[2] * n[1] + w[3] * n[2];
}
double sound(const state<double, 3>& w) { return std::sqrt(g * w[4] / w[0]); }
double entropy(const state<double, 3>& w) { return w[4] / std::pow(w[0], g); }

/// The state's tangential velocity (v - (v.n) n), component c.
double tangential(const state<double, 3>& w, const vec<double, 3>& n, int c) {
  return w[std::size_t(1 + c)] - normal_velocity(w, n) * n[c];
}

}  // namespace

TEST_CASE("far field, subsonic: R+ from inside, R- from outside, entropy and tangential velocity upstream") {
  const vec<double, 3> n{0.6, 0.0, 0.8};  // outward unit normal
  // free stream M 0.8 along x (p = 1/gamma: c = 1) and an interior state near it
  state<double, 3> winf{1.0, 0.8, 0.0, 0.05, 1.0 / g};
  state<double, 3> wi{1.07, 0.74, 0.03, 0.02, 1.1 / g};
  for (const bool outflow : {true, false}) {
    CAPTURE(outflow);
    if (!outflow) {  // turn both states so the normal velocity points in
      winf[1] = -winf[1];
      wi[1] = -wi[1];
    }
    const auto wb = farfield_state<3>(gas, wi, winf, n);
    const double vb = normal_velocity(wb, n), cb = sound(wb);
    CHECK(vb + 2.0 * cb / (g - 1.0) == doctest::Approx(normal_velocity(wi, n) + 2.0 * sound(wi) / (g - 1.0)).epsilon(1e-14));
    CHECK(vb - 2.0 * cb / (g - 1.0) == doctest::Approx(normal_velocity(winf, n) - 2.0 * sound(winf) / (g - 1.0)).epsilon(1e-14));
    CHECK(std::fabs(vb) < cb);
    CHECK((vb > 0.0) == outflow);
    const auto& up = outflow ? wi : winf;
    CHECK(entropy(wb) == doctest::Approx(entropy(up)).epsilon(1e-14));
    for (int c = 0; c < 3; ++c) CHECK(tangential(wb, n, c) == doctest::Approx(tangential(up, n, c)).epsilon(1e-14));
    // the density the two-pow form gives, (cb^2 / (gamma s))^(1/(gamma-1)) (Blazek Sec. 8.4)
    CHECK(wb[0] == doctest::Approx(std::pow(cb * cb / (g * entropy(up)), 1.0 / (g - 1.0))).epsilon(1e-14));
  }
}

TEST_CASE("far field: the free stream is its own ghost; supersonic normal flow takes all from upstream") {
  const vec<double, 3> n{0.0, 1.0, 0.0};
  const state<double, 3> winf{1.0, 0.3, -0.2, 0.1, 1.0 / g};
  const auto same = farfield_state<3>(gas, winf, winf, n);
  for (std::size_t v = 0; v < 5; ++v) CHECK(same[v] == doctest::Approx(winf[v]).epsilon(1e-15));
  const state<double, 3> fast_out{0.9, 0.1, 2.5, 0.0, 0.8 / g};  // v.n = 2.5 > c = 0.94
  const auto out = farfield_state<3>(gas, fast_out, winf, n);
  for (std::size_t v = 0; v < 5; ++v) CHECK(out[v] == fast_out[v]);
  const state<double, 3> fast_in_inf{1.0, 0.0, -2.0, 0.0, 1.0 / g};  // v.n = -2 < -c = -1
  const auto in = farfield_state<3>(gas, fast_in_inf, fast_in_inf, n);
  for (std::size_t v = 0; v < 5; ++v) CHECK(in[v] == fast_in_inf[v]);
}

TEST_CASE("far field: complex step of the ghost density equals a central difference") {
  const vec<double, 3> n{0.6, 0.0, 0.8};
  const state<double, 3> winf{1.0, 0.8, 0.0, 0.05, 1.0 / g};
  const state<double, 3> wi{1.07, 0.74, 0.03, 0.02, 1.1 / g};
  auto rho_b = [&](auto x) {
    using T = decltype(x);
    state<T, 3> a, b;
    vec<T, 3> nn;
    for (std::size_t v = 0; v < 5; ++v) {
      a[v] = T(wi[v]);
      b[v] = T(winf[v]);
    }
    for (int c = 0; c < 3; ++c) nn[c] = T(n[c]);
    a[0] = a[0] + x;  // d/d rho_i
    return farfield_state<3>(gas, a, b, nn)[0];
  };
  const double h = 1e-30, e = 1e-6;
  const double cs = rho_b(std::complex<double>(0.0, h)).imag() / h;
  const double fd = (rho_b(e) - rho_b(-e)) / (2.0 * e);
  CHECK(std::fabs(cs) > 1e-3);
  CHECK(cs == doctest::Approx(fd).epsilon(1e-8));
}
