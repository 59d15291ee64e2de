// walker/poly/roots.hpp — all complex roots of a real polynomial, with per-root error bounds.
//
// COEFFICIENT ORDER: ASCENDING (c[0] + c[1] z + ... + c[n] z^n), as everywhere in walker::poly.
//
// ROOT ORDER (documented contract, relied on by batch.hpp and the bindings):
//   sorted by real part DESCENDING (dominant root first); ties by |imag| ascending; a
//   conjugate pair is adjacent with the positive-imaginary member first. Conjugate pairs are
//   EXACTLY conjugate and real roots have imaginary part exactly 0.
//
// Method (generic degree): Aberth–Ehrlich simultaneous iteration in Gauss–Seidel form
//   [Bini, "Numerical computation of polynomial zeros by means of Aberth's method",
//   Numer. Algorithms 13 (1996)]:
//   * start: points on circles whose radii come from the upper convex hull of the Newton
//     polygon {(i, log|c_i|)} (Bini 1996, Sec. 3; as polzeros / MPSolve);
//   * per-root stop: |p(z)| <= running error bound of its Horner evaluation (the residual
//     is at rounding level, Bini 1996 Sec. 4), or the correction is below machine precision
//     (<= 4 eps |z|, or no larger than the rounding-limited accuracy bound/|p'(z)|: at the
//     float-grid limit |p| can exceed its bound at every float and the iterate would cycle);
//   * |z| > 1 is evaluated through the reversed polynomial in w = 1/z (no overflow, stable);
//   * polishing: roots that stopped on the step-size test get one more Aberth step (kept only
//     if it lowers |p|); roots whose residual is already at rounding level cannot be improved
//     in working precision (their evaluation is noise), so they are left as they are;
//   * inclusion radius min(n (|p(z)| + bound) / |p'(z)|, ((|p(z)| + bound) / |a_n|)^(1/n))
//     (Newton inclusion, Henrici, Applied and Computational Complex Analysis I, Thm 6.4e; and
//     the product bound |p(z)| = |a_n| prod |z - z_j|): either disc contains a root. At a
//     root of multiplicity k the computed roots are off by ~eps^(1/k) (every floating-point
//     method) and Newton's radius blows up (inf when p'(z) = 0); the product bound keeps the
//     radius honest and finite (stated behaviour: for (z+1)^4 the radii are ~2e-4 and
//     contain the true error ~1e-8..1e-4; for (z^2+1)^2 ~1e-7);
//   * conjugate pairing: roots whose inclusion disc misses the real axis are paired with the
//     nearest conjugate and replaced by the exact conjugate pair of their mean; the others
//     (disc meets the axis, no partner) are made real.
// Small degree (3, 4): the same Aberth iteration started from a closed form (Cardano /
//   Ferrari on the z-scaled monic polynomial). The closed form alone is not accurate
//   (residuals ~1e-12 relative) but puts Aberth 1 step from convergence, so a quartic costs
//   ~2 evaluations per root instead of ~8-10 sweeps: measured 0.34 us vs 0.95 us per random
//   quartic (benchmarks/bench_poly.cpp), same backward error (~4 eps). If the balanced monic
//   coefficients exceed 1e8 (widely spread root moduli: the closed forms lose everything),
//   the start is non-finite, or the iteration needs > 25 sweeps, the generic start is used.
// Degree 1, 2: closed forms (the quadratic without cancellation, q = -(b + sign(b) sqrt(D))/2,
//   on the z-scaled polynomial so that b^2 - 4ac cannot overflow/underflow).
// Trailing zero coefficients give exact zero roots (deflated before iterating).
#pragma once

#include <walker/detail/root_order.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/poly/polynomial.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace walker::poly {

/// Options for roots() / RootSolver.
struct RootOptions {
  int max_iterations = 200;          ///< Aberth sweeps before NumericalError
  bool strip_leading_zeros = false;  ///< drop zero leading coefficients instead of throwing
  bool polish = true;                ///< extra Aberth step for roots stopped on step size
};

/// Roots in the documented order (see file header) with per-root inclusion radii.
template <class Scalar = double>
struct Roots {
  Eigen::Matrix<std::complex<Scalar>, Eigen::Dynamic, 1> values;
  /// error_bound[i]: radius of a disc around values[i] that contains a root of p (so it bounds
  /// the distance to the nearest exact root of the given coefficients); finite, ~eps^(1/k)
  /// relative for a root of multiplicity k (file header); 0 for exact zero roots.
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> error_bound;
  int iterations = 0;  ///< Aberth sweeps used (0 for closed forms)
};

