#pragma once
/// \file
/// \brief What a checkpoint holds for a bit-for-bit restart of an unsteady run, in the
/// blocks of io/checkpoint.hpp: the flow's time-stepping state (euler_solver::
/// time_state: Q, Q^n, Q^{n-1} of the three-point backward differences of Eq. 2, the
/// volumes at t^n and t^{n-1} of its BDF and GCL terms, clock and counters), and the
/// modal state of the structure (Eq. 6: S, S^n, S^{n-1}, step count, dt) with the last
/// force coefficients. Grid positions and face rates are recomputed from the reference
/// grid, the motion and the gust at the restored time (bit for bit: the same
/// arithmetic on the same numbers), so they are not stored.
///
/// Blocks of a flow saved under prefix P: P.layout (integers: Dim, variables, blocks,
/// then each block's padded cell count), P.counters (steps, iteration, levels: 0 before
/// the first physical step, 1 after), P.time (reals: the clock), and per block b
/// (1-based) P.q.b, P.qn.b, P.qnm1.b (variables x padded cells, variable-major as
/// cell_field stores them), P.voln.b, P.volnm1.b (padded cells). Restoring checks each
/// block's size against the solver's grid and throws input_error naming the file and
/// the block.

#include <algorithm>
#include <cstdint>
#include <span>
#include <string>

#include "squall/coupling/direct_coupling.hpp"
#include "squall/dynamics/modal_integrator.hpp"
#include "squall/io/checkpoint.hpp"
#include "squall/solver/steady_solver.hpp"

