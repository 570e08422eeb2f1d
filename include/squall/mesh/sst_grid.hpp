#pragma once
/// \file
/// \brief Structured multi-block grid around an SST-like wing-body half model of the
/// NAL scaled supersonic experimental airplane (NEXST-1) type: a cranked-arrow wing with
/// subsonic leading edges at M 2 on a slender ogive-cylinder-boattail fuselage.
///
/// What is given and what is assumed
/// ---------------------------------
/// From the seed paper (Sec. 4): fuselage length 11.5 m, mean aerodynamic chord
/// 2.754 m, reference area S = 10.12 m^2 (the length is also confirmed publicly,
/// shared/reference/nexst1_public_info.md). Everything else is an ASSUMPTION: the
/// public material checked (nexst1_public_info.md) gives no planform, section or body
/// numbers. Each number below says why it was chosen; all are sst_design inputs.
///
/// | item | value | why |
/// |---|---|---|
/// | semispan | 2.36 m (span 4.72 m) | the commonly quoted NEXST-1 span, listed `[unverified]` in nexst1_public_info.md; gives aspect ratio 2.2 with S = 10.12 m^2 |
/// | inboard LE sweep | 66 deg | commonly quoted for the NAL cranked arrow, `[unverified]`; > 60 deg keeps the leading edge subsonic at M 2 (Mach angle 30 deg), which IS confirmed ("highly swept main wing with subsonic leading edges") |
/// | outboard LE sweep | 61.2 deg | as above, `[unverified]`, still subsonic at M 2 |
/// | kink | 50 % semispan (y = 1.18 m) | no public value; cranked-arrow SST studies of the period place it near mid-semispan |
/// | trailing edge | straight; sweep 19.66 deg and root chord 4.247 m (at y = 0) | NOT chosen: solved so that the planform has exactly S and MAC of the paper (tip chord then 0.293 m, kink chord 2.018 m) |
/// | apex (LE on y = 0) | x = 5.6 m from the nose | puts the wing in the rear half of the body with the tip trailing edge 0.8 m ahead of the fuselage end, as on the vehicle (the tail cone behind the wing carries the fin, not modelled) |
/// | fuselage | max radius 0.30 m; parabolic (tangent) ogive nose 4.0 m; cylinder; parabolic boattail from 9.5 m to a 0.18 m base at 11.5 m | slender body (fineness 19) with a pointed nose; no public diameter; the base is the outflow plane (sting-like, the base flow is not computed) |
/// | section | symmetric biconvex (parabolic arc), t/c = 3 % along the whole span | thin supersonic section (Concorde root 3 %); the actual NLF/warped sections are not public; sharp LE and TE keep the wing-plane grid sheet regular |
/// | warp / twist / camber | none | not public. The paper's CL (0.073 at 1 deg, 0.108 at 2 deg) implies a zero-lift angle of about -1.1 deg, i.e. warp: this symmetric wing gives less lift at 2 deg (about CL_alpha * alpha) |
/// | wing position | mid wing: wing plane through the body axis z = 0 | grid simplicity (the wing root meets the body circle at its side) |
/// | tip | thickness closed elliptically over the outer 3 % of the semispan | zero-thickness edge at the tip, so the wing-plane sheet beyond it is a plain block-to-block interface; planform (area, MAC) unchanged |
///
/// Euler on the coarse grid at M 2 (tests/mesh/test_sst_grid.cpp, label slow): CL 0.0349
/// at 1 deg and 0.0704 at 2 deg, CL_alpha 2.04 per rad (paper: 2.0; its 0.108 at 2 deg
/// needs the warp this wing does not have: a zero-lift angle of about -1.1 deg).
///
/// Reference area: the gross planform, leading and trailing edges extended to the
/// centre line y = 0 (the usual definition; the part inside the fuselage included).
/// The half model carries half the lift: force coefficients of a run on this grid use
/// area S / 2 (sst_reference_values).
///
/// Units: GRID UNITS = metres / MAC (2.754 m), so the reference length is 1 and time is
/// in MAC / V_inf, as in the paper. Reference area of the half model: 5.06 / 2.754^2 =
/// 0.66715 (full span 1.3343). meters_per_unit = 2.754.
/// Axes (design.md): x downstream from the nose tip, y spanwise (y >= 0), z up, body axis
/// on z = 0; symmetry plane y = 0.
///
/// Topology
/// --------
/// Polar (O-type) cross sections stacked along x, H-type along x ("H-O"): around the body
/// axis a radius rho and an angle theta measured from -z (theta = 0 below the body on the
/// symmetry plane, pi/2 the wing plane, pi above). Two blocks before splitting:
///  - lower (theta in [0, pi/2]) and upper (theta in [pi/2, pi]);
///  - i along x: upstream, wing chord, wake; j radially from the body (rho = r(x)) past
///    the kink and the tip to the farfield cylinder; k in theta.
/// The wing is part of the k-face between the two blocks (lower kmax / upper kmin): its
/// lower and upper surfaces are wall patches on the cell ranges of the wing, the rest of
/// that face (ahead, behind and beyond the tip) is the 1-to-1 interface between the
/// blocks. The wing surface is put in by turning theta: the node of the wing surface at
/// radius rho is at theta_w = atan2(sqrt(rho^2 - t^2), t) (t the half thickness), so at
/// j = 0 it lies on the body circle and the junction is exact. i = 0 is a cone with its
/// apex at the nose tip (half-angle 50 deg, ahead of the nose's bow shock at ~31 deg), so
/// there is no axis singularity ahead of the nose; the only degenerate cells are the
/// wedges touching the nose point, whose faces are triangles of positive area. i = max
/// is the plane x = 11.5 m (fuselage base). Along i the stations follow the leading and
/// trailing edges (kink and tip are exact grid stations), beyond the tip they relax
/// towards a uniform distribution at the farfield.
/// Boundary patches: imin supersonic-inflow, imax supersonic-outflow, jmin wall
/// (fuselage, whole face), jmax farfield (cylinder rho = 2 MAC = 5.5 m: the nose shock,
/// ~31 deg, meets it at x ~ 9 m, and what it reflects there reaches the semispan radius
/// only at x ~ 14 m, behind the outflow plane; the wing's own Mach cones meet it behind
/// the outflow plane), lower kmin / upper kmax symmetry (y = 0), wing wall on lower kmax
/// / upper kmin. The two blocks are split (split_grid) into sst_spec::split_i x split_j pieces
/// each: 5 x 3 x 2 = 30 blocks, as the paper's 30-block grid.
///
/// Subsonic variant (sst_spec::coarse_subsonic, `regime=subsonic`; M 0.9, Sec. 4.2-4.3)
/// ---------------------------------------------------------------------------------
/// At M 0.9 disturbances travel upstream and the wake is subsonic, so none of the M 2
/// boundaries hold. The same stations from the cone to the base (the cone is now an
/// interior grid surface, out to the tip radius only) get n_ahead cells more from an
/// inflow PLANE x = -5 MAC (13.8 m ahead of the nose, 7 MAC ahead of the wing apex) and
/// n_sting cells from the base to an outflow PLANE 3.5 MAC (9.6 m, 4 semispans) behind it;
/// the farfield cylinder is at 6 MAC (16.5 m, 7 semispans). All three are `farfield`
/// (characteristic; no circulation correction: the remaining far-field error is of the
/// order of the lift's induced velocity there, a few tenths of a per cent of V).
/// ASSUMPTION: behind the base the fuselage goes on as a cylinder ("sting") of the base
/// radius 0.18 m, a wall, so j = 0 stays the body; it carries no lift at alpha = 0 of the
/// body and little at 2 deg (its cross-flow lift is counted in CL, since the wall patch is
/// the whole j = 0 face). Ahead of the nose j = 0 is the axis (rho = 0): its faces have
/// zero area and carry no flux (apply_bc and the fluxes guard the zero area); the cells
/// touching it are wedges of positive volume. Beyond the tip the stations relax towards
/// uniform over [inflow, outflow]. Coarse: 16 upstream, 32 chord, 10 wake, 8 ahead, 10 sting
/// cells along x (76), 10 + 14 + 14 radially, 16 per half in theta: 92,416 cells, 30 blocks.
/// Along x neighbouring cells differ by at most max_stretch = 1.45 (inside blocks and
/// across their interfaces, tests/mesh/test_sst_grid.cpp): the chord's end steps widen
/// where the chord is short (match_chord_ends; uniform chord spacing at the tip, the root's
/// clustering kept inboard) and the upstream and wake cells continue them geometrically.
/// The earlier layout (8 wake cells, the root's chord clustering at every station, growth
/// capped at 1.35 by widening the first upstream/wake step) had a ratio of 10 at the tip's
/// LE and TE, carried out along the stations beyond the tip.
/// Euler at M 0.9, alpha 2 deg (the steady start of squall run builtin:sst-m0p9-harmonic):
/// CL 0.1038 after 1500 iterations (0.1039 on the earlier layout, 0.0511 there at 1 deg,
/// CL_alpha 3.03 per rad). The residual still stalls after about 2 orders (2.07 after 1500
/// iterations, 1.96 on the earlier layout) and CL wanders by +-3 % (0.1001 .. 0.1060 over
/// iterations 300 .. 600), +-1 % later. Not the tip (README, "What the stall is"): alpha 0
/// stalls alike, the tip closure and a rounded LE change nothing that matters, the limiter
/// is not the cause; M 0.6 converges 5 orders, M 0.8 2.9: the near-sonic pseudo-time
/// stiffness with the third-order scheme. The largest (R_rho/V)^2 sits in the 0.0035 MAC
/// x-cells this H-O grid carries from the tip chord to every theta.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "squall/mesh/block.hpp"
#include "squall/mesh/generators.hpp"
#include "squall/mesh/split.hpp"
#include "squall/solver/boundary.hpp"

