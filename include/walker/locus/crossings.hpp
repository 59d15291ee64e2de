// walker/locus/crossings.hpp — exact imaginary-axis crossings of the root branches of an affine
// QEP family and the p intervals of asymptotic stability (all roots Re z < 0).
//
// Method
//  (C1) Sweep: root_locus_adaptive() on [pmin, pmax] with options.sweep_tol; its event rules
//       (A2), (A4) leave every sign change of Re z on a tracked branch inside a step of width
//       <= event_step, and split steps in which a branch crosses twice. A bracket is a step whose end values of Re z_b have different signs
//       (Re z < 0 versus Re z >= 0). For a conjugate pair only the branch with Im z >= 0 is
//       refined (the other one mirrors it exactly).
//       On a given locus (a grid), a step wider than the event width (LocusOptions::event_step,
//       default 1e-3 of the locus' span) that has a sign change of Re z on a branch or a change
//       of the number of real roots (a collision, which can hide a real root through z = 0 next
//       to it) is swept again by root_locus_adaptive() with that event width, and its steps are
//       the brackets: a coarse grid brackets as the adaptive sweep does.
//  (C2) Refinement on the single critical eigenvalue: f(p) = Re z_b(p), where z_b(p) is the
//       root nearest to the first-order prediction (T1) from the nearer bracket end — from the
//       end where z_b is real if it is real at one end only (a collision inside the bracket: on
//       the complex side both roots of the pair have the same Re z, on the real side only the
//       continuation from the real end is the branch), with the curvature of the two end slopes
//       (L1) added; the point is moved halfway to that end until the root is kMargin times
//       nearer to the prediction, beyond the size of that curvature term, than any other root
//       ((A5), locus/step_rule.hpp: near-copies of a root crossing close together); Newton
//       p <- p − f / Re(dz/dp) with dz/dp from (L1), safeguarded by bisection (a Newton point
//       outside the bracket or a step that does not halve the one before it bisects; where the
//       derivative is unreliable — (near-)multiple roots crossing together — Illinois regula
//       falsi on the end values of Re z takes Newton's place), until |Δp| of a Newton step or the
//       bracket width <= crossing_rtol max(|p|, 1e-3 span).
//  (C3) A crossing reports p, ω = |Im z| (0: a real root through z = 0, Im z within the
//       roots' accuracy taken as 0), the branch, the
//       direction (Destabilising: Re z increases through 0 with p) and the multiplicity
//       (crossings of coincident roots — e.g. the 3N − 6 redistribution copies of the isotropic
//       model, hexapod.md §5.1 — are merged into one).
//  (C4) stable_intervals(): the crossing points split [pmin, pmax]; each open piece is stable or
//       not as a whole (roots move continuously and meet the axis only at crossings), decided
//       by the roots at its midpoint; a crossing point has a root on the axis (never stable);
//       pmin and pmax are tested directly (closed ends when stable).
// Every function takes an AffineQep or a QepCallback (locus/qep_callback.hpp).
// Range: |pmin|, |pmax| <= 1e150 (the slopes (L1) overflow beyond).
// Limitation: a root through infinity (det M(p) = 0, possible only when M1 != 0) is not a
// crossing here; such families should be split at the real roots of det(M0 + p M1).
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/locus/adaptive.hpp>
#include <walker/locus/root_locus.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <vector>

