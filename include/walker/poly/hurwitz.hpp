// walker/poly/hurwitz.hpp — Routh–Hurwitz root counting: how many roots of a real polynomial
// lie in the open left half-plane, on the imaginary axis, in the open right half-plane.
//
// COEFFICIENT ORDER: ASCENDING (Polynomial). All functions work on p.trimmed() (leading zeros
// dropped) and normalise the sign so that the leading coefficient is > 0.
//
// METHOD (routh_count; exact handling of the degenerate cases, no epsilon):
//   The Routh array is the Euclidean algorithm on the even/odd parts of p; we run that
//   algorithm in its Sturm form in the variable omega (z = i omega), which has no special
//   cases. With p(z) = a_n z^n + a_{n-1} z^{n-1} + ..., let
//     P(w) = a_n w^n - a_{n-2} w^(n-2) + a_{n-4} w^(n-4) - ...,
//     Q(w) = a_{n-1} w^(n-1) - a_{n-3} w^(n-3) + ...,     so p(i w) = i^(n-1) (i P(w) + Q(w)).
//   (1) Zero roots z^t are split off exactly (trailing zero coefficients) -> imaginary += t.
//   (2) Generalised Sturm chain f0 = P, f1 = Q, f_{k+1} = -rem(f_{k-1}, f_k) down to the last
//       nonzero member g = gcd(P, Q). Cauchy index I = V(-inf) - V(+inf) (sign variations of
//       the leading coefficients, signs at -inf via (-1)^deg). A "zero first-column entry in a
//       non-zero Routh row" is simply a remainder whose degree drops by more than one: the
//       chain and the Cauchy index are unaffected — this is the epsilon-limit of Routh's
//       array carried out exactly (Gantmacher, Theory of Matrices II, Ch. XV §3–§6).
//       Routh–Hurwitz (Gantmacher XV (20)): for p = g~ * p~ with g~(z) ~ g(-iz),
//       I = deg p~ - 2 * (RHP roots of p~), and p~ has no imaginary-axis roots.
//   (3) "Row of zeros": g nonconstant. Its roots w0 are the common roots of P and Q, i.e. the
//       pairs {z0, -z0} of roots of p symmetric about the origin (the auxiliary polynomial).
//       Their imaginary-axis members are the REAL roots of g, counted with multiplicity by
//       Sturm's theorem on g, gcd(g, g'), gcd(g'', ...) (square-free layers). The remaining
//       deg g - (imaginary) roots split evenly between the half-planes.
//
// FLOATING POINT: every chain coefficient carries a first-order running rounding-error bound.
// A leading coefficient whose magnitude is not above its bound has an uncertain sign; then the
// whole count is recomputed in double-double arithmetic (detail/double_double.hpp, ~106 bits).
// Still uncertain in double-double (huge quotients, e.g. a coefficient 1e-100 or subnormal
// next to O(1) ones, can leave entries within their bounds): when roots()' inclusion discs
// are disjoint and all miss the axis they decide the count, and it is returned if it differs
// from the chain's. Otherwise an entry still within its double-double bound is taken as EXACTLY
// zero (degenerate case). So a polynomial whose true chain entry is nonzero but below ~1e-30
// relative (roots within ~1e-30 relative of the imaginary axis, or of forming a symmetric
// pair) may be classified as having roots on the axis. Coefficients are taken as exact.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/poly/detail/double_double.hpp>
#include <walker/poly/polynomial.hpp>
#include <walker/poly/roots.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace walker::poly {

/// Root counts of a real polynomial (with multiplicity).
struct RouthCount {
  int left = 0;       ///< roots with Re < 0
  int imaginary = 0;  ///< roots with Re == 0 (including z = 0)
  int right = 0;      ///< roots with Re > 0
  bool degenerate = false;  ///< a zero first-column entry or a row of zeros occurred
};

