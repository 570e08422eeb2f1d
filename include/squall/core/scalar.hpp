#pragma once
/// \file
/// \brief The one customisation point for scalar types: double, std::complex<double>,
/// xsimd::batch<double> and complex_step_batch (lanes of complex-step values held as one
/// batch of real parts and one of imaginary parts, core/complex_step_batch.hpp). Kernels call only these
/// functions, so one kernel compiles for ordinary runs, vectorised runs and complex-step
/// derivatives, vectorised or not.
///
/// Complex step (Squire & Trapp 1998; Martins, Sturdza & Alonso 2003): f(x + ih) =
/// f(x) + ih f'(x) + O(h^2), so every decision (abs, max, min, sign, limiter branches)
/// must be taken on the real part and the imaginary part carried through analytically.

#include <cmath>
#include <complex>
#include <concepts>
#include <cstddef>
#include <type_traits>

#include <xsimd/xsimd.hpp>

#include "squall/core/complex_step_batch.hpp"

namespace squall {

/// \brief Traits of a scalar type: lanes, mask type, real-part extraction.
template <class T>
struct scalar_traits;

template <>
struct scalar_traits<double> {
  using value_type = double;
  using mask_type = bool;
  static constexpr std::size_t lanes = 1;
  static constexpr bool is_complex = false;
};

template <>
struct scalar_traits<std::complex<double>> {
  using value_type = std::complex<double>;
  using mask_type = bool;
  static constexpr std::size_t lanes = 1;
  static constexpr bool is_complex = true;
};

template <class A>
struct scalar_traits<xsimd::batch<double, A>> {
  using value_type = xsimd::batch<double, A>;
  using mask_type = xsimd::batch_bool<double, A>;
  static constexpr std::size_t lanes = xsimd::batch<double, A>::size;
  static constexpr bool is_complex = false;
};

template <class A>
struct scalar_traits<complex_step_batch<A>> {
  using value_type = complex_step_batch<A>;
  using mask_type = xsimd::batch_bool<double, A>;  // decisions on the real parts
  static constexpr std::size_t lanes = xsimd::batch<double, A>::size;
  static constexpr bool is_complex = true;
};

/// \brief A scalar squall kernels accept: one with traits and field arithmetic.
template <class T>
concept scalar = requires(T a, T b) {
  typename scalar_traits<T>::mask_type;
  { a + b } -> std::convertible_to<T>;
  { a - b } -> std::convertible_to<T>;
  { a * b } -> std::convertible_to<T>;
  { a / b } -> std::convertible_to<T>;
  { -a } -> std::convertible_to<T>;
};

template <class T>
using mask_t = typename scalar_traits<T>::mask_type;

template <class T>
inline constexpr std::size_t lanes_v = scalar_traits<T>::lanes;

template <class T>
inline constexpr bool is_batch_v = (scalar_traits<T>::lanes > 1);

// ---- real part -----------------------------------------------------------------
inline double real_part(double x) { return x; }
inline double real_part(const std::complex<double>& x) { return x.real(); }
template <class A>
inline xsimd::batch<double, A> real_part(const xsimd::batch<double, A>& x) {
  return x;
}

template <class A>
inline xsimd::batch<double, A> real_part(const complex_step_batch<A>& x) {
  return x.real();
}

/// \brief The value of a storage scalar as a double (real part for complex).
inline double to_double(double x) { return x; }
inline double to_double(const std::complex<double>& x) { return x.real(); }

// ---- comparisons decided on the real part ---------------------------------------
template <scalar T>
inline mask_t<T> less(const T& a, const T& b) {
  return real_part(a) < real_part(b);
}
template <scalar T>
inline mask_t<T> greater(const T& a, const T& b) {
  return real_part(a) > real_part(b);
}

// ---- select ---------------------------------------------------------------------
/// \brief m ? a : b, lane by lane for batches.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline std::complex<double> select(bool m, const std::complex<double>& a,
                                   const std::complex<double>& b) {
  return m ? a : b;
}
template <class A>
inline xsimd::batch<double, A> select(const xsimd::batch_bool<double, A>& m,
                                      const xsimd::batch<double, A>& a,
                                      const xsimd::batch<double, A>& b) {
  return xsimd::select(m, a, b);
}

/// Complex batches: the mask is decided on the real parts (less, greater), both parts follow it.
template <class A>
inline complex_step_batch<A> select(const xsimd::batch_bool<double, A>& m, const complex_step_batch<A>& a,
                                    const complex_step_batch<A>& b) {
  return {xsimd::select(m, a.real(), b.real()), xsimd::select(m, a.imag(), b.imag())};
}

// ---- abs, max, min, sign (complex-step safe) -------------------------------------
inline double abs(double x) { return std::fabs(x); }
inline std::complex<double> abs(const std::complex<double>& x) {
  return x.real() < 0.0 ? -x : x;
}
template <class A>
inline xsimd::batch<double, A> abs(const xsimd::batch<double, A>& x) {
  return xsimd::abs(x);
}

/// Lane by lane as the complex overload: the sign of the real part (not the modulus).
template <class A>
inline complex_step_batch<A> abs(const complex_step_batch<A>& x) {
  return select(x.real() < 0.0, -x, x);
}

