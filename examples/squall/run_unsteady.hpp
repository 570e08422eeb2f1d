#pragma once
/// \file
/// \brief Entry point of an unsteady run ([run] analysis = "unsteady"): the steady
/// solution first, then physical time steps of Eq. 2 through the case's gust.
///
/// Contract (design.md): summary.json, history.csv (first columns exactly
/// `t,w_gust,z,zdot,alpha_motion,dn,CL,CD,CM,CN,CA`), history.png, and the flow field;
/// diverged_error (exit 3) and case_error (exit 2) as in run_steady. This version runs
/// the airplane held still (`fixed`), and the rigid airplane in plunge by the paper's
/// three methods: `direct` coupling (Sec. 3.1), the `unsteady-model` (Eq. 8 driven by the
/// fixed airplane's lift, Sec. 3.2) and the `quasi-steady` model (Eq. 10, no flow solve
/// after the steady start; CL is CL0 + CL_alpha (w - zdot), the other coefficients nan).
/// Every [unsteady] checkpoint_every steps the run state goes to checkpoint.bin
/// (run_checkpoint.hpp); `--restart` continues from it, and the outputs equal those of
/// the uninterrupted run (history.csv byte for byte). With dof = "plunge-pitch" (direct
/// coupling only) the airplane also pitches about the moment centre
/// (coupling/modal_coupling.hpp) and history.csv gains q1,q2,q1dot,q2dot (plunge, pitch
/// and their rates) after the contract's columns. With dof = "modal" (direct coupling)
/// the rigid plunge (and pitch, with rigid_modes = "plunge-pitch") runs with the elastic
/// modes of a modes file or of the plate model (case_modes.hpp,
/// coupling/rigid_elastic_coupling.hpp); history.csv gains q1..qn, q1dot..qndot.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>
#include <ostream>

#include "atomic_file.hpp"
#include "case_checks.hpp"
#include "case_config.hpp"
#include "case_grid.hpp"
#include "csv_writer.hpp"
#include "errors.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "progress_line.hpp"
#include "run_checkpoint.hpp"
#include "run_options.hpp"
#include "run_steady.hpp"
#include "subiteration_log.hpp"
#include "case_modes.hpp"
#include "squall/coupling/modal_coupling.hpp"
#include "squall/coupling/rigid_elastic_coupling.hpp"
#include "squall/dynamics/model_methods.hpp"
#include "squall/dynamics/rigid_body.hpp"
#include "squall/gust/gust_field.hpp"
#include "squall/gust/profiles.hpp"