namespace detail {

inline double to_double(double x) { return x; }
inline double to_double(long double x) { return static_cast<double>(x); }
inline double to_double(const DoubleDouble& x) { return x.hi; }
inline double tabs(double x) { return std::abs(x); }
inline long double tabs(long double x) { return std::abs(x); }
inline double tabs(const DoubleDouble& x) { return std::abs(x.hi); }
template <class T>
inline int tsign(const T& x) {
  return to_double(x) > 0 ? 1 : (to_double(x) < 0 ? -1 : 0);
}
template <class T, class S>
inline T convert(S x) {
  return T(x);
}
template <>
inline DoubleDouble convert<DoubleDouble, long double>(long double x) {
  const double h = static_cast<double>(x);
  return DoubleDouble(h, static_cast<double>(x - static_cast<long double>(h)));
}

/// Polynomial in omega, ASCENDING, with absolute error bounds per coefficient.
template <class T>
struct TrackedPoly {
  std::vector<T> c;
  std::vector<double> e;
  int degree() const { return static_cast<int>(c.size()) - 1; }  // -1: zero polynomial
};

/// Drop leading coefficients that are not certainly nonzero (|c| <= e). Sets `uncertain` if
/// one of them was not an exact zero (c != 0 or e > 0).
template <class T>
void trim(TrackedPoly<T>& f, bool& uncertain) {
  while (!f.c.empty()) {
    const double a = tabs(f.c.back()), b = f.e.back();
    if (a > b) break;
    if (a != 0 || b != 0) uncertain = true;
    f.c.pop_back();
    f.e.pop_back();
  }
}

/// r = -(a mod b), first-order error propagation (safety factor 2 on new rounding terms).
template <class T>
TrackedPoly<T> neg_rem(const TrackedPoly<T>& a, const TrackedPoly<T>& b) {
  constexpr double u = unit_roundoff<T>::value;
  const int da = a.degree(), db = b.degree();
  std::vector<T> r = a.c;
  std::vector<double> re = a.e;
  const T lead = b.c[db];
  const double al = tabs(lead), el = b.e[db];
  for (int k = da; k >= db; --k) {
    const T q = r[k] / lead;
    const double aq = tabs(q);
    const double eq = (re[k] + aq * el) / al + 2 * u * aq;
    for (int j = 0; j < db; ++j) {
      const int idx = k - db + j;
      const T prod = q * b.c[j];
      r[idx] = r[idx] - prod;
      re[idx] += aq * b.e[j] + tabs(b.c[j]) * eq + 2 * u * (tabs(prod) + tabs(r[idx]));
    }
  }
  TrackedPoly<T> out;
  out.c.assign(r.begin(), r.begin() + db);
  out.e.assign(re.begin(), re.begin() + db);
  for (auto& x : out.c) x = -x;
  return out;
}

template <class T>
struct Chain {
  std::vector<int> deg, sgn;  // degree and sign of the leading coefficient of each member
  TrackedPoly<T> gcd;         // last nonzero member
  bool drop = false;          // a degree drop > 1 (zero first-column entry)
};

/// Generalised Sturm chain of (f0, f1); f0 nonzero after trim.
template <class T>
Chain<T> sturm_chain(TrackedPoly<T> f0, TrackedPoly<T> f1, bool& uncertain) {
  Chain<T> ch;
  trim(f0, uncertain);
  trim(f1, uncertain);
  ch.deg.push_back(f0.degree());
  ch.sgn.push_back(tsign(f0.c.back()));
  if (f1.degree() < 0) {
    ch.gcd = f0;
    return ch;
  }
  if (f0.degree() - f1.degree() > 1) ch.drop = true;
  ch.deg.push_back(f1.degree());
  ch.sgn.push_back(tsign(f1.c.back()));
  while (true) {
    TrackedPoly<T> r = neg_rem(f0, f1);
    trim(r, uncertain);
    if (r.degree() < 0) {
      ch.gcd = f1;
      return ch;
    }
    if (f1.degree() - r.degree() > 1) ch.drop = true;
    ch.deg.push_back(r.degree());
    ch.sgn.push_back(tsign(r.c.back()));
    f0 = std::move(f1);
    f1 = std::move(r);
  }
}

inline int variations(const std::vector<int>& s) {
  int v = 0, last = 0;
  for (int x : s) {
    if (x == 0) continue;
    if (last != 0 && x != last) ++v;
    last = x;
  }
  return v;
}

/// V(-inf) - V(+inf) of a chain: its Cauchy index (or distinct real roots for (g, g')).
template <class T>
int chain_index(const Chain<T>& ch) {
  std::vector<int> at_minus(ch.sgn.size());
  for (std::size_t i = 0; i < ch.sgn.size(); ++i)
    at_minus[i] = (ch.deg[i] % 2 == 0) ? ch.sgn[i] : -ch.sgn[i];
  return variations(at_minus) - variations(ch.sgn);
}

template <class T>
TrackedPoly<T> derivative(const TrackedPoly<T>& f) {
  constexpr double u = unit_roundoff<T>::value;
  TrackedPoly<T> d;
  for (int i = 1; i <= f.degree(); ++i) {
    d.c.push_back(T(double(i)) * f.c[i]);
    d.e.push_back(double(i) * f.e[i] + 2 * u * double(i) * tabs(f.c[i]));
  }
  return d;
}

/// Number of real roots of g counted with multiplicity (Sturm on square-free layers).
template <class T>
int real_roots_with_multiplicity(TrackedPoly<T> g, bool& uncertain) {
  int count = 0;
  trim(g, uncertain);
  while (g.degree() > 0) {
    Chain<T> ch = sturm_chain(g, derivative(g), uncertain);
    count += chain_index(ch);
    g = ch.gcd;  // gcd(g, g')
    trim(g, uncertain);
  }
  return count;
}

/// The count in arithmetic T for DESCENDING-normalised input; `ok` false if inconsistent.
template <class T, class Scalar>
RouthCount routh_count_in(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& a, bool& uncertain,
                          bool& ok) {
  // a: ASCENDING, trimmed, a[n] > 0.
  RouthCount rc;
  ok = true;
  int t = 0;
  while (a[t] == Scalar(0)) ++t;  // exact zero roots
  const int n = static_cast<int>(a.size()) - 1 - t;
  rc.imaginary = t;
  rc.degenerate = t > 0;
  if (n == 0) return rc;
  TrackedPoly<T> P, Q;
  P.c.assign(n + 1, T(0.0));
  P.e.assign(n + 1, 0.0);
  Q.c.assign(std::max(n, 1), T(0.0));
  Q.e.assign(std::max(n, 1), 0.0);
  for (int j = 0; j <= n; ++j) {
    const T v = convert<T>(a[t + j]);
    if ((n - j) % 2 == 0)
      P.c[j] = ((n - j) / 2) % 2 == 0 ? v : -v;
    else
      Q.c[j] = ((n - 1 - j) / 2) % 2 == 0 ? v : -v;
  }
  Chain<T> ch = sturm_chain(P, Q, uncertain);
  const int index = chain_index(ch);
  const int dg = ch.gcd.degree();
  const int ntilde = n - dg;
  if ((ntilde - index) % 2 != 0 || index > ntilde || index < -ntilde) ok = false;
  const int right_tilde = (ntilde - index) / 2;
  int im = 0;
  if (dg > 0) {
    im = real_roots_with_multiplicity(ch.gcd, uncertain);
    if ((dg - im) % 2 != 0 || im < 0 || im > dg) ok = false;
  }
  rc.degenerate = rc.degenerate || ch.drop || dg > 0;
  rc.right = right_tilde + (dg - im) / 2;
  rc.imaginary += im;
  rc.left = n + t - rc.right - rc.imaginary;
  if (rc.left < 0 || rc.right < 0) ok = false;
  return rc;
}

template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> normalised(const Polynomial<Scalar>& p,
                                                    const char* where) {
  if (p.is_zero())
    fail<InvalidArgument>(arg_context(where, "p"), "is the zero polynomial (every z is a root)");
  const Polynomial<Scalar> q = p.trimmed();
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> a = q.coefficients();
  if (q.leading() < 0) a = -a;
  return a;
}

/// The counts from root inclusions, when they decide them: every nonzero root's inclusion
/// disc (roots(): radius error_bound, a disc that contains a root of p) misses the imaginary
/// axis and the discs are pairwise disjoint, so the m discs hold m distinct roots, i.e. all of
/// them, each on a known side. Exact zero roots (trailing zero coefficients) count as
/// imaginary. False when some disc meets the axis or another disc, or roots() fails.
template <class Scalar>
bool count_by_root_inclusions(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& a, RouthCount& rc) {
  Roots<Scalar> r;
  try {
    r = roots(Polynomial<Scalar>(a));
  } catch (const NumericalError&) {
    return false;
  }
  RouthCount out;
  const Eigen::Index m = r.values.size();
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::complex<Scalar> z = r.values[i];
    const Scalar rad = r.error_bound[i];
    if (z == std::complex<Scalar>(0) && rad == Scalar(0)) {  // exact zero root
      ++out.imaginary;
      out.degenerate = true;
      continue;
    }
    if (!(std::abs(z.real()) > rad)) return false;  // the disc meets the axis (or NaN)
    for (Eigen::Index j = 0; j < i; ++j) {
      if (r.values[j] == std::complex<Scalar>(0) && r.error_bound[j] == Scalar(0)) continue;
      if (!(std::abs(z - r.values[j]) > rad + r.error_bound[j])) return false;
    }
    (z.real() < 0 ? out.left : out.right) += 1;
  }
  rc = out;
  return true;
}

}  // namespace detail

