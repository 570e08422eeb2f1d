#pragma once
/// \file
/// \brief Reading a case file (TOML, design.md) into a case_config. Unknown tables and
/// keys, wrong types and out-of-range values throw case_error with a message of the form
/// `case.toml:12: [numerics] order = 4: expected 1, 2 or 3`.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <utility>
#include <vector>

#include "builtin_cases.hpp"
#include "case_config.hpp"
#include "grid_generation.hpp"
#include "errors.hpp"

namespace squall::program {

namespace detail {

/// \brief `s` in double quotes with TOML basic-string escapes, as a user would write it.
inline std::string toml_quoted(std::string_view s) {
  std::string r = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      r += '\\';
      r += ch;
    } else if (ch == '\n') {
      r += "\\n";
    } else if (ch == '\t') {
      r += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      static const char hex[] = "0123456789ABCDEF";
      r += "\\u00";
      r += hex[c >> 4];
      r += hex[c & 15];
    } else {
      r += ch;
    }
  }
  return r + "\"";
}

/// \brief A node's value as it would appear in a case file, for messages.
inline std::string show(const toml::node& n) {
  if (const auto* s = n.as_string()) return toml_quoted(s->get());
  if (const auto* a = n.as_array()) {
    std::string r(1, '[');
    for (std::size_t i = 0; i < a->size(); ++i) r.append(i ? ", " : "").append(show((*a)[i]));
    r += ']';
    return r.size() > 60 ? r.substr(0, 57) + "..." : r;
  }
  if (n.is_table()) return "{...}";
  if (const auto* f = n.as_floating_point()) {
    // Shortest text that reads back the same, as a person would have typed it.
    const double v = f->get();
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[40];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    std::string r(buf, res.ptr);
    if (r.find_first_of(".e") == std::string::npos) r += ".0";
    return r;
  }
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  std::string r = os.str();
  if (r.size() > 60) r = r.substr(0, 57) + "...";
  return r;
}

