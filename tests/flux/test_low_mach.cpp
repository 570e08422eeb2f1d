/// \file
/// \brief Tests of Rieper's low-Mach fix (roe.hpp's decompose, low_mach = true): the
/// generic flux invariants, plain Roe at M >= 1, the O(M^2) scaling of the momentum
/// dissipation on a low-Mach face, complex step and batch lanes.

#include <cmath>

#include "flux_checks.hpp"
#include "squall/flux/numerical_flux.hpp"

namespace {

using namespace squall;
using namespace squall::test;

struct roe_lm {
  template <int Dim, class T>
  static state<T, Dim> eval(const ideal_gas& g, const state<T, Dim>& wl, const state<T, Dim>& wr,
                            const vec<T, Dim>& S, const T& s_dot) {
    return roe_flux<Dim>(g, wl, wr, S, s_dot, 0.1, true);
  }
};

struct modified_hllew_lm {
  template <int Dim, class T>
  static state<T, Dim> eval(const ideal_gas& g, const state<T, Dim>& wl, const state<T, Dim>& wr,
                            const vec<T, Dim>& S, const T& s_dot) {
    return numerical_flux<Dim>(flux_type::modified_hllew, g, wl, wr, S, s_dot, 0.1, true);
  }
};

/// A face at free-stream Mach m (c = 1): the low-Mach scaling of the jumps, Dp ~ m^2
/// and Dv ~ m (Guillard & Viozat's asymptotics), with a normal-velocity jump.
face_case<3> low_mach_case(double m) {
  const double p = 1.0 / 1.4;
  return {prim<3>(1.0, {m, 0.3 * m, -0.1 * m}, p),
          prim<3>(1.0 + 0.4 * m * m, {1.1 * m, 0.25 * m, -0.05 * m}, p + 0.5 * m * m),
          vec_of<3>({0.9, 0.3, 0.1}), 0.0};
}

/// |normal momentum component of the dissipation| 1/2 (F_l + F_r) - F of a face.
template <class Flux>
double normal_momentum_dissipation(const ideal_gas& gas, const face_case<3>& c) {
  const auto f = Flux::template eval<3>(gas, c.wl, c.wr, c.S, c.s_dot);
  const auto fl = gas.flux_w<3>(c.wl, c.S, c.s_dot);
  const auto fr = gas.flux_w<3>(c.wr, c.S, c.s_dot);
  const double area = std::sqrt(dot(c.S, c.S));
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d += (0.5 * (fl[1 + k] + fr[1 + k]) - f[1 + k]) * c.S[k] / area;
  return std::fabs(d);
}

struct roe_plain {
  template <int Dim, class T>
  static state<T, Dim> eval(const ideal_gas& g, const state<T, Dim>& wl, const state<T, Dim>& wr,
                            const vec<T, Dim>& S, const T& s_dot) {
    return roe_flux<Dim>(g, wl, wr, S, s_dot, 0.1, false);
  }
};

}  // namespace

TEST_CASE_TEMPLATE("low-Mach Roe: consistency, conservation, rotation, supersonic upwinding", T,
                   SQUALL_SCALAR_TYPES) {
  const ideal_gas gas;
  SUBCASE("2D") { check_flux_properties<roe_lm, T, 2>(gas); }
  SUBCASE("3D") { check_flux_properties<roe_lm, T, 3>(gas); }
  SUBCASE("3D, modified HLLEW") { check_flux_properties<modified_hllew_lm, T, 3>(gas); }
}

TEST_CASE("low-Mach Roe: plain Roe where the local Mach number is >= 1, different below") {
  const ideal_gas gas;
  // Left state at M 1.2 (mostly tangential: the face itself is subsonic), right at M 0.7.
  const auto S = vec_of<3>({1.0, 0.2, 0.0});
  const auto wl = prim<3>(1.0, {0.3, 1.16, 0.0}, 1.0 / 1.4);
  const auto wr = prim<3>(1.1, {0.2, 0.75, 0.1}, 0.8);
  const auto a = roe_flux<3>(gas, wl, wr, S, 0.0, 0.1, true);
  const auto b = roe_flux<3>(gas, wl, wr, S, 0.0, 0.1, false);
  for (std::size_t k = 0; k < 5; ++k) CHECK(a[k] == b[k]);
  const auto c = low_mach_case(0.15);
  const auto f = roe_flux<3>(gas, c.wl, c.wr, c.S, 0.0, 0.1, true);
  const auto g = roe_flux<3>(gas, c.wl, c.wr, c.S, 0.0, 0.1, false);
  CHECK(std::fabs(f[1] - g[1]) > 1e-3 * 0.15);
}

TEST_CASE("low-Mach Roe: normal-momentum dissipation O(M^2) instead of Roe's O(M)") {
  // Roe's acoustic dissipation 1/2 rho c Dvn ~ M, 1/M larger than the physical pressure
  // differences ~ M^2 of the flow (the cause of the spurious O(M) pressure field); the
  // fix's z Dvn ~ M^2 matches them. Over M = 0.01 -> 0.0001 the ratio D / M^2 stays within
  // a factor 1.3 with the fix and grows like 1/M (factor ~100) without it.
  const ideal_gas gas;
  double lm[3], roe[3];
  const double ms[3] = {0.01, 0.001, 0.0001};
  for (int i = 0; i < 3; ++i) {
    const auto c = low_mach_case(ms[i]);
    lm[i] = normal_momentum_dissipation<roe_lm>(gas, c) / (ms[i] * ms[i]);
    roe[i] = normal_momentum_dissipation<roe_plain>(gas, c) / (ms[i] * ms[i]);
    MESSAGE("M " << ms[i] << ": D/M^2 low-Mach " << lm[i] << ", Roe " << roe[i]);
  }
  for (int i = 1; i < 3; ++i) {
    CHECK(lm[i] / lm[0] > 1.0 / 1.3);
    CHECK(lm[i] / lm[0] < 1.3);
    CHECK(roe[i] / roe[i - 1] > 5.0);  // first order in M: ~10 per decade
  }
  // at M 0.15 (the NACA 0012 case) the fix removes most of Roe's dissipation on this face
  const auto c = low_mach_case(0.15);
  const double r = normal_momentum_dissipation<roe_lm>(gas, c) / normal_momentum_dissipation<roe_plain>(gas, c);
  MESSAGE("M 0.15: low-Mach / Roe normal-momentum dissipation " << r);
  CHECK(r < 0.5);
}

TEST_CASE("low-Mach Roe: complex-step derivatives equal central finite differences") {
  const ideal_gas gas;
  for (const auto& c : generic_cases<2>()) check_complex_step<roe_lm, 2>(gas, c);
  for (const auto& c : generic_cases<3>()) check_complex_step<roe_lm, 3>(gas, c);
  check_complex_step<roe_lm, 3>(gas, low_mach_case(0.15));
  check_complex_step<modified_hllew_lm, 3>(gas, low_mach_case(0.15));
}

TEST_CASE("low-Mach Roe: batch lanes agree with double") {
  const ideal_gas gas;
  auto cases = generic_cases<3>();
  cases.push_back(low_mach_case(0.15));
  check_batch_lanes<roe_lm, 3>(gas, cases);
  check_batch_lanes<roe_lm, 2>(gas, generic_cases<2>());
}
