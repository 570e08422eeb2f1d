/// \file
/// \brief The squall program: see cli.hpp (compiled once into squall_commands,
/// run_squall.hpp) and design.md. Built with MPI (SQUALL_MPI), `mpirun -np N squall run
/// case.toml` shares a steady run's blocks over N ranks (mpi_main.hpp); a run without
/// mpirun is serial either way.

#include <iostream>
#include <string>
#include <vector>

#include "run_squall.hpp"
#ifdef SQUALL_HAVE_MPI
#include "mpi_main.hpp"
#endif

int main(int argc, char** argv) {
  // progress lines reach a log file or pipe as they are written, not at exit
  std::cout << std::unitbuf;
#ifdef SQUALL_HAVE_MPI
  const int status = squall::program::run_cli_ranks(argc, argv, std::cout, std::cerr);
#else
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  const int status = squall::program::run_squall(args, std::cout, std::cerr);
#endif
  std::cout.flush();
  return status;
}