namespace walker::locus {

enum class CrossingDirection {
  Destabilising,  ///< Re z goes from < 0 to > 0 as p increases
  Stabilising     ///< Re z goes from > 0 to < 0 as p increases
};

/// One imaginary-axis crossing (C3).
struct Crossing {
  double p = 0;                ///< parameter value
  double omega = 0;            ///< crossing frequency |Im z| (0: a real root through 0)
  Eigen::Index branch = -1;    ///< column of the sweep's RootLocus (lowest of merged copies)
  CrossingDirection direction = CrossingDirection::Destabilising;
  std::complex<double> z;      ///< the root at p (Re z ~ 0)
  double dre_dp = 0;           ///< d Re z / dp at p by (L1); NaN if unreliable
  int multiplicity = 1;        ///< coincident branches crossing together
  int iterations = 0;          ///< eigenproblems solved in the refinement
};

/// A p interval of asymptotic stability; lower == upper for an isolated stable point.
struct StableInterval {
  double lower, upper;
  bool lower_closed, upper_closed;
};

namespace detail {

struct Bracket {
  double a, b;
  Complex za, zb, sa, sb;
  Eigen::Index branch;
};

inline int axis_side(double re) { return re < 0 ? -1 : 1; }

/// (C2) for one bracket; solver of the calling worker.
template <class = void>
Crossing refine_crossing(PointSolver& solver, const Bracket& br, double pscale,
                         const LocusOptions& o) {
  double a = br.a, b = br.b;
  Complex za = br.za, zb = br.zb, sa = br.sa, sb = br.sb;
  const int side_a = axis_side(za.real());
  PointData d;
  // the root of the branch at x (moved towards the end it is predicted from until the choice
  // is unambiguous: kMargin, as in (A5))
  int solves = 0;
  auto root_at = [&](double& x, Complex& z, Complex& s) {
    for (int tries = 0;; ++tries) {
      solver.solve(x, d);
      ++solves;
      // a collision inside the bracket: predict from the end where the branch is real
      const bool near_a = is_real(za) != is_real(zb) ? is_real(za)
                                                     : std::abs(x - a) <= std::abs(b - x);
      const Complex z0 = near_a ? za : zb, s0 = near_a ? sa : sb;
      const double x0 = near_a ? a : b, t = x - x0;
      const Complex chord = za + (x - a) / (b - a) * (zb - za);
      // first order from the nearer end, plus the curvature of the end slopes; the size of that
      // term is the error estimate (the chord's distance without slopes)
      Complex zp = chord;
      double radius = 0;
      if (finite(s0)) {
        const Complex lin = z0 + t * s0;
        zp = lin;
        radius = std::abs(lin - chord);
        if (finite(sa) && finite(sb)) {
          zp = lin + 0.5 * t * t * (sb - sa) / (b - a);
          radius = std::abs(zp - lin);
        }
      }
      Eigen::Index best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < d.z.size(); ++j) {
        if (!finite(d.z[j])) continue;
        const double dist = std::abs(d.z[j] - zp);
        if (dist < bd) {
          bd = dist;
          best = j;
        }
      }
      z = d.z[best];
      s = d.slope[best];
      const double floor = root_floor(d.z);
      const int side = half_plane(z0, floor) == half_plane(z, floor) ? half_plane(z, floor) : 0;
      double second = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < d.z.size(); ++j) {
        const Complex w = d.z[j];
        if (j == best || !finite(w) || near_equal(w, z, floor)) continue;
        if (side != 0 && half_plane(w, floor) == -side) continue;
        second = std::min(second, std::abs(w - zp));
      }
      if (kMargin * std::max(bd, radius) < second || tries >= 40 ||
          std::abs(x - x0) <= 1e-15 * std::abs(x0))
        return;
      x = x0 + (x - x0) / 2;
    }
  };
  // start: regula falsi on Re z
  double x = a - za.real() * (b - a) / (zb.real() - za.real());
  if (!(x > std::min(a, b) && x < std::max(a, b))) x = a + (b - a) / 2;
  Complex zx, sx;
  double xe = x;  // the last evaluated point (zx, sx belong to it)
  double last_step = std::abs(b - a), prev_step = last_step;
  // Illinois regula falsi where the slope is unreliable (a (near-)multiple root: the copies of
  // a redistribution mode crossing together, whose slopes (L1) are NaN): the end values of
  // Re z, the one kept twice in a row halved
  double fa = za.real(), fb = zb.real();
  int kept = 0;  // +1: a was kept by the last update, -1: b was
  int it = 0;
  for (; it < o.max_refine_iterations; ++it) {
    root_at(x, zx, sx);
    xe = x;
    if (zx.real() == 0) break;
    if (axis_side(zx.real()) == side_a) {
      a = x;
      za = zx;
      sa = sx;
      fa = zx.real();
      if (kept == -1) fb /= 2;  // b kept twice
      kept = -1;
    } else {
      b = x;
      zb = zx;
      sb = sx;
      fb = zx.real();
      if (kept == 1) fa /= 2;  // a kept twice
      kept = 1;
    }
    const double tol_p = o.crossing_rtol * std::max(std::abs(x), pscale);
    if (std::abs(b - a) <= tol_p) break;
    double xn = std::numeric_limits<double>::quiet_NaN();
    const double df = sx.real();
    const bool newton = finite(sx) && df != 0;
    if (newton)
      xn = x - zx.real() / df;
    else if (fb != fa)
      xn = a - fa * (b - a) / (fb - fa);  // (secant: never taken as converged on its step size)
    const bool step_ok = std::isfinite(xn) && xn > std::min(a, b) && xn < std::max(a, b) &&
                         std::abs(xn - x) <= 0.5 * prev_step;
    if (!step_ok) xn = a + (b - a) / 2;
    prev_step = last_step;
    last_step = std::abs(xn - x);
    if (newton && step_ok && last_step <= tol_p) break;  // converged Newton: |Δp| <= tol
    x = xn;
  }
  Crossing c;
  c.p = xe;
  c.z = zx;
  c.omega = std::abs(zx.imag());
  // a real root through z = 0 is real to the accuracy of the roots (kAbsFloor of the largest,
  // step_rule.hpp): rounding splits coincident real copies into pairs with |Im z| ~ 1e-14
  if (d.z.size() > 0 && is_real(zx, root_floor(d.z))) {
    c.z = Complex(zx.real(), 0.0);
    c.omega = 0;
  }
  c.branch = br.branch;
  c.dre_dp = finite(sx) ? sx.real() : std::numeric_limits<double>::quiet_NaN();
  const bool up = std::isfinite(c.dre_dp) && c.dre_dp != 0 ? c.dre_dp > 0
                                                          : (side_a < 0) == (br.b > br.a);
  c.direction = up ? CrossingDirection::Destabilising : CrossingDirection::Stabilising;
  c.iterations = solves;
  return c;
}

