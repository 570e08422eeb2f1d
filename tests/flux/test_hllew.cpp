/// \file
/// \brief Tests of flux/hllew.hpp: the generic flux invariants for HLLE and HLLEW, the
/// contact/shear resolution HLLEW restores (and HLLE lacks), HLLEW = Roe on subsonic
/// faces bounded by the Roe speeds, complex step and batch lanes.

#include "flux_checks.hpp"
#include "squall/flux/hllew.hpp"
#include "squall/flux/roe.hpp"

namespace {

using namespace squall;
using namespace squall::test;

struct hllew {
  template <int Dim, class T>
  static state<T, Dim> eval(const ideal_gas& g, const state<T, Dim>& wl, const state<T, Dim>& wr,
                            const vec<T, Dim>& S, const T& s_dot) {
    return hllew_flux<Dim>(g, wl, wr, S, s_dot);
  }
};

struct hlle {
  template <int Dim, class T>
  static state<T, Dim> eval(const ideal_gas& g, const state<T, Dim>& wl, const state<T, Dim>& wr,
                            const vec<T, Dim>& S, const T& s_dot) {
    return hlle_flux<Dim>(g, wl, wr, S, s_dot);
  }
};

}  // namespace

TEST_CASE_TEMPLATE("hllew: consistency, conservation, rotation, supersonic upwinding", T,
                   SQUALL_SCALAR_TYPES) {
  const ideal_gas gas;
  SUBCASE("2D") { check_flux_properties<hllew, T, 2>(gas); }
  SUBCASE("3D") { check_flux_properties<hllew, T, 3>(gas); }
  SUBCASE("HLLE 3D") { check_flux_properties<hlle, T, 3>(gas); }
}

TEST_CASE("hllew: resolves a stationary contact and shear layer; HLLE does not") {
  const ideal_gas gas;
  CHECK(contact_error<hllew, 2>(gas, false) < 1e-15);
  CHECK(contact_error<hllew, 3>(gas, false) < 1e-15);
  CHECK(contact_error<hllew, 2>(gas, true) < 1e-14);
  CHECK(contact_error<hllew, 3>(gas, true) < 1e-14);
  CHECK(contact_error<hlle, 2>(gas, false) > 1e-2);
  CHECK(contact_error<hlle, 3>(gas, false) > 1e-2);
  CHECK(contact_error<hlle, 3>(gas, true) > 1e-2);
}

TEST_CASE("hllew: the standard HLLE form (b+ F_l - b- F_r + b+ b- du)/(b+ - b-)") {
  // The Roe-form coefficients (E4, E5) reproduce the textbook HLLE formula.
  const ideal_gas gas;
  for (const auto& c : generic_cases<3>()) {
    auto fw = detail::decompose<3>(gas, c.wl, c.wr, c.S, c.s_dot);
    detail::add_einfeldt_speeds<3>(gas, c.wl, c.wr, c.S, c.s_dot, fw);
    const double bp = std::max({0.0, fw.lambda_p, fw.lambda_max_r});
    const double bm = std::min({0.0, fw.lambda_m, fw.lambda_min_l});
    const auto fl = gas.flux_w<3>(c.wl, c.S, c.s_dot);
    const auto fr = gas.flux_w<3>(c.wr, c.S, c.s_dot);
    const auto ul = gas.to_conservative<3>(c.wl);
    const auto ur = gas.to_conservative<3>(c.wr);
    state<double, 3> ref;
    for (std::size_t k = 0; k < 5; ++k)
      ref[k] = (bp * fl[k] - bm * fr[k] + bp * bm * (ur[k] - ul[k])) / (bp - bm);
    const auto f = hlle_flux<3>(gas, c.wl, c.wr, c.S, c.s_dot);
    for (std::size_t k = 0; k < 5; ++k) CHECK(std::fabs(f[k] - ref[k]) <= 1e-13 * max_abs(ref));
  }
}

TEST_CASE("hllew: equals Roe (no fix) on a subsonic face bounded by the Roe speeds") {
  // A compressive face (u_l > u_r, equal sound speeds): the Roe speeds u~ -+ c~ bound the
  // one-sided ones, so every coefficient (E4, E5) is |lambda_k|: HLLEW = Roe.
  const ideal_gas gas;
  const auto wl = prim<3>(1.0, {0.4, 0.1, -0.1}, 1.0 / 1.4);
  const auto wr = prim<3>(1.0, {0.2, 0.15, -0.05}, 1.0 / 1.4);
  const vec<double, 3> S{0.8, 0.1, 0.0};
  auto fw = detail::decompose<3>(gas, wl, wr, S, 0.0);
  detail::add_einfeldt_speeds<3>(gas, wl, wr, S, 0.0, fw);
  REQUIRE(fw.lambda_max_r <= fw.lambda_p);
  REQUIRE(fw.lambda_min_l >= fw.lambda_m);
  const auto fh = hllew_flux<3>(gas, wl, wr, S, 0.0);
  const auto fr = roe_flux<3>(gas, wl, wr, S, 0.0, 0.0);
  for (std::size_t k = 0; k < 5; ++k) CHECK(std::fabs(fh[k] - fr[k]) <= 1e-14 * max_abs(fr));
  // ... whereas HLLE smears the shear wave carried by this face.
  const auto fe = hlle_flux<3>(gas, wl, wr, S, 0.0);
  CHECK(std::fabs(fe[2] - fr[2]) > 1e-4);
}

TEST_CASE("hllew: complex-step derivatives equal central finite differences") {
  const ideal_gas gas;
  for (const auto& c : generic_cases<2>()) check_complex_step<hllew, 2>(gas, c);
  for (const auto& c : generic_cases<3>()) check_complex_step<hllew, 3>(gas, c);
}

TEST_CASE("hllew: batch lanes agree with double") {
  const ideal_gas gas;
  check_batch_lanes<hllew, 2>(gas, generic_cases<2>());
  check_batch_lanes<hllew, 3>(gas, generic_cases<3>());
}

TEST_CASE("hllew: a collapsed face (S = 0) gives a zero flux, not NaN") {
  const ideal_gas gas;
  const auto c = generic_cases<3>()[0];
  const auto f = hllew_flux<3>(gas, c.wl, c.wr, vec<double, 3>{0.0, 0.0, 0.0}, 0.0);
  for (double x : f) CHECK(x == 0.0);
}
