#pragma once
/// \file
/// \brief The built-in cases `squall run builtin:NAME` runs and `squall list` prints: a
/// registry of embedded TOML texts, the paper's studies on the SST-like wing-body first
/// (their common tables from one place, detail::sst_cruise), then 2D stand-ins and the
/// verification cases.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace squall::program {

/// \brief One embedded case.
struct builtin_case {
  std::string name;         ///< as in `builtin:NAME`
  std::string description;  ///< one line, shown by `squall list`
  std::string toml;         ///< the case file text; relative paths resolve against the cwd
};

/// \brief Name of the case `squall run` runs when given none: design.md's default, the
/// paper's M 2.0 harmonic study with all three methods on the SST-like wing-body (coarse,
/// 30 blocks, 80 784 cells). airfoil-m2-harmonic is its 2D stand-in (9 s).
inline constexpr std::string_view default_builtin_case = "sst-m2-harmonic";

namespace detail {
/// \brief The steady start of the M 2.0 cases: LU-SGS to 6 orders (8 after 813 iterations,
/// README "Newton-Krylov"), within its 1500 iterations.
inline constexpr std::string_view sst_supersonic_start = "iterations = 1500\nresidual_drop = 6.0\n";

/// \brief The steady start of the M 0.9 cases: LU-SGS stalls near 2 orders on this grid
/// (README "What the stall is"), so Newton-Krylov with the roe-ilu preconditioner after
/// 200 LU-SGS iterations, to 8 orders (29 Newton steps, session 8).
inline constexpr std::string_view sst_subsonic_start =
    "iterations = 1500\nresidual_drop = 8.0\nsteady_method = \"newton-krylov\"\n";

/// \brief The [grid], [reference], [flow] and [numerics] tables every SST wing-body case
/// shares: the coarse grid (`regime` " regime=subsonic" for M 0.9's), MAC units, the half
/// model's reference area, the moment centre, alpha 2 deg at 8000 m, and the numerics, with
/// `start` the lines of the steady method (sst_supersonic_start or sst_subsonic_start).
inline std::string sst_cruise(std::string_view regime, std::string_view mach, std::string_view start) {
  return "[grid]\ngenerator = \"sst level=coarse" + std::string(regime) +
         "\"\nmeters_per_unit = 2.754\n\n"
         "[reference]\nlength = 1.0\narea = 0.66715              # S / 2 of the half model, in MAC^2\n"
         "moment_center = [2.9315, 0.0, 0.0]\n\n"
         "[flow]\nmach = " + std::string(mach) + "\nalpha_deg = 2.0\naltitude_m = 8000.0\n\n"
         "[numerics]\nflux = \"modified-hllew\"\ncfl = 50.0\n" + std::string(start);
}

/// \brief The [unsteady], [gust], [dynamics] and [run] tables of the paper's harmonic
/// studies (Secs. 4.1-4.2): w0 = V/30, k = 0.314, 300 steps of 0.1, all three methods,
/// rigid plunge; `trim` the [dynamics] line of the mass by Eq. 11 (none: from the
/// computed cruise lift).
inline std::string sst_harmonic_study(std::string_view trim) {
  return "[unsteady]\ndt = 0.1\nsteps = 300\nsubiterations = 3\nphi = 0.5\n\n"
         "[gust]\ntype = \"harmonic\"\namplitude = 0.0333333333333\nreduced_frequency = 0.314\n\n"
         "[dynamics]\nmethod = \"all\"\ndof = \"plunge\"\n" + std::string(trim) +
         "\n[run]\nanalysis = \"unsteady\"\n";
}

/// \brief The [unsteady] and [gust] tables of Sec. 4.3's gust (200 steps of 0.2; W0 =
/// 66 ft/s, H = 12.5 MAC, the front 1 MAC ahead of the nose) and the opening of
/// [dynamics] (direct coupling), which the rigid and the flexible case continue.
inline std::string sst_one_minus_cosine_gust() {
  return "[unsteady]\ndt = 0.2\nsteps = 200\nsubiterations = 3\nphi = 0.5\n\n"
         "[gust]\ntype = \"one-minus-cosine\"\namplitude_fps = 66.0\ngradient_lengths = 12.5\nfront_x = -1.0\n\n"
         "[dynamics]\nmethod = \"direct\"\n";
}
}  // namespace detail