namespace squall {

namespace detail {
/// \brief A field's values as a checkpoint record: variable by variable, every padded cell.
template <class Field>
checkpoint::reals field_reals(const Field& f) {
  return {f.raw().begin(), f.raw().end()};
}
}  // namespace detail

/// \brief Store the time-stepping state of `flow` under `prefix`.
template <int Dim>
void save_flow_state(checkpoint& ck, const euler_solver<Dim>& flow, const std::string& prefix) {
  const auto s = flow.save_time_state();
  const std::size_t nb = flow.blocks().size();
  checkpoint::integers layout{Dim, std::int64_t(euler_solver<Dim>::N), std::int64_t(nb)};
  for (const auto& B : flow.blocks()) layout.push_back(std::int64_t(B.n_padded()));
  ck.put(prefix + ".layout", layout);
  const bool levels = !s.qn.empty();
  ck.put(prefix + ".counters", checkpoint::integers{s.steps, s.iteration, levels ? 1 : 0});
  ck.put(prefix + ".time", checkpoint::reals{s.time});
  for (std::size_t b = 0; b < nb; ++b) {
    const std::string k = "." + std::to_string(b + 1);
    ck.put(prefix + ".q" + k, detail::field_reals(s.q[b]));
    if (levels) {
      ck.put(prefix + ".qn" + k, detail::field_reals(s.qn[b]));
      ck.put(prefix + ".qnm1" + k, detail::field_reals(s.qnm1[b]));
    }
    if (!s.voln.empty()) ck.put(prefix + ".voln" + k, s.voln[b]);
    if (!s.volnm1.empty()) ck.put(prefix + ".volnm1" + k, s.volnm1[b]);
  }
}

/// \brief Restore into `flow` (built on the same grid, with its motion and gust set) the
/// state stored under `prefix`; input_error naming the file and block on any mismatch.
template <int Dim>
void restore_flow_state(euler_solver<Dim>& flow, const checkpoint& ck, const std::string& prefix) {
  using solver = euler_solver<Dim>;
  const std::size_t nb = flow.blocks().size();
  const auto& layout = ck.get_integers(prefix + ".layout");
  auto describe = [](std::int64_t dim, std::int64_t n_blocks, auto padded) {
    std::string d = std::to_string(dim) + "D, " + std::to_string(n_blocks) + " block(s) of padded cell counts";
    for (const auto n : padded) d += " " + std::to_string(n);
    return d;
  };
  checkpoint::integers mine;
  for (const auto& B : flow.blocks()) mine.push_back(std::int64_t(B.n_padded()));
  const bool same = layout.size() == 3 + nb && layout[0] == Dim && layout[1] == std::int64_t(solver::N) &&
                    layout[2] == std::int64_t(nb) && std::equal(mine.begin(), mine.end(), layout.begin() + 3);
  if (!same) {
    const std::string theirs =
        layout.size() >= 3 ? describe(layout[0], layout[2], std::span(layout).subspan(3)) : std::string("unreadable");
    throw ck.error(prefix + ".layout", "the checkpoint's grid (" + theirs + ") is not this case's grid (" +
                                           describe(Dim, std::int64_t(nb), mine) + ")");
  }
  const auto& counters = ck.get_integers(prefix + ".counters", 3);
  if (counters[0] < 0 || counters[1] < 0 || counters[2] < 0 || counters[2] > 1)
    throw ck.error(prefix + ".counters", "negative step or iteration count, or a level flag other than 0 or 1");
  typename solver::time_state s;
  s.steps = int(counters[0]);
  s.iteration = int(counters[1]);
  s.time = ck.get_reals(prefix + ".time", 1)[0];
  const bool levels = counters[2] == 1;
  auto field = [&](const std::string& name, std::size_t b) {
    typename solver::field_type f(flow.blocks()[b].n_padded());
    std::ranges::copy(ck.get_reals(name, std::ptrdiff_t(f.raw().size())), f.raw().begin());
    return f;
  };
  for (std::size_t b = 0; b < nb; ++b) {
    const std::string k = "." + std::to_string(b + 1);
    const auto np = std::ptrdiff_t(flow.blocks()[b].n_padded());
    s.q.push_back(field(prefix + ".q" + k, b));
    if (levels) {
      s.qn.push_back(field(prefix + ".qn" + k, b));
      s.qnm1.push_back(field(prefix + ".qnm1" + k, b));
    }
    if (ck.has(prefix + ".voln" + k)) s.voln.push_back(ck.get_reals(prefix + ".voln" + k, np));
    if (ck.has(prefix + ".volnm1" + k)) s.volnm1.push_back(ck.get_reals(prefix + ".volnm1" + k, np));
  }
  if ((!s.voln.empty() && s.voln.size() != nb) || (!s.volnm1.empty() && s.volnm1.size() != nb))
    throw ck.error(prefix + ".voln", "the volumes of some blocks are missing");
  flow.restore_time_state(std::move(s));
}

/// \brief Store an Eq. 6 stepper and the state it advances under `prefix`: P.modes
/// (integers: modes, completed steps), P.state (reals: q, qdot, then S^n and S^{n-1}
/// likewise, then dt).
template <class Stepper>
void save_modal_state(checkpoint& ck, const Stepper& st, const typename Stepper::state_type& s,
                      const std::string& prefix) {
  checkpoint::reals v;
  for (const auto* x : {&s, &st.state_n(), &st.state_nm1()}) {
    for (std::size_t i = 0; i < st.size(); ++i) v.push_back(x->q[i]);
    for (std::size_t i = 0; i < st.size(); ++i) v.push_back(x->qdot[i]);
  }
  v.push_back(st.dt());
  ck.put(prefix + ".modes", checkpoint::integers{std::int64_t(st.size()), std::int64_t(st.steps())});
  ck.put(prefix + ".state", std::move(v));
}

/// \brief The pieces save_modal_state stored: S, S^n, S^{n-1}, steps, dt; modes must be
/// `n_modes`.
template <class State>
struct modal_checkpoint {
  State s, s_n, s_nm1;
  std::size_t steps = 0;
  double dt = 0.0;
};

template <class State>
modal_checkpoint<State> load_modal_state(const checkpoint& ck, std::size_t n_modes, const std::string& prefix) {
  const auto& m = ck.get_integers(prefix + ".modes", 2);
  if (m[0] != std::int64_t(n_modes) || m[1] < 0)
    throw ck.error(prefix + ".modes", "the checkpoint has " + std::to_string(m[0]) + " modes, this case " +
                                          std::to_string(n_modes));
  const auto& v = ck.get_reals(prefix + ".state", std::ptrdiff_t(6 * n_modes + 1));
  modal_checkpoint<State> r{State::zero(n_modes), State::zero(n_modes), State::zero(n_modes), std::size_t(m[1]),
                            v.back()};
  std::size_t at = 0;
  for (State* x : {&r.s, &r.s_n, &r.s_nm1}) {
    for (std::size_t i = 0; i < n_modes; ++i) x->q[i] = v[at++];
    for (std::size_t i = 0; i < n_modes; ++i) x->qdot[i] = v[at++];
  }
  if (r.steps > 0 && !(r.dt > 0.0)) throw ck.error(prefix + ".state", "the time step is not positive");
  return r;
}

/// \brief The force coefficients CL, CD, CM, CN, CA, CY as a block.
inline checkpoint::reals coefficient_values(const force_coefficients<double>& c) {
  return {c.CL, c.CD, c.CM, c.CN, c.CA, c.CY};
}
inline force_coefficients<double> coefficients_from(const checkpoint& ck, const std::string& name) {
  const auto& v = ck.get_reals(name, 6);
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

/// \brief Store a direct coupling of the rigid airplane (direct_plunge_coupling or
/// direct_rigid_coupling: plunge, or plunge and pitch); its flow separately
/// (save_flow_state).
template <class Coupling>
void save_plunge_state(checkpoint& ck, const Coupling& c, const std::string& prefix) {
  save_modal_state(ck, c.stepper(), c.state(), prefix);
  ck.put(prefix + ".coefficients", coefficient_values(c.coefficients()));
}

/// \brief Restore a direct coupling built on the flow that was restored first; the
/// checkpoint must hold as many degrees of freedom as `c`.
template <class Coupling>
void restore_plunge_state(Coupling& c, const checkpoint& ck, const std::string& prefix) {
  using state_type = typename Coupling::stepper_type::state_type;
  const auto m = load_modal_state<state_type>(ck, c.size(), prefix);
  c.restore(m.s, m.s_n, m.s_nm1, m.steps, m.dt, coefficients_from(ck, prefix + ".coefficients"));
}

}  // namespace squall