inline double max(double a, double b) { return a < b ? b : a; }
inline double min(double a, double b) { return b < a ? b : a; }
inline std::complex<double> max(const std::complex<double>& a,
                                const std::complex<double>& b) {
  return a.real() < b.real() ? b : a;
}
inline std::complex<double> min(const std::complex<double>& a,
                                const std::complex<double>& b) {
  return b.real() < a.real() ? b : a;
}
template <class A>
inline xsimd::batch<double, A> max(const xsimd::batch<double, A>& a,
                                   const xsimd::batch<double, A>& b) {
  return xsimd::max(a, b);
}
template <class A>
inline xsimd::batch<double, A> min(const xsimd::batch<double, A>& a,
                                   const xsimd::batch<double, A>& b) {
  return xsimd::min(a, b);
}

template <class A>
inline complex_step_batch<A> max(const complex_step_batch<A>& a, const complex_step_batch<A>& b) {
  return select(a.real() < b.real(), b, a);
}
template <class A>
inline complex_step_batch<A> min(const complex_step_batch<A>& a, const complex_step_batch<A>& b) {
  return select(b.real() < a.real(), b, a);
}

/// \brief +1 where the real part is >= 0, -1 elsewhere (a constant: derivative 0).
template <scalar T>
inline T sign(const T& x) {
  return select(less(x, T(0.0)), T(-1.0), T(1.0));
}

// ---- elementary functions --------------------------------------------------------
/// \brief sqrt on the principal branch: analytic for a positive real part.
inline double sqrt(double x) { return std::sqrt(x); }
inline std::complex<double> sqrt(const std::complex<double>& x) { return std::sqrt(x); }
template <class A>
inline xsimd::batch<double, A> sqrt(const xsimd::batch<double, A>& x) {
  return xsimd::sqrt(x);
}

/// Complex-step batches: sqrt(a + ib) = sqrt(a) + i b / (2 sqrt(a)) (complex_step_batch.hpp),
/// the imaginary part 0 where a = 0 (as the principal branch's sqrt(0) = 0).
template <class A>
inline complex_step_batch<A> sqrt(const complex_step_batch<A>& z) {
  using R = xsimd::batch<double, A>;
  const R s = xsimd::sqrt(z.real());
  return {s, xsimd::select(s == R(0.0), R(0.0), (R(0.5) * z.imag()) / s)};
}

inline double pow(double x, double e) { return std::pow(x, e); }
inline std::complex<double> pow(const std::complex<double>& x, double e) {
  return std::pow(x, e);
}
template <class A>
inline xsimd::batch<double, A> pow(const xsimd::batch<double, A>& x, double e) {
  return xsimd::pow(x, xsimd::batch<double, A>(e));
}

/// Complex-step batches: a^e + i e a^(e-1) b, as e a^e b / a (a > 0: the ratios of
/// densities and pressures the kernels raise to powers).
template <class A>
inline complex_step_batch<A> pow(const complex_step_batch<A>& x, double e) {
  using R = xsimd::batch<double, A>;
  const R p = xsimd::pow(x.real(), R(e));
  return {p, R(e) * p * x.imag() / x.real()};
}

/// \brief x^e for x > 0 only (the ratios of densities and pressures): batches by
/// exp2(e log2 x), 1.4x the speed of xsimd::pow (which handles every sign and special
/// case) at the same accuracy on such arguments (within 1 ulp of std::pow over x in
/// [0.7, 1.3], e = 1.4; bench/README.md, session 10). double and complex: std::pow.
inline double pow_positive(double x, double e) { return std::pow(x, e); }
inline std::complex<double> pow_positive(const std::complex<double>& x, double e) { return std::pow(x, e); }
template <class A>
inline xsimd::batch<double, A> pow_positive(const xsimd::batch<double, A>& x, double e) {
  return xsimd::exp2(xsimd::batch<double, A>(e) * xsimd::log2(x));
}
template <class A>
inline complex_step_batch<A> pow_positive(const complex_step_batch<A>& x, double e) {
  using R = xsimd::batch<double, A>;
  const R p = pow_positive(x.real(), e);
  return {p, R(e) * p * x.imag() / x.real()};
}

inline double log(double x) { return std::log(x); }
inline std::complex<double> log(const std::complex<double>& x) { return std::log(x); }
template <class A>
inline xsimd::batch<double, A> log(const xsimd::batch<double, A>& x) {
  return xsimd::log(x);
}

template <class A>
inline complex_step_batch<A> log(const complex_step_batch<A>& x) {
  return {xsimd::log(x.real()), x.imag() / x.real()};
}

/// \brief True when every lane is finite (complex: real and imaginary parts).
inline bool all_finite(double x) { return std::isfinite(x); }
inline bool all_finite(const std::complex<double>& x) {
  return std::isfinite(x.real()) && std::isfinite(x.imag());
}
template <class A>
inline bool all_finite(const xsimd::batch<double, A>& x) {
  return xsimd::all(xsimd::isfinite(x));
}
template <class A>
inline bool all_finite(const complex_step_batch<A>& x) {
  return xsimd::all(xsimd::isfinite(x.real()) && xsimd::isfinite(x.imag()));
}

/// \brief True when every lane's real part is > 0 (false for NaN).
template <scalar T>
inline bool all_positive(const T& x) {
  if constexpr (is_batch_v<T>) return xsimd::all(real_part(x) > decltype(real_part(x))(0.0));
  else return real_part(x) > 0.0;
}

}  // namespace squall
