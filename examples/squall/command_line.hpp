#pragma once
/// \file
/// \brief The command line of design.md parsed into cli_options (no solver code here:
/// the command-line tests include this without the run paths of cli.hpp).

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "case_parser.hpp"
#include "errors.hpp"
#include "run_options.hpp"

#ifndef SQUALL_VERSION
#define SQUALL_VERSION "unknown"
#endif

namespace squall::program {

/// \brief A parsed command line.
struct cli_options {
  std::string command;    ///< run check cla grid list help version
  std::string case_spec;  ///< case file or builtin:NAME (run: empty for the default case)
  std::optional<std::filesystem::path> out;
  int threads = 0;        ///< 0: OpenMP default (OMP_NUM_THREADS, else all hardware threads)
  std::optional<std::filesystem::path> restart;
  bool force = false;
  std::string grid_kind;
  std::map<std::string, std::string> grid_params;  ///< squall grid KIND key=value ...
  std::filesystem::path split_input;                ///< squall grid split IN
  int split_blocks = 0;                             ///< --blocks N (0: not given)
  std::optional<std::filesystem::path> split_case;  ///< --case CASE.toml
  sensitivity_input wrt = sensitivity_input::alpha;  ///< cla --wrt NAME (run_options.hpp's sensitivity_inputs)
  int wrt_mode = 0;  ///< cla --wrt mode_frequency:N: the elastic mode N (1-based)
};

/// \brief The text of `squall --help`.
inline std::string usage_text() {
  return "squall " SQUALL_VERSION
         " - gust response of aircraft: implicit Navier-Stokes coupled with the equations of motion\n"
         "\n"
         "usage:\n"
         "  squall run [CASE.toml | builtin:NAME] [--out DIR] [--threads N] [--restart FILE] [--force]\n"
         "  squall check CASE.toml       validate the case and its grid, print a summary, do not solve\n"
         "  squall cla CASE.toml [--wrt alpha|mach|gust_amplitude|mass|pitch_frequency|mode_frequency:N]\n"
         "                    [--out DIR] [--threads N] [--force]\n"
         "                               complex-step dCL, dCD, dCM by alpha (default) or the Mach number;\n"
         "                               unsteady direct-coupling cases: d(dn(t)) by gust amplitude, mass, pitch frequency\n"
         "                               or the frequency of elastic mode N (dof = \"modal\")\n"
         "  squall grid KIND [key=value ...] --out FILE [--force]\n"
         "                               write a generated grid (PLOT3D multi-block)\n"
         "  squall grid split IN --blocks N --out OUT [--case CASE.toml] [--force]\n"
         "                               cut a PLOT3D grid into N blocks of nearly equal cell counts; OUT's\n"
         "                               .toml holds the block map and CASE's [[boundary]] tables, cut\n"
         "  squall list                  built-in cases, one line each\n"
         "  squall --help | --version\n"
         "\n"
         "options:\n"
         "  --out DIR       output folder (default out/<case name>); an existing non-empty folder\n"
         "                  is refused unless --force\n"
         "  --threads N     worker threads (default: OMP_NUM_THREADS, else all hardware threads);\n"
         "                  the results do not depend on it\n"
         "  --restart FILE  continue an unsteady run from its checkpoint (OUT/checkpoint.bin);\n"
         "                  the folder may hold that run's outputs\n"
         "  --force         write into an existing output folder (files of the same name are replaced)\n"
         "\n"
         "exit status: 0 done; 1 internal or output error; 2 bad input (case file, grid, modes, command\n"
         "line); 3 the solution diverged; 4 not implemented yet\n";
}

namespace detail {

inline int parse_threads(std::string_view s) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 1 || v > 4096)
    throw usage_error("--threads " + std::string(s) + ": expected a thread count 1 .. 4096");
  return v;
}

/// A count 1 .. 1000000 for option `name`.
inline int parse_count(const std::string& name, std::string_view s) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < 1 || v > 1000000)
    throw usage_error(name + " " + std::string(s) + ": expected a count 1 .. 1000000");
  return v;
}

}  // namespace detail

