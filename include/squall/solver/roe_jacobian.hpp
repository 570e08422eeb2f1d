#pragma once
/// \file
/// \brief The assembled first-order block Jacobian of the residual, V/dt + dR1/dQ, and
/// its block ILU(0) / symmetric block Gauss-Seidel solve: the Newton-Krylov
/// preconditioner `roe-ilu` / `roe-sgs` (newton_krylov.hpp).
///
/// R1 is the first-order residual of the case's own numerical flux (Roe, HLLEW or
/// modified HLLEW, the same entropy fix): F(w_l, w_r) with the face states the two cell
/// states. Per interior cell c of a block the matrix keeps 2 Dim + 2 blocks of N x N
/// (N = Dim + 2) doubles, row major: the diagonal D_c = V/dt_c + sum of the cell's face
/// derivatives, its inverse (of D, or of the ILU(0) pivot D'), and per direction d the
/// lower block (the coefficient of Q_{c - e_d}) and the upper one (of Q_{c + e_d}):
/// 8 blocks of 25 doubles, 1600 bytes per cell in 3D (6 of 16, 768 bytes, in 2D), and
/// the V/dt in D (8 bytes), so a lagged matrix takes a new CFL number without the faces.
///
/// The face derivatives dF/dQ_l, dF/dQ_r are exact (to round-off): the complex step
/// (Squire & Trapp 1998) of the generic flux code on complex-step batches (core/complex_step_batch.hpp),
/// one column per lane (AVX2: 4 lanes, so 2 x 2 flux evaluations per face in 3D). At a boundary patch the ghost state is
/// a function of the interior cell (slip wall and symmetry: the mirror state, far field:
/// the Riemann-invariant state, extrapolation: the copy; boundary_conditions.hpp), and the
/// complex step rides through it, so the boundary's derivative is in D. At a block
/// interface the ghost is the donor block's cell: its block sits in the otherwise unused
/// lower / upper slot of the boundary cell and is used only where the solve couples the
/// blocks (sweeps > 1, lagged: block Jacobi between the blocks, the defect of the whole
/// matrix between sweeps).
///
/// Block ILU(0) on the 2 Dim + 1-point stencil: two different neighbours of a cell are
/// never neighbours of each other, so ILU(0) fills nothing and changes only the pivots,
/// D'_c = D_c - sum_d L_{c,d} D'^-1_{c - e_d} U_{c - e_d, d}, and M = (D' + L) D'^-1 (D' + U)
/// (Saad, Iterative Methods for Sparse Linear Systems, 2nd ed., Sec. 10.3.2). With D' = D
/// the same sweeps are one symmetric block Gauss-Seidel step from zero. Further sweeps
/// are defect corrections z += M^-1 (v - A z) with the assembled A (couplings across
/// interfaces included): for D' = D, symmetric Gauss-Seidel iterations.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "squall/core/scalar.hpp"
#include "squall/core/simd_access.hpp"
#include "squall/flux/numerical_flux.hpp"
#include "squall/gas/ideal_gas.hpp"
#include "squall/mesh/block.hpp"
#include "squall/mesh/interface.hpp"
#include "squall/solver/boundary.hpp"
#include "squall/solver/boundary_conditions.hpp"
#include "squall/solver/field.hpp"
#include "squall/solver/residual.hpp"

