#pragma once
/// \file
/// \brief The Newton-Krylov tests' small mesh: a 2-block O-grid around NACA 0012 at
/// M 0.8, alpha 1.25 deg (a shock on the upper side), Roe, van Albada
/// (test_newton_krylov.cpp, test_roe_jacobian.cpp).

#include <cmath>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/split.hpp"
#include "squall/solver/steady_solver.hpp"

namespace squall::test {

inline euler_solver<2> naca_tiny_grid(int n_around, int n_normal, steady_settings st, int order = 3) {
  naca_ogrid_spec sp;
  sp.n_around = n_around;
  sp.n_normal = n_normal;
  sp.first_cell = 0.01;
  sp.farfield = 30.0;
  const auto g = split_grid(naca4_ogrid(naca4::from_digits("0012"), sp), {2, 1});
  discretisation d;
  d.flux = flux_type::roe;
  d.order = order;
  d.limiter = limiter_type::van_albada;
  return euler_solver<2>(g.blocks, g.patches, {0.8, 1.25 * M_PI / 180.0}, d, st);
}

}  // namespace squall::test
