#pragma once
/// \file
/// \brief Direct coupling (Sec. 3.1) of the flow with modes that deform the grid (Eq. 4,
/// 5): inside every Newton subiteration the flow is advanced, the generalised forces
/// F_i = int dp phi_i dS are summed over the wall, the modal state is advanced by Eq. 6,
/// and the grid is deformed with the new state (mesh/modal_deformation.hpp; the solver's
/// moving-grid path adds the S_GCL source).
///
/// Non-dimensional form, as Eq. 8 and modal_coupling.hpp: with the shape u_i in
/// reference lengths per unit q_i (q_i in reference lengths c for a deflection mode, in
/// radians for a rotation), t in c / V_inf and M_i the dimensional generalised mass
/// (M_i = int rho phi_i^2 dA, kg for a dimensionless phi_i),
///   q_i'' + 2 zeta_i w_i q_i' + w_i^2 q_i = C_i (Cq_i - Cq_i0),   C_i = rho S c / (2 M_i),
///   Cq_i = sum over wall faces of df . u_i(x_ref) / (q_inf S)
/// (df the face's pressure force, x_ref its centre on the undisplaced grid, so Cq_i is the
/// discrete virtual work of the pressures in mode i: for u = e_up it is CL, for the
/// linearised nose-up rotation u = (r_up, -r_x) / c about x_m it is CM). Cq_i0 is the
/// cruise state's value when the coupling starts: the airplane flies trimmed
/// (assumption 2), its structure in equilibrium with the cruise loads.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "squall/dynamics/modal_integrator.hpp"
#include "squall/mesh/modal_deformation.hpp"
#include "squall/solver/steady_solver.hpp"

namespace squall {

/// \brief One mode of the elastic coupling (reference units, see the file comment). T
/// is the scalar of the constants (std::complex<double> for a complex step in the
/// frequency, say); the shape is real (a function of the undisplaced grid).
template <int Dim, class T = double>
struct elastic_mode {
  mode_shape<Dim> shape;  ///< u_i(x_ref): reference lengths per unit q_i, x_ref in grid units
  T C{0.0};               ///< rho S c / (2 M_i)
  T omega{0.0};           ///< reduced circular frequency omega_i c / V_inf
  T zeta{0.0};            ///< structural damping ratio
  T q0{0.0};              ///< initial q_i (free responses)
  T qdot0{0.0};           ///< initial q_i'
};

/// \brief Modes in another scalar: complex copies of double modes (zero imaginary
/// parts), in which a constant then takes the complex step.
template <class T, int Dim, class U>
std::vector<elastic_mode<Dim, T>> modes_cast(const std::vector<elastic_mode<Dim, U>>& modes) {
  std::vector<elastic_mode<Dim, T>> out;
  for (const auto& m : modes) out.push_back({m.shape, T(m.C), T(m.omega), T(m.zeta), T(m.q0), T(m.qdot0)});
  return out;
}

/// \brief The mode shapes at the wall face centres of the undisplaced grid, in the order
/// a flow's each_wall_face_force visits them, evaluated at the first visit and kept: the
/// generalised forces need them at every subiteration (a plate mode's span and chord
/// functions cost more there than the sum). A visit whose point is not the one kept
/// (another grid) evaluates the shapes again.
template <int Dim>
class wall_mode_shapes {
 public:
  explicit wall_mode_shapes(std::vector<mode_shape<Dim>> shapes) : m_shapes(std::move(shapes)) {}
  std::size_t size() const { return m_shapes.size(); }
  /// \brief u_i(x)[c] at [i Dim + c], x the n-th face centre visited (valid until the
  /// next call).
  const double* at(std::size_t n, const svec<double, Dim>& x) {
    const std::size_t m = m_shapes.size() * std::size_t(Dim);
    if (n < m_points.size() && m_points[n] == x) return m_values.data() + n * m;
    if (n >= m_points.size()) {
      m_points.resize(n + 1);
      m_values.resize((n + 1) * m);
    }
    m_points[n] = x;
    for (std::size_t i = 0; i < m_shapes.size(); ++i) {
      const auto u = m_shapes[i](x);
      for (int c = 0; c < Dim; ++c) m_values[n * m + i * std::size_t(Dim) + std::size_t(c)] = u[c];
    }
    return m_values.data() + n * m;
  }