/// \brief "a string", "an integer", ... for a node's type.
inline std::string_view type_phrase(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

/// \brief Levenshtein distance, for "did you mean" suggestions.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// \brief `"a", "b" or "c"` (quoted) or `a, b or c`.
template <class Range>
std::string one_of(const Range& names, bool quote) {
  std::string r;
  const auto n = std::size_t(std::distance(std::begin(names), std::end(names)));
  std::size_t i = 0;
  for (const auto& name : names) {
    if (i > 0) r += i + 1 == n ? " or " : ", ";
    r += quote ? toml_quoted(name) : std::string(name);
    ++i;
  }
  return r;
}

template <class E, std::size_t N>
std::vector<std::string_view> names_in(const name_table<E, N>& table) {
  std::vector<std::string_view> r;
  for (const auto& entry : table) r.push_back(entry.first);
  return r;
}

/// \brief A table being read: its node, how messages name it, and the prefix of its
/// keys in case_config::key_lines (empty: keys are not recorded).
struct table_ctx {
  const toml::table* table = nullptr;
  std::string label;   ///< "[numerics]", "[[boundary]]"
  std::string prefix;  ///< "numerics."
  int line = 0;        ///< line of the table header (0: table not written)
};

inline int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

/// \brief Reads a parsed TOML document into a case_config.
class case_reader {
 public:
  explicit case_reader(case_config& cfg) : m_cfg(cfg) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw case_error(m_cfg.source, line, what);
  }

  void read(const toml::table& root) {
    static constexpr std::array<std::string_view, 11> tables{"grid",     "boundary", "reference", "flow",
                                                             "numerics", "unsteady", "gust",      "dynamics",
                                                             "run",      "output",   "sweep"};
    for (const auto& [key, node] : root) {
      const std::string_view k = key.str();
      const int line = static_cast<int>(key.source().begin.line);
      if (std::find(tables.begin(), tables.end(), k) == tables.end()) {
        const std::string what = node.is_table() ? "unknown table [" + std::string(k) + "]"
                                                 : "unknown key " + std::string(k) + " outside any table";
        fail(line, what + suggestion(k, tables) + "; expected the tables " + one_of(tables, false));
      }
      if (k == "boundary") {
        if (!node.is_array_of_tables())
          fail(line, (node.is_table() ? std::string("[boundary] is one table") : "boundary = " + show(node)) +
                         ": expected [[boundary]] tables (an array of tables, one per patch)");
      } else if (!node.is_table()) {
        fail(line, std::string(k) + " = " + show(node) + ": expected a table [" + std::string(k) + "]");
      }
    }
    read_grid(ctx(root, "grid"));
    if (const auto* b = root.get_as<toml::array>("boundary"))
      for (const auto& e : *b) read_boundary(*e.as_table());
    read_reference(ctx(root, "reference"));
    read_flow(ctx(root, "flow"));
    read_numerics(ctx(root, "numerics"));
    read_unsteady(ctx(root, "unsteady"));
    read_gust(ctx(root, "gust"));
    read_dynamics(ctx(root, "dynamics"));
    read_run(ctx(root, "run"));
    read_output(ctx(root, "output"));
    read_sweep(ctx(root, "sweep"));
    cross_checks(root);
  }

 private:
  case_config& m_cfg;

  static table_ctx ctx(const toml::table& root, std::string_view name) {
    table_ctx c;
    c.table = root.get_as<toml::table>(name);
    c.label = std::string(1, '[').append(name).append(1, ']');
    c.prefix = std::string(name).append(1, '.');
    c.line = c.table ? line_of(*c.table) : 0;
    return c;
  }

  template <class Range>
  static std::string suggestion(std::string_view k, const Range& names) {
    std::string_view best;
    std::size_t best_d = std::numeric_limits<std::size_t>::max();
    for (const auto& n : names) {
      const std::size_t d = edit_distance(k, n);
      if (d < best_d) best_d = d, best = n;
    }
    return best_d <= std::max<std::size_t>(2, k.size() / 3) ? " (did you mean " + std::string(best) + "?)" : "";
  }

  void check_keys(const table_ctx& c, std::initializer_list<std::string_view> allowed) const {
    if (!c.table) return;
    for (const auto& [key, node] : *c.table) {
      const std::string_view k = key.str();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail(static_cast<int>(key.source().begin.line), c.label + " unknown key " + std::string(k) +
                                                            suggestion(k, allowed) + "; expected " +
                                                            one_of(allowed, false));
    }
  }

  /// \brief The node of `key`, recorded in key_lines; nullptr when absent.
  const toml::node* find(const table_ctx& c, std::string_view key) const {
    if (!c.table) return nullptr;
    const toml::node* n = c.table->get(key);
    if (n && !c.prefix.empty()) m_cfg.key_lines[c.prefix + std::string(key)] = line_of(*n);
    return n;
  }

  [[noreturn]] void bad_value(const table_ctx& c, std::string_view key, const toml::node& n,
                              std::string_view expected, bool wrong_type = false) const {
    std::string what = c.label + " " + std::string(key) + " = " + show(n) + ": expected " + std::string(expected);
    if (wrong_type) what += ", not " + std::string(type_phrase(n));
    fail(line_of(n), what);
  }

  template <class Pred>
  std::optional<double> get_real(const table_ctx& c, std::string_view key, Pred ok, std::string_view expected) const {
    const toml::node* n = find(c, key);
    if (!n) return std::nullopt;
    double v = 0.0;
    if (const auto* f = n->as_floating_point())
      v = f->get();
    else if (const auto* i = n->as_integer())
      v = static_cast<double>(i->get());
    else
      bad_value(c, key, *n, expected, true);
    if (!std::isfinite(v) || !ok(v)) bad_value(c, key, *n, expected);
    return v;
  }

  template <class Pred>
  void read_real(const table_ctx& c, std::string_view key, double& out, Pred ok, std::string_view expected) const {
    if (const auto v = get_real(c, key, ok, expected)) out = *v;
  }
  template <class Pred>
  void read_real(const table_ctx& c, std::string_view key, std::optional<double>& out, Pred ok,
                 std::string_view expected) const {
    if (const auto v = get_real(c, key, ok, expected)) out = *v;
  }

  template <class Pred>
  std::optional<int> get_int(const table_ctx& c, std::string_view key, Pred ok, std::string_view expected) const {
    const toml::node* n = find(c, key);
    if (!n) return std::nullopt;
    const auto* i = n->as_integer();
    if (!i) bad_value(c, key, *n, expected, true);
    const std::int64_t v = i->get();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max() || !ok(static_cast<int>(v)))
      bad_value(c, key, *n, expected);
    return static_cast<int>(v);
  }

  template <class Pred>
  void read_int(const table_ctx& c, std::string_view key, int& out, Pred ok, std::string_view expected) const {
    if (const auto v = get_int(c, key, ok, expected)) out = *v;
  }

  std::optional<std::string> get_string(const table_ctx& c, std::string_view key, std::string_view expected) const {
    const toml::node* n = find(c, key);
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (!s) bad_value(c, key, *n, expected, true);
    return s->get();
  }

  template <class E, std::size_t N>
  void read_enum(const table_ctx& c, std::string_view key, E& out, const name_table<E, N>& table) const {
    const std::string expected = one_of(names_in(table), true);
    if (const auto s = get_string(c, key, expected)) {
      const auto e = lookup_name(table, *s);
      if (!e) bad_value(c, key, *find(c, key), expected);
      out = *e;
    }
  }

  void read_bool(const table_ctx& c, std::string_view key, bool& out) const {
    const toml::node* n = find(c, key);
    if (!n) return;
    const auto* b = n->as_boolean();
    if (!b) bad_value(c, key, *n, "true or false", true);
    out = b->get();
  }

  /// \brief A file path, resolved against the case folder.
  void read_path(const table_ctx& c, std::string_view key, std::filesystem::path& out) const {
    const std::string expected = "a file name (relative to the case file's folder)";
    if (const auto s = get_string(c, key, expected)) {
      if (s->empty()) bad_value(c, key, *find(c, key), expected);
      const std::filesystem::path p(*s);
      out = (p.is_absolute() ? p : m_cfg.folder / p).lexically_normal();
    }
  }

  static constexpr auto positive = [](double v) { return v > 0.0; };
  static constexpr auto non_negative = [](double v) { return v >= 0.0; };
  static constexpr auto any = [](double) { return true; };

  void read_grid(const table_ctx& c) {
    check_keys(c, {"file", "generator", "meters_per_unit"});
    read_path(c, "file", m_cfg.grid.file);
    if (const auto g = get_string(c, "generator", "a grid generator: \"KIND key=value ...\" as in squall grid")) {
      if (!m_cfg.grid.file.empty())
        fail(line_of(*find(c, "generator")), "[grid] file and generator are exclusive: give one of them");
      try {
        const grid_request r = parse_grid_request(*g);
        generate_grid_check(r);
      } catch (const grid_request_error& e) {
        bad_value(c, "generator", *find(c, "generator"), e.what());
      }
      m_cfg.grid.generator = *g;
    }
    if (m_cfg.grid.file.empty() && m_cfg.grid.generator.empty())
      fail(c.line, "[grid] file is missing: expected file = \"GRID\" (PLOT3D multi-block) or generator = \"KIND ...\"");
    read_real(c, "meters_per_unit", m_cfg.grid.meters_per_unit, positive, "a number > 0 (metres per grid unit)");
  }

  void read_boundary(const toml::table& t) {
    const table_ctx c{&t, "[[boundary]]", "", line_of(t)};
    check_keys(c, {"block", "face", "range", "type"});
    auto required = [&](std::string_view key, std::string_view expected) {
      if (!t.get(key)) fail(c.line, "[[boundary]] " + std::string(key) + " is missing: expected " + std::string(expected));
    };
    static constexpr std::array<std::string_view, 6> faces{"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
    const std::string face_expected = one_of(faces, true);
    const std::string type_expected = one_of(names_in(bc_type_names), true);
    required("block", "block = N (1-based block number)");
    required("face", face_expected);
    required("type", type_expected);

    bc_patch p;
    boundary_origin origin{c.line, 0};
    p.block = *get_int(c, "block", [](int v) { return v >= 1; }, "a block number >= 1 (1-based)") - 1;
    const auto face = parse_face_name(*get_string(c, "face", face_expected));
    if (!face) bad_value(c, "face", *t.get("face"), face_expected);
    p.face = *face;
    const auto type = parse_bc_type(*get_string(c, "type", type_expected));
    if (!type) bad_value(c, "type", *t.get("type"), type_expected);
    p.type = *type;

    if (const toml::node* r = t.get("range")) {
      const std::string shape =
          "[[lo, hi]] (2D) or [[lo, hi], [lo, hi]] (3D): 1-based point ranges on the face's other directions";
      const auto* outer = r->as_array();
      if (!outer || outer->empty() || outer->size() > 2) bad_value(c, "range", *r, shape);
      for (std::size_t a = 0; a < outer->size(); ++a) {
        const auto* inner = (*outer)[a].as_array();
        if (!inner || inner->size() != 2 || !(*inner)[0].is_integer() || !(*inner)[1].is_integer())
          bad_value(c, "range", *r, shape);
        const std::int64_t lo = *(*inner)[0].value<std::int64_t>(), hi = *(*inner)[1].value<std::int64_t>();
        if (lo < 1 || hi < 1) bad_value(c, "range", *r, "point indices >= 1 (ranges are 1-based)");
        if (hi <= lo)
          bad_value(c, "range", *r, "lo < hi in each range (a patch covers the cells between its points)");
        if (hi > std::numeric_limits<int>::max()) bad_value(c, "range", *r, "point indices that fit an int");
        p.cells[a] = {static_cast<int>(lo) - 1, static_cast<int>(hi) - 2};
      }
      origin.n_ranges = static_cast<int>(outer->size());
      if (origin.n_ranges == 1 && p.face.dir == 2)
        bad_value(c, "range", *r, "two ranges on a " + face_name(p.face) + " face (one range means a 2D grid, which has no k faces)");
    }

    for (std::size_t q = 0; q < m_cfg.boundaries.size(); ++q) {
      const bc_patch& o = m_cfg.boundaries[q];
      if (o.block != p.block || !(o.face == p.face)) continue;
      auto overlap = [](std::array<int, 2> x, std::array<int, 2> y) {
        const int xh = x[1] < x[0] ? std::numeric_limits<int>::max() : x[1];
        const int yh = y[1] < y[0] ? std::numeric_limits<int>::max() : y[1];
        return x[0] <= yh && y[0] <= xh;
      };
      if (overlap(o.cells[0], p.cells[0]) && overlap(o.cells[1], p.cells[1]))
        fail(c.line, "[[boundary]] block " + std::to_string(p.block + 1) + " face " + face_name(p.face) +
                         ": overlaps the patch of line " + std::to_string(m_cfg.boundary_origins[q].line) +
                         "; expected patches on one face to share at most their boundary points");
    }
    m_cfg.boundaries.push_back(p);
    m_cfg.boundary_origins.push_back(origin);
  }

  void read_reference(const table_ctx& c) {
    check_keys(c, {"length", "area", "moment_center"});
    auto& r = m_cfg.reference;
    read_real(c, "length", r.length, positive, "a number > 0 (grid units)");
    read_real(c, "area", r.area, positive, "a number > 0 (grid units^2)");
    if (const toml::node* n = find(c, "moment_center")) {
      const std::string expected = "[x, y, z] (2D: [x, y]) in grid units";
      const auto* a = n->as_array();
      if (!a || a->size() < 2 || a->size() > 3) bad_value(c, "moment_center", *n, expected);
      r.moment_center = {0.0, 0.0, 0.0};
      for (std::size_t d = 0; d < a->size(); ++d) {
        const auto v = (*a)[d].value<double>();  // integers convert
        if (!v || !std::isfinite(*v) || (*a)[d].is_boolean()) bad_value(c, "moment_center", *n, expected);
        r.moment_center[d] = *v;
      }
    }
  }

  void read_flow(const table_ctx& c) {
    check_keys(c, {"mach", "alpha_deg", "model", "viscous_terms", "reynolds", "altitude_m"});
    auto& f = m_cfg.flow;
    read_real(c, "mach", f.mach, positive, "a Mach number > 0");
    read_real(c, "alpha_deg", f.alpha_deg, [](double v) { return v > -90.0 && v < 90.0; },
              "an angle of attack in degrees, -90 < alpha_deg < 90");
    read_enum(c, "model", f.model, flow_model_names);
    read_enum(c, "viscous_terms", f.viscous_terms, viscous_terms_names);
    read_real(c, "reynolds", f.reynolds, positive, "a Reynolds number > 0 (per reference length)");
    read_real(c, "altitude_m", f.altitude_m, [](double v) { return v >= -500.0 && v <= 32000.0; },
              "an altitude in metres within the ISA range -500 .. 32000");
  }

  void read_numerics(const table_ctx& c) {
    check_keys(c, {"flux", "low_mach_fix", "order", "limiter", "cfl", "iterations", "residual_drop", "steady_method",
                   "newton_start", "krylov_dim", "krylov_cycles", "linear_tol", "cfl_max", "nk_preconditioner",
                   "nk_sweeps"});
    auto& n = m_cfg.numerics;
    read_enum(c, "flux", n.flux, flux_kind_names);
    read_bool(c, "low_mach_fix", n.low_mach_fix);
    read_int(c, "order", n.order, [](int v) { return v >= 1 && v <= 3; }, "1, 2 or 3");
    read_enum(c, "limiter", n.limiter, limiter_kind_names);
    read_real(c, "cfl", n.cfl, positive, "a CFL number > 0");
    read_int(c, "iterations", n.iterations, [](int v) { return v >= 1; }, "an iteration count >= 1");
    read_real(c, "residual_drop", n.residual_drop, positive, "orders of magnitude > 0");
    read_enum(c, "steady_method", n.steady_method, steady_method_names);
    auto& nk = n.newton;
    read_int(c, "newton_start", nk.lusgs_iterations, [](int v) { return v >= 0; },
             "an iteration count >= 0 (LU-SGS iterations before the first Newton step)");
    read_int(c, "krylov_dim", nk.krylov_dim, [](int v) { return v >= 1 && v <= 200; },
             "1 <= krylov_dim <= 200 (Krylov vectors per FGMRES cycle)");
    read_int(c, "krylov_cycles", nk.max_cycles, [](int v) { return v >= 1 && v <= 100; },
             "1 <= krylov_cycles <= 100 (FGMRES cycles per Newton step)");
    read_real(c, "linear_tol", nk.linear_tol, [](double v) { return v > 0.0 && v < 1.0; },
              "0 < linear_tol < 1 (relative linear residual of a Newton step)");
    read_real(c, "cfl_max", nk.cfl_max, positive, "a CFL number > 0 (the Newton steps' largest)");
    read_enum(c, "nk_preconditioner", nk.preconditioner, nk_preconditioner_names);
    read_int(c, "nk_sweeps", nk.preconditioner_sweeps, [](int v) { return v >= 1 && v <= 20; },
             "1 <= nk_sweeps <= 20 (applications of the roe-ilu / roe-sgs preconditioner)");
  }

  void read_unsteady(const table_ctx& c) {
    check_keys(c, {"dt", "steps", "subiterations", "phi", "checkpoint_every"});
    auto& u = m_cfg.unsteady;
    read_real(c, "dt", u.dt, positive, "a time step > 0 (reference time units)");
    read_int(c, "steps", u.steps, [](int v) { return v >= 1; }, "a step count >= 1");
    read_int(c, "subiterations", u.subiterations, [](int v) { return v >= 1; }, "a subiteration count >= 1");
    read_real(c, "phi", u.phi, [](double v) { return v >= 0.0 && v <= 1.0; },
              "0 <= phi <= 1 (0.5: three-point backward)");
    read_int(c, "checkpoint_every", u.checkpoint_every, [](int v) { return v >= 0; },
             "a step count >= 0 (0: no checkpoints)");
  }

  void read_gust(const table_ctx& c) {
    check_keys(c, {"type", "amplitude", "amplitude_mps", "amplitude_fps", "reduced_frequency", "gradient_lengths",
                   "front_x", "direction_deg", "gradient_ft", "z_mo_m", "mlw_over_mtow", "mzfw_over_mtow", "speed_factor", "file",
                   "outside"});
    auto& g = m_cfg.gust;
    read_enum(c, "type", g.type, gust_kind_names);
    read_real(c, "amplitude", g.amplitude, any, "a number (w0 / V_inf)");
    read_real(c, "amplitude_mps", g.amplitude_mps, any, "a number (w0 in m/s)");
    read_real(c, "amplitude_fps", g.amplitude_fps, any, "a number (w0 in ft/s)");
    if (c.table) {
      std::vector<const char*> given;
      for (const char* k : {"amplitude", "amplitude_mps", "amplitude_fps"})
        if (c.table->get(k)) given.push_back(k);
      if (given.size() > 1) {
        const char* later = given[0];
        for (const char* k : given)
          if (line_of(*c.table->get(k)) > line_of(*c.table->get(later))) later = k;
        fail(line_of(*c.table->get(later)),
             "[gust] amplitude, amplitude_mps and amplitude_fps are exclusive: expected one of them");
      }
    }
    read_real(c, "reduced_frequency", g.reduced_frequency, positive, "a reduced frequency k > 0");
    read_real(c, "gradient_lengths", g.gradient_lengths, positive, "a gradient distance H > 0 (reference lengths)");
    read_real(c, "front_x", g.front_x, any, "a number (grid units)");
    read_real(c, "direction_deg", g.direction_deg, [](double v) { return v >= -180.0 && v <= 180.0; },
              "a roll angle about the flight path from -180 to 180 deg (0 up, 180 down, 90 towards +y)");
    const auto unit = [](double v) { return v > 0.0 && v <= 1.0; };
    read_real(c, "gradient_ft", g.gradient_ft, [](double v) { return v >= 30.0 && v <= 350.0; },
              "a gust gradient H from 30 to 350 ft (14 CFR 25.341)");
    read_real(c, "z_mo_m", g.z_mo_m, positive, "the maximum operating altitude Z_mo > 0 in m");
    read_real(c, "mlw_over_mtow", g.mlw_over_mtow, unit, "a mass ratio MLW / MTOW in (0, 1]");
    read_real(c, "mzfw_over_mtow", g.mzfw_over_mtow, unit, "a mass ratio MZFW / MTOW in (0, 1]");
    read_real(c, "speed_factor", g.speed_factor, unit, "a factor in (0, 1] (1 between V_B and V_C, 0.5 at V_D)");
    read_path(c, "file", g.file);
    if (const auto o = get_string(c, "outside", "\"zero\" or \"hold\"")) {
      if (*o != "zero" && *o != "hold") bad_value(c, "outside", *find(c, "outside"), "\"zero\" or \"hold\"");
      g.hold_outside = *o == "hold";
    }
    // the keys a type needs, and keys given for another type
    const int type_line = c.table && c.table->get("type") ? line_of(*c.table->get("type")) : 0;
    if (g.type == gust_kind::design)
      for (const char* k : {"gradient_ft", "z_mo_m", "mlw_over_mtow", "mzfw_over_mtow"})
        if (!(c.table && c.table->get(k)))
          fail(type_line, std::string("[gust] type = \"design\" needs ") + k +
                              " (the 25.341 gust: gradient_ft, z_mo_m, mlw_over_mtow, mzfw_over_mtow)");
    if (g.type == gust_kind::tabulated && g.file.empty())
      fail(type_line, "[gust] type = \"tabulated\" needs file = \"PROFILE.csv\" (header, then s,w per line)");
    if (c.table) {
      auto only_for = [&](const char* key, gust_kind t, const char* tname) {
        if (const toml::node* n = c.table->get(key); n && g.type != t)
          fail(line_of(*n), std::string("[gust] ") + key + " is for type = \"" + tname + "\" only");
      };
      for (const char* k : {"gradient_ft", "z_mo_m", "mlw_over_mtow", "mzfw_over_mtow", "speed_factor"})
        only_for(k, gust_kind::design, "design");
      for (const char* k : {"file", "outside"}) only_for(k, gust_kind::tabulated, "tabulated");
      if (g.type == gust_kind::design)
        for (const char* k : {"amplitude", "amplitude_mps", "amplitude_fps", "gradient_lengths"})
          if (const toml::node* n = c.table->get(k))
            fail(line_of(*n), std::string("[gust] ") + k +
                                  ": the design gust's amplitude and gradient come from gradient_ft and the rule");
    }
  }

  void read_dynamics(const table_ctx& c) {
    check_keys(c, {"method", "dof", "trim_cl", "mass_kg", "cl_alpha", "modes", "damping", "pitch_inertia_kg_m2",
                   "pitch_radius_of_gyration_m", "pitch_frequency_hz", "pitch_damping", "rigid_modes",
                   "deformation_radius", "plate"});
    auto& d = m_cfg.dynamics;
    read_enum(c, "method", d.method, coupling_method_names);
    read_enum(c, "dof", d.dof, dof_kind_names);
    read_real(c, "trim_cl", d.trim_cl, positive, "a trim lift coefficient > 0");
    read_real(c, "mass_kg", d.mass_kg, positive, "a mass > 0 in kg");
    if (c.table && c.table->get("trim_cl") && c.table->get("mass_kg"))
      fail(line_of(*c.table->get("mass_kg")), "[dynamics] trim_cl and mass_kg are both given: expected one of them");
    read_real(c, "cl_alpha", d.cl_alpha, positive, "a lift slope > 0 per radian");
    read_path(c, "modes", d.modes);
    read_real(c, "pitch_inertia_kg_m2", d.pitch_inertia_kg_m2, positive, "a pitching inertia > 0 in kg m^2");
    read_real(c, "pitch_radius_of_gyration_m", d.pitch_radius_of_gyration_m, positive,
              "a radius of gyration > 0 in m");
    if (c.table && c.table->get("pitch_inertia_kg_m2") && c.table->get("pitch_radius_of_gyration_m"))
      fail(line_of(*c.table->get("pitch_radius_of_gyration_m")),
           "[dynamics] pitch_inertia_kg_m2 and pitch_radius_of_gyration_m are both given: expected one of them");
    read_real(c, "pitch_frequency_hz", d.pitch_frequency_hz, non_negative,
              "a pitch spring frequency >= 0 in Hz (0: free pitch)");
    read_real(c, "pitch_damping", d.pitch_damping, non_negative, "a damping ratio >= 0");
    if (const auto r = get_string(c, "rigid_modes", "\"plunge\" or \"plunge-pitch\"")) {
      if (*r != "plunge" && *r != "plunge-pitch")
        bad_value(c, "rigid_modes", *find(c, "rigid_modes"), "\"plunge\" or \"plunge-pitch\"");
      d.modal_pitch = *r == "plunge-pitch";
    }
    read_real(c, "deformation_radius", d.deformation_radius, positive,
              "a distance > 0 from the wall (reference lengths) within which the grid deforms");
    if (c.table)
      if (const toml::node* n = c.table->get("plate")) {
        if (!n->is_table()) bad_value(c, "plate", *n, "a table [dynamics.plate]", true);
        read_plate({n->as_table(), "[dynamics.plate]", "dynamics.plate.", line_of(*n)});
      }
    if (const toml::node* n = find(c, "damping")) {
      const std::string expected = "a damping ratio >= 0, or an array of them (one per mode)";
      d.damping.clear();
      auto take = [&](const toml::node& v) {
        const bool number = v.is_floating_point() || v.is_integer();
        const double x = number ? *v.value<double>() : 0.0;
        if (!number || !std::isfinite(x) || x < 0.0) bad_value(c, "damping", *n, expected, !number && !n->is_array());
        d.damping.push_back(x);
      };
      if (const auto* a = n->as_array()) {
        if (a->empty()) bad_value(c, "damping", *n, expected);
        for (const auto& v : *a) take(v);
      } else {
        take(*n);
      }
    }
  }

  void read_plate(const table_ctx& c) {
    check_keys(c, {"root_chord", "tip_chord", "semispan", "le_sweep_deg", "root_le_x", "thickness_m", "thickness_ratio",
                   "youngs_modulus_pa", "poisson", "density_kg_m3", "modes"});
    plate_config p;
    auto required = [&](std::string_view key, double& out, std::string_view expected) {
      if (!c.table->get(key))
        fail(c.line, "[dynamics.plate] " + std::string(key) + " is missing: expected " + std::string(expected));
      read_real(c, key, out, positive, expected);
    };
    required("root_chord", p.root_chord, "a root chord > 0 (grid units)");
    required("tip_chord", p.tip_chord, "a tip chord > 0 (grid units)");
    required("semispan", p.semispan, "a semispan > 0 (grid units, from the clamped root at y = 0)");
    required("youngs_modulus_pa", p.youngs_modulus_pa, "a Young's modulus > 0 in Pa");
    required("density_kg_m3", p.density_kg_m3, "a density > 0 in kg/m^3");
    read_real(c, "le_sweep_deg", p.le_sweep_deg, [](double v) { return v > -80.0 && v < 80.0; },
              "a leading-edge sweep in degrees, -80 < le_sweep_deg < 80");
    read_real(c, "root_le_x", p.root_le_x, any, "a number (grid units)");
    read_real(c, "thickness_m", p.thickness_m, positive, "a plate thickness > 0 in m");
    read_real(c, "thickness_ratio", p.thickness_ratio, [](double v) { return v > 0.0 && v < 0.5; },
              "a thickness ratio t/c in (0, 0.5)");
    if (p.thickness_m.has_value() == p.thickness_ratio.has_value())
      fail(c.line, "[dynamics.plate] expected one of thickness_m (uniform) and thickness_ratio (NACA 4-digit "
                   "thickness form)");
    read_real(c, "poisson", p.poisson, [](double v) { return v > -1.0 && v < 0.5; },
              "a Poisson ratio, -1 < poisson < 0.5");
    read_int(c, "modes", p.modes, [](int v) { return v >= 1 && v <= 40; }, "an elastic mode count from 1 to 40");
    m_cfg.dynamics.plate = p;
  }

  void read_run(const table_ctx& c) {
    check_keys(c, {"analysis"});
    read_enum(c, "analysis", m_cfg.run.analysis, analysis_kind_names);
  }

  void read_output(const table_ctx& c) {
    check_keys(c, {"snapshot_steps", "snapshot_every"});
    auto& o = m_cfg.output;
    read_int(c, "snapshot_every", o.snapshot_every, [](int v) { return v >= 0; },
             "a step count >= 0 (0: no periodic snapshots)");
    if (const toml::node* n = find(c, "snapshot_steps")) {
      const std::string expected = "an array of increasing physical step numbers >= 1, e.g. [10, 20, 40]";
      const auto* a = n->as_array();
      if (!a) bad_value(c, "snapshot_steps", *n, expected, true);
      for (const auto& e : *a) {
        const auto* i = e.as_integer();
        if (!i || i->get() < 1 || i->get() > std::numeric_limits<int>::max() ||
            (!o.snapshot_steps.empty() && i->get() <= o.snapshot_steps.back()))
          bad_value(c, "snapshot_steps", *n, expected);
        o.snapshot_steps.push_back(static_cast<int>(i->get()));
      }
    }
  }

  void read_sweep(const table_ctx& c) {
    check_keys(c, {"alpha_deg"});
    const toml::node* n = find(c, "alpha_deg");
    if (!n) return;
    const std::string expected = "an array of at least two angles of attack in degrees, each within [-30, 30] and "
                                 "given once, e.g. [0.0, 1.0, 2.0]";
    const auto* a = n->as_array();
    if (!a) bad_value(c, "alpha_deg", *n, expected, true);
    auto& alpha = m_cfg.sweep.alpha_deg;
    for (const auto& e : *a) {
      const bool number = e.is_floating_point() || e.is_integer();
      const double x = number ? *e.value<double>() : 0.0;
      if (!number || !std::isfinite(x) || std::abs(x) > 30.0) bad_value(c, "alpha_deg", *n, expected);
      alpha.push_back(x);
    }
    auto sorted = alpha;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.size() < 2 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      bad_value(c, "alpha_deg", *n, expected);
  }

  void warn(const std::string& dotted, const std::string& what) {
    m_cfg.warnings.push_back(m_cfg.where(dotted) + ": " + what);
  }

  void cross_checks(const toml::table& root) {
    const auto& d = m_cfg.dynamics;
    if (d.dof == dof_kind::modal && d.modes.empty() && !d.plate) {
      const int line = m_cfg.line_of("dynamics.dof");
      fail(line, "[dynamics] dof = \"modal\" needs modes = \"FILE\" (the mode shapes, frequencies and generalised "
                 "masses file) or a [dynamics.plate] table (the built-in plate model of the wing)");
    }
    if (!d.modes.empty() && d.plate)
      fail(m_cfg.line_of("dynamics.modes"),
           "[dynamics] modes and [dynamics.plate] are both given: expected one source of elastic modes");
    if (d.dof != dof_kind::modal)
      for (const char* k : {"dynamics.rigid_modes", "dynamics.deformation_radius"})
        if (m_cfg.given(k)) warn(k, "not used: dof is not \"modal\"");
    if (d.dof != dof_kind::modal && d.plate)
      m_cfg.warnings.push_back(m_cfg.source + ": [dynamics.plate] not used: dof is not \"modal\"");
    if (d.dof == dof_kind::modal && d.modal_pitch && d.method != coupling_method::fixed &&
        !d.pitch_inertia_kg_m2 && !d.pitch_radius_of_gyration_m)
      fail(m_cfg.line_of("dynamics.rigid_modes"),
           "[dynamics] rigid_modes = \"plunge-pitch\" needs pitch_inertia_kg_m2 (kg m^2 about the moment centre) or "
           "pitch_radius_of_gyration_m (m): expected the airplane's pitching inertia");
    if (d.dof == dof_kind::plunge_pitch && d.method != coupling_method::fixed && !d.pitch_inertia_kg_m2 &&
        !d.pitch_radius_of_gyration_m)
      fail(m_cfg.line_of("dynamics.dof"),
           "[dynamics] dof = \"plunge-pitch\" needs pitch_inertia_kg_m2 (kg m^2 about the moment centre) or "
           "pitch_radius_of_gyration_m (m): expected the airplane's pitching inertia");
    const bool pitching = d.dof == dof_kind::plunge_pitch || (d.dof == dof_kind::modal && d.modal_pitch);
    if (!pitching || d.method == coupling_method::fixed)
      for (const char* k : {"dynamics.pitch_inertia_kg_m2", "dynamics.pitch_radius_of_gyration_m",
                            "dynamics.pitch_frequency_hz", "dynamics.pitch_damping"})
        if (m_cfg.given(k))
          warn(k, "not used: only dof = \"plunge-pitch\" (or modal with rigid_modes = \"plunge-pitch\") with a "
                  "moving airplane uses it");
    if (d.dof != dof_kind::modal && m_cfg.given("dynamics.modes"))
      warn("dynamics.modes", "not used: dof is not \"modal\"");
    if (d.dof != dof_kind::modal && d.damping.size() > 1)
      warn("dynamics.damping", "one value per mode given, but dof is not \"modal\"");
    if (d.method != coupling_method::quasi_steady && d.method != coupling_method::all &&
        m_cfg.given("dynamics.cl_alpha"))
      warn("dynamics.cl_alpha", "not used: only method = \"quasi-steady\" or \"all\" uses it");
    cross_check_outputs();
    if (m_cfg.run.analysis != analysis_kind::unsteady)
      for (const char* t : {"unsteady", "gust", "dynamics"})
        if (const auto* tab = root.get_as<toml::table>(t); tab && !tab->empty())
          m_cfg.warnings.push_back(m_cfg.source + ":" + std::to_string(line_of(*tab)) + ": [" + t +
                                   "] not used: [run] analysis is \"" +
                                   std::string(name_of(analysis_kind_names, m_cfg.run.analysis)) + "\"");
  }

  /// \brief [output] and [sweep] against the analysis they belong to.
  void cross_check_outputs() {
    const auto analysis = m_cfg.run.analysis;
    if (analysis == analysis_kind::alpha_sweep && m_cfg.sweep.alpha_deg.empty())
      fail(m_cfg.line_of("run.analysis"), "[run] analysis = \"alpha-sweep\" needs [sweep] alpha_deg = [...], the "
                                           "angles of attack in degrees (at least two different ones)");
    if (analysis != analysis_kind::alpha_sweep && m_cfg.given("sweep.alpha_deg"))
      warn("sweep.alpha_deg", "not used: [run] analysis is not \"alpha-sweep\"");
    if (analysis != analysis_kind::unsteady) {
      for (const char* k : {"output.snapshot_steps", "output.snapshot_every"})
        if (m_cfg.given(k)) warn(k, "not used: snapshots are written by unsteady runs only");
      return;
    }
    const auto& s = m_cfg.output.snapshot_steps;
    if (!s.empty() && s.back() > m_cfg.unsteady.steps)
      fail(m_cfg.line_of("output.snapshot_steps"),
           "[output] snapshot_steps has step " + std::to_string(s.back()) + ", beyond " +
               case_config::label("unsteady.steps") + " = " + std::to_string(m_cfg.unsteady.steps) +
               ": expected physical steps from 1 to " + std::to_string(m_cfg.unsteady.steps));
  }
};

}  // namespace detail

