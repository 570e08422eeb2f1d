#pragma once
/// \file
/// \brief The solver's unknowns as one dense vector, for tests that build the dense matrix
/// of an operator column by column and compare with Eigen's direct solves
/// (test_newton_krylov.cpp, test_roe_jacobian.cpp).

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "squall/solver/steady_solver.hpp"

namespace squall::test {

/// \brief An unknown of the dense view: block, variable, padded cell.
struct unknown {
  std::size_t b;
  std::size_t v;
  std::ptrdiff_t p;
};

/// \brief Every interior cell's every variable, block by block in the solver's cell order.
template <int Dim, class Real>
std::vector<unknown> unknowns(const euler_solver<Dim, Real>& s) {
  std::vector<unknown> un;
  for (std::size_t b = 0; b < s.blocks().size(); ++b)
    s.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
      for (std::size_t v = 0; v < n_vars<Dim>; ++v) un.push_back({b, v, p});
    });
  return un;
}

template <int Dim>
Eigen::VectorXd to_eigen(const std::vector<unknown>& un, const typename euler_solver<Dim>::krylov_vector& f) {
  Eigen::VectorXd e(int(un.size()));
  for (std::size_t r = 0; r < un.size(); ++r) e(int(r)) = f[un[r].b](un[r].v, un[r].p);
  return e;
}

template <int Dim>
void from_eigen(const std::vector<unknown>& un, const Eigen::VectorXd& e, typename euler_solver<Dim>::krylov_vector& f) {
  for (std::size_t r = 0; r < un.size(); ++r) f[un[r].b](un[r].v, un[r].p) = e(int(r));
}

}  // namespace squall::test
