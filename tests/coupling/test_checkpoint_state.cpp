// Checkpoint and restart of unsteady runs (issue 5, item 5): a run checkpointed at step
// k and continued by a fresh solver from the file reproduces the uninterrupted run bit
// for bit (compared with ==), for the airplane held still and for direct plunge
// coupling (a moving grid), in a harmonic gust; mismatched checkpoints are refused.
#include <doctest/doctest.h>

#include <filesystem>
#include <vector>

#include "squall/coupling/checkpoint_state.hpp"
#include "squall/gust/gust_field.hpp"
#include "squall/gust/profiles.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/mesh/split.hpp"

using namespace squall;

namespace {

generated_grid<2> one_block_grid() {
  naca_ogrid_spec sp;
  sp.n_around = 32;
  sp.n_normal = 12;
  sp.farfield = 10.0;
  sp.first_cell = 1e-2;
  return naca4_ogrid(naca4::from_digits("0012"), sp);
}
// two blocks, so the per-block layout and the interface halos are exercised
generated_grid<2> small_grid() { return split_block(one_block_grid(), 0, 0, 2); }

euler_solver<2> fresh_solver(const generated_grid<2>& g) {
  steady_settings st;
  st.cfl = 50.0;
  return euler_solver<2>(g.blocks, g.patches, {0.5, 2.0 * M_PI / 180.0}, discretisation{}, st);
}

void add_gust(euler_solver<2>& s) {
  const auto field = make_gust_field<2>(harmonic_gust<double>{0.02, 0.8}, 2.0 * M_PI / 180.0, -1.0, {0.25, 0.0});
  s.set_gust([field](const svec<double, 2>& x, double t) { return field.velocity(x, t); });
}

struct record {
  std::vector<double> cl, cm, z, zdot;
  bool operator==(const record&) const = default;
};

reference_values<2> reference() {
  reference_values<2> r;
  r.moment_centre = {0.25, 0.0};
  return r;
}

/// Steps from..to of the fixed airplane or the direct coupling, recording each step.
void advance(euler_solver<2>& flow, direct_plunge_coupling<2>* c, int from, int to, record& rec) {
  const auto ref = reference();
  for (int n = from; n < to; ++n) {
    if (c) {
      c->step(0.1, 3, 0.5);
      rec.cl.push_back(c->coefficients().CL);
      rec.cm.push_back(c->coefficients().CM);
      rec.z.push_back(c->z());
      rec.zdot.push_back(c->zdot());
    } else {
      flow.physical_step(0.1, 3, 0.5);
      const auto f = flow.forces(ref);
      rec.cl.push_back(f.CL);
      rec.cm.push_back(f.CM);
    }
  }
}

bool same_state(const euler_solver<2>& a, const euler_solver<2>& b) {
  for (std::size_t k = 0; k < a.blocks().size(); ++k) {
    if (a.q(k) != b.q(k)) return false;
    if (a.blocks()[k].volume() != b.blocks()[k].volume()) return false;
  }
  return a.time() == b.time() && a.steps() == b.steps();
}

}  // namespace

