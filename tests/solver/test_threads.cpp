// Threads over blocks (core/parallel.hpp in steady_solver.hpp) give the same bits on
// any thread count: residual histories, forces and the flow field of a 3D multiblock
// case compared with == for 1, 2 and 3 threads (3 > the blocks' natural pairing, and
// more threads than this machine's 2 cores), steady and unsteady on a moving grid,
// inviscid and thin-layer viscous.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "squall/core/parallel.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/mesh/grid_motion.hpp"
#include "squall/mesh/split.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;

namespace {

/// The M 2 ramp of test_wedge in 3D (24 x 12 x 6 cells).
generated_grid<3> one_block() {
  ramp_spec sp;
  sp.ni = 24;
  sp.nj = 12;
  return compression_ramp_3d(sp, 6, 0.3);
}

/// The ramp cut into 7 blocks of unequal sizes (3 along x, 2 along y, the first piece
/// again along z), so the schedule has to balance them: threads over blocks.
generated_grid<3> seven_blocks() {
  auto g = split_block(one_block(), 0, 0, 3);
  for (int b = 2; b >= 0; --b) g = split_block(g, b, 1, 2);
  return split_block(g, 0, 2, 2);
}

struct run_record {
  std::vector<double> residuals;
  std::vector<force_coefficients<double>> forces;
  std::vector<std::vector<double>> q;  ///< final conserved state, per block (raw storage)
};

enum class run_kind { steady, viscous, moving };

run_record run(const generated_grid<3>& g, int threads, run_kind kind, int n) {
  set_threads(threads);
  if (openmp_enabled) REQUIRE(max_threads() == threads);
  discretisation disc;
  disc.flux = flux_type::roe;
  steady_settings st;
  st.cfl = 20.0;
  euler_solver<3> s(g.blocks, g.patches, {2.0, 0.0}, disc, st);
  if (kind == run_kind::viscous) {
    viscous_settings v;
    v.model = viscous_model::turbulent;  // Baldwin-Lomax per block too
    v.reynolds = 1e5;
    s.set_viscous(v);
  }
  reference_values<3> ref;
  run_record r;
  if (kind == run_kind::moving) {
    svec<double, 3> c{1.0, 0.0, 0.0};
    s.set_motion(harmonic_pitch<3>(0.0, 0.02, 2.0, c));
    for (int it = 0; it < n; ++it) {
      r.residuals.push_back(s.physical_step(0.05, 3, 0.5));
      r.forces.push_back(s.forces(ref));
    }
  } else {
    for (int it = 0; it < n; ++it) {
      r.residuals.push_back(s.iterate());
      r.forces.push_back(s.forces(ref, false));
    }
  }
  for (std::size_t b = 0; b < s.blocks().size(); ++b)
    r.q.emplace_back(s.q(b).raw().begin(), s.q(b).raw().end());
  return r;
}

void check_same(const run_record& a, const run_record& b) {
  REQUIRE(a.residuals.size() == b.residuals.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.residuals.size(); ++i) {
    differ += a.residuals[i] != b.residuals[i];
    differ += a.forces[i].CL != b.forces[i].CL || a.forces[i].CD != b.forces[i].CD ||
              a.forces[i].CM != b.forces[i].CM || a.forces[i].CY != b.forces[i].CY;
  }
  CHECK(differ == 0);
  CHECK(a.q == b.q);
}

void check_thread_counts(const generated_grid<3>& g) {
  const int saved = max_threads();
  const std::size_t saved_min = min_parallel_cells();
  min_parallel_cells() = 0;  // thread these small grids (1728 cells) too
  for (const auto kind : {run_kind::steady, run_kind::viscous, run_kind::moving}) {
    const int n = kind == run_kind::moving ? 6 : 40;
    const auto one = run(g, 1, kind, n);
    // the run does something: the residual falls and the ramp carries a force
    CHECK(one.residuals.back() < 0.5 * one.residuals.front());
    CHECK(std::fabs(one.forces.back().CY) > 1e-3);
    for (const int threads : {2, 3}) {
      CAPTURE(threads);
      CAPTURE(int(kind));
      check_same(one, run(g, threads, kind, n));
    }
  }
  set_threads(saved);
  min_parallel_cells() = saved_min;
}

}  // namespace

TEST_CASE("a 3D multiblock run gives the same bits on 1, 2 and 3 threads") {
  const auto g = seven_blocks();
  REQUIRE(g.blocks.size() == 7);
  check_thread_counts(g);  // threads over blocks
}

TEST_CASE("threads inside blocks give the same bits as one thread") {
  // fewer blocks than threads: the residual and cell passes by slabs, LU-SGS pipelined
  SUBCASE("one block") { check_thread_counts(one_block()); }
  SUBCASE("two blocks") { check_thread_counts(split_block(one_block(), 0, 1, 2)); }
}

TEST_CASE("a divergence on several threads names the first block, as the serial run") {
  const auto g = seven_blocks();
  const int saved = max_threads();
  const std::size_t saved_min = min_parallel_cells();
  min_parallel_cells() = 0;
  std::vector<int> where;
  std::vector<std::string> messages;
  for (const int threads : {1, 2, 3}) {
    set_threads(threads);
    steady_settings st;
    st.cfl = st.cfl_start = 1000.0;
    euler_solver<3> s(g.blocks, g.patches, {2.0, 0.0}, discretisation{}, st);
    // a strong expansion (two cells flying apart at low pressure) in blocks 3 and 6: the
    // first update at CFL 1000 (no ramp) makes the pressure negative there
    for (const std::size_t b : {std::size_t(5), std::size_t(2)}) {
      s.each_cell(b, [&](std::ptrdiff_t p, int i, int j, int k) {
        if ((i == 1 || i == 2) && j == 1 && k == 1) {
          auto w = s.free_stream().primitive(s.gas());
          w[1] = i == 1 ? -3.0 : 3.0;
          w[4] *= 1e-3;
          s.q(b).set(p, s.gas().to_conservative<3>(w));
        }
      });
    }
    int block = -1;
    std::string what;
    try {
      for (int it = 0; it < 5; ++it) s.iterate();
    } catch (const divergence_error& e) {
      block = e.block;
      what = e.what();
    }
    MESSAGE(threads << " threads: " << what);
    where.push_back(block);
    messages.push_back(what);
  }
  CHECK(where[0] == 2);
  CHECK(where[1] == where[0]);
  CHECK(where[2] == where[0]);
  CHECK(messages[1] == messages[0]);
  CHECK(messages[2] == messages[0]);
  set_threads(saved);
  min_parallel_cells() = saved_min;
}
