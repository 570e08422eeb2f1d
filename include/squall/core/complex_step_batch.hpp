#pragma once
/// \file
/// \brief The batch kernels run on for std::complex<double> storage (complex steps):
/// lanes of x + i y as one xsimd batch of real parts and one of imaginary parts, with
/// the arithmetic of the complex step in which a product of two imaginary parts is
/// dropped:
///
///   (a + i b)(c + i d) = ac + i (ad + bc)                   [complex: ac - bd + ...]
///   (a + i b)/(c + i d) = a/c + i (bc - ad)/c^2             [complex: over c^2 + d^2]
///   sqrt(a + i b) = sqrt(a) + i b / (2 sqrt(a)),  (a + i b)^e = a^e + i e a^(e-1) b,
///   log(a + i b) = log(a) + i b / a.
///
/// Why this is the complex step, not an approximation of it: with y = h x', h = 1e-30
/// (solver/complex_step.hpp), every dropped term is h^2 = 1e-60 relative to what it is
/// dropped from, far below the rounding of a double, so the complex arithmetic rounds to
/// these same values: f(x + ih) = f(x) + ih f'(x) to machine precision either way
/// (Martins, Sturdza & Alonso, ACM TOMS 29(3), 2003, Sec. 3, on the complex step as a
/// forward-mode derivative). What it gains: a product costs 3 operations, not 4; a
/// quotient 2 divisions and 3 operations, not 2 divisions and 6; a square root one, not
/// two, and one division (the decompositions' chain sqrt -> division -> sqrt is the
/// Roe flux's latency bound, bench/README.md session 7). And the real parts are the
/// real kernel's to the bit wherever GCC contracts the same products: a / c, not (ca +
/// db)/(c^2 + d^2), whose two roundings differ from it.
///
/// What it is not: complex arithmetic for imaginary parts of the size of the real ones
/// (a harmonic-balance or frequency-domain use would need xsimd::batch<std::complex>).
/// Every complex value squall computes is a complex step. The std::complex<double>
/// scalar paths (a row's tail, the LU-SGS recursion, the boundary conditions) use full
/// complex arithmetic, which agrees with this to rounding for complex steps.

#include <complex>
#include <cstddef>

#include <xsimd/xsimd.hpp>

namespace squall {

/// \brief Lanes of complex-step numbers x + i y (see the file's header).
template <class A = xsimd::default_arch>
class complex_step_batch {
 public:
  using arch_type = A;
  using real_batch = xsimd::batch<double, A>;
  using value_type = std::complex<double>;
  static constexpr std::size_t size = real_batch::size;

  complex_step_batch() = default;
  complex_step_batch(double x) : m_re(x), m_im(0.0) {}  // NOLINT: T(0.5), as for the other scalars
  complex_step_batch(const std::complex<double>& z) : m_re(z.real()), m_im(z.imag()) {}  // NOLINT
  complex_step_batch(const real_batch& re, const real_batch& im) : m_re(re), m_im(im) {}

  const real_batch& real() const noexcept { return m_re; }
  const real_batch& imag() const noexcept { return m_im; }

  friend complex_step_batch operator+(const complex_step_batch& x, const complex_step_batch& y) {
    return {x.m_re + y.m_re, x.m_im + y.m_im};
  }
  friend complex_step_batch operator-(const complex_step_batch& x, const complex_step_batch& y) {
    return {x.m_re - y.m_re, x.m_im - y.m_im};
  }
  friend complex_step_batch operator-(const complex_step_batch& x) { return {-x.m_re, -x.m_im}; }
  friend complex_step_batch operator*(const complex_step_batch& x, const complex_step_batch& y) {
    return {x.m_re * y.m_re, x.m_re * y.m_im + x.m_im * y.m_re};
  }
  /// (a + ib)/(c + id): the real part a / c, as the real kernel's; the imaginary part
  /// (bc - ad)/c^2 independent of it, so the two divisions do not wait on each other.
  friend complex_step_batch operator/(const complex_step_batch& x, const complex_step_batch& y) {
    return {x.m_re / y.m_re, (x.m_im * y.m_re - x.m_re * y.m_im) / (y.m_re * y.m_re)};
  }
  complex_step_batch& operator+=(const complex_step_batch& y) { return *this = *this + y; }
  complex_step_batch& operator-=(const complex_step_batch& y) { return *this = *this - y; }
  complex_step_batch& operator*=(const complex_step_batch& y) { return *this = *this * y; }
  complex_step_batch& operator/=(const complex_step_batch& y) { return *this = *this / y; }

 private:
  real_batch m_re, m_im;
};

}  // namespace squall
