#pragma once
/// \file
/// \brief Loads and stores of the scalar a kernel runs on from the storage scalar's
/// arrays, and the loop over a row of contiguous cells in batches: kernels are written
/// once over T and run on xsimd batches, a row's tail as one more, overlapping batch.

#include <algorithm>
#include <complex>
#include <cstddef>
#include <type_traits>

#include <xsimd/xsimd.hpp>

#include "squall/core/scalar.hpp"

namespace squall {

/// \brief The batch type a kernel over Real storage runs on: xsimd's widest double
/// batch of the build (AVX2: 4 lanes, AVX-512: 8) for double; for std::complex<double>
/// (complex steps) as many complex-step lanes (complex_step_batch: a batch of real parts
/// and one of imaginary parts), loaded from and stored to the interleaved storage (the
/// deinterleaving shuffles cost far less than running the kernels lane by lane, which
/// made a complex iteration 7.7 times a real one); Real itself otherwise.
template <class Real>
struct simd_of {
  using type = Real;
};
template <>
struct simd_of<double> {
  using type = xsimd::batch<double>;
};
template <>
struct simd_of<std::complex<double>> {
  using type = complex_step_batch<>;
};
template <class Real>
using simd_t = typename simd_of<Real>::type;

namespace detail {
template <class T>
struct is_complex_batch : std::false_type {};
template <class A>
struct is_complex_batch<complex_step_batch<A>> : std::true_type {};

/// \brief L interleaved complex values (re, im, re, im, ...) from p as a batch of real
/// parts and one of imaginary parts, and back. Our own shuffles for AVX (4 lanes: two
/// 128-bit lane swaps and two unpacks) and AVX-512 (8: two two-source permutes), as
/// xsimd 8's own complex load trips GCC's -Wmaybe-uninitialized; through a small array
/// elsewhere.
template <class A>
inline complex_step_batch<A> load_complex(const std::complex<double>* p) {
  using R = xsimd::batch<double, A>;
  constexpr std::size_t L = R::size;
  const double* d = reinterpret_cast<const double*>(p);  // [complex.numbers]: array of 2 doubles
#if defined(__AVX512F__)
  if constexpr (L == 8) {
    const R lo = R::load_unaligned(d), hi = R::load_unaligned(d + L);
    const __m512i ire = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0), iim = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
    return {R(_mm512_permutex2var_pd(lo, ire, hi)), R(_mm512_permutex2var_pd(lo, iim, hi))};
  }
#endif
#if defined(__AVX__)
  if constexpr (L == 4) {
    const R lo = R::load_unaligned(d), hi = R::load_unaligned(d + L);
    const __m256d t0 = _mm256_permute2f128_pd(lo, hi, 0x20), t1 = _mm256_permute2f128_pd(lo, hi, 0x31);
    return {R(_mm256_unpacklo_pd(t0, t1)), R(_mm256_unpackhi_pd(t0, t1))};
  }
#endif
  alignas(64) double re[L], im[L];
  for (std::size_t l = 0; l < L; ++l) {
    re[l] = d[2 * l];
    im[l] = d[2 * l + 1];
  }
  return {R::load_aligned(re), R::load_aligned(im)};
}
template <class A>
inline void store_complex(std::complex<double>* p, const complex_step_batch<A>& x) {
  using R = xsimd::batch<double, A>;
  constexpr std::size_t L = R::size;
  double* d = reinterpret_cast<double*>(p);
  const R re = x.real(), im = x.imag();  // (both used on every path)
#if defined(__AVX512F__)
  if constexpr (L == 8) {
    const __m512i ilo = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0), ihi = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
    R(_mm512_permutex2var_pd(re, ilo, im)).store_unaligned(d);
    R(_mm512_permutex2var_pd(re, ihi, im)).store_unaligned(d + L);
    return;
  }
#endif
#if defined(__AVX__)
  if constexpr (L == 4) {
    const __m256d t0 = _mm256_unpacklo_pd(re, im), t1 = _mm256_unpackhi_pd(re, im);
    R(_mm256_permute2f128_pd(t0, t1, 0x20)).store_unaligned(d);
    R(_mm256_permute2f128_pd(t0, t1, 0x31)).store_unaligned(d + L);
    return;
  }
#endif
  alignas(64) double a[L], b[L];
  re.store_aligned(a);
  im.store_aligned(b);
  for (std::size_t l = 0; l < L; ++l) {
    d[2 * l] = a[l];
    d[2 * l + 1] = b[l];
  }
}
}  // namespace detail

/// \brief lanes_v<T> consecutive values from p (unaligned: rows start anywhere).
template <class T, class Real>
inline T simd_load(const Real* p) {
  if constexpr (detail::is_complex_batch<T>::value)
    return detail::load_complex<typename T::arch_type>(p);
  else if constexpr (is_batch_v<T>)
    return T::load_unaligned(p);
  else
    return T(*p);
}
template <class T, class Real>
inline void simd_store(Real* p, const T& x) {
  if constexpr (detail::is_complex_batch<T>::value)
    detail::store_complex(p, x);
  else if constexpr (is_batch_v<T>)
    x.store_unaligned(p);
  else
    *p = x;
}