inline void check_range(double pmin, double pmax, const char* where) {
  require(std::isfinite(pmin), arg_context(where, "pmin"), "is not finite (", pmin, ")");
  require(std::isfinite(pmax), arg_context(where, "pmax"), "is not finite (", pmax, ")");
  require(pmin < pmax, arg_context(where, "pmin"), "must be < pmax, got pmin = ", pmin,
          ", pmax = ", pmax);
  // The refinement's slopes dz/dp (L1) square z, which grows like p: past ~1e150 they overflow
  // (pmax = 1e300 reported a spurious crossing at p = 7.6e284 with dre_dp = NaN: the hypothesis
  // fuzz profile)
  constexpr double kMaxAbsP = 1e150;
  require(std::abs(pmin) <= kMaxAbsP, arg_context(where, "pmin"), "must lie in [-1e150, 1e150], got ", pmin);
  require(std::abs(pmax) <= kMaxAbsP, arg_context(where, "pmax"), "must lie in [-1e150, 1e150], got ", pmax);
}

/// z is the lower copy of a conjugate pair (its upper partner carries the crossing). A real root
/// has no partner: the eigensolver returns it with Im z at rounding level of either sign, so
/// only Im z below -1e-9 (1 + |z|) counts as a mirror (dropping real roots with Im z = -1e-14
/// under-counted the multiplicity of real crossings).
inline bool lower_mirror(std::complex<double> z) { return z.imag() < -1e-9 * (1 + std::abs(z)); }

}  // namespace detail

