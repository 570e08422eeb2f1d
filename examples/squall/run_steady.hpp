#pragma once
/// \file
/// \brief Entry point of a steady run ([run] analysis = "steady"): read the grid, build
/// the multiblock Euler solver, iterate LU-SGS until `residual_drop` orders or
/// `iterations`, and write the outputs of design.md.
///
/// Contract (design.md): into `opt.out_dir` (already prepared) summary.json,
/// convergence.csv (`iteration,residual,CL,CD,CM`) and convergence.png, each through
/// atomic_file; exit_ok also when `iterations` ends before `residual_drop` (a warning,
/// and the drop reached in summary.json); on divergence the last good state is written
/// (flow.vtm and the walls in wall.vtm, VTK for ParaView; flow.cgns too for a CGNS grid) and diverged_error names block, cell and iteration (exit 3);
/// grid and case problems are case_error / input_error (exit 2).

#include <chrono>
#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>
#include <complex>
#include <vector>

#include "atomic_file.hpp"
#include "case_checks.hpp"
#include "case_grid.hpp"
#include "case_config.hpp"
#include "cgns_case.hpp"
#include "csv_writer.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "ranks.hpp"
#include "run_options.hpp"
#include "wall_output.hpp"
#include "squall/io/plot3d.hpp"
#include "squall/mesh/partition.hpp"
#include "squall/solver/flow_output.hpp"
#include "squall/solver/wall_output.hpp"
#include "squall/solver/steady_solver.hpp"