/// \brief The L x L transpose, L = lanes_v<T>: out[s] holds rows[g][off + s] in lane g
/// (rows[g] + off .. + L - 1 readable). The LU-SGS recursion runs L lines in the lanes of
/// one batch and reads their rows L cells at a time this way. AVX (4 doubles): unpacks
/// and 128-bit lane swaps, 8 shuffles for 16 values; other batches through a small array
/// (complex steps: their storage is interleaved, the shuffles are the load's).
template <class T, class Real>
inline void load_transposed(const Real* const* rows, std::ptrdiff_t off, T* out) {
  constexpr std::size_t L = lanes_v<T>;
  if constexpr (L == 1) {
    out[0] = T(rows[0][off]);
  } else {
#if defined(__AVX__)
    if constexpr (std::is_same_v<T, xsimd::batch<double, typename T::arch_type>> && L == 4) {
      const __m256d r0 = _mm256_loadu_pd(rows[0] + off), r1 = _mm256_loadu_pd(rows[1] + off);
      const __m256d r2 = _mm256_loadu_pd(rows[2] + off), r3 = _mm256_loadu_pd(rows[3] + off);
      const __m256d a = _mm256_unpacklo_pd(r0, r1), b = _mm256_unpackhi_pd(r0, r1);
      const __m256d c = _mm256_unpacklo_pd(r2, r3), d = _mm256_unpackhi_pd(r2, r3);
      out[0] = T(_mm256_permute2f128_pd(a, c, 0x20));
      out[1] = T(_mm256_permute2f128_pd(b, d, 0x20));
      out[2] = T(_mm256_permute2f128_pd(a, c, 0x31));
      out[3] = T(_mm256_permute2f128_pd(b, d, 0x31));
      return;
    }
#endif
    alignas(64) Real t[L][L];
    for (std::size_t s = 0; s < L; ++s)
      for (std::size_t g = 0; g < L; ++g) t[s][g] = rows[g][off + std::ptrdiff_t(s)];
    for (std::size_t s = 0; s < L; ++s) out[s] = simd_load<T>(t[s]);
  }
}

/// \brief The inverse of load_transposed: rows[g][s] = lane g of in[s], 0 <= s < L.
template <class T, class Real>
inline void store_transposed(Real* const* rows, const T* in) {
  constexpr std::size_t L = lanes_v<T>;
  if constexpr (L == 1) {
    rows[0][0] = in[0];
  } else {
#if defined(__AVX__)
    if constexpr (std::is_same_v<T, xsimd::batch<double, typename T::arch_type>> && L == 4) {
      const __m256d a = _mm256_unpacklo_pd(in[0], in[1]), b = _mm256_unpackhi_pd(in[0], in[1]);
      const __m256d c = _mm256_unpacklo_pd(in[2], in[3]), d = _mm256_unpackhi_pd(in[2], in[3]);
      _mm256_storeu_pd(rows[0], _mm256_permute2f128_pd(a, c, 0x20));
      _mm256_storeu_pd(rows[1], _mm256_permute2f128_pd(b, d, 0x20));
      _mm256_storeu_pd(rows[2], _mm256_permute2f128_pd(a, c, 0x31));
      _mm256_storeu_pd(rows[3], _mm256_permute2f128_pd(b, d, 0x31));
      return;
    }
#endif
    alignas(64) Real t[L][L];
    for (std::size_t s = 0; s < L; ++s) simd_store(t[s], in[s]);
    for (std::size_t g = 0; g < L; ++g)
      for (std::size_t s = 0; s < L; ++s) rows[g][s] = t[s][g];
  }
}

/// \brief The lanes keep, keep + 1, ... of batch type T (true there, false below).
template <class T>
inline auto lanes_from(int keep) {
  if constexpr (detail::is_complex_batch<T>::value) {
    return lanes_from<xsimd::batch<double, typename T::arch_type>>(keep);
  } else {
    constexpr std::size_t L = T::size;
    alignas(64) static constexpr double lane[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    static_assert(L <= 8);
    return T::load_aligned(lane) >= T(double(keep));
  }
}

/// \brief simd_store of x's lanes keep, keep + 1, ... only: p[0] .. p[keep - 1] keep
/// their values (the last batch of for_each_batch, where a kernel adds to
/// what is stored: a plain store would add the overlapped cells' terms twice).
template <class T, class Real>
inline void simd_store_from(Real* p, const T& x, int keep) {
  if constexpr (is_batch_v<T>) {
    if (keep != 0) {
      simd_store(p, select(lanes_from<T>(keep), x, simd_load<T>(p)));
      return;
    }
  }
  simd_store(p, x);
}

/// \brief The cells i0 <= i < i1 of a row in batches of L = lanes of simd_t<Real>:
/// f(T{}, i, keep) for the full batches from i0 (keep = 0), then, where L does not
/// divide the row, for the batch ending at i1, with keep = the lanes the batch before
/// already did. So a row's tail costs one batch more, not up to L - 1 cells one by one
/// (a 19-cell row on 4 lanes: 5 batches, not 4 and 3 single cells, which cost about as
/// much as a batch each). Rows shorter than L go cell by cell (f(Real{}, i, 0)).
///
/// f must give the overlapped lanes the values they already have: a store of values
/// computed from what f does not write does (the same lane computes the same bits); a
/// read-modify-write stores through simd_store_from. The batches depend on i0 and i1,
/// so a row split among threads (for_each_face_row's 2D chunks) gives the serial bits
/// only where the pieces start at multiples of L from i0 and the last piece is at
/// least L long.
template <class Real, class F>
inline void for_each_batch(int i0, int i1, F&& f) {
  using T = simd_t<Real>;
  constexpr int L = int(lanes_v<T>);
  if (L == 1 || i1 - i0 >= L) {
    // one call site for T (two made GCC keep LU-SGS's batched pass out of line: 6 %
    // more instructions on a 32^3 block, callgrind)
    for (int i = i0; i < i1; i += L) {
      const int at = std::min(i, i1 - L);
      f(T{}, at, i - at);
    }
    return;
  }
  if constexpr (L > 1)
    for (int i = i0; i < i1; ++i) f(Real{}, i, 0);
}

}  // namespace squall
