/// \file
/// \brief Benchmarks of the inviscid fluxes (flux/roe.hpp, hllew.hpp, modified_hllew.hpp)
/// and the MUSCL face reconstruction (flux/muscl.hpp) in 3D, for double and
/// xsimd::batch<double>, over 4096 faces stored structure-of-arrays (one contiguous array
/// per variable, as a block stores them along i). Reports faces per second (items) and the
/// bytes streamed (inputs read + fluxes written); and each kernel's floating-point
/// operations per face (the same source instantiated with the counting scalar of
/// flop_count.hpp), its GFLOP/s and the fraction of the machine's FMA peak
/// (machine_peak.hpp) that is.

// first: the counting scalar's overloads must precede the kernels (flop_count.hpp)
#include "flop_count.hpp"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>
#include <xsimd/xsimd.hpp>

#include "squall/flux/hllew.hpp"
#include "squall/flux/modified_hllew.hpp"
#include "squall/flux/muscl.hpp"
#include "squall/flux/numerical_flux.hpp"
#include "squall/flux/roe.hpp"
#include "machine_peak.hpp"

namespace {

using namespace squall;

constexpr std::size_t n_faces = 4096;
constexpr int dim = 3;
constexpr std::size_t nv = n_vars<dim>;

using array_d = std::vector<double, xsimd::aligned_allocator<double>>;

template <class T>
T load_value(const double* p) {
  if constexpr (is_batch_v<T>)
    return T::load_aligned(p);
  else
    return *p;
}
template <class T>
void store_value(double* p, const T& x) {
  if constexpr (is_batch_v<T>)
    x.store_aligned(p);
  else
    *p = x;
}

/// \brief SoA face data: left/right primitive states, area vectors, s_dot, fluxes out.
struct face_data {
  std::vector<array_d> wl, wr, S, f;
  array_d s_dot;

  face_data()
      : wl(nv, array_d(n_faces)),
        wr(nv, array_d(n_faces)),
        S(dim, array_d(n_faces)),
        f(nv, array_d(n_faces)),
        s_dot(n_faces) {
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < n_faces; ++i) {
      // Mixed subsonic/supersonic faces, with density and entropy jumps so that the
      // modified HLLEW visits its Roe, blended and HLLEW regimes.
      const double rho = 1.0 + 0.4 * u(gen);
      const double p = 0.7 + 0.2 * u(gen);
      wl[0][i] = rho;
      wr[0][i] = rho * (1.0 + 0.1 * u(gen));
      wl[nv - 1][i] = p;
      wr[nv - 1][i] = p * (1.0 + 0.1 * u(gen));
      for (int d = 0; d < dim; ++d) {
        const double v = (d == 0 ? 1.0 : 0.0) + 0.8 * u(gen);
        wl[1 + d][i] = v;
        wr[1 + d][i] = v + 0.1 * u(gen);
        S[d][i] = (d == 0 ? 1.0 : 0.0) + 0.5 * u(gen);
      }
      s_dot[i] = 0.05 * u(gen);
    }
  }

  template <class T>
  void load_face(std::size_t i, state<T, dim>& l, state<T, dim>& r, vec<T, dim>& s, T& sd) const {
    for (std::size_t k = 0; k < nv; ++k) {
      l[k] = load_value<T>(&wl[k][i]);
      r[k] = load_value<T>(&wr[k][i]);
    }
    for (int d = 0; d < dim; ++d) s[d] = load_value<T>(&S[d][i]);
    sd = load_value<T>(&s_dot[i]);
  }
};

face_data& data() {
  static face_data d;
  return d;
}

template <int Dim, class T, flux_type F>
state<T, Dim> flux_of(const ideal_gas& gas, const state<T, Dim>& wl, const state<T, Dim>& wr, const vec<T, Dim>& S,
                      const T& sd) {
  if constexpr (F == flux_type::roe)
    return roe_flux<Dim>(gas, wl, wr, S, sd);
  else if constexpr (F == flux_type::hllew)
    return hllew_flux<Dim>(gas, wl, wr, S, sd);
  else
    return modified_hllew_flux<Dim>(gas, wl, wr, S, sd);
}

/// \brief The operations of one face, the mean over the benchmark's faces (every face
/// takes the same operations: the kernels are branch-free in the scalar type).
template <flux_type F>
flop_tally flux_tally() {
  const face_data& d = data();
  const ideal_gas gas;
  flop_counter() = {};
  for (std::size_t i = 0; i < n_faces; ++i) {
    state<counted, dim> wl, wr;
    vec<counted, dim> S;
    counted sd;
    d.load_face(i, wl, wr, S, sd);
    benchmark::DoNotOptimize(flux_of<dim, counted, F>(gas, wl, wr, S, sd));
  }
  return flop_counter();
}

