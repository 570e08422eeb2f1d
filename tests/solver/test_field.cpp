/// \file
/// \brief cell_field's storage (solver/field.hpp): aligned to a page for a page or more,
/// to a cache line below; values, copies, moves and equality kept through it.

#include <doctest/doctest.h>

#include <complex>
#include <cstdint>
#include <utility>

#include "squall/solver/field.hpp"

using squall::cell_field;

namespace {
template <class T>
std::uintptr_t misalignment(const T* p, std::uintptr_t a) {
  return reinterpret_cast<std::uintptr_t>(p) % a;
}
}  // namespace

TEST_CASE("cell_field: page-aligned large fields, line-aligned small ones") {
  const cell_field<double, 5> big(68 * 68 * 68, 1.5), small(10, 2.0);
  CHECK(misalignment(big.data(0), 4096) == 0);
  CHECK(misalignment(small.data(0), 64) == 0);
  const cell_field<std::complex<double>, 4> cbig(3000);
  CHECK(misalignment(cbig.data(0), 4096) == 0);
  CHECK(big.raw().size() == 5 * big.size());
  CHECK(big(4, 68 * 68 * 68 - 1) == 1.5);
  CHECK(small(0, 0) == 2.0);
  CHECK(cbig(3, 2999) == std::complex<double>(0.0));
}

TEST_CASE("cell_field: copies are deep, moves leave an empty field, == compares values") {
  cell_field<double, 3> a(1000, 0.0);
  for (std::size_t v = 0; v < 3; ++v)
    for (std::ptrdiff_t p = 0; p < 1000; ++p) a(v, p) = double(v) * 1000.0 + double(p);
  cell_field<double, 3> b = a;
  CHECK(b == a);
  CHECK(b.data(0) != a.data(0));
  CHECK(misalignment(b.data(0), 64) == 0);
  b(2, 999) = -1.0;
  CHECK(b != a);
  CHECK(a(2, 999) == 2999.0);
  cell_field<double, 3> c = std::move(b);
  CHECK(c(2, 999) == -1.0);
  CHECK(b.raw().empty());  // NOLINT(bugprone-use-after-move): the moved-from state is specified
  c = a;
  CHECK(c == a);
  CHECK(cell_field<double, 3>(999) != cell_field<double, 3>(1000));
  a.fill(7.0);
  CHECK(a(1, 500) == 7.0);
}