namespace squall::program {

/// \brief The library's settings from a case.
inline discretisation case_discretisation(const case_config& cfg) {
  discretisation d;
  d.flux = cfg.numerics.flux;
  d.low_mach_fix = cfg.numerics.low_mach_fix;
  d.order = cfg.numerics.order;
  d.limiter = cfg.numerics.limiter;
  return d;
}

template <int Dim>
reference_values<Dim> case_reference(const case_config& cfg) {
  reference_values<Dim> r;
  r.length = cfg.reference.length;
  r.area = reference_area(cfg, Dim);
  for (int c = 0; c < Dim; ++c) r.moment_centre[c] = cfg.reference.moment_center[c];
  return r;
}

/// \brief Build the solver for a case, turning grid connectivity errors into case errors.
/// With complex storage, input `wrt` carries the complex step i h (squall cla).
template <int Dim, class Real = double>
euler_solver<Dim, Real> make_solver(const case_config& cfg, generated_grid<Dim> grid, double step = 0.0,
                                    sensitivity_input wrt = sensitivity_input::alpha) {
  steady_settings st;
  st.cfl = cfg.numerics.cfl;
  st.method = cfg.numerics.steady_method;
  st.nk = cfg.numerics.newton;
  case_scalars<Real> in;
  in.alpha = Real(cfg.flow.alpha_deg * M_PI / 180.0);
  in.mach = Real(cfg.flow.mach);
  if constexpr (scalar_traits<Real>::is_complex) {
    const auto& row = sensitivity_of(wrt);
    if (!row.unsteady) in.*row.field += Real(0.0, step);  // the inputs of the steady flow
  }
  const Real a = in.alpha, m = in.mach;
  try {
    euler_solver<Dim, Real> s(convert_blocks<Real>(grid.blocks), std::move(grid.patches),
                              freestream<Real, Dim>{m, a}, case_discretisation(cfg), st);
    if (cfg.flow.model != flow_model::euler) {
      // thin-layer (or full) Navier-Stokes: Re per grid unit, Sutherland's law at the ISA temperature
      viscous_settings v;
      v.model = cfg.flow.model == flow_model::laminar ? viscous_model::laminar : viscous_model::turbulent;
      v.terms = cfg.flow.viscous_terms == viscous_terms_kind::full ? viscous_terms::full : viscous_terms::thin_layer;
      v.reynolds = reynolds_number(cfg) / cfg.reference.length;
      v.T_inf = isa_atmosphere(cfg.flow.altitude_m).temperature_K;
      s.set_viscous(v);
    }
    return s;
  } catch (const interface_error& e) {
    throw input_error(grid_source(cfg), "", std::string("grid connectivity:\n") + e.what());
  }
}

/// \brief The complex step of squall cla (Martins, Sturdza & Alonso 2003: any h far
/// below the round-off of the real part gives the derivative to machine precision).
inline constexpr double complex_step = 1e-30;

/// \brief What a steady run reached (rank 0's; the other ranks leave it untouched).
struct steady_point {
  force_coefficients<double> c{};
  double residual_drop = 0.0;
  int iterations = 0;
  double wall_s = 0.0;
  std::size_t cells = 0, blocks = 0;
};

/// \brief dCL/dalpha (per radian) at the converged real state of `cruise` by the linear
/// sensitivity problem, for cases whose steady method is newton-krylov. With Q0 the real
/// solution and the complex solver at alpha + i h,
///   F(x) = Im R(Q0 + i h x) / h = (dR/dQ) x + dR/dalpha
/// exactly (complex step: no difference error, Squire & Trapp 1998), so x = dQ/dalpha
/// solves F(x) = 0. It is reached by pseudo-transient defect correction, x += M^-1 (-F(x)),
/// with M^-1 the real solver's own Newton step at Q0 (FGMRES on V/dt + dR/dQ, its
/// difference products and the roe-ilu preconditioner; the CFL by SER on |F| from cfl to
/// cfl_max): F is evaluated exactly in every outer step, so the inexact M only slows the
/// convergence, it does not bias the result. Then CL_alpha = Im CL(Q0 + i h x) / h (the
/// explicit dependence of the lift direction on alpha included). Ends when |F| has fallen
/// residual_drop orders, or after `iterations` outer steps with a warning. Leaves `cruise`
/// at Q0 with its residual and primitive variables of Q0, as its last steady iteration did.
template <int Dim>
double sensitivity_cl_alpha(const case_config& cfg, euler_solver<Dim>& cruise, std::ostream& log) {
  using C = std::complex<double>;
  constexpr std::size_t N = n_vars<Dim>;
  const double h = complex_step;
  const auto& nk = cfg.numerics.newton;
  auto cs = make_solver<Dim, C>(cfg, generated_grid<Dim>{cruise.blocks(), cruise.patches()}, h,
                                sensitivity_input::alpha);
  const std::size_t nb = cruise.blocks().size();
  const typename euler_solver<Dim>::krylov_space sp{&cruise};
  auto x = cruise.krylov_zero(), f = cruise.krylov_zero(), rhs = cruise.krylov_zero(), dx = cruise.krylov_zero();
  const double unknowns = double(cruise.n_cells() * N);
  // f = F(x), with Q0 = cruise's Q (solve_linearised leaves Q at Q0); returns its RMS
  const auto evaluate = [&] {
    for (std::size_t b = 0; b < nb; ++b)
      cs.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) cs.q(b)(v, p) = C(cruise.q(b)(v, p), h * x[b](v, p));
      });
    cs.residual();
    for (std::size_t b = 0; b < nb; ++b)
      cs.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) f[b](v, p) = cs.r(b)(v, p).imag() / h;
      });
    return std::sqrt(std::fabs(sp.dot(f, f)) / unknowns);
  };
  if (!cruise.keeps_residual()) cruise.keep_residual(true);  // the Newton layout (R, dQ, D apart)
  double drop = 0.0;
  int steps = 0;
  try {
    const double f0 = evaluate();
    const auto drop_at = [f0](double fn) { return fn > 0.0 && f0 > 0.0 ? std::log10(f0 / fn) : 16.0; };
    double fn = f0, cfl = cfg.numerics.cfl;
    while ((drop = drop_at(fn)) < cfg.numerics.residual_drop && steps < cfg.numerics.iterations) {
      ++steps;
      cruise.linearise();  // the base Q0 again (the last solve left a perturbed evaluation)
      cruise.set_pseudo_time(cfl);
      // Q0 is fixed: the faces of the matrix once, then only its V/dt (the CFL moves)
      using update = typename euler_solver<Dim>::jacobian_update;
      cruise.prepare_preconditioner(steps == 1 ? update::faces : update::pseudo_time_only);
      sp.assign(rhs, f);
      sp.scale(rhs, -1.0);
      cruise.solve_linearised(rhs, dx, nk.linear_tol);
      sp.axpy(1.0, dx, x);
      const double prev = fn;
      fn = evaluate();
      if (!std::isfinite(fn))
        throw diverged_error("the complex-step lift slope: the sensitivity residual is not finite after linear step " +
                             std::to_string(steps));
      // SER (Mulder & van Leer 1985) on the sensitivity residual, as the Newton steps' CFL
      cfl = std::clamp(cfl * std::pow(prev / fn, nk.ser_exponent), cfg.numerics.cfl, std::max(cfg.numerics.cfl, nk.cfl_max));
    }
    cruise.linearise();  // Q0's residual, primitive variables and face radii, for what follows
  } catch (const divergence_error& e) {
    throw diverged_error(std::string("the complex-step lift slope: ") + e.what());
  }
  if (drop < cfg.numerics.residual_drop)
    log << "warning: the complex-step lift slope's sensitivity residual fell " << drop
        << " orders, short of residual_drop = " << cfg.numerics.residual_drop << "\n";
  log << "  complex-step lift slope: " << steps << " linear sensitivity steps (Newton-Krylov operator), drop " << drop
      << "\n";
  return cs.forces(case_reference<Dim>(cfg)).CL.imag() / h;
}

