#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "scalar_types.hpp"
#include "squall/core/simd_access.hpp"
#include "squall/core/small_vector.hpp"

using namespace squall;
using squall::test::lane;

static_assert(scalar<double>);
static_assert(scalar<std::complex<double>>);
static_assert(scalar<xsimd::batch<double>>);
static_assert(lanes_v<double> == 1 && lanes_v<std::complex<double>> == 1);
static_assert(lanes_v<xsimd::batch<double>> >= 2);

TEST_CASE_TEMPLATE("abs, max, min, sign and select decide on the real part", T, SQUALL_SCALAR_TYPES) {
  const T a(-2.5), b(1.5);
  CHECK(lane(squall::abs(a)) == 2.5);
  CHECK(lane(squall::abs(b)) == 1.5);
  CHECK(lane(squall::max(a, b)) == 1.5);
  CHECK(lane(squall::min(a, b)) == -2.5);
  CHECK(lane(squall::sign(a)) == -1.0);
  CHECK(lane(squall::sign(b)) == 1.0);
  CHECK(lane(squall::select(squall::less(a, b), a, b)) == -2.5);
  CHECK(lane(squall::select(squall::greater(a, b), a, b)) == 1.5);
  CHECK(lane(squall::sqrt(T(4.0))) == doctest::Approx(2.0));
}

TEST_CASE("complex-step derivatives survive abs, max, min and the bilinear dot") {
  using C = std::complex<double>;
  const double h = 1e-30;
  const C x(-3.0, h);
  CHECK(squall::abs(x).imag() / h == doctest::Approx(-1.0));  // d|x|/dx = -1 for x < 0
  CHECK(squall::max(x, C(-5.0)).imag() / h == doctest::Approx(1.0));
  CHECK(squall::max(x, C(5.0)).imag() / h == doctest::Approx(0.0));
  CHECK(squall::min(x, C(-5.0)).imag() / h == doctest::Approx(0.0));
  // d/dx |(x, 4)| = x / 5 at x = 3: the bilinear norm keeps it, a conjugating one would not
  const squall::svec<C, 2> v{C(3.0, h), C(4.0)};
  CHECK(squall::norm(v).real() == doctest::Approx(5.0));
  CHECK(squall::norm(v).imag() / h == doctest::Approx(0.6));
  CHECK(squall::sign(x).imag() == 0.0);
}

TEST_CASE("batch kernels decide lane by lane") {
  using B = xsimd::batch<double>;
  alignas(64) double in[B::size];
  for (std::size_t l = 0; l < B::size; ++l) in[l] = (l % 2 ? 1.0 : -1.0) * double(l + 1);
  const B x = B::load_aligned(in);
  const B a = squall::abs(x), s = squall::sign(x), m = squall::max(x, B(0.0));
  for (std::size_t l = 0; l < B::size; ++l) {
    CHECK(lane(a, l) == std::fabs(in[l]));
    CHECK(lane(s, l) == (in[l] < 0 ? -1.0 : 1.0));
    CHECK(lane(m, l) == std::max(in[l], 0.0));
  }
}

