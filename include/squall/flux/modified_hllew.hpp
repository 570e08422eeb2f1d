#pragma once
/// \file
/// \brief The seed paper's modified HLLEW (Sec. 2, after Obayashi et al. [8]; Obayashi &
/// Guruswamy, AIAA J. 33(6), 1995): Roe's flux in isentropic flow, turning into HLLEW as
/// the entropy jump across the face grows.
///
///   F = (1 - theta) F_roe + theta F_hllew                                        (M1)
///   r = min(1, |s_r - s_l| / (tau min(s_l, s_r))),   s = p / rho^gamma             (M2)
///   theta = r^2 (3 - 2 r)                                                        (M3)
///
/// Choices a reader may question:
/// - (M3) is the cubic smoothstep of the relative jump: theta = 0 for equal entropies,
///   exactly 1 for jumps >= tau, and C^1 in the states everywhere (including at zero jump,
///   where |.| is squared away), so the implicit solver's Jacobians and the complex-step
///   derivatives see no kink from the switch.
/// - tau = 0.05 by default. The relative entropy jump across a normal shock is third order
///   in its strength: ~0.2% at M = 1.2, 3% at M = 1.5, 14% at M = 2, 56% at M = 3. So
///   weak shocks, expansions and smooth isentropic flow stay Roe (low dissipation), while
///   the strong shocks of the M = 2 SST cases, where Roe can produce carbuncles and
///   negative states, get the positively conservative HLLEW. Boundary layers (non-isentropic
///   but smooth) see small per-face jumps and stay mostly Roe; HLLEW resolves shear layers
///   too, so either is accurate there.
/// - Both fluxes share the Roe form (R1 of roe.hpp), so (M1) is computed as one
///   decomposition with blended dissipation coefficients a_k = (1 - theta) a_k^roe +
///   theta a_k^hllew: identical to blending the fluxes, at the cost of one flux.

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/flux/hllew.hpp"
#include "squall/flux/roe.hpp"
#include "squall/gas/ideal_gas.hpp"

namespace squall {

/// \brief Default tau of Eq. (M2): relative entropy jump at which the flux is fully HLLEW.
inline constexpr double default_entropy_threshold = 0.05;

/// \brief Blending weight theta of Eq. (M2)-(M3) for the face (w_l, w_r): 0 = Roe,
/// 1 = HLLEW; entropy_threshold = tau > 0.
template <int Dim, class T>
T modified_hllew_weight(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr,
                        double entropy_threshold = default_entropy_threshold) {
  // q = s_r / s_l with one pow instead of two (ideal_gas::entropy_w on each side);
  // |s_r - s_l| / min(s_l, s_r) = max(q, 1/q) - 1 exactly.
  constexpr int p = Dim + 1;
  const T q = (wr[p] / wl[p]) * squall::pow_positive(wl[0] / wr[0], gas.gamma);
  const T jump = squall::max(q, T(1.0) / q) - T(1.0);
  const T r = squall::min(T(1.0), jump * T(1.0 / entropy_threshold));
  return r * r * (T(3.0) - T(2.0) * r);
}

/// \brief Modified HLLEW flux, Eq. (M1): Roe (with Harten's fix entropy_fix) for
/// isentropic faces, HLLEW for relative entropy jumps >= entropy_threshold, a C^1 blend in
/// between; same arguments as roe_flux (low_mach: Rieper's fix on the shared acoustic
/// wave strengths, detail::decompose); returns flux times area.
template <int Dim, class T>
state<T, Dim> modified_hllew_flux(const ideal_gas& gas, const state<T, Dim>& wl,
                                  const state<T, Dim>& wr, const vec<T, Dim>& S, const T& s_dot,
                                  double entropy_fix = 0.1,
                                  double entropy_threshold = default_entropy_threshold,
                                  bool low_mach = false) {
  detail::face_waves<Dim, T> fw = detail::decompose<Dim>(gas, wl, wr, S, s_dot, low_mach);
  detail::add_einfeldt_speeds<Dim>(gas, wl, wr, S, s_dot, fw);
  T r_0, r_m, r_p, h_0, h_m, h_p;
  detail::roe_coefficients<Dim>(fw, entropy_fix, r_0, r_m, r_p);
  detail::hllew_coefficients<Dim>(fw, true, h_0, h_m, h_p);
  const T theta = modified_hllew_weight<Dim>(gas, wl, wr, entropy_threshold);
  const T one_m = T(1.0) - theta;
  return detail::assemble<Dim>(fw, one_m * r_0 + theta * h_0, one_m * r_m + theta * h_m,
                               one_m * r_p + theta * h_p);
}

}  // namespace squall