/// Crossings of a given locus (its steps are the brackets, (C1)–(C3); a wide step with an event is
/// swept again, (C1)): the locus from root_locus_adaptive() (its steps are already split at
/// events) or a grid. Sorted by p, then branch.
template <class Family>
std::vector<Crossing> imaginary_axis_crossings(const Family& qep, const RootLocus& loc,
                                               const LocusOptions& options = {}) {
  constexpr const char* where = "imaginary_axis_crossings";
  const Eigen::Index n = validate(qep, where);
  require<DimensionError>(loc.roots.rows() == loc.p.size() && loc.roots.cols() == 2 * n,
                          arg_context(where, "loc"), "does not match the family (",
                          loc.roots.rows(), " x ", loc.roots.cols(), " roots for ", loc.p.size(),
                          " points, n = ", n, ")");
  require(std::isfinite(options.crossing_rtol) && options.crossing_rtol > 0,
          arg_context(where, "options.crossing_rtol"), "must be finite and > 0, got ",
          options.crossing_rtol);
  const Eigen::Index np = loc.p.size();
  const double span = np > 1 ? std::abs(loc.p[np - 1] - loc.p[0]) : 0.0;
  const double h_evt = detail::step_option(options.event_step, 1e-3 * span, where, "options.event_step");
  std::vector<detail::Bracket> brs;
  auto add_brackets = [&](const RootLocus& l, Eigen::Index i, const std::vector<Eigen::Index>& label) {
    for (Eigen::Index b = 0; b < l.roots.cols(); ++b) {
      const std::complex<double> z0 = l.roots(i, b), z1 = l.roots(i + 1, b);
      if (!detail::finite(z0) || !detail::finite(z1)) continue;
      if (detail::axis_side(z0.real()) == detail::axis_side(z1.real())) continue;
      if (detail::lower_mirror(z0) && detail::lower_mirror(z1)) continue;  // mirror of a +imag branch
      brs.push_back({l.p[i], l.p[i + 1], z0, z1, l.slope(i, b), l.slope(i + 1, b),
                     label.empty() ? b : label[static_cast<std::size_t>(b)]});
    }
  };
  const std::vector<Eigen::Index> same;
  for (Eigen::Index i = 0; i + 1 < np; ++i) {
    const double lo = std::min(loc.p[i], loc.p[i + 1]), hi = std::max(loc.p[i], loc.p[i + 1]);
    bool event = detail::real_root_count(Eigen::VectorXcd(loc.roots.row(i).transpose())) !=
                 detail::real_root_count(Eigen::VectorXcd(loc.roots.row(i + 1).transpose()));
    for (Eigen::Index b = 0; b < loc.roots.cols() && !event; ++b) {
      const std::complex<double> z0 = loc.roots(i, b), z1 = loc.roots(i + 1, b);
      event = detail::finite(z0) && detail::finite(z1) &&
              detail::axis_side(z0.real()) != detail::axis_side(z1.real());
    }
    if (!event || hi - lo <= h_evt) {
      add_brackets(loc, i, same);
      continue;
    }
    // (C1) a wide step with an event: swept again with the event width of the whole locus
    LocusOptions o = options;
    o.event_step = h_evt;
    o.min_step = detail::step_option(options.min_step, 1e-10 * span, where, "options.min_step");
    o.max_step = 0;
    o.initial_step = 0;
    const RootLocus sub = root_locus_adaptive(qep, lo, hi, options.sweep_tol, o);
    // its branches are the locus' columns: matched as multisets at the step's lower end
    const Eigen::Index r = loc.p[i] <= loc.p[i + 1] ? i : i + 1;
    const Eigen::VectorXcd z_sub = sub.roots.row(0).transpose(), z_loc = loc.roots.row(r).transpose();
    const std::vector<Eigen::Index> label = linalg::match_roots(z_sub, z_loc).index;
    for (Eigen::Index k = 0; k + 1 < sub.p.size(); ++k) add_brackets(sub, k, label);
  }
  if (brs.empty()) return {};
  // the absolute floor of the p tolerance: 1e-3 span, at most 1 (a span of 1e20 made it 1e17
  // and a crossing at p = 0.5 was reported unrefined at 0.25: the hypothesis fuzz profile)
  const double pscale = std::min(1e-3 * span, 1.0);
  const unsigned T = detail::resolve_threads(options.threads, brs.size());
  std::vector<detail::PointSolver> solvers;
  for (unsigned w = 0; w < std::min<std::size_t>(T, brs.size()); ++w)
    solvers.emplace_back(qep, options.method);
  std::vector<Crossing> found(brs.size());
  detail::parallel_for_each(brs.size(), T, [&](unsigned w, std::size_t i) {
    found[i] = detail::refine_crossing(solvers[w], brs[i], pscale, options);
  });
  std::vector<Crossing> kept;
  for (const auto& c : found)
    if (!detail::lower_mirror(c.z)) kept.push_back(c);
  std::sort(kept.begin(), kept.end(), [](const Crossing& x, const Crossing& y) {
    return x.p < y.p || (x.p == y.p && x.branch < y.branch);
  });
  // (C3) merge coincident crossings (same p and root within rounding)
  std::vector<Crossing> out;
  for (const auto& c : kept) {
    if (!out.empty()) {
      Crossing& l = out.back();
      const double tp = 1e3 * options.crossing_rtol * std::max(std::abs(c.p), pscale) + 1e-9 * pscale;
      const double tz = 1e-7 * (1 + std::abs(c.z));
      if (std::abs(c.p - l.p) <= tp && std::abs(c.z - l.z) <= tz) {
        ++l.multiplicity;
        l.branch = std::min(l.branch, c.branch);
        l.iterations += c.iterations;
        continue;
      }
    }
    out.push_back(c);
  }
  return out;
}

/// Exact imaginary-axis crossings on [pmin, pmax]: adaptive sweep (options.sweep_tol), then
/// (C1)–(C3). Sorted by p.
template <class Family>
std::vector<Crossing> imaginary_axis_crossings(const Family& qep, double pmin, double pmax,
                                               const LocusOptions& options = {}) {
  constexpr const char* where = "imaginary_axis_crossings";
  validate(qep, where);
  detail::check_range(pmin, pmax, where);
  const RootLocus loc = root_locus_adaptive(qep, pmin, pmax, options.sweep_tol, options);
  return imaginary_axis_crossings(qep, loc, options);
}

/// All roots at p have Re z < 0 (and are finite).
template <class Family>
bool is_stable_at(const Family& qep, double p, const LocusOptions& options = {}) {
  validate(qep, "is_stable_at");
  require(std::isfinite(p), arg_context("is_stable_at", "p"), "is not finite (", p, ")");
  detail::PointSolver s(qep, options.method);
  detail::PointData d;
  s.solve(p, d, false);
  for (Eigen::Index j = 0; j < d.z.size(); ++j)
    if (!detail::finite(d.z[j]) || !(d.z[j].real() < 0)) return false;
  return true;
}

