/// \file
/// \brief case_config defaults, every key of the case file, and every rejection with a
/// message that names file, line, key and what was expected (case_parser.hpp).

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "case_parser.hpp"
#include "program_test_utils.hpp"

using namespace squall::program;
namespace fs = std::filesystem;

namespace {

const std::string grid_lines = "[grid]\nfile = \"g.xyz\"\n";  // lines 1-2

case_config parse(const std::string& text) { return parse_case_text(text, "case.toml", "/cases"); }

/// \brief The case_error message for `text`; fails the test when it parses.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const case_error& e) {
    return e.what();
  }
  FAIL("no case_error for:\n" << text);
  return {};
}

/// \brief Whether `s` matches `pattern`, in which '*' stands for any text.
bool matches(const std::string& s, const std::string& pattern) {
  std::vector<std::string> pieces;
  std::size_t from = 0;
  for (std::size_t star; (star = pattern.find('*', from)) != std::string::npos; from = star + 1)
    pieces.push_back(pattern.substr(from, star - from));
  pieces.push_back(pattern.substr(from));
  if (s.compare(0, pieces.front().size(), pieces.front()) != 0) return false;
  std::size_t pos = pieces.front().size();
  for (std::size_t k = 1; k + 1 < pieces.size(); ++k) {
    const std::size_t at = s.find(pieces[k], pos);
    if (at == std::string::npos) return false;
    pos = at + pieces[k].size();
  }
  const std::string& last = pieces.back();
  return s.size() >= pos + last.size() && s.compare(s.size() - last.size(), last.size(), last) == 0;
}

}  // namespace

TEST_CASE("case_config: every default of design.md") {
  const case_config c = parse(grid_lines);
  CHECK(c.source == "case.toml");
  CHECK(c.grid.file == fs::path("/cases/g.xyz"));
  CHECK(c.grid.meters_per_unit == 1.0);
  CHECK(c.boundaries.empty());
  CHECK(c.boundary_origins.empty());
  CHECK(c.reference.length == 1.0);
  CHECK_FALSE(c.reference.area.has_value());
  CHECK(c.reference.moment_center == std::array<double, 3>{0.25, 0.0, 0.0});
  CHECK(c.flow.mach == 2.0);
  CHECK(c.flow.alpha_deg == 2.0);
  CHECK(c.flow.model == flow_model::euler);
  CHECK(c.flow.viscous_terms == viscous_terms_kind::thin_layer);
  CHECK_FALSE(c.flow.reynolds.has_value());
  CHECK(c.flow.altitude_m == 8000.0);
  CHECK(c.numerics.flux == flux_kind::modified_hllew);
  CHECK(!c.numerics.low_mach_fix);
  CHECK(c.numerics.order == 3);
  CHECK(c.numerics.limiter == limiter_kind::van_albada);
  CHECK(c.numerics.cfl == 10.0);
  CHECK(c.numerics.iterations == 2000);
  CHECK(c.numerics.residual_drop == 8.0);
  CHECK(c.unsteady.dt == 0.05);
  CHECK(c.unsteady.steps == 1000);
  CHECK(c.unsteady.subiterations == 3);
  CHECK(c.unsteady.phi == 0.5);
  CHECK(c.gust.type == gust_kind::harmonic);
  CHECK(c.gust.amplitude == doctest::Approx(0.0333333).epsilon(1e-6));
  CHECK_FALSE(c.gust.amplitude_mps.has_value());
  CHECK(c.gust.reduced_frequency == 0.314);
  CHECK(c.gust.gradient_lengths == 12.5);
  CHECK_FALSE(c.gust.front_x.has_value());
  CHECK(c.dynamics.method == coupling_method::direct);
  CHECK(c.dynamics.dof == dof_kind::plunge);
  CHECK(c.dynamics.trim_cl == 0.108);
  CHECK_FALSE(c.dynamics.mass_kg.has_value());
  CHECK_FALSE(c.dynamics.cl_alpha.has_value());
  CHECK(c.dynamics.modes.empty());
  CHECK(c.dynamics.damping == std::vector<double>{0.0});
  CHECK(c.run.analysis == analysis_kind::steady);
  CHECK(c.warnings.empty());
  CHECK(c.given("grid.file"));
  CHECK(c.key_lines.at("grid.file") == 2);
  CHECK_FALSE(c.given("flow.mach"));
  CHECK(c.where("flow.mach") == "case.toml: [flow] mach");
  CHECK(c.where("grid.file") == "case.toml:2: [grid] file");
}

