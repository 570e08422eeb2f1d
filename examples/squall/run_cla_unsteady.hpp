#pragma once
/// \file
/// \brief `squall cla CASE.toml --wrt gust_amplitude | mass | pitch_frequency | mode_frequency:N` on an
/// unsteady case: the
/// derivative of the whole coupled response dn(t), z(t), CL(t) with respect to one input
/// by complex step through the direct coupling (Sec. 3.1). The flow (std::complex<double>
/// storage), the moving grid with its GCL source, the gust field and the Eq. 6 stepper
/// all run in complex arithmetic; the input of run_options.hpp's sensitivity_inputs row
/// carries i h (h = 1e-30) in the case's case_scalars, and every output is Re (the real
/// run, to round-off) and Im / h (its derivative, exact to round-off for the discrete
/// scheme as run: the same steps and subiterations).
///
/// Inputs: the gust amplitude W0 / V_inf enters the gust profile (harmonic, 1 - cos,
/// sharp-edged, design; a tabulated profile has no amplitude, but runs in complex for
/// the other inputs); the mass M enters C1 =
/// rho S c / (2 M) (Eq. 8) with the cruise CL0 held (the flow and the trim are those of
/// the case; only the inertia changes: C1, and C3 when the pitch inertia is a radius of
/// gyration, I = M r^2); the pitch spring's frequency f (plunge-pitch) enters its reduced
/// frequency 2 pi f c / V_inf; the natural frequency f_i of elastic mode N (dof = "modal",
/// the rigid airplane with the modes of a modes file or of the plate model, as squall run
/// builds them: case_modes.hpp, coupling/rigid_elastic_coupling.hpp) enters its reduced
/// frequency w_i = 2 pi f_i c / V_inf and so the modal stiffness w_i^2 of Eq. 5; the
/// shape and the generalised mass are held. dn = z'' / C2 (rigid_body.hpp).
///
/// Outputs: sensitivity.csv (t, w_gust, z, dz_d<name>, dn, ddn_d<name>, CL, dCL_d<name>,
/// one row per step from t = 0; modal cases add q<k>, dq<k>_d<name> for each elastic mode,
/// k numbered as history.csv's q columns, the rigid modes first) and summary.json: `dn_peak` (max over the history of
/// dn, 0 at t = 0), `dn_peak_deriv` (its derivative: d dn / d input at the step of the
/// peak), `dn_peak_t`, with the case's CL0, mass and constants (and `elastic_modes`; for
/// mode_frequency:N `mode` N and `mode_frequency_hz` f_N).

#include <chrono>
#include <cmath>
#include <complex>
#include <ostream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "case_checks.hpp"
#include "case_config.hpp"
#include "case_grid.hpp"
#include "case_modes.hpp"
#include "csv_writer.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "run_options.hpp"
#include "run_steady.hpp"
#include "run_unsteady.hpp"
#include "squall/coupling/modal_coupling.hpp"
#include "squall/coupling/rigid_elastic_coupling.hpp"
#include "squall/gust/gust_field.hpp"
#include "squall/gust/profiles.hpp"

