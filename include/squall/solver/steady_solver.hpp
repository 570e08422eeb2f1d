#pragma once
/// \file
/// \brief Steady Euler solver on structured multiblock grids: halo exchange, boundary
/// conditions, third-order inviscid residual and LU-SGS with local time stepping.

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "squall/core/block_comm.hpp"
#include "squall/core/parallel.hpp"
#include "squall/gas/freestream.hpp"
#include "squall/mesh/grid_motion.hpp"
#include "squall/mesh/interface.hpp"
#include "squall/solver/boundary_conditions.hpp"
#include "squall/solver/forces.hpp"
#include "squall/solver/lusgs.hpp"
#include "squall/solver/newton_krylov.hpp"
#include "squall/solver/residual.hpp"
#include "squall/solver/roe_jacobian.hpp"
#include "squall/solver/viscous.hpp"

namespace squall {

/// \brief Non-positive or non-finite density or pressure: where and when.
struct divergence_error : std::runtime_error {
  int block, i, j, k, iteration;
  divergence_error(const std::string& msg, int b, int ii, int jj, int kk, int it)
      : std::runtime_error(msg), block(b), i(ii), j(jj), k(kk), iteration(it) {}
};

/// \brief Settings of the pseudo-time iteration.
struct steady_settings {
  double cfl = 10.0;
  double omega = 1.0;        ///< LU-SGS spectral-radius scaling in D
  double cfl_start = 1.0;    ///< CFL ramped geometrically from this ...
  int cfl_ramp_iterations = 50;  ///< ... to cfl over this many iterations
  /// lusgs: every iteration one LU-SGS step; newton_krylov: after nk.lusgs_iterations of
  /// them, every iteration one Newton-Krylov step (newton_krylov.hpp)
  steady_method method = steady_method::lusgs;
  newton_krylov_settings nk{};
};

/// \brief The flow state and operators of a multiblock Euler problem.
template <int Dim, class Real = double>
class euler_solver {
 public:
  static constexpr std::size_t N = n_vars<Dim>;
  using real_type = Real;
  using field_type = cell_field<Real, N>;
  /// \brief A gust's field velocity v_g(x, t) at a point (Real: a complex step may ride
  /// on the gust's parameters and on the moving nodes).
  using gust_function = std::function<svec<Real, Dim>(const svec<Real, Dim>&, double)>;

  euler_solver(std::vector<block<Dim, Real>> blocks, std::vector<bc_patch> patches,
               freestream<Real, Dim> fs, discretisation disc, steady_settings set = {},
               ideal_gas gas = {}, const std::vector<periodic_pair<Dim>>& periodic = {})
      : m_blocks(std::move(blocks)), m_patches(std::move(patches)), m_fs(fs), m_disc(disc),
        m_set(set), m_gas(gas) {
    for (const auto& p : m_patches)
      if (p.block < 0 || p.block >= int(m_blocks.size()))
        throw std::invalid_argument("boundary patch names block " + std::to_string(p.block + 1) +
                                    " of " + std::to_string(m_blocks.size()));
    m_links = find_interfaces(m_blocks, m_patches, 1e-6, periodic);
    const std::size_t nb = m_blocks.size();
    m_q.resize(nb);
    m_w.resize(nb);
    m_r.resize(nb);
    m_dq.resize(nb);
    m_lam.resize(nb);
    m_diag.resize(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t np = m_blocks[b].n_padded();
      m_q[b] = field_type(np);
      m_w[b] = field_type(np);
      m_r[b] = field_type(np);
    }
    m_ctx.gas = &m_gas;
    m_ctx.w_inf = m_fs.primitive(m_gas);
    index_by_block();
    set_uniform(m_fs.conservative(m_gas));
  }

  // ---- access -------------------------------------------------------------------
  const std::vector<block<Dim, Real>>& blocks() const { return m_blocks; }
  const std::vector<bc_patch>& patches() const { return m_patches; }
  const std::vector<halo_link>& links() const { return m_links; }
  const ideal_gas& gas() const { return m_gas; }
  const freestream<Real, Dim>& free_stream() const { return m_fs; }
  const discretisation& disc() const { return m_disc; }
  const steady_settings& settings() const { return m_set; }
  /// \brief New pseudo-time settings (CFL, method, Newton-Krylov keys) from the next iteration on.
  void set_settings(const steady_settings& s) { m_set = s; }
  field_type& q(std::size_t b) { return m_q[b]; }
  const field_type& q(std::size_t b) const { return m_q[b]; }
  const field_type& w(std::size_t b) const { return m_w[b]; }
  /// \brief R of block b from the last residual(), or from the last iterate() when the
  /// residual is kept (keep_residual); otherwise its storage holds dQ and this throws
  /// std::logic_error.
  const field_type& r(std::size_t b) const {
    require_residual("r(b)");
    return m_r[b];
  }
  /// \brief Whether iterate() keeps R apart from dQ (false, the default: the LU-SGS
  /// sweeps write dQ over R, one field less per block: bench/README.md, session 7). Keep
  /// it to read r(b) or residual_max() after iterate(); the iteration is the same bits.
  void keep_residual(bool keep) {
    m_keep_r = keep;
    m_dq.assign(m_blocks.size(), field_type());
    if (keep)
      for (const std::size_t b : m_local) m_dq[b] = field_type(m_blocks[b].n_padded());
    m_r_is_residual = false;
  }
  bool keeps_residual() const { return m_keep_r; }
  int iteration() const { return m_iter; }
  std::size_t n_cells() const {
    std::size_t n = 0;
    for (const auto& B : m_blocks) n += B.n_interior();
    return n;
  }
  /// \brief Viscous terms (thin-layer NS, Sutherland; Baldwin-Lomax when turbulent):
  /// walls become no-slip adiabatic, the residual and the face radii gain the viscous
  /// parts (viscous.hpp), forces the wall shear. model none restores the Euler solver.
  void set_viscous(const viscous_settings& s) {
    m_viscous = viscous_state<Dim, Real>(s, m_gas, to_double(m_fs.mach), m_blocks, m_patches);
    m_ctx.no_slip = m_viscous.enabled();
  }
  const viscous_state<Dim, Real>& viscous() const { return m_viscous; }

  /// \brief Function giving ghost states on `prescribed` patches.
  void set_prescribed(std::function<state<Real, Dim>(const svec<Real, Dim>&)> f) {
    m_ctx.prescribed = std::move(f);
  }

  /// \brief Every interior cell to the conserved state u.
  void set_uniform(const state<Real, Dim>& u) {
    for (const std::size_t b : m_local) each_cell(b, [&](std::ptrdiff_t p, int, int, int) { m_q[b].set(p, u); });
  }

  // ---- blocks over ranks (core/block_comm.hpp; MPI in mpi/mpi_comm.hpp) -------------
  /// \brief Keep only the blocks b with owner[b] == comm->rank() on this rank (their state
  /// is kept, the fields of the others are freed); from now on every operator is
  /// collective over the ranks of comm. Halos whose donor is on another rank arrive in
  /// one non-blocking message per neighbour rank, packed in link order; norms and forces
  /// are summed per block (per patch) and then over all blocks (patches) in index order,
  /// as the serial solver sums them, so a run on any number of ranks gives the serial
  /// run's bits. Errors (divergence) are agreed: every rank throws the one of the
  /// lowest block. Call on every rank with the same owners (mesh/partition.hpp).
  void distribute(std::shared_ptr<const block_comm> comm, std::vector<int> owner) {
    if (!comm) throw std::invalid_argument("euler_solver::distribute: no communicator");
    if (owner.size() != m_blocks.size())
      throw std::invalid_argument("euler_solver::distribute: " + std::to_string(owner.size()) + " owners for " +
                                  std::to_string(m_blocks.size()) + " blocks");
    for (const int r : owner)
      if (r < 0 || r >= comm->size())
        throw std::invalid_argument("euler_solver::distribute: owner rank " + std::to_string(r) + " of " +
                                    std::to_string(comm->size()) + " ranks");
    if (m_comm) gather_blocks();
    m_comm = std::move(comm);
    m_owner = std::move(owner);
    const int me = m_comm->rank();
    for (std::size_t b = 0; b < m_blocks.size(); ++b)
      if (m_owner[b] != me) free_block(b);
    index_by_block();
    plan_exchange();
  }