TEST_CASE("case_config: every key parsed") {
  const std::string text = R"(
[grid]
file = "sub/wing.xyz"
meters_per_unit = 0.0254

[[boundary]]
block = 2
face = "kmax"
range = [[1, 65], [3, 33]]
type = "supersonic-outflow"

[[boundary]]
block = 1
face = "imin"
type = "symmetry"

[reference]
length = 2.5
area = 7
moment_center = [1.0, 0.5, -0.25]

[flow]
mach = 0.8
alpha_deg = -3.5
model = "turbulent"
reynolds = 1e6
altitude_m = 11000

[numerics]
flux = "hllew"
low_mach_fix = true
order = 2
limiter = "minmod"
cfl = 4.5
iterations = 300
residual_drop = 5
steady_method = "newton-krylov"
newton_start = 150
krylov_dim = 20
krylov_cycles = 3
linear_tol = 0.01
cfl_max = 500
nk_preconditioner = "roe-sgs"
nk_sweeps = 3

[unsteady]
dt = 0.01
steps = 77
subiterations = 5
phi = 0.0

[gust]
type = "one-minus-cosine"
amplitude_mps = 20.1
reduced_frequency = 0.5
gradient_lengths = 25.0
front_x = -5.0

[dynamics]
method = "quasi-steady"
dof = "modal"
mass_kg = 12000.0
cl_alpha = 2.1
modes = "/abs/modes.csv"
damping = [0.01, 0.02, 0]

[run]
analysis = "unsteady"
)";
  const case_config c = parse(text);
  CHECK(c.grid.file == fs::path("/cases/sub/wing.xyz"));
  CHECK(c.grid.meters_per_unit == 0.0254);
  REQUIRE(c.boundaries.size() == 2);
  CHECK(c.boundaries[0].block == 1);
  CHECK(c.boundaries[0].face == squall::block_face{2, 1});
  CHECK(c.boundaries[0].cells[0] == std::array<int, 2>{0, 63});
  CHECK(c.boundaries[0].cells[1] == std::array<int, 2>{2, 31});
  CHECK(c.boundaries[0].type == squall::bc_type::supersonic_outflow);
  CHECK(c.boundary_origins[0].line == 6);
  CHECK(c.boundary_origins[0].n_ranges == 2);
  CHECK(c.boundaries[1].block == 0);
  CHECK(c.boundaries[1].face == squall::block_face{0, 0});
  CHECK(c.boundaries[1].cells[0] == std::array<int, 2>{0, -1});
  CHECK(c.boundaries[1].cells[1] == std::array<int, 2>{0, -1});
  CHECK(c.boundaries[1].type == squall::bc_type::symmetry);
  CHECK(c.boundary_origins[1].line == 12);
  CHECK(c.boundary_origins[1].n_ranges == 0);
  CHECK(c.where_boundary(1) == "case.toml:12: [[boundary]] block 1 face imin");
  CHECK(c.reference.length == 2.5);
  CHECK(c.reference.area == 7.0);
  CHECK(c.reference.moment_center == std::array<double, 3>{1.0, 0.5, -0.25});
  CHECK(c.flow.mach == 0.8);
  CHECK(c.flow.alpha_deg == -3.5);
  CHECK(c.flow.model == flow_model::turbulent);
  CHECK(c.flow.reynolds == 1e6);
  CHECK(c.flow.altitude_m == 11000.0);
  CHECK(c.numerics.flux == flux_kind::hllew);
  CHECK(c.numerics.low_mach_fix);
  CHECK(c.numerics.order == 2);
  CHECK(c.numerics.limiter == limiter_kind::minmod);
  CHECK(c.numerics.cfl == 4.5);
  CHECK(c.numerics.iterations == 300);
  CHECK(c.numerics.residual_drop == 5.0);
  CHECK(c.numerics.steady_method == squall::steady_method::newton_krylov);
  CHECK(c.numerics.newton.lusgs_iterations == 150);
  CHECK(c.numerics.newton.krylov_dim == 20);
  CHECK(c.numerics.newton.max_cycles == 3);
  CHECK(c.numerics.newton.linear_tol == 0.01);
  CHECK(c.numerics.newton.cfl_max == 500.0);
  CHECK(c.numerics.newton.preconditioner == squall::newton_preconditioner::roe_sgs);
  CHECK(c.numerics.newton.preconditioner_sweeps == 3);
  CHECK(c.unsteady.dt == 0.01);
  CHECK(c.unsteady.steps == 77);
  CHECK(c.unsteady.subiterations == 5);
  CHECK(c.unsteady.phi == 0.0);
  CHECK(c.gust.type == gust_kind::one_minus_cosine);
  CHECK(c.gust.amplitude_mps == 20.1);
  CHECK(c.gust.reduced_frequency == 0.5);
  CHECK(c.gust.gradient_lengths == 25.0);
  CHECK(c.gust.front_x == -5.0);
  CHECK(c.dynamics.method == coupling_method::quasi_steady);
  CHECK(c.dynamics.dof == dof_kind::modal);
  CHECK(c.dynamics.mass_kg == 12000.0);
  CHECK(c.dynamics.cl_alpha == 2.1);
  CHECK(c.dynamics.modes == fs::path("/abs/modes.csv"));
  CHECK(c.dynamics.damping == std::vector<double>{0.01, 0.02, 0.0});
  CHECK(c.run.analysis == analysis_kind::unsteady);
  CHECK(c.warnings.empty());
  CHECK(c.key_lines.at("flow.mach") == 23);
  CHECK(c.key_lines.at("dynamics.damping") == 65);
  CHECK(c.text == text);
}

