#pragma once
/// \file
/// \brief The summary `squall check` prints: every key with its value, defaults marked.

#include <cstdio>
#include <ostream>
#include <string>

#include "case_checks.hpp"
#include "case_config.hpp"

namespace squall::program {

namespace detail {
inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
inline std::string str(std::string_view s) {
  std::string r(1, '"');
  r += s;
  r += '"';
  return r;
}
}  // namespace detail

/// \brief Print the case's effective settings, one key a line, `# default` on the
/// keys the case file did not write.
inline void print_case_summary(const case_config& cfg, std::ostream& os) {
  using detail::num;
  using detail::str;
  std::string table;
  auto head = [&](const char* t) {
    table = t;
    os << "[" << t << "]\n";
  };
  auto line = [&](const char* key, const std::string& value, const std::string& note = {}) {
    os << "  " << key << " = " << value;
    if (!cfg.given(table + "." + key)) os << "  # default" << (note.empty() ? "" : ": ") << note;
    else if (!note.empty()) os << "  # " << note;
    os << "\n";
  };
  os << "case " << cfg.source << "\n";
  head("grid");
  line("file", str(cfg.grid.file.string()));
  line("meters_per_unit", num(cfg.grid.meters_per_unit));
  os << "[[boundary]] " << cfg.boundaries.size() << " patch" << (cfg.boundaries.size() == 1 ? "" : "es")
     << (cfg.boundaries.empty() ? " (faces must all be 1-to-1 interfaces)" : "") << "\n";
  for (std::size_t q = 0; q < cfg.boundaries.size(); ++q) {
    const auto& p = cfg.boundaries[q];
    const auto& o = cfg.boundary_origins[q];
    os << "  line " << o.line << ": block " << p.block + 1 << " " << face_name(p.face) << " "
       << bc_type_name(p.type);
    if (o.n_ranges == 0) os << ", whole face";
    static const char* dir_name[3] = {"i", "j", "k"};
    const auto dirs = tangential_dirs(p.face.dir);
    for (int a = 0; a < o.n_ranges; ++a)
      os << ", " << dir_name[dirs[std::size_t(a)]] << " points " << p.cells[std::size_t(a)][0] + 1 << ".."
         << p.cells[std::size_t(a)][1] + 2;
    os << "\n";
  }
  head("reference");
  line("length", num(cfg.reference.length));
  line("area", cfg.reference.area ? num(*cfg.reference.area) : std::string("(length in 2D, 1 in 3D)"));
  const auto& mc = cfg.reference.moment_center;
  line("moment_center", "[" + num(mc[0]) + ", " + num(mc[1]) + ", " + num(mc[2]) + "]");
  head("flow");
  line("mach", num(cfg.flow.mach));
  line("alpha_deg", num(cfg.flow.alpha_deg));
  line("model", str(name_of(flow_model_names, cfg.flow.model)));
  line("altitude_m", num(cfg.flow.altitude_m));
  line("reynolds", num(reynolds_number(cfg)), cfg.flow.reynolds ? "" : "from the ISA at altitude_m");
  os << "  # V_inf = " << num(freestream_speed_mps(cfg)) << " m/s at the ISA altitude\n";
  head("numerics");
  line("flux", str(name_of(flux_kind_names, cfg.numerics.flux)));
  line("low_mach_fix", cfg.numerics.low_mach_fix ? "true" : "false");
  line("order", std::to_string(cfg.numerics.order));
  line("limiter", str(name_of(limiter_kind_names, cfg.numerics.limiter)));
  line("cfl", num(cfg.numerics.cfl));
  line("iterations", std::to_string(cfg.numerics.iterations));
  line("residual_drop", num(cfg.numerics.residual_drop));
  line("steady_method", str(name_of(steady_method_names, cfg.numerics.steady_method)));
  if (cfg.numerics.steady_method == squall::steady_method::newton_krylov) {
    const auto& nk = cfg.numerics.newton;
    line("newton_start", std::to_string(nk.lusgs_iterations));
    line("krylov_dim", std::to_string(nk.krylov_dim));
    line("krylov_cycles", std::to_string(nk.max_cycles));
    line("linear_tol", num(nk.linear_tol));
    line("cfl_max", num(nk.cfl_max));
    line("nk_preconditioner", str(name_of(nk_preconditioner_names, nk.preconditioner)));
    if (nk.preconditioner != squall::newton_preconditioner::lusgs) line("nk_sweeps", std::to_string(nk.preconditioner_sweeps));
  }
  head("unsteady");
  line("dt", num(cfg.unsteady.dt));
  line("steps", std::to_string(cfg.unsteady.steps));
  line("subiterations", std::to_string(cfg.unsteady.subiterations));
  line("phi", num(cfg.unsteady.phi));
  head("gust");
  line("type", str(name_of(gust_kind_names, cfg.gust.type)));
  if (cfg.gust.amplitude_mps)
    line("amplitude_mps", num(*cfg.gust.amplitude_mps), "w0 / V_inf = " + num(gust_amplitude(cfg)));
  else if (cfg.gust.amplitude_fps)
    line("amplitude_fps", num(*cfg.gust.amplitude_fps), "w0 / V_inf = " + num(gust_amplitude(cfg)));
  else if (cfg.gust.type != gust_kind::design)
    line("amplitude", num(cfg.gust.amplitude));
  line("reduced_frequency", num(cfg.gust.reduced_frequency));
  line("gradient_lengths", num(cfg.gust.gradient_lengths));
  if (cfg.gust.type == gust_kind::design) {
    const auto d = case_design_gust(cfg);
    line("gradient_ft", num(*cfg.gust.gradient_ft), "W0 / V_inf = " + num(d.amplitude) + ", H = " + num(d.gradient) + " reference lengths");
    line("z_mo_m", num(*cfg.gust.z_mo_m));
    line("mlw_over_mtow", num(*cfg.gust.mlw_over_mtow));
    line("mzfw_over_mtow", num(*cfg.gust.mzfw_over_mtow));
    line("speed_factor", num(cfg.gust.speed_factor));
  }
  if (cfg.gust.type == gust_kind::tabulated) {
    line("file", str(cfg.gust.file.string()));
    line("outside", str(cfg.gust.hold_outside ? "hold" : "zero"));
  }
  line("front_x", num(gust_front_x(cfg)), cfg.gust.front_x ? "" : "the moment centre");
  head("dynamics");
  line("method", str(name_of(coupling_method_names, cfg.dynamics.method)));
  line("dof", str(name_of(dof_kind_names, cfg.dynamics.dof)));
  if (cfg.dynamics.mass_kg)
    line("mass_kg", num(*cfg.dynamics.mass_kg));
  else
    // not given, Eq. 11 takes the steady start's CL0 (run_unsteady.hpp), not the struct's 0.108
    line("trim_cl", cfg.given("dynamics.trim_cl") ? num(cfg.dynamics.trim_cl) : std::string("(computed CL0)"));
  line("cl_alpha", cfg.dynamics.cl_alpha ? num(*cfg.dynamics.cl_alpha) : std::string("(computed)"));
  if (!cfg.dynamics.modes.empty()) line("modes", str(cfg.dynamics.modes.string()));
  std::string damping;
  for (const double d : cfg.dynamics.damping) damping += (damping.empty() ? "" : ", ") + num(d);
  line("damping", cfg.dynamics.damping.size() == 1 ? damping : "[" + damping + "]");
  head("run");
  line("analysis", str(name_of(analysis_kind_names, cfg.run.analysis)));
  auto list = [](const auto& v) {
    std::string s;
    for (const auto x : v) s += (s.empty() ? "" : ", ") + num(double(x));
    return "[" + s + "]";
  };
  if (cfg.run.analysis == analysis_kind::alpha_sweep) {
    head("sweep");
    line("alpha_deg", list(cfg.sweep.alpha_deg));
  }
  if (!cfg.output.snapshot_steps.empty() || cfg.output.snapshot_every > 0) {
    head("output");
    if (!cfg.output.snapshot_steps.empty()) line("snapshot_steps", list(cfg.output.snapshot_steps));
    if (cfg.output.snapshot_every > 0) line("snapshot_every", num(cfg.output.snapshot_every));
  }
}

}  // namespace squall::program
