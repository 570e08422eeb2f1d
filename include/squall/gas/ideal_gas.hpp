#pragma once
/// \file
/// \brief The calorically perfect gas: the equation object whose primitives every
/// numerical flux calls (house style 1). Conserved state u = (rho, rho v_1..v_Dim, rho E),
/// primitive state w = (rho, v_1..v_Dim, p).

#include <cstddef>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"

namespace squall {

/// \brief Number of conserved variables for dimension Dim.
template <int Dim>
inline constexpr std::size_t n_vars = static_cast<std::size_t>(Dim) + 2;

template <class T, int Dim>
using state = svec<T, n_vars<Dim>>;

template <class T, int Dim>
using vec = svec<T, static_cast<std::size_t>(Dim)>;

/// \brief Ideal gas with constant ratio of specific heats (air: 1.4).
struct ideal_gas {
  double gamma = 1.4;

  /// \brief Static pressure p = (gamma - 1)(rho E - |rho v|^2 / (2 rho)).
  template <int Dim, class T>
  T pressure(const state<T, Dim>& u) const {
    T m2 = u[1] * u[1];
    for (int d = 1; d < Dim; ++d) m2 += u[1 + d] * u[1 + d];
    return T(gamma - 1.0) * (u[Dim + 1] - T(0.5) * m2 / u[0]);
  }

  /// \brief Conserved to primitive (rho, v, p).
  template <int Dim, class T>
  state<T, Dim> to_primitive(const state<T, Dim>& u) const {
    state<T, Dim> w;
    w[0] = u[0];
    const T inv_rho = T(1.0) / u[0];
    T v2 = T(0.0);
    for (int d = 0; d < Dim; ++d) {
      w[1 + d] = u[1 + d] * inv_rho;
      v2 += w[1 + d] * w[1 + d];
    }
    w[Dim + 1] = T(gamma - 1.0) * (u[Dim + 1] - T(0.5) * u[0] * v2);
    return w;
  }

  /// \brief Primitive (rho, v, p) to conserved.
  template <int Dim, class T>
  state<T, Dim> to_conservative(const state<T, Dim>& w) const {
    state<T, Dim> u;
    u[0] = w[0];
    T v2 = T(0.0);
    for (int d = 0; d < Dim; ++d) {
      u[1 + d] = w[0] * w[1 + d];
      v2 += w[1 + d] * w[1 + d];
    }
    u[Dim + 1] = w[Dim + 1] / T(gamma - 1.0) + T(0.5) * w[0] * v2;
    return u;
  }

  /// \brief Speed of sound from primitive variables, c = sqrt(gamma p / rho).
  template <int Dim, class T>
  T sound_speed_w(const state<T, Dim>& w) const {
    return sqrt(T(gamma) * w[Dim + 1] / w[0]);
  }

  /// \brief Total enthalpy H = (rho E + p) / rho from primitive variables.
  template <int Dim, class T>
  T total_enthalpy_w(const state<T, Dim>& w) const {
    T v2 = w[1] * w[1];
    for (int d = 1; d < Dim; ++d) v2 += w[1 + d] * w[1 + d];
    return T(gamma / (gamma - 1.0)) * w[Dim + 1] / w[0] + T(0.5) * v2;
  }

  /// \brief Physical flux through a face of area vector S moving with normal
  /// volume rate s_dot (= grid velocity . S), from primitive variables:
  /// F = u (v.S - s_dot) + p (0, S, v.S).
  template <int Dim, class T>
  state<T, Dim> flux_w(const state<T, Dim>& w, const vec<T, Dim>& S, const T& s_dot) const {
    T vs = w[1] * S[0];
    for (int d = 1; d < Dim; ++d) vs += w[1 + d] * S[d];
    const T theta = vs - s_dot;  // relative volume flux
    const T p = w[Dim + 1];
    const state<T, Dim> u = to_conservative<Dim>(w);
    state<T, Dim> f;
    f[0] = u[0] * theta;
    for (int d = 0; d < Dim; ++d) f[1 + d] = u[1 + d] * theta + p * S[d];
    f[Dim + 1] = u[Dim + 1] * theta + p * vs;
    return f;
  }

  /// \brief Physical flux from conserved variables.
  template <int Dim, class T>
  state<T, Dim> flux(const state<T, Dim>& u, const vec<T, Dim>& S, const T& s_dot) const {
    return flux_w<Dim>(to_primitive<Dim>(u), S, s_dot);
  }

  /// \brief Spectral radius of the flux Jacobian through S: |v.S - s_dot| + c |S|, with
  /// c |S| = sqrt(gamma p |S|^2 / rho) (one square root, not two: every face's radius
  /// is computed in the residual's hot loop).
  template <int Dim, class T>
  T max_wave_speed_w(const state<T, Dim>& w, const vec<T, Dim>& S, const T& s_dot) const {
    T vs = w[1] * S[0], s2 = S[0] * S[0];
    for (int d = 1; d < Dim; ++d) {
      vs += w[1 + d] * S[d];
      s2 += S[d] * S[d];
    }
    return abs(vs - s_dot) + sqrt(T(gamma) * w[Dim + 1] * s2 / w[0]);
  }

  /// \brief Physical entropy measure s = p / rho^gamma (used by the modified HLLEW switch).
  template <int Dim, class T>
  T entropy_w(const state<T, Dim>& w) const {
    return w[Dim + 1] / pow(w[0], gamma);
  }
};

}  // namespace squall