namespace squall::program {

/// \brief The case's gust as a field velocity v(x, t) (grid units, t in solver time =
/// grid units / V_inf) and its magnitude at the moment centre; empty for type "none".
template <int Dim>
struct case_gust {
  std::function<svec<double, Dim>(const svec<double, Dim>&, double)> velocity;
  std::function<double(double)> at_centre;
  /// the vertical component at the moment centre, what the plunge of the model methods
  /// sees: at_centre times cos(direction); a lateral gust gives no lift to first order
  std::function<double(double)> vertical_at_centre;
};

/// \brief The gust direction's roll about the flight path (rad), checked against the
/// grid's dimension before any solve: a 2D grid has only up and down.
template <int Dim>
double case_gust_roll(const case_config& cfg) {
  const double d = cfg.gust.direction_deg;
  if (Dim == 2 && d != 0.0 && std::fabs(d) != 180.0)
    throw case_error(cfg.source, cfg.line_of("gust.direction_deg"),
                     "[gust] direction_deg = " + csv_number(d) +
                         ": a 2D grid has only the vertical gust, expected 0 (up) or 180 (down)");
  return d * M_PI / 180.0;
}

template <int Dim>
case_gust<Dim> make_case_gust(const case_config& cfg) {
  case_gust<Dim> g;
  if (cfg.gust.type == gust_kind::none) {
    g.at_centre = [](double) { return 0.0; };
    g.vertical_at_centre = g.at_centre;
    return g;
  }
  const double roll = case_gust_roll<Dim>(cfg);
  const double up = std::cos(roll);  // exactly -1 at 180 deg
  const double L = cfg.reference.length, alpha = cfg.flow.alpha_deg * M_PI / 180.0, w0 = gust_amplitude(cfg);
  svec<double, Dim> centre;
  for (int c = 0; c < Dim; ++c) centre[c] = cfg.reference.moment_center[std::size_t(c)];
  auto wire = [&](auto profile) {
    const auto field = make_gust_field<Dim>(profile, alpha, gust_front_x(cfg), centre, L, roll);
    // the field takes t in reference units L / V_inf; the solver's clock runs in grid units
    g.velocity = [field, L](const svec<double, Dim>& x, double t) { return field.velocity(x, t / L); };
    g.at_centre = [field, centre, L](double t) { return field.magnitude(centre, t / L); };
    g.vertical_at_centre = [field, centre, L, up](double t) { return up * field.magnitude(centre, t / L); };
  };
  switch (cfg.gust.type) {
    case gust_kind::harmonic: wire(harmonic_gust<double>{w0, cfg.gust.reduced_frequency}); break;
    case gust_kind::one_minus_cosine: wire(one_minus_cosine_gust<double>{w0, cfg.gust.gradient_lengths}); break;
    case gust_kind::sharp_edged: wire(sharp_edged_gust<double>{w0}); break;
    case gust_kind::design: wire(case_design_gust(cfg)); break;
    case gust_kind::tabulated:
      wire(read_gust_csv(cfg.gust.file.string(),
                         cfg.gust.hold_outside ? tabulated_outside::hold : tabulated_outside::zero));
      break;
    case gust_kind::none: break;
  }
  return g;
}

/// \brief One method's time history in reference units (design.md's history.csv rows).
struct method_history {
  std::vector<double> t, w, z, zdot, dn;
  std::vector<force_coefficients<double>> c;
  bool pitch = false;                  ///< plunge-pitch: theta columns are written
  std::vector<double> theta, theta_dot;  ///< rad nose up, per c / V_inf (pitch runs)
  subiteration_log sub;                  ///< flow runs: the subiteration residuals per step
  std::size_t n_elastic = 0;             ///< modal runs: elastic modes
  std::vector<double> q, q_dot;          ///< their q_i*, q_i*' row by row (n_elastic a row)
  double peak_cl() const {
    double m = -1e300;
    for (const auto& x : c) m = std::max(m, x.CL);
    return m;
  }
  double peak_dn() const {
    double m = 0.0;
    for (double x : dn) m = std::max(m, x);
    return m;
  }
  void push(double tt, double ww, double zz, double zd, double d, const force_coefficients<double>& cc) {
    t.push_back(tt), w.push_back(ww), z.push_back(zz), zdot.push_back(zd), dn.push_back(d), c.push_back(cc);
  }
};

/// \brief One method's history as a checkpoint block: rows of t, w, z, zdot, dn, CL, CD,
/// CM, CN, CA, CY, and theta, theta rate for pitch runs (the exact doubles, so
/// history.csv is rewritten byte for byte).
inline constexpr std::size_t history_columns = 11;
inline std::size_t history_width(bool pitch, std::size_t n_elastic = 0) {
  return history_columns + (pitch ? 2 : 0) + 2 * n_elastic;
}
inline checkpoint::reals history_values(const method_history& h) {
  checkpoint::reals v;
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const auto& c = h.c[k];
    v.insert(v.end(), {h.t[k], h.w[k], h.z[k], h.zdot[k], h.dn[k], c.CL, c.CD, c.CM, c.CN, c.CA, c.CY});
    if (h.pitch) v.insert(v.end(), {h.theta[k], h.theta_dot[k]});
    for (std::size_t i = 0; i < h.n_elastic; ++i) v.insert(v.end(), {h.q[k * h.n_elastic + i], h.q_dot[k * h.n_elastic + i]});
  }
  return v;
}
/// \brief The history stored as block `name`, which must have `rows` rows.
inline method_history history_from(const checkpoint& ck, const std::string& name, std::size_t rows, bool pitch,
                                   std::size_t n_elastic = 0) {
  const std::size_t w = history_width(pitch, n_elastic);
  const auto& v = ck.get_reals(name, std::ptrdiff_t(rows * w));
  method_history h;
  h.pitch = pitch;
  h.n_elastic = n_elastic;
  for (std::size_t k = 0; k < rows; ++k) {
    const double* r = v.data() + k * w;
    h.push(r[0], r[1], r[2], r[3], r[4], {r[5], r[6], r[7], r[8], r[9], r[10]});
    if (pitch) h.theta.push_back(r[11]), h.theta_dot.push_back(r[12]);
    const double* e = r + history_columns + (pitch ? 2 : 0);
    for (std::size_t i = 0; i < n_elastic; ++i) h.q.push_back(e[2 * i]), h.q_dot.push_back(e[2 * i + 1]);
  }
  return h;
}

/// \brief The checkpoints of an unsteady run: where, how often, what each one carries
/// besides the flow run's own state, and the one restarted from.
struct run_checkpoints {
  std::filesystem::path file;                                   ///< out_dir / checkpoint.bin
  int every = 0;                                                ///< steps between them; 0: none
  const checkpoint* restart = nullptr;                          ///< restarting from it, or null
  std::function<void(checkpoint&, const std::string&)> common;  ///< (checkpoint, phase): run blocks
  int steps_run = 0;                                            ///< physical steps of this process
};

/// \brief history.csv of a modal run (see write_history).
inline void write_modal_history(const std::filesystem::path& path, const method_history& h) {
  atomic_file f(path);
  std::vector<std::string> cols{"t", "w_gust", "z", "zdot", "alpha_motion", "dn", "CL", "CD", "CM", "CN", "CA"};
  const std::size_t n = (h.pitch ? 2 : 1) + h.n_elastic;
  for (const char* suffix : {"", "dot"})
    for (std::size_t i = 0; i < n; ++i) cols.push_back("q" + std::to_string(i + 1) + suffix);
  csv_writer csv(f.stream(), cols);
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const auto& c = h.c[k];
    std::vector<double> r{h.t[k], h.w[k], h.z[k], h.zdot[k], h.zdot[k], h.dn[k], c.CL, c.CD, c.CM, c.CN, c.CA, h.z[k]};
    if (h.pitch) r.push_back(h.theta[k]);
    for (std::size_t i = 0; i < h.n_elastic; ++i) r.push_back(h.q[k * h.n_elastic + i]);
    r.push_back(h.zdot[k]);
    if (h.pitch) r.push_back(h.theta_dot[k]);
    for (std::size_t i = 0; i < h.n_elastic; ++i) r.push_back(h.q_dot[k * h.n_elastic + i]);
    csv.row(r);
  }
  f.commit();
}