namespace squall::program {

/// \brief The case's gust as a complex field velocity (grid units, solver time), its
/// amplitude taken from `in` (which may carry the complex step).
template <int Dim>
typename euler_solver<Dim, std::complex<double>>::gust_function complex_case_gust(const case_config& cfg,
                                                                                 const complex_scalars& in) {
  using C = std::complex<double>;
  const double roll = case_gust_roll<Dim>(cfg);
  const C L(cfg.reference.length);
  svec<C, Dim> centre;
  for (int c = 0; c < Dim; ++c) centre[c] = C(cfg.reference.moment_center[std::size_t(c)]);
  typename euler_solver<Dim, C>::gust_function v;
  auto wire = [&](auto profile) {
    const auto field = make_gust_field<Dim>(profile, in.alpha, C(gust_front_x(cfg)), centre, L, roll);
    const double l = cfg.reference.length;  // the field's clock is in L / V_inf
    v = [field, l](const svec<C, Dim>& x, double t) { return field.velocity(x, t / l); };
  };
  switch (cfg.gust.type) {
    case gust_kind::harmonic: wire(harmonic_gust<C>{in.gust_amplitude, C(cfg.gust.reduced_frequency)}); break;
    case gust_kind::one_minus_cosine: wire(one_minus_cosine_gust<C>{in.gust_amplitude, C(cfg.gust.gradient_lengths)}); break;
    case gust_kind::sharp_edged: wire(sharp_edged_gust<C>{in.gust_amplitude}); break;
    case gust_kind::design: wire(one_minus_cosine_gust<C>{in.gust_amplitude, C(case_design_gust(cfg).gradient)}); break;
    case gust_kind::tabulated:  // the file's w / V_inf, unscaled as in squall run (no amplitude to step)
      wire(read_gust_csv(cfg.gust.file.string(), cfg.gust.hold_outside ? tabulated_outside::hold : tabulated_outside::zero)
               .scaled(C(1.0)));
      break;
    case gust_kind::none: break;
  }
  return v;
}

/// \brief Throws usage_error unless --wrt mode_frequency:N names one of the case's n
/// elastic modes (other inputs: nothing to check).
inline void check_mode_number(const run_options& opt, std::size_t n) {
  if (opt.wrt != sensitivity_input::mode_frequency || (opt.mode >= 1 && std::size_t(opt.mode) <= n)) return;
  throw usage_error("--wrt mode_frequency:" + std::to_string(opt.mode) + ": the case has " + std::to_string(n) +
                    " elastic mode" + (n == 1 ? "" : "s") + " (expected mode_frequency:1 .. mode_frequency:" +
                    std::to_string(n) + ")");
}

/// \brief The complex-step run of an unsteady case (see the file comment).
template <int Dim>
int unsteady_sensitivity_run(const case_config& cfg, generated_grid<Dim> grid, const run_options& opt,
                             std::ostream& log) {
  using C = std::complex<double>;
  const auto& wrt = sensitivity_of(opt.wrt);
  const std::string name(wrt.name);
  if (cfg.dynamics.method != coupling_method::direct)
    throw input_error(cfg.source, "[dynamics] method",
                      "squall cla --wrt " + name + " differentiates the direct coupling: expected method = \"direct\", got \"" +
                          std::string(name_of(coupling_method_names, cfg.dynamics.method)) + "\"");
  const bool modal = cfg.dynamics.dof == dof_kind::modal;
  const bool pitch = cfg.dynamics.dof == dof_kind::plunge_pitch || (modal && cfg.dynamics.modal_pitch);
  if (opt.wrt == sensitivity_input::pitch_frequency && !pitch)
    throw input_error(cfg.source, "[dynamics] dof",
                      "squall cla --wrt pitch_frequency needs the pitch: expected dof = \"plunge-pitch\" (or "
                      "\"modal\" with rigid_modes = \"plunge-pitch\")");
  if (opt.wrt == sensitivity_input::mode_frequency && !modal)
    throw input_error(cfg.source, "[dynamics] dof",
                      "squall cla --wrt mode_frequency:" + std::to_string(opt.mode) +
                          " needs elastic modes: expected dof = \"modal\"");
  if (opt.wrt == sensitivity_input::gust_amplitude && cfg.gust.type == gust_kind::none)
    throw input_error(cfg.source, "[gust] type", "squall cla --wrt gust_amplitude needs a gust, got type = \"none\"");
  if (opt.wrt == sensitivity_input::gust_amplitude && cfg.gust.type == gust_kind::tabulated)
    throw input_error(cfg.source, "[gust] type",
                      "squall cla --wrt gust_amplitude: a tabulated gust has no amplitude (its w is the file's); "
                      "expected an analytic gust (harmonic, one-minus-cosine, sharp-edged, design)");
  if (opt.wrt == sensitivity_input::mode_frequency)  // before the steady start: the modes file's or plate's count
    check_mode_number(opt, !cfg.dynamics.modes.empty() ? read_modes_file(cfg.dynamics.modes.string()).modes.size()
                           : cfg.dynamics.plate        ? std::size_t(cfg.dynamics.plate->modes)
                                                       : 0);
  (void)case_gust_roll<Dim>(cfg);
  if (!cfg.grid.generator.empty()) write_plot3d(opt.out_dir / "grid.xyz", grid.blocks);
  auto solver = make_solver<Dim, C>(cfg, std::move(grid));  // the steady inputs carry no step
  const auto ref = case_reference<Dim>(cfg);
  const double L = cfg.reference.length;
  log << "complex-step unsteady " << Dim << "D Euler (d/d " << name << "): " << solver.blocks().size() << " blocks, "
      << solver.n_cells() << " cells, M " << cfg.flow.mach << ", alpha " << cfg.flow.alpha_deg << " deg; steady start\n";
  const auto t0 = std::chrono::steady_clock::now();
  // 1. the cruise state (real: no steady input carries the step)
  double res0 = 0.0, drop = 0.0;
  int it = 0;
  try {
    for (it = 1; it <= cfg.numerics.iterations; ++it) {
      const double r = solver.iterate();
      if (it == 1) res0 = r > 0.0 ? r : 1.0;
      drop = r > 0.0 ? std::log10(res0 / r) : 16.0;
      if (drop >= cfg.numerics.residual_drop) break;
    }
  } catch (const divergence_error& e) {
    throw diverged_error(std::string("the steady start: ") + e.what());
  }
  const int steady_iterations = std::min(it, cfg.numerics.iterations);
  if (drop < cfg.numerics.residual_drop)
    log << "warning: the steady start reached a residual drop of " << drop << " orders, short of residual_drop = "
        << cfg.numerics.residual_drop << "\n";
  const auto cc0 = solver.forces(ref);
  const force_coefficients<double> c0{cc0.CL.real(), cc0.CD.real(), cc0.CM.real(),
                                      cc0.CN.real(), cc0.CA.real(), cc0.CY.real()};
  const auto plane = case_airplane<Dim>(cfg, c0, true, pitch);
  // the elastic modes (dof = "modal"), as squall run builds them
  std::vector<elastic_mode<Dim>> modes;
  if (modal) modes = case_elastic_modes<Dim>(cfg, plane, ref.area, log);
  check_mode_number(opt, modes.size());
  const std::size_t mode = opt.mode > 0 ? std::size_t(opt.mode - 1) : 0;
  const double tu = plane.time_unit_s();  // c / V_inf: w_i = 2 pi f_i c / V_inf
  const double mode_hz = modes.empty() ? 0.0 : modes[mode].omega / (2.0 * M_PI * tu);
  // 2. the scalar inputs, one of them carrying the step (the table's field)
  complex_scalars in;
  in.alpha = C(cfg.flow.alpha_deg * M_PI / 180.0);
  in.mach = C(cfg.flow.mach);
  in.gust_amplitude = C(cfg.gust.type == gust_kind::none ? 0.0 : gust_amplitude(cfg));
  in.mass_kg = C(plane.mass_kg);
  in.pitch_frequency_hz = C(cfg.dynamics.pitch_frequency_hz);
  in.mode_frequency_hz = C(mode_hz);
  in.*wrt.field += C(0.0, complex_step);
  log << "  steady: " << steady_iterations << " iterations, drop " << drop << ", CL " << c0.CL << "; airplane: mass "
      << plane.mass_kg << " kg, C1 " << plane.C1 << ", C2 " << plane.C2 << "\n";
  // 3. the coupled run: C1 = rho S c / (2 M) (Eq. 8) from the complex mass; with a pitch,
  // C3 = rho S c^3 / (2 I) with I = M r^2 when the inertia is a radius of gyration, and
  // the spring's reduced frequency 2 pi f c / V_inf
  auto section = section_cast<C>(case_section(cfg, plane, c0));
  section.plunge.C = C(plane.C1 * plane.mass_kg) / in.mass_kg;
  if (section.pitch) {
    if (!cfg.dynamics.pitch_inertia_kg_m2) section.pitch->C = section.pitch->C * C(plane.mass_kg) / in.mass_kg;
    section.pitch->omega = C(2.0 * M_PI * plane.time_unit_s()) * in.pitch_frequency_hz;
  }
  // the elastic modes: the mode's reduced frequency w_i = 2 pi f_i c / V_inf (it enters
  // the modal stiffness w_i^2 of Eq. 5) moves with f_i: its real part stays the real
  // run's w_i bit for bit, (f_i + i h) - f_i being exactly i h
  auto cmodes = modes_cast<C>(modes);
  if (!cmodes.empty()) cmodes[mode].omega += C(2.0 * M_PI * tu) * (in.mode_frequency_hz - C(mode_hz));
  const auto gust = complex_case_gust<Dim>(cfg, in);
  if (gust) solver.set_gust(gust);
  const double h = complex_step;
  auto d = [h](const C& x) { return x.imag() / h; };
  const auto real_gust = make_case_gust<Dim>(cfg);  // w_gust at the moment centre, as history.csv
  auto w_centre = [&](double t_solver) { return real_gust.at_centre(t_solver); };
  // the elastic modes' q_i and d q_i / d input after the contract's columns, numbered as
  // history.csv's q1 .. qn (the rigid ones first)
  const std::size_t n_rigid = pitch ? 2 : 1;
  std::vector<std::string> columns{"t", "w_gust", "z", "dz_d" + name, "dn", "ddn_d" + name, "CL", "dCL_d" + name};
  for (std::size_t i = 0; i < cmodes.size(); ++i) {
    const std::string q = "q" + std::to_string(n_rigid + i + 1);
    columns.push_back(q);
    columns.push_back("d" + q + "_d" + name);
  }
  atomic_file f(opt.out_dir / "sensitivity.csv");
  csv_writer csv(f.stream(), columns);
  std::vector<double> row{0.0, w_centre(0.0), 0.0, 0.0, 0.0, 0.0, c0.CL, 0.0};
  row.resize(columns.size(), 0.0);
  csv.row(row);
  double dn_peak = 0.0, dn_peak_deriv = 0.0, dn_peak_t = 0.0;
  // the time loop of either coupling (rigid, or rigid + elastic)
  auto march = [&](auto& coupled) {
    for (int n = 1; n <= cfg.unsteady.steps; ++n) {
      const double r = coupled.step(cfg.unsteady.dt, cfg.unsteady.subiterations, cfg.unsteady.phi);
      const double t = solver.time() / L;
      const C dn = coupled.zddot() / C(plane.C2), z = coupled.z(), cl = coupled.coefficients().CL;
      row = {t, w_centre(solver.time()), z.real(), d(z), dn.real(), d(dn), cl.real(), d(cl)};
      if constexpr (requires { coupled.q(std::size_t(0)); }) {
        for (std::size_t i = 0; i < cmodes.size(); ++i) row.push_back(coupled.q(i).real()), row.push_back(d(coupled.q(i)));
      }
      csv.row(row);
      if (dn.real() > dn_peak) dn_peak = dn.real(), dn_peak_deriv = d(dn), dn_peak_t = t;
      if (n == 1 || n % 50 == 0 || n == cfg.unsteady.steps)
        log << "  step " << n << "/" << cfg.unsteady.steps << ": t " << t << ", z " << z.real() << ", dn " << dn.real()
            << ", d(dn)/d " << name << " " << d(dn) << ", subiteration residual " << r << "\n";
    }
  };
  try {
    if (modal) {
      direct_rigid_elastic_coupling<Dim, euler_solver<Dim, C>> coupled(
          solver, section, cmodes, ref, cfg.dynamics.deformation_radius * ref.length, cfg.unsteady.phi);
      march(coupled);
    } else {
      direct_rigid_coupling<Dim, euler_solver<Dim, C>> coupled(solver, section, ref, cfg.unsteady.phi);
      march(coupled);
    }
  } catch (const divergence_error& e) {
    f.commit();
    throw diverged_error(std::string(e.what()) + " (complex-step direct run, physical step " +
                         std::to_string(solver.steps() + 1) + ")");
  }
  f.commit();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    atomic_file sf(opt.out_dir / "summary.json");
    json_writer j(sf.stream());
    j.begin_object();
    j.field("analysis", "cla");
    j.field("wrt", name);
    j.field("per", std::string(wrt.per));
    j.field("method", "direct");
    j.field("cells", double(solver.n_cells()));
    j.field("blocks", double(solver.blocks().size()));
    j.field("CL0", c0.CL);
    j.field("dn_peak", dn_peak);
    j.field("dn_peak_deriv", dn_peak_deriv);
    j.field("dn_peak_t", dn_peak_t);
    j.field("gust_amplitude", in.gust_amplitude.real());
    j.field("mass_kg", plane.mass_kg);
    if (modal) j.field("elastic_modes", double(modes.size()));
    if (opt.wrt == sensitivity_input::mode_frequency) {
      j.field("mode", double(opt.mode));
      j.field("mode_frequency_hz", mode_hz);
    }
    j.field("C1", plane.C1);
    j.field("C2", plane.C2);
    j.field("residual_drop", drop);
    j.field("steady_iterations", double(steady_iterations));
    j.field("iterations", double(cfg.unsteady.steps));
    j.field("wall_s", wall);
    j.field("threads", double(max_threads()));
    j.end_object();
    j.complete();
    sf.stream() << "\n";
    sf.commit();
  }
  log << "dn_peak " << dn_peak << " at t = " << dn_peak_t << "; " << wrt.per << ": d(dn_peak)/d " << name << " "
      << dn_peak_deriv << ", " << wall << " s\n";
  return exit_ok;
}

/// \brief Run the complex-step sensitivity of the unsteady case `cfg`.
inline int run_cla_unsteady(const case_config& cfg, const run_options& opt, std::ostream& log) {
  auto g = load_case_grid(cfg);
  if (auto* g2 = std::get_if<generated_grid<2>>(&g)) return unsteady_sensitivity_run<2>(cfg, std::move(*g2), opt, log);
  return unsteady_sensitivity_run<3>(cfg, std::move(std::get<generated_grid<3>>(g)), opt, log);
}

}  // namespace squall::program