/// \brief dCL/dalpha (per radian) at the case's flow point by complex step, started from
/// `cruise`, the converged real solution (the quasi-steady model's lift slope when the
/// case gives no cl_alpha). Newton-Krylov cases: sensitivity_cl_alpha. Otherwise the
/// steady solver in std::complex<double> with alpha + i h, LU-SGS iterations until the
/// real residual has dropped residual_drop orders below `res_start` (the first residual
/// of the real run) and the imaginary one residual_drop orders below its first value:
/// the same number as squall cla's CLalpha, to that convergence.
template <int Dim>
double complex_step_cl_alpha(const case_config& cfg, euler_solver<Dim>& cruise, double res_start,
                             std::ostream& log) {
  // (holomorphic Newton steps from a converged real part would keep the CFL at cfl: SER
  // follows the real residual, at round-off there; on the M 0.9 SST case they ran over
  // 30 min of CPU without reaching the drop, session 9)
  if (cfg.numerics.steady_method == steady_method::newton_krylov) return sensitivity_cl_alpha<Dim>(cfg, cruise, log);
  using C = std::complex<double>;
  auto s = make_solver<Dim, C>(cfg, generated_grid<Dim>{cruise.blocks(), cruise.patches()}, complex_step,
                               sensitivity_input::alpha);
  for (std::size_t b = 0; b < cruise.blocks().size(); ++b) {
    const auto src = cruise.q(b).raw();
    const auto dst = s.q(b).raw();
    for (std::size_t i = 0; i < src.size(); ++i) dst[i] = C(src[i]);
  }
  double imag0 = 0.0, drop = 0.0, drop_imag = 0.0;
  int it = 0;
  try {
    for (it = 1; it <= cfg.numerics.iterations; ++it) {
      const double r = s.iterate(), ri = s.residual_norm_imag();
      if (it == 1) imag0 = ri > 0.0 ? ri : 1.0;
      drop = r > 0.0 && res_start > 0.0 ? std::log10(res_start / r) : 16.0;
      drop_imag = ri > 0.0 ? std::log10(imag0 / ri) : 16.0;
      if (drop >= cfg.numerics.residual_drop && drop_imag >= cfg.numerics.residual_drop) break;
    }
  } catch (const divergence_error& e) {
    throw diverged_error(std::string("the complex-step lift slope: ") + e.what());
  }
  if (drop_imag < cfg.numerics.residual_drop)
    log << "warning: the complex-step lift slope reached an imaginary residual drop of " << drop_imag
        << " orders, short of residual_drop = " << cfg.numerics.residual_drop << "\n";
  log << "  complex-step lift slope: " << std::min(it, cfg.numerics.iterations) << " iterations, imaginary drop "
      << drop_imag << "\n";
  return s.forces(case_reference<Dim>(cfg)).CL.imag() / complex_step;
}

