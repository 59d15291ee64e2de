// walker/poly/gain_intervals.hpp — the exact set of gains k in [kmin, kmax] for which
// p(z; k) = p0(z) + k p1(z) is Hurwitz (every root in the open left half-plane).
//
// COEFFICIENT ORDER: ASCENDING (Polynomial).
//
// Method. Stability can only change where a root crosses the imaginary axis or infinity:
//   (a) through z = 0:        p0(0) + k p1(0) = 0                         (kind 0, omega = 0)
//   (b) through z = +-i w:    p0(iw) + k p1(iw) = 0, w > 0. With p(iw) = U(w) + i V(w),
//       k real forces Im(p0 conj p1) = V0 U1 - U0 V1 =: W(w) = 0 (a real polynomial built
//       exactly from the even/odd parts) and then k = -(U0 U1 + V0 V1) / (U1^2 + V1^2).
//       Positive real roots of W come from roots() (inclusion disc meets the axis -> real),
//       are polished by Newton on W, then (w, k) is refined by Newton on the 2x2 real system
//       Re, Im p(iw; k) = 0 and kept only if that residual is at rounding level. (If W is
//       identically zero, p0/p1 is real on the whole axis and the boundaries are the
//       critical points of k(w) instead.)                                   (kind 1)
//   (c) through infinity:     the leading coefficient of p(.; k) vanishes   (kind 2, w = inf)
// Between consecutive sorted boundaries the root counts are constant: one is_hurwitz test
// at the midpoint decides each open piece. A kind-0/1 boundary has a root on the imaginary
// axis, so it is never stable (intervals are open there); a kind-2 point and kmin/kmax are
// tested directly (closed ends when stable). Adjacent stable pieces are merged.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/poly/hurwitz.hpp>
#include <walker/poly/polynomial.hpp>
#include <walker/poly/roots.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace walker::poly {

/// An interval of gains; lower == upper for a single stable point.
struct GainInterval {
  double lower, upper;
  bool lower_closed, upper_closed;
};

/// A stability boundary: kind 0 = real root through z = 0 (omega = 0), 1 = pair through
/// +-i omega (omega > 0), 2 = leading coefficient vanishes / root through infinity
/// (omega = +inf).
struct GainCrossing {
  double k;
  double omega;
  int kind;
};

/// The stable set (disjoint, sorted intervals) and the boundaries found in [kmin, kmax]
/// (sorted by k).
struct StableGainSet {
  std::vector<GainInterval> intervals;
  std::vector<GainCrossing> crossings;
};

namespace detail {

/// U(w) = Re p(iw), V(w) = Im p(iw) as real polynomials in w (ASCENDING).
template <class Lazy = void>
void imaginary_axis_parts(const Polynomial<double>& p, Eigen::VectorXd& U, Eigen::VectorXd& V) {
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  const Vec& c = p.coefficients();
  U = Vec::Zero(c.size());
  V = Vec::Zero(c.size());
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    switch (j % 4) {  // i^j = 1, i, -1, -i
      case 0: U[j] = c[j]; break;
      case 1: V[j] = c[j]; break;
      case 2: U[j] = -c[j]; break;
      default: V[j] = -c[j]; break;
    }
  }
}

/// Positive real roots of w (a real polynomial), polished by Newton in real arithmetic.
template <class Lazy = void>
std::vector<double> positive_real_roots(const Polynomial<double>& w) {
  using Poly = walker::detail::lazy_t<Polynomial<double>, Lazy>;
  std::vector<double> out;
  if (w.is_zero()) return out;
  const Poly q = w.trimmed();
  if (q.degree() < 1) return out;
  const walker::detail::lazy_t<Eigen::VectorXd, Lazy>& c = q.coefficients();
  Eigen::Index lo = 0;
  while (c[lo] == 0.0) ++lo;  // w = 0 roots: not positive
  if (q.degree() - lo < 1) return out;
  const Poly r(c.tail(c.size() - lo));
  const Poly dr = r.derivative();
  const walker::detail::lazy_t<Roots<double>, Lazy> rt = roots(r);
  for (Eigen::Index i = 0; i < rt.values.size(); ++i) {
    const std::complex<double> z = rt.values[i];
    if (!(std::abs(z.imag()) <= rt.error_bound[i]) || z.real() <= 0) continue;
    double x = z.real();
    double fx = std::abs(r(x));
    for (int it = 0; it < 4; ++it) {  // Newton polish, keep only improvements
      const double d = dr(x);
      if (d == 0.0) break;
      const double xn = x - r(x) / d;
      const double fn = std::abs(r(xn));
      if (!(fn < fx) || !(xn > 0)) break;
      x = xn;
      fx = fn;
    }
    out.push_back(x);
  }
  return out;
}

