// core/parallel.hpp: every item runs once on any thread count, the schedule is largest
// first, and of several failing items the lowest one's exception reaches the caller
// (the error a serial loop in item order raises).
#include <doctest/doctest.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "squall/core/parallel.hpp"

using namespace squall;

TEST_CASE("parallel_for runs every item once and rethrows the lowest item's error") {
  const int saved = max_threads();
  for (const int threads : {1, 2, 3}) {
    set_threads(threads);
    if (openmp_enabled) REQUIRE(max_threads() == threads);
    std::vector<int> hits(17, 0);
    parallel_for(hits.size(), [&](std::size_t i) { hits[i] += int(i) + 1; });
    for (std::size_t i = 0; i < hits.size(); ++i) CHECK(hits[i] == int(i) + 1);

    std::vector<int> done(9, 0);
    std::string what;
    try {
      parallel_for(done.size(), [&](std::size_t i) {
        if (i == 6 || i == 3 || i == 8) throw std::runtime_error("item " + std::to_string(i));
        done[i] = 1;
      });
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    CHECK(what == "item 3");
    // the serial loop stops at the first error; threads finish the other items
    CHECK(done[0] + done[1] + done[2] == 3);
  }
  set_threads(saved);
}

TEST_CASE("largest_first orders by decreasing work, ties by index") {
  const std::vector<std::size_t> work{5, 9, 5, 1, 9};
  const auto order = largest_first(work);
  CHECK(order == std::vector<std::size_t>{1, 4, 0, 2, 3});
  CHECK(sum_in_order(std::vector<double>{0.1, 0.2, 0.3}) == (0.1 + 0.2) + 0.3);
}

TEST_CASE("parallel_team, even_part and pipeline_flags: parts, team, ordered steps, errors") {
  const int saved = max_threads();
  // even_part: contiguous parts that cover [0, count), sizes differing by at most one
  for (const int count : {0, 1, 5, 7, 64})
    for (const int n : {1, 2, 3, 8}) {
      int next = 0;
      for (int t = 0; t < n; ++t) {
        const auto [lo, hi] = even_part(count, n, t);
        CHECK(lo == next);
        CHECK(hi - lo >= count / n);
        CHECK(hi - lo <= count / n + 1);
        next = hi;
      }
      CHECK(next == count);
    }
  for (const int threads : {1, 2, 3}) {
    CAPTURE(threads);
    set_threads(threads);
    std::vector<int> seen(3, 0);
    int team = 0;
    parallel_team(3, [&](int t, int n) {
      seen[std::size_t(t)] += 1;
      if (t == 0) team = n;
    });
    CHECK(team == (openmp_enabled ? threads : 1));
    for (int t = 0; t < 3; ++t) CHECK(seen[std::size_t(t)] == (t < team ? 1 : 0));
    // a wavefront as lusgs.hpp's: value(k, i) from value(k, i - 1) and value(k - 1, i),
    // items split over the threads, step k of thread t after thread t - 1's step k;
    // every value equals the serial recursion's (integers: any misordering changes them)
    const int steps = 40, items = 7;
    const auto at = [&](int k, int i) { return std::size_t(k * items + i); };
    std::vector<std::uint64_t> serial(std::size_t(steps * items)), piped(serial.size(), 0);
    for (int k = 0; k < steps; ++k)
      for (int i = 0; i < items; ++i)
        serial[at(k, i)] = (i > 0 ? serial[at(k, i - 1)] : 0) + (k > 0 ? serial[at(k - 1, i)] : 1);
    pipeline_flags done(3);
    parallel_team(3, [&](int t, int n) {
      const auto [lo, hi] = even_part(items, n, t);
      for (int k = 0; k < steps; ++k) {
        if (t > 0) done.wait(t - 1, k + 1);
        for (int i = lo; i < hi; ++i)
          piped[at(k, i)] = (i > 0 ? piped[at(k, i - 1)] : 0) + (k > 0 ? piped[at(k - 1, i)] : 1);
        done.publish(t, k + 1);
      }
    });
    CHECK(piped == serial);
    // a thread that throws releases the threads waiting for it (no hang), and the lowest
    // thread's error reaches the caller
    pipeline_flags fails(3);
    std::string what;
    try {
      parallel_team(3, [&](int t, int) {
        if (t > 0) fails.wait(t - 1, 10);
        fails.fail(t);
        throw std::runtime_error("thread " + std::to_string(t));
      });
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    CHECK(what == "thread 0");
  }
  set_threads(saved);
}
