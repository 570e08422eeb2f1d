// Blocks over MPI ranks give the serial run of the same blocks bit for bit: every
// rank runs the serial solver on the whole grid as the reference and the distributed
// solver on its share, and compares residual and force histories with == (not a
// tolerance), then the state of its blocks. Run under mpirun with 2 ranks (ctest), and
// valid on any rank count (1 rank: the distribution is the identity).
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "squall/mesh/generators.hpp"
#include "squall/mesh/partition.hpp"
#include "squall/mesh/split.hpp"
#include "squall/mpi/mpi_comm.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;

namespace {

std::shared_ptr<const block_comm> world() { return std::make_shared<mpi_block_comm>(MPI_COMM_WORLD); }

struct history {
  std::vector<double> res, CL, CD, CM;
};

template <int Dim>
reference_values<Dim> quarter_chord() {
  reference_values<Dim> ref;
  ref.moment_centre[0] = 0.25;
  return ref;
}

generated_grid<2> naca_8_blocks(int n_around, int n_normal) {
  naca_ogrid_spec sp;
  sp.n_around = n_around;
  sp.n_normal = n_normal;
  sp.farfield = 20.0;
  sp.first_cell = 4e-3;
  auto g = naca4_ogrid(naca4::from_digits("0012"), sp);
  g = split_block(g, 0, 0, 4);
  for (int b = 3; b >= 0; --b) g = split_block(g, b, 1, 2);
  return g;
}

template <int Dim>
euler_solver<Dim> make(const generated_grid<Dim>& g, double mach, double alpha_deg) {
  discretisation disc;
  disc.flux = flux_type::roe;
  steady_settings st;
  st.cfl = 50.0;
  st.cfl_ramp_iterations = 10;
  return euler_solver<Dim>(g.blocks, g.patches, {mach, alpha_deg * M_PI / 180.0}, disc, st);
}

template <int Dim>
history steady_history(euler_solver<Dim>& s, int n) {
  history h;
  for (int it = 0; it < n; ++it) {
    h.res.push_back(s.iterate());
    const auto c = s.forces(quarter_chord<Dim>(), false);
    h.CL.push_back(c.CL);
    h.CD.push_back(c.CD);
    h.CM.push_back(c.CM);
  }
  return h;
}

/// The owners of the grid's blocks over the ranks (by cell count).
template <int Dim>
std::vector<int> owners_for(const generated_grid<Dim>& g, const block_comm& comm) {
  std::vector<std::size_t> cells;
  for (const auto& B : g.blocks) cells.push_back(B.n_interior());
  return assign_blocks(cells, comm.size());
}

/// Links whose ghost and donor are on different ranks (0 would make the test vacuous).
template <int Dim>
int cross_links(const euler_solver<Dim>& s, const std::vector<int>& owner) {
  int n = 0;
  for (const auto& l : s.links()) n += owner[std::size_t(l.block)] != owner[std::size_t(l.donor_block)];
  return n;
}

/// Bitwise equality of this rank's blocks in two solvers.
template <int Dim>
bool same_local_state(const euler_solver<Dim>& serial, const euler_solver<Dim>& dist) {
  for (const std::size_t b : dist.local_blocks())
    if (serial.q(b) != dist.q(b)) return false;
  return true;
}

void require_histories_equal(const history& a, const history& b) {
  REQUIRE(a.res.size() == b.res.size());
  int differ = 0;
  for (std::size_t i = 0; i < a.res.size(); ++i)
    differ += a.res[i] != b.res[i] || a.CL[i] != b.CL[i] || a.CD[i] != b.CD[i] || a.CM[i] != b.CM[i];
  CHECK(differ == 0);
}

}  // namespace

TEST_CASE("partition: 8 equal blocks, the same count on every rank") {
  const auto comm = world();
  const auto g = naca_8_blocks(48, 24);
  const auto owner = owners_for(g, *comm);
  std::vector<int> count(std::size_t(comm->size()), 0);
  for (const int r : owner) ++count[std::size_t(r)];
  for (const int c : count) CHECK(c == 8 / comm->size());  // 8 equal blocks over 1, 2, 4 or 8 ranks
}