namespace detail {

template <class S>
struct RootEval {
  S pr, pi;      // p(z) (or z * rev(1/z) when |z| > 1)
  S dr, di;      // p'(z) (or n rev - w rev'   when |z| > 1)  — same common factor z^(n-1)
  S pbound;      // rounding-error bound of p in that representation
};

/// Robust |z|: sqrt(x^2+y^2) unless that would under/overflow.
template <class S>
inline S cabs(S x, S y) {
  const S s = x * x + y * y;
  if (s > std::numeric_limits<S>::min() / std::numeric_limits<S>::epsilon() &&
      s < std::numeric_limits<S>::max())
    return std::sqrt(s);
  return std::hypot(x, y);
}

/// Robust 1/z (fast path conj(z)/|z|^2, Smith's algorithm when |z|^2 is out of range).
template <class S>
inline void crecip(S x, S y, S& rx, S& ry) {
  const S s = x * x + y * y;
  if (s > std::numeric_limits<S>::min() / std::numeric_limits<S>::epsilon() &&
      s < std::numeric_limits<S>::max()) {
    const S inv = S(1) / s;
    rx = x * inv;
    ry = -y * inv;
    return;
  }
  if (std::abs(x) >= std::abs(y)) {  // Smith (1962)
    const S r = y / x, d = x + y * r;
    rx = S(1) / d;
    ry = -r / d;
  } else {
    const S r = x / y, d = x * r + y;
    rx = r / d;
    ry = S(-1) / d;
  }
}

/// Horner for p and p' at z with a running error bound (see Polynomial::evaluate).
/// a: n+1 ASCENDING coefficients. For |z| > 1 evaluates the reversed polynomial at w = 1/z.
template <class S>
inline RootEval<S> root_eval(const S* a, int n, S zr, S zi) {
  constexpr S u = std::numeric_limits<S>::epsilon() / 2;
  constexpr S c5 = S(2.2360679774997898);  // sqrt(5): complex product error constant
  const S safety = S(1) + S(4 * (n + 2)) * u;
  RootEval<S> e;
  const S z2 = zr * zr + zi * zi;
  if (z2 <= S(1)) {
    const S az = cabs(zr, zi);
    S yr = a[n], yi = 0, dr = 0, di = 0, mu = 0;
    for (int i = n - 1; i >= 0; --i) {
      const S tdr = dr * zr - di * zi + yr, tdi = dr * zi + di * zr + yi;
      dr = tdr;
      di = tdi;
      mu = az * (mu + c5 * (std::abs(yr) + std::abs(yi)));
      const S tyr = yr * zr - yi * zi + a[i], tyi = yr * zi + yi * zr;
      yr = tyr;
      yi = tyi;
      mu += std::abs(yr) + std::abs(yi);
    }
    e.pr = yr;
    e.pi = yi;
    e.dr = dr;
    e.di = di;
    e.pbound = u * mu * safety;
    return e;
  }
  // |z| > 1: p(z) = z^n rev(w), p'(z) = z^(n-1) (n rev(w) - w rev'(w)), rev(w) = sum a_i w^(n-i).
  S wr, wi;
  crecip(zr, zi, wr, wi);
  const S aw = cabs(wr, wi);
  S yr = a[0], yi = 0, dr = 0, di = 0, mu = 0;
  for (int i = 1; i <= n; ++i) {
    const S tdr = dr * wr - di * wi + yr, tdi = dr * wi + di * wr + yi;
    dr = tdr;
    di = tdi;
    mu = aw * (mu + c5 * (std::abs(yr) + std::abs(yi)));
    const S tyr = yr * wr - yi * wi + a[i], tyi = yr * wi + yi * wr;
    yr = tyr;
    yi = tyi;
    mu += std::abs(yr) + std::abs(yi);
  }
  // P = z rev, D = n rev - w rev'
  e.pr = zr * yr - zi * yi;
  e.pi = zr * yi + zi * yr;
  e.dr = S(n) * yr - (wr * dr - wi * di);
  e.di = S(n) * yi - (wr * di + wi * dr);
  // / |w| = * |z|; + error of w = fl(1/z) (relative <= 2u) propagated through rev'
  e.pbound = (u * mu * safety + S(3) * u * aw * (std::abs(dr) + std::abs(di))) / aw;
  return e;
}

/// |p| <= bound, without squaring (|p|^2 may underflow for tiny scaled values).
template <class S>
inline bool at_rounding_level(const RootEval<S>& e) {
  const S ar = std::abs(e.pr), ai = std::abs(e.pi), b = e.pbound;
  if (ar > b || ai > b) return false;  // the common, cheap case
  if (b == S(0)) return ar == S(0) && ai == S(0);
  const S x = ar / b, y = ai / b;
  return x * x + y * y <= S(1);
}

}  // namespace detail

