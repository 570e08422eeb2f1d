#pragma once
/// \file
/// \brief Direct coupling (Sec. 3.1) of the flow with the rigid airplane (plunge, and
/// pitch when asked) and its elastic modes together: Eq. 5 for the rigid modes i = 1, 2
/// (modal_coupling.hpp) and for the elastic modes (elastic_coupling.hpp), all advanced
/// by one Eq. 6 stepper inside every flow subiteration.
///
/// State order: q = (h / c, [theta,] q_e1*, ..., q_en*), the elastic q* in reference
/// lengths per unit mode shape (a unit largest deflection for the plate model and for
/// modes files). Each line reads
///   q_i'' + 2 zeta_i w_i q_i' + w_i^2 q_i = C_i (coefficient_i - coefficient_i0),
/// coefficient CL (plunge), CM (pitch) or Cq_i = sum df . u_i(x_ref) / (q_inf S)
/// (elastic), each minus its cruise value (trimmed flight, assumption 2). The rigid and
/// elastic modes couple through the aerodynamics only (a diagonal mass matrix: the
/// elastic shapes are taken orthogonal to the rigid ones, as free-free modes are).
///
/// Grid motion: the elastic deformation of modal_deformation.hpp, then the rigid motion
/// of the deformed grid,
///   x = x_m + R(theta) (x0 + d(x0) - x_m) + h L e_up,  d = L f(dist / R_d) sum q_i* u_i,
/// with node velocity R(theta) d' + the rigid motion's velocity at x0 + d. With no pitch
/// and no elastic deflection it is direct_rigid_coupling's motion exactly. The generalised
/// forces use the shapes at the undisplaced face centres and in grid axes (linear in the
/// motion, as Eq. 4 is).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "squall/coupling/elastic_coupling.hpp"
#include "squall/coupling/modal_coupling.hpp"

namespace squall {

/// \brief The flow, the rigid airplane and n elastic modes advanced together; the scalar
/// of the state, the forces and the constants is the flow's (std::complex<double> for a
/// complex step in a constant: Im / h of every output is its derivative, issue 8).
template <int Dim, class Flow = euler_solver<Dim>>
class direct_rigid_elastic_coupling {
 public:
  using real_type = typename Flow::real_type;
  using section_type = basic_rigid_section_parameters<real_type>;
  using mode_type = elastic_mode<Dim, real_type>;
  using coefficients_type = force_coefficients<real_type>;
  using stepper_type = dynamics::eq6_stepper<real_type, dynamics::dynamic_modes>;
  using state_type = typename stepper_type::state_type;

  /// \brief Couple `flow` (converged at cruise) with the section `p` and `modes`; the
  /// grid deforms within `decay_radius` grid units of the wall.
  direct_rigid_elastic_coupling(Flow& flow, const section_type& p, std::vector<mode_type> modes, reference_values<Dim> ref, double decay_radius,
                                double phi = 0.5)
      : m_flow(flow), m_ref(ref), m_p(p), m_modes(std::move(modes)), m_stepper(params(p, m_modes), phi),
        m_state(std::make_shared<state_type>(state_type::zero(p.size() + m_modes.size()))) {
    if (!(real_part(p.plunge.C) > 0.0) || (p.pitch && !(real_part(p.pitch->C) > 0.0)))
      throw std::invalid_argument("direct_rigid_elastic_coupling: the constants C1 (and C3) must be > 0");
    for (const auto& m : m_modes) {
      if (!m.shape) throw std::invalid_argument("direct_rigid_elastic_coupling: a mode has no shape");
      m_shapes.push_back(m.shape);
    }
    const std::size_t r = p.size();
    m_state->q[0] = p.plunge.q0;
    m_state->qdot[0] = p.plunge.qdot0;
    if (p.pitch) {
      m_state->q[1] = p.pitch->q0;
      m_state->qdot[1] = p.pitch->qdot0;
    }
    for (std::size_t i = 0; i < m_modes.size(); ++i) {
      m_state->q[r + i] = m_modes[i].q0;
      m_state->qdot[r + i] = m_modes[i].qdot0;
    }
    m_force.assign(size(), real_type(0.0));
    if (!(decay_radius > 0.0)) throw std::invalid_argument("direct_rigid_elastic_coupling: the decay radius must be > 0");
    m_decay = decay_radius;
    if (!m_modes.empty()) {  // without elastic modes: direct_rigid_coupling's arithmetic, untouched
      m_wall_shapes = wall_mode_shapes<Dim>(m_shapes);
      m_cq0 = generalised_force_coefficients<Dim>(m_flow, m_wall_shapes, m_ref);
      m_cq = m_cq0;
      m_distance = std::make_shared<const wall_distance<Dim>>(m_flow.blocks(), m_flow.patches());
    }
    guard([&] { m_flow.set_motion(motion()); });
  }