TEST_CASE("steady Euler on 8 blocks: the distributed history is the serial one, bit for bit") {
  const auto comm = world();
  const auto g = naca_8_blocks(48, 24);
  auto serial = make<2>(g, 0.5, 2.0);
  auto dist = make<2>(g, 0.5, 2.0);
  const auto owner = owners_for(g, *comm);
  dist.distribute(comm, owner);
  if (comm->size() > 1) CHECK(cross_links(dist, owner) > 0);
  const auto hs = steady_history(serial, 40);
  const auto hd = steady_history(dist, 40);
  CHECK(hs.res.back() < 0.1 * hs.res.front());  // it iterates: the residual fell
  require_histories_equal(hs, hd);
  CHECK(same_local_state(serial, dist));
  serial.residual();  // iterate() wrote dQ over R
  dist.residual();
  CHECK(dist.residual_max() == serial.residual_max());
  // final forces with refreshed halos, then every block gathered on every rank
  const auto cs = serial.forces(quarter_chord<2>(), true);
  const auto cd = dist.forces(quarter_chord<2>(), true);
  CHECK(cs.CL == cd.CL);
  CHECK(cs.CM == cd.CM);
  dist.gather_blocks();
  CHECK(dist.comm() == nullptr);
  int differ = 0;
  for (std::size_t b = 0; b < g.blocks.size(); ++b) differ += serial.q(b) != dist.q(b);
  CHECK(differ == 0);
  CHECK(dist.forces(quarter_chord<2>(), true).CD == cs.CD);
}

TEST_CASE("laminar thin-layer Navier-Stokes on 8 blocks: distributed equals serial bit for bit") {
  const auto comm = world();
  const auto g = naca_8_blocks(48, 24);
  viscous_settings v;
  v.model = viscous_model::laminar;
  v.reynolds = 5000.0;
  auto serial = make<2>(g, 0.5, 2.0);
  auto dist = make<2>(g, 0.5, 2.0);
  serial.set_viscous(v);
  dist.set_viscous(v);
  dist.distribute(comm, owners_for(g, *comm));
  require_histories_equal(steady_history(serial, 25), steady_history(dist, 25));
  CHECK(same_local_state(serial, dist));
}

TEST_CASE("a 3D ramp split for the ranks: distributed equals serial of the same blocks") {
  const auto comm = world();
  ramp_spec sp;
  sp.ni = 24;
  sp.nj = 12;
  auto g = compression_ramp_3d(sp, 4, 0.2);
  g = split_for_ranks(g, std::max(comm->size(), 3));  // one block into (at least) 3 pieces
  REQUIRE(g.blocks.size() >= 3);
  auto serial = make<3>(g, 2.0, 0.0);
  auto dist = make<3>(g, 2.0, 0.0);
  const auto owner = owners_for(g, *comm);
  dist.distribute(comm, owner);
  if (comm->size() > 1) CHECK(cross_links(dist, owner) > 0);
  const auto hs = steady_history(serial, 30);
  const auto hd = steady_history(dist, 30);
  CHECK(hs.res.back() < hs.res.front());
  require_histories_equal(hs, hd);
  CHECK(same_local_state(serial, dist));
}

TEST_CASE("unsteady steps with a gust: distributed equals serial bit for bit") {
  const auto comm = world();
  const auto g = naca_8_blocks(48, 24);
  auto serial = make<2>(g, 0.5, 0.0);
  auto dist = make<2>(g, 0.5, 0.0);
  // a sharp-edged vertical gust front moving with the flow (x < t - 2 is in the gust)
  const auto gust = [](const svec<double, 2>& x, double t) {
    return svec<double, 2>{0.0, x[0] < t - 2.0 ? 0.02 : 0.0};
  };
  serial.set_gust(gust);
  dist.set_gust(gust);
  dist.distribute(comm, owners_for(g, *comm));
  history hs, hd;
  for (int n = 0; n < 6; ++n) {
    hs.res.push_back(serial.physical_step(0.5, 4, 0.5));
    hd.res.push_back(dist.physical_step(0.5, 4, 0.5));
    for (auto* p : {&serial, &dist}) {
      const auto c = p->forces(quarter_chord<2>(), true);
      auto& h = p == &serial ? hs : hd;
      h.CL.push_back(c.CL);
      h.CD.push_back(c.CD);
      h.CM.push_back(c.CM);
    }
  }
  CHECK(hs.CL.back() != hs.CL.front());  // the gust reached the airfoil
  require_histories_equal(hs, hd);
  CHECK(same_local_state(serial, dist));
}

