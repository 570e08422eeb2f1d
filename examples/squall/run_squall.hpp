#pragma once
/// \file
/// \brief The squall command line as one compiled function (run_squall.cpp, library
/// squall_commands): the program and its tests link it instead of compiling the whole
/// command layer (cli.hpp and every run path, solver instantiations for double and
/// complex) into each translation unit.

#include <ostream>
#include <span>
#include <string>

namespace squall::program {

/// \brief run_cli of cli.hpp: carries out `squall ARGS...` (args without the program
/// name) and returns the exit status of errors.hpp.
int run_squall(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace squall::program
