#pragma once
/// \file
/// \brief HLLE (Harten, Lax & van Leer, SIAM Rev. 25, 1983, with Einfeldt's wave speeds,
/// SIAM J. Numer. Anal. 25, 1988) and HLLEW (Obayashi & Wada, AIAA J. 32(5), 1994): HLLE
/// plus the antidiffusive term that restores the contact and shear waves, as in
/// Einfeldt's HLLEM (Einfeldt, Munz, Roe & Sjogreen, J. Comput. Phys. 92, 1991).
///
/// Equations followed (all speeds area-scaled and relative to the moving face):
///
///   b+ = max(0, theta~ + c~|S|, theta_r + c_r|S|),
///   b- = min(0, theta~ - c~|S|, theta_l - c_l|S|)              (Einfeldt speeds, E1)
///
///   F_HLLEW = (b+ F_l - b- F_r)/(b+ - b-)
///           + b+ b-/(b+ - b-) (u_r - u_l - delta (alpha_0 r_0 + shear))          (E2)
///
///   delta = c~|S| / (c~|S| + |theta~|)                       (Einfeldt et al. 1991, E3)
///
/// delta = 0 is HLLE. Since u_r - u_l = sum_k alpha_k r_k and F_r - F_l =
/// sum_k lambda_k alpha_k r_k (Roe's property), (E2) is exactly the Roe form (R1 of
/// roe.hpp) with the coefficients (Obayashi & Wada's practical formulation)
///
///   a_-+ = ((b+ + b-) lambda_-+ - 2 b+ b-) / (b+ - b-)                          (E4)
///   a_0  = ((b+ + b-) theta~   - 2 (1 - delta) b+ b-) / (b+ - b-)               (E5)
///
/// which is how it is computed here. Properties: a_k >= |lambda_k| (no entropy fix needed,
/// positively conservative); on a subsonic face where the Roe speeds are the extreme ones in
/// (E1), a_k = |lambda_k| for every wave, i.e. HLLEW = Roe there; b- = 0 (supersonic) gives
/// F = F_l; a stationary contact or shear layer (theta~ = 0, delta = 1) has a_0 = 0 and is
/// resolved exactly, which plain HLLE (a_0 = -2 b+ b-/(b+ - b-) > 0) smears.
///
/// Note: the original note was not available when this was written; (E2)-(E5) follow
/// Einfeldt et al. 1991 (HLLEM, the delta of E3) in the Roe-type form the design doc
/// attributes to Obayashi & Wada. The contact and the shear waves share the one delta.

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/flux/roe.hpp"
#include "squall/gas/ideal_gas.hpp"

namespace squall {

namespace detail {

/// \brief HLLE/HLLEW dissipation coefficients (E1, E4, E5); antidiffusion = false gives
/// HLLE (delta = 0), true HLLEW (delta of E3).
template <int Dim, class T>
void hllew_coefficients(const face_waves<Dim, T>& fw, bool antidiffusion, T& a_0, T& a_m, T& a_p) {
  const T zero(0.0);
  const T b_p = squall::max(zero, squall::max(fw.lambda_p, fw.lambda_max_r));
  const T b_m = squall::min(zero, squall::min(fw.lambda_m, fw.lambda_min_l));
  const T span = b_p - b_m;  // >= 2 c~|S| > 0 except on a collapsed face
  const T inv_span = T(1.0) / select(greater(span, zero), span, T(1.0));
  const T sum = b_p + b_m;
  const T two_prod = T(2.0) * b_p * b_m;
  a_m = (sum * fw.lambda_m - two_prod) * inv_span;
  a_p = (sum * fw.lambda_p - two_prod) * inv_span;
  if (antidiffusion) {
    const T den = fw.c_area + squall::abs(fw.lambda_0);
    const T delta = fw.c_area / select(greater(den, zero), den, T(1.0));
    a_0 = (sum * fw.lambda_0 - (T(1.0) - delta) * two_prod) * inv_span;
  } else {
    a_0 = (sum * fw.lambda_0 - two_prod) * inv_span;
  }
}

}  // namespace detail

/// \brief HLLE flux (Einfeldt 1988): (b+ F_l - b- F_r + b+ b- (u_r - u_l))/(b+ - b-), with
/// the wave speeds (E1); primitive w_l, w_r; returns flux times area. Positively
/// conservative but smears contacts and shear layers; kept as the reference for HLLEW.
template <int Dim, class T>
state<T, Dim> hlle_flux(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr,
                        const vec<T, Dim>& S, const T& s_dot, double /*entropy_fix*/ = 0.1) {
  detail::face_waves<Dim, T> fw = detail::decompose<Dim>(gas, wl, wr, S, s_dot);
  detail::add_einfeldt_speeds<Dim>(gas, wl, wr, S, s_dot, fw);
  T a_0, a_m, a_p;
  detail::hllew_coefficients<Dim>(fw, false, a_0, a_m, a_p);
  return detail::assemble<Dim>(fw, a_0, a_m, a_p);
}

/// \brief HLLEW flux (Obayashi & Wada 1994): HLLE with the contact/shear antidiffusion of
/// Eq. (E2)-(E5); same arguments as roe_flux. entropy_fix is accepted for a uniform
/// signature and unused: the Einfeldt speeds already exclude expansion shocks. low_mach
/// scales the acoustic wave strengths as in roe_flux (Rieper's z, detail::decompose); on a
/// subsonic face where HLLEW = Roe it is then Rieper's low-Mach Roe.
template <int Dim, class T>
state<T, Dim> hllew_flux(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr,
                         const vec<T, Dim>& S, const T& s_dot, double /*entropy_fix*/ = 0.1,
                         bool low_mach = false) {
  detail::face_waves<Dim, T> fw = detail::decompose<Dim>(gas, wl, wr, S, s_dot, low_mach);
  detail::add_einfeldt_speeds<Dim>(gas, wl, wr, S, s_dot, fw);
  T a_0, a_m, a_p;
  detail::hllew_coefficients<Dim>(fw, true, a_0, a_m, a_p);
  return detail::assemble<Dim>(fw, a_0, a_m, a_p);
}

}  // namespace squall