 private:
  std::vector<mode_shape<Dim>> m_shapes;
  std::vector<svec<double, Dim>> m_points;
  std::vector<double> m_values;
};

/// \brief The generalised force coefficients Cq_i = sum df . u_i(x_ref) / (q_inf S) of
/// the flow's present state (refresh: recompute the primitive variables first), in the
/// flow's scalar (the shapes are real, evaluated at Re x_ref), the shapes' values kept in
/// `shapes` for the next call.
template <int Dim, class Flow>
auto generalised_force_coefficients(Flow& flow, wall_mode_shapes<Dim>& shapes, const reference_values<Dim>& ref,
                                    bool refresh = true) {
  using R = typename Flow::real_type;
  std::vector<R> f(shapes.size(), R(0.0));
  std::size_t n = 0;
  flow.each_wall_face_force(
      [&](const svec<R, Dim>& x, const vec<R, Dim>& df) {
        const double* u = shapes.at(n++, real_point<Dim>(x));
        for (std::size_t i = 0; i < shapes.size(); ++i) {
          R w(0.0);
          for (int c = 0; c < Dim; ++c) w += df[c] * u[i * std::size_t(Dim) + std::size_t(c)];
          f[i] += w;
        }
      },
      refresh);
  for (auto& v : f) v /= 0.5 * ref.area;  // q_inf = 1/2 in the solver's units
  return f;
}

/// \brief The same from the shape functions (evaluated at every wall face).
template <int Dim, class Flow>
auto generalised_force_coefficients(Flow& flow, const std::vector<mode_shape<Dim>>& shapes,
                                    const reference_values<Dim>& ref, bool refresh = true) {
  wall_mode_shapes<Dim> s(shapes);
  return generalised_force_coefficients<Dim>(flow, s, ref, refresh);
}

/// \brief Eq. 5's coefficients of a mode line q'' + 2 zeta w q' + w^2 q = C (coefficient
/// - c0): stiffness w^2, damping 2 zeta w, mass 1 / C (q'' = F / M); `who` names the
/// coupling in the error for C <= 0.
template <class T>
void add_mode_line(dynamics::modal_parameters<T>& m, const T& C, const T& omega, const T& zeta, const char* who) {
  if (!(real_part(C) > 0.0)) throw std::invalid_argument(std::string(who) + ": every mode needs C > 0");
  m.stiffness.push_back(omega * omega);
  m.damping.push_back(T(2.0) * zeta * omega);
  m.mass.push_back(T(1.0) / C);
}

/// \brief The flow and n deforming modes advanced together; the scalar of the state, the
/// forces and the constants is the flow's (complex-step sensitivities, issue 8).
template <int Dim, class Flow = euler_solver<Dim>>
class direct_modal_coupling {
 public:
  using real_type = typename Flow::real_type;
  using mode_type = elastic_mode<Dim, real_type>;
  using stepper_type = dynamics::eq6_stepper<real_type, dynamics::dynamic_modes>;
  using state_type = typename stepper_type::state_type;