/// Reusable root-finding workspace: after construction (or reserve()) for degree n, solving
/// any polynomial of degree <= n performs no heap allocation.
template <class Scalar = double>
class RootSolver {
 public:
  using Coefficients = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Complex = std::complex<Scalar>;
  using ComplexVector = Eigen::Matrix<Complex, Eigen::Dynamic, 1>;
  using RealVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  explicit RootSolver(Eigen::Index degree = 4, const RootOptions& options = {})
      : opts_(options) {
    require<InvalidArgument>(options.max_iterations >= 1,
                             arg_context("RootSolver", "options"),
                             "max_iterations must be >= 1, got ", options.max_iterations);
    require<InvalidArgument>(degree >= 0 && degree <= kMaxDegree,
                             arg_context("RootSolver", "degree"), "must be in [0, ",
                             kMaxDegree, "], got ", degree);
    reserve(degree);
  }

  /// Grow the workspace to hold polynomials of nominal degree n (allocates only if needed).
  void reserve(Eigen::Index n) {
    if (n <= cap_) return;
    const auto m = static_cast<std::size_t>(n);
    a_.resize(m + 1);
    logs_.resize(m + 1);
    hull_.resize(m + 1);
    zr_.resize(m);
    zi_.resize(m);
    rad_.resize(m);
    ev_.resize(m);
    state_.resize(m);
    perm_.resize(m);
    cap_ = n;
  }

  /// Roots of the polynomial with ASCENDING coefficients; out and bound must have size
  /// ascending.size()-1. Returns the number of roots written (< size-1 only when
  /// strip_leading_zeros dropped leading zeros; the unused tail is set to NaN).
  Eigen::Index solve(const Eigen::Ref<const Coefficients>& ascending,
                     Eigen::Ref<ComplexVector> out, Eigen::Ref<RealVector> bound);

  /// Low-level form: coefficient i (ASCENDING) is coeffs[i*stride] (stride -1 with a pointer
  /// to the last element of a DESCENDING row reads it in place). out/bound: size-1 entries.
  /// where/name are used in error messages.
  Eigen::Index solve_strided(const Scalar* coeffs, Eigen::Index stride, Eigen::Index size,
                             Complex* out, Scalar* bound, const char* where = "RootSolver::solve",
                             const char* name = "ascending");

  /// Aberth sweeps used by the last solve (0 for degree <= 2).
  int iterations() const { return iterations_; }
  const RootOptions& options() const { return opts_; }
  /// Use the closed-form (Cardano/Ferrari) start for degree 3-4 (default true). Switching it
  /// off forces the generic Newton-polygon start (used by tests and benchmarks).
  void set_closed_form_start(bool on) { closed_form_start_ = on; }

 private:
  using Eval = detail::RootEval<Scalar>;
  static constexpr Scalar kEps = std::numeric_limits<Scalar>::epsilon();

  // Stable quadratic A z^2 + B z + C (A, C != 0): z-scaled by s = 2^e, e ~ log2 sqrt|C/A|,
  // so that the monic form has |constant| in [1/4, 4]; q = -(b + sign(b) sqrt(D))/2.
  static void quadratic(Scalar A, Scalar B, Scalar C, Scalar& r1, Scalar& i1, Scalar& r2,
                        Scalar& i2) {
    const int e = (std::ilogb(C) - std::ilogb(A)) / 2;
    const Scalar b = std::ldexp(B, e) / std::ldexp(A, 2 * e);  // y = z / 2^e: y^2 + b y + c
    const Scalar cc = C / std::ldexp(A, 2 * e);
    Scalar sq;  // sqrt(|b^2 - 4c|), computed without overflow
    bool real;
    if (std::abs(b) > Scalar(1)) {
      const Scalar d = Scalar(1) - Scalar(4) * (cc / b) / b;
      real = d >= 0;
      sq = std::abs(b) * std::sqrt(std::abs(d));
    } else {
      const Scalar d = b * b - Scalar(4) * cc;
      real = d >= 0;
      sq = std::sqrt(std::abs(d));
    }
    if (real) {
      const Scalar q = -(b + std::copysign(sq, b)) / 2;
      r1 = q;
      r2 = (q != Scalar(0)) ? cc / q : Scalar(0);
      i1 = i2 = 0;
    } else {
      r1 = r2 = -b / 2;
      i1 = sq / 2;
      i2 = -sq / 2;
    }
    r1 = std::ldexp(r1, e);
    r2 = std::ldexp(r2, e);
    i1 = std::ldexp(i1, e);
    i2 = std::ldexp(i2, e);
  }

  // Largest real root of the monic cubic t^3 + A t^2 + B t + C (Cardano / trigonometric form).
  static Scalar cubic_largest_real(Scalar A, Scalar B, Scalar C) {
    const Scalar a3 = A / 3;
    const Scalar P = B - A * a3;                          // depressed t = x - A/3
    const Scalar Q = C - a3 * B + Scalar(2) * a3 * a3 * a3;
    const Scalar h = Q / 2, p3 = P / 3;
    const Scalar D = h * h + p3 * p3 * p3;
    Scalar x;
    if (D > 0) {
      const Scalar uu = std::cbrt(-h - std::copysign(std::sqrt(D), h));  // no cancellation
      x = (uu != Scalar(0)) ? uu - p3 / uu : Scalar(0);
    } else {
      const Scalar r = std::sqrt(-p3);
      Scalar arg = (r > 0) ? -h / (r * r * r) : Scalar(0);
      arg = std::max(Scalar(-1), std::min(Scalar(1), arg));
      x = 2 * r * std::cos(std::acos(arg) / 3);
    }
    return x - a3;
  }

