#pragma once
/// \file
/// \brief A counting scalar for the flux benchmarks' floating-point operation counts:
/// `counted` holds a double and tallies every arithmetic operation a kernel performs on
/// it. The kernels are written once over the scalar type (core/scalar.hpp), so the same
/// source that builds the double and batch fluxes instantiates with `counted`, and its
/// tally is the kernel's operation count per face, exact for the code as written (not
/// for what the compiler emits: an FMA it contracts still counts 2, as in the peak).
///
/// Convention (as LINPACK and the roofline literature count): +, -, * and / one FLOP
/// each, sqrt one; comparisons, abs, min, max and selects none (they are not arithmetic
/// on the FMA pipes). pow and log are library calls of many operations: counted apart
/// (`calls`), not folded into the FLOPs.
///
/// Include this header before any squall kernel header: a kernel's qualified calls
/// (squall::sqrt(x)) find only the overloads declared before its definition.

#include <cmath>
#include <cstdint>

#include "squall/core/scalar.hpp"

namespace squall {

/// \brief The tally of `counted` operations since the last reset (one thread).
struct flop_tally {
  std::uint64_t add = 0, mul = 0, div = 0, sqrt = 0, calls = 0;
  std::uint64_t flops() const { return add + mul + div + sqrt; }
};
inline flop_tally& flop_counter() {
  static flop_tally t;
  return t;
}

/// \brief A double whose arithmetic is counted in flop_counter().
struct counted {
  double v = 0.0;
  counted() = default;
  counted(double x) : v(x) {}  // NOLINT: implicit, as double literals mix into kernels
};

template <>
struct scalar_traits<counted> {
  using value_type = counted;
  using mask_type = bool;
  static constexpr std::size_t lanes = 1;
  static constexpr bool is_complex = false;
};

inline counted operator+(counted a, counted b) { return ++flop_counter().add, counted(a.v + b.v); }
inline counted operator-(counted a, counted b) { return ++flop_counter().add, counted(a.v - b.v); }
inline counted operator*(counted a, counted b) { return ++flop_counter().mul, counted(a.v * b.v); }
inline counted operator/(counted a, counted b) { return ++flop_counter().div, counted(a.v / b.v); }
inline counted operator-(counted a) { return counted(-a.v); }  // a sign flip, not arithmetic
inline counted& operator+=(counted& a, counted b) { return a = a + b; }
inline counted& operator-=(counted& a, counted b) { return a = a - b; }
inline counted& operator*=(counted& a, counted b) { return a = a * b; }
inline counted& operator/=(counted& a, counted b) { return a = a / b; }

inline double real_part(counted x) { return x.v; }
inline double to_double(counted x) { return x.v; }
inline counted select(bool m, counted a, counted b) { return m ? a : b; }
inline counted abs(counted x) { return counted(std::fabs(x.v)); }
inline counted max(counted a, counted b) { return a.v < b.v ? b : a; }
inline counted min(counted a, counted b) { return b.v < a.v ? b : a; }
inline counted sqrt(counted x) { return ++flop_counter().sqrt, counted(std::sqrt(x.v)); }
inline counted pow(counted x, double e) { return ++flop_counter().calls, counted(std::pow(x.v, e)); }
inline counted pow_positive(counted x, double e) { return pow(x, e); }
inline counted log(counted x) { return ++flop_counter().calls, counted(std::log(x.v)); }
inline bool all_finite(counted x) { return std::isfinite(x.v); }

}  // namespace squall