/// \brief Parse case-file text. `source` names it in messages (a path, or
/// "builtin:NAME"); relative paths in it resolve against `folder`.
inline case_config parse_case_text(std::string text, std::string source, const std::filesystem::path& folder) {
  case_config cfg;
  cfg.source = std::move(source);
  cfg.folder = folder;
  cfg.text = std::move(text);
  toml::table root;
  try {
    root = toml::parse(cfg.text, std::string_view(cfg.source));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw case_error(cfg.source, static_cast<int>(b.line), "not valid TOML: " + std::string(e.description()),
                     static_cast<int>(b.column));
  }
  detail::case_reader(cfg).read(root);
  return cfg;
}

/// \brief Parse a case file; relative paths in it resolve against its folder.
inline case_config parse_case(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const std::string source = file.string();
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (!fs::exists(st)) throw case_error(source, 0, "case file not found");
  if (fs::is_directory(st)) throw case_error(source, 0, "is a folder: expected a case file (.toml)");
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad() || !in.is_open()) throw case_error(source, 0, "cannot read the case file");
  return parse_case_text(std::move(text), source, fs::absolute(file, ec).parent_path());
}

/// \brief A case from the command line: `builtin:NAME` from the registry (relative
/// paths against the current folder), anything else a case file.
inline case_config load_case(std::string_view spec) {
  if (spec.substr(0, builtin_prefix.size()) == builtin_prefix) {
    const std::string_view name = spec.substr(builtin_prefix.size());
    const builtin_case* b = find_builtin(name);
    if (!b) {
      std::string known;
      for (const auto& c : builtin_registry()) known += (known.empty() ? "" : ", ") + c.name;
      throw case_error(std::string(spec), 0,
                       "no such built-in case; expected one of: " +
                           (known.empty() ? std::string("(none built in yet)") : known));
    }
    return parse_case_text(b->toml, std::string(spec), std::filesystem::current_path());
  }
  return parse_case(std::filesystem::path(spec));
}

}  // namespace squall::program