TEST_CASE("complex-step batches agree with std::complex lane by lane for complex steps") {
  // complex_step_batch drops products of two imaginary parts: for a complex step's
  // imaginary parts (h = 1e-30 times order 1) std::complex's full arithmetic rounds to
  // the same values, so each part agrees to rounding of its own size
  using C = std::complex<double>;
  using BC = squall::simd_t<C>;
  static_assert(scalar<BC> && lanes_v<BC> == lanes_v<xsimd::batch<double>> && is_batch_v<BC>);
  constexpr std::size_t L = lanes_v<BC>;
  const double h = 1e-30;
  // real parts of both signs and zero, imaginary parts h times order 1 of both signs
  C in[L], in2[L], out[L];
  for (std::size_t l = 0; l < L; ++l) {
    in[l] = C((l % 3 == 0 ? -1.0 : 1.0) * (0.5 + double(l)), h * (l % 2 ? 1.0 : -0.75 * double(l + 1)));
    in2[l] = C(1.5 - double(l) * 0.4, h * 2.0 * double(l + 1));
  }
  in[L - 1] = C(0.0, 0.0);
  const BC x = simd_load<BC>(in), y = simd_load<BC>(in2);
  simd_store(out, x);  // interleaved storage round trip
  const auto close = [h](const C& a, const C& b) {
    const double sr = std::max(std::abs(b.real()), 1e-300), si = std::max(std::abs(b.imag()), h * 1e-300);
    return std::abs(a.real() - b.real()) <= 1e-15 * sr && std::abs(a.imag() - b.imag()) <= 1e-15 * std::max(si, h);
  };
  // each operation alone (a sum of them cancels in the imaginary parts on some lanes,
  // 6.6x on lane 6 of 8, and the check would measure the cancellation)
  const BC qd = x / y, qm = x * y, qa = x + y, qs = x - y;
  const BC a = squall::abs(x), mx = squall::max(x, y), mn = squall::min(x, y);
  const BC sq = squall::sqrt(y), sg = squall::sign(x), se = squall::select(squall::less(x, y), x, y);
  const BC pw = squall::pow(squall::abs(y), 1.4), lg = squall::log(squall::abs(y));
  const auto at = [&](const BC& b, std::size_t l) {
    C o[L];
    simd_store(o, b);
    return o[l];
  };
  for (std::size_t l = 0; l < L; ++l) {
    CAPTURE(l);
    CHECK(out[l] == in[l]);
    CHECK(close(at(qd, l), in[l] / in2[l]));
    CHECK(close(at(qm, l), in[l] * in2[l]));
    CHECK(close(at(qa, l), in[l] + in2[l]));
    CHECK(close(at(qs, l), in[l] - in2[l]));
    CHECK(at(a, l) == squall::abs(in[l]));
    CHECK(at(mx, l) == squall::max(in[l], in2[l]));
    CHECK(at(mn, l) == squall::min(in[l], in2[l]));
    if (in2[l].real() > 0.0) CHECK(close(at(sq, l), std::sqrt(in2[l])));
    CHECK(at(sg, l) == squall::sign(in[l]));
    CHECK(at(se, l) == squall::select(squall::less(in[l], in2[l]), in[l], in2[l]));
    const C ay = squall::abs(in2[l]);
    CHECK(close(at(pw, l), std::pow(ay, 1.4)));
    CHECK(close(at(lg, l), std::log(ay)));
  }
  // the real parts are the double batch's to the bit: a / c, not (ac + bd)/(c^2 + d^2)
  using B = xsimd::batch<double>;
  double re[L], im[L];
  for (std::size_t l = 0; l < L; ++l) re[l] = in[l].real(), im[l] = in2[l].real();
  const B xr = simd_load<B>(re), yr = simd_load<B>(im);
  double qr[L], sr[L];
  simd_store(qr, xr / yr);
  simd_store(sr, squall::sqrt(squall::abs(yr)));
  for (std::size_t l = 0; l < L; ++l) {
    CHECK(at(x / y, l).real() == qr[l]);
    CHECK(at(squall::sqrt(squall::abs(y)), l).real() == sr[l]);
  }
}

TEST_CASE("pow_positive: batches within (2 + |e log2 x|) ulp of std::pow for x > 0, complex steps exact") {
  // the modified HLLEW's entropy ratio (rho_l / rho_r)^gamma: ratios from weak waves to
  // strong shocks and expansions, gamma and other exponents. exp2(t), t = e log2 x,
  // turns t's rounding (|t| 2^-53 and log2's) into a relative error of ln 2 times it:
  // about |t| / 2 ulp of the result, so the bound grows with |t|; near x = 1, the
  // faces' usual ratios, it is std::pow's 1 ulp
  using B = xsimd::batch<double>;
  constexpr std::size_t L = lanes_v<B>;
  double worst_near_1 = 0.0, worst_excess = -1e300;
  for (const double e : {1.4, 1.0 / 1.4, 2.5, 0.5}) {
    for (int k = 0; k < 4000; k += int(L)) {
      double x[L], y[L];
      for (std::size_t l = 0; l < L; ++l) x[l] = std::pow(10.0, -3.0 + 6.0 * double(k + int(l)) / 4000.0);
      simd_store(y, squall::pow_positive(simd_load<B>(x), e));
      for (std::size_t l = 0; l < L; ++l) {
        const double ref = std::pow(x[l], e);
        const double ulps = std::fabs(y[l] - ref) / (ref * std::numeric_limits<double>::epsilon());
        const double t = std::fabs(e * std::log2(x[l]));
        worst_excess = std::max(worst_excess, ulps - (2.0 + t));
        if (x[l] > 0.7 && x[l] < 1.3) worst_near_1 = std::max(worst_near_1, ulps);
      }
    }
    // double: std::pow itself; complex: d/dx x^e = e x^(e-1) by the complex step
    CHECK(squall::pow_positive(0.8, e) == std::pow(0.8, e));
    const std::complex<double> z = squall::pow_positive(std::complex<double>(0.8, 1e-30), e);
    CHECK(z.imag() / 1e-30 == doctest::Approx(e * std::pow(0.8, e - 1.0)).epsilon(1e-14));
  }
  MESSAGE("pow_positive batch: worst error for x in (0.7, 1.3) ", worst_near_1, " ulp; worst excess over 2 + |t|: ",
          worst_excess);
  CHECK(worst_excess <= 0.0);
  CHECK(worst_near_1 <= 1.0);
}
