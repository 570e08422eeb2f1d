#pragma once
/// \file
/// \brief MUSCL kappa reconstruction of the face states on primitive variables (van Leer,
/// J. Comput. Phys. 32, 1979; Anderson, Thomas & van Leer, AIAA J. 24(9), 1986, "ATvL").
///
/// For the face i+1/2 between cells q0 = q_i and q1 = q_{i+1}, with the differences
/// dm = q0 - qm1 (behind the left cell), d0 = q1 - q0 (across the face), dp = q2 - q1
/// (beyond the right cell), the unlimited kappa scheme (ATvL Eq. 7) is
///
///   q_l = q0 + 1/4 [(1 - kappa) dm + (1 + kappa) d0]
///   q_r = q1 - 1/4 [(1 - kappa) dp + (1 + kappa) d0]                             (K1)
///
/// kappa = 1/3 is the third-order upwind-biased scheme, kappa = -1 the fully upwind
/// second-order one, kappa = 0 Fromm's. Limiters (ATvL Sec. II):
///
/// - minmod: q_l = q0 + 1/4 [(1 - kappa) mm(dm, b d0) + (1 + kappa) mm(d0, b dm)], and
///   mirrored for q_r, with the compression b = (3 - kappa)/(1 - kappa) (b = 4 at
///   kappa = 1/3, the largest value keeping q_l between q0 and q1).           (K2)
/// - van Albada (ATvL's differentiable form):
///   s = max(0, (2 dm d0 + eps)/(dm^2 + d0^2 + eps)),
///   q_l = q0 + s/4 [(1 - kappa s) dm + (1 + kappa s) d0], mirrored for q_r.     (K3)
///   s = 1 - (dm - d0)^2/(dm^2 + d0^2 + eps) is 1 + O(h^2) on smooth data, so (K3) keeps
///   the third order of (K1); s = 0 at an extremum (first order there). The clip at 0 is
///   the usual van Albada limiter phi(r) = (r^2 + r)/(r^2 + 1) for r > 0, 0 for r <= 0:
///   without it the ATvL formula overshoots at an extremum (s = -1 gives q0 - kappa dm/2).
///   eps = 1e-12 (q0^2 + q1^2) + 1e-30 keeps the limiter off where both differences are at
///   round-off level relative to the variable (smooth extrema, uniform flow).
///
/// All decisions (minmod's, the van Albada clip) are taken on the real part with select,
/// so one function serves double, xsimd batches and complex steps.

#include <cstddef>
#include <optional>
#include <string_view>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/gas/ideal_gas.hpp"

namespace squall {

/// \brief Slope limiter of the MUSCL reconstruction.
enum class limiter_type { none, minmod, van_albada };

/// \brief Parse a case-file limiter name ("none", "minmod", "van-albada"); nullopt otherwise.
inline std::optional<limiter_type> parse_limiter(std::string_view name) {
  if (name == "none") return limiter_type::none;
  if (name == "minmod") return limiter_type::minmod;
  if (name == "van-albada") return limiter_type::van_albada;
  return std::nullopt;
}

/// \brief The case-file name of a limiter (inverse of parse_limiter).
inline constexpr std::string_view to_string(limiter_type l) {
  switch (l) {
    case limiter_type::none:
      return "none";
    case limiter_type::minmod:
      return "minmod";
    case limiter_type::van_albada:
      return "van-albada";
  }
  return "unknown";
}

/// \brief Spatial order of the face reconstruction, as the case file's [numerics] order
/// and limiter: order 1 copies the cell values (q_l = q0, q_r = q1), order 2 is MUSCL
/// with kappa = -1 (fully upwind), order 3 MUSCL with kappa = 1/3 (ATvL third order).
struct reconstruction {
  int order = 3;  ///< 1 (or less): first order; 2: kappa = -1; 3 (or more): kappa = 1/3
  limiter_type limiter = limiter_type::van_albada;  ///< ignored at order 1