/// \brief history.csv of one method: design.md's columns, then for plunge-pitch runs
/// q1 = z, q2 = theta, q1dot = zdot, q2dot = theta rate (reference units); modal runs
/// write q1 = z, [q2 = theta,] then the elastic q_i* (largest deflection / c), and the
/// rates in the same order.
inline void write_history(const std::filesystem::path& path, const method_history& h) {
  if (h.n_elastic > 0) return write_modal_history(path, h);
  atomic_file f(path);
  std::vector<std::string> cols{"t", "w_gust", "z", "zdot", "alpha_motion", "dn", "CL", "CD", "CM", "CN", "CA"};
  if (h.pitch) cols.insert(cols.end(), {"q1", "q2", "q1dot", "q2dot"});
  csv_writer csv(f.stream(), cols);
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const auto& c = h.c[k];
    if (h.pitch)
      csv.row({h.t[k], h.w[k], h.z[k], h.zdot[k], h.zdot[k], h.dn[k], c.CL, c.CD, c.CM, c.CN, c.CA, h.z[k], h.theta[k],
               h.zdot[k], h.theta_dot[k]});
    else
      csv.row({h.t[k], h.w[k], h.z[k], h.zdot[k], h.zdot[k], h.dn[k], c.CL, c.CD, c.CM, c.CN, c.CA});
  }
  f.commit();
}

/// \brief The rigid airplane of the direct coupling: plunge (C1), and for plunge-pitch (or
/// modal with rigid_modes = "plunge-pitch")
/// the pitch (C3 from the inertia, the spring's reduced frequency 2 pi f c / V_inf).
inline rigid_section_parameters case_section(const case_config& cfg, const dynamics::rigid_airplane& plane,
                                             const force_coefficients<double>& c0) {
  const bool pitch = cfg.dynamics.dof == dof_kind::plunge_pitch || (cfg.dynamics.dof == dof_kind::modal && cfg.dynamics.modal_pitch);
  const double omega = 2.0 * M_PI * cfg.dynamics.pitch_frequency_hz * plane.time_unit_s();
  return rigid_section_parameters::airplane(plane, c0.CL, c0.CM, pitch, omega, cfg.dynamics.pitch_damping);
}

/// \brief The direct coupling of a case: the rigid airplane, or (modal) the rigid
/// airplane with its elastic modes.
template <int Dim>
std::unique_ptr<direct_rigid_coupling<Dim>> make_case_coupling(std::type_identity<direct_rigid_coupling<Dim>>,
                                                               euler_solver<Dim>& flow, const case_config& cfg,
                                                               const dynamics::rigid_airplane& plane,
                                                               const force_coefficients<double>& c0,
                                                               const reference_values<Dim>& ref, std::ostream&) {
  return std::make_unique<direct_rigid_coupling<Dim>>(flow, case_section(cfg, plane, c0), ref, cfg.unsteady.phi);
}
template <int Dim>
std::unique_ptr<direct_rigid_elastic_coupling<Dim>> make_case_coupling(
    std::type_identity<direct_rigid_elastic_coupling<Dim>>, euler_solver<Dim>& flow, const case_config& cfg,
    const dynamics::rigid_airplane& plane, const force_coefficients<double>& c0, const reference_values<Dim>& ref,
    std::ostream& log) {
  auto modes = case_elastic_modes<Dim>(cfg, plane, ref.area, log);
  return std::make_unique<direct_rigid_elastic_coupling<Dim>>(flow, case_section(cfg, plane, c0), std::move(modes), ref,
                                                              cfg.dynamics.deformation_radius * ref.length,
                                                              cfg.unsteady.phi);
}

/// \brief The [output] snapshot after physical step `n` of flow run `name` (fixed, direct):
/// snapshots/NAME_flow_NNNNNN.vtm and NAME_wall_NNNNNN.vtm (the moved grid, cell-centred
/// flow and the wall surfaces, as the final flow.vtm and wall.vtm), and the ParaView time
/// series NAME_flow.pvd and NAME_wall.pvd over every snapshot of the run on disk (a
/// restart into another folder lists only its own).
template <int Dim>
void write_snapshot(const std::filesystem::path& out_dir, const std::string& name, int n, const case_config& cfg,
                    const euler_solver<Dim>& flow) {
  const auto dir = out_dir / "snapshots";
  auto file = [&name](const char* what, int k) {
    char step[16];
    std::snprintf(step, sizeof step, "%06d", k);
    return name + "_" + what + "_" + step + ".vtm";
  };
  try {
    std::filesystem::create_directories(dir);
    write_flow_vtk(dir / file("flow", n), flow);
    write_wall_vtk(dir / file("wall", n), flow);
    for (const char* what : {"flow", "wall"}) {
      std::vector<vtk_time_entry> series;
      for (int k = 1; k <= n; ++k)
        if (cfg.output.snapshot_at(k) && std::filesystem::exists(dir / file(what, k)))
          series.push_back({k * cfg.unsteady.dt, file(what, k)});
      write_vtk_collection(dir / (name + "_" + what + ".pvd"), series);
    }
  } catch (const std::runtime_error& e) {
    throw output_error(std::string("snapshot after step ") + std::to_string(n) + ": " + e.what());
  }
}

