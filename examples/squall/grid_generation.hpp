#pragma once
/// \file
/// \brief Generated grids by name, for `squall grid KIND key=value ...` and for a case's
/// `[grid] generator = "KIND key=value ..."`: the kinds, their parameters with defaults,
/// and the call to the library's generators (mesh/generators.hpp).

#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/sst_grid.hpp"

namespace squall::program {

/// \brief A grid kind and its parameters as given (strings).
struct grid_request {
  std::string kind;
  std::map<std::string, std::string> params;
};

/// \brief A bad grid request: kind or parameter named in the message.
struct grid_request_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// \brief One parameter of a grid kind.
struct grid_param {
  std::string name, default_value, meaning;
};

/// \brief One grid kind: name, description, parameters.
struct grid_kind_info {
  std::string name, description;
  std::vector<grid_param> params;
};

/// \brief Every kind `squall grid` knows.
inline const std::vector<grid_kind_info>& grid_kind_table() {
  static const std::vector<grid_kind_info> t{
      {"box", "Cartesian box, optionally perturbed (2D with nk = 0), farfield on every face",
       {{"ni", "16", "cells along x"}, {"nj", "16", "cells along y"}, {"nk", "0", "cells along z (0: 2D)"},
        {"lx", "1", "length along x"}, {"ly", "1", "length along y"}, {"lz", "1", "length along z"},
        {"perturbation", "none", "none | sinusoidal | random"}, {"amplitude", "0", "perturbation amplitude"},
        {"seed", "1", "random seed"}}},
      {"ramp", "compression ramp for the oblique-shock case (2D, or 3D extruded with nk > 0)",
       {{"theta_deg", "10", "ramp angle"}, {"ni", "90", "cells along x"}, {"nj", "60", "cells wall to top"},
        {"nk", "0", "cells across (0: 2D)"}, {"length", "3", "domain length"}, {"x0", "1", "ramp corner"},
        {"height", "2", "domain height"}, {"depth", "0.2", "3D extrusion depth"}}},
      {"naca", "O-grid around a NACA 4-digit airfoil with closed trailing edge (2D)",
       {{"digits", "0012", "NACA 4-digit designation"}, {"n_around", "128", "cells around the airfoil (even)"},
        {"n_normal", "128", "cells from wall to farfield"}, {"first_cell", "0.001", "first cell height (chords)"},
        {"farfield", "100", "farfield radius (chords)"}}},
      {"biconvex", "two-block H-grid around a biconvex airfoil (thickness 0: flat plate), supersonic (2D)",
       {{"thickness", "0.05", "t/c"}, {"n_upstream", "16", "cells ahead"}, {"n_chord", "40", "cells on the chord"},
        {"n_downstream", "24", "cells behind"}, {"n_normal", "32", "cells to each farfield"},
        {"first_cell", "0.005", "first cell height (chords)"}, {"height", "2", "farfield at y = +-height"},
        {"x_in", "-1", "inflow x"}, {"x_out", "2", "outflow x"}}},
      {"oneram6", "single-block O-H grid around the ONERA M6 wing (3D, root chord 1)",
       {{"level", "coarse", "coarse (32 k cells) | medium (246 k cells) | tiny (1.9 k cells, for tests)"}}},
      {"sst", "SST-like (NEXST-1 type) wing-body half model, 30 blocks (3D, grid unit = MAC 2.754 m)",
       {{"level", "coarse", "coarse (81 k cells) | medium (332 k) | fine (1.26 M); subsonic: 92 k | 381 k | 1.44 M"},
        {"regime", "supersonic",
         "supersonic (M 2: inflow cone at the nose, outflow at the base, farfield 2 MAC) | subsonic (M 0.9: "
         "inflow 5 MAC ahead, sting to 3.5 MAC behind the base, farfield 6 MAC)"}}},
  };
  return t;
}

/// \brief "KIND key=value ..." split on white space.
inline grid_request parse_grid_request(const std::string& spec) {
  std::istringstream in(spec);
  grid_request r;
  in >> r.kind;
  std::string tok;
  while (in >> tok) {
    const auto eq = tok.find('=');
    if (eq == std::string::npos || eq == 0)
      throw grid_request_error("grid parameter '" + tok + "': expected key=value");
    if (!r.params.emplace(tok.substr(0, eq), tok.substr(eq + 1)).second)
      throw grid_request_error("grid parameter " + tok.substr(0, eq) + " given twice");
  }
  if (r.kind.empty()) throw grid_request_error("no grid kind given");
  return r;
}

namespace detail {

/// Parameters of a request with defaults filled in, checked against its kind.
class grid_args {
 public:
  explicit grid_args(const grid_request& r) : m_kind(r.kind) {
    const grid_kind_info* info = nullptr;
    std::string names;
    for (const auto& k : grid_kind_table()) {
      names += (names.empty() ? "" : ", ") + k.name;
      if (k.name == r.kind) info = &k;
    }
    if (!info) throw grid_request_error("unknown grid kind '" + r.kind + "'; expected one of " + names);
    for (const auto& p : info->params) m_values[p.name] = p.default_value;
    for (const auto& [k, v] : r.params) {
      if (!m_values.count(k)) {
        std::string keys;
        for (const auto& p : info->params) keys += (keys.empty() ? "" : ", ") + p.name;
        throw grid_request_error("grid " + r.kind + ": unknown parameter '" + k + "'; expected " + keys);
      }
      m_values[k] = v;
    }
  }
  int integer(const std::string& k, int lo) const {
    const std::string& s = m_values.at(k);
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < lo || v > 100000)
      throw grid_request_error("grid " + m_kind + ": " + k + " = " + s + ": expected a whole number from " +
                               std::to_string(lo) + " to 100000");
    return int(v);
  }
  double real(const std::string& k, double lo, bool open = false) const {
    const std::string& s = m_values.at(k);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v) || v < lo || (open && v == lo))
      throw grid_request_error("grid " + m_kind + ": " + k + " = " + s + ": expected a number " +
                               (open ? "> " : ">= ") + std::to_string(lo));
    return v;
  }
  const std::string& text(const std::string& k) const { return m_values.at(k); }

 private:
  std::string m_kind;
  std::map<std::string, std::string> m_values;
};

}  // namespace detail