  // Closed-form start for degree 3/4 on the z-scaled monic polynomial (y = z / 2^e).
  bool closed_form_start(int m) {
    const Scalar ratio = std::abs(a_[0] / a_[m]);
    int e = 0;  // z = 2^e y balances |b_0| ~ 1 (only when far off: ldexp is not free)
    Scalar b[5];
    if (ratio >= Scalar(1e-24) && ratio <= Scalar(1e24)) {
      const Scalar inv = Scalar(1) / a_[m];
      for (int i = 0; i < m; ++i) b[i] = a_[i] * inv;
    } else {
      e = (std::ilogb(a_[0]) - std::ilogb(a_[m])) / m;
      for (int i = 0; i < m; ++i) b[i] = std::ldexp(a_[i], e * (i - m)) / a_[m];
    }
    // Closed forms lose everything when the root moduli are spread very widely (|b_i| huge
    // after balancing): leave those to the Newton-polygon start.
    for (int i = 0; i < m; ++i)
      if (!(std::abs(b[i]) <= Scalar(1e8))) return false;
    Scalar yr[4], yi[4];
    if (m == 3) {
      const Scalar x0 = cubic_largest_real(b[2], b[1], b[0]);
      // deflate: y^3 + b2 y^2 + b1 y + b0 = (y - x0)(y^2 + (b2 + x0) y + ...)
      const Scalar q1 = b[2] + x0;
      const Scalar q0 = (x0 != Scalar(0)) ? -b[0] / x0 : b[1] + x0 * q1;
      yr[0] = x0;
      yi[0] = 0;
      quadratic_start(q1, q0, yr[1], yi[1], yr[2], yi[2]);
    } else {
      // Ferrari: y = t - b3/4, t^4 + p t^2 + q t + r; resolvent m^3 + p m^2 + (p^2/4 - r) m - q^2/8
      const Scalar a4 = b[3] / 4;
      const Scalar p = b[2] - Scalar(6) * a4 * a4;
      const Scalar q = b[1] - Scalar(2) * b[2] * a4 + Scalar(8) * a4 * a4 * a4;
      const Scalar r = b[0] - b[1] * a4 + b[2] * a4 * a4 - Scalar(3) * a4 * a4 * a4 * a4;
      const Scalar mm = cubic_largest_real(p, p * p / 4 - r, -q * q / 8);
      if (mm > 0) {
        const Scalar s = std::sqrt(2 * mm);
        const Scalar h = p / 2 + mm, g = q / (2 * s);
        quadratic_start(s, h - g, yr[0], yi[0], yr[1], yi[1]);
        quadratic_start(-s, h + g, yr[2], yi[2], yr[3], yi[3]);
      } else {  // biquadratic t^4 + p t^2 + r: t^2 = roots of x^2 + p x + r
        Scalar xr[2], xi[2];
        quadratic_start(p, r, xr[0], xi[0], xr[1], xi[1]);
        for (int k = 0; k < 2; ++k) {
          const Complex sq = std::sqrt(Complex(xr[k], xi[k]));
          yr[2 * k] = sq.real();
          yi[2 * k] = sq.imag();
          yr[2 * k + 1] = -sq.real();
          yi[2 * k + 1] = -sq.imag();
        }
      }
      for (int k = 0; k < 4; ++k) yr[k] -= a4;
    }
    for (int k = 0; k < m; ++k) {
      zr_[k] = e ? std::ldexp(yr[k], e) : yr[k];
      zi_[k] = e ? std::ldexp(yi[k], e) : yi[k];
      if (!std::isfinite(zr_[k]) || !std::isfinite(zi_[k])) return false;
    }
    separate(m);
    return true;
  }

  // Monic y^2 + b y + c, start-quality (no scaling needed: inputs are O(1) after z-scaling).
  static void quadratic_start(Scalar b, Scalar c, Scalar& r1, Scalar& i1, Scalar& r2,
                              Scalar& i2) {
    const Scalar d = b * b - 4 * c;
    if (d >= 0) {
      const Scalar q = -(b + std::copysign(std::sqrt(d), b)) / 2;
      r1 = q;
      r2 = (q != Scalar(0)) ? c / q : Scalar(0);
      i1 = i2 = 0;
    } else {
      r1 = r2 = -b / 2;
      i1 = std::sqrt(-d) / 2;
      i2 = -i1;
    }
  }