/// \brief Flow time loop of the fixed airplane or of the direct coupling (plane given),
/// from the cruise state `flow`, through its gust.
template <int Dim, class Coupling = direct_rigid_coupling<Dim>>
method_history flow_history(euler_solver<Dim> flow, const case_config& cfg, const case_gust<Dim>& gust,
                            const reference_values<Dim>& ref, const force_coefficients<double>& c0,
                            const dynamics::rigid_airplane* plane, const std::string& name, std::ostream& log,
                            const std::filesystem::path& out_dir, run_checkpoints& cp,
                            progress_line& progress) {
  const double L = cfg.reference.length;
  if (gust.velocity) flow.set_gust(gust.velocity);
  std::unique_ptr<Coupling> coupled;
  if (plane) coupled = make_case_coupling<Dim>(std::type_identity<Coupling>{}, flow, cfg, *plane, c0, ref, log);
  constexpr bool elastic = std::is_same_v<Coupling, direct_rigid_elastic_coupling<Dim>>;
  method_history h;
  std::size_t n_rigid = coupled ? coupled->size() : 0;
  if constexpr (elastic) {
    if (coupled) n_rigid = coupled->n_rigid(), h.n_elastic = coupled->n_elastic();
  }
  const bool pitch = coupled && n_rigid == 2;
  auto push_pitch = [&] {
    if constexpr (elastic) {
      for (std::size_t i = 0; coupled && i < h.n_elastic; ++i) h.q.push_back(coupled->q(i)), h.q_dot.push_back(coupled->qdot(i));
    }
    if (!pitch) return;
    h.theta.push_back(coupled->theta());
    h.theta_dot.push_back(coupled->theta_dot());
  };
  h.pitch = pitch;
  int first = 1;
  if (cp.restart && cp.restart->get_text("run.phase") == name) {
    // flow first (clock, levels, volumes), then the plunge (which moves the grid to it)
    restore_flow_state(flow, *cp.restart, "flow");
    if (coupled) restore_plunge_state(*coupled, *cp.restart, "plunge");
    if constexpr (elastic) {  // the cruise generalised forces of the elastic modes
      if (coupled) coupled->restore_cruise_forces(cp.restart->get_reals("plunge.cq0", std::ptrdiff_t(h.n_elastic)));
    }
    if (flow.steps() > cfg.unsteady.steps)
      throw input_error(cp.restart->file(), "",
                        "the checkpoint is after step " + std::to_string(flow.steps()) + " of the " + name +
                            " run, beyond " + cfg.where("unsteady.steps") + " = " + std::to_string(cfg.unsteady.steps));
    h = history_from(*cp.restart, "history." + name, std::size_t(flow.steps()) + 1, pitch, h.n_elastic);
    h.sub = subiteration_log::from(*cp.restart, "subiter." + name, std::size_t(flow.steps()),
                                   cfg.unsteady.subiterations);
    first = flow.steps() + 1;
    log << "  " << name << ": restarting after step " << flow.steps() << " (t " << flow.time() / L << ") from "
        << cp.restart->file() << "\n";
  } else {
    h.push(0.0, gust.at_centre(0.0), 0.0, 0.0, 0.0, c0);
    push_pitch();
  }
  h.sub.per_step = cfg.unsteady.subiterations;
  progress.start(name, first, cfg.unsteady.steps);
  try {
    for (int n = first; n <= cfg.unsteady.steps; ++n) {
      const double r = coupled ? coupled->step(cfg.unsteady.dt, cfg.unsteady.subiterations, cfg.unsteady.phi)
                               : flow.physical_step(cfg.unsteady.dt * L, cfg.unsteady.subiterations, cfg.unsteady.phi);
      const auto c = coupled ? coupled->coefficients() : flow.forces(ref);
      const double t = flow.time() / L;
      h.sub.push(t, flow.step_residuals());
      if (coupled) {
        h.push(t, gust.at_centre(flow.time()), coupled->z(), coupled->zdot(), coupled->zddot() / plane->C2, c);
        push_pitch();
      } else
        h.push(t, gust.at_centre(flow.time()), 0.0, 0.0, 0.0, c);
      progress.step(n, t, flow.step_residuals().front(), r);
      if (cfg.output.snapshot_at(n)) write_snapshot(out_dir, name, n, cfg, flow);
      if (n == 1 || n % 50 == 0 || n == cfg.unsteady.steps) {
        progress.clear();
        log << "  " << name << " step " << n << "/" << cfg.unsteady.steps << ": t " << t << ", w/V "
            << gust.at_centre(flow.time()) << ", CL " << c.CL
            << (coupled ? ", z " + std::to_string(coupled->z()) : std::string())
            << (h.pitch ? ", theta " + std::to_string(coupled->theta()) : std::string()) << ", subiteration residual " << flow.step_residuals().front()
            << " -> " << r << "\n";
      }
      ++cp.steps_run;
      if (cp.every > 0 && (n % cp.every == 0 || n == cfg.unsteady.steps)) {
        checkpoint ck(cp.file.string());
        cp.common(ck, name);
        ck.put("run.phase", name);
        ck.put("history." + name, history_values(h));
        ck.put("subiter." + name, h.sub.values());
        save_flow_state(ck, flow, "flow");
        if (coupled) save_plunge_state(ck, *coupled, "plunge");
        if constexpr (elastic) {
          if (coupled) ck.put("plunge.cq0", checkpoint::reals(coupled->generalised_forces_cruise()));
        }
        try {
          write_checkpoint(cp.file, ck);
        } catch (const std::runtime_error& e) {
          throw output_error(e.what());
        }
        progress.clear();
        log << "  checkpoint after " << name << " step " << n << ": " << cp.file.string() << "\n" << std::flush;
      }
    }
  } catch (const divergence_error& e) {
    progress.clear();
    write_history(out_dir / ("history_" + name + ".csv"), h);
    write_flow_vtk(out_dir / "flow.vtm", flow);
    write_wall_vtk(out_dir / "wall.vtm", flow);
    throw diverged_error(std::string(e.what()) + " (" + name + ", physical step " + std::to_string(flow.steps() + 1) +
                         "); the last good state is in " + (out_dir / "flow.vtm").string());
  }
  write_flow_vtk(out_dir / "flow.vtm", flow);
  write_wall_vtk(out_dir / "wall.vtm", flow);
  return h;
}