/// \brief Check a request's kind and parameter names without generating it (values are
/// checked when the grid is made).
inline void generate_grid_check(const grid_request& r) { (void)detail::grid_args(r); }

/// \brief A generated grid of either dimension.
using any_generated_grid = std::variant<generated_grid<2>, generated_grid<3>>;

/// \brief Generate the grid a request names; throws grid_request_error on a bad kind or
/// parameter (and for parameters the generator itself refuses).
inline any_generated_grid generate_grid(const grid_request& r) {
  const detail::grid_args a(r);
  try {
    if (r.kind == "box") {
      const int nk = a.integer("nk", 0);
      const auto kind_name = a.text("perturbation");
      perturbation kind = perturbation::none;
      if (kind_name == "sinusoidal") kind = perturbation::sinusoidal;
      else if (kind_name == "random") kind = perturbation::random;
      else if (kind_name != "none")
        throw grid_request_error("grid box: perturbation = " + kind_name + ": expected none, sinusoidal or random");
      const double amp = a.real("amplitude", 0.0);
      const unsigned seed = unsigned(a.integer("seed", 0));
      if (nk == 0)
        return perturbed_box<2>({0.0, 0.0}, {a.real("lx", 0.0, true), a.real("ly", 0.0, true)},
                                std::array<int, 2>{a.integer("ni", 1), a.integer("nj", 1)}, kind, amp, seed,
                                bc_type::farfield);
      return perturbed_box<3>({0.0, 0.0, 0.0}, {a.real("lx", 0.0, true), a.real("ly", 0.0, true), a.real("lz", 0.0, true)},
                              std::array<int, 3>{a.integer("ni", 1), a.integer("nj", 1), nk}, kind, amp, seed,
                              bc_type::farfield);
    }
    if (r.kind == "ramp") {
      ramp_spec sp;
      sp.theta_deg = a.real("theta_deg", 0.0);
      sp.ni = a.integer("ni", 2);
      sp.nj = a.integer("nj", 1);
      sp.length = a.real("length", 0.0, true);
      sp.x0 = a.real("x0", 0.0, true);
      sp.height = a.real("height", 0.0, true);
      const int nk = a.integer("nk", 0);
      if (nk == 0) return compression_ramp(sp);
      return compression_ramp_3d(sp, nk, a.real("depth", 0.0, true));
    }
    if (r.kind == "naca") {
      naca_ogrid_spec sp;
      sp.n_around = a.integer("n_around", 8);
      sp.n_normal = a.integer("n_normal", 2);
      sp.first_cell = a.real("first_cell", 0.0, true);
      sp.farfield = a.real("farfield", 0.0, true);
      const std::string& d = a.text("digits");
      if (d.size() != 4 || d.find_first_not_of("0123456789") != std::string::npos)
        throw grid_request_error("grid naca: digits = " + d + ": expected 4 digits, e.g. 0012");
      return naca4_ogrid(naca4::from_digits(d), sp);
    }
    if (r.kind == "biconvex") {
      biconvex_spec sp;
      sp.thickness = a.real("thickness", 0.0);
      sp.n_upstream = a.integer("n_upstream", 1);
      sp.n_chord = a.integer("n_chord", 2);
      sp.n_downstream = a.integer("n_downstream", 1);
      sp.n_normal = a.integer("n_normal", 1);
      sp.first_cell = a.real("first_cell", 0.0);
      sp.height = a.real("height", 0.0, true);
      sp.x_in = a.real("x_in", -1e300);
      sp.x_out = a.real("x_out", 1.0, true);
      return biconvex_hgrid(sp);
    }
    if (r.kind == "oneram6") {
      const std::string& lv = a.text("level");
      if (lv == "coarse") return oneram6_grid(oneram6_spec::coarse());
      if (lv == "medium") return oneram6_grid(oneram6_spec::medium());
      if (lv == "tiny") return oneram6_grid(oneram6_spec::tiny());
      throw grid_request_error("grid oneram6: level = " + lv + ": expected coarse, medium or tiny");
    }
    if (r.kind == "sst") {
      const std::string &lv = a.text("level"), &rg = a.text("regime");
      if (rg != "supersonic" && rg != "subsonic")
        throw grid_request_error("grid sst: regime = " + rg + ": expected supersonic or subsonic");
      const bool sub = rg == "subsonic";
      if (lv == "coarse") return sst_wing_body_grid(sub ? sst_spec::coarse_subsonic() : sst_spec::coarse());
      if (lv == "medium") return sst_wing_body_grid(sub ? sst_spec::medium_subsonic() : sst_spec::medium());
      if (lv == "fine") return sst_wing_body_grid(sub ? sst_spec::fine_subsonic() : sst_spec::fine());
      throw grid_request_error("grid sst: level = " + lv + ": expected coarse, medium or fine");
    }
  } catch (const grid_request_error&) {
    throw;
  } catch (const std::exception& e) {
    throw grid_request_error("grid " + r.kind + ": " + e.what());
  }
  throw grid_request_error("grid kind '" + r.kind + "' has no generator");
}

}  // namespace squall::program