/// Root counts (left / imaginary / right) by the exact generalised Routh–Sturm method above.
/// Throws InvalidArgument for the zero polynomial; NumericalError if the counts are
/// inconsistent even in double-double (should not happen).
template <class Scalar>
RouthCount routh_count(const Polynomial<Scalar>& p) {
  const auto a = detail::normalised(p, "routh_count");
  bool uncertain = false, ok = true;
  RouthCount rc = detail::routh_count_in<Scalar>(a, uncertain, ok);
  if (!uncertain && ok) return rc;
  uncertain = false;
  rc = detail::routh_count_in<detail::DoubleDouble>(a, uncertain, ok);
  // Still uncertain in double-double (entries within their bounds are taken as zero): the
  // chain may be wrong when its quotients are huge, e.g. a tiny coefficient (1e-100 or
  // subnormal) next to O(1) ones. Root inclusions that keep every root off the axis
  // decide the count exactly; when they do not, roots are within the bounds of the axis and
  // the degenerate reading above stands.
  // Where they agree with the chain, the chain's reading stands (with its degenerate flag: an
  // exact zero first-column entry is degenerate although no root is on the axis).
  RouthCount by_roots;
  if ((uncertain || !ok) && detail::count_by_root_inclusions<Scalar>(a, by_roots) &&
      (!ok || by_roots.left != rc.left || by_roots.imaginary != rc.imaginary ||
       by_roots.right != rc.right))
    return by_roots;
  if (!ok)
    fail<NumericalError>("routh_count: inconsistent root counts even in double-double "
                         "arithmetic (degree ", a.size() - 1, ")");
  return rc;
}