/// \brief The registry, initialised with the embedded cases.
inline std::vector<builtin_case>& builtin_registry() {
  static std::vector<builtin_case> cases = [] {
    std::vector<builtin_case> c;
    c.push_back({"sst-m2-harmonic",
                 "the paper's Sec. 4.1 study on the SST-like wing-body (coarse, 30 blocks): M 2.0, harmonic, all three methods",
                 R"toml(# Sec. 4.1 of the seed paper: the SST wing-body cruising at M 2.0, alpha 2 deg, 8000 m,
# in a harmonic vertical perturbation w0 = V/30, k = 0.314; rigid, plunge only; mass by
# Eq. 11 with the paper's CL0 = 0.108; direct coupling, unsteady and quasi-steady models.
# The geometry is an assumption (no public lines of NEXST-1): see the README.
)toml" + detail::sst_cruise("", "2.0", detail::sst_supersonic_start) + "\n" + detail::sst_harmonic_study("trim_cl = 0.108\n")});
    c.push_back({"sst-m2-alpha-sweep",
                 "the paper's steady study on the SST-like wing-body (coarse, 30 blocks): M 2.0, alpha 0 to 3 deg, CL_alpha",
                 R"toml(# Sec. 4.1 of the seed paper, the steady part: the SST wing-body at M 2.0, 8000 m, at
# alpha 0, 1, 2 and 3 deg (the paper: CL 0.073 at 1 deg, 0.108 at 2 deg, CL_alpha about
# 2.0 per rad). Same grid and numerics as sst-m2-harmonic, whose steady start is the
# 2 deg point. The geometry is an assumption (no public lines of NEXST-1): see the README.
)toml" + detail::sst_cruise("", "2.0", detail::sst_supersonic_start) + R"toml(
[sweep]
alpha_deg = [0.0, 1.0, 2.0, 3.0]

[run]
analysis = "alpha-sweep"
)toml"});
    c.push_back({"sst-m0p9-harmonic",
                 "the paper's Sec. 4.2 study on the SST-like wing-body (subsonic grid, 30 blocks): M 0.9, harmonic, all three methods",
                 R"toml(# Sec. 4.2 of the seed paper: the SST wing-body assumed to cruise at M 0.9, alpha 2 deg,
# 8000 m ("the total mass of the airplane is alleviated artificially"): the mass by Eq. 11
# from the computed M 0.9 cruise lift (no trim_cl: the steady start's CL). Perturbation as
# at M 2: w0 = V/30, k = 0.314; rigid, plunge only; direct coupling, unsteady and
# quasi-steady models; paper's lag time t0 = 4.22. Subsonic grid: inflow 5 MAC ahead of
# the nose, sting to 3.5 MAC behind the base, farfield 6 MAC (README, SST grid).
)toml" + detail::sst_cruise(" regime=subsonic", "0.9", detail::sst_subsonic_start) + "\n" + detail::sst_harmonic_study("")});
    c.push_back({"sst-m0p9-one-minus-cosine",
                 "the paper's Sec. 4.3 gust on the SST-like wing-body (subsonic grid): M 0.9, 1-cos W0 = 66 ft/s, H = 12.5 MAC, rigid",
                 R"toml(# Sec. 4.3 of the seed paper: the M 0.9, alpha 2 deg, 8000 m cruise of Sec. 4.2 (mass by
# Eq. 11 from the computed cruise lift) meets a one-minus-cosine gust, Eq. 13: W0 = 66 ft/s,
# H = 12.5 chords (25 long). The front starts 1 MAC ahead of the nose tip and convects with
# V, so the pulse crosses the airplane from the nose; rigid, plunge, direct coupling.
# Paper: peak lift 166.7 % above cruise.
)toml" + detail::sst_cruise(" regime=subsonic", "0.9", detail::sst_subsonic_start) + "\n" + detail::sst_one_minus_cosine_gust() + "dof = \"plunge\"\n\n[run]\nanalysis = \"unsteady\"\n"});
    c.push_back({"sst-m0p9-one-minus-cosine-flexible",
                 "sst-m0p9-one-minus-cosine with six elastic plate modes of the wing (Sec. 4.3, Figs. 3-4): modal, direct",
                 R"toml(# Sec. 4.3 of the seed paper, flexible: the rigid case sst-m0p9-one-minus-cosine (M 0.9,
# alpha 2 deg, 8000 m, 1-cos W0 = 66 ft/s, H = 12.5 MAC, front 1 MAC ahead of the nose,
# direct coupling, rigid plunge) plus the first six natural modes of the wing as a
# Kirchhoff plate (assumption 4), clamped on the symmetry plane. Every structural number
# is an assumption (README, SST grid: the flexible case): the trapezoid through the apex,
# the tip and the straight trailing edge of the cranked arrow (5.357 m^2 against 5.06),
# solid 7075 aluminium with the wing's 3 % thickness in the NACA 4-digit form (the paper
# used the modes of a flutter model "of rigid structure"), 2 % damping in every mode.
)toml" + detail::sst_cruise(" regime=subsonic", "0.9", detail::sst_subsonic_start) + "\n" + detail::sst_one_minus_cosine_gust() + R"toml(dof = "modal"
damping = 0.02
deformation_radius = 1.0    # MAC: the grid deforms within one chord of the wall

[dynamics.plate]            # grid units (MAC 2.754 m)
root_chord = 1.542028       # 4.2467 m at y = 0 (the cranked arrow's, sst_grid.hpp)
tip_chord = 0.106517        # 0.2933 m
semispan = 0.856935         # 2.36 m
le_sweep_deg = 63.802755    # apex to tip leading edge (inboard 66, outboard 61.2 deg)
root_le_x = 2.033406        # apex 5.6 m from the nose
thickness_ratio = 0.03
youngs_modulus_pa = 71.7e9
poisson = 0.33
density_kg_m3 = 2810.0
modes = 6

[run]
analysis = "unsteady"
)toml"});
    c.push_back({"airfoil-m2-harmonic",
                 "the paper's M 2.0 harmonic study on a 4 % biconvex airfoil (2D stand-in for the SST): all three methods",
                 R"toml(# Sec. 4.1 of the seed paper in 2D: cruise at M 2.0, alpha 2 deg, 8000 m; a harmonic
# vertical perturbation w = w0 sin(omega t), w0 = V/30, k = omega c / V = 0.314; the rigid
# airplane in plunge, trimmed by Eq. 11 with the paper's CL0 = 0.108 (so C1 = g c / (V^2 CL0));
# direct coupling, unsteady model and quasi-steady model, and the lag time t0.
[grid]
generator = "biconvex thickness=0.04 n_upstream=12 n_chord=40 n_downstream=16 n_normal=24 first_cell=0.005"
meters_per_unit = 2.754   # one chord = the SST's mean aerodynamic chord

[reference]
length = 1.0
moment_center = [0.25, 0.0, 0.0]

[flow]
mach = 2.0
alpha_deg = 2.0
altitude_m = 8000.0

[numerics]
flux = "modified-hllew"
cfl = 1000.0
iterations = 2000
residual_drop = 9.0

[unsteady]
dt = 0.05
steps = 600
subiterations = 3
phi = 0.5

[gust]
type = "harmonic"
amplitude = 0.0333333333333
reduced_frequency = 0.314

[dynamics]
method = "all"
dof = "plunge"
trim_cl = 0.108

[run]
analysis = "unsteady"
)toml"});
    c.push_back({"naca0012-m0p8", "NACA 0012, M 0.8, alpha 1.25 deg, Euler, 128 x 128 O-grid (Vassberg & Jameson 2010)",
                 R"toml(# NACA 0012 with closed trailing edge in transonic flow: the AIAA 2010-4396 Euler case.
[grid]
generator = "naca digits=0012 n_around=128 n_normal=128 first_cell=0.002 farfield=100"

[reference]
length = 1.0
moment_center = [0.25, 0.0, 0.0]

[flow]
mach = 0.8
alpha_deg = 1.25

[numerics]
flux = "roe"
order = 3
limiter = "van-albada"
cfl = 1000.0
iterations = 3000
residual_drop = 8.0
)toml"});
    c.push_back({"ramp-m2", "oblique shock: 10 deg compression ramp at M 2, Euler (theta-beta-M: beta 39.31 deg, p2/p1 1.7066)",
                 R"toml(# Oblique shock on a 10 degree ramp at M 2.
[grid]
generator = "ramp theta_deg=10 ni=90 nj=60"

[reference]
length = 1.0
moment_center = [1.0, 0.0, 0.0]

[flow]
mach = 2.0
alpha_deg = 0.0

[numerics]
flux = "modified-hllew"
cfl = 1000.0
iterations = 1000
residual_drop = 10.0
)toml"});
    c.push_back({"plate-m2", "flat plate at M 2, alpha 1 deg, Euler (Ackeret: CL_alpha = 4/beta = 2.309 per rad)",
                 R"toml(# Flat plate at M 2: supersonic thin-airfoil theory.
[grid]
generator = "biconvex thickness=0 n_chord=80 n_upstream=32 n_downstream=48 n_normal=64 first_cell=0.0025"

[reference]
length = 1.0
moment_center = [0.25, 0.0, 0.0]

[flow]
mach = 2.0
alpha_deg = 1.0

[numerics]
flux = "modified-hllew"
cfl = 1000.0
iterations = 2000
residual_drop = 10.0
)toml"});
    c.push_back({"oneram6", "ONERA M6 wing, M 0.8395, alpha 3.06 deg, Euler, coarse O-H grid (AGARD AR-138 B1)",
                 R"toml(# ONERA M6 wing (root chord 1 = 0.8059 m, semispan 1.4844): Schmitt & Charpin test 2308.
[grid]
generator = "oneram6 level=coarse"

[reference]
length = 0.80187    # mean aerodynamic chord / root chord (0.64607 m)
area = 1.16009      # semispan planform area / root chord^2 (0.75346 m^2)
moment_center = [0.0, 0.0, 0.0]

[flow]
mach = 0.8395
alpha_deg = 3.06

[numerics]
flux = "roe"
cfl = 100.0
iterations = 2000
residual_drop = 6.0
)toml"});
    return c;
  }();
  return cases;
}

/// \brief Add a case (tests, host programs); throws std::invalid_argument on a
/// duplicate or empty name.
inline void register_builtin(builtin_case c) {
  if (c.name.empty()) throw std::invalid_argument("built-in case with an empty name");
  for (const auto& b : builtin_registry())
    if (b.name == c.name) throw std::invalid_argument("built-in case '" + c.name + "' registered twice");
  builtin_registry().push_back(std::move(c));
}

/// \brief The case named `name`, nullptr when there is none.
inline const builtin_case* find_builtin(std::string_view name) {
  for (const auto& b : builtin_registry())
    if (b.name == name) return &b;
  return nullptr;
}

/// \brief Prefix that marks a built-in case name on the command line.
inline constexpr std::string_view builtin_prefix = "builtin:";

}  // namespace squall::program