/// Newton on F(w, k) = p0(iw) + k p1(iw) = 0 (2x2 real). Returns false if it does not reach
/// a rounding-level residual.
template <class = void>
bool refine_crossing(const Polynomial<double>& p0, const Polynomial<double>& p1, double& w,
                     double& k) {
  using C = std::complex<double>;
  const Polynomial<double> d0 = p0.derivative(), d1 = p1.derivative();
  auto residual = [&](double ww, double kk, double& scale) {
    const C z(0, ww);
    scale = 0;
    double az = 1;
    const Eigen::Index n = std::max(p0.coefficients().size(), p1.coefficients().size());
    for (Eigen::Index j = 0; j < n; ++j) {
      const double a = j < p0.coefficients().size() ? std::abs(p0.coefficients()[j]) : 0.0;
      const double b = j < p1.coefficients().size() ? std::abs(p1.coefficients()[j]) : 0.0;
      scale += (a + std::abs(kk) * b) * az;
      az *= std::abs(ww);
    }
    return p0(z) + kk * p1(z);
  };
  double scale = 0;
  C F = residual(w, k, scale);
  double best = std::abs(F);
  for (int it = 0; it < 60; ++it) {
    const C z(0, w);
    const C Fw = C(0, 1) * (d0(z) + k * d1(z));  // dF/dw
    const C Fk = p1(z);                          // dF/dk
    const double det = Fw.real() * Fk.imag() - Fk.real() * Fw.imag();
    if (det == 0.0 || !std::isfinite(det)) break;
    // [Fw Fk] [dw dk]^T = -F  (real 2x2, Cramer)
    const double dw = (-F.real() * Fk.imag() + Fk.real() * F.imag()) / det;
    const double dk = (-Fw.real() * F.imag() + Fw.imag() * F.real()) / det;
    const double wn = w + dw, kn = k + dk;
    double sn = 0;
    const C Fn = residual(wn, kn, sn);
    if (!(std::abs(Fn) <= best) || !(wn > 0)) break;
    w = wn;
    k = kn;
    F = Fn;
    best = std::abs(Fn);
    scale = sn;
    if (std::abs(dk) <= 1e-15 * std::max(1.0, std::abs(k)) && std::abs(dw) <= 1e-15 * w) break;
  }
  return std::isfinite(k) && best <= 1e-9 * scale;
}

template <class = void>
bool family_is_hurwitz(const Polynomial<double>& p0, const Polynomial<double>& p1, double k) {
  const Polynomial<double> q = p0 + k * p1;
  if (q.is_zero()) return false;  // every z is a root
  return is_hurwitz(q);
}

}  // namespace detail

