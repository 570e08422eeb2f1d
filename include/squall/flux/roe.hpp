#pragma once
/// \file
/// \brief Roe's approximate Riemann solver (Roe, J. Comput. Phys. 43, 1981) with Harten's
/// entropy fix (Harten, J. Comput. Phys. 49, 1983), through a moving face of area vector S.
///
/// Every upwind flux in this folder is written in the Roe form
///
///   F = 1/2 (F(w_l) + F(w_r)) - 1/2 sum_k a_k alpha_k r_k                       (R1)
///
/// with the Roe-averaged waves alpha_k r_k (detail::face_waves) and a flux-specific
/// dissipation coefficient a_k per wave: a_k = |lambda_k| is Roe, the HLLE/HLLEW
/// coefficients of hllew.hpp give those schemes, and a blend of the coefficients gives the
/// modified HLLEW. Writing HLLE(W) this way is Obayashi and Wada's "practical formulation"
/// (AIAA J. 32(5), 1994): one decomposition serves all three fluxes.
///
/// Moving meshes: F(w) = u (v.S - s_dot) + p (0, S, v.S) (ideal_gas::flux_w); its Jacobian
/// is the fixed-mesh one minus s_dot I, so the eigenvectors are unchanged and every
/// eigenvalue is shifted by -s_dot: lambda = theta, theta -+ c|S| with theta = v.S - s_dot.

#include <cstddef>
#include <limits>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/gas/ideal_gas.hpp"