namespace squall {

/// \brief Inputs of the SST-like wing-body, in metres and degrees (see the file comment
/// for the source or the reason of each number).
struct sst_design {
  // From the paper (seed, Sec. 4).
  double fuselage_length_m = 11.5;
  double reference_area_m2 = 10.12;  ///< full span, gross planform (LE/TE extended to y = 0)
  double mac_m = 2.754;
  // Assumptions.
  double semispan_m = 2.36;
  double le_sweep_inboard_deg = 66.0;
  double le_sweep_outboard_deg = 61.2;
  double kink_eta = 0.5;              ///< kink station / semispan
  double apex_x_m = 5.6;              ///< leading edge on y = 0
  double body_radius_m = 0.30;        ///< cylinder radius
  double nose_length_m = 4.0;         ///< parabolic ogive, tangent to the cylinder
  double boattail_start_m = 9.5;      ///< parabolic boattail, tangent to the cylinder ...
  double base_radius_m = 0.18;        ///< ... down to this radius at the fuselage end
  double thickness_ratio = 0.03;      ///< biconvex t / c
  double tip_closure_eta = 0.03;      ///< outer span fraction over which the thickness closes
};

/// \brief The wing-body geometry of an sst_design, in metres: the planform is completed
/// (root chord and trailing-edge sweep) so that its area and mean aerodynamic chord are
/// the design's reference values.
class sst_geometry {
 public:
  explicit sst_geometry(const sst_design& d = {}) : m_d(d) {
    using std::numbers::pi;
    const double s = d.semispan_m;
    if (!(s > 0.0 && d.kink_eta > 0.0 && d.kink_eta < 1.0 && d.mac_m > 0.0 && d.reference_area_m2 > 0.0 &&
          d.thickness_ratio >= 0.0 && d.thickness_ratio < 0.2 && d.tip_closure_eta > 0.0 && d.tip_closure_eta < 0.5))
      throw std::invalid_argument("sst_geometry: need semispan, MAC, area > 0, 0 < kink_eta < 1, 0 <= t/c < 0.2");
    m_t1 = std::tan(d.le_sweep_inboard_deg * pi / 180.0);
    m_t2 = std::tan(d.le_sweep_outboard_deg * pi / 180.0);
    m_yk = d.kink_eta * s;
    // Area A = cr s + tt s^2 / 2 - int x_le gives cr for a TE slope tt; the MAC falls
    // as tt grows (chord moves from the root to the tip): bisection on tt.
    const double ile = m_t1 * m_yk * m_yk / 2.0 + m_t1 * m_yk * (s - m_yk) + m_t2 * (s - m_yk) * (s - m_yk) / 2.0;
    const double A = 0.5 * d.reference_area_m2;
    auto set = [&](double tt) {
      m_tt = tt;
      m_cr = (A + ile - tt * s * s / 2.0) / s;
    };
    auto mac_of = [&](double tt) {
      set(tt);
      return mac();
    };
    double lo = std::tan(-45.0 * pi / 180.0), hi = std::tan(70.0 * pi / 180.0);
    if (!(mac_of(lo) > d.mac_m && mac_of(hi) < d.mac_m))
      throw std::invalid_argument("sst_geometry: no straight trailing edge gives the requested MAC with this area, span and sweep");
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (mac_of(mid) > d.mac_m ? lo : hi) = mid;
    }
    set(0.5 * (lo + hi));
    if (!(tip_chord() > 0.0 && chord(m_yk) > 0.0))
      throw std::invalid_argument("sst_geometry: the planform closes before the tip (non-positive tip chord)");
    const double L = d.fuselage_length_m;
    if (!(d.nose_length_m > 0.0 && d.nose_length_m < d.boattail_start_m && d.boattail_start_m < L &&
          d.base_radius_m > 0.0 && d.base_radius_m <= d.body_radius_m && d.body_radius_m < 0.5 * m_yk))
      throw std::invalid_argument("sst_geometry: need 0 < nose length < boattail start < length, 0 < base radius <= radius < kink/2");
    if (!(x_le(d.body_radius_m) > d.nose_length_m && x_te(s) < L && x_te(0.0) < L))
      throw std::invalid_argument("sst_geometry: the wing must sit on the cylinder behind the nose and end ahead of the fuselage end");
    for (double y : {0.0, m_yk, s})
      if (!(max_half_thickness(y) < 0.5 * d.base_radius_m))
        throw std::invalid_argument("sst_geometry: the wing root is too thick for the fuselage");
  }

