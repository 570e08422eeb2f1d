// Probe of the M 0.9 steady convergence stall on the subsonic SST wing-body grid (README,
// "Subsonic grid"): the steady start of the M 0.9 built-in cases (modified HLLEW, third
// order, van Albada, CFL 50 ramped from 1 over 50 iterations, alpha 2 deg) run with
// selected inputs changed, printing
//  - the residual drop after 500 / 1000 / 1500 iterations and, over the last two thirds and
//    the last third, the mean drop, the slope of a straight-line fit (orders per 1000
//    iterations: a slow mode decays along it), the scatter about it (an oscillation or limit
//    cycle shows as scatter), the best drop and the CL range and standard deviation;
//  - where the residual sits: (R_rho / V)^2 and R_rho^2 summed per cell over iterations
//    w0 .. w1, and the density change between iterations d0 and d1 (the shape of the slow
//    mode) times the volume, each as its largest cells (block, i, j, k, centre x, radius,
//    theta from -z, local Mach, cell lengths along i, j, k) and shares by x and radius;
//  - the largest local Mach number at the end and how many cells are supersonic.
// It writes hist.csv (iteration, residual, CL) in the working folder.
//
// Usage: squall_sst_probe [key=value ...], keys (default): iter (1500), order (3),
// limiter (2: 0 none, 1 minmod, 2 van Albada), flux (2: 0 Roe, 1 HLLEW, 2 modified HLLEW),
// cfl (50), cfl0 (1), ramp (50), omega (1), efix (0.1), eps (1e-3, van Albada's), alpha
// (2 deg), mach (0.9), w0 (401), w1 (440), d0 (900), d1 (1150); grid: tipcap (tip
// closure fraction, 0.03), far (farfield radius, 6 MAC), ms (max_stretch, 1.45), nup (16),
// nwake (10), nchord (32), ntheta (16), nouter (14), supersonic (0: the subsonic grid; 1: the
// M 2 grid of the M 2.0 cases, then pass mach=2); Newton-Krylov (steady_method newton_krylov,
// newton_krylov.hpp): nk (0: LU-SGS only, 1: Newton-Krylov), nkstart (LU-SGS iterations first,
// 200), m (30), cycles (2), ltol (0.05), cflmax (1000), ser (1), fd (1e-7), maxchange (0.2),
// pc (the preconditioner: 0 LU-SGS, 1 roe-ilu (the default), 2 roe-sgs), sweeps (1, its applications),
// lag (1, Newton steps between assemblies of its face derivatives),
// stop (the residual drop that ends the run, 0: none); a Newton step's line gives its CPU
// time, CFL, Krylov steps and linear residual.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "squall/mesh/sst_grid.hpp"
#include "squall/solver/steady_solver.hpp"

using namespace squall;

namespace {

using cell_sums = std::vector<std::vector<double>>;

struct probe {
  euler_solver<3>& s;