TEST_CASE("case_config: every name of every enumerated key") {
  for (const auto& [name, t] : squall::bc_type_names) {
    const auto c = parse(grid_lines + "[[boundary]]\nblock = 1\nface = \"jmin\"\ntype = \"" + std::string(name) + "\"\n");
    CHECK(c.boundaries.at(0).type == t);
  }
  const char* faces[] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  for (int n = 0; n < 6; ++n) {
    const auto c = parse(grid_lines + "[[boundary]]\nblock = 1\nface = \"" + faces[n] + "\"\ntype = \"wall\"\n");
    CHECK(c.boundaries.at(0).face == squall::block_face{n / 2, n % 2});
  }
  for (const auto& [name, e] : flux_kind_names)
    CHECK(parse(grid_lines + "[numerics]\nflux = \"" + std::string(name) + "\"\n").numerics.flux == e);
  for (const auto& [name, e] : limiter_kind_names)
    CHECK(parse(grid_lines + "[numerics]\nlimiter = \"" + std::string(name) + "\"\n").numerics.limiter == e);
  for (const auto& [name, e] : flow_model_names)
    CHECK(parse(grid_lines + "[flow]\nmodel = \"" + std::string(name) + "\"\n").flow.model == e);
  for (const auto& [name, e] : viscous_terms_names)
    CHECK(parse(grid_lines + "[flow]\nmodel = \"laminar\"\nviscous_terms = \"" + std::string(name) + "\"\n")
              .flow.viscous_terms == e);
  for (const auto& [name, e] : gust_kind_names) {
    const std::string extra = e == gust_kind::design ? "gradient_ft = 100.0\nz_mo_m = 15000.0\nmlw_over_mtow = 0.8\n"
                                                       "mzfw_over_mtow = 0.6\n"
                              : e == gust_kind::tabulated ? "file = \"w.csv\"\n"
                                                          : "";
    CHECK(parse(grid_lines + "[gust]\ntype = \"" + std::string(name) + "\"\n" + extra).gust.type == e);
  }
  for (const auto& [name, e] : coupling_method_names)
    CHECK(parse(grid_lines + "[dynamics]\nmethod = \"" + std::string(name) + "\"\n").dynamics.method == e);
  for (const auto& [name, e] : dof_kind_names) {
    const std::string modes = e == dof_kind::modal          ? "modes = \"m.csv\"\n"
                              : e == dof_kind::plunge_pitch ? "pitch_inertia_kg_m2 = 1e4\n"
                                                            : "";
    CHECK(parse(grid_lines + "[dynamics]\ndof = \"" + std::string(name) + "\"\n" + modes).dynamics.dof == e);
  }
  for (const auto& [name, e] : analysis_kind_names) {
    const std::string sweep = e == analysis_kind::alpha_sweep ? "[sweep]\nalpha_deg = [0.0, 1.0]\n" : "";
    CHECK(parse(grid_lines + "[run]\nanalysis = \"" + std::string(name) + "\"\n" + sweep).run.analysis == e);
  }
}