/// True iff every root has Re < 0 (a nonzero constant counts as Hurwitz: no roots).
template <class Scalar>
bool is_hurwitz(const Polynomial<Scalar>& p) {
  const RouthCount rc = routh_count(p);
  return rc.right == 0 && rc.imaginary == 0;
}

/// Number of roots with Re > 0 (with multiplicity).
template <class Scalar>
int count_right_half_plane(const Polynomial<Scalar>& p) {
  return routh_count(p).right;
}

/// The textbook Routh array (for display; routh_count does not use it): rows s^n ... s^0,
/// n/2+1 columns, row 0 = a_n, a_{n-2}, ..., row 1 = a_{n-1}, a_{n-3}, ... (leading coefficient
/// normalised > 0). A row of zeros is replaced by the derivative of the auxiliary polynomial
/// of the row above (textbook rule); a zero first entry of a nonzero row is replaced by
/// epsilon = machine epsilon * (largest |entry| of that row) (the classical epsilon rule —
/// its limit is what routh_count evaluates exactly).
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> routh_array(const Polynomial<Scalar>& p) {
  const auto a = detail::normalised(p, "routh_array");
  const Eigen::Index n = a.size() - 1;
  const Eigen::Index cols = n / 2 + 1;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> R =
      Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>::Zero(n + 1, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    if (n - 2 * j >= 0) R(0, j) = a[n - 2 * j];
    if (n >= 1 && n - 1 - 2 * j >= 0) R(1, j) = a[n - 1 - 2 * j];
  }
  for (Eigen::Index r = 2; r <= n; ++r) {
    if ((R.row(r - 1).array() == Scalar(0)).all()) {  // row of zeros: auxiliary derivative
      const Eigen::Index deg = n - (r - 2);
      for (Eigen::Index j = 0; j < cols; ++j)
        R(r - 1, j) = (deg - 2 * j > 0) ? Scalar(deg - 2 * j) * R(r - 2, j) : Scalar(0);
    }
    if (R(r - 1, 0) == Scalar(0))  // epsilon rule (display only)
      R(r - 1, 0) = std::numeric_limits<Scalar>::epsilon() * R.row(r - 1).cwiseAbs().maxCoeff();
    if (R(r - 1, 0) == Scalar(0)) continue;
    for (Eigen::Index j = 0; j + 1 < cols; ++j)
      R(r, j) = (R(r - 1, 0) * R(r - 2, j + 1) - R(r - 2, 0) * R(r - 1, j + 1)) / R(r - 1, 0);
  }
  // the epsilon rule or huge coefficients can overflow: say so rather than return inf/NaN
  require<NumericalError>(R.allFinite(), "routh_array: argument 'p': an entry of the Routh array overflows "
                          "the floating-point range (the epsilon rule on a zero pivot, or huge coefficients); "
                          "routh_count gives the exact root count");
  return R;
}