  /// \brief The kappa of this order: -1 at order 2, 1/3 otherwise.
  constexpr double kappa() const { return order == 2 ? -1.0 : 1.0 / 3.0; }
};

namespace detail {

/// \brief minmod(a, b): the one of smaller modulus when a and b have the same sign, else 0.
template <class T>
T minmod(const T& a, const T& b) {
  const T smaller = select(less(squall::abs(a), squall::abs(b)), a, b);
  return select(greater(a * b, T(0.0)), smaller, T(0.0));
}

/// \brief ATvL van Albada slope factor s = max(0, (2 a b + eps)/(a^2 + b^2 + eps)), Eq. (K3).
///
/// Taken per cell along a direction with a = q_i - q_{i-1}, b = q_{i+1} - q_i: the factor
/// of q_l at the face ahead of the cell and of q_r at the face behind it is the same pair,
/// so one value serves both faces (the residual computes it once per cell, residual.hpp).
/// The pair is always passed in the cell's order: a^2 + b^2 contracts to fma(b, b, a^2),
/// so (a, b) and (b, a) may round differently.
template <class T>
T van_albada_factor(const T& a, const T& b, const T& eps) {
  return squall::max(T(0.0), (T(2.0) * a * b + eps) / (a * a + b * b + eps));
}

/// \brief The van Albada correction s/4 [(1 - kappa s) d_upwind + (1 + kappa s) d_face] of
/// Eq. (K3) with the factor s given.
template <class T>
T van_albada_correction(double kappa, const T& s, const T& d_up, const T& d_face) {
  const T ks = T(kappa) * s;
  return T(0.25) * s * ((T(1.0) - ks) * d_up + (T(1.0) + ks) * d_face);
}

/// \brief One-sided kappa correction 1/4 [(1 - kappa) d_upwind + (1 + kappa) d_face] under
/// the limiter: q_l = q0 + it (d_upwind = dm), q_r = q1 - it (d_upwind = dp). (muscl_face
/// takes van Albada's factors by cell, in the cell's order, not from here.)
template <class T>
T kappa_correction(limiter_type lim, double kappa, const T& d_up, const T& d_face, const T& eps) {
  switch (lim) {
    case limiter_type::none:
      break;
    case limiter_type::minmod: {
      const double b = kappa < 1.0 ? (3.0 - kappa) / (1.0 - kappa) : 1.0;
      return T(0.25) * (T(1.0 - kappa) * minmod(d_up, T(b) * d_face) +
                        T(1.0 + kappa) * minmod(d_face, T(b) * d_up));
    }
    case limiter_type::van_albada: {
      return van_albada_correction(kappa, van_albada_factor(d_up, d_face, eps), d_up, d_face);
    }
  }
  return T(0.25) * (T(1.0 - kappa) * d_up + T(1.0 + kappa) * d_face);
}

}  // namespace detail

/// \brief Left and right values at the face between cells q0 and q1 (qm1, q2 the outer
/// neighbours) by the limited MUSCL kappa scheme, Eq. (K1)-(K3) (ATvL 1986).
///
/// eps is van Albada's smoothing constant (in the units of q squared): differences small
/// against sqrt(eps) are not limited. A finite eps, as Venkatakrishnan's limiter has, is
/// what lets a limited scheme converge to a steady state instead of a limit cycle.
template <class T>
void muscl_face(limiter_type lim, double kappa, const T& qm1, const T& q0, const T& q1, const T& q2,
                T& ql, T& qr, const T& eps) {
  const T dm = q0 - qm1;
  const T d0 = q1 - q0;
  const T dp = q2 - q1;
  if (lim == limiter_type::van_albada) {
    // the factors of the cells q0 (pair dm, d0) and q1 (pair d0, dp), in the cells'
    // order as the residual's once-per-cell factors (van_albada_factor)
    ql = q0 + detail::van_albada_correction(kappa, detail::van_albada_factor(dm, d0, eps), dm, d0);
    qr = q1 - detail::van_albada_correction(kappa, detail::van_albada_factor(d0, dp, eps), dp, d0);
    return;
  }
  ql = q0 + detail::kappa_correction(lim, kappa, dm, d0, eps);
  qr = q1 - detail::kappa_correction(lim, kappa, dp, d0, eps);
}

/// \brief As above with eps = 1e-12 (q0^2 + q1^2) + 1e-30: limiting down to round-off.
template <class T>
void muscl_face(limiter_type lim, double kappa, const T& qm1, const T& q0, const T& q1, const T& q2,
                T& ql, T& qr) {
  muscl_face(lim, kappa, qm1, q0, q1, q2, ql, qr, T(1e-12) * (q0 * q0 + q1 * q1) + T(1e-30));
}

namespace detail {
/// \brief First order (w_l = w0, w_r = w1) for the face (lane) where a reconstructed
/// density or pressure is not positive (decided on the real part).
template <int Dim, class T>
void positivity_fallback(const state<T, Dim>& w0, const state<T, Dim>& w1, state<T, Dim>& wl,
                         state<T, Dim>& wr) {
  constexpr std::size_t p = static_cast<std::size_t>(Dim) + 1;
  const T zero(0.0);
  const auto ok =
      greater(wl[0], zero) && greater(wl[p], zero) && greater(wr[0], zero) && greater(wr[p], zero);
  for (std::size_t k = 0; k < n_vars<Dim>; ++k) {
    wl[k] = select(ok, wl[k], w0[k]);
    wr[k] = select(ok, wr[k], w1[k]);
  }
}
}  // namespace detail

/// \brief Primitive face states w_l, w_r by Eq. (K1)-(K3) variable by variable, falling
/// back to first order (w_l = w0, w_r = w1) for the face (lane) where a reconstructed
/// density or pressure is not positive (decided on the real part).
/// eps, when given, holds van Albada's constant per variable.
template <int Dim, class T>
void muscl_face(limiter_type lim, double kappa, const state<T, Dim>& wm1, const state<T, Dim>& w0,
                const state<T, Dim>& w1, const state<T, Dim>& w2, state<T, Dim>& wl,
                state<T, Dim>& wr, const state<T, Dim>* eps = nullptr) {
  for (std::size_t k = 0; k < n_vars<Dim>; ++k) {
    if (eps)
      muscl_face(lim, kappa, wm1[k], w0[k], w1[k], w2[k], wl[k], wr[k], (*eps)[k]);
    else
      muscl_face(lim, kappa, wm1[k], w0[k], w1[k], w2[k], wl[k], wr[k]);
  }
  detail::positivity_fallback<Dim>(w0, w1, wl, wr);
}

/// \brief Van Albada face states (Eq. K3 with the positivity fallback, as the overload
/// above) from the cells' factors given: s0 of cell w0 (van_albada_factor of the pair
/// w0 - wm1, w1 - w0), s1 of cell w1 (pair w1 - w0, w2 - w1), per variable: the values
/// of the overload above with limiter_type::van_albada and the same eps (to rounding:
/// where GCC contracts the factor's products into FMAs depends on the context).
template <int Dim, class T>
void muscl_face_van_albada(double kappa, const state<T, Dim>& wm1, const state<T, Dim>& w0,
                           const state<T, Dim>& w1, const state<T, Dim>& w2, const state<T, Dim>& s0,
                           const state<T, Dim>& s1, state<T, Dim>& wl, state<T, Dim>& wr) {
  for (std::size_t k = 0; k < n_vars<Dim>; ++k) {
    const T dm = w0[k] - wm1[k];
    const T d0 = w1[k] - w0[k];
    const T dp = w2[k] - w1[k];
    wl[k] = w0[k] + detail::van_albada_correction(kappa, s0[k], dm, d0);
    wr[k] = w1[k] - detail::van_albada_correction(kappa, s1[k], dp, d0);
  }
  detail::positivity_fallback<Dim>(w0, w1, wl, wr);
}

/// \brief Primitive face states at the order of rec: first order copies w0, w1; orders 2
/// and 3 call the MUSCL overload above with rec.kappa() (positivity fallback included).
template <int Dim, class T>
void muscl_face(const reconstruction& rec, const state<T, Dim>& wm1, const state<T, Dim>& w0,
                const state<T, Dim>& w1, const state<T, Dim>& w2, state<T, Dim>& wl,
                state<T, Dim>& wr) {
  if (rec.order <= 1) {
    wl = w0;
    wr = w1;
    return;
  }
  muscl_face<Dim>(rec.limiter, rec.kappa(), wm1, w0, w1, w2, wl, wr);
}

}  // namespace squall