TEST_CASE("case_config: boundary ranges, 2D, integers for floats, inline tables") {
  const auto c = parse("flow = { mach = 3, alpha_deg = 0 }\n" + grid_lines +
                       "[[boundary]]\nblock = 1\nface = \"jmin\"\nrange = [[17, 49]]\ntype = \"wall\"\n"
                       "[[boundary]]\nblock = 1\nface = \"jmin\"\nrange = [[1, 17]]\ntype = \"extrapolate\"\n"
                       "[[boundary]]\nblock = 1\nface = \"jmin\"\nrange = [[49, 65]]\ntype = \"extrapolate\"\n"
                       "[reference]\nmoment_center = [1, 2]\n");
  REQUIRE(c.boundaries.size() == 3);
  CHECK(c.boundaries[0].cells[0] == std::array<int, 2>{16, 47});
  CHECK(c.boundaries[0].cells[1] == std::array<int, 2>{0, -1});
  CHECK(c.boundary_origins[0].n_ranges == 1);
  CHECK(c.boundaries[1].cells[0] == std::array<int, 2>{0, 15});
  CHECK(c.boundaries[2].cells[0] == std::array<int, 2>{48, 63});
  CHECK(c.flow.mach == 3.0);
  CHECK(c.flow.alpha_deg == 0.0);
  CHECK(c.reference.moment_center == std::array<double, 3>{1.0, 2.0, 0.0});
}

TEST_CASE("case_config: damping as one number, trim_cl, amplitude") {
  const auto c = parse(grid_lines + "[dynamics]\ndamping = 0.02\ntrim_cl = 0.2\n[gust]\namplitude = -0.01\n");
  CHECK(c.dynamics.damping == std::vector<double>{0.02});
  CHECK(c.dynamics.trim_cl == 0.2);
  CHECK(c.gust.amplitude == -0.01);
}

TEST_CASE("case_config: plunge-pitch keys") {
  const auto c = parse(grid_lines + "[dynamics]\ndof = \"plunge-pitch\"\npitch_radius_of_gyration_m = 3.5\n"
                                    "pitch_frequency_hz = 2.0\npitch_damping = 0.05\n[run]\nanalysis = \"unsteady\"\n");
  CHECK(c.dynamics.dof == dof_kind::plunge_pitch);
  CHECK(*c.dynamics.pitch_radius_of_gyration_m == 3.5);
  CHECK(!c.dynamics.pitch_inertia_kg_m2);
  CHECK(c.dynamics.pitch_frequency_hz == 2.0);
  CHECK(c.dynamics.pitch_damping == 0.05);
  CHECK(c.warnings.empty());
  // the airplane held still needs no inertia, and a plunge run does not use one
  CHECK(parse(grid_lines + "[dynamics]\ndof = \"plunge-pitch\"\nmethod = \"fixed\"\n[run]\nanalysis = \"unsteady\"\n").warnings.empty());
  const auto p = parse(grid_lines + "[dynamics]\npitch_inertia_kg_m2 = 1e4\n[run]\nanalysis = \"unsteady\"\n");
  REQUIRE(p.warnings.size() == 1);
  CHECK(p.warnings[0] == "case.toml:4: [dynamics] pitch_inertia_kg_m2: not used: only dof = \"plunge-pitch\" (or modal "
                         "with rigid_modes = \"plunge-pitch\") with a moving airplane uses it");
}

TEST_CASE("case_config: keys that are not used give warnings naming the line") {
  const auto c = parse(grid_lines + "[dynamics]\nmodes = \"m.csv\"\ncl_alpha = 2.0\ndamping = [0.1, 0.2]\n");
  REQUIRE(c.warnings.size() == 4);
  CHECK(c.warnings[0] == "case.toml:4: [dynamics] modes: not used: dof is not \"modal\"");
  CHECK(c.warnings[1].find("case.toml:6: [dynamics] damping") == 0);
  CHECK(c.warnings[2].find("case.toml:5: [dynamics] cl_alpha: not used") == 0);
  CHECK(c.warnings[3] == "case.toml:3: [dynamics] not used: [run] analysis is \"steady\"");
}

