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

#include <algorithm>
#include <cstddef>

#include "squall/core/parallel.hpp"
#include "squall/mesh/block.hpp"

namespace squall {

/// \brief The faces d - 1/2 of block B by rows along i (the contiguous direction, for
/// batches): f(j, k, i0, i1) for the faces i0 <= i < i1 of row (j, k), the threads over
/// the outermost direction e other than d (above; serial for small blocks and inside a
/// parallel region, e.g. threads over blocks), so a cell takes its terms in the serial
/// order. Where the threads run over i (2D, faces along j) a row is split at multiples of
/// align (at least 64), a short last piece joined to the one before, so the batches
/// within a row stay those of the serial loop (for_each_batch's overlapping tail batch
/// included). (The thin-layer viscous residual's batches for d != 0, viscous.hpp, and
/// for_each_face_lines.)
template <int Dim, class Real, class F>
void for_each_face_row(const block<Dim, Real>& B, int d, int align, F&& f) {
  const int end[3] = {B.n(0) + (d == 0), B.n(1) + (d == 1), Dim == 3 ? B.n(2) + (d == 2) : 1};
  const int e = Dim == 3 ? (d == 2 ? 1 : 2) : (d == 1 ? 0 : 1);
  if (!worth_threads(B.n_interior())) {
    for (int k = 0; k < end[2]; ++k)
      for (int j = 0; j < end[1]; ++j) f(j, k, 0, end[0]);
    return;
  }
  if (e == 0) {  // 2D faces along j: rows depend on each other, chunks of i do not
    const int chunk = ((std::max(64, align) + align - 1) / align) * align;
    const int pieces = std::max(1, end[0] / chunk);  // the last one takes the rest
    parallel_for(std::size_t(pieces), [&](std::size_t m) {
      const int i0 = int(m) * chunk, i1 = int(m) + 1 == pieces ? end[0] : i0 + chunk;
      for (int j = 0; j < end[1]; ++j) f(j, 0, i0, i1);
    });
    return;
  }
  parallel_for(std::size_t(end[e]), [&](std::size_t m) {
    int lo[3] = {0, 0, 0}, hi[3] = {end[0], end[1], end[2]};
    lo[e] = int(m);
    hi[e] = int(m) + 1;
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int j = lo[1]; j < hi[1]; ++j) f(j, k, 0, end[0]);
  });
}

/// \brief Every face d - 1/2 of block B along d, one at a time: f(i, j, k, padded index),
/// the rows of for_each_face_row (align 1) from i0 upwards.
template <int Dim, class Real, class F>
void for_each_face_lines(const block<Dim, Real>& B, int d, F&& f) {
  for_each_face_row(B, d, 1, [&](int j, int k, int i0, int i1) {
    const std::ptrdiff_t p0 = B.idx(0, j, k);
    for (int i = i0; i < i1; ++i) f(i, j, k, p0 + i);
  });
}

}  // namespace squall