  const sst_design& design() const { return m_d; }
  double semispan() const { return m_d.semispan_m; }
  double kink_y() const { return m_yk; }
  double fuselage_length() const { return m_d.fuselage_length_m; }
  /// \brief Chord on y = 0 (LE and TE lines extended) and trailing-edge sweep.
  double root_chord() const { return m_cr; }
  double te_sweep_deg() const { return std::atan(m_tt) * 180.0 / std::numbers::pi; }
  double tip_chord() const { return chord(m_d.semispan_m); }

  /// \brief Leading- and trailing-edge x at span station y (lines extended inside the
  /// fuselage and, linearly, beyond the tip).
  double x_le(double y) const {
    const double a = m_d.apex_x_m;
    return y <= m_yk ? a + y * m_t1 : a + m_yk * m_t1 + (y - m_yk) * m_t2;
  }
  double x_te(double y) const { return m_d.apex_x_m + m_cr + y * m_tt; }
  double chord(double y) const { return x_te(y) - x_le(y); }

  /// \brief Half-model planform area int_0^s c dy (gross: from y = 0).
  double half_area() const { return integrate([&](double y) { return chord(y); }); }
  /// \brief Mean aerodynamic chord (1/A) int c^2 dy, its station and its LE x.
  double mac() const { return integrate([&](double y) { return chord(y) * chord(y); }) / half_area(); }
  double mac_y() const { return integrate([&](double y) { return chord(y) * y; }) / half_area(); }
  double mac_x_le() const { return integrate([&](double y) { return chord(y) * x_le(y); }) / half_area(); }