namespace squall {

/// \brief The ghost state of the first halo layer of a patch as a function of the
/// interior cell's primitive state w1: the g1 of apply_bc (boundary_conditions.hpp), the
/// same functions, for any scalar (the complex step rides through it). `fixed` is the
/// ghost of the patches whose ghost does not depend on the interior (supersonic inflow,
/// prescribed). Keep in step with apply_bc: test_roe_jacobian checks the two through the
/// residual on walls, symmetry planes and the far field.
template <int Dim, class T>
state<T, Dim> first_ghost_state(bc_type type, bool no_slip, const ideal_gas& gas, const state<T, Dim>& w1,
                                const state<T, Dim>& w_inf, const vec<T, Dim>& nrm, const T& vb,
                                const state<T, Dim>& fixed) {
  switch (type) {
    case bc_type::wall:
    case bc_type::symmetry:
      if (type == bc_type::wall && no_slip) return no_slip_state<Dim>(w1, nrm, vb);
      return mirror_state<Dim>(w1, nrm, vb);
    case bc_type::farfield:
      return shift_normal_velocity<Dim>(farfield_state<Dim>(gas, shift_normal_velocity<Dim>(w1, nrm, -vb),
                                                            shift_normal_velocity<Dim>(w_inf, nrm, -vb), nrm),
                                        nrm, vb);
    case bc_type::supersonic_outflow:
    case bc_type::extrapolate:
      return w1;
    case bc_type::supersonic_inflow:
    case bc_type::prescribed:
      break;
  }
  return fixed;
}

/// \brief Which preconditioner pivots a roe_jacobian factors.
enum class block_factorisation {
  ilu0,  ///< block ILU(0): D' from the elimination (fills nothing on this stencil)
  sgs,   ///< symmetric block Gauss-Seidel: D' = D
};

namespace detail::bj {

/// In-place inverse of the n x n row-major matrix a by Gauss-Jordan elimination with
/// partial pivoting (the LU factorisation and its two triangular solves for the n unit
/// vectors at once); false if a pivot vanishes.
template <std::size_t N>
bool invert(double* a) {
  std::array<double, N * N> inv{};
  for (std::size_t i = 0; i < N; ++i) inv[i * N + i] = 1.0;
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < N; ++r)
      if (std::fabs(a[r * N + c]) > std::fabs(a[piv * N + c])) piv = r;
    if (!(std::fabs(a[piv * N + c]) > 0.0)) return false;
    if (piv != c)
      for (std::size_t k = 0; k < N; ++k) {
        std::swap(a[c * N + k], a[piv * N + k]);
        std::swap(inv[c * N + k], inv[piv * N + k]);
      }
    const double s = 1.0 / a[c * N + c];
    for (std::size_t k = 0; k < N; ++k) {
      a[c * N + k] *= s;
      inv[c * N + k] *= s;
    }
    for (std::size_t r = 0; r < N; ++r) {
      if (r == c) continue;
      const double f = a[r * N + c];
      if (f == 0.0) continue;
      for (std::size_t k = 0; k < N; ++k) {
        a[r * N + k] -= f * a[c * N + k];
        inv[r * N + k] -= f * inv[c * N + k];
      }
    }
  }
  std::copy(inv.begin(), inv.end(), a);
  return true;
}

/// C -= A B (row-major N x N).
template <std::size_t N>
void mul_sub(const double* A, const double* B, double* C) {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t k = 0; k < N; ++k) {
      const double a = A[i * N + k];
      for (std::size_t j = 0; j < N; ++j) C[i * N + j] -= a * B[k * N + j];
    }
}

/// y -= A x, y += A x, y = A x (A double, x and y of the vector's scalar).
template <std::size_t N, class T>
void gemv_sub(const double* A, const std::array<T, N>& x, std::array<T, N>& y) {
  for (std::size_t i = 0; i < N; ++i) {
    T s = y[i];
    for (std::size_t k = 0; k < N; ++k) s -= A[i * N + k] * x[k];
    y[i] = s;
  }
}
template <std::size_t N, class T>
void gemv_add(const double* A, const std::array<T, N>& x, std::array<T, N>& y) {
  for (std::size_t i = 0; i < N; ++i) {
    T s = y[i];
    for (std::size_t k = 0; k < N; ++k) s += A[i * N + k] * x[k];
    y[i] = s;
  }
}
template <std::size_t N, class T>
std::array<T, N> gemv(const double* A, const std::array<T, N>& x) {
  std::array<T, N> y;
  for (std::size_t i = 0; i < N; ++i) {
    T s(0.0);
    for (std::size_t k = 0; k < N; ++k) s += A[i * N + k] * x[k];
    y[i] = s;
  }
  return y;
}

}  // namespace detail::bj