  /// \brief One physical step of dt reference time units with `subiterations` coupled
  /// Newton subiterations; returns the flow's last subiteration residual. Throws
  /// std::runtime_error if the deformation folds a cell.
  double step(double dt, int subiterations, double phi) {
    guard([&] { m_flow.begin_step(dt * m_ref.length, phi); });
    m_stepper.begin_step(*m_state, dt);
    double res = 0.0;
    const std::size_t r = n_rigid();
    for (int k = 0; k < subiterations; ++k) {
      res = m_flow.subiterate();
      m_coeff = pitched_body_axes(m_flow.forces(m_ref), theta());
      if (!m_modes.empty()) m_cq = generalised_force_coefficients<Dim>(m_flow, m_wall_shapes, m_ref, false);
      m_force[0] = m_coeff.CL - m_p.plunge.c0;
      if (m_p.pitch) m_force[1] = m_coeff.CM - m_p.pitch->c0;
      for (std::size_t i = 0; i < m_modes.size(); ++i) m_force[r + i] = m_cq[i] - m_cq0[i];
      m_stepper.subiterate(*m_state, m_force);
      guard([&] { m_flow.refresh_motion(); });
    }
    m_flow.end_step();
    m_stepper.end_step();
    return res;
  }

  /// \brief Degrees of freedom: rigid (1 or 2) plus elastic.
  std::size_t size() const { return n_rigid() + m_modes.size(); }
  std::size_t n_rigid() const { return m_p.size(); }
  std::size_t n_elastic() const { return m_modes.size(); }
  const state_type& state() const { return *m_state; }
  real_type z() const { return m_state->q[0]; }        ///< plunge, reference lengths, up
  real_type zdot() const { return m_state->qdot[0]; }  ///< plunge velocity / V_inf
  /// \brief Plunge acceleration in V_inf^2 / c (free plunge: C1 (CL - CL0)).
  real_type zddot() const {
    const auto& d = m_p.plunge;
    return d.C * (m_coeff.CL - d.c0) - real_type(2.0) * d.zeta * d.omega * m_state->qdot[0] -
           d.omega * d.omega * m_state->q[0];
  }
  real_type theta() const { return m_p.pitch ? m_state->q[1] : real_type(0.0); }
  real_type theta_dot() const { return m_p.pitch ? m_state->qdot[1] : real_type(0.0); }
  /// \brief Elastic mode i (0-based): q_i* and its rate.
  real_type q(std::size_t i) const { return m_state->q[n_rigid() + i]; }
  real_type qdot(std::size_t i) const { return m_state->qdot[n_rigid() + i]; }
  double time() const { return m_flow.time() / m_ref.length; }
  const coefficients_type& coefficients() const { return m_coeff; }
  const std::vector<real_type>& generalised_forces() const { return m_cq; }
  const std::vector<real_type>& generalised_forces_cruise() const { return m_cq0; }
  /// \brief The node motion the flow is given (it reads the live state): positions and
  /// the grid velocities of the face rates, for checks against each other and the GCL.
  node_motion<Dim, real_type> grid_motion() const { return motion(); }

