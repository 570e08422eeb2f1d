#pragma once
/// \file
/// \brief Threads over independent work items (the blocks of a multiblock grid) and
/// inside one block (parallel_team, parallel_parts, pipeline_flags: slabs of cells, the
/// LU-SGS pipeline) with OpenMP when the including program is compiled with -fopenmp,
/// serially otherwise.
///
/// Results never depend on the thread count: each item writes only its own data, and
/// the callers sum reductions (residual norms, forces) per item first, then serially in
/// item order (sum_in_order), so the rounding is the same for 1, 2 or 40 threads. Inside
/// a block every cell takes its terms in the serial order (residual.hpp, lusgs.hpp).
/// Without OpenMP the header compiles to plain loops (no pragma is seen, no warning).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <memory>
#include <numeric>
#include <span>
#include <thread>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

/// \brief Placed after a lambda's parameter list: its call operator is compiled once (not
/// inlined, and with GCC not cloned for constant arguments), so the serial path and every
/// thread of a parallel one run the same machine code. Floating-point contraction (FMA)
/// is chosen per compiled copy: two copies of one kernel may round differently in the
/// last bit (a complex product's imaginary part has two products to fuse), and then a
/// result would depend on the thread count.
#if defined(__GNUC__) && !defined(__clang__)
#define SQUALL_ONE_COPY __attribute__((noinline, noclone))
#elif defined(__GNUC__)
#define SQUALL_ONE_COPY __attribute__((noinline))
#else
#define SQUALL_ONE_COPY
#endif

namespace squall {

/// \brief Whether this translation unit was compiled with OpenMP.
inline constexpr bool openmp_enabled =
#ifdef _OPENMP
    true;
#else
    false;
#endif

/// \brief Threads a parallel loop will use (OpenMP's current setting; 1 without OpenMP).
inline int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// \brief Use n threads from now on (n >= 1; ignored without OpenMP).
inline void set_threads(int n) {
#ifdef _OPENMP
  if (n >= 1) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

/// \brief Whether a parallel loop started here would use more than one thread (OpenMP
/// on, more than one thread set, and not already inside a parallel region: loops nest
/// serially, so threads over blocks leave the loops inside a block serial).
inline bool parallel_available() {
#ifdef _OPENMP
  return omp_get_max_threads() > 1 && !omp_in_parallel();
#else
  return false;
#endif
}

/// \brief Fewest cells a parallel loop is started for (default 8192): a parallel region
/// costs a few microseconds on idle cores, but up to a scheduler time slice at every
/// barrier when a core is shared with other work, which made small test grids 20 times
/// slower on a loaded machine. Settable (tests set 0 to thread their small grids).
inline std::size_t& min_parallel_cells() {
  static std::size_t n = 8192;
  return n;
}

/// \brief Whether work on `cells` cells should take the threads here.
inline bool worth_threads(std::size_t cells) { return cells >= min_parallel_cells() && parallel_available(); }

/// \brief f(order[0]), f(order[1]), ... on the available threads, in any order and
/// concurrently; order must be a permutation of 0 .. order.size() - 1 (the first items
/// are started first: put the largest first for balance). An exception thrown by f is
/// rethrown after every item finished; of several, the one of the lowest item, so the
/// error a caller sees is the one a serial loop in item order would raise.
template <class F>
void parallel_for_each(std::span<const std::size_t> order, F&& f) {
  const std::size_t n = order.size();
#ifdef _OPENMP
  if (n > 1 && parallel_available()) {
    std::vector<std::exception_ptr> error(n);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t a = 0; a < std::ptrdiff_t(n); ++a) {
      const std::size_t item = order[std::size_t(a)];
      try {
        f(item);
      } catch (...) {
        error[item] = std::current_exception();
      }
    }
    for (const auto& e : error)
      if (e) std::rethrow_exception(e);
    return;
  }
#endif
  // serial: item order, so the first failing item throws first as well
  for (std::size_t item = 0; item < n; ++item) f(item);
}

/// \brief f(0) .. f(n - 1) on the available threads (see parallel_for_each).
template <class F>
void parallel_for(std::size_t n, F&& f) {
  if (n < 2 || !parallel_available()) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  parallel_for_each(std::span<const std::size_t>(order), f);
}

/// \brief f(t, n) on each thread t = 0 .. n - 1 of one parallel region of at most
/// max_team threads (n is the team OpenMP gave, which may be smaller), or f(0, 1) when no
/// parallel loop would thread here (see parallel_available). One region for a whole
/// kernel, instead of one per loop: a region costs a wake-up of the sleeping threads
/// (OMP_WAIT_POLICY=passive) and a barrier at its end. An exception thrown by f is
/// rethrown after every thread returned; of several, the lowest thread's. f must not
/// wait for another thread that may have thrown (see pipeline_flags::fail).
template <class F>
void parallel_team(int max_team, F&& f) {
#ifdef _OPENMP
  const int want = std::min(max_team, max_threads());
  if (want > 1 && parallel_available()) {
    std::vector<std::exception_ptr> error(static_cast<std::size_t>(want));
#pragma omp parallel num_threads(want)
    {
      const int t = omp_get_thread_num();
      try {
        f(t, omp_get_num_threads());
      } catch (...) {
        error[std::size_t(t)] = std::current_exception();
      }
    }
    for (const auto& e : error)
      if (e) std::rethrow_exception(e);
    return;
  }
#else
  (void)max_team;
#endif
  f(0, 1);
}

/// \brief Part t of n contiguous, nearly equal parts of [0, count): [first, second)
/// (the first count % n parts one item longer).
inline std::pair<int, int> even_part(int count, int n, int t) {
  const int q = count / n, r = count % n;
  const int lo = t * q + std::min(t, r);
  return {lo, lo + q + (t < r ? 1 : 0)};
}

/// \brief One progress counter per thread of a pipelined (wavefront) schedule, each on
/// its own 64-byte cache line (no false sharing between the threads' writes). Thread t
/// publishes how many of its steps are done (release); a thread that needs them waits
/// (acquire) by spinning a while, then yielding the core (the machine may be shared: a
/// waiter that only spun could keep the thread it waits for off the core).
class pipeline_flags {
 public:
  explicit pipeline_flags(int n) : m_flags(std::make_unique<flag[]>(std::size_t(n))) {}

