#pragma once
/// \file
/// \brief The program's command line run in-process for the tests: status and output.

#include <sstream>
#include <string>
#include <vector>

#include "run_squall.hpp"

namespace squall::program::test {

struct cli_result {
  int status;
  std::string out, err;
};

/// \brief run_squall(args) with its two streams captured.
inline cli_result cli(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int s = run_squall(args, out, err);
  return {s, out.str(), err.str()};
}

}  // namespace squall::program::test