  /// \brief Fuselage radius at x (0 outside [0, length]).
  double radius(double x) const {
    const double R = m_d.body_radius_m, L = m_d.fuselage_length_m;
    if (x <= 0.0 || x > L) return 0.0;
    if (x < m_d.nose_length_m) {
      const double u = x / m_d.nose_length_m;
      return R * u * (2.0 - u);
    }
    if (x <= m_d.boattail_start_m) return R;
    const double v = (x - m_d.boattail_start_m) / (L - m_d.boattail_start_m);
    return R - (R - m_d.base_radius_m) * v * v;
  }

  /// \brief Half thickness of the wing at (x, y): biconvex 2 tau xi (1 - xi) c, closed
  /// elliptically over the outer tip_closure_eta of the span; 0 off the planform.
  double half_thickness(double x, double y) const {
    const double s = m_d.semispan_m;
    if (y >= s || y < 0.0) return 0.0;
    const double c = chord(y), xi = (x - x_le(y)) / c;
    if (!(xi > 0.0 && xi < 1.0)) return 0.0;
    const double yc = s * (1.0 - m_d.tip_closure_eta);
    const double g = y <= yc ? 1.0 : std::sqrt(std::max(0.0, 1.0 - std::pow((y - yc) / (s - yc), 2)));
    return 2.0 * m_d.thickness_ratio * xi * (1.0 - xi) * c * g;
  }
  double max_half_thickness(double y) const { return 0.5 * m_d.thickness_ratio * chord(y); }

 private:
  /// int_0^s f dy for f quadratic on each panel (3-point Gauss per panel: exact).
  template <class F>
  double integrate(F&& f) const {
    const double g = std::sqrt(0.6);
    auto panel = [&](double a, double b) {
      const double m = 0.5 * (a + b), h = 0.5 * (b - a);
      return h * (5.0 * f(m - g * h) + 8.0 * f(m) + 5.0 * f(m + g * h)) / 9.0;
    };
    return panel(0.0, m_yk) + panel(m_yk, m_d.semispan_m);
  }

  sst_design m_d;
  double m_t1 = 0.0, m_t2 = 0.0, m_yk = 0.0, m_tt = 0.0, m_cr = 0.0;
};

/// \brief Reference values of a run on sst_wing_body_grid, in grid units (MAC = 1):
/// length 1, half-model area S / 2 / MAC^2, moment centre at the quarter point of the
/// MAC on the body axis. Pass to reference_values<3>{length, area, moment_centre}.
struct sst_reference {
  double length = 1.0;
  double area = 0.0;
  svec<double, 3> moment_centre{};
  double meters_per_unit = 1.0;
};