/// (C4) with given crossings (from imaginary_axis_crossings on the same range).
template <class Family>
std::vector<StableInterval> stable_intervals(const Family& qep, double pmin, double pmax,
                                             const std::vector<Crossing>& crossings,
                                             const LocusOptions& options = {}) {
  constexpr const char* where = "stable_intervals";
  validate(qep, where);
  detail::check_range(pmin, pmax, where);
  std::vector<double> pts{pmin};
  std::vector<char> on_axis{0};
  for (const auto& c : crossings) {
    if (!(c.p >= pmin && c.p <= pmax)) continue;
    if (c.p == pts.back()) {
      on_axis.back() = 1;
      continue;
    }
    if (c.p < pts.back()) continue;  // (crossings are sorted; ignore disorder)
    pts.push_back(c.p);
    on_axis.push_back(1);
  }
  if (pts.back() == pmax) on_axis.back() = 1;
  else {
    pts.push_back(pmax);
    on_axis.push_back(0);
  }
  const std::size_t np = pts.size();
  // point tests (np) and gap tests (np - 1), solved in parallel (independent)
  std::vector<char> st(2 * np - 1, 0);
  detail::PointSolver proto(qep, options.method);
  const unsigned T = detail::resolve_threads(options.threads, 2 * np - 1);
  std::vector<detail::PointSolver> solvers(T, proto);
  detail::parallel_for_each(2 * np - 1, T, [&](unsigned w, std::size_t k) {
    const std::size_t i = k / 2;
    if (k % 2 == 0 && on_axis[i]) return;
    const double x = k % 2 == 0 ? pts[i] : pts[i] + (pts[i + 1] - pts[i]) / 2;
    detail::PointData d;
    solvers[w].solve(x, d, false);
    bool ok = true;
    for (Eigen::Index j = 0; j < d.z.size(); ++j)
      if (!detail::finite(d.z[j]) || !(d.z[j].real() < 0)) ok = false;
    st[k] = ok;
  });
  std::vector<StableInterval> out;
  bool open = false;
  StableInterval cur{0, 0, false, false};
  for (std::size_t k = 0; k < 2 * np - 1; ++k) {
    const std::size_t i = k / 2;
    const bool point = k % 2 == 0;
    if (st[k]) {
      if (!open) {
        cur = point ? StableInterval{pts[i], pts[i], true, true}
                    : StableInterval{pts[i], pts[i + 1], false, false};
        open = true;
      } else {
        cur.upper = point ? pts[i] : pts[i + 1];
        cur.upper_closed = point;
      }
    } else if (open) {
      out.push_back(cur);
      open = false;
    }
  }
  if (open) out.push_back(cur);
  return out;
}

/// (C4): the p intervals in [pmin, pmax] where every root has Re z < 0.
template <class Family>
std::vector<StableInterval> stable_intervals(const Family& qep, double pmin, double pmax,
                                             const LocusOptions& options = {}) {
  const auto cr = imaginary_axis_crossings(qep, pmin, pmax, options);
  return stable_intervals(qep, pmin, pmax, cr, options);
}

WALKER_INSTANCE(locus_crossings,
                Crossing detail::refine_crossing<>(detail::PointSolver&, const detail::Bracket&,
                                                   double, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<Crossing> imaginary_axis_crossings<AffineQep>(
                    const AffineQep&, const RootLocus&, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<Crossing> imaginary_axis_crossings<AffineQep>(
                    const AffineQep&, double, double, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                bool is_stable_at<AffineQep>(const AffineQep&, double, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<StableInterval> stable_intervals<AffineQep>(
                    const AffineQep&, double, double, const std::vector<Crossing>&,
                    const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<StableInterval> stable_intervals<AffineQep>(
                    const AffineQep&, double, double, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<Crossing> imaginary_axis_crossings<QepCallback>(
                    const QepCallback&, const RootLocus&, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<Crossing> imaginary_axis_crossings<QepCallback>(
                    const QepCallback&, double, double, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                bool is_stable_at<QepCallback>(const QepCallback&, double, const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<StableInterval> stable_intervals<QepCallback>(
                    const QepCallback&, double, double, const std::vector<Crossing>&,
                    const LocusOptions&))
WALKER_INSTANCE(locus_crossings,
                std::vector<StableInterval> stable_intervals<QepCallback>(
                    const QepCallback&, double, double, const LocusOptions&))

}  // namespace walker::locus
