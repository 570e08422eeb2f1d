#pragma once
/// \file
/// \brief The command line of design.md: parsing into cli_options, and run_cli, which
/// carries a command out and turns every error into its exit status (errors.hpp).

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <charconv>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "atomic_file.hpp"
#include "builtin_cases.hpp"
#include "case_checks.hpp"
#include "case_parser.hpp"
#include "case_summary.hpp"
#include "errors.hpp"
#include "grid_check.hpp"
#include "grid_split.hpp"
#include "make_grid.hpp"
#include "run_cla.hpp"
#include "run_log.hpp"
#include "run_options.hpp"
#include "ranks.hpp"
#include "run_steady.hpp"
#include "run_sweep.hpp"
#include "run_unsteady.hpp"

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

namespace detail {

inline void print_warnings(const case_config& cfg, std::ostream& err) {
  for (const auto& w : cfg.warnings) err << "squall: warning: " << w << "\n";
}

/// \brief The case name outputs are filed under: file stem, or the builtin's name.
inline std::string case_name(std::string_view spec) {
  if (spec.substr(0, builtin_prefix.size()) == builtin_prefix) return std::string(spec.substr(builtin_prefix.size()));
  return std::filesystem::path(spec).stem().string();
}

/// \brief Parse and check a case and prepare its output folder.
inline case_config prepare_run(const cli_options& o, const std::string& spec, const std::string& suffix,
                               run_options& ro, std::ostream& err) {
  case_config cfg = load_case(spec);
  print_warnings(cfg, err);
  check_input_files(cfg);
  if (cfg.run.analysis == analysis_kind::unsteady) check_gust_inputs(cfg);
  if (o.restart) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(*o.restart, ec))
      throw input_error(o.restart->string(), "", "--restart: checkpoint file not found");
    ro.restart = *o.restart;
  }
  ro.out_dir = o.out ? *o.out : std::filesystem::path("out") / (case_name(spec) + suffix);
  ro.threads = o.threads;
  // --threads N, else OpenMP's default (OMP_NUM_THREADS, or every hardware thread);
  // results are the same on any count (core/parallel.hpp)
  if (ro.threads > 0) set_threads(ro.threads);
  ro.force = o.force;
  if (ro.restart && cfg.run.analysis != analysis_kind::unsteady)
    throw input_error(ro.restart->string(), "",
                      "--restart: checkpoints belong to unsteady runs ([run] analysis = \"unsteady\"), and " +
                          cfg.source + " is not one");
  if (ranks().size > 1 && (cfg.run.analysis == analysis_kind::unsteady || o.command == "cla"))
    throw input_error(cfg.source, "[run] analysis", "only steady runs and alpha sweeps share their blocks over MPI ranks; run this case "
                      "without mpirun (or with -np 1)");
  // a restart continues in the folder of the run it restarts (usually the checkpoint's);
  // under mpirun rank 0 prepares it (the others write nothing)
  if (ranks().root()) prepare_output_dir(ro.out_dir, ro.force || ro.restart.has_value());
  return cfg;
}

inline int dispatch(const cli_options& o, std::ostream& out, std::ostream& err) {
  if (o.command == "help") {
    out << usage_text();
    return exit_ok;
  }
  if (o.command == "version") {
    out << "squall " SQUALL_VERSION "\n";
    return exit_ok;
  }
  if (o.command == "list") {
    for (const auto& b : builtin_registry()) out << builtin_prefix << b.name << "  " << b.description << "\n";
    if (builtin_registry().empty()) err << "squall: no built-in cases yet\n";
    return exit_ok;
  }
  if (o.command == "check") {
    const case_config cfg = load_case(o.case_spec);
    print_warnings(cfg, err);
    check_input_files(cfg);
    if (cfg.run.analysis == analysis_kind::unsteady) check_gust_inputs(cfg);
    print_case_summary(cfg, out);
    check_grid(cfg, out);
    out << "ok: " << cfg.source << " is a valid case\n";
    return exit_ok;
  }
  if (o.command == "run") {
    std::string spec = o.case_spec;
    if (spec.empty()) {
      if (!find_builtin(default_builtin_case))
        throw not_implemented_error("the embedded default case (builtin:" + std::string(default_builtin_case) +
                                    ") is not built in yet; give a case file");
      spec = std::string(builtin_prefix) + std::string(default_builtin_case);
    }
    run_options ro;
    const case_config cfg = prepare_run(o, spec, "", ro, err);
    // the progress line: only on the console, and only when it is a terminal
    if (&out == &std::cout && ::isatty(STDOUT_FILENO) == 1 && ranks().root()) ro.terminal = &std::cout;
    return with_run_log(out, ro.out_dir, ranks().root(), ro.restart.has_value(), [&](std::ostream& log) {
      switch (cfg.run.analysis) {
        case analysis_kind::steady: return run_steady(cfg, ro, log);
        case analysis_kind::alpha_sweep: return run_alpha_sweep(cfg, ro, log);
        case analysis_kind::unsteady: break;
      }
      return run_unsteady(cfg, ro, log);
    });
  }
  if (o.command == "cla") {
    run_options ro;
    ro.wrt = o.wrt;
    ro.mode = o.wrt_mode;
    const std::string suffix = o.wrt == sensitivity_input::alpha
                                   ? std::string("-cla")
                                   : "-cla-" + std::string(sensitivity_of(o.wrt).name) +
                                         (o.wrt_mode > 0 ? std::to_string(o.wrt_mode) : std::string());
    const case_config cfg = prepare_run(o, o.case_spec, suffix, ro, err);
    return with_run_log(out, ro.out_dir, ranks().root(), ro.restart.has_value(), [&](std::ostream& log) { return run_cla(cfg, ro, log); });
  }
  if (o.command == "grid") {
    std::error_code ec;
    if (std::filesystem::exists(*o.out, ec) && !o.force)
      throw input_error(o.out->string(), "", "--out: the file exists; add --force to replace it");
    if (o.grid_kind == "split") return split_grid_file(o.split_input, o.split_blocks, o.split_case, *o.out, o.force, out);
    return make_grid(o.grid_kind, o.grid_params, *o.out, out);
  }
  throw usage_error("unknown command " + o.command);
}

}  // namespace detail

/// \brief Carry out the command line `args` (without the program name): results and
/// progress on `out`, messages on `err`; returns the exit status (errors.hpp).
inline int run_cli(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << usage_text();
    return exit_bad_input;
  }
  try {
    return detail::dispatch(parse_command_line(args), out, err);
  } catch (const usage_error& e) {
    err << "squall: " << e.what() << "\nrun `squall --help` for the command line\n";
    return exit_bad_input;
  } catch (const squall::input_error& e) {
    err << "squall: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const diverged_error& e) {
    err << "squall: diverged: " << e.what() << "\n";
    return exit_diverged;
  } catch (const not_implemented_error& e) {
    err << "squall: not implemented yet: " << e.what() << "\n";
    return exit_not_implemented;
  } catch (const std::exception& e) {
    err << "squall: internal error: " << e.what() << "\n";
    return exit_internal;
  }
}

}  // namespace squall::program