  // ---- checkpoint support (coupling/checkpoint_state.hpp: save/restore_plunge_state) --
  const stepper_type& stepper() const { return m_stepper; }
  /// \brief Continue from a checkpoint between two steps (restore the flow first); the
  /// cruise Cq_i0 are recomputed from the flow's cruise state at construction.
  void restore(const state_type& s, const state_type& s_n, const state_type& s_nm1, std::size_t steps, double dt,
               const coefficients_type& c) {
    *m_state = s;
    m_stepper.restore(s_n, s_nm1, steps, dt);
    m_coeff = c;
    guard([&] { m_flow.refresh_motion(); });
  }
  /// \brief The cruise generalised forces Cq_i0 of the run being continued (a restart
  /// builds the coupling on a flow that is not at cruise); one per elastic mode.
  void restore_cruise_forces(const std::vector<real_type>& cq0) {
    if (cq0.size() != m_modes.size())
      throw std::invalid_argument("direct_rigid_elastic_coupling: " + std::to_string(cq0.size()) +
                                  " cruise forces for " + std::to_string(m_modes.size()) + " elastic modes");
    m_cq0 = cq0;
  }

 private:
  node_motion<Dim, real_type> motion() const {
    using T = real_type;
    using point = svec<T, Dim>;
    // the lift direction as the flow has it (a complex alpha's step moves it too)
    point up;
    const auto e = m_flow.free_stream().lift_direction();
    for (int c = 0; c < Dim; ++c) up[c] = T(e[c]);
    const auto st = std::static_pointer_cast<const state_type>(m_state);
    const T L(m_ref.length);
    // the rigid motion of the deformed grid: pitch about the moment centre, plunge
    rigid_motion<Dim, T> m;
    m.centre = broadcast<T>(m_ref.moment_centre);
    m.direction = up;
    m.stroke = [st, L](double) { return st->q[0] * L; };
    m.stroke_rate = [st](double) { return st->qdot[0]; };
    if (m_p.pitch) {
      m.angle = [st](double) { return st->q[1]; };
      m.angle_rate = [st, L](double) { return st->qdot[1] / L; };  // per solver time unit
    }
    // the elastic deformation, entries n_rigid() on of q and q'
    auto d = modal_field<Dim, T>(m_shapes, m_distance, m_decay, L, n_rigid(),
                                 [st]() -> const auto& { return st->q; }, [st]() -> const auto& { return st->qdot; });
    return node_motion<Dim, T>(std::move(d), std::move(m));
  }

  template <class F>
  void guard(F&& f) {
    try {
      f();
    } catch (const std::domain_error& e) {
      throw std::runtime_error(std::string("direct_rigid_elastic_coupling: the modal deflection folds the grid (too "
                                           "large for the decay radius) at t = ") +
                               std::to_string(time()) + ": " + e.what());
    }
  }

  static dynamics::modal_parameters<real_type> params(const section_type& p, const std::vector<mode_type>& modes) {
    dynamics::modal_parameters<real_type> m;
    const char* who = "direct_rigid_elastic_coupling";
    add_mode_line(m, p.plunge.C, p.plunge.omega, p.plunge.zeta, who);
    if (p.pitch) add_mode_line(m, p.pitch->C, p.pitch->omega, p.pitch->zeta, who);
    for (const auto& d : modes) add_mode_line(m, d.C, d.omega, d.zeta, who);
    return m;
  }

  Flow& m_flow;
  reference_values<Dim> m_ref;
  section_type m_p;
  std::vector<mode_type> m_modes;
  std::vector<mode_shape<Dim>> m_shapes;
  wall_mode_shapes<Dim> m_wall_shapes{{}};  ///< the shapes at the wall faces, kept
  stepper_type m_stepper;
  std::shared_ptr<state_type> m_state;
  std::shared_ptr<const wall_distance<Dim>> m_distance;
  double m_decay = 1.0;
  std::vector<real_type> m_force, m_cq0, m_cq;
  coefficients_type m_coeff{};
};

}  // namespace squall
