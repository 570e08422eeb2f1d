#pragma once
/// \file
/// \brief Settings and constants of the viscous terms and the thin-layer Navier-Stokes
/// face flux (the paper's Eq. 1, H_v, "discretized by second-order central
/// difference") with its spectral radius for LU-SGS. The full Navier-Stokes face flux is
/// in viscous_full.hpp; the block residuals, the wall shear and the solver-side state
/// in viscous.hpp.
///
/// Thin-layer flux through face d - 1/2 (area vector S, towards +d, between cells
/// L = p - e_d and R = p). Only derivatives along d are kept, grad phi ~ (phi_R - phi_L)
/// S / V_f with V_f = (V_L + V_R) / 2, the finite-volume form of d phi / d xi grad xi
/// (Pulliam & Steger, AIAA J. 18(2), 1980; Blazek, CFD Principles and Applications,
/// 2015, Sec. 4.3). With tau = mu (grad u + grad u^T - 2/3 div u I) this gives
///   tau . S  = (mu + mu_t) / V_f [ |S|^2 du + (1/3) (S . du) S ],
///   -q . S   = (mu / Pr + mu_t / Pr_t) gamma / (gamma - 1) d(p / rho) |S|^2 / V_f,
///   H_v . S  = (0, tau . S, u_f . (tau . S) - q . S),
/// du, d(p/rho) the differences R - L, u_f and mu the face means. The residual is
/// R = sum over faces of the outward (F - H_v) . S.
///
/// Implicit part: the viscous Jacobian of a face is replaced by the scalar
/// nu = max(4/3 (mu + mu_t), gamma (mu / Pr + mu_t / Pr_t)) |S|^2 / (rho_f V_f)
/// (Blazek Eq. 6.23 in face form), so a cell's diagonal gains nu and each neighbour's
/// coefficient -nu. LU-SGS with the face radius lambda + 2 nu has exactly these terms
/// (lusgs.hpp: D = 1/2 sum lambda, off-diagonal 1/2 (dF -+ lambda dQ)), so the viscous
/// residual adds 2 nu to the face radii and neither the sweeps, the steady diagonal nor
/// the Eq. 2 diagonal change; the local time step dt = CFL V / (1/2 sum lambda) then
/// includes the viscous limit as well (Blazek Eq. 6.21).
///
/// Which directions: in thin-layer mode each block takes the viscous terms along the
/// index directions normal to its wall patches (a block without a wall patch has none);
/// `all_directions` adds the thin-layer terms along every index direction (no cross
/// derivatives), for blocks that hold a wake or a shear layer but no wall. With
/// `terms = full` every block takes the full Navier-Stokes terms along every direction
/// (viscous_full.hpp) and `all_directions` has no effect.

#include <cmath>
#include <stdexcept>
#include <string>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/gas/ideal_gas.hpp"
#include "squall/gas/viscosity.hpp"
#include "squall/mesh/block.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/boundary_conditions.hpp"
#include "squall/solver/field.hpp"

namespace squall {

/// \brief Flow model of the viscous terms (design.md, [flow] model).
enum class viscous_model {
  none,       ///< Euler
  laminar,    ///< thin-layer NS, Sutherland's law
  turbulent,  ///< thin-layer NS + Baldwin-Lomax eddy viscosity
};

/// \brief Which viscous terms (case key [flow] viscous_terms).
enum class viscous_terms {
  thin_layer,  ///< derivatives along the wall-normal index direction only (the paper's)
  full,        ///< full Navier-Stokes: every derivative, every face (viscous_full.hpp)
};

/// \brief Settings of the viscous terms (euler_solver::set_viscous).
struct viscous_settings {
  viscous_model model = viscous_model::none;
  double reynolds = 1e6;           ///< rho_inf V_inf L / mu_inf per unit grid length
  double prandtl = 0.72;           ///< laminar
  double prandtl_turbulent = 0.9;  ///< turbulent (Baldwin & Lomax 1978)
  double T_inf = isa::T0;          ///< K, free-stream static temperature for Sutherland
  viscosity_law_type law = viscosity_law_type::sutherland;
  bool all_directions = false;  ///< thin-layer terms along every index direction
  viscous_terms terms = viscous_terms::thin_layer;  ///< [flow] viscous_terms
};

/// \brief The constants a viscous kernel needs, all plain doubles.
struct viscous_coefficients {
  double gamma = 1.4;
  double p_inf = 1.0 / (1.4 * 0.04);  ///< free-stream pressure 1 / (gamma M^2)
  double prandtl = 0.72;
  double prandtl_turbulent = 0.9;
  viscosity_law law{};

