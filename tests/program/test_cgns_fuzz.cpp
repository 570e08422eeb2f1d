// The CGNS reader's fuzz contract (tests/fuzz/fuzz_cgns_harness.hpp) replayed in every CI
// run with the project's compiler: seeded random inputs of the structure-aware target
// (CGNS files with wrong contents, written by cgnslib) and every input libFuzzer found
// bad (tests/fuzz/regressions/cgns/). Each must be read into valid blocks or refused with
// an input_error naming the file; anything else aborts the test.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "fuzz/fuzz_cgns_harness.hpp"

namespace fs = std::filesystem;

TEST_CASE("fuzz regressions: CGNS reader, seeded random structures and recorded inputs") {
  // no bytes: the common path, a valid 2D zone with a wall on every face
  CHECK(squall::fuzz::cgns_one(nullptr, 0));
  // a file written and read per input (ADF, one in eight HDF5: about 22 ms of CPU under
  // ASan, 90 ms with HDF5 only): 600 of them
  std::mt19937_64 rng(2026);
  int accepted = 0, refused = 0;
  for (int n = 0; n < 600; ++n) {
    std::vector<std::uint8_t> bytes(std::size_t(rng() % 160));
    for (auto& b : bytes) b = std::uint8_t(rng() & 0xff);
    (squall::fuzz::cgns_one(bytes.data(), bytes.size()) ? accepted : refused) += 1;
  }
  MESSAGE("random CGNS structures: " << accepted << " read, " << refused << " refused");
  // both sides of the contract are reached: valid grids are read, damaged ones refused
  CHECK(accepted > 30);  // 243 of 1500 measured
  CHECK(refused > 30);
  const fs::path d = fs::path(SQUALL_FUZZ_DIR) / "regressions" / "cgns";
  if (fs::exists(d))
    for (const auto& e : fs::directory_iterator(d)) {
      std::ifstream in(e.path(), std::ios::binary);
      const std::string b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      (void)squall::fuzz::cgns_one(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
    }
}
