#pragma once
/// \file
/// \brief The program's part of an unsteady run's checkpoint (`checkpoint.bin` in the
/// output folder, every [unsteady] checkpoint_every steps): the case key a restart is
/// checked against, the steady start's results, the phase (which flow run: "fixed" or
/// "direct"; `all` runs both), and the histories so far, besides the library's flow
/// and coupling state (squall/coupling/checkpoint_state.hpp).
///
/// The case key lists, one `table.key = value` line each, every input that changes the
/// numbers of the history: grid sizes, a CRC-32 of the node coordinates and of the
/// boundary patches, reference values, flow, numerics (the steady start's too), dt,
/// subiterations, phi, the gust and the dynamics. Not in it: `steps` (a restart may
/// run further than the first run meant to) and `checkpoint_every`. Reals are written
/// in the shortest form that reads back exactly, so equal keys mean equal inputs.

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "case_checks.hpp"
#include "case_config.hpp"
#include "squall/coupling/checkpoint_state.hpp"
#include "squall/io/checkpoint.hpp"

namespace squall::program {

namespace detail {
inline std::string exact(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
inline std::string exact(const std::optional<double>& v) { return v ? exact(*v) : std::string("none"); }
inline std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}
}  // namespace detail

/// \brief The case key of `cfg` on the solver's (undisplaced) grid.
template <int Dim>
std::string case_key(const case_config& cfg, const std::vector<block<Dim>>& blocks, const std::vector<bc_patch>& patches) {
  using detail::exact;
  std::ostringstream k;
  k << "grid.dim = " << Dim << "\n";
  k << "grid.blocks =";
  std::string nodes;
  for (const auto& B : blocks) {
    k << " " << B.n(0) << "x" << B.n(1);
    if (Dim == 3) k << "x" << B.n(2);
    const int nk = Dim == 3 ? B.n(2) : 0;
    for (int kk = 0; kk <= nk; ++kk)
      for (int j = 0; j <= B.n(1); ++j)
        for (int i = 0; i <= B.n(0); ++i) {
          const auto x = B.node(i, j, kk);
          for (int c = 0; c < Dim; ++c) squall::detail::put_u64(nodes, std::bit_cast<std::uint64_t>(double(x[c])));
        }
  }
  k << " cells\n";
  k << "grid.nodes = crc32 " << detail::hex32(crc32(nodes)) << "\n";
  std::string bc;
  for (const auto& p : patches)
    bc += std::to_string(p.block) + " " + std::to_string(p.face.dir) + " " + std::to_string(p.face.side) + " " +
          std::to_string(p.cells[0][0]) + " " + std::to_string(p.cells[0][1]) + " " + std::to_string(p.cells[1][0]) +
          " " + std::to_string(p.cells[1][1]) + " " + std::to_string(int(p.type)) + ";";
  k << "grid.boundaries = crc32 " << detail::hex32(crc32(bc)) << "\n";
  k << "grid.meters_per_unit = " << exact(cfg.grid.meters_per_unit) << "\n";
  k << "reference.length = " << exact(cfg.reference.length) << "\n";
  k << "reference.area = " << exact(reference_area(cfg, Dim)) << "\n";
  k << "reference.moment_center = " << exact(cfg.reference.moment_center[0]) << " "
    << exact(cfg.reference.moment_center[1]) << " " << exact(cfg.reference.moment_center[2]) << "\n";
  k << "flow.mach = " << exact(cfg.flow.mach) << "\n";
  k << "flow.alpha_deg = " << exact(cfg.flow.alpha_deg) << "\n";
  k << "flow.model = " << name_of(flow_model_names, cfg.flow.model) << "\n";
  k << "flow.viscous_terms = " << name_of(viscous_terms_names, cfg.flow.viscous_terms) << "\n";
  k << "flow.reynolds = " << exact(cfg.flow.reynolds) << "\n";
  k << "flow.altitude_m = " << exact(cfg.flow.altitude_m) << "\n";
  k << "numerics.flux = " << name_of(flux_kind_names, cfg.numerics.flux) << "\n";
  if (cfg.numerics.low_mach_fix) k << "numerics.low_mach_fix = true\n";  // absent when off: older checkpoints match
  k << "numerics.order = " << cfg.numerics.order << "\n";
  k << "numerics.limiter = " << name_of(limiter_kind_names, cfg.numerics.limiter) << "\n";
  k << "numerics.cfl = " << exact(cfg.numerics.cfl) << "\n";
  k << "numerics.iterations = " << cfg.numerics.iterations << "\n";
  k << "numerics.residual_drop = " << exact(cfg.numerics.residual_drop) << "\n";
  k << "unsteady.dt = " << exact(cfg.unsteady.dt) << "\n";
  k << "unsteady.subiterations = " << cfg.unsteady.subiterations << "\n";
  k << "unsteady.phi = " << exact(cfg.unsteady.phi) << "\n";
  k << "gust.type = " << name_of(gust_kind_names, cfg.gust.type) << "\n";
  if (cfg.gust.type != gust_kind::none) {
    k << "gust.amplitude = " << exact(gust_amplitude(cfg)) << " (w0 / V_inf)\n";
    k << "gust.reduced_frequency = " << exact(cfg.gust.reduced_frequency) << "\n";
    k << "gust.gradient_lengths = " << exact(cfg.gust.gradient_lengths) << "\n";
    k << "gust.front_x = " << exact(gust_front_x(cfg)) << "\n";
    if (cfg.gust.direction_deg != 0.0) k << "gust.direction_deg = " << exact(cfg.gust.direction_deg) << "\n";
    if (cfg.gust.type == gust_kind::design) k << "gust.gradient = " << exact(case_design_gust(cfg).gradient) << "\n";
    if (cfg.gust.type == gust_kind::tabulated)
      k << "gust.file = " << cfg.gust.file.string() << (cfg.gust.hold_outside ? " (hold)" : " (zero)") << "\n";
  }
  k << "dynamics.method = " << name_of(coupling_method_names, cfg.dynamics.method) << "\n";
  k << "dynamics.dof = " << name_of(dof_kind_names, cfg.dynamics.dof) << "\n";
  if (cfg.dynamics.dof == dof_kind::plunge_pitch) {
    k << "dynamics.pitch_inertia_kg_m2 = " << exact(cfg.dynamics.pitch_inertia_kg_m2) << "\n";
    k << "dynamics.pitch_radius_of_gyration_m = " << exact(cfg.dynamics.pitch_radius_of_gyration_m) << "\n";
    k << "dynamics.pitch_frequency_hz = " << exact(cfg.dynamics.pitch_frequency_hz) << "\n";
    k << "dynamics.pitch_damping = " << exact(cfg.dynamics.pitch_damping) << "\n";
  }
  k << "dynamics.mass_kg = " << exact(cfg.dynamics.mass_kg) << "\n";
  k << "dynamics.trim_cl = "
    << (cfg.dynamics.mass_kg ? std::string("unused")
        : cfg.given("dynamics.trim_cl") ? exact(cfg.dynamics.trim_cl)
                                        : std::string("the computed cruise CL"))
    << "\n";
  k << "dynamics.cl_alpha = " << exact(cfg.dynamics.cl_alpha) << "\n";
  return k.str();
}

/// \brief Refuse (input_error naming the checkpoint, exit 2) a checkpoint whose case key
/// differs from `key`, listing each differing line as checkpoint value vs case value.
inline void check_case_key(const checkpoint& ck, const std::string& key, const std::string& case_source) {
  const std::string& theirs = ck.get_text("case.key");
  if (theirs == key) return;
  auto lines = [](const std::string& s) {
    std::vector<std::pair<std::string, std::string>> v;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) {
      const auto eq = l.find(" = ");
      if (eq != std::string::npos) v.emplace_back(l.substr(0, eq), l.substr(eq + 3));
    }
    return v;
  };
  const auto a = lines(theirs), b = lines(key);
  std::string diff;
  for (const auto& [name, value] : b) {
    std::string old = "absent";
    for (const auto& [n2, v2] : a)
      if (n2 == name) old = v2;
    if (old != value) diff += "; " + case_config::label(name) + " is " + old + " in the checkpoint, " + value + " here";
  }
  if (diff.empty()) diff = "; the case keys differ";
  throw input_error(ck.file(), "",
                    "the checkpoint was written for another case than " + case_source + ":" + diff.substr(1) +
                        " (restart with the case the checkpoint came from, or run afresh without --restart)");
}

}  // namespace squall::program