namespace squall {

namespace detail {

/// \brief The Roe-averaged wave decomposition of a face Riemann problem, scaled by the
/// face area: sum_k lambda_k alpha_k r_k = F(w_r) - F(w_l) exactly (Roe's property U).
template <int Dim, class T>
struct face_waves {
  state<T, Dim> flux_mean;  ///< 1/2 (F(w_l) + F(w_r))
  state<T, Dim> wave_0;     ///< entropy + shear waves (linearly degenerate, speed lambda_0)
  state<T, Dim> wave_m;     ///< acoustic wave of speed lambda_m = theta - c|S|
  state<T, Dim> wave_p;     ///< acoustic wave of speed lambda_p = theta + c|S|
  T lambda_0;               ///< Roe-averaged contravariant speed theta = v.S - s_dot
  T lambda_m;               ///< theta - c|S| (Roe average)
  T lambda_p;               ///< theta + c|S| (Roe average)
  /// theta_l - c_l |S| and theta_r + c_r |S|: Einfeldt's one-sided speeds, NaN until
  /// add_einfeldt_speeds sets them (the HLLE family only)
  T lambda_min_l = T(std::numeric_limits<double>::quiet_NaN());
  T lambda_max_r = T(std::numeric_limits<double>::quiet_NaN());
  T c_area;                 ///< Roe-averaged c |S|
  T area;                   ///< |S|
};

/// \brief Rieper's z = min(1, max(M_l, M_r)) of the face (w_l, w_r) primitive; M^2 =
/// rho |v|^2 / (gamma p). Computed as sqrt(max(M_l^2, M_r^2)) with M^2 floored at 1e-12,
/// so the derivative stays finite (complex step) at a stagnation point.
template <int Dim, class T>
T low_mach_scale(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr) {
  constexpr int p = Dim + 1;
  T q2_l = wl[1] * wl[1];
  T q2_r = wr[1] * wr[1];
  for (int d = 1; d < Dim; ++d) {
    q2_l += wl[1 + d] * wl[1 + d];
    q2_r += wr[1 + d] * wr[1 + d];
  }
  const T inv_gamma(1.0 / gas.gamma);
  const T m2 = squall::max(wl[0] * q2_l / wl[p], wr[0] * q2_r / wr[p]) * inv_gamma;
  return squall::min(T(1.0), squall::sqrt(squall::max(m2, T(1e-12))));
}

/// \brief Roe averages and wave strengths of the face problem (w_l, w_r) through (S, s_dot).
///
/// Roe averages (R = sqrt(rho_r / rho_l)): rho~ = sqrt(rho_l rho_r), v~ and H~ the
/// sqrt(rho)-weighted means, c~^2 = (gamma - 1)(H~ - |v~|^2 / 2). With n = S/|S|,
/// vn~ = v~.n, Dvn = Dv.n (Hirsch, Numerical Computation of Internal and External Flows,
/// Vol. 2, Sec. 20.3; Blazek, Computational Fluid Dynamics, Sec. 4.3.3):
///   wave_0  = (Drho - Dp/c~^2) (1, v~, |v~|^2/2) + rho~ (0, Dv - n Dvn, v~.Dv - vn~ Dvn)
///   wave_-+ = (Dp -+ rho~ c~ Dvn) / (2 c~^2) (1, v~ -+ c~ n, H~ -+ c~ vn~).
/// A degenerate face (S = 0) gives n = 0 and zero waves instead of NaN.
///
/// low_mach = true is Rieper's low-Mach fix (LMRoe, J. Comput. Phys. 230, 5263, 2011): the
/// normal-velocity jump in the acoustic wave strengths is scaled by
///   z = min(1, M_loc),  M_loc = max(|v_l| / c_l, |v_r| / c_r),
///   wave_-+ = (Dp -+ rho~ c~ z Dvn) / (2 c~^2) (...).
/// Why: Roe's acoustic dissipation carries rho~ c~ |Dvn| / 2 into the momentum equation,
/// O(1/M) larger than the physical pressure differences of O(M^2) of a low-Mach flow, so the
/// discrete pressure has O(M) fluctuations instead of O(M^2) (Guillard & Viozat 1999) and
/// the scheme loses accuracy (spurious entropy, pressure drag) as M -> 0. Scaling Dvn by
/// M restores the O(M^2) pressure field; z = 1 at M_loc >= 1 gives plain Roe, and the
/// mean flux 1/2 (F_l + F_r) is untouched, so consistency and conservation hold. The
/// tangential (shear) jump and the entropy wave are unchanged. M_loc is from the flow
/// velocity, not relative to a moving face (the face's own velocity is not an argument
/// here); the gust runs of the paper are at M >= 0.9, where z = 1 either way.
template <int Dim, class T>
face_waves<Dim, T> decompose(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr,
                             const vec<T, Dim>& S, const T& s_dot, bool low_mach = false) {
  constexpr int p = Dim + 1;
  face_waves<Dim, T> fw;

  const state<T, Dim> fl = gas.flux_w<Dim>(wl, S, s_dot);
  const state<T, Dim> fr = gas.flux_w<Dim>(wr, S, s_dot);
  for (std::size_t k = 0; k < n_vars<Dim>; ++k) fw.flux_mean[k] = T(0.5) * (fl[k] + fr[k]);

  // Roe averages. One division serves the weights and both sides' p / rho: with
  // r = 1 / (sq_l sq_r (sq_l + sq_r)), 1 / (sq_l + sq_r) = sq_l sq_r r and
  // wgt_l p_l / rho_l = p_l / (sq_l (sq_l + sq_r)) = p_l sq_r r (and mirrored), so
  // H~ = gamma/(gamma - 1) (p_l sq_r + p_r sq_l) r + (wgt_l |v_l|^2 + wgt_r |v_r|^2) / 2.
  // (Divisions and square roots bound the flux kernel's speed: bench/README.md.)
  const T sq_l = squall::sqrt(wl[0]);
  const T sq_r = squall::sqrt(wr[0]);
  const T rho = sq_l * sq_r;
  const T r = T(1.0) / (rho * (sq_l + sq_r));
  const T inv_sum = rho * r;
  const T wgt_l = sq_l * inv_sum;
  const T wgt_r = sq_r * inv_sum;
  vec<T, Dim> v;
  T v2_l = wl[1] * wl[1], v2_r = wr[1] * wr[1];
  for (int d = 1; d < Dim; ++d) {
    v2_l += wl[1 + d] * wl[1 + d];
    v2_r += wr[1 + d] * wr[1 + d];
  }
  for (int d = 0; d < Dim; ++d) v[d] = wgt_l * wl[1 + d] + wgt_r * wr[1 + d];
  const T h = T(gas.gamma / (gas.gamma - 1.0)) * (wl[p] * sq_r + wr[p] * sq_l) * r +
              T(0.5) * (wgt_l * v2_l + wgt_r * v2_r);
  const T q2 = dot(v, v);
  const T c2 = T(gas.gamma - 1.0) * (h - T(0.5) * q2);
  const T c = squall::sqrt(c2);

  // Face geometry: unit normal (zero on a collapsed face).
  const T area = norm(S);
  const T inv_area = T(1.0) / select(greater(area, T(0.0)), area, T(1.0));
  vec<T, Dim> n;
  for (int d = 0; d < Dim; ++d) n[d] = S[d] * inv_area;
  const T vn = dot(v, n);

  // Jumps.
  const T drho = wr[0] - wl[0];
  const T dp = wr[p] - wl[p];
  vec<T, Dim> dv;
  for (int d = 0; d < Dim; ++d) dv[d] = wr[1 + d] - wl[1 + d];
  const T dvn = dot(dv, n);
  const T inv_c2 = T(1.0) / c2;

  // Entropy and shear waves.
  const T alpha_0 = drho - dp * inv_c2;
  fw.wave_0[0] = alpha_0;
  T v_dvt = T(0.0);  // v~ . (Dv - n Dvn)
  for (int d = 0; d < Dim; ++d) {
    const T dvt = dv[d] - n[d] * dvn;
    fw.wave_0[1 + d] = alpha_0 * v[d] + rho * dvt;
    v_dvt += v[d] * dvt;
  }
  fw.wave_0[p] = alpha_0 * T(0.5) * q2 + rho * v_dvt;

  // Acoustic waves (Rieper's z on Dvn with low_mach).
  const T dvn_ac = low_mach ? low_mach_scale<Dim>(gas, wl, wr) * dvn : dvn;
  const T alpha_m = T(0.5) * (dp - rho * c * dvn_ac) * inv_c2;
  const T alpha_p = T(0.5) * (dp + rho * c * dvn_ac) * inv_c2;
  fw.wave_m[0] = alpha_m;
  fw.wave_p[0] = alpha_p;
  for (int d = 0; d < Dim; ++d) {
    fw.wave_m[1 + d] = alpha_m * (v[d] - c * n[d]);
    fw.wave_p[1 + d] = alpha_p * (v[d] + c * n[d]);
  }
  fw.wave_m[p] = alpha_m * (h - c * vn);
  fw.wave_p[p] = alpha_p * (h + c * vn);

  // Eigenvalues (area-scaled, relative to the moving face).
  fw.c_area = c * area;
  fw.lambda_0 = dot(v, S) - s_dot;
  fw.lambda_m = fw.lambda_0 - fw.c_area;
  fw.lambda_p = fw.lambda_0 + fw.c_area;
  fw.area = area;
  return fw;
}

/// \brief Einfeldt's one-sided speeds theta_l - c_l|S| and theta_r + c_r|S| of fw's face
/// (the HLLE family's b-, b+, hllew.hpp's E1); Roe's flux does not need them, so
/// decompose leaves them NaN and its two square roots and divisions are spent only here.
template <int Dim, class T>
void add_einfeldt_speeds(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr,
                         const vec<T, Dim>& S, const T& s_dot, face_waves<Dim, T>& fw) {
  T theta_l = wl[1] * S[0];
  T theta_r = wr[1] * S[0];
  for (int d = 1; d < Dim; ++d) {
    theta_l += wl[1 + d] * S[d];
    theta_r += wr[1 + d] * S[d];
  }
  fw.lambda_min_l = theta_l - s_dot - gas.sound_speed_w<Dim>(wl) * fw.area;
  fw.lambda_max_r = theta_r - s_dot + gas.sound_speed_w<Dim>(wr) * fw.area;
}

/// \brief Eq. (R1): F = flux_mean - 1/2 (a_0 wave_0 + a_m wave_m + a_p wave_p).
template <int Dim, class T>
state<T, Dim> assemble(const face_waves<Dim, T>& fw, const T& a_0, const T& a_m, const T& a_p) {
  state<T, Dim> f;
  for (std::size_t k = 0; k < n_vars<Dim>; ++k)
    f[k] =
        fw.flux_mean[k] - T(0.5) * (a_0 * fw.wave_0[k] + a_m * fw.wave_m[k] + a_p * fw.wave_p[k]);
  return f;
}

/// \brief Harten's entropy fix: |lambda| where |lambda| >= eps, (lambda^2 + eps^2)/(2 eps)
/// below (Harten 1983, Eq. 4.5), decided on the real part; inv_two_eps = 1/(2 eps) (any
/// finite value where eps = 0), passed in so the two acoustic waves share one division.
template <class T>
T harten_abs(const T& lambda, const T& eps, const T& inv_two_eps) {
  const T a = squall::abs(lambda);
  const T smooth = (lambda * lambda + eps * eps) * inv_two_eps;
  return select(less(a, eps), smooth, a);
}

/// \brief Roe dissipation coefficients: |lambda_0| for the linearly degenerate waves,
/// Harten-fixed |lambda_-+| for the acoustic waves with eps = delta (c~|S| + |theta~|).
///
/// The fix is applied to the acoustic (genuinely nonlinear) fields only, where expansion
/// shocks can occur; fixing lambda_0 too would smear stationary contacts and boundary
/// layers (theta~ = 0 there) for no gain.
template <int Dim, class T>
void roe_coefficients(const face_waves<Dim, T>& fw, double entropy_fix, T& a_0, T& a_m, T& a_p) {
  a_0 = squall::abs(fw.lambda_0);
  const T eps = T(entropy_fix) * (fw.c_area + a_0);
  const T inv_two_eps = T(0.5) / select(greater(eps, T(0.0)), eps, T(1.0));
  a_m = harten_abs(fw.lambda_m, eps, inv_two_eps);
  a_p = harten_abs(fw.lambda_p, eps, inv_two_eps);
}

}  // namespace detail

/// \brief Roe flux with Harten's entropy fix through a face of area vector S moving with
/// s_dot = grid velocity . S; w_l, w_r primitive (rho, v, p). Returns flux times area.
///
/// F = 1/2 (F_l + F_r) - 1/2 sum_k |lambda_k|* alpha_k r_k (Roe 1981), lambda_k the
/// Roe-averaged eigenvalues theta~, theta~ -+ c~|S|; |.|* is Harten's fix (1983) on the
/// acoustic waves, eps = entropy_fix * (c~|S| + |theta~|) (a fraction of the spectral
/// radius). entropy_fix = 0 gives the plain Roe flux. low_mach = true applies Rieper's
/// low-Mach fix (detail::decompose).
template <int Dim, class T>
state<T, Dim> roe_flux(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr,
                       const vec<T, Dim>& S, const T& s_dot, double entropy_fix = 0.1,
                       bool low_mach = false) {
  const detail::face_waves<Dim, T> fw = detail::decompose<Dim>(gas, wl, wr, S, s_dot, low_mach);
  T a_0, a_m, a_p;
  detail::roe_coefficients<Dim>(fw, entropy_fix, a_0, a_m, a_p);
  return detail::assemble<Dim>(fw, a_0, a_m, a_p);
}

}  // namespace squall
