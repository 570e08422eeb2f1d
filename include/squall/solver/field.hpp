#pragma once
/// \file
/// \brief Cell fields on a block's padded index space, structure of arrays: variable v
/// of every cell is contiguous, i fastest, so vector loads along i are plain loads.

#include <cstddef>
#include <vector>

#include "squall/core/simd_access.hpp"
#include "squall/core/small_vector.hpp"

namespace squall {

/// \brief N_vars scalars per padded cell.
template <class Real, std::size_t N>
class cell_field {
 public:
  cell_field() = default;
  explicit cell_field(std::size_t n_padded, Real init = Real(0.0))
      : m_np(n_padded), m_data(N * n_padded, init) {}

  std::size_t size() const { return m_np; }
  Real* data(std::size_t v) { return m_data.data() + v * m_np; }
  const Real* data(std::size_t v) const { return m_data.data() + v * m_np; }
  Real& operator()(std::size_t v, std::ptrdiff_t p) { return m_data[v * m_np + p]; }
  const Real& operator()(std::size_t v, std::ptrdiff_t p) const { return m_data[v * m_np + p]; }

  svec<Real, N> get(std::ptrdiff_t p) const {
    svec<Real, N> s;
    for (std::size_t v = 0; v < N; ++v) s[v] = m_data[v * m_np + p];
    return s;
  }
  void set(std::ptrdiff_t p, const svec<Real, N>& s) {
    for (std::size_t v = 0; v < N; ++v) m_data[v * m_np + p] = s[v];
  }
  void fill(Real x) { std::fill(m_data.begin(), m_data.end(), x); }
  std::vector<Real>& raw() { return m_data; }
  const std::vector<Real>& raw() const { return m_data; }

 private:
  std::size_t m_np = 0;
  std::vector<Real> m_data;
};

/// \brief The N values of lanes_v<T> consecutive cells from padded index p (a batch per
/// variable for T a batch: structure of arrays, so each is one contiguous load).
template <class T, class Real, std::size_t N>
svec<T, N> load_cells(const cell_field<Real, N>& f, std::ptrdiff_t p) {
  svec<T, N> s;
  for (std::size_t v = 0; v < N; ++v) s[v] = simd_load<T>(f.data(v) + p);
  return s;
}

/// \brief Store the N values of lanes_v<T> consecutive cells from padded index p.
template <class T, class Real, std::size_t N>
void store_cells(cell_field<Real, N>& f, std::ptrdiff_t p, const svec<T, N>& s) {
  for (std::size_t v = 0; v < N; ++v) simd_store(f.data(v) + p, s[v]);
}

}  // namespace squall
