#pragma once
/// \file
/// \brief main's part under MPI (built with SQUALL_MPI): `mpirun -np N squall run case.toml`
/// runs a steady case with the blocks over N ranks (ranks.hpp), rank 0 printing and
/// writing; without mpirun the program is a one-rank MPI process and runs as serial.
/// Ranks after 0 print nothing unless they are the lowest to fail before the run (their
/// messages are kept and printed then); an error inside the run ends every rank.

#include <iostream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "errors.hpp"
#include "ranks.hpp"
#include "run_squall.hpp"
#include "squall/mpi/mpi_comm.hpp"

namespace squall::program {

inline int run_cli_ranks(int argc, char** argv, std::ostream& out, std::ostream& err) {
  mpi_session mpi(&argc, &argv);
  auto comm = std::make_shared<mpi_block_comm>(MPI_COMM_WORLD);
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  if (comm->size() == 1) return run_squall(args, out, err);
  auto& r = ranks();
  r.rank = comm->rank();
  r.size = comm->size();
  r.comm = comm;
  r.vote = [](int status) {
    std::vector<int> all(std::size_t(ranks().size));
    MPI_Allgather(&status, 1, MPI_INT, all.data(), 1, MPI_INT, MPI_COMM_WORLD);
    return all;
  };
  std::ostringstream quiet_out, kept_err;
  const int status = run_squall(args, r.root() ? out : quiet_out, r.root() ? err : kept_err);
  if (r.in_run) {  // failed between enter and leave: the others wait in a collective
    if (!r.root()) std::cerr << kept_err.str();
    err.flush();
    MPI_Abort(MPI_COMM_WORLD, status == exit_ok ? exit_internal : status);
  }
  if (!r.voted) {
    r.statuses = r.vote(status);
    r.voted = true;
  }
  int first_failed = -1, worst = exit_ok;
  for (int p = 0; p < r.size; ++p)
    if (r.statuses[std::size_t(p)] != exit_ok) {
      if (first_failed < 0) first_failed = p;
      worst = std::max(worst, r.statuses[std::size_t(p)]);
    }
  if (!r.root() && r.rank == first_failed) std::cerr << kept_err.str();
  return status != exit_ok ? status : worst;
}

}  // namespace squall::program