  // Aberth needs pairwise distinct points: nudge exact/near coincidences apart.
  void separate(int m) {
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < i; ++j) {
        const Scalar d = std::max(std::abs(zr_[i] - zr_[j]), std::abs(zi_[i] - zi_[j]));
        const Scalar s = std::max(std::abs(zr_[i]), std::abs(zi_[i]));  // no squares: scale-safe
        if (d <= 16 * kEps * s) {
          const Scalar h = std::sqrt(kEps) * (s > 0 ? s : Scalar(1));
          zr_[i] += Scalar(0.6) * h;
          zi_[i] += Scalar(0.8) * h;
        }
      }
  }

  // Generic start: Bini (1996) Sec. 3 — upper convex hull of (i, log|a_i|); for a hull edge
  // (k1, k2), k2-k1 points on the circle of radius (|a_k1|/|a_k2|)^(1/(k2-k1)).
  void newton_polygon_start(int m) {
    constexpr Scalar kTwoPi = Scalar(6.283185307179586476925286766559);
    constexpr Scalar kSigma = Scalar(0.7);  // polzeros' rotation offset
    for (int i = 0; i <= m; ++i)
      logs_[i] = a_[i] != Scalar(0) ? std::log(std::abs(a_[i]))
                                    : -std::numeric_limits<Scalar>::infinity();
    int nh = 0;
    for (int i = 0; i <= m; ++i) {
      if (a_[i] == Scalar(0)) continue;
      while (nh >= 2) {
        const int k = hull_[nh - 2], j = hull_[nh - 1];
        // drop j if it is on or below the segment k -> i (upper hull)
        if ((logs_[j] - logs_[k]) * Scalar(i - k) <= (logs_[i] - logs_[k]) * Scalar(j - k))
          --nh;
        else
          break;
      }
      hull_[nh++] = i;
    }
    int idx = 0;
    for (int q = 0; q + 1 < nh; ++q) {
      const int k1 = hull_[q], k2 = hull_[q + 1], nz = k2 - k1;
      const Scalar r = std::exp((logs_[k1] - logs_[k2]) / Scalar(nz));
      for (int l = 0; l < nz; ++l) {
        const Scalar ang = kTwoPi * Scalar(l) / Scalar(nz) + kTwoPi * Scalar(k1) / Scalar(m) + kSigma;
        zr_[idx] = r * std::cos(ang);
        zi_[idx] = r * std::sin(ang);
        ++idx;
      }
    }
  }

  // Aberth correction for root i from its evaluation, Bini (1996) eq. (4):
  //   w = N / (1 - N S),  N = p/p',  S = sum_{j != i} 1/(z_i - z_j)
  // computed as w = 1 / (p'/p - S), finite also when p'(z_i) = 0.
  void aberth_step(int m, int i, const Eval& e, Scalar& wr, Scalar& wi) const {
    Scalar sr = 0, si = 0;
    for (int j = 0; j < m; ++j) {
      if (j == i) continue;
      const Scalar dx = zr_[i] - zr_[j], dy = zi_[i] - zi_[j];
      if (dx == Scalar(0) && dy == Scalar(0)) continue;
      Scalar rx, ry;
      detail::crecip(dx, dy, rx, ry);
      sr += rx;
      si += ry;
    }
    Scalar ipr, ipi;  // 1/p
    detail::crecip(e.pr, e.pi, ipr, ipi);
    const Scalar qr = e.dr * ipr - e.di * ipi - sr;  // p'/p - S
    const Scalar qi = e.dr * ipi + e.di * ipr - si;
    if (!std::isfinite(qr) || !std::isfinite(qi)) {
      // p'/p overflowed (|p| below ~1e-308 |p'|: z next to a root in the subnormal range): the
      // same correction in Bini's form w = N / (1 - N S), N = p/p', which stays finite
      Scalar idr, idi;  // 1/p'
      detail::crecip(e.dr, e.di, idr, idi);
      const Scalar nr = e.pr * idr - e.pi * idi, ni = e.pr * idi + e.pi * idr;
      Scalar rr, ri;  // 1/(1 - N S)
      detail::crecip(Scalar(1) - (nr * sr - ni * si), -(nr * si + ni * sr), rr, ri);
      wr = nr * rr - ni * ri;
      wi = nr * ri + ni * rr;
      return;
    }
    if (qr == Scalar(0) && qi == Scalar(0)) {
      wr = wi = 0;
      return;
    }
    detail::crecip(qr, qi, wr, wi);
  }

  // Gauss–Seidel Aberth sweeps; state_: 0 active, 1 converged with ev_ valid at z, 2 converged.
  bool aberth(int m, int max_it) {
    for (int i = 0; i < m; ++i) state_[i] = 0;
    int active = m;
    int it = 0;
    while (active > 0 && it < max_it) {
      ++it;
      for (int i = 0; i < m; ++i) {
        if (state_[i] != 0) continue;
        const Eval e = detail::root_eval(a_.data(), m, zr_[i], zi_[i]);
        if (detail::at_rounding_level(e)) {  // residual at rounding level
          ev_[i] = e;
          state_[i] = 1;
          --active;
          continue;
        }
        Scalar wr, wi;
        aberth_step(m, i, e, wr, wi);
        zr_[i] -= wr;
        zi_[i] -= wi;
        if (!std::isfinite(zr_[i]) || !std::isfinite(zi_[i])) return false;
        // Converged on the step size: a step of a few ulps, or a step no larger than the
        // rounding-limited accuracy pbound/|p'| (near the float grid limit |p| can exceed its
        // bound at every float, and the iterate oscillates between neighbours). A zero step —
        // 1/(p'/p - S) underflowed — is a stall, not convergence: the root stays active.
        // In the subnormal range the float grid is absolute (spacing denorm_min), coarser than
        // eps * |z|: a step of a few grid points is converged there (the root
        // -2.2e-313 of z^3 + z + 2.2e-313 never met the relative test).
        const Scalar aw = detail::cabs(wr, wi);
        const Scalar az = detail::cabs(zr_[i], zi_[i]);
        if ((wr != Scalar(0) || wi != Scalar(0)) &&
            (aw <= 4 * kEps * az || aw <= 4 * std::numeric_limits<Scalar>::denorm_min() ||
             (aw <= std::sqrt(kEps) * az && aw * detail::cabs(e.dr, e.di) <= 2 * e.pbound))) {
          state_[i] = 2;
          --active;
        }
      }
    }
    iterations_ = it;
    return active == 0;
  }

  // Polishing (optional) and the inclusion radii. A root whose residual already reached the
  // rounding level (state 1) cannot be improved in working precision: its evaluation is
  // noise. Roots that stopped on the step-size test (state 2) get one more Aberth step, kept
  // if it lowers |p|.
  void finish(int m) {
    for (int i = 0; i < m; ++i) {
      if (m > 2 && state_[i] == 1) continue;  // ev_[i] is valid at z_i
      Eval e = detail::root_eval(a_.data(), m, zr_[i], zi_[i]);
      if (m > 2 && opts_.polish && !detail::at_rounding_level(e)) {
        Scalar wr, wi;
        aberth_step(m, i, e, wr, wi);
        const Scalar nr = zr_[i] - wr, ni = zi_[i] - wi;
        if (std::isfinite(nr) && std::isfinite(ni)) {
          const Eval e2 = detail::root_eval(a_.data(), m, nr, ni);
          if (detail::cabs(e2.pr, e2.pi) <= detail::cabs(e.pr, e.pi)) {
            zr_[i] = nr;
            zi_[i] = ni;
            e = e2;
          }
        }
      }
      ev_[i] = e;
    }
    for (int i = 0; i < m; ++i) {
      const Eval& e = ev_[i];
      const Scalar dabs = detail::cabs(e.dr, e.di);
      const Scalar pabs = detail::cabs(e.pr, e.pi) + e.pbound;  // >= |p(z)| (representation)
      rad_[i] = (dabs > Scalar(0)) ? Scalar(m) * pabs / dabs
                                   : std::numeric_limits<Scalar>::infinity();
      // Cluster bound: |p(z)| = |a_m| prod |z - z_j| >= |a_m| min_j |z - z_j|^m, so a root lies
      // within (|p(z)| / |a_m|)^(1/m). Newton's radius blows up at a multiple root (p' -> 0,
      // inf when p'(z) = 0 exactly); this one stays ~ (eps)^(1/m) ((z+1)^4 had
      // radii 27 and inf). For |z| > 1 the evaluation holds p(z) / z^(m-1). In logs: no overflow.
      if (m > 1 && pabs < std::numeric_limits<Scalar>::infinity()) {
        Scalar cl = 0;
        if (pabs > Scalar(0)) {
          const Scalar az = detail::cabs(zr_[i], zi_[i]);
          Scalar lg = std::log(pabs) - std::log(std::abs(a_[m]));
          if (az > Scalar(1)) lg += Scalar(m - 1) * std::log(az);
          cl = std::exp(lg / Scalar(m)) * (Scalar(1) + Scalar(4 * m) * kEps);
        }
        rad_[i] = std::min(rad_[i], cl);
      }
      if (m == 1) rad_[i] = std::max(rad_[i], kEps * std::abs(zr_[i]));
      // the float grid's absolute spacing: a subnormal root is not exact because its residual
      // underflowed to 0
      rad_[i] = std::max(rad_[i], std::numeric_limits<Scalar>::denorm_min());
    }
  }

  // Real coefficients: make conjugate pairs exact and near-real roots real.
  void pair_conjugates(int m) {
    for (int i = 0; i < m; ++i) perm_[i] = i;
    std::sort(perm_.begin(), perm_.begin() + m,
              [this](int x, int y) { return std::abs(zi_[x]) > std::abs(zi_[y]); });
    for (int i = 0; i < m; ++i) state_[i] = 0;  // reuse: 0 unassigned, 1 done
    for (int k = 0; k < m; ++k) {
      const int i = perm_[k];
      if (state_[i]) continue;
      if (std::abs(zi_[i]) <= rad_[i]) continue;  // disc meets the axis: may be real
      int best = -1;
      Scalar bd = std::numeric_limits<Scalar>::infinity();
      for (int j = 0; j < m; ++j) {
        if (j == i || state_[j]) continue;
        const Scalar dx = zr_[j] - zr_[i], dy = zi_[j] + zi_[i];
        const Scalar d = dx * dx + dy * dy;
        if (d < bd) {
          bd = d;
          best = j;
        }
      }
      if (best < 0) break;
      const int j = best;
      const Scalar re = (zr_[i] + zr_[j]) / 2;
      const Scalar im = (std::abs(zi_[i]) + std::abs(zi_[j])) / 2;
      const Scalar moved = std::max(detail::cabs(zr_[i] - re, std::abs(zi_[i]) - im),
                                    detail::cabs(zr_[j] - re, std::abs(zi_[j]) - im));
      const Scalar r = std::max(rad_[i], rad_[j]) + moved;
      zr_[i] = zr_[j] = re;
      zi_[i] = im;
      zi_[j] = -im;
      rad_[i] = rad_[j] = r;
      state_[i] = state_[j] = 1;
    }
    for (int i = 0; i < m; ++i) {
      if (state_[i]) continue;
      rad_[i] += std::abs(zi_[i]);
      zi_[i] = 0;
    }
  }

  // Documented order: Re descending, |Im| ascending, then Im descending (+ before -).
  template <class OutPtr>
  void sort_output(int count, OutPtr out, Scalar* bound) {
    for (int i = 0; i < count; ++i) perm_[i] = i;
    std::sort(perm_.begin(), perm_.begin() + count, [this](int x, int y) {
      return walker::detail::root_order_less(zr_[x], zi_[x], zr_[y], zi_[y]);
    });
    for (int k = 0; k < count; ++k) {
      const int i = perm_[k];
      out[k] = Complex(zr_[i] + Scalar(0), zi_[i] + Scalar(0));  // + 0: no negative zeros
      bound[k] = rad_[i];
    }
  }

  RootOptions opts_;
  Eigen::Index cap_ = -1;
  bool closed_form_start_ = true;
  int iterations_ = 0;
  std::vector<Scalar> a_, logs_, zr_, zi_, rad_;
  std::vector<int> hull_, perm_;
  std::vector<Eval> ev_;
  std::vector<unsigned char> state_;
};