/// \brief Grid parameters; counts are cells. The default is the coarse level.
struct sst_spec {
  sst_design design{};
  int n_upstream = 20;     ///< inflow cone to leading edge
  int n_chord = 36;        ///< along the chord (cosine/uniform blend)
  int n_wake = 10;         ///< trailing edge to the outflow plane
  int n_span_inboard = 10; ///< body to kink
  int n_span_outboard = 14;  ///< kink to tip (clustered at the tip)
  int n_span_outer = 10;   ///< tip to the farfield cylinder
  int n_theta = 18;        ///< per half (below / above the wing plane)
  double farfield_radius = 2.0;    ///< farfield cylinder radius, MACs
  double inflow_cone_deg = 50.0;   ///< half-angle of the inflow cone through the nose tip
  int split_i = 5, split_j = 3;    ///< pieces per half: 2 x 5 x 3 = 30 blocks
  // Subsonic variant (see "Subsonic variant" in the file comment); unused otherwise.
  bool subsonic = false;
  int n_ahead = 8;                 ///< inflow plane to the nose cone
  int n_sting = 10;                ///< fuselage base to the outflow plane (along the sting)
  double inflow_ahead = 5.0;       ///< inflow plane x = -inflow_ahead, MACs ahead of the nose tip
  double outflow_behind = 3.5;     ///< outflow plane, MACs behind the fuselage base
  /// Largest ratio of neighbouring steps along x upstream, in the wake, ahead of the cone
  /// and along the sting (geometric growth; the first step grows when n cells cannot
  /// cover the length within it).
  double max_stretch = 1.35;
  /// Subsonic: widen the chord's end steps per station (less cosine clustering) until the
  /// upstream and wake cells continue them within max_stretch. Without it the tip's
  /// 0.29 m chord keeps the root's clustering (end steps 0.0028 m) next to upstream and
  /// wake steps of 0.025 m (ratio 9), and the region beyond the tip carries that jump.
  bool match_chord_ends = false;

  /// \brief 80,784 cells.
  static sst_spec coarse() { return {}; }
  /// \brief About 4x coarse (331,992 cells).
  static sst_spec medium() { return scaled(1.6); }
  /// \brief About 16x coarse (1,262,250 cells).
  static sst_spec fine() { return scaled(2.5); }
  /// \brief Subsonic (M 0.9) coarse grid: 92,416 cells, farfield cylinder at 6 MAC.
  static sst_spec coarse_subsonic() {
    sst_spec s;
    s.subsonic = true;
    s.farfield_radius = 6.0;
    s.n_upstream = 16;
    s.n_chord = 32;
    s.n_wake = 10;
    s.max_stretch = 1.45;
    s.match_chord_ends = true;
    s.n_span_outer = 14;
    s.n_theta = 16;
    return s;
  }
  static sst_spec medium_subsonic() { return scaled(1.6, coarse_subsonic()); }
  static sst_spec fine_subsonic() { return scaled(2.5, coarse_subsonic()); }
  static sst_spec scaled(double f) { return scaled(f, sst_spec{}); }
  static sst_spec scaled(double f, sst_spec s) {
    auto sc = [f](int& n) { n = std::max(1, int(std::lround(n * f))); };
    for (int* n : {&s.n_upstream, &s.n_chord, &s.n_wake, &s.n_span_inboard, &s.n_span_outboard, &s.n_span_outer,
                   &s.n_theta, &s.n_ahead, &s.n_sting})
      sc(*n);
    return s;
  }
};

/// \brief Reference length, half-model area and moment centre in grid units.
inline sst_reference sst_reference_values(const sst_design& d = {}) {
  const sst_geometry g(d);
  sst_reference r;
  r.meters_per_unit = d.mac_m;
  r.length = g.mac() / d.mac_m;
  r.area = g.half_area() / (d.mac_m * d.mac_m);
  r.moment_centre = {(g.mac_x_le() + 0.25 * g.mac()) / d.mac_m, 0.0, 0.0};
  return r;
}

namespace detail::sst {

/// n + 1 points 0..total whose spacings grow geometrically with last/first = ratio.
inline std::vector<double> ratio_points(int n, double total, double ratio) {
  std::vector<double> p(std::size_t(n) + 1, 0.0);
  const double q = n > 1 ? std::pow(ratio, 1.0 / (n - 1)) : 1.0;
  double step = 1.0;
  for (int m = 1; m <= n; ++m, step *= q) p[std::size_t(m)] = p[std::size_t(m) - 1] + step;
  const double sc = total / p[std::size_t(n)];
  for (auto& v : p) v *= sc;
  p[std::size_t(n)] = total;
  return p;
}

/// n + 1 points 0..total, first step `first`, geometric with ratio at most qmax (the
/// first step grows when the ratio would exceed it).
inline std::vector<double> clustered_points(int n, double total, double first, double qmax) {
  double q = detail::gen::geometric_ratio(first, total, n);
  if (q > qmax) q = qmax;
  if (n == 1 || std::fabs(q - 1.0) < 1e-12) return ratio_points(n, total, 1.0);
  return ratio_points(n, total, std::pow(q, n - 1));
}

}  // namespace detail::sst