  /// \brief Every block's state on every rank and the solver serial again (collective):
  /// for outputs that read all blocks (writers, each_wall_face_force). No-op when serial.
  void gather_blocks() {
    if (!m_comm) return;
    gather_fields(m_q);
    if (!m_qn.empty()) {
      gather_fields(m_qn);
      gather_fields(m_qnm1);
    }
    for (std::size_t b = 0; b < m_blocks.size(); ++b)
      if (!is_local(b)) {
        const std::size_t np = m_blocks[b].n_padded();
        m_w[b] = field_type(np);
        m_r[b] = field_type(np);
        if (m_keep_r) m_dq[b] = field_type(np);
      }
    m_comm.reset();
    m_owner.clear();
    m_remote.clear();
    m_send_links.clear();
    m_send_buf.clear();
    m_recv_buf.clear();
    index_by_block();
    update_grid();  // the blocks that were elsewhere move to time() as well
  }

  /// \brief The messages of update_primitive (collective; no-op when serial): send the
  /// primitive state of the donors whose ghosts are on other ranks, receive ours (copied
  /// into the halos by update_primitive). Public for the benchmark of its share.
  void exchange_halos() {
    if (!m_comm) return;
    for (std::size_t p = 0; p < m_send_links.size(); ++p) {
      auto& buf = m_send_buf[p];
      buf.clear();
      for (const std::size_t i : m_send_links[p]) {
        const auto& l = m_links[i];
        for (std::size_t v = 0; v < N; ++v) pack_bytes(buf, m_w[std::size_t(l.donor_block)](v, l.donor));
      }
    }
    m_comm->exchange(m_send_buf, m_recv_buf);
  }

  /// \brief Whether block b's state lives on this rank (always, when serial).
  bool is_local(std::size_t b) const { return m_owner.empty() || m_owner[b] == m_comm->rank(); }
  /// \brief This rank's blocks, in index order.
  const std::vector<std::size_t>& local_blocks() const { return m_local; }
  /// \brief The communicator of a distributed solver, or null.
  const block_comm* comm() const { return m_comm.get(); }

  /// \brief Visit interior cells of block b: f(padded index, i, j, k).
  template <class F>
  void each_cell(std::size_t b, F&& f) const {
    const auto& B = m_blocks[b];
    const int nk = Dim == 3 ? B.n(2) : 1;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < B.n(1); ++j)
        for (int i = 0; i < B.n(0); ++i) f(B.idx(i, j, k), i, j, k);
  }

  // ---- operators ------------------------------------------------------------------
  /// \brief Primitive variables of the interior, then halos: interfaces, then patches.
  void update_primitive() {
    m_ctx.gas = &m_gas;  // the solver may have been copied or moved since construction
    for_blocks([&](std::size_t b) {
      each_cell_batch_threads(b, [&]<class T>(T, std::ptrdiff_t p, int) {
        store_cells(m_w[b], p, m_gas.to_primitive<Dim>(load_cells<T>(m_q[b], p)));
      });
    });
    // halos of block b: written only by b's links and patches (in the serial order),
    // read from interior cells, which no block writes in this pass
    exchange_halos();
    for_blocks([&](std::size_t b) {
      for (const std::size_t i : m_block_links[b]) {
        const auto& l = m_links[i];
        if (m_remote.empty() || m_remote[i].first < 0) {
          m_w[b].set(l.ghost, m_w[l.donor_block].get(l.donor));
        } else {  // the donor's value arrived from its rank (exchange_halos)
          const std::byte* src = m_recv_buf[std::size_t(m_remote[i].first)].data() + m_remote[i].second;
          for (std::size_t v = 0; v < N; ++v) std::memcpy(&m_w[b](v, l.ghost), src + v * sizeof(Real), sizeof(Real));
        }
      }
      // the patches of one face in their order, the faces on the threads for a lone
      // block (serial inside threads over blocks): a patch writes only the ghosts of its
      // face and reads interior cells, so faces are independent (same bits)
      const auto& faces = m_block_patch_faces[b];
      const auto face_patches = [&](std::size_t f) {
        for (const std::size_t i : faces[f]) apply_bc(m_blocks[b], m_patches[i], m_ctx, m_w[b], rates(b));
      };
      if (worth_threads(m_blocks[b].n_interior())) parallel_for(faces.size(), face_patches);
      else
        for (std::size_t f = 0; f < faces.size(); ++f) face_patches(f);
    });
  }

  /// \brief R(Q) on every block (sum of outward fluxes) and the face spectral radii.
  void residual() {
    update_primitive();
    for_blocks([&](std::size_t b) { block_residual(b); });
    m_r_is_residual = true;
    m_res_imag.reset();
  }

  /// \brief RMS over all cells of the density residual per unit volume.
  /// Summed per block, then over the blocks in order: the same bits on any thread count.
  double residual_norm() const {
    std::vector<double> s(m_blocks.size(), 0.0);
    for_blocks([&](std::size_t b) { add_density_residual_sum2(b, s[b]); });
    return rms_over_cells(s);
  }

  /// \brief RMS over all cells of the imaginary part of the density residual per unit
  /// volume: the convergence monitor of a complex-step run (0 for real storage).
  ///
  /// With Q = Q0 + i h Q', Im R(Q) = h (dR/dQ Q' + dR/dx x') + O(h^3), so this norm is
  /// h times the residual of the linear problem the derivative solves; the LU-SGS
  /// iteration converges it at the asymptotic rate of the real part, and a driver should
  /// iterate until both drops (residual_norm and this one, each relative to its first
  /// value) are reached. Read it after iterate() (which takes it from R before its sweeps
  /// write dQ over R) or residual().
  double residual_norm_imag() const {
    if constexpr (!scalar_traits<Real>::is_complex) {
      return 0.0;
    } else {
      if (m_res_imag) return *m_res_imag;
      require_residual("residual_norm_imag()");
      std::vector<double> s(m_blocks.size(), 0.0);
      for_blocks([&](std::size_t b) { add_imag_density_residual_sum2(b, s[b]); });
      return rms_over_cells(s);
    }
  }