/// \brief The unsteady model (Eq. 8, Sec. 3.2) driven by the fixed airplane's lift.
inline method_history unsteady_model_history(const method_history& fixed, const case_config& cfg,
                                             const dynamics::rigid_airplane& plane, double cl0) {
  const dynamics::tabulated_history cl_of_t(fixed.t, [&] {
    std::vector<double> v;
    for (const auto& c : fixed.c) v.push_back(c.CL);
    return v;
  }());
  const auto m = dynamics::unsteady_model_integrate<double>(cl_of_t, plane.C1, plane.C1 * cl0, cfg.unsteady.dt,
                                                            std::size_t(cfg.unsteady.steps), cfg.unsteady.phi);
  method_history h;
  for (std::size_t k = 0; k < m.size(); ++k) h.push(m.t[k], fixed.w[k], m.z[k], m.zdot[k], m.zddot[k] / plane.C2, fixed.c[k]);
  return h;
}

/// \brief The quasi-steady model (Eq. 10, Sec. 3.3): lift CL0 + CL_alpha (w - zdot),
/// other coefficients nan (no flow solve).
template <int Dim>
method_history quasi_steady_history(const case_config& cfg, const case_gust<Dim>& gust,
                                    const dynamics::rigid_airplane& plane, double cl0, double cl_alpha) {
  const double L = cfg.reference.length, nan = std::nan("");
  const auto m = dynamics::quasi_steady_integrate<double>([&](double t) { return gust.vertical_at_centre(t * L); }, plane.C1,
                                                          cl_alpha, cfg.unsteady.dt, std::size_t(cfg.unsteady.steps),
                                                          cfg.unsteady.phi);
  method_history h;
  for (std::size_t k = 0; k < m.size(); ++k) {
    force_coefficients<double> c;
    c.CL = cl0 + m.zddot[k] / plane.C1;
    c.CD = c.CM = c.CN = c.CA = nan;
    h.push(m.t[k], gust.at_centre(m.t[k] * L), m.z[k], m.zdot[k], m.zddot[k] / plane.C2, c);
  }
  return h;
}

/// \brief The airplane of an unsteady case: mass by Eq. 11 from trim_cl (when given),
/// mass_kg, or the computed cruise CL0; it flies trimmed at the computed cruise state
/// (the paper's assumption 2), so Eq. 8 reads z'' = C1 (CL - CL0) with CL0 the computed
/// cruise lift. `moving`: the airplane moves (not `fixed`), so it needs a mass; `pitch`:
/// it pitches, with the case's inertia.
template <int Dim>
dynamics::rigid_airplane case_airplane(const case_config& cfg, const force_coefficients<double>& c0, bool moving,
                                       bool pitch) {
  const double mpu = cfg.grid.meters_per_unit;
  const double area_m2 = case_reference<Dim>(cfg).area * mpu * mpu, chord_m = cfg.reference.length * mpu;
  const bool trimmed_by_cl0 = !cfg.dynamics.mass_kg && !cfg.given("dynamics.trim_cl");
  if (trimmed_by_cl0 && !(c0.CL > 0.0) && moving)
    throw case_error(cfg.source, 0,
                     "the computed cruise CL0 = " + std::to_string(c0.CL) +
                         " carries no weight: Eq. 11's mass needs CL0 > 0; give [dynamics] trim_cl or mass_kg");
  // the airplane held still needs no mass: a zero-lift cruise is not an error there
  auto plane =
      trimmed_by_cl0 && !(c0.CL > 0.0)
          ? dynamics::rigid_airplane::from_trim_cl(cfg.flow.altitude_m, cfg.flow.mach, area_m2, chord_m, 1.0)
      : cfg.dynamics.mass_kg
          ? dynamics::rigid_airplane::from_mass(cfg.flow.altitude_m, cfg.flow.mach, area_m2, chord_m, *cfg.dynamics.mass_kg)
          : dynamics::rigid_airplane::from_trim_cl(cfg.flow.altitude_m, cfg.flow.mach, area_m2, chord_m,
                                                   cfg.given("dynamics.trim_cl") ? cfg.dynamics.trim_cl : c0.CL);
  if (trimmed_by_cl0 && !(c0.CL > 0.0))  // fixed, no lift: no mass to report (null in summary.json)
    plane.mass_kg = plane.cl_trim = plane.C1 = std::nan("");
  if (pitch) {
    if (cfg.dynamics.pitch_inertia_kg_m2)
      plane.pitch_inertia_kg_m2 = *cfg.dynamics.pitch_inertia_kg_m2;
    else
      plane.with_pitch_radius_of_gyration(*cfg.dynamics.pitch_radius_of_gyration_m);  // the parser required one
  }
  return plane;
}

