#pragma once
/// \file
/// \brief Choice of the inviscid numerical flux ([numerics] flux = "roe" | "hllew" |
/// "modified-hllew") and the dispatcher the residual assembly calls.

#include <optional>
#include <string_view>

#include "squall/core/scalar.hpp"
#include "squall/core/small_vector.hpp"
#include "squall/flux/hllew.hpp"
#include "squall/flux/modified_hllew.hpp"
#include "squall/flux/roe.hpp"
#include "squall/gas/ideal_gas.hpp"

namespace squall {

/// \brief The inviscid fluxes of this folder.
enum class flux_type { roe, hllew, modified_hllew };

/// \brief Parse a case-file name ("roe", "hllew", "modified-hllew"); nullopt otherwise.
inline std::optional<flux_type> parse_flux_type(std::string_view name) {
  if (name == "roe") return flux_type::roe;
  if (name == "hllew") return flux_type::hllew;
  if (name == "modified-hllew") return flux_type::modified_hllew;
  return std::nullopt;
}

/// \brief The case-file name of a flux (inverse of parse_flux_type).
inline constexpr std::string_view to_string(flux_type f) {
  switch (f) {
    case flux_type::roe:
      return "roe";
    case flux_type::hllew:
      return "hllew";
    case flux_type::modified_hllew:
      return "modified-hllew";
  }
  return "unknown";
}

/// \brief Numerical flux of kind f through a face of area vector S moving with s_dot =
/// grid velocity . S, from primitive face states; returns flux times area. entropy_fix is
/// Harten's parameter of the Roe part (roe.hpp); the switch is on the flux kind, never
/// on a value, so it is uniform over the lanes of a batch. low_mach: Rieper's low-Mach
/// fix of the acoustic dissipation ([numerics] low_mach_fix, roe.hpp's decompose).
template <int Dim, class T>
state<T, Dim> numerical_flux(flux_type f, const ideal_gas& gas, const state<T, Dim>& wl,
                             const state<T, Dim>& wr, const vec<T, Dim>& S, const T& s_dot,
                             double entropy_fix = 0.1, bool low_mach = false) {
  switch (f) {
    case flux_type::roe:
      return roe_flux<Dim>(gas, wl, wr, S, s_dot, entropy_fix, low_mach);
    case flux_type::hllew:
      return hllew_flux<Dim>(gas, wl, wr, S, s_dot, entropy_fix, low_mach);
    case flux_type::modified_hllew:
      break;
  }
  return modified_hllew_flux<Dim>(gas, wl, wr, S, s_dot, entropy_fix, default_entropy_threshold,
                                  low_mach);
}

}  // namespace squall
