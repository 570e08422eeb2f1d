/// \file
/// \brief The one translation unit that instantiates the command layer (run_squall.hpp).

#include "run_squall.hpp"

#include "cli.hpp"

namespace squall::program {

int run_squall(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  return run_cli(args, out, err);
}

}  // namespace squall::program