TEST_CASE("a divergence in one rank's block is thrown on every rank, as the serial run throws it") {
  const auto comm = world();
  const auto g = naca_8_blocks(48, 24);
  auto serial = make<2>(g, 0.5, 2.0);
  auto dist = make<2>(g, 0.5, 2.0);
  const auto owner = owners_for(g, *comm);
  dist.distribute(comm, owner);
  // poison a cell of the last rank's last block: only that rank sees the bad state
  std::size_t bad = 0;
  for (std::size_t b = 0; b < owner.size(); ++b)
    if (owner[b] == comm->size() - 1) bad = b;
  auto poison = [&](euler_solver<2>& s) {
    if (!s.is_local(bad)) return;
    const auto p = s.blocks()[bad].idx(3, 2, 0);
    s.q(bad)(0, p) = -1.0;  // negative density
  };
  poison(serial);
  poison(dist);
  std::string what_serial, what_dist;
  int block_serial = -1, block_dist = -1;
  try {
    serial.iterate();
  } catch (const divergence_error& e) {
    what_serial = e.what();
    block_serial = e.block;
  }
  try {
    dist.iterate();
  } catch (const divergence_error& e) {
    what_dist = e.what();
    block_dist = e.block;
  }
  CHECK(!what_serial.empty());
  CHECK(block_serial >= 0);
  CHECK(what_dist == what_serial);
  CHECK(block_dist == block_serial);
  // and the ranks are still in step: a collective after the error completes
  CHECK(comm->max(double(comm->rank())) == double(comm->size() - 1));
}

TEST_CASE("converged on the ranks, the 8-block NACA 0012 gives the single-block CL, CD, CM to 1e-10") {
  const auto comm = world();
  naca_ogrid_spec sp;
  sp.n_around = 48;
  sp.n_normal = 24;
  sp.farfield = 20.0;
  sp.first_cell = 4e-3;
  const auto one = naca4_ogrid(naca4::from_digits("0012"), sp);
  const auto many = naca_8_blocks(48, 24);
  auto converge = [&](euler_solver<2>& s, double& drop) {
    double r0 = 0.0;
    for (int it = 1; it <= 3000; ++it) {
      const double r = s.iterate();  // the norm is global: every rank stops together
      if (it == 1) r0 = r;
      drop = std::log10(r0 / r);
      if (drop > 11.0) break;
    }
    return s.forces(quarter_chord<2>(), true);
  };
  auto make_steady = [](const generated_grid<2>& g) {
    discretisation disc;
    disc.flux = flux_type::roe;
    steady_settings st;
    st.cfl = 200.0;
    return euler_solver<2>(g.blocks, g.patches, {0.5, 2.0 * M_PI / 180.0}, disc, st);
  };
  auto s1 = make_steady(one);
  auto sn = make_steady(many);
  sn.distribute(comm, owners_for(many, *comm));
  double d1 = 0.0, dn = 0.0;
  const auto c1 = converge(s1, d1);
  const auto cn = converge(sn, dn);
  if (comm->rank() == 0)
    MESSAGE(comm->size() << " ranks, 8 blocks: CL " << cn.CL << " CD " << cn.CD << " CM " << cn.CM
                         << "; differences from 1 block: " << cn.CL - c1.CL << ", " << cn.CD - c1.CD << ", "
                         << cn.CM - c1.CM);
  CHECK(d1 > 11.0);
  CHECK(dn > 11.0);
  CHECK(std::fabs(c1.CL) > 0.1);
  CHECK(std::fabs(c1.CL - cn.CL) < 1e-10);
  CHECK(std::fabs(c1.CD - cn.CD) < 1e-10);
  CHECK(std::fabs(c1.CM - cn.CM) < 1e-10);
}