/// \brief Steady iterations and outputs, for real storage (squall run) and complex storage
/// (squall cla: the derivatives with respect to alpha, converged with the real part).
/// `result`, when given, receives the converged coefficients (an alpha sweep collects
/// them); `write_grid` = false leaves a generated grid's grid.xyz to the caller.
template <int Dim, class Real>
int steady_run(const case_config& cfg, generated_grid<Dim> grid, const run_options& opt, std::ostream& log,
               steady_point* result = nullptr, bool write_grid = true) {
  constexpr bool cs = scalar_traits<Real>::is_complex;
  // under mpirun (ranks.hpp): blocks over an even share split, rank 0 writes every file
  const auto& rk = ranks();
  if (write_grid && !cfg.grid.generator.empty() && rk.root()) write_plot3d(opt.out_dir / "grid.xyz", grid.blocks);
  if (rk.size > 1) {
    try {  // connectivity errors name the blocks of the input, not of the split for the ranks
      (void)find_interfaces(grid.blocks, grid.patches);
    } catch (const interface_error& e) {
      throw input_error(grid_source(cfg), "", std::string("grid connectivity:\n") + e.what());
    }
    grid = split_for_ranks(grid, rk.size);
  }
  const auto& wrt = sensitivity_of(opt.wrt);
  const std::string sfx(wrt.suffix);
  auto solver = make_solver<Dim, Real>(cfg, std::move(grid), complex_step, opt.wrt);
  enter_distributed_run();
  if (rk.size > 1) {
    std::vector<std::size_t> cells;
    for (const auto& B : solver.blocks()) cells.push_back(B.n_interior());
    solver.distribute(rk.comm, assign_blocks(cells, rk.size));
  }
  const auto ref = case_reference<Dim>(cfg);
  log << (cs ? "complex-step steady " : "steady ") << Dim << "D Euler: " << solver.blocks().size() << " blocks, "
      << solver.n_cells() << " cells, M " << cfg.flow.mach << ", alpha " << cfg.flow.alpha_deg << " deg, "
      << max_threads() << (max_threads() == 1 ? " thread" : " threads")
      << (rk.size > 1 ? " on each of " + std::to_string(rk.size) + " ranks\n" : std::string("\n"));

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<atomic_file> conv;
  std::ostringstream elsewhere;  // the history of ranks after 0: not written
  if (rk.root()) conv.emplace(opt.out_dir / "convergence.csv");
  std::vector<std::string> columns{"iteration", "residual", "CL", "CD", "CM"};
  if (cs) columns.insert(columns.end(), {"residual_imag", "CL" + sfx, "CD" + sfx, "CM" + sfx});
  csv_writer csv(conv ? static_cast<std::ostream&>(conv->stream()) : elsewhere, columns);
  double res0 = 0.0, res = 0.0, drop = 0.0, imag0 = 0.0, drop_imag = 0.0;
  force_coefficients<Real> c{};
  int it = 0;
  const int n_it = cfg.numerics.iterations;
  const double h = complex_step;
  auto derivative = [h](const Real& x) {
    if constexpr (cs) return x.imag() / h;
    else return 0.0 * to_double(x);
  };
  try {
    for (it = 1; it <= n_it; ++it) {
      res = solver.iterate();
      if (it == 1) res0 = res > 0.0 ? res : 1.0;
      drop = res > 0.0 ? std::log10(res0 / res) : 16.0;
      c = solver.forces(ref, false);
      std::vector<double> row{double(it), res, to_double(c.CL), to_double(c.CD), to_double(c.CM)};
      if constexpr (cs) {
        const double ri = solver.residual_norm_imag();
        if (it == 1) imag0 = ri > 0.0 ? ri : 1.0;
        drop_imag = ri > 0.0 ? std::log10(imag0 / ri) : 16.0;
        row.insert(row.end(), {ri, derivative(c.CL), derivative(c.CD), derivative(c.CM)});
      }
      csv.row(row);
      if (it == 1 || it % 50 == 0) {
        log << "  iteration " << it << ": residual " << res << " (drop " << drop << "), CL " << to_double(c.CL)
            << ", CD " << to_double(c.CD);
        if (cs) log << ", CL_" << sfx << " " << derivative(c.CL) << " (imaginary drop " << drop_imag << ")";
        log << "\n";
      }
      if (drop >= cfg.numerics.residual_drop && (!cs || drop_imag >= cfg.numerics.residual_drop)) break;
    }
  } catch (const divergence_error& e) {  // agreed by every rank (euler_solver::distribute)
    solver.gather_blocks();
    leave_distributed_run();
    if (rk.root()) {
      write_flow_vtk(opt.out_dir / "flow.vtm", solver);
      write_wall_vtk(opt.out_dir / "wall.vtm", solver);
      write_case_cgns(cfg, solver, opt.out_dir);
      conv->commit();
    }
    throw diverged_error(std::string(e.what()) + "; the last good state is in " + (opt.out_dir / "flow.vtm").string());
  }
  const int iterations = std::min(it, n_it);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  solver.gather_blocks();  // every block on every rank: the writers read them all
  leave_distributed_run();
  if (!rk.root()) return exit_ok;
  c = solver.forces(ref, true);
  conv->commit();
  if (drop < cfg.numerics.residual_drop || (cs && drop_imag < cfg.numerics.residual_drop))
    log << "warning: " << iterations << " iterations reached a residual drop of " << drop << " orders"
        << (cs ? " (imaginary part " + std::to_string(drop_imag) + ")" : std::string())
        << ", short of residual_drop = " << cfg.numerics.residual_drop << "\n";
  write_flow_vtk(opt.out_dir / "flow.vtm", solver);
  write_wall_vtk(opt.out_dir / "wall.vtm", solver);
  write_case_cgns(cfg, solver, opt.out_dir);  // flow.cgns when the grid is CGNS
  double y_plus_max = -1.0;
  if constexpr (!cs) {
    if (cfg.flow.model != flow_model::euler) {
      const auto peak = write_wall_csv<Dim>(opt.out_dir / "wall.csv", solver);
      y_plus_max = peak.value;
      if (cfg.flow.model == flow_model::turbulent) warn_y_plus(peak, log);
    }
  }
  {
    atomic_file f(opt.out_dir / "summary.json");
    json_writer j(f.stream());
    j.begin_object();
    j.field("analysis", cs ? "cla" : "steady");
    j.field("cells", double(solver.n_cells()));
    j.field("blocks", double(solver.blocks().size()));
    j.field("CL", to_double(c.CL));
    j.field("CD", to_double(c.CD));
    j.field("CM", to_double(c.CM));
    j.field("CN", to_double(c.CN));
    j.field("CA", to_double(c.CA));
    if constexpr (cs) {
      j.field("wrt", std::string(wrt.name));
      j.field("CL" + sfx, derivative(c.CL));
      j.field("CD" + sfx, derivative(c.CD));
      j.field("CM" + sfx, derivative(c.CM));
      j.field("residual_drop_imag", drop_imag);
    }
    j.field("residual_drop", drop);
    if (y_plus_max >= 0.0) j.field("y_plus_max", y_plus_max);
    j.field("iterations", double(iterations));
    j.field("wall_s", wall);
    j.field("threads", double(max_threads()));
    j.field("us_per_cell_subiteration", 1e6 * wall / (double(solver.n_cells()) * std::max(iterations, 1)));
    j.end_object();
    j.complete();
    f.stream() << "\n";
    f.commit();
  }
  if (result) {
    result->c = {to_double(c.CL), to_double(c.CD), to_double(c.CM), to_double(c.CN), to_double(c.CA), to_double(c.CY)};
    result->residual_drop = drop;
    result->iterations = iterations;
    result->wall_s = wall;
    result->cells = solver.n_cells();
    result->blocks = solver.blocks().size();
  }
  log << "CL " << to_double(c.CL) << ", CD " << to_double(c.CD) << ", CM " << to_double(c.CM);
  if (cs) log << "; " << wrt.per << ": CL_" << sfx << " " << derivative(c.CL) << ", CD_" << sfx << " "
              << derivative(c.CD) << ", CM_" << sfx << " " << derivative(c.CM);
  log << " after " << iterations << " iterations (" << drop << " orders), " << wall << " s\n";
  plot_convergence(opt.out_dir / "convergence.csv", opt.out_dir / "convergence.png", log);
  return exit_ok;
}

/// \brief Run a steady case with storage scalar Real in the grid's dimension.
template <class Real>
int steady_run_any(const case_config& cfg, const run_options& opt, std::ostream& log) {
  auto g = load_case_grid(cfg);
  if (auto* g2 = std::get_if<generated_grid<2>>(&g)) return steady_run<2, Real>(cfg, std::move(*g2), opt, log);
  return steady_run<3, Real>(cfg, std::move(std::get<generated_grid<3>>(g)), opt, log);
}

/// \brief Run the steady case `cfg`; returns the exit status.
inline int run_steady(const case_config& cfg, const run_options& opt, std::ostream& log) {
  return steady_run_any<double>(cfg, opt, log);
}

}  // namespace squall::program
