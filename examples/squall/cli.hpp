#pragma once
/// \file
/// \brief run_cli: carries out a command line parsed by command_line.hpp and turns every
/// error into its exit status (errors.hpp).

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <exception>
#include <filesystem>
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
#include "command_line.hpp"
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

namespace squall::program {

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
  } catch (const std::exception& e) {
    const auto r = report_of(e);
    err << r.prefix << e.what() << "\n";
    if (dynamic_cast<const usage_error*>(&e)) err << "run `squall --help` for the command line\n";
    return r.status;
  }
}

}  // namespace squall::program