/// The exact set of k in [kmin, kmax] where p0 + k p1 is Hurwitz, with its boundaries.
/// Throws InvalidArgument for non-finite or reversed bounds, or p1 the zero polynomial.
template <class = void>
StableGainSet stable_gain_intervals(const Polynomial<double>& p0, const Polynomial<double>& p1,
                                    double kmin, double kmax) {
  constexpr const char* where = "stable_gain_intervals";
  if (!std::isfinite(kmin)) fail<InvalidArgument>(arg_context(where, "kmin"), "is not finite");
  if (!std::isfinite(kmax)) fail<InvalidArgument>(arg_context(where, "kmax"), "is not finite");
  if (!(kmin <= kmax))
    fail<InvalidArgument>(arg_context(where, "kmin"), "must be <= kmax (got kmin = ", kmin,
                          ", kmax = ", kmax, ")");
  if (p1.is_zero())
    fail<InvalidArgument>(arg_context(where, "p1"),
                          "is the zero polynomial (the family does not depend on k)");
  const Polynomial<double> q0 = p0.trimmed(), q1 = p1.trimmed();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<GainCrossing> cand;

  // (a) root through 0
  {
    const double c0 = q0.coefficients()[0], c1 = q1.coefficients()[0];
    if (c1 != 0.0) cand.push_back({-c0 / c1 + 0.0, 0.0, 0});
  }
  // (c) degree drop
  {
    const Eigen::Index d = std::max(q0.degree(), q1.degree());
    const double l0 = d <= q0.degree() ? q0.coefficients()[d] : 0.0;
    const double l1 = d <= q1.degree() ? q1.coefficients()[d] : 0.0;
    if (l1 != 0.0 && d >= 1) cand.push_back({-l0 / l1 + 0.0, inf, 2});
  }
  // (b) pairs through +-i w
  {
    Eigen::VectorXd U0, V0, U1, V1;
    detail::imaginary_axis_parts(q0, U0, V0);
    detail::imaginary_axis_parts(q1, U1, V1);
    const Polynomial<double> u0(U0), v0(V0), u1(U1), v1(V1);
    const Polynomial<double> W = v0 * u1 - u0 * v1;
    const Polynomial<double> N = -(u0 * u1 + v0 * v1), D = u1 * u1 + v1 * v1;  // k(w) = N / D
    std::vector<double> ws;
    if (!W.is_zero()) {
      ws = detail::positive_real_roots(W);
    } else {  // p0/p1 real on the axis: boundaries at critical points of k(w)
      ws = detail::positive_real_roots(N.derivative() * D - N * D.derivative());
    }
    for (double w : ws) {
      const double den = D(w);
      if (!(den > 0)) continue;
      double k = N(w) / den;
      double ww = w;
      if (!std::isfinite(k)) continue;
      if (detail::refine_crossing(q0, q1, ww, k)) cand.push_back({k, ww, 1});
    }
  }

  // boundaries inside [kmin, kmax], sorted, exact duplicates merged
  std::vector<GainCrossing> cr;
  for (const auto& c : cand)
    if (c.k >= kmin && c.k <= kmax) cr.push_back(c);
  std::sort(cr.begin(), cr.end(), [](const GainCrossing& a, const GainCrossing& b) {
    return a.k < b.k || (a.k == b.k && a.kind < b.kind);
  });

  // points: kmin, boundaries, kmax (distinct values); state of each point and each gap
  std::vector<double> pts;
  std::vector<int> forced_unstable;  // 1 if the point carries a kind 0/1 crossing
  auto add_point = [&](double k, bool on_axis) {
    if (!pts.empty() && pts.back() == k) {
      forced_unstable.back() = forced_unstable.back() || on_axis;
      return;
    }
    pts.push_back(k);
    forced_unstable.push_back(on_axis);
  };
  add_point(kmin, false);
  for (const auto& c : cr) add_point(c.k, c.kind != 2);
  add_point(kmax, false);

  const std::size_t np = pts.size();
  std::vector<char> pstable(np), gstable(np > 0 ? np - 1 : 0);
  for (std::size_t i = 0; i < np; ++i)
    pstable[i] = !forced_unstable[i] && detail::family_is_hurwitz(q0, q1, pts[i]);
  for (std::size_t i = 0; i + 1 < np; ++i)
    gstable[i] = detail::family_is_hurwitz(q0, q1, pts[i] + (pts[i + 1] - pts[i]) / 2);

  // scan the sequence point0, gap0, point1, ..., merge stable runs
  StableGainSet out;
  out.crossings = cr;
  bool open = false;
  GainInterval cur{0, 0, false, false};
  for (std::size_t i = 0; i < np; ++i) {
    // point i
    if (pstable[i]) {
      if (!open) {
        cur = {pts[i], pts[i], true, true};
        open = true;
      } else {
        cur.upper = pts[i];
        cur.upper_closed = true;
      }
    } else if (open) {
      out.intervals.push_back(cur);
      open = false;
    }
    if (i + 1 == np) break;
    // gap i
    if (gstable[i]) {
      if (!open) {
        cur = {pts[i], pts[i + 1], false, false};
        open = true;
      } else {
        cur.upper = pts[i + 1];
        cur.upper_closed = false;
      }
    } else if (open) {
      out.intervals.push_back(cur);
      open = false;
    }
  }
  if (open) out.intervals.push_back(cur);
  return out;
}

WALKER_INSTANCE(poly_gain_intervals,
                void detail::imaginary_axis_parts<>(const Polynomial<double>&, Eigen::VectorXd&,
                                                    Eigen::VectorXd&))
WALKER_INSTANCE(poly_gain_intervals,
                std::vector<double> detail::positive_real_roots<>(const Polynomial<double>&))
WALKER_INSTANCE(poly_gain_intervals,
                bool detail::refine_crossing<>(const Polynomial<double>&, const Polynomial<double>&,
                                               double&, double&))
WALKER_INSTANCE(poly_gain_intervals,
                bool detail::family_is_hurwitz<>(const Polynomial<double>&,
                                                 const Polynomial<double>&, double))
WALKER_INSTANCE(poly_gain_intervals,
                StableGainSet stable_gain_intervals<>(const Polynomial<double>&,
                                                      const Polynomial<double>&, double, double))

}  // namespace walker::poly
