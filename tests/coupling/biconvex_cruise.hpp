// The cruise state the complex-step coupling tests start from: the supersonic biconvex
// (5 %, M 2, alpha 1 deg, 60 x 20 cells) of the steady complex-step tests, converged 13
// orders, and its copy in any storage scalar (complex: the real state, zero imaginary
// parts) for a coupled run.
#pragma once

#include <cmath>

#include "squall/mesh/generators.hpp"
#include "squall/solver/steady_solver.hpp"

namespace squall::test {

struct biconvex_cruise {
  static constexpr double mach = 2.0, alpha = 1.0 * M_PI / 180.0;
  generated_grid<2> grid;
  discretisation disc;
  steady_settings set;
  reference_values<2> ref;
  euler_solver<2> cruise;  ///< the converged steady state, the start of every run

  static generated_grid<2> make_grid() {
    biconvex_spec sp;
    sp.n_upstream = 12;
    sp.n_chord = 30;
    sp.n_downstream = 18;
    sp.n_normal = 10;
    return biconvex_hgrid(sp);
  }
  static discretisation make_disc() {
    discretisation d;
    d.flux = flux_type::modified_hllew;
    d.order = 3;
    d.limiter = limiter_type::van_albada;
    return d;
  }
  static steady_settings make_settings() {
    steady_settings st;
    st.cfl = 1e4;
    st.cfl_start = 5.0;
    st.cfl_ramp_iterations = 40;
    return st;
  }
  biconvex_cruise()
      : grid(make_grid()), disc(make_disc()), set(make_settings()),
        cruise(grid.blocks, grid.patches, {mach, alpha}, disc, set) {
    ref.moment_centre = {0.25, 0.0};
    double r0 = 0.0;
    for (int it = 1; it <= 1500; ++it) {
      const double r = cruise.iterate();
      if (it == 1) r0 = r;
      if (r < 1e-13 * r0) break;
    }
  }

  /// The flow at cruise in storage Real (complex: the real state, zero imaginary parts).
  template <class Real>
  euler_solver<2, Real> start() const {
    euler_solver<2, Real> s(convert_blocks<Real>(grid.blocks), grid.patches, {Real(mach), Real(alpha)}, disc, set);
    for (std::size_t b = 0; b < grid.blocks.size(); ++b) {
      const auto src = cruise.q(b).raw();
      const auto dst = s.q(b).raw();
      for (std::size_t i = 0; i < src.size(); ++i) dst[i] = Real(src[i]);
    }
    return s;
  }
};

/// Largest |a - b| over a history, relative to the largest |b|.
inline double relative_gap(const std::vector<double>& a, const std::vector<double>& b) {
  double gap = 0.0, big = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    gap = std::max(gap, std::fabs(a[k] - b[k]));
    big = std::max(big, std::fabs(b[k]));
  }
  return gap / big;
}

}  // namespace squall::test