  /// \brief Couple `flow` (converged at cruise, its grid not yet moved) with `modes`;
  /// the grid deforms within `decay_radius` grid units of the wall.
  direct_modal_coupling(Flow& flow, std::vector<mode_type> modes, reference_values<Dim> ref,
                        double decay_radius, double phi = 0.5)
      : m_flow(flow), m_ref(ref), m_modes(std::move(modes)), m_stepper(params(m_modes), phi),
        m_state(std::make_shared<state_type>(state_type::zero(m_modes.size()))) {
    if (m_modes.empty()) throw std::invalid_argument("direct_modal_coupling: no modes");
    for (const auto& m : m_modes) {
      if (!m.shape) throw std::invalid_argument("direct_modal_coupling: a mode has no shape");
      m_shapes.push_back(m.shape);
    }
    m_wall_shapes = wall_mode_shapes<Dim>(m_shapes);
    m_cq0 = generalised_force_coefficients<Dim>(m_flow, m_wall_shapes, m_ref);
    m_cq = m_cq0;
    m_coeff = m_flow.forces(m_ref);
    for (std::size_t i = 0; i < m_modes.size(); ++i) {
      m_state->q[i] = m_modes[i].q0;
      m_state->qdot[i] = m_modes[i].qdot0;
    }
    auto dist = std::make_shared<const wall_distance<Dim>>(m_flow.blocks(), m_flow.patches());
    guard([&] { m_flow.set_motion(modal_motion<Dim, state_type>(m_state, m_shapes, dist, decay_radius, m_ref.length)); });
  }

  /// \brief One physical step of dt reference time units with `subiterations` coupled
  /// Newton subiterations; returns the flow's last subiteration residual. Throws
  /// std::runtime_error if the deformation folds a cell.
  double step(double dt, int subiterations, double phi) {
    guard([&] { m_flow.begin_step(dt * m_ref.length, phi); });
    m_stepper.begin_step(*m_state, dt);
    double res = 0.0;
    std::vector<real_type> force(m_modes.size());
    for (int p = 0; p < subiterations; ++p) {
      res = m_flow.subiterate();
      m_coeff = m_flow.forces(m_ref);
      m_cq = generalised_force_coefficients<Dim>(m_flow, m_wall_shapes, m_ref, false);
      for (std::size_t i = 0; i < m_modes.size(); ++i) force[i] = m_cq[i] - m_cq0[i];
      m_stepper.subiterate(*m_state, force);
      guard([&] { m_flow.refresh_motion(); });
    }
    m_flow.end_step();
    m_stepper.end_step();
    return res;
  }

  std::size_t size() const { return m_modes.size(); }
  const state_type& state() const { return *m_state; }  ///< q_i, q_i'
  /// \brief Cq_i of the last subiteration, and of the cruise state.
  const std::vector<real_type>& generalised_forces() const { return m_cq; }
  const std::vector<real_type>& generalised_forces_cruise() const { return m_cq0; }
  const force_coefficients<real_type>& coefficients() const { return m_coeff; }
  double time() const { return m_flow.time() / m_ref.length; }  ///< reference units

 private:
  /// Grid updates: a folded cell (block::compute_metrics) becomes an error that says why.
  template <class F>
  void guard(F&& f) {
    try {
      f();
    } catch (const std::domain_error& e) {
      throw std::runtime_error(std::string("direct_modal_coupling: the modal deflection folds the grid (too large "
                                           "for the decay radius) at t = ") +
                               std::to_string(time()) + ": " + e.what());
    }
  }

  static dynamics::modal_parameters<real_type> params(const std::vector<mode_type>& modes) {
    dynamics::modal_parameters<real_type> m;
    for (const auto& d : modes) add_mode_line(m, d.C, d.omega, d.zeta, "direct_modal_coupling");
    return m;
  }

  Flow& m_flow;
  reference_values<Dim> m_ref;
  std::vector<mode_type> m_modes;
  std::vector<mode_shape<Dim>> m_shapes;
  wall_mode_shapes<Dim> m_wall_shapes{{}};  ///< the shapes at the wall faces, kept
  stepper_type m_stepper;
  std::shared_ptr<state_type> m_state;
  std::vector<real_type> m_cq0, m_cq;
  force_coefficients<real_type> m_coeff{};
};

}  // namespace squall