  /// \brief Largest |R_v / V| over all cells and variables (free-stream checks).
  double residual_max() const {
    require_residual("residual_max()");
    double m = 0.0;
    for (const std::size_t b : m_local)
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v)
          m = std::max(m, std::fabs(to_double(m_r[b](v, p) / m_blocks[b].volume(p))));
      });
    return m_comm ? m_comm->max(m) : m;
  }

  /// \brief One pseudo-time LU-SGS iteration with local time steps; returns the
  /// residual norm before the update. Throws divergence_error on a non-physical state.
  double iterate() {
    if (m_set.method == steady_method::newton_krylov && m_iter >= m_set.nk.lusgs_iterations) return newton_iterate();
    update_primitive();
    const double cfl = current_cfl();
    std::vector<double> s(m_blocks.size(), 0.0), s_im(scalar_traits<Real>::is_complex ? m_blocks.size() : 0, 0.0);
    std::vector<char> ok(m_blocks.size(), 1);
    // one pass of the threads over the blocks from the halos to the checked new state:
    // fewer barriers, and each block's R, radii and D are still in cache for its sweeps
    // (session 6 of bench/README.md); the norm and the check act after all blocks. The
    // norms read R before the sweeps write dQ over it (unless R is kept apart).
    for_blocks([&](std::size_t b) {
      block_residual(b);
      add_density_residual_sum2(b, s[b]);
      if constexpr (scalar_traits<Real>::is_complex) add_imag_density_residual_sum2(b, s_im[b]);
      const auto& B = m_blocks[b];
      const auto& lam = m_lam[b];
      // D from the face radii where the sweeps need it, not stored (bench/README.md, session 7)
      const auto diag = [&]<class T>(std::type_identity<T>, std::ptrdiff_t p) {
        T sum(0.0);
        for (int d = 0; d < Dim; ++d)
          sum += simd_load<T>(lam[d].data() + p) + simd_load<T>(lam[d].data() + p + B.stride(d));
        // V/dt = (1/2) sum lambda / CFL  (local time step dt = CFL V / (sum lambda / 2))
        return T(0.5) * sum * T(1.0 / cfl + m_set.omega);
      };
      lusgs_sweeps<Dim>(m_gas, B, m_q[b], lam, diag, m_r[b], dq(b), 1.0, nullptr, true);  // dq from -R
      ok[b] = states_ok(b);
    });
    m_r_is_residual = m_keep_r;
    const double res = rms_over_cells(s);  // residual_norm()
    if constexpr (scalar_traits<Real>::is_complex) m_res_imag = rms_over_cells(s_im);  // residual_norm_imag()
    if (!std::isfinite(res)) throw_divergence_anywhere();
    apply_update(ok);
    ++m_iter;
    return res;
  }

  // ---- Newton-Krylov steady steps (newton_krylov.hpp) ------------------------------
  /// \brief A state-sized vector: one field per block, interior cells used (halos unused).
  using krylov_vector = std::vector<field_type>;

  /// \brief One Newton step of pseudo-transient continuation (newton_krylov.hpp): the
  /// CFL from SER, (V/dt + dR/dQ) dQ = -R by FGMRES with the LU-SGS preconditioner, Q +=
  /// dQ scaled to at most nk.max_change in rho and p. Returns the residual norm before the
  /// update, as iterate(); the state of the last residual evaluation is Q before the
  /// update, as after iterate() (forces(ref, false) reads it).
  double newton_iterate() {
    const auto& nk = m_set.nk;
    // the Krylov solve needs R0, dQ and a stored D apart (the LU-SGS iteration writes dQ
    // over R and computes D inside its sweeps): the kept layout from the first Newton step
    if (!m_keep_r) keep_residual(true);
    const double res = linearise();
    if (!std::isfinite(res)) throw_divergence_anywhere();
    // SER (Mulder & van Leer 1985): the CFL follows the residual's fall, from the LU-SGS CFL
    m_nk_cfl = m_nk_res > 0.0 && res > 0.0 ? m_nk_cfl * std::pow(m_nk_res / res, nk.ser_exponent) : m_set.cfl;
    m_nk_cfl = std::clamp(m_nk_cfl, std::min(m_set.cfl, m_set.cfl_start), std::max(m_set.cfl, nk.cfl_max));
    m_nk_res = res;
    set_pseudo_time(m_nk_cfl);
    prepare_preconditioner();
    krylov_vector b(m_blocks.size());
    for (const std::size_t bl : m_local) b[bl] = field_type(m_blocks[bl].n_padded());
    for_blocks([&](std::size_t bl) {
      each_cell(bl, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) b[bl](v, p) = -m_nk_r0[bl](v, p);
      });
    });
    m_nk_last = solve_linearised(b, m_dq, nk.linear_tol);
    // back to the base state's primitive variables and residual (what iterate() leaves)
    restore_base();
    m_nk_fallback = !(m_nk_last.residual < 0.99);
    if (m_nk_fallback) {
      // the Krylov space did not reduce the linear residual at all (measured on the NACA
      // 0012 M 0.8 O-grid at CFL 1000: the Jacobian products there are not what the steps
      // need): this step is an LU-SGS iteration at the LU-SGS CFL, and SER goes on from a
      // tenth of the CFL (down to cfl_start), where the linear solves converge again
      set_pseudo_time(m_set.cfl);
      for_blocks([&](std::size_t bl) {
        lusgs_sweeps<Dim>(m_gas, m_blocks[bl], m_q[bl], m_lam[bl], m_diag[bl], m_r[bl], m_dq[bl], 1.0, nullptr, true);
      });
      m_nk_cfl = std::max(std::min(m_set.cfl, m_set.cfl_start), 0.1 * m_nk_cfl);
    }
    // the update scaled so that no cell's density or pressure changes by more than max_change
    std::vector<double> worst(m_blocks.size(), 0.0);
    for_blocks([&](std::size_t bl) {
      each_cell(bl, [&](std::ptrdiff_t p, int, int, int) {
        const auto u = m_q[bl].get(p), du = m_dq[bl].get(p);
        const double rho = to_double(u[0]), pr = to_double(m_gas.pressure<Dim>(u));
        const double dp = to_double(m_gas.pressure<Dim>(u + du)) - pr;
        worst[bl] = std::max({worst[bl], std::fabs(to_double(du[0])) / rho, std::fabs(dp) / pr});
      });
    });
    double w = 0.0;
    for (const double x : worst) w = std::max(w, x);
    if (m_comm) w = m_comm->max(w);
    m_nk_relax = std::isfinite(w) && w > nk.max_change ? nk.max_change / w : 1.0;  // not finite: apply_update throws
    std::vector<char> ok(m_blocks.size(), 1);
    for_blocks([&](std::size_t bl) {
      if (m_nk_relax < 1.0)
        each_cell(bl, [&](std::ptrdiff_t p, int, int, int) {
          for (std::size_t v = 0; v < N; ++v) m_dq[bl](v, p) *= Real(m_nk_relax);
        });
      ok[bl] = states_ok(bl);
    });
    apply_update(ok);
    ++m_iter;
    return res;
  }

  /// \brief The base of the linearised operator at the current Q: R0 = R(Q) with the
  /// face radii (halos exchanged as residual() does), Q0 and R0 kept. Returns the
  /// residual norm. Then set_pseudo_time(cfl), then apply_linearised / solve_linearised.
  double linearise() {
    update_primitive();
    std::vector<double> s(m_blocks.size(), 0.0);
    for_blocks([&](std::size_t b) {
      block_residual(b);
      add_density_residual_sum2(b, s[b]);
    });
    m_nk_q0 = m_q;
    m_nk_r0 = m_r;
    return rms_over_cells(s);
  }

  /// \brief V/dt_local at `cfl` (dt = CFL V / (sum lambda / 2), as iterate()) and the
  /// LU-SGS diagonal D = V/dt + (omega/2) sum lambda from the base's face radii.
  void set_pseudo_time(double cfl) {
    m_nk_vdt.resize(m_blocks.size());
    for_blocks([&](std::size_t b) {
      const auto& B = m_blocks[b];
      m_nk_vdt[b].assign(B.n_padded(), Real(0.0));
      if (m_diag[b].size() != B.n_padded()) m_diag[b].assign(B.n_padded(), Real(1.0));  // not kept by iterate()
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        Real sum(0.0);
        for (int d = 0; d < Dim; ++d) sum += m_lam[b][d][p] + m_lam[b][d][p + B.stride(d)];
        m_nk_vdt[b][p] = Real(0.5 / cfl) * sum;
        m_diag[b][p] = Real(0.5) * sum * Real(1.0 / cfl + m_set.omega);
      });
    });
  }

  /// \brief The factor making the RMS of (factor v) nk.fd_step (1 + RMS |Q0|) (Knoll &
  /// Keyes 2004, Sec. 2.2): the finite-difference step of apply_linearised and the input
  /// scale of precondition_linearised; 0 for v = 0. RMS |Q0| once per linear solve.
  double perturbation_scale(const krylov_vector& v) {
    const double n = double(n_cells() * N);
    const double vn = std::sqrt(std::fabs(to_double(krylov_dot(v, v))) / n);
    if (!(vn > 0.0)) return 0.0;
    if (!(m_nk_qrms > 0.0)) m_nk_qrms = std::sqrt(std::fabs(to_double(krylov_dot(m_nk_q0, m_nk_q0))) / n);
    return m_set.nk.fd_step * (1.0 + m_nk_qrms) / vn;
  }

  /// \brief out = (V/dt + dR/dQ) z at the base state: dR/dQ z by the one-sided difference
  /// (R(Q0 + eps z) - R0) / eps of the full residual (halos exchanged inside), eps so that
  /// the perturbation's RMS is nk.fd_step (1 + RMS |Q0|) (Knoll & Keyes 2004, Sec. 2.2).
  void apply_linearised(const krylov_vector& z, krylov_vector& out) {
    const double eps = perturbation_scale(z);
    if (!(eps > 0.0)) {
      krylov_scale(out, Real(0.0));
      return;
    }
    for_blocks([&](std::size_t b) {
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) m_q[b](v, p) = m_nk_q0[b](v, p) + Real(eps) * z[b](v, p);
      });
    });
    residual();
    for_blocks([&](std::size_t b) {
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v)
          out[b](v, p) = m_nk_vdt[b][p] * z[b](v, p) + (m_r[b](v, p) - m_nk_r0[b](v, p)) / Real(eps);
        for (std::size_t v = 0; v < N; ++v) m_q[b](v, p) = m_nk_q0[b](v, p);
      });
    });
  }

  /// \brief z = M^-1 v: the LU-SGS sweeps of the first-order implicit operator
  /// (V/dt + first-order dR/dQ), block by block (halo neighbours contribute nothing).
  /// The sweeps' flux increments F(q + dq) - F(q) are linear in dq only for dq small
  /// beside q, and a unit Krylov vector's M^-1 v is not (of the order of Q in small
  /// cells, or a negative density): so they sweep sigma v, with sigma making the RMS of
  /// sigma v nk.fd_step (1 + RMS |Q0|), and z = M^-1 (sigma v) / sigma.
  void precondition_linearised(const krylov_vector& v, krylov_vector& z) {
    if (m_set.nk.preconditioner != newton_preconditioner::lusgs) return roe_precondition(v, z);
    const double sigma = perturbation_scale(v);
    if (!(sigma > 0.0)) {
      krylov_scale(z, Real(0.0));
      return;
    }
    for_blocks([&](std::size_t b) {
      auto& sv = m_r[b];  // scratch during a linear solve (restore_base puts R0 back)
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t k = 0; k < N; ++k) sv(k, p) = Real(sigma) * v[b](k, p);
      });
      lusgs_sweeps<Dim>(m_gas, m_blocks[b], m_nk_q0[b], m_lam[b], m_diag[b], sv, z[b], 1.0, nullptr, false);
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t k = 0; k < N; ++k) z[b](k, p) /= Real(sigma);
      });
    });
  }

  /// \brief Which faces of the preconditioner matrix prepare_preconditioner assembles.
  enum class jacobian_update {
    by_lag,            ///< every nk.jacobian_lag-th call (Newton steps: Q0 moves each step)
    faces,             ///< all of them (a new Q0)
    pseudo_time_only,  ///< none: Q0 is the last assembly's (a sensitivity solve about a fixed
                       ///< state), only V/dt is new
  };
  /// \brief After linearise() and set_pseudo_time(): assemble and factor the first-order
  /// block Jacobian V/dt + dR1/dQ of every block at Q0 (roe_jacobian.hpp) when
  /// nk.preconditioner is roe_ilu or roe_sgs (the faces as `update` says, else only the
  /// new V/dt); nothing for lusgs. newton_iterate calls it by lag.
  void prepare_preconditioner(jacobian_update update = jacobian_update::by_lag) {
    const auto kind = m_set.nk.preconditioner;
    if (kind == newton_preconditioner::lusgs) return;
    if (m_nk_pc.n_blocks() != m_blocks.size()) m_nk_pc.set_topology(m_blocks, m_patches, m_links);
    const bool fresh = m_nk_pc_age <= 0 || update == jacobian_update::faces ||
                       (update == jacobian_update::by_lag && m_nk_pc_age >= std::max(1, m_set.nk.jacobian_lag));
    m_nk_pc_age = fresh ? 1 : m_nk_pc_age + 1;
    for_blocks([&](std::size_t b) {
      if (fresh)
        m_nk_pc.assemble(b, m_gas, m_disc, m_blocks[b], m_nk_q0[b], m_w[b], m_nk_vdt[b], m_ctx, rates(b));
      else
        m_nk_pc.set_pseudo_time(b, m_blocks[b], m_nk_vdt[b]);
      m_nk_pc.factor(b, kind == newton_preconditioner::roe_ilu ? block_factorisation::ilu0 : block_factorisation::sgs);
    });
  }
  /// \brief The assembled first-order Jacobian of the last prepare_preconditioner().
  const roe_jacobian<Dim>& preconditioner_matrix() const noexcept { return m_nk_pc; }
  /// \brief V/dt_local of block b from the last set_pseudo_time().
  const std::vector<Real>& pseudo_time_diagonal(std::size_t b) const { return m_nk_vdt[b]; }

  /// \brief z = M^-1 v with the factored first-order Jacobian: each block's sweeps
  /// (roe_jacobian::solve), then nk.preconditioner_sweeps - 1 defect corrections z +=
  /// M^-1 (v - A z) with the whole assembled A (the interfaces coupled, lagged by one
  /// sweep). Exactly linear in v, so no input scaling as the LU-SGS sweeps need.
  void roe_precondition(const krylov_vector& v, krylov_vector& z) {
    for_blocks([&](std::size_t b) { m_nk_pc.solve(b, m_blocks[b], v[b], z[b]); });
    for (int sweep = 1; sweep < m_set.nk.preconditioner_sweeps; ++sweep) {
      // the defect in R's storage (scratch during a linear solve: restore_base puts R0 back)
      for_blocks([&](std::size_t b) { m_nk_pc.multiply(b, m_blocks[b], z, m_r[b]); });
      for_blocks([&](std::size_t b) {
        auto& r = m_r[b];
        each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
          for (std::size_t k = 0; k < N; ++k) r(k, p) = v[b](k, p) - r(k, p);
        });
        m_nk_pc.solve(b, m_blocks[b], r, r);  // in place: a cell's v is read before its z is written
        each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
          for (std::size_t k = 0; k < N; ++k) z[b](k, p) += r(k, p);
        });
      });
    }
  }

  /// \brief x with (V/dt + dR/dQ) x = b to `tol` (relative) by FGMRES(nk.krylov_dim),
  /// nk.max_cycles cycles, preconditioned by precondition_linearised. After linearise()
  /// and set_pseudo_time(); leaves Q at Q0 but the primitive variables, R and the face
  /// radii of the last perturbed evaluation (newton_iterate restores them).
  krylov_result solve_linearised(const krylov_vector& b, krylov_vector& x, double tol) {
    m_nk_qrms = 0.0;
    const krylov_space sp{this};
    return fgmres<Real>(
        sp, [&](const krylov_vector& z, krylov_vector& o) { apply_linearised(z, o); },
        [&](const krylov_vector& v, krylov_vector& z) { precondition_linearised(v, z); }, b, x, m_set.nk.krylov_dim,
        m_set.nk.max_cycles, tol, m_nk_work);
  }

  /// \brief Bilinear dot product over every interior cell and variable, summed per block
  /// and then in block order (the same bits on any thread or rank count).
  Real krylov_dot(const krylov_vector& x, const krylov_vector& y) const {
    std::vector<Real> s(m_blocks.size(), Real(0.0));
    for_blocks([&](std::size_t b) {
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) s[b] += x[b](v, p) * y[b](v, p);
      });
    });
    if (m_comm) share(s, [&](std::size_t b) { return m_owner[b]; });
    return sum_in_order(s);
  }
  void krylov_scale(krylov_vector& x, const Real& a) const {
    for_blocks([&](std::size_t b) {
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) x[b](v, p) *= a;
      });
    });
  }
  /// \brief A zero state-sized vector (this rank's blocks allocated).
  krylov_vector krylov_zero() const {
    krylov_vector x(m_blocks.size());
    for (const std::size_t b : m_local) x[b] = field_type(m_blocks[b].n_padded());
    return x;
  }

  /// \brief The vector space of fgmres over the state (interior cells of this rank's blocks).
  struct krylov_space {
    euler_solver* s;
    using vector = krylov_vector;
    vector make() const { return s->krylov_zero(); }
    Real dot(const vector& x, const vector& y) const { return s->krylov_dot(x, y); }
    void scale(vector& x, const Real& a) const { s->krylov_scale(x, a); }
    void axpy(const Real& a, const vector& x, vector& y) const {
      s->for_blocks([&](std::size_t b) {
        s->each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
          for (std::size_t v = 0; v < N; ++v) y[b](v, p) += a * x[b](v, p);
        });
      });
    }
    void assign(vector& y, const vector& x) const {
      s->for_blocks([&](std::size_t b) {
        s->each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
          for (std::size_t v = 0; v < N; ++v) y[b](v, p) = x[b](v, p);
        });
      });
    }
  };

  /// \brief What the last Newton step's linear solve reached.
  const krylov_result& last_krylov() const noexcept { return m_nk_last; }
  /// \brief The last Newton step's CFL number (SER) and the factor its update was scaled by.
  double newton_cfl() const noexcept { return m_nk_cfl; }
  double newton_relaxation() const noexcept { return m_nk_relax; }
  /// \brief Whether the last Newton step fell back to an LU-SGS update (no linear progress).
  bool newton_fallback() const noexcept { return m_nk_fallback; }

  /// \brief One physical time step of Eq. 2: Newton-like subiterations of LU-SGS with
  /// three-point backward differencing (phi = 0.5: second order; phi = 0: first order,
  /// the standard LU-SGS with one subiteration). The first step of a run uses phi = 0,
  /// since Q^{n-1} does not exist yet. Returns the last subiteration's residual norm.
  ///
  /// In finite-volume form, with phi_i = 1/(1+phi):
  ///   [V/dt + phi_i dR/dQ] dQ = -phi_i { ((1+phi) Q^p - (1+2phi) Q^n + phi Q^{n-1}) V/dt + R(Q^p) }
  /// and the LU-SGS factorisation of the bracket as in the steady iteration.
  double physical_step(double dt, int subiterations, double phi) {
    begin_step(dt, phi);
    double res = 0.0;
    for (int sub = 0; sub < subiterations; ++sub) res = subiterate();
    end_step();
    return res;
  }

  /// \brief Open physical step n+1 (of Eq. 2): keep the earlier volumes, advance the
  /// clock by dt, move the grid to t^{n+1}. Then subiterate() as often as wanted (a
  /// coupled driver updates the motion in between) and end_step().
  void begin_step(double dt, double phi) {
    if (m_qn.size() != m_blocks.size()) {
      m_qn = m_q;
      m_qnm1 = m_q;
      m_steps = 0;
    }
    m_dt = dt;
    m_phi = m_steps == 0 ? 0.0 : phi;  // the first step is first order: no Q^{n-1}
    if (m_voln.size() != m_blocks.size()) {
      m_voln.resize(m_blocks.size());
      for (std::size_t b = 0; b < m_blocks.size(); ++b) m_voln[b] = m_blocks[b].volume();
    }
    m_volnm1 = m_voln;
    for (std::size_t b = 0; b < m_blocks.size(); ++b) m_voln[b] = m_blocks[b].volume();
    m_time += dt;
    m_step_res.clear();
    update_grid();
  }

  /// \brief One Newton subiteration of Eq. 2 in the open step; returns the RMS density
  /// row of the unsteady residual per unit volume before the update.
  double subiterate() {
    const double dt = m_dt, ph = m_phi, phi_i = 1.0 / (1.0 + ph);
    update_primitive();
    std::vector<double> s2(m_blocks.size(), 0.0);  // per block, summed in block order
    std::vector<char> ok(m_blocks.size(), 1);
    for_blocks([&](std::size_t b) {  // per block from R to the checked new state, as iterate()
      block_residual(b);
      const auto& B = m_blocks[b];
      const auto* sd = rates(b);
      if (m_diag[b].size() != B.n_padded()) m_diag[b].assign(B.n_padded(), Real(1.0));  // unsteady runs only
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        Real sum(0.0);
        for (int d = 0; d < Dim; ++d) sum += m_lam[b][d][p] + m_lam[b][d][p + B.stride(d)];
        const Real v1 = B.volume(p), v0 = m_voln[b][p], vm = m_volnm1[b][p];
        m_diag[b][p] = v1 / Real(dt) + Real(0.5 * phi_i * m_set.omega) * sum;
        // S_GCL (Eq. 1): the defect of the discrete geometric conservation law, so a
        // uniform flow stays uniform on any moving, deforming grid and in any gust
        Real gcl(0.0);
        if (sd) {
          gcl = (Real(1.0 + ph) * v1 - Real(1.0 + 2.0 * ph) * v0 + Real(ph) * vm) / Real(dt);
          for (int d = 0; d < Dim; ++d) gcl -= (*sd)[d][p + B.stride(d)] - (*sd)[d][p];
        }
        for (std::size_t v = 0; v < N; ++v) {
          const Real bdf = (Real(1.0 + ph) * v1 * m_q[b](v, p) - Real(1.0 + 2.0 * ph) * v0 * m_qn[b](v, p) +
                            Real(ph) * vm * m_qnm1[b](v, p)) / Real(dt);
          const Real unsteady = bdf + m_r[b](v, p) - m_q[b](v, p) * gcl;
          if (v == 0) {
            const double x = to_double(unsteady / v1);
            s2[b] += x * x;
          }
          m_r[b](v, p) = Real(-phi_i) * unsteady;
        }
      });
      lusgs_sweeps<Dim>(m_gas, B, m_q[b], m_lam[b], m_diag[b], m_r[b], dq(b), phi_i, sd);
      ok[b] = states_ok(b);
    });
    m_r_is_residual = false;  // it holds the right-hand side of Eq. 2, or dQ
    m_res_imag.reset();
    apply_update(ok);
    m_step_res.push_back(rms_over_cells(s2));
    return m_step_res.back();
  }

  /// \brief The residual of every subiteration of the open (or last closed) physical
  /// step, in order (what subiterate() returned): how far the Newton subiterations
  /// converged Eq. 2 in that step.
  const std::vector<double>& step_residuals() const noexcept { return m_step_res; }

  /// \brief Close the open step: Q^{n+1} becomes Q^n.
  void end_step() {
    m_qnm1 = m_qn;
    m_qn = m_q;
    ++m_steps;
    ++m_iter;
  }

  /// \brief Recompute grid positions and face rates at time() (after a coupled driver
  /// changed the motion inside a step).
  void refresh_motion() { update_grid(); }

  /// \brief Physical time of the state (reference units length / V_inf).
  double time() const { return m_time; }
  /// \brief Physical time steps taken.
  int steps() const { return m_steps; }

  // ---- checkpoint support (coupling/checkpoint_state.hpp) ---------------------------
  /// \brief What a bit-for-bit restart between two physical steps needs: Q, Q^n and
  /// Q^{n-1} as stored (padded), the cell volumes of the BDF and GCL terms (voln is
  /// the volume at t^{n-1} once step n is closed, volnm1 at t^{n-2}; begin_step shifts
  /// them), the clock (a running sum of dt, so saved, not recomputed), the step and
  /// iteration counts. Node positions and face rates are not state: restore recomputes
  /// them from the reference grid, the motion and the gust at time().
  struct time_state {
    std::vector<field_type> q, qn, qnm1;
    std::vector<std::vector<Real>> voln, volnm1;
    double time = 0.0;
    int steps = 0, iteration = 0;
  };
  time_state save_time_state() const { return {m_q, m_qn, m_qnm1, m_voln, m_volnm1, m_time, m_steps, m_iter}; }
  /// \brief Continue from a saved time_state (of a solver on the same grid, with the
  /// same motion and gust set); throws std::invalid_argument when its sizes differ.
  void restore_time_state(time_state s) {
    const std::size_t nb = m_blocks.size();
    auto fields_fit = [&](const std::vector<field_type>& f, bool may_be_empty) {
      if (f.empty() && may_be_empty) return true;
      if (f.size() != nb) return false;
      for (std::size_t b = 0; b < nb; ++b)
        if (f[b].size() != (is_local(b) ? m_blocks[b].n_padded() : 0)) return false;
      return true;
    };
    auto volumes_fit = [&](const std::vector<std::vector<Real>>& v) {
      if (v.empty()) return true;
      if (v.size() != nb) return false;
      for (std::size_t b = 0; b < nb; ++b)
        if (v[b].size() != m_blocks[b].volume().size()) return false;
      return true;
    };
    if (!fields_fit(s.q, false) || !fields_fit(s.qn, true) || !fields_fit(s.qnm1, true) ||
        s.qn.size() != s.qnm1.size() || !volumes_fit(s.voln) || !volumes_fit(s.volnm1))
      throw std::invalid_argument("euler_solver::restore_time_state: the state is of another grid");
    m_q = std::move(s.q);
    m_qn = std::move(s.qn);
    m_qnm1 = std::move(s.qnm1);
    m_voln = std::move(s.voln);
    m_volnm1 = std::move(s.volnm1);
    m_time = s.time;
    m_steps = s.steps;
    m_iter = s.iteration;
    update_grid();
  }

  /// \brief Move the grid with m, rigid or deforming (positions at time(), metrics and
  /// face rates): harmonic plunge and pitch for verification, the airplane's modes.
  /// With complex storage the motion may carry a complex step (a coupled plunge driven
  /// by a complex state): nodes, metrics, face speeds and the GCL source then carry it.
  void set_motion(node_motion<Dim, Real> m) {
    if (m_reference.empty()) m_reference = m_blocks;
    m_motion = std::move(m);
    m_moving = true;
    m_samples.assign(m_motion.deformation ? m_blocks.size() : 0, std::nullopt);  // sampled at the first update
    update_grid();
  }

  /// \brief Field-velocity gust (Parameswaran & Baeder 1997): the gust velocity v_g(x, t)
  /// enters every face as a grid velocity -v_g, with its GCL source, so the flow state
  /// need not carry it and a gust over an empty domain leaves the flow uniform.
  void set_gust(gust_function v) {
    m_gust = std::move(v);
    update_grid();
  }
  /// \brief Force and moment coefficients on all wall patches.
  /// refresh = false uses the primitive state of the last residual evaluation (the
  /// state before the last update), which saves a pass over the field per iteration.
  force_coefficients<Real> forces(const reference_values<Dim>& ref, bool refresh = true) {
    if (refresh) update_primitive();
    // per patch, then over the patches in order: the same sum on any number of ranks
    std::vector<patch_force> pf(m_patches.size());
    const Real p_inf = m_fs.pressure(m_gas);
    for (std::size_t i = 0; i < m_patches.size(); ++i) {
      const auto& p = m_patches[i];
      if (p.type == bc_type::wall && is_local(std::size_t(p.block)))
        wall_force<Dim>(m_gas, m_blocks[p.block], p, m_w[p.block], m_disc, p_inf, moment_centre(ref), pf[i].F,
                        pf[i].M, rates(p.block), m_viscous.wall_coefficients());
    }
    if (m_comm) share(pf, [&](std::size_t i) { return m_owner[std::size_t(m_patches[i].block)]; });
    vec<Real, Dim> F{};
    svec<Real, 3> M{};
    for (std::size_t i = 0; i < m_patches.size(); ++i)
      if (m_patches[i].type == bc_type::wall) {
        F += pf[i].F;
        M += pf[i].M;
      }
    return coefficients<Dim>(F, M, m_fs, ref);
  }

  /// \brief Visit the force on every wall face, the terms forces() sums (dimensionless,
  /// rho_inf = V_inf = 1): f(x_ref, df) with x_ref the face centre on the undisplaced
  /// grid (where a mode shape is defined) and df the force on the face as it is now.
  /// The generalised forces of Eq. 5, F_i = int dp phi_i dS, are sums of df . phi_i(x_ref).
  template <class F>
  void each_wall_face_force(F&& f, bool refresh = true) {
    if (m_comm)
      throw std::logic_error("euler_solver::each_wall_face_force visits every block: gather_blocks() first");
    if (refresh) update_primitive();
    const Real p_inf = m_fs.pressure(m_gas);
    for (const auto& p : m_patches)
      if (p.type == bc_type::wall) {
        const auto& R = m_moving ? m_reference[p.block] : m_blocks[p.block];
        for_each_wall_face_force<Dim, Real>(
            m_gas, m_blocks[p.block], p, m_w[p.block], m_disc, p_inf,
            [&](const std::array<int, 3>& fc, const auto&, const vec<Real, Dim>& df) {
              f(R.face_centre(p.face.dir, fc[0], fc[1], fc[2]), df);
            },
            rates(p.block), m_viscous.wall_coefficients());
      }
  }

 private:
  struct patch_force {
    vec<Real, Dim> F{};
    svec<Real, 3> M{};
  };

  /// Entries of other ranks' items filled in from their owners (collective): each rank
  /// sends its items in index order, owner_of(i) names the rank of item i.
  template <class T, class OwnerOf>
  void share(std::vector<T>& items, OwnerOf owner_of) const {
    const int me = m_comm->rank();
    std::vector<std::byte> mine;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (owner_of(i) == me) pack_bytes(mine, items[i]);
    std::vector<std::size_t> counts;
    const auto all = m_comm->all_gather(mine, counts);
    std::size_t at = 0;
    for (int r = 0; r < m_comm->size(); ++r)
      for (std::size_t i = 0; i < items.size(); ++i)
        if (owner_of(i) == r) {
          if (r == me) at += sizeof(T);
          else items[i] = unpack_bytes<T>(all, at);
        }
  }
  /// Per-block partial sums of other ranks' blocks filled in (no-op when serial).
  void share_by_block(std::vector<double>& s) const {
    if (m_comm) share(s, [&](std::size_t b) { return m_owner[b]; });
  }
  /// sqrt(sum / n_cells) of per-block sums of squares over all blocks (other ranks'
  /// shares filled in), summed in block order: the same bits on any thread or rank count.
  double rms_over_cells(std::vector<double>& s) const {
    share_by_block(s);
    return std::sqrt(sum_in_order(s) / double(n_cells()));
  }

  /// Run f (which may throw divergence_error for a local block); distributed, the ranks
  /// then agree and all throw the error of the lowest block any of them met, so no rank
  /// is left waiting in the next collective while another unwinds.
  template <class F>
  void agree_on_divergence(F&& f) const {
    if (!m_comm) {
      f();
      return;
    }
    std::optional<divergence_error> err;
    try {
      f();
    } catch (const divergence_error& e) {
      err = e;
    }
    std::vector<std::byte> mine;
    pack_bytes(mine, int(err.has_value()));
    if (err) {
      for (const int x : {err->block, err->i, err->j, err->k, err->iteration}) pack_bytes(mine, x);
      const std::string msg = err->what();
      pack_bytes(mine, msg.size());
      for (const char c : msg) pack_bytes(mine, c);
    }
    std::vector<std::size_t> counts;
    const auto all = m_comm->all_gather(mine, counts);
    std::optional<divergence_error> first;
    std::size_t at = 0;
    for (int r = 0; r < m_comm->size(); ++r) {
      if (!unpack_bytes<int>(all, at)) continue;
      int v[5];
      for (int& x : v) x = unpack_bytes<int>(all, at);
      std::string msg(unpack_bytes<std::size_t>(all, at), ' ');
      for (char& c : msg) c = unpack_bytes<char>(all, at);
      if (!first || v[0] < first->block) first.emplace(msg, v[0], v[1], v[2], v[3], v[4]);
    }
    if (first) throw *first;
  }

  /// Release the fields of a block another rank owns.
  void free_block(std::size_t b) {
    m_q[b] = field_type();
    m_w[b] = field_type();
    m_r[b] = field_type();
    if (m_keep_r) m_dq[b] = field_type();
    m_diag[b] = {};
    m_lam[b] = {};
    if (!m_qn.empty()) {
      m_qn[b] = field_type();
      m_qnm1[b] = field_type();
    }
  }

  /// Which links' donors travel (collective plan, no messages): for each neighbour rank
  /// the links whose donor is here and ghost there (packed in link order), and for each
  /// local ghost with a remote donor where its value sits in that rank's message. Both
  /// sides walk the same global link list, so the orders agree.
  void plan_exchange() {
    const auto P = std::size_t(m_comm->size());
    const int me = m_comm->rank();
    m_send_links.assign(P, {});
    m_send_buf.assign(P, {});
    m_recv_buf.assign(P, {});
    std::vector<std::size_t> bytes(P, 0);
    m_remote.assign(m_links.size(), {-1, 0});
    for (std::size_t i = 0; i < m_links.size(); ++i) {
      const int g = m_owner[std::size_t(m_links[i].block)], d = m_owner[std::size_t(m_links[i].donor_block)];
      if (g == me && d != me) {
        m_remote[i] = {d, bytes[std::size_t(d)]};
        bytes[std::size_t(d)] += N * sizeof(Real);
      } else if (d == me && g != me) {
        m_send_links[std::size_t(g)].push_back(i);
      }
    }
    for (std::size_t p = 0; p < P; ++p) m_recv_buf[p].resize(bytes[p]);
  }

  /// Every block's field on every rank (collective), from its owner.
  void gather_fields(std::vector<field_type>& f) const {
    const int me = m_comm->rank();
    std::vector<std::byte> mine;
    for (const std::size_t b : m_local) {
      const auto& raw = f[b].raw();
      const std::size_t at = mine.size();
      mine.resize(at + raw.size() * sizeof(Real));
      std::memcpy(mine.data() + at, raw.data(), raw.size() * sizeof(Real));
    }
    std::vector<std::size_t> counts;
    const auto all = m_comm->all_gather(mine, counts);
    std::size_t at = 0;
    for (int r = 0; r < m_comm->size(); ++r)
      for (std::size_t b = 0; b < m_blocks.size(); ++b) {
        if (m_owner[b] != r) continue;
        const std::size_t bytes = m_blocks[b].n_padded() * N * sizeof(Real);
        if (r != me) {
          f[b] = field_type(m_blocks[b].n_padded());
          std::memcpy(f[b].raw().data(), all.data() + at, bytes);
        }
        at += bytes;
      }
  }

  /// Q, the primitive variables, R and the face radii of the base state again after the
  /// perturbed evaluations of a linear solve.
  void restore_base() {
    for_blocks([&](std::size_t b) {
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        for (std::size_t v = 0; v < N; ++v) m_q[b](v, p) = m_nk_q0[b](v, p);
      });
    });
    update_primitive();
    m_r = m_nk_r0;
  }

  /// Face rates of block b, or null for a grid at rest with no gust.
  const face_rates<Dim, Real>* rates(std::size_t b) const {
    return (m_moving || m_gust) && b < m_sdot.size() ? &m_sdot[b] : nullptr;
  }

  /// The moment centre where the motion has carried it.
  svec<Real, Dim> moment_centre(const reference_values<Dim>& ref) const {
    const auto c = broadcast<Real>(ref.moment_centre);
    return m_moving ? m_motion.position(c, m_time) : c;
  }

  /// Nodes and metrics at time(), then every face's s_dot = (x_dot - v_gust) . S.
  void update_grid() {
    if (!m_moving && !m_gust) return;
    m_sdot.resize(m_blocks.size());
    for_blocks([&](std::size_t b) {
      auto& B = m_blocks[b];
      // a deformation's fields at the block's reference nodes and face centres, once
      const block_deformation_samples<Dim>* S = nullptr;
      if (m_moving && m_motion.deformation) {
        if (!m_samples[b]) m_samples[b].emplace(*m_motion.deformation, m_reference[b]);
        S = &*m_samples[b];
      }
      if (m_moving) move_block(m_reference[b], m_motion, m_time, B, S ? &S->nodes : nullptr);
      const auto motion = m_motion.at(m_time);
      for (int d = 0; d < Dim; ++d) {
        m_sdot[b][d].assign(B.n_padded(), Real(0.0));
        for_each_face(B, d, [&](int i, int j, int k, std::ptrdiff_t p) {
          svec<Real, Dim> v{};
          if (S) {
            v = motion.velocity(m_reference[b].face_centre(d, i, j, k), S->faces[std::size_t(d)],
                                face_number(B, d, i, j, k));
          } else if (m_moving) {
            v = motion.velocity(m_reference[b].face_centre(d, i, j, k));
          }
          if (m_gust) v -= m_gust(B.face_centre(d, i, j, k), m_time);
          Real sd(0.0);
          for (int c = 0; c < Dim; ++c) sd += v[c] * B.face(d, c, p);
          m_sdot[b][d][p] = sd;
        });
      }
    });
  }


  /// R and the face radii of block b (inviscid, then the viscous terms: thin-layer H_v,
  /// lam += 2 nu) from its primitive variables, halos filled.
  void block_residual(std::size_t b) {
    inviscid_residual<Dim>(m_gas, m_blocks[b], m_w[b], m_disc, m_r[b], m_lam[b], rates(b));
    m_viscous.add_block_residual(b, m_blocks, m_w, m_r, m_lam);
  }

  /// dQ of block b: its own field when R is kept, else R's storage (the sweeps read a
  /// cell's R before they write its dQ: lusgs.hpp).
  field_type& dq(std::size_t b) { return m_keep_r ? m_dq[b] : m_r[b]; }
  const field_type& dq(std::size_t b) const { return m_keep_r ? m_dq[b] : m_r[b]; }

  void require_residual(const char* what) const {
    if (!m_r_is_residual)
      throw std::logic_error(std::string("euler_solver::") + what +
                             ": R is not stored (iterate() wrote dQ over it, or a subiteration its right-hand "
                             "side): call residual() first, or keep_residual(true) before iterating");
  }

  /// s += (Im R_rho / V)^2 over block b's cells, in cell order (residual_norm_imag's term).
  void add_imag_density_residual_sum2(std::size_t b, double& s) const {
    if constexpr (scalar_traits<Real>::is_complex)
      each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        const double x = (m_r[b](0, p) / m_blocks[b].volume(p)).imag();
        s += x * x;
      });
  }

  /// s += (R_rho / V)^2 over block b's cells, in cell order (residual_norm's term).
  void add_density_residual_sum2(std::size_t b, double& s) const {
    each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
      const double x = to_double(m_r[b](0, p) / m_blocks[b].volume(p));
      s += x * x;
    });
  }

  /// Whether every new state Q + dQ of block b passes check_state: rows along i in
  /// batches (the cell by cell check was about 3 % of the headline benchmark's time:
  /// bench/README.md, session 13); the failing cell is found by apply_update.
  bool states_ok(std::size_t b) const {
    std::atomic<bool> ok{true};
    const auto& d = dq(b);
    each_row_threads(b, [&](int lo, int hi) {  // a slab checks its rows up to its first failure
      bool part = true;
      for_rows(b, lo, hi, [&](std::ptrdiff_t p0) {
        if (part)
          for_each_batch<Real>(0, m_blocks[b].n(0), [&]<class T>(T, int i, int) {
            part = part && state_ok(load_cells<T>(m_q[b], p0 + i) + load_cells<T>(d, p0 + i));
          });
      });
      if (!part) ok.store(false, std::memory_order_relaxed);
    });
    return ok.load();
  }

  /// f(lo, hi) for the slabs lo <= k < hi of block b (j in 2D) on the threads, when the
  /// block is worth them and no threads run over blocks (parallel_parts), else f(0, n):
  /// for passes in which each cell writes only its own data, so the threads leave the
  /// bits alone; the residual and the sweeps thread inside themselves.
  template <class F>
  void each_row_threads(std::size_t b, F&& f) const {
    const auto& B = m_blocks[b];
    parallel_parts(B.n(Dim - 1), B.n_interior(), f);
  }

  /// f(padded index of cell (0, j, k)) for the rows along i of slab lo <= k < hi of block b (j in 2D).
  template <class F>
  void for_rows(std::size_t b, int lo, int hi, F&& f) const {
    const auto& B = m_blocks[b];
    for (int k = Dim == 3 ? lo : 0; k < (Dim == 3 ? hi : 1); ++k)
      for (int j = Dim == 3 ? 0 : lo; j < (Dim == 3 ? B.n(1) : hi); ++j) f(B.idx(0, j, k));
  }

  /// \brief Visit the interior cells of block b by rows along i in batches
  /// (core/simd_access.hpp), the slabs on the threads (each_row_threads): f(tag,
  /// padded index, keep) with decltype(tag) the scalar of lanes_v of them, a row's tail
  /// as one more batch overlapping the last (for_each_batch: the lanes below keep are
  /// done; a read-modify-write stores through simd_store_from).
  template <class F>
  void each_cell_batch_threads(std::size_t b, F&& f) const {
    each_row_threads(b, [&](int lo, int hi) {
      for_rows(b, lo, hi, [&](std::ptrdiff_t p0) {
        for_each_batch<Real>(0, m_blocks[b].n(0), [&](auto tag, int i, int keep) { f(tag, p0 + i, keep); });
      });
    });
  }

  /// Q += dQ on every block once every new state passed the check (ok[b]: states_ok(b));
  /// on a divergence_error the solution is still the last good one.
  void apply_update(const std::vector<char>& ok) {
    agree_on_divergence([&] {
      for (const std::size_t b : m_local)  // the first failing block and cell throw, as a serial check
        if (!ok[b])
          each_cell(b, [&](std::ptrdiff_t p, int i, int j, int k) { check_state(m_q[b].get(p) + dq(b).get(p), int(b), i, j, k); });
    });
    for_blocks([&](std::size_t b) {
      const auto& d = dq(b);
      each_cell_batch_threads(b, [&]<class T>(T, std::ptrdiff_t p, int keep) {
        for (std::size_t v = 0; v < N; ++v)
          simd_store_from(m_q[b].data(v) + p, simd_load<T>(m_q[b].data(v) + p) + simd_load<T>(d.data(v) + p), keep);
      });
    });
  }

  /// f(b) for every block on the threads (core/parallel.hpp), largest blocks first; with
  /// fewer blocks than threads (or a small grid) the blocks go one after the other and the
  /// kernels inside take the threads (the residual and the cell passes by slabs of k,
  /// LU-SGS pipelined over ranges of j).
  /// Distributed: this rank's blocks only.
  template <class F>
  void for_blocks(F&& f) const {
    if (m_order.size() < std::size_t(max_threads()) || !worth_threads(m_local_cells)) {
      for (const std::size_t b : m_local) f(b);
      return;
    }
    parallel_for_each(std::span<const std::size_t>(m_order), [&](std::size_t a) { f(m_local[a]); });
  }

  /// Links and patches of each block (indices, in their order) and the thread schedule.
  void index_by_block() {
    const std::size_t nb = m_blocks.size();
    m_block_links.assign(nb, {});
    for (std::size_t i = 0; i < m_links.size(); ++i) m_block_links[std::size_t(m_links[i].block)].push_back(i);
    // patches by block and face, each face's in index order (a face's patches run on one thread)
    std::vector<std::array<std::vector<std::size_t>, 2 * Dim>> by_face(nb);
    for (std::size_t i = 0; i < m_patches.size(); ++i)
      by_face[std::size_t(m_patches[i].block)][std::size_t(2 * m_patches[i].face.dir + m_patches[i].face.side)]
          .push_back(i);
    m_block_patch_faces.assign(nb, {});
    for (std::size_t b = 0; b < nb; ++b)
      for (auto& f : by_face[b])
        if (!f.empty()) m_block_patch_faces[b].push_back(std::move(f));
    m_local.clear();
    for (std::size_t b = 0; b < nb; ++b)
      if (is_local(b)) m_local.push_back(b);
    std::vector<std::size_t> work(m_local.size());
    m_local_cells = 0;
    for (std::size_t a = 0; a < m_local.size(); ++a) {
      work[a] = m_blocks[m_local[a]].n_interior();
      m_local_cells += work[a];
    }
    m_order = largest_first(work);
  }

  double current_cfl() const {
    if (m_iter >= m_set.cfl_ramp_iterations || m_set.cfl_start >= m_set.cfl) return m_set.cfl;
    const double t = double(m_iter) / m_set.cfl_ramp_iterations;
    return m_set.cfl_start * std::pow(m_set.cfl / m_set.cfl_start, t);
  }

  /// Every lane of u has positive density and pressure, and every part of it is finite
  /// (complex: the imaginary parts too).
  template <class T>
  bool state_ok(const state<T, Dim>& u) const {
    const T p = m_gas.pressure<Dim>(u);
    bool finite = all_finite(p);
    for (const auto& x : u) finite = finite && all_finite(x);
    return all_positive(u[0]) && all_positive(p) && finite;
  }

  void check_state(const state<Real, Dim>& u, int b, int i, int j, int k) const {
    if (!state_ok(u)) {
      const double rho = to_double(u[0]);
      const double p = to_double(m_gas.pressure<Dim>(u));
      std::string where = "block " + std::to_string(b + 1) + " cell (" + std::to_string(i + 1) + "," +
                          std::to_string(j + 1) + (Dim == 3 ? "," + std::to_string(k + 1) : "") + ")";
      throw divergence_error("the solution diverged at iteration " + std::to_string(m_iter + 1) + ", " +
                                 where + ": density " + std::to_string(rho) + ", pressure " + std::to_string(p),
                             b, i, j, k, m_iter + 1);
    }
  }

  /// The first cell (in block and cell order) whose R is not finite, thrown (agreed over
  /// the ranks). R is recomputed first when the sweeps wrote dQ over it: Q, W and the
  /// halos are those the iteration's R came from, so it is the same R, bit for bit.
  void throw_divergence_anywhere() {
    if (!m_keep_r) for_blocks([&](std::size_t b) { block_residual(b); });
    m_r_is_residual = true;
    agree_on_divergence([&] {
      for (const std::size_t b : m_local)
        each_cell(b, [&](std::ptrdiff_t p, int i, int j, int k) {
          for (std::size_t v = 0; v < N; ++v)
            if (!std::isfinite(to_double(m_r[b](v, p)))) {
              throw divergence_error("the residual is not finite at iteration " + std::to_string(m_iter + 1) +
                                         ", block " + std::to_string(b + 1) + " cell (" + std::to_string(i + 1) +
                                         "," + std::to_string(j + 1) + (Dim == 3 ? "," + std::to_string(k + 1) : "") +
                                         ")",
                                     int(b), i, j, k, m_iter + 1);
            }
        });
    });
    throw divergence_error("the residual is not finite", 0, 0, 0, 0, m_iter + 1);
  }

  std::vector<block<Dim, Real>> m_blocks;
  std::vector<bc_patch> m_patches;
  std::vector<halo_link> m_links;
  std::vector<std::vector<std::size_t>> m_block_links;  ///< link indices by block
  std::vector<std::vector<std::vector<std::size_t>>> m_block_patch_faces;  ///< patches by block and face
  std::vector<std::size_t> m_local;  ///< this rank's blocks (all when serial), in index order
  std::vector<std::size_t> m_order;  ///< positions in m_local by decreasing cell count (thread schedule)
  std::size_t m_local_cells = 0;
  std::shared_ptr<const block_comm> m_comm;  ///< null: serial
  std::vector<int> m_owner;                  ///< rank of each block (empty: serial)
  std::vector<std::vector<std::size_t>> m_send_links;  ///< per rank: links whose donor we send
  std::vector<std::vector<std::byte>> m_send_buf, m_recv_buf;  ///< per rank
  std::vector<std::pair<int, std::size_t>> m_remote;  ///< per link: donor's rank and byte offset, or -1
  freestream<Real, Dim> m_fs;
  discretisation m_disc;
  steady_settings m_set;
  ideal_gas m_gas;
  bc_context<Dim, Real> m_ctx;
  viscous_state<Dim, Real> m_viscous;  ///< none unless set_viscous
  std::vector<field_type> m_q, m_w, m_r;
  std::vector<field_type> m_dq;  ///< empty unless keep_residual: dQ is written over R
  bool m_keep_r = false;
  bool m_r_is_residual = false;  ///< m_r holds R (for r(b), residual_max())
  std::optional<double> m_res_imag;  ///< residual_norm_imag() of the last iterate()
  std::vector<field_type> m_qn, m_qnm1;  ///< Q^n, Q^{n-1} of the physical time steps
  int m_steps = 0;
  double m_time = 0.0;
  double m_dt = 0.0, m_phi = 0.0;  ///< of the open physical step
  std::vector<double> m_step_res;  ///< subiteration residuals of the open step
  std::vector<std::vector<Real>> m_voln, m_volnm1;  ///< cell volumes at t^n, t^{n-1}
  std::vector<block<Dim, Real>> m_reference;       ///< undisplaced grid of a moving run
  node_motion<Dim, Real> m_motion;
  /// a deforming motion's fields at each block's reference nodes and face centres
  std::vector<std::optional<block_deformation_samples<Dim>>> m_samples;
  bool m_moving = false;
  gust_function m_gust;
  std::vector<face_rates<Dim, Real>> m_sdot;
  std::vector<std::array<std::vector<Real>, Dim>> m_lam;
  std::vector<std::vector<Real>> m_diag;
  int m_iter = 0;
  // Newton-Krylov state (newton_iterate): base state and residual, V/dt, the FGMRES
  // vectors, SER's CFL and last residual, what the last step did
  std::vector<field_type> m_nk_q0, m_nk_r0;
  std::vector<std::vector<Real>> m_nk_vdt;
  std::vector<krylov_vector> m_nk_work;
  double m_nk_cfl = 0.0, m_nk_res = 0.0, m_nk_relax = 1.0, m_nk_qrms = 0.0;
  bool m_nk_fallback = false;
  krylov_result m_nk_last{};
  roe_jacobian<Dim> m_nk_pc;  ///< nk.preconditioner roe_ilu / roe_sgs: the assembled first-order Jacobian
  int m_nk_pc_age = 0;        ///< prepare_preconditioner calls since the faces were assembled (0: never)
};

}  // namespace squall