  /// Steps 1 .. step of thread t are done: their writes are visible to a waiter.
  void publish(int t, int step) { m_flags[std::size_t(t)].done.store(step, std::memory_order_release); }
  /// Thread t failed (threw): every waiter goes on (the results are discarded).
  void fail(int t) { publish(t, fail_step); }
  /// Wait until thread t has done at least step steps (or failed).
  void wait(int t, int step) const {
    const auto& a = m_flags[std::size_t(t)].done;
    for (int spin = 0; a.load(std::memory_order_acquire) < step; ++spin) {
      if (spin < 4096) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      } else {
        std::this_thread::yield();
      }
    }
  }

 private:
  static constexpr int fail_step = 1 << 30;
  struct alignas(64) flag {
    std::atomic<int> done{0};
  };
  std::unique_ptr<flag[]> m_flags;
};

/// \brief f(first, second) over the parts of [0, count) (even_part) on the threads of
/// one region when `cells` is worth threads (worth_threads), else f(0, count): for loops
/// whose iterations are independent (each writes only its own cells), so the result is
/// the serial one on any thread count.
template <class F>
void parallel_parts(int count, std::size_t cells, F&& f) {
  if (count < 2 || !worth_threads(cells)) {
    f(0, count);
    return;
  }
  parallel_team(count, [&](int t, int n) {
    const auto [lo, hi] = even_part(count, n, t);
    if (lo < hi) f(lo, hi);
  });
}

/// \brief Items ordered by decreasing work (ties by index): the schedule of
/// parallel_for_each that keeps the threads busy to the end (longest processing time
/// first, Graham 1969).
inline std::vector<std::size_t> largest_first(std::span<const std::size_t> work) {
  std::vector<std::size_t> order(work.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
  return order;
}

/// \brief Sum of per-item partial sums in item order (the fixed-order reduction).
template <class T>
T sum_in_order(const std::vector<T>& partial) {
  T s{};
  for (const auto& x : partial) s += x;
  return s;
}

}  // namespace squall
