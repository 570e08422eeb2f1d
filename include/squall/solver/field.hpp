#pragma once
/// \file
/// \brief Cell fields on a block's padded index space, structure of arrays: variable v
/// of every cell is contiguous, i fastest, so vector loads along i are plain loads.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <span>
#include <utility>

#include "squall/core/simd_access.hpp"
#include "squall/core/small_vector.hpp"

namespace squall {

namespace detail {

/// \brief An owning array of n Real on storage aligned to field_alignment(n) bytes: a
/// page (4096 B) for arrays of a page or more, a cache line (64 B) below. std::vector
/// gives glibc's 16 B, and where a large block lands (mmap'd at 16 B past a page, or
/// anywhere in the heap once glibc has raised its mmap threshold) then decides how the
/// arrays' addresses fall relative to each other modulo 4096 (bench/README.md, session 6).
template <class Real>
class aligned_array {
 public:
  static constexpr std::size_t page = 4096, line = 64;
  static std::size_t alignment(std::size_t n) { return n * sizeof(Real) >= page ? page : line; }

  aligned_array() = default;
  aligned_array(std::size_t n, const Real& init) : m_n(n) {
    if (n == 0) return;
    m_p = static_cast<Real*>(::operator new(n * sizeof(Real), std::align_val_t(alignment(n))));
    std::uninitialized_fill_n(m_p, n, init);
  }
  aligned_array(const aligned_array& o) : m_n(o.m_n) {
    if (m_n == 0) return;
    m_p = static_cast<Real*>(::operator new(m_n * sizeof(Real), std::align_val_t(alignment(m_n))));
    std::uninitialized_copy_n(o.m_p, m_n, m_p);
  }
  aligned_array(aligned_array&& o) noexcept : m_n(std::exchange(o.m_n, 0)), m_p(std::exchange(o.m_p, nullptr)) {}
  aligned_array& operator=(aligned_array o) noexcept {  // copy and swap
    std::swap(m_n, o.m_n);
    std::swap(m_p, o.m_p);
    return *this;
  }
  ~aligned_array() {
    if (!m_p) return;
    std::destroy_n(m_p, m_n);
    ::operator delete(m_p, std::align_val_t(alignment(m_n)));
  }

  std::size_t size() const { return m_n; }
  Real* data() { return m_p; }
  const Real* data() const { return m_p; }

 private:
  std::size_t m_n = 0;
  Real* m_p = nullptr;
};

}  // namespace detail

/// \brief N_vars scalars per padded cell, structure of arrays on aligned storage
/// (detail::aligned_array): variable v of padded cell p at data(v)[p].
template <class Real, std::size_t N>
class cell_field {
 public:
  cell_field() = default;
  explicit cell_field(std::size_t n_padded, Real init = Real(0.0)) : m_np(n_padded), m_data(N * n_padded, init) {}

  std::size_t size() const { return m_np; }
  Real* data(std::size_t v) { return m_data.data() + v * m_np; }
  const Real* data(std::size_t v) const { return m_data.data() + v * m_np; }
  Real& operator()(std::size_t v, std::ptrdiff_t p) { return m_data.data()[v * m_np + p]; }
  const Real& operator()(std::size_t v, std::ptrdiff_t p) const { return m_data.data()[v * m_np + p]; }

  svec<Real, N> get(std::ptrdiff_t p) const {
    svec<Real, N> s;
    for (std::size_t v = 0; v < N; ++v) s[v] = m_data.data()[v * m_np + p];
    return s;
  }
  void set(std::ptrdiff_t p, const svec<Real, N>& s) {
    for (std::size_t v = 0; v < N; ++v) m_data.data()[v * m_np + p] = s[v];
  }
  void fill(Real x) { std::fill_n(m_data.data(), m_data.size(), x); }
  /// \brief All N * size() values, variable by variable (checkpoints, comparisons).
  std::span<Real> raw() { return {m_data.data(), m_data.size()}; }
  std::span<const Real> raw() const { return {m_data.data(), m_data.size()}; }
  /// \brief Same size and every value equal (==: bitwise but for signed zeros and NaN).
  friend bool operator==(const cell_field& a, const cell_field& b) {
    return a.m_np == b.m_np && std::equal(a.raw().begin(), a.raw().end(), b.raw().begin());
  }

 private:
  std::size_t m_np = 0;
  detail::aligned_array<Real> m_data;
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