TEST_CASE("case_config: rejections name file, line, key and what was expected") {
  struct bad {
    std::string name, text, message;  ///< message: the exact one, or a prefix ending in '*'
  };
  const std::string g = grid_lines;
  const std::vector<bad> cases{
      {"order out of range", g + "[numerics]\norder = 4\n", "case.toml:4: [numerics] order = 4: expected 1, 2 or 3"},
      {"order a float", g + "[numerics]\norder = 2.0\n",
       "case.toml:4: [numerics] order = 2.0: expected 1, 2 or 3, not a floating-point number"},
      {"order overflow", g + "[numerics]\norder = 3000000000\n",
       "case.toml:4: [numerics] order = 3000000000: expected 1, 2 or 3"},
      {"mach zero", g + "[flow]\nmach = 0\n", "case.toml:4: [flow] mach = 0: expected a Mach number > 0"},
      {"mach negative", g + "[flow]\nmach = -1.5\n", "case.toml:4: [flow] mach = -1.5: expected a Mach number > 0"},
      {"mach nan", g + "[flow]\nmach = nan\n", "case.toml:4: [flow] mach = nan: expected a Mach number > 0"},
      {"mach a string", g + "[flow]\nmach = \"2\"\n",
       "case.toml:4: [flow] mach = \"2\": expected a Mach number > 0, not a string"},
      {"alpha", g + "[flow]\nalpha_deg = 95\n", "case.toml:4: [flow] alpha_deg = 95: expected an angle*"},
      {"model", g + "[flow]\nmodel = \"rans\"\n",
       "case.toml:4: [flow] model = \"rans\": expected \"euler\", \"laminar\" or \"turbulent\""},
      {"viscous_terms", g + "[flow]\nviscous_terms = \"thin_layer\"\n",
       "case.toml:4: [flow] viscous_terms = \"thin_layer\": expected \"thin-layer\" or \"full\""},
      {"viscous_terms a number", g + "[flow]\nviscous_terms = 1\n",
       "case.toml:4: [flow] viscous_terms = 1: expected \"thin-layer\" or \"full\"*"},
      {"reynolds", g + "[flow]\nreynolds = -1\n", "case.toml:4: [flow] reynolds = -1: expected a Reynolds*"},
      {"altitude", g + "[flow]\naltitude_m = 40000\n", "case.toml:4: [flow] altitude_m = 40000: expected an altitude*"},
      {"flux", g + "[numerics]\nflux = \"rooe\"\n",
       "case.toml:4: [numerics] flux = \"rooe\": expected \"roe\", \"hllew\" or \"modified-hllew\""},
      {"low_mach_fix", g + "[numerics]\nlow_mach_fix = 1\n",
       "case.toml:4: [numerics] low_mach_fix = 1: expected true or false*"},
      {"limiter", g + "[numerics]\nlimiter = \"superbee\"\n",
       "case.toml:4: [numerics] limiter = \"superbee\": expected \"none\", \"minmod\" or \"van-albada\""},
      {"cfl", g + "[numerics]\ncfl = 0\n", "case.toml:4: [numerics] cfl = 0: expected a CFL number > 0"},
      {"iterations", g + "[numerics]\niterations = 0\n", "case.toml:4: [numerics] iterations = 0: expected*"},
      {"residual_drop", g + "[numerics]\nresidual_drop = 0.0\n", "case.toml:4: [numerics] residual_drop = 0.0: expected*"},
      {"steady_method", g + "[numerics]\nsteady_method = \"newton_krylov\"\n",
       "case.toml:4: [numerics] steady_method = \"newton_krylov\": expected \"lusgs\" or \"newton-krylov\""},
      {"newton_start", g + "[numerics]\nnewton_start = -1\n",
       "case.toml:4: [numerics] newton_start = -1: expected an iteration count >= 0*"},
      {"krylov_dim", g + "[numerics]\nkrylov_dim = 0\n", "case.toml:4: [numerics] krylov_dim = 0: expected 1 <= krylov_dim*"},
      {"krylov_cycles", g + "[numerics]\nkrylov_cycles = 0\n",
       "case.toml:4: [numerics] krylov_cycles = 0: expected 1 <= krylov_cycles*"},
      {"linear_tol", g + "[numerics]\nlinear_tol = 1.0\n", "case.toml:4: [numerics] linear_tol = 1.0: expected 0 < linear_tol < 1*"},
      {"cfl_max", g + "[numerics]\ncfl_max = -5\n", "case.toml:4: [numerics] cfl_max = -5: expected a CFL number > 0*"},
      {"nk_preconditioner", g + "[numerics]\nnk_preconditioner = \"roe\"\n",
       "case.toml:4: [numerics] nk_preconditioner = \"roe\": expected \"lusgs\", \"roe-ilu\" or \"roe-sgs\""},
      {"nk_sweeps", g + "[numerics]\nnk_sweeps = 0\n", "case.toml:4: [numerics] nk_sweeps = 0: expected 1 <= nk_sweeps <= 20*"},
      {"dt zero", g + "[unsteady]\ndt = 0\n", "case.toml:4: [unsteady] dt = 0: expected a time step > 0*"},
      {"dt negative", g + "[unsteady]\ndt = -0.1\n", "case.toml:4: [unsteady] dt = -0.1: expected a time step > 0*"},
      {"steps", g + "[unsteady]\nsteps = 0\n", "case.toml:4: [unsteady] steps = 0: expected a step count >= 1"},
      {"subiterations", g + "[unsteady]\nsubiterations = 0\n", "case.toml:4: [unsteady] subiterations = 0: expected*"},
      {"phi", g + "[unsteady]\nphi = 1.5\n", "case.toml:4: [unsteady] phi = 1.5: expected 0 <= phi <= 1*"},
      {"gust type", g + "[gust]\ntype = \"step\"\n",
       "case.toml:4: [gust] type = \"step\": expected \"harmonic\", \"one-minus-cosine\", \"sharp-edged\", \"design\", "
       "\"tabulated\" or \"none\""},
      {"amplitude twice", g + "[gust]\namplitude = 0.1\namplitude_mps = 20\n",
       "case.toml:5: [gust] amplitude, amplitude_mps and amplitude_fps are exclusive: expected one of them"},
      {"reduced_frequency", g + "[gust]\nreduced_frequency = 0\n", "case.toml:4: [gust] reduced_frequency = 0: expected*"},
      {"gradient_lengths", g + "[gust]\ngradient_lengths = -1\n", "case.toml:4: [gust] gradient_lengths = -1: expected*"},
      {"method", g + "[dynamics]\nmethod = \"direct-coupling\"\n",
       "case.toml:4: [dynamics] method = \"direct-coupling\": expected \"fixed\", \"direct\", \"unsteady-model\", "
       "\"quasi-steady\" or \"all\""},
      {"dof", g + "[dynamics]\ndof = \"pitch\"\n",
       "case.toml:4: [dynamics] dof = \"pitch\": expected \"plunge\", \"plunge-pitch\" or \"modal\""},
      {"modal without modes", g + "[dynamics]\ndof = \"modal\"\n", "case.toml:4: [dynamics] dof = \"modal\" needs modes*"},
      {"plunge-pitch without inertia", g + "[dynamics]\ndof = \"plunge-pitch\"\n",
       "case.toml:4: [dynamics] dof = \"plunge-pitch\" needs pitch_inertia_kg_m2 (kg m^2 about the moment centre) or "
       "pitch_radius_of_gyration_m (m): expected the airplane's pitching inertia"},
      {"inertia and radius", g + "[dynamics]\ndof = \"plunge-pitch\"\npitch_inertia_kg_m2 = 1e4\npitch_radius_of_gyration_m = 2\n",
       "case.toml:6: [dynamics] pitch_inertia_kg_m2 and pitch_radius_of_gyration_m are both given: expected one of them"},
      {"pitch inertia", g + "[dynamics]\npitch_inertia_kg_m2 = 0\n", "case.toml:4: [dynamics] pitch_inertia_kg_m2 = 0: expected*"},
      {"pitch frequency", g + "[dynamics]\npitch_frequency_hz = -1\n",
       "case.toml:4: [dynamics] pitch_frequency_hz = -1: expected a pitch spring frequency >= 0*"},
      {"trim_cl and mass_kg", g + "[dynamics]\ntrim_cl = 0.1\nmass_kg = 1000\n",
       "case.toml:5: [dynamics] trim_cl and mass_kg are both given: expected one of them"},
      {"trim_cl", g + "[dynamics]\ntrim_cl = -0.1\n", "case.toml:4: [dynamics] trim_cl = -0.1: expected*"},
      {"mass_kg", g + "[dynamics]\nmass_kg = 0\n", "case.toml:4: [dynamics] mass_kg = 0: expected a mass > 0 in kg"},
      {"cl_alpha", g + "[dynamics]\ncl_alpha = 0\n", "case.toml:4: [dynamics] cl_alpha = 0: expected*"},
      {"modes empty", g + "[dynamics]\nmodes = \"\"\n", "case.toml:4: [dynamics] modes = \"\": expected a file name*"},
      {"damping negative", g + "[dynamics]\ndamping = -0.1\n", "case.toml:4: [dynamics] damping = -0.1: expected a damping*"},
      {"damping empty", g + "[dynamics]\ndamping = []\n", "case.toml:4: [dynamics] damping = []: expected a damping*"},
      {"damping string", g + "[dynamics]\ndamping = \"x\"\n",
       "case.toml:4: [dynamics] damping = \"x\": expected a damping ratio >= 0, or an array of them (one per mode), "
       "not a string"},
      {"damping array entry", g + "[dynamics]\ndamping = [0.1, -1]\n",
       "case.toml:4: [dynamics] damping = [0.1, -1]: expected a damping*"},
      {"analysis", g + "[run]\nanalysis = \"transient\"\n",
       "case.toml:4: [run] analysis = \"transient\": expected \"steady\", \"unsteady\" or \"alpha-sweep\""},
      {"meters_per_unit", "[grid]\nfile = \"g\"\nmeters_per_unit = 0\n", "case.toml:3: [grid] meters_per_unit = 0: expected*"},
      {"length", g + "[reference]\nlength = 0\n", "case.toml:4: [reference] length = 0: expected a number > 0*"},
      {"area", g + "[reference]\narea = -1\n", "case.toml:4: [reference] area = -1: expected a number > 0*"},
      {"moment_center short", g + "[reference]\nmoment_center = [1]\n",
       "case.toml:4: [reference] moment_center = [1]: expected [x, y, z] (2D: [x, y]) in grid units"},
      {"moment_center string", g + "[reference]\nmoment_center = [1, \"a\"]\n",
       "case.toml:4: [reference] moment_center = [1, \"a\"]: expected [x, y, z]*"},
      {"unknown table", g + "[flows]\nmach = 2\n", "case.toml:3: unknown table [flows] (did you mean flow?)*"},
      {"unknown key", g + "[numerics]\nfluxx = \"roe\"\n",
       "case.toml:4: [numerics] unknown key fluxx (did you mean flux?); expected flux, low_mach_fix, order, limiter, "
       "cfl, iterations, residual_drop, steady_method, newton_start, krylov_dim, krylov_cycles, linear_tol, cfl_max, "
       "nk_preconditioner or nk_sweeps"},
      {"key outside tables", "mach = 2\n" + g, "case.toml:1: unknown key mach outside any table*"},
      {"grid not a table", "grid = 3\n", "case.toml:1: grid = 3: expected a table [grid]"},
      {"grid file missing", "[grid]\nmeters_per_unit = 1\n", "case.toml:1: [grid] file is missing*"},
      {"no grid at all", "", "case.toml: [grid] file is missing*"},
      {"grid file a number", "[grid]\nfile = 3\n", "case.toml:2: [grid] file = 3: expected a file name*, not an integer"},
      {"boundary as one table", g + "[boundary]\nblock = 1\n", "case.toml:3: [boundary] is one table: expected [[boundary]] tables (an array of tables, one per patch)"},
      {"boundary unknown key", g + "[[boundary]]\nblok = 1\n", "case.toml:4: [[boundary]] unknown key blok (did you mean block?)*"},
      {"boundary no block", g + "[[boundary]]\nface = \"imin\"\ntype = \"wall\"\n",
       "case.toml:3: [[boundary]] block is missing*"},
      {"boundary no face", g + "[[boundary]]\nblock = 1\ntype = \"wall\"\n", "case.toml:3: [[boundary]] face is missing*"},
      {"boundary no type", g + "[[boundary]]\nblock = 1\nface = \"imin\"\n", "case.toml:3: [[boundary]] type is missing*"},
      {"boundary block 0", g + "[[boundary]]\nblock = 0\nface = \"imin\"\ntype = \"wall\"\n",
       "case.toml:4: [[boundary]] block = 0: expected a block number >= 1 (1-based)"},
      {"boundary face", g + "[[boundary]]\nblock = 1\nface = \"jmid\"\ntype = \"wall\"\n",
       "case.toml:5: [[boundary]] face = \"jmid\": expected \"imin\", \"imax\", \"jmin\", \"jmax\", \"kmin\" or \"kmax\""},
      {"boundary type", g + "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"inflow\"\n",
       "case.toml:6: [[boundary]] type = \"inflow\": expected \"wall\", \"farfield\", \"symmetry\", "
       "\"supersonic-inflow\", \"supersonic-outflow\" or \"extrapolate\""},
      {"range below 1", g + "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"wall\"\nrange = [[0, 5], [1, 3]]\n",
       "case.toml:7: [[boundary]] range = [[0, 5], [1, 3]]: expected point indices >= 1 (ranges are 1-based)"},
      {"range lo > hi", g + "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"wall\"\nrange = [[1, 5], [9, 3]]\n",
       "case.toml:7: [[boundary]] range = [[1, 5], [9, 3]]: expected lo < hi in each range*"},
      {"range lo = hi", g + "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"wall\"\nrange = [[3, 3]]\n",
       "case.toml:7: [[boundary]] range = [[3, 3]]: expected lo < hi in each range*"},
      {"range flat", g + "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"wall\"\nrange = [1, 5]\n",
       "case.toml:7: [[boundary]] range = [1, 5]: expected [[lo, hi]] (2D) or [[lo, hi], [lo, hi]] (3D)*"},
      {"range three", g + "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"wall\"\nrange = [[1, 2], [1, 2], [1, 2]]\n",
       "case.toml:7: [[boundary]] range = [[1, 2], [1, 2], [1, 2]]: expected [[lo, hi]]*"},
      {"range 2D on a k face", g + "[[boundary]]\nblock = 1\nface = \"kmin\"\ntype = \"wall\"\nrange = [[1, 2]]\n",
       "case.toml:7: [[boundary]] range = [[1, 2]]: expected two ranges on a kmin face*"},
      {"overlapping patches",
       g + "[[boundary]]\nblock = 1\nface = \"jmin\"\ntype = \"wall\"\nrange = [[1, 20]]\n"
           "[[boundary]]\nblock = 1\nface = \"jmin\"\ntype = \"farfield\"\nrange = [[19, 40]]\n",
       "case.toml:8: [[boundary]] block 1 face jmin: overlaps the patch of line 3*"},
      {"TOML syntax", g + "[flow\n", "case.toml:3:6: not valid TOML: *"},
      {"duplicate key", g + "[flow]\nmach = 2\nmach = 3\n", "case.toml:5:*not valid TOML*"},
  };
  for (const auto& b : cases) {
    SUBCASE(b.name.c_str()) {
      const std::string msg = error_of(b.text);
      CAPTURE(msg);
      if (b.message.find('*') != std::string::npos)
        CHECK_MESSAGE(matches(msg, b.message), "expected the pattern " << b.message);
      else
        CHECK(msg == b.message);
    }
  }
}