/// Leading principal minors Delta_1..Delta_n of the Hurwitz matrix (leading coefficient
/// normalised > 0): H(i,j) = a_{2j-i} (1-based, descending a_0 = leading). Hurwitz iff all > 0.
template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> hurwitz_minors(const Polynomial<Scalar>& p) {
  const auto asc = detail::normalised(p, "hurwitz_minors");
  const Eigen::Index n = asc.size() - 1;
  auto d = [&](Eigen::Index k) { return (k < 0 || k > n) ? Scalar(0) : asc[n - k]; };
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Mat H(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) H(i, j) = d(2 * (j + 1) - (i + 1));
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> minors(n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    const Mat Hk = H.topLeftCorner(k, k);
    minors[k - 1] = Hk.partialPivLu().determinant();
  }
  require<NumericalError>(minors.allFinite(), "hurwitz_minors: argument 'p': a Hurwitz minor overflows the "
                          "floating-point range (coefficients too large for products of degree n); "
                          "is_hurwitz / routh_count decide stability without it");
  return minors;
}

/// Tsypkin–Bromberg stability degree delta = -max Re(roots).
/// Roots ON the imaginary axis (stated behaviour): when routh_count (exact, above)
/// finds roots on the axis and none in the open right half-plane — a polynomial with a root
/// pair at exactly ±iω or a root at 0, i.e. a gain exactly at a crossing — the result is
/// exactly +0.0 (not the ±1e-9 the computed real parts of a multiple axis root would give,
/// nor -0.0). Otherwise it is -Re of the dominant computed root (roots()), never -0.0,
/// accurate to about the roots' error_bound; near the axis (|delta| below that bound) its
/// sign may disagree with is_hurwitz, which is exact. Costs one routh_count besides roots().
template <class Scalar>
Scalar stability_degree(const Polynomial<Scalar>& p) {
  if (p.is_zero())
    fail<InvalidArgument>(arg_context("stability_degree", "p"), "is the zero polynomial");
  const Polynomial<Scalar> q = p.trimmed();
  if (q.degree() == 0)
    fail<InvalidArgument>(arg_context("stability_degree", "p"),
                          "is a nonzero constant: it has no roots");
  const RouthCount rc = routh_count(q);
  if (rc.right == 0 && rc.imaginary > 0) return Scalar(0);  // exactly on the axis
  const Roots<Scalar> r = roots(q);
  return Scalar(0) - r.values[0].real();  // documented order: dominant root first; 0 - x: no -0
}

// the Routh–Sturm chain in double and its double-double recomputation
WALKER_INSTANCE(poly_hurwitz,
                RouthCount detail::routh_count_in<double, double>(
                    const Eigen::Matrix<double, Eigen::Dynamic, 1>&, bool&, bool&))
WALKER_INSTANCE(poly_hurwitz,
                RouthCount detail::routh_count_in<detail::DoubleDouble, double>(
                    const Eigen::Matrix<double, Eigen::Dynamic, 1>&, bool&, bool&))
WALKER_INSTANCE(poly_hurwitz, RouthCount routh_count<double>(const Polynomial<double>&))
WALKER_INSTANCE(poly_hurwitz, bool is_hurwitz<double>(const Polynomial<double>&))
WALKER_INSTANCE(poly_hurwitz, int count_right_half_plane<double>(const Polynomial<double>&))
WALKER_INSTANCE(poly_hurwitz,
                Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic> routh_array<double>(
                    const Polynomial<double>&))
WALKER_INSTANCE(poly_hurwitz,
                Eigen::Matrix<double, Eigen::Dynamic, 1> hurwitz_minors<double>(
                    const Polynomial<double>&))
WALKER_INSTANCE(poly_hurwitz, double stability_degree<double>(const Polynomial<double>&))

}  // namespace walker::poly
