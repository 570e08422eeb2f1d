#include <doctest/doctest.h>

#include <complex>
#include <vector>

#include "squall/core/simd_access.hpp"

using namespace squall;

// for_each_batch: every cell of [i0, i1) is a new lane of exactly one call,
// no call reaches outside the row, and a read-modify-write through simd_store_from
// adds each cell's term once (the overlapped lanes keep what the batch before stored).
template <class Real>
void check_rows() {
  constexpr int L = int(lanes_v<simd_t<Real>>);
  for (int i0 : {-1, 0, 3})
    for (int len = 0; len <= 3 * L + 1; ++len) {
      const int i1 = i0 + len, off = 8;  // storage index of cell i: i - i0 + off
      std::vector<int> fresh(std::size_t(len + 2 * off), 0), touched(fresh.size(), 0);
      std::vector<Real> sum(fresh.size(), Real(100.0));
      int batches = 0, singles = 0;
      for_each_batch<Real>(i0, i1, [&](auto tag, int i, int keep) {
        using T = decltype(tag);
        constexpr int n = int(lanes_v<T>);
        (n == 1 ? singles : batches) += 1;
        CHECK(keep >= 0);
        CHECK(keep < n);
        for (int l = 0; l < n; ++l) {
          touched[std::size_t(i - i0 + l + off)] += 1;
          if (l >= keep) fresh[std::size_t(i - i0 + l + off)] += 1;
        }
        // cell c's term is c + 1 (exact in double): sum = 100 + c + 1 once
        Real t[8] = {};
        for (int l = 0; l < n; ++l) t[l] = Real(double(i + l + 1));
        Real* p = sum.data() + (i - i0 + off);
        simd_store_from(p, simd_load<T>(p) + simd_load<T>(t), keep);
      });
      for (int c = i0 - off; c < i1 + off; ++c) {
        const std::size_t m = std::size_t(c - i0 + off);
        const bool in = c >= i0 && c < i1;
        CHECK(fresh[m] == (in ? 1 : 0));
        CHECK(touched[m] <= (in ? 2 : 0));
        CHECK(sum[m] == (in ? Real(100.0 + c + 1) : Real(100.0)));
      }
      if (L > 1 && len >= L) {  // the whole row in batches: one more than the full ones
        CHECK(singles == 0);
        CHECK(batches == (len + L - 1) / L);
      } else if (L > 1) {
        CHECK(batches == 0);
        CHECK(singles == len);
      }
    }
}

TEST_CASE("for_each_batch covers a row once, the tail as one overlapping batch") {
  check_rows<double>();
  check_rows<std::complex<double>>();
}

TEST_CASE("simd_store_from keeps the lanes below keep, complex parts included") {
  using B = simd_t<std::complex<double>>;
  constexpr int L = int(lanes_v<B>);
  for (int keep = 0; keep < L; ++keep) {
    std::vector<std::complex<double>> old(L), x(L);
    for (int l = 0; l < L; ++l) {
      old[std::size_t(l)] = {double(l), -double(l)};
      x[std::size_t(l)] = {10.0 + l, 20.0 + l};
    }
    auto out = old;
    simd_store_from(out.data(), simd_load<B>(x.data()), keep);
    for (int l = 0; l < L; ++l) CHECK(out[std::size_t(l)] == (l < keep ? old : x)[std::size_t(l)]);
  }
}