TEST_CASE("case_config: case_error carries source and line") {
  try {
    parse(grid_lines + "[numerics]\ncfl = -1\n");
    FAIL("no error");
  } catch (const case_error& e) {
    CHECK(e.source() == "case.toml");
    CHECK(e.line() == 4);
    const squall::input_error& base = e;  // what the library's callers catch
    CHECK(base.file() == "case.toml");
    CHECK(base.location() == "line 4");
    CHECK(std::string(base.what()) == "case.toml:4: [numerics] cfl = -1: expected a CFL number > 0");
  }
}

TEST_CASE("parse_case: files, relative grid paths, missing files") {
  const squall::program::test::scratch_cleanup cleanup;
  const auto dir = squall::program::test::scratch_dir("parse_case");
  fs::create_directories(dir / "cases");
  squall::program::test::write_text(dir / "cases" / "c.toml", "[grid]\nfile = \"../grids/g.xyz\"\n[numerics]\norder = 9\n");
  try {
    parse_case(dir / "cases" / "c.toml");
    FAIL("no error");
  } catch (const case_error& e) {
    CHECK(std::string(e.what()) == (dir / "cases" / "c.toml").string() + ":4: [numerics] order = 9: expected 1, 2 or 3");
  }
  squall::program::test::write_text(dir / "cases" / "c.toml", "[grid]\nfile = \"../grids/g.xyz\"\n");
  const auto c = parse_case(dir / "cases" / "c.toml");
  CHECK(c.grid.file == (dir / "grids" / "g.xyz"));
  CHECK(c.folder == dir / "cases");
  CHECK_THROWS_WITH_AS(parse_case(dir / "nope.toml"), ((dir / "nope.toml").string() + ": case file not found").c_str(),
                       case_error);
  CHECK_THROWS_WITH_AS(parse_case(dir / "cases"),
                       ((dir / "cases").string() + ": is a folder: expected a case file (.toml)").c_str(), case_error);
}

TEST_CASE("builtin cases: the registry and load_case") {
  CHECK(find_builtin("no-such-case") == nullptr);
  CHECK_THROWS_AS(load_case("builtin:no-such-case"), case_error);
  try {
    load_case("builtin:no-such-case");
  } catch (const case_error& e) {
    CHECK(std::string(e.what()).find("builtin:no-such-case: no such built-in case") == 0);
  }
  register_builtin({"test-only", "a registry test, not a real case", "[grid]\nfile = \"t.xyz\"\n[flow]\nmach = 0.5\n"});
  CHECK_THROWS_AS(register_builtin({"test-only", "", ""}), std::invalid_argument);
  CHECK_THROWS_AS(register_builtin({"", "", ""}), std::invalid_argument);
  const auto c = load_case("builtin:test-only");
  CHECK(c.source == "builtin:test-only");
  CHECK(c.flow.mach == 0.5);
  CHECK(c.grid.file == fs::current_path() / "t.xyz");
  builtin_registry().pop_back();
}