/// \brief The assembled first-order block Jacobian V/dt + dR1/dQ of a multiblock grid's
/// blocks and its factored preconditioner (file comment).
template <int Dim>
class roe_jacobian {
 public:
  static constexpr std::size_t N = n_vars<Dim>;
  static constexpr std::size_t NN = N * N;
  static constexpr std::size_t n_slots = 2 + 2 * std::size_t(Dim);
  /// \brief Matrix bytes per interior cell (1608 in 3D, 776 in 2D).
  static constexpr std::size_t bytes_per_cell = (n_slots * NN + 1) * sizeof(double);

  /// \brief One block's matrix: n_slots blocks of N x N per interior cell (compact index
  /// i + ni (j + nj k)), and the interface couplings (which boundary slots hold a
  /// donor's block, and the donor).
  struct block_matrix {
    std::array<int, 3> n{1, 1, 1};
    std::vector<double> a;
    /// halo padded index -> -1: neither, >= 0: patch index, <= -2: link index -2 - tag
    std::vector<std::int32_t> tag;
    struct coupling {
      std::size_t cell;    ///< compact index of the row's cell
      std::size_t slot;    ///< lower / upper slot holding the block
      std::size_t donor_block;
      std::ptrdiff_t donor;  ///< padded index in the donor block
    };
    std::vector<coupling> links;
    std::vector<double> vdt;  ///< the V/dt in the diagonal blocks, per interior cell
    double* blk(std::size_t c, std::size_t s) { return a.data() + (c * n_slots + s) * NN; }
    const double* blk(std::size_t c, std::size_t s) const { return a.data() + (c * n_slots + s) * NN; }
  };
  static constexpr std::size_t slot_diag = 0, slot_inv = 1;
  static constexpr std::size_t slot_lower(int d) { return 2 + 2 * std::size_t(d); }
  static constexpr std::size_t slot_upper(int d) { return 3 + 2 * std::size_t(d); }

  const block_matrix& matrix(std::size_t b) const { return m_b[b]; }
  std::size_t n_blocks() const { return m_b.size(); }