TEST_CASE("checkpoint at step k, restart in a fresh solver: the same history bit for bit") {
  const auto grid = small_grid();
  euler_solver<2> cruise = fresh_solver(grid);
  for (int it = 0; it < 150; ++it) cruise.iterate();  // a cruise state (converged or not: immaterial)
  const double cl0 = cruise.forces(reference()).CL;
  const int n_steps = 12;
  const auto dir = std::filesystem::current_path() / "checkpoint_state_test";
  std::filesystem::create_directories(dir);
  for (const bool coupled : {false, true}) {
    for (const int k : {1, 5}) {
      CAPTURE(coupled);
      CAPTURE(k);
      // the uninterrupted run, checkpointed at step k on the way
      euler_solver<2> a = cruise;
      add_gust(a);
      std::unique_ptr<direct_plunge_coupling<2>> ca;
      if (coupled) ca = std::make_unique<direct_plunge_coupling<2>>(a, 2.0, cl0, reference());
      record ra;
      advance(a, ca.get(), 0, k, ra);
      const auto file = dir / "ck.bin";
      {
        checkpoint ck;
        save_flow_state(ck, a, "flow");
        if (ca) save_plunge_state(ck, *ca, "plunge");
        write_checkpoint(file, ck);
      }
      advance(a, ca.get(), k, n_steps, ra);
      // the restart: a new solver on the same grid that never iterated
      euler_solver<2> b = fresh_solver(grid);
      add_gust(b);
      std::unique_ptr<direct_plunge_coupling<2>> cb;
      if (coupled) cb = std::make_unique<direct_plunge_coupling<2>>(b, 2.0, cl0, reference());
      const checkpoint ck = read_checkpoint(file);
      restore_flow_state(b, ck, "flow");
      if (cb) restore_plunge_state(*cb, ck, "plunge");
      record rb;
      rb.cl.assign(ra.cl.begin(), ra.cl.begin() + k);  // the rows before the checkpoint
      rb.cm.assign(ra.cm.begin(), ra.cm.begin() + k);
      if (coupled) {
        rb.z.assign(ra.z.begin(), ra.z.begin() + k);
        rb.zdot.assign(ra.zdot.begin(), ra.zdot.begin() + k);
      }
      advance(b, cb.get(), k, n_steps, rb);
      CHECK(ra == rb);
      CHECK(same_state(a, b));
      if (coupled) {
        CHECK(ca->z() == cb->z());
        CHECK(ca->zdot() == cb->zdot());
        CHECK(ca->z() != 0.0);  // the grid did move
      }
      CHECK(ra.cl.back() != ra.cl.front());  // the gust did act
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a restart without the checkpoint's history differs (the test can fail)") {
  // restoring only Q and forgetting Q^{n-1} and the volumes must change the result, or
  // the bit-for-bit test above would prove nothing about the BDF levels
  const auto grid = small_grid();
  euler_solver<2> a = fresh_solver(grid);
  for (int it = 0; it < 100; ++it) a.iterate();
  add_gust(a);
  for (int n = 0; n < 4; ++n) a.physical_step(0.1, 3, 0.5);
  euler_solver<2> b = fresh_solver(grid);
  add_gust(b);
  auto s = a.save_time_state();
  s.qnm1 = s.qn;  // a lost level: the next step sees Q^{n-1} = Q^n
  b.restore_time_state(s);
  a.physical_step(0.1, 3, 0.5);
  b.physical_step(0.1, 3, 0.5);
  CHECK(a.q(0) != b.q(0));
}

TEST_CASE("a checkpoint of another grid or with a missing level is refused, naming the block") {
  const auto grid = small_grid();
  euler_solver<2> a = fresh_solver(grid);
  add_gust(a);
  a.physical_step(0.1, 2, 0.5);
  checkpoint ck("run/ck.bin");
  save_flow_state(ck, a, "flow");
  // another grid: one block instead of two
  const auto one = one_block_grid();
  euler_solver<2> other(one.blocks, one.patches, {0.5, 0.0}, discretisation{});
  CHECK_THROWS_WITH_AS(restore_flow_state(other, ck, "flow"),
                       doctest::Contains("run/ck.bin: block 'flow.layout': the checkpoint's grid (2D, 2 block(s)"),
                       input_error);
  // a level of the wrong size
  checkpoint bad = ck;
  bad.put("flow.qnm1.2", checkpoint::reals(10, 1.0));
  euler_solver<2> b = fresh_solver(grid);
  CHECK_THROWS_WITH_AS(restore_flow_state(b, bad, "flow"),
                       doctest::Contains("block 'flow.qnm1.2': holds 10 values, expected"), input_error);
  checkpoint missing("ck.bin");
  for (const auto& [name, v] : ck.blocks())
    if (name != "flow.qn.1") missing.put(name, v);
  CHECK_THROWS_WITH_AS(restore_flow_state(b, missing, "flow"), doctest::Contains("has no block 'flow.qn.1'"),
                       input_error);
  // a coupling block with a wrong mode count
  checkpoint modal("ck.bin");
  modal.put("plunge.modes", checkpoint::integers{2, 3});
  modal.put("plunge.state", checkpoint::reals(13, 0.0));
  using st = direct_plunge_coupling<2>::stepper_type::state_type;
  CHECK_THROWS_WITH_AS(load_modal_state<st>(modal, 1, "plunge"),
                       doctest::Contains("block 'plunge.modes': the checkpoint has 2 modes, this case 1"), input_error);
}