  /// Largest cells and shares by x and radius of a per-cell sum M.
  void report(const char* name, const cell_sums& M) const {
    struct cell {
      double v;
      std::size_t b;
      int i, j, k;
    };
    std::vector<cell> all;
    double tot = 0.0;
    const std::vector<double> xb{-5.1, -2, 0, 2, 3, 3.5, 3.7, 3.9, 4.2, 5, 8}, rb{0, 0.05, 0.3, 0.7, 0.85, 0.9, 1.2, 2, 4, 10};
    std::vector<double> h((xb.size() - 1) * (rb.size() - 1), 0.0);
    for (std::size_t b = 0; b < M.size(); ++b)
      s.each_cell(b, [&](std::ptrdiff_t p, int i, int j, int k) {
        const double v = M[b][std::size_t(p)];
        all.push_back({v, b, i, j, k});
        tot += v;
        const auto x = s.blocks()[b].cell_centre(i, j, k);
        std::size_t ix = 0, ir = 0;
        while (ix + 2 < xb.size() && x[0] > xb[ix + 1]) ++ix;
        while (ir + 2 < rb.size() && std::hypot(x[1], x[2]) > rb[ir + 1]) ++ir;
        h[ix * (rb.size() - 1) + ir] += v;
      });
    if (!(tot > 0.0)) return;
    std::sort(all.begin(), all.end(), [](const cell& a, const cell& c) { return a.v > c.v; });
    std::printf("%s\n  largest cells: share, block i j k, x r theta(deg), Mach, lengths along i j k\n", name);
    for (std::size_t t = 0; t < 12 && t < all.size(); ++t) {
      const auto& c = all[t];
      const auto& B = s.blocks()[c.b];
      const auto x = B.cell_centre(c.i, c.j, c.k);
      const auto& q = s.q(c.b);
      const auto p = B.idx(c.i, c.j, c.k);
      const double rho = q(0, p), u2 = (q(1, p) * q(1, p) + q(2, p) * q(2, p) + q(3, p) * q(3, p)) / (rho * rho);
      const double pr = (s.gas().gamma - 1.0) * (q(4, p) - 0.5 * rho * u2);
      auto len = [&](int d) {
        const auto a = B.face_centre(d, c.i, c.j, c.k);
        const auto e = B.face_centre(d, c.i + (d == 0), c.j + (d == 1), c.k + (d == 2));
        return std::sqrt((e[0] - a[0]) * (e[0] - a[0]) + (e[1] - a[1]) * (e[1] - a[1]) + (e[2] - a[2]) * (e[2] - a[2]));
      };
      std::printf("  %.4f  %2zu %2d %2d %2d  %6.3f %6.3f %5.1f  %.3f  %.4f %.4f %.4f\n", c.v / tot, c.b, c.i, c.j, c.k,
                  x[0], std::hypot(x[1], x[2]), std::atan2(x[1], -x[2]) * 180.0 / M_PI,
                  std::sqrt(u2 / (s.gas().gamma * pr / rho)), len(0), len(1), len(2));
    }
    std::printf("  share (%%), x (rows) by radius (columns:");
    for (std::size_t ir = 0; ir + 1 < rb.size(); ++ir) std::printf(" %g-%g", rb[ir], rb[ir + 1]);
    std::printf(")\n");
    for (std::size_t ix = 0; ix + 1 < xb.size(); ++ix) {
      std::printf("  x %5.1f .. %4.1f:", xb[ix], xb[ix + 1]);
      for (std::size_t ir = 0; ir + 1 < rb.size(); ++ir) std::printf(" %5.1f", 100.0 * h[ix * (rb.size() - 1) + ir] / tot);
      std::printf("\n");
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, double> a{{"iter", 1500}, {"order", 3}, {"limiter", 2}, {"flux", 2},   {"cfl", 50},
                                  {"cfl0", 1},    {"ramp", 50}, {"omega", 1},   {"efix", 0.1}, {"eps", 1e-3},
                                  {"alpha", 2},   {"mach", 0.9}, {"w0", 401},   {"w1", 440},   {"d0", 900},
                                  {"d1", 1150}};
  for (int n = 1; n < argc; ++n) {
    const std::string s = argv[n];
    const auto e = s.find('=');
    if (e == std::string::npos) {
      std::fprintf(stderr, "squall_sst_probe: argument %d (%s): expected key=value\n", n, argv[n]);
      return 2;
    }
    a[s.substr(0, e)] = std::atof(s.substr(e + 1).c_str());
  }
  // supersonic=1: the M 2 grid of the M 2.0 built-in cases (then pass mach=2)
  sst_spec sp = a.count("supersonic") && a["supersonic"] != 0.0 ? sst_spec::coarse() : sst_spec::coarse_subsonic();
  const std::map<std::string, int*> counts{{"nup", &sp.n_upstream}, {"nwake", &sp.n_wake}, {"nchord", &sp.n_chord},
                                           {"ntheta", &sp.n_theta}, {"nouter", &sp.n_span_outer}};
  for (const auto& [k, n] : counts)
    if (a.count(k)) *n = int(a[k]);
  if (a.count("tipcap")) sp.design.tip_closure_eta = a["tipcap"];
  if (a.count("far")) sp.farfield_radius = a["far"];
  if (a.count("ms")) sp.max_stretch = a["ms"];
  const auto g = sst_wing_body_grid(sp);
  discretisation d;
  d.order = int(a["order"]);
  d.limiter = limiter_type(int(a["limiter"]));
  d.flux = flux_type(int(a["flux"]));
  d.entropy_fix = a["efix"];
  d.limiter_eps = a["eps"];
  steady_settings st;
  st.cfl = a["cfl"];
  st.cfl_start = a["cfl0"];
  st.cfl_ramp_iterations = int(a["ramp"]);
  st.omega = a["omega"];
  if (a.count("nk") && a["nk"] != 0.0) st.method = steady_method::newton_krylov;
  const std::map<std::string, int*> nki{{"nkstart", &st.nk.lusgs_iterations}, {"m", &st.nk.krylov_dim},
                                        {"cycles", &st.nk.max_cycles}};
  for (const auto& [k, x] : nki)
    if (a.count(k)) *x = int(a[k]);
  if (a.count("pc")) st.nk.preconditioner = newton_preconditioner(int(a["pc"]));
  if (a.count("sweeps")) st.nk.preconditioner_sweeps = int(a["sweeps"]);
  if (a.count("lag")) st.nk.jacobian_lag = int(a["lag"]);
  const std::map<std::string, double*> nkd{{"ltol", &st.nk.linear_tol}, {"cflmax", &st.nk.cfl_max},
                                           {"ser", &st.nk.ser_exponent}, {"fd", &st.nk.fd_step},
                                           {"maxchange", &st.nk.max_change}};
  for (const auto& [k, x] : nkd)
    if (a.count(k)) *x = a[k];
  const double stop = a.count("stop") ? a["stop"] : 0.0;
  euler_solver<3> s(g.blocks, g.patches, freestream<double, 3>{a["mach"], a["alpha"] * M_PI / 180.0}, d, st);
  s.keep_residual(true);  // r(b) after iterate() below
  std::printf("grid: %zu cells, %zu blocks\n", s.n_cells(), s.blocks().size());
  const auto rv = sst_reference_values();
  const reference_values<3> ref{rv.length, rv.area, rv.moment_centre};
  const int n = int(a["iter"]), w0 = int(a["w0"]), w1 = int(a["w1"]), d0 = int(a["d0"]), d1 = int(a["d1"]);
  std::vector<double> res(std::size_t(n) + 1, 1.0), cl(res.size(), 0.0);
  cell_sums rv2(s.blocks().size()), r2(rv2.size()), q0(rv2.size()), dq(rv2.size());
  for (std::size_t b = 0; b < rv2.size(); ++b) rv2[b].assign(s.blocks()[b].n_padded(), 0.0), r2[b] = q0[b] = dq[b] = rv2[b];
  std::FILE* f = std::fopen("hist.csv", "w");
  if (!f) return 2;
  std::fprintf(f, "iteration,residual,CL,cpu_s\n");
  const std::clock_t c0 = std::clock();
  int last = n;
  for (int it = 1; it <= n; ++it) {
    const bool newton = st.method == steady_method::newton_krylov && s.iteration() >= st.nk.lusgs_iterations;
    res[std::size_t(it)] = s.iterate();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    for (std::size_t b = 0; b < rv2.size(); ++b)
      s.each_cell(b, [&](std::ptrdiff_t p, int, int, int) {
        const auto u = std::size_t(p);
        const double r = s.r(b)(0, p), v = s.blocks()[b].volume(p);
        if (it >= w0 && it <= w1) rv2[b][u] += (r / v) * (r / v), r2[b][u] += r * r;
        if (it == d0) q0[b][u] = s.q(b)(0, p);
        if (it == d1) dq[b][u] = (s.q(b)(0, p) - q0[b][u]) * (s.q(b)(0, p) - q0[b][u]) * v;
      });
    cl[std::size_t(it)] = s.forces(ref, false).CL;
    std::fprintf(f, "%d,%.6e,%.6f,%.2f\n", it, res[std::size_t(it)], cl[std::size_t(it)], cpu);
    const double dr = std::log10(res[1] / res[std::size_t(it)]);
    if (newton)
      std::printf("newton %d: drop %.3f, CL %.6f, cpu %.1f s, CFL %.3g, Krylov %d (linear residual %.2e), update x %.3f\n",
                  it, dr, cl[std::size_t(it)], cpu, s.newton_cfl(), s.last_krylov().iterations,
                  s.last_krylov().residual, s.newton_relaxation());
    else if (it % 100 == 0)
      std::printf("iteration %d: drop %.3f, CL %.6f, cpu %.1f s\n", it, dr, cl[std::size_t(it)], cpu);
    std::fflush(stdout);
    if (stop > 0.0 && dr >= stop) {
      last = it;
      break;
    }
  }
  if (last < n) {
    std::printf("reached drop %g after %d iterations, CL %.6f, cpu %.1f s\n", stop, last, cl[std::size_t(last)],
                double(std::clock() - c0) / CLOCKS_PER_SEC);
    return 0;
  }
  std::fclose(f);
  auto drop = [&](int i) { return std::log10(res[1] / res[std::size_t(i)]); };
  std::printf("drop after 500 / 1000 / 1500 iterations:");
  for (int i : {500, 1000, 1500})
    if (i <= n) std::printf(" %.3f", drop(i));
  std::printf("\n");
  for (const int lo : {n / 3 + 1, 2 * n / 3 + 1}) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, best = 0, clmin = 1e300, clmax = -1e300, c1 = 0, c2 = 0;
    const double m = n - lo + 1;
    for (int i = lo; i <= n; ++i) {
      const double y = drop(i), c = cl[std::size_t(i)];
      sx += i, sy += y, sxx += double(i) * i, sxy += i * y, best = std::max(best, y);
      clmin = std::min(clmin, c), clmax = std::max(clmax, c), c1 += c, c2 += c * c;
    }
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx), icpt = (sy - slope * sx) / m;
    double sc = 0;
    for (int i = lo; i <= n; ++i) sc += (drop(i) - icpt - slope * i) * (drop(i) - icpt - slope * i);
    std::printf("iterations %d .. %d: mean drop %.3f, slope %.3f orders per 1000, scatter about it %.3f, best %.3f; "
                "CL %.5f .. %.5f (standard deviation %.5f)\n",
                lo, n, sy / m, 1000.0 * slope, std::sqrt(sc / m), best, clmin, clmax,
                std::sqrt(std::max(0.0, c2 / m - (c1 / m) * (c1 / m))));
  }
  {  // supersonic cells at the end: a pocket (and its shock) would make the case transonic
    double mmax = 0.0;
    std::size_t n_sup = 0, bmax = 0;
    int imax[3] = {0, 0, 0};
    for (std::size_t b = 0; b < s.blocks().size(); ++b)
      s.each_cell(b, [&](std::ptrdiff_t p, int i, int j, int k) {
        const auto& q = s.q(b);
        const double rho = q(0, p), u2 = (q(1, p) * q(1, p) + q(2, p) * q(2, p) + q(3, p) * q(3, p)) / (rho * rho);
        const double pr = (s.gas().gamma - 1.0) * (q(4, p) - 0.5 * rho * u2);
        const double M = std::sqrt(u2 / (s.gas().gamma * pr / rho));
        n_sup += M > 1.0;
        if (M > mmax) mmax = M, bmax = b, imax[0] = i, imax[1] = j, imax[2] = k;
      });
    const auto x = s.blocks()[bmax].cell_centre(imax[0], imax[1], imax[2]);
    std::printf("largest local Mach %.4f (block %zu, cell %d %d %d, x %.3f, r %.3f, theta %.1f deg); %zu cells above 1\n",
                mmax, bmax, imax[0], imax[1], imax[2], x[0], std::hypot(x[1], x[2]),
                std::atan2(x[1], -x[2]) * 180.0 / M_PI, n_sup);
  }
  const probe pr{s};
  if (n >= w1) pr.report("(R_rho / V)^2 over the window w0 .. w1", rv2);
  if (n >= w1) pr.report("R_rho^2 over the window w0 .. w1", r2);
  if (n >= d1) pr.report("(rho(d1) - rho(d0))^2 V", dq);
  return 0;
}