template <class Scalar>
Eigen::Index RootSolver<Scalar>::solve(const Eigen::Ref<const Coefficients>& ascending,
                                      Eigen::Ref<ComplexVector> out,
                                      Eigen::Ref<RealVector> bound) {
  if (ascending.size() < 1)
    fail<DimensionError>(arg_context("RootSolver::solve", "ascending"), "is empty");
  if (out.size() != ascending.size() - 1)
    fail<DimensionError>(arg_context("RootSolver::solve", "out"), "has size ", out.size(),
                         ", expected ", ascending.size() - 1);
  if (bound.size() != ascending.size() - 1)
    fail<DimensionError>(arg_context("RootSolver::solve", "bound"), "has size ",
                         bound.size(), ", expected ", ascending.size() - 1);
  return solve_strided(ascending.data(), 1, ascending.size(), out.data(), bound.data());
}

template <class Scalar>
Eigen::Index RootSolver<Scalar>::solve_strided(const Scalar* coeffs, Eigen::Index stride,
                                              Eigen::Index size, Complex* out, Scalar* bound,
                                              const char* where, const char* name) {
  // (checks as `if (!ok) fail(...)`: no message is built — no allocation — on success)
  if (size < 1) fail<DimensionError>(arg_context(where, name), "is empty");
  if (size - 1 > kMaxDegree)
    fail<InvalidArgument>(arg_context(where, name), "degree ", size - 1,
                          " exceeds kMaxDegree = ", kMaxDegree);
  const Eigen::Index n = size - 1;
  auto c = [&](Eigen::Index i) { return coeffs[i * stride]; };
  for (Eigen::Index i = 0; i <= n; ++i)
    if (!std::isfinite(c(i)))
      fail<InvalidArgument>(arg_context(where, name), "coefficient ", i,
                            " (ascending order) is not finite (NaN or Inf)");
  Eigen::Index hi = n;
  while (hi >= 0 && c(hi) == Scalar(0)) --hi;
  if (hi < 0)
    fail<InvalidArgument>(arg_context(where, name), "is the zero polynomial: it has no roots");
  if (hi != n && !opts_.strip_leading_zeros)
    fail<InvalidArgument>(arg_context(where, name),
                          "leading coefficient is zero (pass strip_leading_zeros to drop it)");
  if (hi < 1)
    fail<InvalidArgument>(arg_context(where, name), "is a nonzero constant (degree 0",
                          hi < n ? " after stripping leading zeros" : "",
                          "): it has no roots");
  reserve(n);
  Eigen::Index lo = 0;
  while (c(lo) == Scalar(0)) ++lo;  // c(hi) != 0 stops it
  const int m = static_cast<int>(hi - lo);
  const int t = static_cast<int>(lo);

  // Scale by a power of two (exact) when the coefficients are far from 1, centring their
  // exponent range on 0 (no overflow in Horner for |z| <= 1, least underflow). Moderate
  // coefficients are used as they are.
  Scalar amax = 0, amin = std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i <= m; ++i) {
    const Scalar v = std::abs(c(lo + i));
    amax = std::max(amax, v);
    if (v != Scalar(0)) amin = std::min(amin, v);
  }
  const Scalar big = Scalar(1) / std::sqrt(std::sqrt(std::numeric_limits<Scalar>::epsilon() *
                                                     std::numeric_limits<Scalar>::min()));
  if (amax <= big && amin >= Scalar(1) / big) {
    for (int i = 0; i <= m; ++i) a_[i] = c(lo + i);
  } else {  // centre the exponent range on 0
    const int shift = -(std::ilogb(amax) + std::ilogb(amin)) / 2;
    for (int i = 0; i <= m; ++i) a_[i] = std::ldexp(c(lo + i), shift);
  }

  iterations_ = 0;
  if (m == 1) {
    zr_[0] = -a_[0] / a_[1];
    zi_[0] = 0;
  } else if (m == 2) {
    quadratic(a_[2], a_[1], a_[0], zr_[0], zi_[0], zr_[1], zi_[1]);
  } else if (m >= 3) {  // m == 0 (only zero roots, already stored): nothing to solve
    bool ok = false;
    if (m <= 4 && closed_form_start_) {
      ok = closed_form_start(m) && aberth(m, std::min(opts_.max_iterations, 25));
    }
    if (!ok) {
      newton_polygon_start(m);
      const int used = iterations_;
      ok = aberth(m, opts_.max_iterations);
      iterations_ += used;
      if (!ok)
        fail<NumericalError>(where, ": Aberth iteration did not converge in ",
                             opts_.max_iterations, " iterations (degree ", m, ")");
    }
  }
  finish(m);
  pair_conjugates(m);
  for (int i = 0; i < m; ++i)  // a root beyond the double range (e.g. 1e-170 z - 1e139)
    if (!std::isfinite(zr_[i]) || !std::isfinite(zi_[i]))
      fail<NumericalError>(where, ": a root of '", name,
                           "' overflows the floating-point range (|z| > ",
                           std::numeric_limits<Scalar>::max(), "); rescale the variable");
  // exact zero roots from trailing zeros
  for (int i = 0; i < t; ++i) {
    zr_[m + i] = 0;
    zi_[m + i] = 0;
    rad_[m + i] = 0;
  }
  const int count = m + t;
  sort_output(count, out, bound);
  for (Eigen::Index i = count; i < n; ++i) {
    out[i] = Complex(std::numeric_limits<Scalar>::quiet_NaN(),
                     std::numeric_limits<Scalar>::quiet_NaN());
    bound[i] = std::numeric_limits<Scalar>::quiet_NaN();
  }
  return count;
}

/// All roots of p (ASCENDING coefficients) in the documented order, with inclusion radii.
/// Throws InvalidArgument for the zero/constant polynomial or a zero leading coefficient
/// (unless options.strip_leading_zeros), NumericalError if Aberth does not converge or a root
/// overflows the floating-point range.
template <class Scalar>
Roots<Scalar> roots(const Polynomial<Scalar>& p, const RootOptions& options = {}) {
  RootSolver<Scalar> solver(p.degree(), options);
  const Eigen::Index n = p.degree();
  Roots<Scalar> r;
  r.values.resize(n);
  r.error_bound.resize(n);
  const Eigen::Index count = solver.solve_strided(p.coefficients().data(), 1, n + 1,
                                                  r.values.data(), r.error_bound.data(),
                                                  "roots", "p");
  r.values.conservativeResize(count);
  r.error_bound.conservativeResize(count);
  r.iterations = solver.iterations();
  return r;
}

WALKER_INSTANCE(poly_roots, class RootSolver<double>)
WALKER_INSTANCE(poly_roots, Roots<double> roots<double>(const Polynomial<double>&, const RootOptions&))

}  // namespace walker::poly
