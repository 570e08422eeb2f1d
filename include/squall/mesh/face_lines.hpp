#pragma once
/// \file
/// \brief The faces of a block along one direction, visited line by line on the threads
/// (core/parallel.hpp) so that a face loop that adds each face's flux to its two cells
/// gives the same bits on any thread count.
///
/// A face along d touches the two cells of its line along d, so lines are independent;
/// the outer, threaded loop runs over a direction e != d, and inside one value of e the
/// faces are visited in the serial order (k, j, i nesting). Every cell then takes its
/// terms in the same order as in the plain triple loop: the results equal the serial
/// ones bit for bit, whatever the thread count.

#include <cstddef>

#include "squall/core/parallel.hpp"
#include "squall/mesh/block.hpp"

namespace squall {

/// \brief Every face d - 1/2 of block B along d: f(i, j, k, padded index), lines across d
/// on the threads (serial for small blocks and inside a parallel region, e.g. threads
/// over blocks).
template <int Dim, class Real, class F>
void for_each_face_lines(const block<Dim, Real>& B, int d, F&& f) {
  const int end[3] = {B.n(0) + (d == 0), B.n(1) + (d == 1), Dim == 3 ? B.n(2) + (d == 2) : 1};
  // the outermost direction other than d: k (j for faces along k); 2D: j (i for faces along j)
  const int e = Dim == 3 ? (d == 2 ? 1 : 2) : (d == 1 ? 0 : 1);
  if (!worth_threads(B.n_interior())) {
    for (int k = 0; k < end[2]; ++k)
      for (int j = 0; j < end[1]; ++j)
        for (int i = 0; i < end[0]; ++i) f(i, j, k, B.idx(i, j, k));
    return;
  }
  parallel_for(std::size_t(end[e]), [&](std::size_t m) {
    int lo[3] = {0, 0, 0}, hi[3] = {end[0], end[1], end[2]};
    lo[e] = int(m);
    hi[e] = int(m) + 1;
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int j = lo[1]; j < hi[1]; ++j)
        for (int i = lo[0]; i < hi[0]; ++i) f(i, j, k, B.idx(i, j, k));
  });
}

}  // namespace squall