template <int Dim>
int unsteady_run(const case_config& cfg, generated_grid<Dim> grid, const run_options& opt, std::ostream& log) {
  const auto method = cfg.dynamics.method;
  if (method != coupling_method::fixed && method != coupling_method::direct && cfg.dynamics.dof == dof_kind::modal)
    throw not_implemented_error(cfg.where("dynamics.method") + " = \"" + std::string(name_of(coupling_method_names, method)) +
                                "\" with dof = \"modal\": the model methods are rigid plunge only; elastic modes run "
                                "with method = \"direct\" (or \"fixed\")");
  if (method != coupling_method::fixed && method != coupling_method::direct && cfg.dynamics.dof == dof_kind::plunge_pitch)
    throw not_implemented_error(cfg.where("dynamics.method") + " = \"" + std::string(name_of(coupling_method_names, method)) +
                                "\" with dof = \"plunge-pitch\": the model methods are plunge-only; plunge-pitch runs with "
                                "method = \"direct\" (or \"fixed\")");
  if (!cfg.grid.generator.empty()) write_plot3d(opt.out_dir / "grid.xyz", grid.blocks);
  auto solver = make_solver<Dim, double>(cfg, std::move(grid));
  const auto ref = case_reference<Dim>(cfg);
  // a restart: the checkpoint must come from this case (exit 2 otherwise)
  const std::string key = case_key<Dim>(cfg, solver.blocks(), solver.patches());
  std::optional<checkpoint> restart;
  if (opt.restart) {
    restart = read_checkpoint(*opt.restart);
    check_case_key(*restart, key, cfg.source);
  }
  log << "unsteady " << Dim << "D Euler: " << solver.blocks().size() << " blocks, " << solver.n_cells()
      << " cells, M " << cfg.flow.mach << ", alpha " << cfg.flow.alpha_deg << " deg; steady start\n";
  (void)case_gust_roll<Dim>(cfg);  // a bad gust direction fails before the steady start
  const auto t0 = std::chrono::steady_clock::now();
  // 1. the steady solution the airplane cruises in
  // res_ref > 0: measure the drop against that residual (a restart near the solution)
  auto converge = [&](euler_solver<Dim>& s, const char* what, double res_ref) {
    double res0 = res_ref, drop = 0.0;
    int it = 0;
    try {
      for (it = 1; it <= cfg.numerics.iterations; ++it) {
        const double r = s.iterate();
        if (it == 1 && res0 <= 0.0) res0 = r > 0.0 ? r : 1.0;
        drop = r > 0.0 ? std::log10(res0 / r) : 16.0;
        if (drop >= cfg.numerics.residual_drop) break;
      }
    } catch (const divergence_error& e) {
      write_flow_vtk(opt.out_dir / "flow.vtm", s);
      write_wall_vtk(opt.out_dir / "wall.vtm", s);
      throw diverged_error(std::string(what) + ": " + e.what() + "; the last good state is in " +
                           (opt.out_dir / "flow.vtm").string());
    }
    if (drop < cfg.numerics.residual_drop)
      log << "warning: " << what << " reached a residual drop of " << drop << " orders, short of residual_drop = "
          << cfg.numerics.residual_drop << "\n";
    return std::tuple<int, double, double>{std::min(it, cfg.numerics.iterations), drop, res0};
  };
  int steady_iterations = 0;
  double drop = 0.0, res_start = 0.0;
  force_coefficients<double> c0;
  if (restart) {  // the steady start's results, as the first run found them
    const auto& st = restart->get_reals("run.steady", 4);
    steady_iterations = int(st[0]);
    drop = st[1];
    res_start = st[2];
    c0 = coefficients_from(*restart, "run.c0");
    if (restart->has("cruise.layout")) restore_flow_state(solver, *restart, "cruise");
    log << "  steady start from the checkpoint: CL " << c0.CL << "\n";
  } else {
    std::tie(steady_iterations, drop, res_start) = converge(solver, "the steady start", 0.0);
    c0 = solver.forces(ref);
    log << "  steady: " << steady_iterations << " iterations, drop " << drop << ", CL " << c0.CL << "\n";
  }
  // 2. the airplane: mass by Eq. 11 from trim_cl (when given), mass_kg, or the computed
  // cruise CL0; it flies trimmed at the computed cruise state (the paper's assumption 2),
  // so Eq. 8 reads z'' = C1 (CL - CL0) with CL0 the computed cruise lift
  const bool modal = method != coupling_method::fixed && cfg.dynamics.dof == dof_kind::modal;
  const bool pitch = method != coupling_method::fixed &&
                     (cfg.dynamics.dof == dof_kind::plunge_pitch || (modal && cfg.dynamics.modal_pitch));
  auto plane = case_airplane<Dim>(cfg, c0, method != coupling_method::fixed, pitch);
  if (method != coupling_method::fixed)
    log << "  airplane: mass " << plane.mass_kg << " kg (Eq. 11), rho_inf " << plane.rho_inf << " kg/m^3, V_inf "
        << plane.V_inf << " m/s, C1 " << plane.C1 << ", C2 " << plane.C2 << "\n";
  if (pitch)
    log << "  pitch: I_yy " << plane.pitch_inertia_kg_m2 << " kg m^2 about the moment centre, C3 "
        << rigid_section_parameters::pitch_constant(plane) << ", spring " << cfg.dynamics.pitch_frequency_hz
        << " Hz (reduced " << 2.0 * M_PI * cfg.dynamics.pitch_frequency_hz * plane.time_unit_s() << "), CM0 " << c0.CM
        << "\n";
  // the lift slope of the quasi-steady model: given, or dCL/dalpha at the cruise state
  // by complex step (the steady solver in std::complex<double>, as squall cla), started
  // from the cruise state
  double cl_alpha = cfg.dynamics.cl_alpha.value_or(0.0);
  if (restart) {
    cl_alpha = restart->get_reals("run.steady", 4)[3];
  } else if ((method == coupling_method::all || method == coupling_method::quasi_steady) && !cfg.dynamics.cl_alpha) {
    cl_alpha = complex_step_cl_alpha<Dim>(cfg, solver, res_start, log);
    log << "  CL_alpha " << cl_alpha << " per rad (complex step at the cruise state)\n";
  }
  // 3. the gust, and the methods
  const auto gust = make_case_gust<Dim>(cfg);
  const auto t1 = std::chrono::steady_clock::now();
  method_history fixed, direct, model, quasi;
  const bool need_fixed = method == coupling_method::fixed || method == coupling_method::unsteady_model ||
                          method == coupling_method::all;
  progress_line progress(opt.terminal);  // on a terminal only
  run_checkpoints cp;
  cp.file = opt.out_dir / "checkpoint.bin";
  cp.every = cfg.unsteady.checkpoint_every;
  cp.restart = restart ? &*restart : nullptr;
  cp.common = [&](checkpoint& ck, const std::string& phase) {
    ck.put("case.key", key);
    ck.put("run.steady", checkpoint::reals{double(steady_iterations), drop, res_start, cl_alpha});
    ck.put("run.c0", coefficient_values(c0));
    if (method == coupling_method::all && phase == "fixed") save_flow_state(ck, solver, "cruise");  // direct's start
    if (method == coupling_method::all && phase == "direct") {
      ck.put("history.fixed", history_values(fixed));
      ck.put("subiter.fixed", fixed.sub.values());
    }
  };
  const bool skip_fixed = restart && restart->get_text("run.phase") == "direct";
  if (skip_fixed && need_fixed) {  // `all`, restarted in its direct run: the fixed run is done
    const auto rows = std::size_t(cfg.unsteady.steps) + 1;
    if (restart->get_reals("history.fixed").size() != rows * history_columns)
      throw input_error(restart->file(), "", "the checkpoint's fixed run has another step count than " +
                                                 cfg.where("unsteady.steps") + " = " +
                                                 std::to_string(cfg.unsteady.steps) +
                                                 " (method \"all\" restarts keep the steps of the first run)");
    fixed = history_from(*restart, "history.fixed", rows, false);
    fixed.sub = subiteration_log::from(*restart, "subiter.fixed", rows - 1, cfg.unsteady.subiterations);
  } else if (need_fixed) {
    fixed = flow_history<Dim>(solver, cfg, gust, ref, c0, nullptr, "fixed", log, opt.out_dir, cp, progress);
  }
  if (modal)
    direct = flow_history<Dim, direct_rigid_elastic_coupling<Dim>>(solver, cfg, gust, ref, c0, &plane, "direct", log,
                                                                   opt.out_dir, cp, progress);
  else if (method == coupling_method::direct || method == coupling_method::all)
    direct = flow_history<Dim>(solver, cfg, gust, ref, c0, &plane, "direct", log, opt.out_dir, cp, progress);
  if (method == coupling_method::unsteady_model || method == coupling_method::all)
    model = unsteady_model_history(fixed, cfg, plane, c0.CL);
  if (method == coupling_method::quasi_steady || method == coupling_method::all)
    quasi = quasi_steady_history<Dim>(cfg, gust, plane, c0.CL, cl_alpha);
  const auto t2 = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(t2 - t0).count();
  const double wall_unsteady = std::chrono::duration<double>(t2 - t1).count();
  // the method whose history is history.csv
  const method_history& main = method == coupling_method::fixed            ? fixed
                               : method == coupling_method::unsteady_model ? model
                               : method == coupling_method::quasi_steady   ? quasi
                                                                           : direct;
  write_history(opt.out_dir / "history.csv", main);
  // the flow runs' Newton subiterations, step by step (issue: residual history per step)
  const method_history* flow_main = method == coupling_method::fixed ? &fixed
                                    : method == coupling_method::direct || method == coupling_method::all ? &direct
                                                                                                          : nullptr;
  if (flow_main) write_subiterations(opt.out_dir / "subiterations.csv", flow_main->sub);
  if (method == coupling_method::all) write_subiterations(opt.out_dir / "subiterations_fixed.csv", fixed.sub);
  // lag time: the shift that best aligns the quasi-steady load factor with the direct
  // (or unsteady-model) one (Sec. 4.1: t0 = 5.543 at M 2.0)
  std::optional<dynamics::lag_estimate> lag;
  if (method == coupling_method::all) {
    write_history(opt.out_dir / "history_fixed.csv", fixed);
    write_history(opt.out_dir / "history_unsteady_model.csv", model);
    write_history(opt.out_dir / "history_quasi_steady.csv", quasi);
    const dynamics::tabulated_history qs_dn(quasi.t, quasi.dn);
    const double t_end = quasi.t.back();
    lag = dynamics::estimate_lag_time(direct.t, direct.dn, [&](double t) { return t < 0.0 ? 0.0 : qs_dn(t); }, 0.0,
                                      0.5 * t_end, 0.0, t_end);
    // the study's picture: z, alpha and dn of the three methods and the shifted quasi-steady
    atomic_file f(opt.out_dir / "methods.csv");
    csv_writer csv(f.stream(), {"t", "z_direct", "z_unsteady_model", "z_quasi_steady", "z_quasi_steady_shifted",
                                "alpha_direct", "alpha_unsteady_model", "alpha_quasi_steady", "alpha_quasi_steady_shifted",
                                "dn_direct", "dn_unsteady_model", "dn_quasi_steady", "dn_quasi_steady_shifted"});
    const dynamics::tabulated_history qz(quasi.t, quasi.z), qa(quasi.t, quasi.zdot);
    for (std::size_t k = 0; k < direct.t.size(); ++k) {
      const double ts = direct.t[k] - lag->t0;
      auto sh = [&](const dynamics::tabulated_history& q) { return ts < 0.0 ? 0.0 : q(ts); };
      csv.row({direct.t[k], direct.z[k], model.z[k], quasi.z[k], sh(qz), direct.zdot[k], model.zdot[k], quasi.zdot[k],
               sh(qa), direct.dn[k], model.dn[k], quasi.dn[k], sh(qs_dn)});
    }
    f.commit();
    log << "  lag time of the quasi-steady model: t0 = " << lag->t0 << " (RMS misfit of dn " << lag->rms << ")\n";
  }
  {
    atomic_file f(opt.out_dir / "summary.json");
    json_writer j(f.stream());
    j.begin_object();
    j.field("analysis", "unsteady");
    j.field("method", std::string(name_of(coupling_method_names, method)));
    j.field("cells", double(solver.n_cells()));
    j.field("blocks", double(solver.blocks().size()));
    const auto& c = main.c.back();
    j.field("CL", c.CL);
    j.field("CD", c.CD);
    j.field("CM", c.CM);
    j.field("CN", c.CN);
    j.field("CA", c.CA);
    j.field("CL0", c0.CL);
    j.field("CL_peak", main.peak_cl());
    j.field("dn_peak", main.peak_dn());
    j.field("mass_kg", plane.mass_kg);
    j.field("rho_inf", plane.rho_inf);
    j.field("V_inf", plane.V_inf);
    j.field("C1", plane.C1);
    j.field("C2", plane.C2);
    if (pitch) {
      j.field("pitch_inertia_kg_m2", plane.pitch_inertia_kg_m2);
      j.field("C3", rigid_section_parameters::pitch_constant(plane));
      double peak = 0.0;
      for (double x : main.theta) peak = std::max(peak, std::fabs(x));
      j.field("theta_peak", peak);
    }
    if (main.n_elastic > 0) {
      j.field("elastic_modes", double(main.n_elastic));
      for (std::size_t i = 0; i < main.n_elastic; ++i) {
        double peak = 0.0;
        for (std::size_t k = 0; k < main.t.size(); ++k) peak = std::max(peak, std::fabs(main.q[k * main.n_elastic + i]));
        j.field("q" + std::to_string(i + 1 + (pitch ? 2 : 1)) + "_peak", peak);
      }
    }
    if (method == coupling_method::quasi_steady) j.field("CLalpha", cl_alpha);
    if (method == coupling_method::all) {
      j.field("CLalpha", cl_alpha);
      j.field("dn_peak_direct", direct.peak_dn());
      j.field("dn_peak_unsteady_model", model.peak_dn());
      j.field("dn_peak_quasi_steady", quasi.peak_dn());
      j.field("lag_time_t0", lag->t0);
    }
    j.field("residual_drop", drop);
    if (flow_main && flow_main->sub.steps() > 0) {
      // the least converged physical step of the flow run (log10 of first / last subiteration)
      const auto [d, n] = flow_main->sub.worst_drop();
      j.field("subiteration_drop_min", d);
      j.field("subiteration_drop_min_step", double(n));
    }
    j.field("steady_iterations", double(steady_iterations));
    j.field("iterations", double(cfg.unsteady.steps));
    j.field("wall_s", wall);
    j.field("threads", double(max_threads()));
    // per physical step this process took (a restart times only its own steps)
    j.field("us_per_cell_subiteration",
            cp.steps_run ? 1e6 * wall_unsteady /
                               (double(solver.n_cells()) * cp.steps_run * cfg.unsteady.subiterations)
                         : 0.0);
    j.end_object();
    j.complete();
    f.stream() << "\n";
    f.commit();
  }
  log << name_of(coupling_method_names, method) << ": CL " << main.c.back().CL << " at t = " << main.t.back()
      << " (cruise " << c0.CL << ", peak " << main.peak_cl() << "), peak dn " << main.peak_dn() << ", " << wall << " s\n";
  // the paper's Fig. 3: normal and axial force and pitching moment of a flow run
  // (history.csv: the direct run's for `all`); the model methods solve no flow
  if (flow_main) {
    const std::vector<plot_panel> forces = {{{"CN"}, "C_N"}, {{"CA"}, "C_A"}, {{"CM"}, "C_M"}};
    plot_history(opt.out_dir / "history.csv", opt.out_dir / "forces.png", forces, log);
  }
  std::vector<plot_panel> panels;
  if (method == coupling_method::all) {
    panels = {{{"z_direct", "z_unsteady_model", "z_quasi_steady", "z_quasi_steady_shifted"}, "z / c"},
              {{"alpha_direct", "alpha_unsteady_model", "alpha_quasi_steady", "alpha_quasi_steady_shifted"}, "alpha (rad)"},
              {{"dn_direct", "dn_unsteady_model", "dn_quasi_steady", "dn_quasi_steady_shifted"}, "Delta n"}};
    plot_history(opt.out_dir / "methods.csv", opt.out_dir / "history.png", panels, log);
    return exit_ok;
  }
  panels.push_back({{"w_gust"}, "w / V_inf"});
  if (method != coupling_method::fixed) {
    panels.push_back({{"z"}, "z / c"});
    panels.push_back({{"alpha_motion"}, "alpha (rad)"});
    if (pitch) panels.push_back({{"q2"}, "theta (rad)"});
    if (main.n_elastic > 0) {
      std::vector<std::string> qs;
      for (std::size_t i = 0; i < main.n_elastic; ++i) qs.push_back("q" + std::to_string(i + 1 + (pitch ? 2 : 1)));
      panels.push_back({qs, "elastic q / c"});
    }
    panels.push_back({{"dn"}, "Delta n"});
  }
  panels.push_back({{"CL"}, "C_L"});
  if (method == coupling_method::fixed) {
    panels.push_back({{"CD"}, "C_D"});
    panels.push_back({{"CM"}, "C_M"});
  }
  plot_history(opt.out_dir / "history.csv", opt.out_dir / "history.png", panels, log);
  return exit_ok;
}

/// \brief Run the unsteady case `cfg`; returns the exit status.
inline int run_unsteady(const case_config& cfg, const run_options& opt, std::ostream& log) {
  auto g = load_case_grid(cfg);
  if (auto* g2 = std::get_if<generated_grid<2>>(&g)) return unsteady_run<2>(cfg, std::move(*g2), opt, log);
  return unsteady_run<3>(cfg, std::move(std::get<generated_grid<3>>(g)), opt, log);
}

}  // namespace squall::program
