#pragma once
/// \file
/// \brief Everything a case file (design.md, "The case file") can say, with the defaults
/// of design.md. Parsing lives in case_parser.hpp; this header needs no TOML library.

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "squall/flux/muscl.hpp"
#include "squall/flux/numerical_flux.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/newton_krylov.hpp"

namespace squall::program {

/// \brief A case-file name for an enumerator: the table the parser and the summary share.
template <class E, std::size_t N>
using name_table = std::array<std::pair<std::string_view, E>, N>;

/// \brief The enumerator named `s` in `table`, empty when there is none.
template <class E, std::size_t N>
std::optional<E> lookup_name(const name_table<E, N>& table, std::string_view s) {
  for (const auto& [name, e] : table)
    if (name == s) return e;
  return std::nullopt;
}

/// \brief The case-file name of `e` ("?" if the table lacks it).
template <class E, std::size_t N>
std::string_view name_of(const name_table<E, N>& table, E e) {
  for (const auto& [name, v] : table)
    if (v == e) return name;
  return "?";
}

/// \brief [flow] model.
enum class flow_model { euler, laminar, turbulent };
inline constexpr name_table<flow_model, 3> flow_model_names{{
    {"euler", flow_model::euler}, {"laminar", flow_model::laminar}, {"turbulent", flow_model::turbulent}}};

/// \brief [flow] viscous_terms: the paper's thin-layer terms or the full Navier-Stokes ones.
enum class viscous_terms_kind { thin_layer, full };
inline constexpr name_table<viscous_terms_kind, 2> viscous_terms_names{
    {{"thin-layer", viscous_terms_kind::thin_layer}, {"full", viscous_terms_kind::full}}};

/// \brief [numerics] flux.
/// The library's flux and limiter enums, under the program's names.
using flux_kind = squall::flux_type;
inline constexpr name_table<flux_kind, 3> flux_kind_names{{
    {"roe", flux_kind::roe}, {"hllew", flux_kind::hllew}, {"modified-hllew", flux_kind::modified_hllew}}};

/// \brief [numerics] limiter.
using limiter_kind = squall::limiter_type;
inline constexpr name_table<limiter_kind, 3> limiter_kind_names{{
    {"none", limiter_kind::none}, {"minmod", limiter_kind::minmod}, {"van-albada", limiter_kind::van_albada}}};

/// \brief [numerics] steady_method (solver/newton_krylov.hpp).
inline constexpr name_table<squall::steady_method, 2> steady_method_names{
    {{"lusgs", squall::steady_method::lusgs}, {"newton-krylov", squall::steady_method::newton_krylov}}};

/// \brief [numerics] nk_preconditioner (solver/newton_krylov.hpp, solver/roe_jacobian.hpp).
inline constexpr name_table<squall::newton_preconditioner, 3> nk_preconditioner_names{
    {{"lusgs", squall::newton_preconditioner::lusgs},
     {"roe-ilu", squall::newton_preconditioner::roe_ilu},
     {"roe-sgs", squall::newton_preconditioner::roe_sgs}}};

/// \brief [gust] type.
enum class gust_kind { harmonic, one_minus_cosine, sharp_edged, design, tabulated, none };
inline constexpr name_table<gust_kind, 6> gust_kind_names{{{"harmonic", gust_kind::harmonic},
                                                            {"one-minus-cosine", gust_kind::one_minus_cosine},
                                                            {"sharp-edged", gust_kind::sharp_edged},
                                                            {"design", gust_kind::design},
                                                            {"tabulated", gust_kind::tabulated},
                                                            {"none", gust_kind::none}}};

/// \brief [dynamics] method: how flow and structure are coupled (the paper's three
/// methods, plus `fixed` for a rigidly held airplane).
/// `all` (an addition to design.md's list) runs the paper's study: fixed, direct,
/// unsteady model and quasi-steady model on one case, with the lag time t0.
enum class coupling_method { fixed, direct, unsteady_model, quasi_steady, all };
inline constexpr name_table<coupling_method, 5> coupling_method_names{{{"fixed", coupling_method::fixed},
                                                                        {"direct", coupling_method::direct},
                                                                        {"unsteady-model", coupling_method::unsteady_model},
                                                                        {"quasi-steady", coupling_method::quasi_steady},
                                                                        {"all", coupling_method::all}}};

/// \brief [dynamics] dof.
enum class dof_kind { plunge, plunge_pitch, modal };
inline constexpr name_table<dof_kind, 3> dof_kind_names{{
    {"plunge", dof_kind::plunge}, {"plunge-pitch", dof_kind::plunge_pitch}, {"modal", dof_kind::modal}}};

/// \brief [run] analysis. `alpha-sweep` (an addition to design.md's two) runs one steady
/// solution per angle of [sweep] alpha_deg: the paper's steady study at M 2.0.
enum class analysis_kind { steady, unsteady, alpha_sweep };
inline constexpr name_table<analysis_kind, 3> analysis_kind_names{{{"steady", analysis_kind::steady},
                                                                    {"unsteady", analysis_kind::unsteady},
                                                                    {"alpha-sweep", analysis_kind::alpha_sweep}}};

/// \brief The face named as in the case file (imin imax jmin jmax kmin kmax).
inline std::optional<block_face> parse_face_name(std::string_view s) {
  static constexpr std::array<std::string_view, 6> names{"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  for (int n = 0; n < 6; ++n)
    if (names[std::size_t(n)] == s) return block_face{n / 2, n % 2};
  return std::nullopt;
}

/// \brief [grid].
struct grid_config {
  std::filesystem::path file;   ///< resolved against the case file's folder
  std::string generator;        ///< "KIND key=value ..." (squall grid), exclusive with file
  double meters_per_unit = 1.0;
};

/// \brief Where a [[boundary]] patch came from, for later error messages.
struct boundary_origin {
  int line = 0;      ///< line of its [[boundary]] header
  int n_ranges = 0;  ///< ranges given (0: whole face; must be Dim - 1 otherwise)
};

/// \brief [reference].
struct reference_config {
  double length = 1.0;                                  ///< grid units
  std::optional<double> area;                           ///< grid units^2; see reference_area()
  std::array<double, 3> moment_center{0.25, 0.0, 0.0};  ///< grid units (2D: z ignored)
};

/// \brief [flow].
struct flow_config {
  double mach = 2.0;
  double alpha_deg = 2.0;
  flow_model model = flow_model::euler;
  viscous_terms_kind viscous_terms = viscous_terms_kind::thin_layer;  ///< laminar / turbulent runs
  std::optional<double> reynolds;  ///< per reference length; absent: from altitude (ISA)
  double altitude_m = 8000.0;
};

/// \brief [numerics].
struct numerics_config {
  flux_kind flux = flux_kind::modified_hllew;
  bool low_mach_fix = false;  ///< Rieper's low-Mach fix of the upwind dissipation (roe.hpp)
  int order = 3;  ///< 1, 2 or 3 (MUSCL kappa = 1/3)
  limiter_kind limiter = limiter_kind::van_albada;
  double cfl = 10.0;
  int iterations = 2000;
  double residual_drop = 8.0;  ///< orders of magnitude
  squall::steady_method steady_method = squall::steady_method::lusgs;
  /// newton_start, krylov_dim, krylov_cycles, linear_tol, cfl_max, nk_preconditioner, nk_sweeps
  squall::newton_krylov_settings newton{};
};

/// \brief [unsteady].
struct unsteady_config {
  double dt = 0.05;  ///< reference time units c / V_inf
  int steps = 1000;
  int subiterations = 3;
  double phi = 0.5;  ///< 0.5: three-point backward (Eq. 2)
  int checkpoint_every = 50;  ///< steps between checkpoint.bin writes; 0: none
};

/// \brief [gust].
struct gust_config {
  gust_kind type = gust_kind::harmonic;
  double amplitude = 1.0 / 30.0;        ///< w0 / V_inf (ignored when amplitude_mps is set)
  std::optional<double> amplitude_mps;  ///< dimensional w0, exclusive with amplitude
  std::optional<double> amplitude_fps;  ///< the same in ft/s (exclusive with both)
  double reduced_frequency = 0.314;     ///< k = omega c / V_inf
  double gradient_lengths = 12.5;       ///< one-minus-cosine H, reference lengths
  std::optional<double> front_x;        ///< grid units at t = 0; absent: moment centre x
  /// roll of the gust velocity about the flight path from the vertical (up), towards +y:
  /// 0 up (default), 180 down, 90 lateral; 2D grids take 0 or 180 only
  double direction_deg = 0.0;
  // type = "design": the tuned discrete gust of 14 CFR 25.341(a), a 1-cos of gradient H
  // and U_ds = U_ref(altitude) F_g (H / 350 ft)^(1/6) (EAS), see gust/profiles.hpp
  std::optional<double> gradient_ft;     ///< H, 30 .. 350 ft
  std::optional<double> z_mo_m;          ///< maximum operating altitude Z_mo (m)
  std::optional<double> mlw_over_mtow;   ///< R1 = MLW / MTOW
  std::optional<double> mzfw_over_mtow;  ///< R2 = MZFW / MTOW
  double speed_factor = 1.0;             ///< 1 between V_B and V_C, 0.5 at V_D
  // type = "tabulated": w(s) from a CSV file (header, then s,w per line: s in reference
  // lengths behind the front, w in V_inf)
  std::filesystem::path file;
  bool hold_outside = false;             ///< outside = "hold": keep the end values (default "zero")
};

/// \brief [dynamics.plate]: the built-in elastic plate model of the wing (the paper's
/// assumption 4; dynamics/plate_modes.hpp), for dof = "modal" without a modes file.
/// Planform in grid units, clamped along its root chord at y = 0.
struct plate_config {
  double root_chord = 0.0, tip_chord = 0.0, semispan = 0.0;  ///< grid units (required)
  double le_sweep_deg = 0.0;                                  ///< leading-edge sweep
  double root_le_x = 0.0;                                     ///< x of the root leading edge, grid units
  std::optional<double> thickness_m;      ///< uniform plate thickness, exclusive with thickness_ratio
  std::optional<double> thickness_ratio;  ///< t/c with the NACA 4-digit thickness distribution
  double youngs_modulus_pa = 0.0;         ///< required
  double poisson = 0.3;
  double density_kg_m3 = 0.0;  ///< required
  int modes = 4;               ///< elastic modes kept (lowest first)
};

/// \brief [dynamics].
struct dynamics_config {
  coupling_method method = coupling_method::direct;
  dof_kind dof = dof_kind::plunge;
  double trim_cl = 0.108;          ///< mass from Eq. 11 (ignored when mass_kg is set)
  std::optional<double> mass_kg;   ///< exclusive with trim_cl
  std::optional<double> cl_alpha;  ///< per rad, quasi-steady only; absent: computed
  std::filesystem::path modes;     ///< modal only; resolved against the case folder
  std::vector<double> damping{0.0};  ///< one value for all modes, or one per mode
  // plunge-pitch: the pitching inertia about the moment centre (also the elastic axis)
  std::optional<double> pitch_inertia_kg_m2;         ///< I_yy, exclusive with the radius
  std::optional<double> pitch_radius_of_gyration_m;  ///< I_yy = mass r^2
  double pitch_frequency_hz = 0.0;                   ///< pitch spring (0: free rigid pitch)
  double pitch_damping = 0.0;                        ///< damping ratio of the pitch spring
  // modal: the rigid modes alongside the elastic ones, and the grid deformation
  bool modal_pitch = false;          ///< rigid_modes = "plunge-pitch" (default "plunge")
  double deformation_radius = 1.0;   ///< reference lengths from the wall where the grid deforms
  std::optional<plate_config> plate;  ///< [dynamics.plate]: the built-in plate model
};

/// \brief [run].
struct run_config {
  analysis_kind analysis = analysis_kind::steady;
};

/// \brief [output]: flow snapshots of an unsteady run (VTK for ParaView) after chosen
/// physical steps, beyond the final state every run writes.
struct output_config {
  std::vector<int> snapshot_steps;  ///< physical steps (1-based), increasing, no repeats
  int snapshot_every = 0;           ///< also after every N-th step; 0: none

  /// \brief Whether a snapshot is written after physical step `n`.
  bool snapshot_at(int n) const {
    return (snapshot_every > 0 && n % snapshot_every == 0) ||
           std::binary_search(snapshot_steps.begin(), snapshot_steps.end(), n);
  }
};

/// \brief [sweep]: the angles of attack of `analysis = "alpha-sweep"`.
struct sweep_config {
  std::vector<double> alpha_deg;  ///< in the order given; at least two distinct angles
};

/// \brief A whole case: every key of design.md with its default, plus where each key
/// was written so later checks (grid, modes) can point at the line.
struct case_config {
  grid_config grid;
  std::vector<bc_patch> boundaries;           ///< 0-based blocks and cell ranges
  std::vector<boundary_origin> boundary_origins;  ///< parallel to boundaries
  reference_config reference;
  flow_config flow;
  numerics_config numerics;
  unsteady_config unsteady;
  gust_config gust;
  dynamics_config dynamics;
  run_config run;
  output_config output;
  sweep_config sweep;

  std::string source;                ///< case file as given, or "builtin:NAME"
  std::filesystem::path folder;      ///< folder relative paths were resolved against
  std::string text;                  ///< the TOML text as read (to copy into outputs)
  std::map<std::string, int> key_lines;  ///< "flow.mach" -> line, for keys written
  std::vector<std::string> warnings;     ///< keys given but unused by this case

  /// \brief Whether `dotted` ("table.key") was written in the case file.
  bool given(const std::string& dotted) const { return key_lines.count(dotted) != 0; }

  /// \brief Line of key `dotted`, 0 when it was not written.
  int line_of(const std::string& dotted) const {
    const auto it = key_lines.find(dotted);
    return it == key_lines.end() ? 0 : it->second;
  }

  /// \brief "[flow] mach" for "flow.mach".
  static std::string label(const std::string& dotted) {
    const auto dot = dotted.find('.');
    std::string r(1, '[');
    r.append(dotted, 0, dot).append("] ").append(dotted, dot + 1);
    return r;
  }

  /// \brief "case.toml:12: [flow] mach" for a key (file alone when it was not written),
  /// the prefix of a message about that key. To throw: case_error(source,
  /// line_of(key), label(key) + ...).
  std::string where(const std::string& dotted) const {
    const int line = line_of(dotted);
    return source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + label(dotted);
  }

  /// \brief "[[boundary]] block 1 face jmin" for patch `n` (0-based).
  std::string boundary_label(std::size_t n) const {
    const auto& p = boundaries.at(n);
    return "[[boundary]] block " + std::to_string(p.block + 1) + " face " + face_name(p.face);
  }

  /// \brief "case.toml:30: [[boundary]] block 1 face jmin" for patch `n` (0-based).
  std::string where_boundary(std::size_t n) const {
    return source + ":" + std::to_string(boundary_origins.at(n).line) + ": " + boundary_label(n);
  }
};

}  // namespace squall::program