  /// \brief The halo tags of every block from the patches and links (once per grid).
  template <class Real>
  void set_topology(const std::vector<block<Dim, Real>>& blocks, const std::vector<bc_patch>& patches,
                    const std::vector<halo_link>& links) {
    m_b.assign(blocks.size(), block_matrix{});
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      m_b[b].n = blocks[b].n_cells();
      m_b[b].tag.assign(blocks[b].n_padded(), -1);
    }
    for (std::size_t i = 0; i < links.size(); ++i)
      m_b[std::size_t(links[i].block)].tag[std::size_t(links[i].ghost)] = -2 - std::int32_t(i);
    for (std::size_t i = 0; i < patches.size(); ++i) {
      const auto& p = patches[i];
      const auto& B = blocks[std::size_t(p.block)];
      const std::ptrdiff_t s = B.stride(p.face.dir) * (p.face.side == 0 ? -1 : 1);
      for_each_patch_cell(B, p, [&](const std::array<int, 3>& c, const std::array<int, 3>&) {
        m_b[std::size_t(p.block)].tag[std::size_t(B.idx(c) + s)] = std::int32_t(i);
      });
    }
    m_links = links;
    m_patches = patches;
  }

  /// \brief Assemble block b's V/dt + dR1/dQ at the conserved state q (interior) and
  /// the primitive state w (halos filled: interfaces and patches, as the residual
  /// needs them); vdt: V/dt per padded cell; sdot: the faces' normal volume rates or
  /// null. Complex storage: the real parts (a preconditioner need not carry the
  /// derivative: the Krylov solve it preconditions does).
  template <class Real>
  void assemble(std::size_t b, const ideal_gas& gas, const discretisation& disc, const block<Dim, Real>& B,
                const cell_field<Real, N>& q, const cell_field<Real, N>& w, const std::vector<Real>& vdt,
                const bc_context<Dim, Real>& ctx, const face_rates<Dim, Real>* sdot) {
    // the complex step on xsimd's batch of complex lanes (core/simd_access.hpp): lane l
    // carries column c0 + l, so a face side takes ceil(N / L) flux evaluations
    using C = simd_t<std::complex<double>>;
    using R = simd_t<double>;
    constexpr std::size_t L = lanes_v<C>;
    auto& M = m_b[b];
    const int ni = B.n(0), nj = B.n(1), nk = Dim == 3 ? B.n(2) : 1;
    M.a.assign(std::size_t(ni) * std::size_t(nj) * std::size_t(nk) * n_slots * NN, 0.0);
    M.links.clear();
    const auto compact = [&](int i, int j, int k) { return std::size_t(i) + std::size_t(ni) * (std::size_t(j) + std::size_t(nj) * std::size_t(k)); };
    const auto real_state = [&](const cell_field<Real, N>& f, std::ptrdiff_t p) {
      state<double, Dim> s;
      for (std::size_t v = 0; v < N; ++v) s[v] = to_double(f(v, p));
      return s;
    };
    const auto bc = [](double x) { return C(R(x), R(0.0)); };
    const auto to_c = [&](const state<double, Dim>& s) {
      state<C, Dim> c;
      for (std::size_t v = 0; v < N; ++v) c[v] = bc(s[v]);
      return c;
    };
    state<double, Dim> winf_d;
    for (std::size_t v = 0; v < N; ++v) winf_d[v] = to_double(ctx.w_inf[v]);
    const auto winf = to_c(winf_d);
    const double h = 1e-30;  // far below round-off of every real part (complex_step.hpp)
    // dF/dQ_l, dF/dQ_r of the face by columns: F(wl(ul, ur), wr(ul, ur)) with ul, ur
    // the conserved states; prim gives the face states from the (complex) conserved
    // ones; jl or jr null: that side is not an unknown
    std::array<double, NN> jl{}, jr{};
    const auto face_jac = [&](const state<double, Dim>& ul, const state<double, Dim>& ur, const vec<C, Dim>& S,
                              const C& sd, auto&& prim, double* JL, double* JR) {
      for (int side = 0; side < 2; ++side) {
        double* J = side == 0 ? JL : JR;
        if (!J) continue;
        for (std::size_t c0 = 0; c0 < N; c0 += L) {
          auto uL = to_c(ul), uR = to_c(ur);
          auto& u = side == 0 ? uL : uR;
          const auto& ur0 = side == 0 ? ul : ur;
          for (std::size_t v = 0; v < N; ++v) {
            if (v < c0 || v >= c0 + L) continue;
            alignas(64) double im[L] = {};
            im[v - c0] = h;
            u[v] = C(R(ur0[v]), R::load_aligned(im));
          }
          state<C, Dim> wl, wr;
          prim(uL, uR, wl, wr);
          const auto F = numerical_flux<Dim>(disc.flux, gas, wl, wr, S, sd, disc.entropy_fix, disc.low_mach_fix);
          for (std::size_t r = 0; r < N; ++r) {
            alignas(64) double im[L];
            F[r].imag().store_aligned(im);
            for (std::size_t l = 0; l < L && c0 + l < N; ++l) J[r * N + c0 + l] = im[l] / h;
          }
        }
      }
    };
    const auto plain = [&](const state<C, Dim>& uL, const state<C, Dim>& uR, state<C, Dim>& wl, state<C, Dim>& wr) {
      wl = gas.to_primitive<Dim>(uL);
      wr = gas.to_primitive<Dim>(uR);
    };
    const auto add = [](double* A, const double* J, double s) {
      for (std::size_t e = 0; e < NN; ++e) A[e] += s * J[e];
    };
    for (int d = 0; d < Dim; ++d) {
      const std::ptrdiff_t s = B.stride(d);
      const int nd = B.n(d);
      for_each_face(B, d, [&](int i, int j, int k, std::ptrdiff_t p) {
        const int id = d == 0 ? i : d == 1 ? j : k;
        vec<C, Dim> S;
        double area2 = 0.0, Sd[Dim];
        for (int e = 0; e < Dim; ++e) {
          Sd[e] = to_double(B.face(d, e, p));
          S[e] = bc(Sd[e]);
          area2 += Sd[e] * Sd[e];
        }
        const double sdd = sdot ? to_double((*sdot)[d][p]) : 0.0;
        const C sd = bc(sdd);
        const int ii[3] = {i, j, k};
        auto cell_of = [&](int off) {  // compact index of the cell at id + off along d
          int c3[3] = {ii[0], ii[1], ii[2]};
          c3[d] += off;
          return compact(c3[0], c3[1], c3[2]);
        };
        if (id > 0 && id < nd) {  // both sides interior: R_l += F, R_r -= F
          face_jac(real_state(q, p - s), real_state(q, p), S, sd, plain, jl.data(), jr.data());
          const std::size_t cl = cell_of(-1), cr = cell_of(0);
          add(M.blk(cl, slot_diag), jl.data(), 1.0);
          add(M.blk(cl, slot_upper(d)), jr.data(), 1.0);
          add(M.blk(cr, slot_lower(d)), jl.data(), -1.0);
          add(M.blk(cr, slot_diag), jr.data(), -1.0);
          return;
        }
        // a halo on one side: lo (id == 0) the ghost is l, else r
        const bool lo = id == 0;
        const std::ptrdiff_t pi = lo ? p : p - s, pg = lo ? p - s : p;
        const std::size_t ci = cell_of(lo ? 0 : -1);
        const std::int32_t tag = M.tag[std::size_t(pg)];
        const double sign = lo ? -1.0 : 1.0;  // the interior cell's R takes -F (l ghost) or +F
        const auto ui = real_state(q, pi);
        const auto wg = real_state(w, pg);
        if (tag >= 0) {  // a patch: the ghost as a function of the interior cell
          const auto& P = m_patches[std::size_t(tag)];
          const double area = std::sqrt(area2), safe = area > 0.0 ? area : 1.0;
          const double out = P.face.side == 0 ? -1.0 : 1.0;
          vec<C, Dim> nrm;
          for (int e = 0; e < Dim; ++e) nrm[e] = bc(out * Sd[e] / safe);
          const C vb = bc(out * sdd / safe);
          const auto fixed = to_c(wg);
          const auto ghost = [&](const state<C, Dim>& ucell, state<C, Dim>& wcell, state<C, Dim>& wgh) {
            wcell = gas.to_primitive<Dim>(ucell);
            wgh = first_ghost_state<Dim>(P.type, ctx.no_slip, gas, wcell, winf, nrm, vb, fixed);
          };
          if (lo)
            face_jac(ui, ui, S, sd,
                     [&](const state<C, Dim>&, const state<C, Dim>& uR, state<C, Dim>& wl, state<C, Dim>& wr) {
                       ghost(uR, wr, wl);
                     },
                     nullptr, jr.data());
          else
            face_jac(ui, ui, S, sd,
                     [&](const state<C, Dim>& uL, const state<C, Dim>&, state<C, Dim>& wl, state<C, Dim>& wr) {
                       ghost(uL, wl, wr);
                     },
                     jl.data(), nullptr);
          add(M.blk(ci, slot_diag), lo ? jr.data() : jl.data(), sign);
          return;
        }
        // an interface (the donor's state, conserved) or a halo nothing fills (constant)
        const auto ug = gas.to_conservative<Dim>(wg);
        if (lo)
          face_jac(ug, ui, S, sd, plain, tag <= -2 ? jl.data() : nullptr, jr.data());
        else
          face_jac(ui, ug, S, sd, plain, jl.data(), tag <= -2 ? jr.data() : nullptr);
        add(M.blk(ci, slot_diag), lo ? jr.data() : jl.data(), sign);
        if (tag <= -2) {
          const auto& L = m_links[std::size_t(-2 - tag)];
          const std::size_t slot = lo ? slot_lower(d) : slot_upper(d);
          add(M.blk(ci, slot), lo ? jl.data() : jr.data(), sign);
          M.links.push_back({ci, slot, std::size_t(L.donor_block), L.donor});
        }
      });
    }
    M.vdt.assign(M.a.size() / (n_slots * NN), 0.0);
    set_pseudo_time(b, B, vdt);
  }

  /// \brief V/dt of block b's diagonal blocks to vdt (per padded cell), the face
  /// derivatives kept: a lagged Jacobian at a new CFL number. Then factor() again.
  template <class Real>
  void set_pseudo_time(std::size_t b, const block<Dim, Real>& B, const std::vector<Real>& vdt) {
    auto& M = m_b[b];
    const int ni = M.n[0], nj = M.n[1], nk = Dim == 3 ? M.n[2] : 1;
    std::size_t c = 0;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i, ++c) {
          double* D = M.blk(c, slot_diag);
          const double v = to_double(vdt[std::size_t(B.idx(i, j, k))]);
          for (std::size_t e = 0; e < N; ++e) D[e * N + e] += v - M.vdt[c];
          M.vdt[c] = v;
        }
  }

  /// \brief The pivots of block b: D'^-1 in the inverse slot (ILU(0) or D^-1).
  void factor(std::size_t b, block_factorisation kind) {
    auto& M = m_b[b];
    const int ni = M.n[0], nj = M.n[1], nk = Dim == 3 ? M.n[2] : 1;
    const std::size_t st[3] = {1, std::size_t(ni), std::size_t(ni) * std::size_t(nj)};
    std::size_t c = 0;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i, ++c) {
          double* P = M.blk(c, slot_inv);
          std::copy_n(M.blk(c, slot_diag), NN, P);
          if (kind == block_factorisation::ilu0) {
            const int id[3] = {i, j, k};
            for (int d = 0; d < Dim; ++d) {
              if (id[d] == 0) continue;
              // D' -= L_{c,d} D'^-1_{c - e_d} U_{c - e_d, d}
              std::array<double, NN> t{};
              const std::size_t cn = c - st[d];
              const double* Dn = M.blk(cn, slot_inv);
              const double* U = M.blk(cn, slot_upper(d));
              for (std::size_t r = 0; r < N; ++r)
                for (std::size_t m = 0; m < N; ++m) {
                  double x = 0.0;
                  for (std::size_t l = 0; l < N; ++l) x += Dn[r * N + l] * U[l * N + m];
                  t[r * N + m] = x;
                }
              detail::bj::mul_sub<N>(M.blk(c, slot_lower(d)), t.data(), P);
            }
          }
          if (!detail::bj::invert<N>(P))
            throw std::runtime_error("roe_jacobian: a singular pivot block (block " + std::to_string(b + 1) + ")");
        }
  }

  /// \brief z = M^-1 v on block b (its own cells only: interface couplings dropped):
  /// the forward sweep y_c = D'^-1_c (v_c - sum_d L_{c,d} y_{c - e_d}), then the
  /// backward z_c = y_c - D'^-1_c sum_d U_{c,d} z_{c + e_d}. Interior cells of z written.
  template <class Real>
  void solve(std::size_t b, const block<Dim, Real>& B, const cell_field<Real, N>& v, cell_field<Real, N>& z) const {
    const auto& M = m_b[b];
    const int ni = M.n[0], nj = M.n[1], nk = Dim == 3 ? M.n[2] : 1;
    const std::size_t st[3] = {1, std::size_t(ni), std::size_t(ni) * std::size_t(nj)};
    // the line along i keeps the previous cell's z in registers; the j and k neighbours
    // come from the field (final already in the sweep's order)
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j) {
        const int id[3] = {0, j, k};
        const std::ptrdiff_t p0 = B.idx(0, j, k);
        std::size_t c = st[1] * std::size_t(j) + st[2] * std::size_t(k);
        std::array<Real, N> prev{};
        for (int i = 0; i < ni; ++i, ++c) {
          const std::ptrdiff_t p = p0 + i;
          std::array<Real, N> acc = v.get(p);
          if (i > 0) detail::bj::gemv_sub<N>(M.blk(c, slot_lower(0)), prev, acc);
          for (int d = 1; d < Dim; ++d)
            if (id[d] > 0) detail::bj::gemv_sub<N>(M.blk(c, slot_lower(d)), z.get(p - B.stride(d)), acc);
          prev = detail::bj::gemv<N>(M.blk(c, slot_inv), acc);
          z.set(p, prev);
        }
      }
    for (int k = nk - 1; k >= 0; --k)
      for (int j = nj - 1; j >= 0; --j) {
        const int id[3] = {0, j, k};
        const bool up_j = j < nj - 1, up_k = Dim == 3 && k < nk - 1;
        const std::ptrdiff_t p0 = B.idx(0, j, k);
        std::size_t c = std::size_t(ni - 1) + st[1] * std::size_t(j) + st[2] * std::size_t(k);
        std::array<Real, N> next{};
        for (int i = ni - 1; i >= 0; --i, --c) {
          const std::ptrdiff_t p = p0 + i;
          auto zc = z.get(p);
          if (i < ni - 1 || up_j || up_k) {
            std::array<Real, N> acc{};
            for (auto& x : acc) x = Real(0.0);
            if (i < ni - 1) detail::bj::gemv_add<N>(M.blk(c, slot_upper(0)), next, acc);
            for (int d = 1; d < Dim; ++d)
              if (id[d] < M.n[d] - 1) detail::bj::gemv_add<N>(M.blk(c, slot_upper(d)), z.get(p + B.stride(d)), acc);
            detail::bj::gemv_sub<N>(M.blk(c, slot_inv), acc, zc);
            z.set(p, zc);
          }
          next = zc;
        }
      }
  }

  /// \brief y = A x on block b with the assembled matrix, the interface couplings
  /// included when `couple` (x of the donor blocks: all of x must be filled).
  template <class Real>
  void multiply(std::size_t b, const block<Dim, Real>& B, const std::vector<cell_field<Real, N>>& x,
                cell_field<Real, N>& y, bool couple = true) const {
    const auto& M = m_b[b];
    const int ni = M.n[0], nj = M.n[1], nk = Dim == 3 ? M.n[2] : 1;
    const auto& xb = x[b];
    std::size_t c = 0;
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i, ++c) {
          const std::ptrdiff_t p = B.idx(i, j, k);
          const int id[3] = {i, j, k};
          auto acc = detail::bj::gemv<N>(M.blk(c, slot_diag), xb.get(p));
          for (int d = 0; d < Dim; ++d) {
            if (id[d] > 0) detail::bj::gemv_add<N>(M.blk(c, slot_lower(d)), xb.get(p - B.stride(d)), acc);
            if (id[d] < M.n[d] - 1) detail::bj::gemv_add<N>(M.blk(c, slot_upper(d)), xb.get(p + B.stride(d)), acc);
          }
          y.set(p, acc);
        }
    if (!couple) return;
    for (const auto& L : M.links) {
      if (x[L.donor_block].raw().empty()) continue;  // a donor on another rank: dropped
      const int i = int(L.cell % std::size_t(ni)), j = int((L.cell / std::size_t(ni)) % std::size_t(nj));
      const int k = int(L.cell / (std::size_t(ni) * std::size_t(nj)));
      const std::ptrdiff_t p = B.idx(i, j, k);
      auto acc = y.get(p);
      detail::bj::gemv_add<N>(M.blk(L.cell, L.slot), x[L.donor_block].get(L.donor), acc);
      y.set(p, acc);
    }
  }

 private:
  std::vector<block_matrix> m_b;
  std::vector<halo_link> m_links;
  std::vector<bc_patch> m_patches;
};

}  // namespace squall