/// \brief The wing-body grid (file comment): 2 halves x split_i x split_j blocks, nodes in
/// metres / MAC, metrics computed, with its boundary patches.
inline generated_grid<3> sst_wing_body_grid(const sst_spec& sp = sst_spec::coarse()) {
  using std::numbers::pi;
  const sst_geometry geo(sp.design);
  const auto& d = sp.design;
  if (sp.n_upstream < 2 || sp.n_chord < 4 || sp.n_wake < 2 || sp.n_span_inboard < 2 || sp.n_span_outboard < 2 ||
      sp.n_span_outer < 2 || sp.n_theta < 4 || sp.split_i < 1 || sp.split_j < 1)
    throw std::invalid_argument("sst_wing_body_grid: cell counts too small");
  const double L = d.fuselage_length_m, R = d.body_radius_m, s = geo.semispan(), yk = geo.kink_y();
  const double Rfar = sp.farfield_radius * d.mac_m;
  const double cot_phi = 1.0 / std::tan(sp.inflow_cone_deg * pi / 180.0);
  // Supersonic: the cone is the inflow boundary out to the farfield cylinder; subsonic:
  // an interior grid surface out to the tip radius only.
  const double r_cone = sp.subsonic ? s : Rfar;
  if (!(Rfar > 1.2 * s && r_cone * cot_phi < 0.9 * geo.x_le(s) && sp.inflow_cone_deg > 35.0 && sp.inflow_cone_deg < 85.0))
    throw std::invalid_argument("sst_wing_body_grid: farfield radius must exceed 1.2 semispans and the inflow cone "
                                "(35..85 deg) must meet the farfield cylinder ahead of the wing tip");
  if (sp.subsonic && !(sp.n_ahead >= 2 && sp.n_sting >= 2 && sp.inflow_ahead > 0.0 && sp.outflow_behind > 0.0))
    throw std::invalid_argument("sst_wing_body_grid: subsonic: need n_ahead, n_sting >= 2 and inflow/outflow distances > 0");
  const int i_le = sp.n_upstream, i_te = i_le + sp.n_chord, NI = i_te + sp.n_wake;
  const int j_k = sp.n_span_inboard, j_tip = j_k + sp.n_span_outboard, NJ = j_tip + sp.n_span_outer;
  const int K = sp.n_theta;

  // Nominal span stations y_j: body (R) to kink, kink to tip, tip to farfield.
  std::vector<double> y(std::size_t(NJ) + 1);
  {
    const auto a = detail::sst::ratio_points(j_k, yk - R, 1.0 / 0.6);
    for (int j = 0; j <= j_k; ++j) y[std::size_t(j)] = R + a[std::size_t(j)];
    const auto b = detail::sst::ratio_points(sp.n_span_outboard, s - yk, 0.35);
    for (int j = 0; j <= sp.n_span_outboard; ++j) y[std::size_t(j_k + j)] = yk + b[std::size_t(j)];
    y[std::size_t(j_k)] = yk;
    y[std::size_t(j_tip)] = s;
    const double last = b[std::size_t(sp.n_span_outboard)] - b[std::size_t(sp.n_span_outboard) - 1];
    const auto c = detail::gen::geometric_points(last, Rfar - s, sp.n_span_outer);
    for (int j = 1; j <= sp.n_span_outer; ++j) y[std::size_t(j_tip + j)] = s + c[std::size_t(j)];
    y[std::size_t(NJ)] = Rfar;
  }
  // Radius of station j at x: inboard of the kink the stations [R, yk] are mapped onto
  // [r(x), yk] (so j = 0 is the fuselage surface); from the kink out rho = y_j.
  auto rho_of = [&](int j, double x) {
    if (j >= j_k) return y[std::size_t(j)];
    // Subsonic: behind the base the body goes on as a sting of the base radius.
    const double r = sp.subsonic && x > L ? d.base_radius_m : geo.radius(x);
    const double a = (y[std::size_t(j)] - R) / (yk - R);
    return r + (yk - r) * a;
  };
  // Chordwise fractions per station j <= j_tip: a blend b u + (1 - b) (1 - cos pi u) / 2,
  // b = 0.25 (LE and TE clustered); with match_chord_ends b grows where the chord is short
  // so that the end step c dxi is at least 1 / max_stretch of the smallest first step
  // with which n_upstream (n_wake) geometric cells within max_stretch reach the cone (the
  // fuselage end): the x spacing is then continuous across LE and TE within max_stretch.
  const double q = sp.max_stretch;
  auto min_first = [q](int n, double total) { return total * (q - 1.0) / (std::pow(q, n) - 1.0); };
  const double u1 = 1.0 / sp.n_chord, c1 = 0.5 * (1.0 - std::cos(pi * u1));
  std::vector<std::vector<double>> XI(std::size_t(j_tip) + 1);
  // Upstream and wake fractions per station j <= j_tip (from the nominal station),
  // first steps matching the chord's at LE and TE, ratio at most max_stretch.
  std::vector<std::vector<double>> U(std::size_t(j_tip) + 1), W(std::size_t(j_tip) + 1);
  for (int j = 0; j <= j_tip; ++j) {
    const double yj = y[std::size_t(j)], c = geo.chord(yj);
    const double up = geo.x_le(yj) - yj * cot_phi, wk = L - geo.x_te(yj);
    double b = 0.25;
    if (sp.match_chord_ends) {
      const double need = std::max(min_first(sp.n_upstream, up), min_first(sp.n_wake, wk)) / (q * c);
      b = std::clamp((need - c1) / (u1 - c1), 0.25, 1.0);
    }
    auto& xi = XI[std::size_t(j)];
    xi.resize(std::size_t(sp.n_chord) + 1);
    for (int m = 0; m <= sp.n_chord; ++m) {
      const double u = double(m) / sp.n_chord;
      xi[std::size_t(m)] = b * u + (1.0 - b) * 0.5 * (1.0 - std::cos(pi * u));
    }
    xi.back() = 1.0;
    const double dxi = xi[1];
    const auto pu = detail::sst::clustered_points(sp.n_upstream, up, c * dxi, q);
    const auto pw = detail::sst::clustered_points(sp.n_wake, wk, c * dxi, q);
    auto& u = U[std::size_t(j)];
    auto& w = W[std::size_t(j)];
    u.resize(std::size_t(sp.n_upstream) + 1);
    w.resize(std::size_t(sp.n_wake) + 1);
    for (int i = 0; i <= sp.n_upstream; ++i) u[std::size_t(i)] = 1.0 - pu[std::size_t(sp.n_upstream - i)] / up;
    for (int i = 0; i <= sp.n_wake; ++i) w[std::size_t(i)] = pw[std::size_t(i)] / wk;
    u.front() = 0.0;
    u.back() = 1.0;
    w.front() = 0.0;
    w.back() = 1.0;
  }
  // x of node (i, j) given the station's radius rho (on the wing plane y = rho).
  auto x_on_station = [&](int i, int j, double rho) {
    const double xin = rho * cot_phi, le = geo.x_le(rho), te = geo.x_te(rho);
    if (i <= i_le) return xin + (le - xin) * U[std::size_t(j)][std::size_t(i)];
    if (i <= i_te) return le + (te - le) * XI[std::size_t(j)][std::size_t(i - i_le)];
    return te + (L - te) * W[std::size_t(j)][std::size_t(i - i_te)];
  };
  std::vector<double> X(std::size_t(NI + 1) * (NJ + 1)), P(X.size());
  auto at = [&](int i, int j) { return std::size_t(i) + std::size_t(NI + 1) * std::size_t(j); };
  for (int j = 0; j <= std::min(j_tip, NJ); ++j)
    for (int i = 0; i <= NI; ++i) {
      // Fixed point x = x_on_station(rho(x)) inboard (contraction |r'| dx/drho < 0.4).
      double x = x_on_station(i, j, y[std::size_t(j)]);
      for (int it = 0; it < 200; ++it) {
        const double xn = x_on_station(i, j, rho_of(j, x));
        const bool done = std::fabs(xn - x) <= 1e-15 * L;
        x = xn;
        if (done) break;
      }
      if (i == 0 && j == 0) x = 0.0;  // the nose tip (the iteration's limit)
      X[at(i, j)] = x;
      P[at(i, j)] = rho_of(j, x);
    }
  // Beyond the tip: the tip's fractions of [x_in, L], relaxed towards uniform in i.
  if (!sp.subsonic) {
    const double xin_t = s * cot_phi;
    for (int j = j_tip + 1; j <= NJ; ++j) {
      const double rho = y[std::size_t(j)], xin = rho * cot_phi;
      const double w = detail::gen::smoothstep((rho - s) / (Rfar - s));
      for (int i = 0; i <= NI; ++i) {
        const double f_tip = (X[at(i, j_tip)] - xin_t) / (L - xin_t);
        const double f = (1.0 - w) * f_tip + w * double(i) / NI;
        X[at(i, j)] = i == NI ? L : xin + (L - xin) * f;
        P[at(i, j)] = rho;
      }
    }
  }
  if (!sp.subsonic)
    for (int j = 0; j <= NJ; ++j) X[at(NI, j)] = L;
  // Subsonic: the stations j <= j_tip above (cone to base) get n_ahead cells from the
  // inflow plane to the cone and n_sting cells from the base to the outflow plane, their
  // steps continuing the neighbouring ones (ratio <= 1.35); beyond the tip the stations
  // are the tip's, relaxed towards uniform over [inflow, outflow].
  const int off = sp.subsonic ? sp.n_ahead : 0;
  const int NIt = sp.subsonic ? NI + sp.n_ahead + sp.n_sting : NI;
  if (sp.subsonic) {
    const double x_in = -sp.inflow_ahead * d.mac_m, x_out = L + sp.outflow_behind * d.mac_m;
    std::vector<double> Xs(std::size_t(NIt + 1) * (NJ + 1)), Ps(Xs.size());
    auto ats = [&](int i, int j) { return std::size_t(i) + std::size_t(NIt + 1) * std::size_t(j); };
    for (int j = 0; j <= j_tip; ++j) {
      for (int i = 0; i <= NI; ++i) Xs[ats(off + i, j)] = X[at(i, j)], Ps[ats(off + i, j)] = P[at(i, j)];
      Xs[ats(NIt - sp.n_sting, j)] = L;
      const double xc = X[at(0, j)];
      const auto pa = detail::sst::clustered_points(sp.n_ahead, xc - x_in, X[at(1, j)] - xc, q);
      for (int m = 1; m <= sp.n_ahead; ++m) {
        const double x = m == sp.n_ahead ? x_in : xc - pa[std::size_t(m)];
        Xs[ats(off - m, j)] = x;
        Ps[ats(off - m, j)] = rho_of(j, x);
      }
      const auto ps = detail::sst::clustered_points(sp.n_sting, x_out - L, L - X[at(NI - 1, j)], q);
      for (int m = 1; m <= sp.n_sting; ++m) {
        const double x = m == sp.n_sting ? x_out : L + ps[std::size_t(m)];
        Xs[ats(off + NI + m, j)] = x;
        Ps[ats(off + NI + m, j)] = rho_of(j, x);
      }
    }
    for (int j = j_tip + 1; j <= NJ; ++j) {
      const double rho = y[std::size_t(j)], w = detail::gen::smoothstep((rho - s) / (Rfar - s));
      for (int i = 0; i <= NIt; ++i) {
        const double xu = x_in + (x_out - x_in) * double(i) / NIt;
        Xs[ats(i, j)] = i == 0 ? x_in : i == NIt ? x_out : (1.0 - w) * Xs[ats(i, j_tip)] + w * xu;
        Ps[ats(i, j)] = rho;
      }
    }
    X = std::move(Xs);
    P = std::move(Ps);
  }
  auto att = [&](int i, int j) { return std::size_t(i) + std::size_t(NIt + 1) * std::size_t(j); };
  // Theta fractions: spacing at the wing plane a third of that at the symmetry plane.
  const auto sig = detail::sst::ratio_points(K, 1.0, 1.0 / 3.0);

  block<3> lower({NIt, NJ, K}, "sst_lower"), upper({NIt, NJ, K}, "sst_upper");
  const double m = 1.0 / d.mac_m;
  for (int j = 0; j <= NJ; ++j)
    for (int i = 0; i <= NIt; ++i) {
      const double x = X[att(i, j)], rho = P[att(i, j)];
      double t = 0.0, yw = rho;
      if (i > off + i_le && i < off + i_te && j < j_tip) {
        for (int it = 0; it < 50; ++it) {
          t = geo.half_thickness(x, yw);
          const double yn = std::sqrt(rho * rho - t * t);
          const bool done = std::fabs(yn - yw) <= 1e-15 * rho;
          yw = yn;
          if (done) break;
        }
        if (!(t < 0.5 * rho)) throw std::logic_error("sst_wing_body_grid: wing thicker than the local radius");
      }
      const double thw = std::atan2(yw, t);
      for (int k = 0; k <= K; ++k) {
        const double th = thw * sig[std::size_t(k)];
        double py = rho * std::sin(th), pz = -rho * std::cos(th);
        if (k == 0) py = 0.0, pz = -rho;
        if (k == K) py = yw, pz = -t;
        lower.set_node(i, j, k, {x * m, py * m, pz * m});
        upper.set_node(i, j, K - k, {x * m, py * m, -pz * m});
      }
    }
  lower.compute_metrics();
  upper.compute_metrics();
  generated_grid<3> g;
  g.blocks.push_back(std::move(lower));
  g.blocks.push_back(std::move(upper));
  using detail::gen::whole_face;
  auto wing = [&](int b, int side) {
    bc_patch p = whole_face(b, 2, side, bc_type::wall);
    p.cells[0] = {off + i_le, off + i_te - 1};
    p.cells[1] = {0, j_tip - 1};
    return p;
  };
  for (int b = 0; b < 2; ++b) {
    g.patches.push_back(whole_face(b, 0, 0, sp.subsonic ? bc_type::farfield : bc_type::supersonic_inflow));
    g.patches.push_back(whole_face(b, 0, 1, sp.subsonic ? bc_type::farfield : bc_type::supersonic_outflow));
    g.patches.push_back(whole_face(b, 1, 0, bc_type::wall));
    g.patches.push_back(whole_face(b, 1, 1, bc_type::farfield));
    g.patches.push_back(whole_face(b, 2, b == 0 ? 0 : 1, bc_type::symmetry));
    g.patches.push_back(wing(b, b == 0 ? 1 : 0));
  }
  return split_grid(g, std::array<int, 3>{sp.split_i, sp.split_j, 1});
}

}  // namespace squall