  /// \brief From the settings, the gas and the free-stream Mach number.
  static viscous_coefficients from(const viscous_settings& s, const ideal_gas& gas, double mach) {
    if (!(s.reynolds > 0.0) || !std::isfinite(s.reynolds))
      throw std::invalid_argument("viscous: reynolds must be positive, got " +
                                  std::to_string(s.reynolds));
    if (!(s.prandtl > 0.0) || !(s.prandtl_turbulent > 0.0))
      throw std::invalid_argument("viscous: Prandtl numbers must be positive");
    if (!(s.T_inf > 0.0)) throw std::invalid_argument("viscous: T_inf must be positive (K)");
    if (!(mach > 0.0))
      throw std::invalid_argument("viscous: the free-stream Mach number must be positive");
    viscous_coefficients c;
    c.gamma = gas.gamma;
    c.p_inf = 1.0 / (gas.gamma * mach * mach);
    c.prandtl = s.prandtl;
    c.prandtl_turbulent = s.prandtl_turbulent;
    c.law.type = s.law;
    c.law.reynolds = s.reynolds;
    c.law.T_inf = s.T_inf;
    return c;
  }

  /// \brief Temperature ratio T / T_inf of a primitive state.
  template <int Dim, class T>
  T theta(const state<T, Dim>& w) const {
    return w[Dim + 1] / (w[0] * T(p_inf));
  }
  /// \brief Molecular viscosity mu* of a primitive state.
  template <int Dim, class T>
  T mu(const state<T, Dim>& w) const {
    return law.mu(theta<Dim>(w));
  }
};

/// \brief Viscous flux H_v . S through one face and its scalar Jacobian nu.
template <class T, int Dim>
struct viscous_face_result {
  state<T, Dim> flux;
  T nu;
};

/// \brief Thin-layer viscous flux through a face of area vector S between primitive
/// states wl and wr with molecular viscosities mu_l = c.mu(wl), mu_r = c.mu(wr) (given,
/// so a face loop can evaluate Sutherland's law once per cell, not once per face side),
/// eddy viscosities mut_l, mut_r, mean cell volume vol (see the file comment). Kernel:
/// generic over double, std::complex<double> and xsimd batches.
template <int Dim, class T>
viscous_face_result<T, Dim> thin_layer_flux(const viscous_coefficients& c, const state<T, Dim>& wl,
                                            const state<T, Dim>& wr, const T& mu_l, const T& mu_r,
                                            const T& mut_l, const T& mut_r, const vec<T, Dim>& S,
                                            const T& vol) {
  const T half(0.5);
  const T mu = half * (mu_l + mu_r);
  const T mut = half * (mut_l + mut_r);
  const T mu_eff = mu + mut;
  const T k_eff = mu / T(c.prandtl) + mut / T(c.prandtl_turbulent);  // mu cp / Pr over cp
  const T s2 = dot(S, S);
  const T inv_v = T(1.0) / vol;
  vec<T, Dim> du, uf;
  for (int d = 0; d < Dim; ++d) {
    du[d] = wr[1 + d] - wl[1 + d];
    uf[d] = half * (wr[1 + d] + wl[1 + d]);
  }
  const T sdu = dot(S, du);
  const T dh = T(c.gamma / (c.gamma - 1.0)) * (wr[Dim + 1] / wr[0] - wl[Dim + 1] / wl[0]);
  viscous_face_result<T, Dim> out;
  out.flux[0] = T(0.0);
  T work(0.0);
  for (int d = 0; d < Dim; ++d) {
    const T tau = mu_eff * inv_v * (s2 * du[d] + T(1.0 / 3.0) * sdu * S[d]);
    out.flux[1 + d] = tau;
    work += uf[d] * tau;
  }
  out.flux[Dim + 1] = work + k_eff * dh * s2 * inv_v;
  const T rho = half * (wl[0] + wr[0]);
  out.nu = max(T(4.0 / 3.0) * mu_eff, T(c.gamma) * k_eff) * s2 * inv_v / rho;
  return out;
}

/// \brief The thin-layer flux as above, the molecular viscosities from the states.
template <int Dim, class T>
viscous_face_result<T, Dim> thin_layer_flux(const viscous_coefficients& c, const state<T, Dim>& wl,
                                            const state<T, Dim>& wr, const T& mut_l, const T& mut_r,
                                            const vec<T, Dim>& S, const T& vol) {
  return thin_layer_flux<Dim>(c, wl, wr, c.mu<Dim>(wl), c.mu<Dim>(wr), mut_l, mut_r, S, vol);
}

}  // namespace squall