/// \brief Parse the arguments after the program name; throws usage_error.
inline cli_options parse_command_line(std::span<const std::string> args) {
  cli_options o;
  if (args.empty()) throw usage_error("no command given");
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") {
    o.command = "help";
    return o;
  }
  if (first == "--version" || first == "-V") {
    o.command = "version";
    return o;
  }
  static const std::map<std::string, std::vector<std::string>, std::less<>> allowed{
      {"run", {"--out", "--threads", "--restart", "--force"}},
      {"check", {}},
      {"cla", {"--out", "--threads", "--force", "--wrt"}},
      {"grid", {"--out", "--force", "--blocks", "--case"}},
      {"list", {}},
  };
  const auto cmd = allowed.find(first);
  if (cmd == allowed.end())
    throw usage_error(first.rfind('-', 0) == 0 ? "unknown option " + first + " (a command comes first)"
                                              : "unknown command " + first +
                                                    "; expected run, check, cla, grid or list");
  o.command = first;
  std::vector<std::string> positional;
  std::vector<std::string> seen;
  for (std::size_t a = 1; a < args.size(); ++a) {
    std::string arg = args[a];
    if (arg == "--help" || arg == "-h") {
      o.command = "help";
      return o;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      positional.push_back(arg);
      continue;
    }
    std::optional<std::string> value;
    if (const auto eq = arg.find('='); eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg.resize(eq);
    }
    const auto& ok = cmd->second;
    if (std::find(ok.begin(), ok.end(), arg) == ok.end())
      throw usage_error(o.command + ": unknown option " + arg +
                        (ok.empty() ? std::string(" (it takes none)") : "; expected " + detail::one_of(ok, false)));
    if (std::find(seen.begin(), seen.end(), arg) != seen.end()) throw usage_error(arg + " given twice");
    seen.push_back(arg);
    if (arg == "--force") {
      if (value) throw usage_error("--force takes no value");
      o.force = true;
      continue;
    }
    if (!value) {
      if (a + 1 >= args.size()) throw usage_error(arg + " needs a value");
      value = args[++a];
    }
    if (value->empty()) throw usage_error(arg + " needs a non-empty value");
    if (arg == "--out") o.out = *value;
    else if (arg == "--threads") o.threads = detail::parse_threads(*value);
    else if (arg == "--restart") o.restart = *value;
    else if (arg == "--blocks") o.split_blocks = detail::parse_count(arg, *value);
    else if (arg == "--case") o.split_case = *value;
    else if (arg == "--wrt") {
      // NAME, or NAME:N for an input of one of several modes (mode_frequency:2)
      const auto colon = value->find(':');
      const std::string name = value->substr(0, colon);
      const auto r = std::find_if(sensitivity_inputs.begin(), sensitivity_inputs.end(),
                                  [&](const sensitivity_row& x) { return x.name == name; });
      if (r == sensitivity_inputs.end()) throw usage_error("--wrt " + *value + ": expected " + sensitivity_names());
      if (!r->indexed && colon != std::string::npos)
        throw usage_error("--wrt " + *value + ": " + name + " takes no mode number (expected " + name + ")");
      if (r->indexed) {
        const std::string_view n = colon == std::string::npos ? std::string_view() : std::string_view(*value).substr(colon + 1);
        const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), o.wrt_mode);
        if (n.empty() || ec != std::errc() || p != n.data() + n.size() || o.wrt_mode < 1)
          throw usage_error("--wrt " + *value + ": expected " + name + ":N, N the elastic mode (1, 2, ...)");
      }
      o.wrt = r->input;
    }
  }
  if (o.command == "grid") {
    if (positional.empty()) throw usage_error("grid needs a grid KIND");
    o.grid_kind = positional[0];
    if (o.grid_kind == "split") {
      if (positional.size() != 2)
        throw usage_error(std::string(positional.size() < 2 ? "grid split needs the input grid"
                                                            : "grid split: unexpected argument " + positional[2]) +
                          ": squall grid split IN --blocks N --out OUT [--case CASE.toml]");
      o.split_input = positional[1];
      if (o.split_blocks == 0) throw usage_error("grid split needs --blocks N");
      if (!o.out) throw usage_error("grid split needs --out OUT");
      return o;
    }
    if (o.split_blocks != 0 || o.split_case)
      throw usage_error("--blocks and --case belong to grid split (squall grid split IN --blocks N --out OUT)");
    for (std::size_t p = 1; p < positional.size(); ++p) {
      const auto eq = positional[p].find('=');
      if (eq == std::string::npos || eq == 0)
        throw usage_error("grid parameter " + positional[p] + ": expected key=value");
      if (!o.grid_params.emplace(positional[p].substr(0, eq), positional[p].substr(eq + 1)).second)
        throw usage_error("grid parameter " + positional[p].substr(0, eq) + " given twice");
    }
    if (!o.out) throw usage_error("grid needs --out FILE");
    return o;
  }
  const std::size_t max_pos = o.command == "list" ? 0 : 1;
  if (positional.size() > max_pos)
    throw usage_error(o.command + ": unexpected argument " + positional[max_pos]);
  if (!positional.empty()) o.case_spec = positional[0];
  if ((o.command == "check" || o.command == "cla") && o.case_spec.empty())
    throw usage_error(o.command + " needs a case file (CASE.toml or builtin:NAME)");
  return o;
}

}  // namespace squall::program