/// \brief Counters from a kernel's operation count: FLOPs and library calls per face,
/// GFLOP/s at the measured rate, and the fraction of this build's FMA peak.
void set_flop_counters(benchmark::State& st, const flop_tally& t, std::size_t faces_per_iteration,
                       std::size_t faces_counted) {
  const double per_face = double(t.flops()) / double(faces_counted);
  const double total = per_face * double(st.iterations()) * double(faces_per_iteration);
  st.counters["flops_per_face"] = per_face;
  if (t.calls) st.counters["calls_per_face"] = double(t.calls) / double(faces_counted);
  st.counters["GFLOP_per_s"] = benchmark::Counter(total * 1e-9, benchmark::Counter::kIsRate);
  st.counters["fraction_of_peak"] = benchmark::Counter(total / bench::fma_peak_flops(), benchmark::Counter::kIsRate);
}

template <class T, flux_type F>
void bm_flux(benchmark::State& st) {
  const flop_tally ops = flux_tally<F>();
  face_data& d = data();
  const ideal_gas gas;
  for (auto _ : st) {
    for (std::size_t i = 0; i < n_faces; i += lanes_v<T>) {
      state<T, dim> wl, wr;
      vec<T, dim> S;
      T sd;
      d.load_face(i, wl, wr, S, sd);
      const state<T, dim> f = flux_of<dim, T, F>(gas, wl, wr, S, sd);
      for (std::size_t k = 0; k < nv; ++k) store_value(&d.f[k][i], f[k]);
    }
    benchmark::DoNotOptimize(d.f[0].data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * n_faces));
  st.SetBytesProcessed(
      static_cast<std::int64_t>(st.iterations() * n_faces * (2 * nv + dim + 1 + nv) * 8));
  set_flop_counters(st, ops, n_faces, n_faces);
}

/// \brief MUSCL's operations for the faces of one line of cells (as bm_muscl runs it).
flop_tally muscl_tally(std::size_t& faces) {
  const auto& q = data().wl;
  flop_counter() = {};
  faces = 0;
  for (std::size_t i = 1; i + 2 < n_faces; ++i, ++faces) {
    state<counted, dim> wm1, w0, w1, w2, wl, wr;
    for (std::size_t k = 0; k < nv; ++k) wm1[k] = q[k][i - 1], w0[k] = q[k][i], w1[k] = q[k][i + 1], w2[k] = q[k][i + 2];
    muscl_face<dim>(limiter_type::van_albada, 1.0 / 3.0, wm1, w0, w1, w2, wl, wr);
    benchmark::DoNotOptimize(wl);
    benchmark::DoNotOptimize(wr);
  }
  return flop_counter();
}

/// \brief MUSCL (kappa = 1/3, van Albada) face states from a line of cells: face i uses
/// cells i-1..i+2 of one SoA line (periodic wrap), as the residual sweep along i does.
template <class T>
void bm_muscl(benchmark::State& st) {
  face_data& d = data();
  const std::size_t L = lanes_v<T>;
  std::vector<array_d>& q = d.wl;  // reuse the left states as cell values
  std::vector<array_d> out_l(nv, array_d(n_faces)), out_r(nv, array_d(n_faces));
  for (auto _ : st) {
    for (std::size_t i = L; i + 2 * L < n_faces; i += L) {
      state<T, dim> wm1, w0, w1, w2, wl, wr;
      for (std::size_t k = 0; k < nv; ++k) {
        // Unaligned neighbours: a batch of faces i..i+L-1 needs cells shifted by -1, +1, +2.
        if constexpr (is_batch_v<T>) {
          wm1[k] = T::load_unaligned(&q[k][i - 1]);
          w0[k] = T::load_aligned(&q[k][i]);
          w1[k] = T::load_unaligned(&q[k][i + 1]);
          w2[k] = T::load_unaligned(&q[k][i + 2]);
        } else {
          wm1[k] = q[k][i - 1];
          w0[k] = q[k][i];
          w1[k] = q[k][i + 1];
          w2[k] = q[k][i + 2];
        }
      }
      muscl_face<dim>(limiter_type::van_albada, 1.0 / 3.0, wm1, w0, w1, w2, wl, wr);
      for (std::size_t k = 0; k < nv; ++k) {
        store_value(&out_l[k][i], wl[k]);
        store_value(&out_r[k][i], wr[k]);
      }
    }
    benchmark::DoNotOptimize(out_l[0].data());
    benchmark::DoNotOptimize(out_r[0].data());
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * (n_faces - 3 * L)));
  std::size_t counted_faces = 0;
  const flop_tally ops = muscl_tally(counted_faces);
  set_flop_counters(st, ops, n_faces - 3 * L, counted_faces);
}

using batch = xsimd::batch<double>;

BENCHMARK_TEMPLATE(bm_flux, double, flux_type::roe);
BENCHMARK_TEMPLATE(bm_flux, batch, flux_type::roe);
BENCHMARK_TEMPLATE(bm_flux, double, flux_type::hllew);
BENCHMARK_TEMPLATE(bm_flux, batch, flux_type::hllew);
BENCHMARK_TEMPLATE(bm_flux, double, flux_type::modified_hllew);
BENCHMARK_TEMPLATE(bm_flux, batch, flux_type::modified_hllew);
BENCHMARK_TEMPLATE(bm_muscl, double);
BENCHMARK_TEMPLATE(bm_muscl, batch);

}  // namespace
