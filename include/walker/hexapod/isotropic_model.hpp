// walker/hexapod/isotropic_model.hpp — the isotropic-leg model of hexapod.md §5 (the paper's
// (3.1)–(3.7)): body inertia A, N ≥ 3 non-collinear feet, identical isotropic legs.
//
// The 6 + 3N degrees of freedom split exactly (§5.1, §5.2) into
//   * six 2-DOF normal-mode systems, one per generalized eigenpair A r = M_n L r of the body
//     inertia A and the foot-point "unit-mass inertia" L = Σ L_i'L_i, with the quartic (3.6);
//   * 3N − 6 copies of the redistribution pair (m+m0) z² + (β+β0) z + (1+k)c + γ (5.1).
// So the 6N + 12 characteristic roots come from six quartics and one quadratic — no
// (6N+12)-dimensional eigenproblem. to_small_motion_model() gives the same system as a generic
// SmallMotionModel (for cross-checks against the full quadratic eigenvalue problem).
//
// Speed: roots() solves each quartic by an allocation-free Bairstow iteration seeded by the
// rigid-leg quadratic (3.5), accepted per root at backward error <= 16 eps (else the generic
// walker::poly::RootSolver): ~1 µs for N = 6 against ~150 µs for the 48-root QEP
// (benchmarks/bench_hexapod.cpp).
//
// Root order (roots()): as walker::poly — real part DESCENDING, ties |imag| ascending,
// conjugate pairs adjacent with the positive imaginary part first; the 3N − 6 copies of a
// complex redistribution pair appear as (z, z̄, z, z̄, ...), as in linalg::quadratic_eigen.
#pragma once

#include <walker/detail/root_order.hpp>
#include <walker/error.hpp>
#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/poly/hurwitz.hpp>
#include <walker/poly/polynomial.hpp>
#include <walker/poly/roots.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

namespace walker::hexapod {

namespace detail {
/// L_i = [E, −[r]×] of (1.1): L_i q = R + φ × r.
inline Eigen::Matrix<double, 3, 6> isotropic_foot_L(const Eigen::Vector3d& r) {
  Eigen::Matrix<double, 3, 6> Li;
  Li.leftCols<3>().setIdentity();
  Li.rightCols<3>() << 0, r.z(), -r.y(),  //
      -r.z(), 0, r.x(),                   //
      r.y(), -r.x(), 0;                   // −[r]×
  return Li;
}

/// Root order of walker::poly: Re descending, ties |Im| ascending, +Im first.
using walker::detail::root_order_less;

/// Roots of the monic y² + b y + c without cancellation (|b|, |c| moderate: no scaling);
/// complex roots as an exact conjugate pair (+imag first).
inline void monic_quadratic(double b, double c, std::complex<double>& z1,
                            std::complex<double>& z2) {
  const double d = b * b - 4 * c;
  if (d >= 0) {
    const double q = -(b + std::copysign(std::sqrt(d), b)) / 2;
    z1 = q;
    z2 = q != 0 ? c / q : 0.0;
  } else {
    const double im = std::sqrt(-d) / 2;
    z1 = {-b / 2, im};
    z2 = {-b / 2, -im};
  }
}

/// Stable roots of A z² + B z + C (A, C ≠ 0, finite), z-scaled by a power of two so that the
/// discriminant cannot overflow; complex roots are returned as an exact conjugate pair.
inline void stable_quadratic(double A, double B, double C, std::complex<double>& z1,
                             std::complex<double>& z2) {
  const int e = (std::ilogb(C) - std::ilogb(A)) / 2;  // y = z / 2^e: y² + b y + c
  const double a = std::ldexp(A, 2 * e);
  monic_quadratic(std::ldexp(B, e) / a, C / a, z1, z2);
  z1 = {std::ldexp(z1.real(), e), std::ldexp(z1.imag(), e)};
  z2 = {std::ldexp(z2.real(), e), std::ldexp(z2.imag(), e)};
}

/// p(y) and p'(y) of the monic quartic y⁴ + c3 y³ + c2 y² + c1 y + c0 (c ascending, c[4] = 1),
/// and s = Σ|c_i||y|^i (the scale of the normwise backward error |p(y)|/s). |y| = O(1) here
/// (z-scaled), so moduli are taken as sqrt(norm) (no hypot).
inline void monic_quartic_eval(const double* c, std::complex<double> y, std::complex<double>& p,
                               std::complex<double>& dp, double& s) {
  const double ay = std::sqrt(std::norm(y));
  const double yr = y.real(), yi = y.imag();
  double pr = 1, pi = 0, dr = 0, di = 0;
  s = 1.0;
  for (int i = 3; i >= 0; --i) {
    const double tdr = dr * yr - di * yi + pr, tdi = dr * yi + di * yr + pi;
    dr = tdr;
    di = tdi;
    const double tpr = pr * yr - pi * yi + c[i], tpi = pr * yi + pi * yr;
    pr = tpr;
    pi = tpi;
    s = s * ay + std::abs(c[i]);
  }
  p = {pr, pi};
  dp = {dr, di};
}

/// Fast path for the four roots of one quartic (3.6), a = ascending coefficients, (u0, v0) the
/// rigid-leg quadratic (3.5) z² + u0 z + v0 as the starting quadratic factor:
///   Bairstow's Newton iteration for a quadratic factor of the (power-of-two z-scaled, monic)
///   quartic [Bairstow 1914; e.g. Stoer & Bulirsch, Introduction to Numerical Analysis §5.7],
///   both factors' roots by the stable quadratic formula, one Newton step per root on the
///   quartic itself (kept if it lowers |p|), exact conjugate pairs.
/// Accepted only if every root has normwise backward error |p(y)|/Σ|c_i||y|^i <= 16 eps;
/// returns false otherwise (no convergence in 50 steps, a singular step, non-finite values) —
/// the caller then uses walker::poly::RootSolver. No allocation.
inline bool isotropic_quartic_roots_fast(const Eigen::Matrix<double, 5, 1>& a, double u0,
                                         double v0, std::complex<double>* out) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  if (!(a[0] > 0 && a[4] > 0)) return false;
  const int e = (std::ilogb(a[0]) - std::ilogb(a[4])) / 4;  // z = 2^e y: |c0| ~ 1
  if (e < -200 || e > 200) return false;  // keep the power-of-two factors exact and finite
  const double t = std::ldexp(1.0, e), ti = 1 / t;  // exact powers of two
  double c[5];
  c[4] = 1.0;
  c[3] = a[3] / a[4] * ti;
  c[2] = a[2] / a[4] * (ti * ti);
  c[1] = a[1] / a[4] * (ti * ti * ti);
  c[0] = a[0] / a[4] * (ti * ti * ti * ti);
  double u = u0 * ti, v = v0 * (ti * ti);
  double b[5];
  auto divide = [&]() {  // y⁴ + ... = (y² + u y + v)(y² + b3 y + b2) + b1 (y + u) + b0
    b[4] = 1.0;
    b[3] = c[3] - u;
    b[2] = c[2] - u * b[3] - v;
    b[1] = c[1] - u * b[2] - v * b[3];
    b[0] = c[0] - u * b[1] - v * b[2];
  };
  bool converged = false;
  double prev = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 50 && !converged; ++it) {
    divide();
    // ∂b_k/∂u = −d_{k+1}, ∂b_k/∂v = −d_{k+2}, d the same recursion applied to b
    const double d3 = b[3] - u, d2 = b[2] - u * d3 - v, d1 = b[1] - u * d2 - v * d3;
    const double det = d2 * d2 - d1 * d3;
    if (!(det != 0) || !std::isfinite(det)) return false;
    const double du = (b[1] * d2 - b[0] * d3) / det, dv = (b[0] * d2 - b[1] * d1) / det;
    if (!std::isfinite(du) || !std::isfinite(dv)) return false;
    u += du;
    v += dv;
    // relative step; converged at rounding level, or when it stagnates once already small
    const double step = std::abs(du) / (std::abs(u) + std::sqrt(std::abs(v))) +
                        std::abs(dv) / std::abs(v);
    converged = step <= 8 * eps || (step < 1e-8 && step > prev / 2) || (b[1] == 0 && b[0] == 0);
    prev = step;
  }
  if (!converged || v == 0) return false;
  divide();
  if (b[2] == 0) return false;
  std::complex<double> y[4];
  monic_quadratic(u, v, y[0], y[1]);
  monic_quadratic(b[3], b[2], y[2], y[3]);
  for (int j = 0; j < 4; ++j) {
    if (y[j].imag() < 0) continue;  // the conjugate follows its +imag partner below
    std::complex<double> p, dp;
    double sc;
    monic_quartic_eval(c, y[j], p, dp, sc);
    const double dn = std::norm(dp);
    if (dn > 0) {  // one Newton step, kept if it lowers the residual
      std::complex<double> yn = y[j] - p * std::conj(dp) / dn;
      if (y[j].imag() == 0) yn.imag(0);
      std::complex<double> pn, dpn;
      double scn;
      monic_quartic_eval(c, yn, pn, dpn, scn);
      if (std::norm(pn) < std::norm(p)) {
        y[j] = yn;
        p = pn;
        sc = scn;
      }
    }
    if (!(std::norm(p) <= (16 * eps * sc) * (16 * eps * sc))) return false;
    if (y[j].imag() > 0) {
      // monic_quadratic puts a pair at (0,1) or (2,3), +imag first
      if (j == 3 || y[j + 1].imag() >= 0) return false;
      y[j + 1] = std::conj(y[j]);
      ++j;
    }
  }
  for (int j = 0; j < 4; ++j) {
    out[j] = {y[j].real() * t + 0.0, y[j].imag() * t + 0.0};
    if (!std::isfinite(out[j].real()) || !std::isfinite(out[j].imag())) return false;
  }
  return true;
}

/// A real root or the +imag member of a conjugate pair, with its multiplicity.
struct RootLeader {
  std::complex<double> z;
  Eigen::Index count;
};

/// Write the leaders' roots in walker::poly's order: real part descending, ties |imag|
/// ascending; a pair as (z, z̄) — repeated pairs as (z, z̄, z, z̄, ...). Insertion sort: n <= 26.
inline void emit_sorted(RootLeader* l, int n, std::complex<double>* out) {
  for (int i = 1; i < n; ++i) {
    const RootLeader x = l[i];
    int j = i - 1;
    while (j >= 0 && root_order_less(x.z, l[j].z)) {
      l[j + 1] = l[j];
      --j;
    }
    l[j + 1] = x;
  }
  for (int i = 0; i < n; ++i)
    for (Eigen::Index c = 0; c < l[i].count; ++c) {
      *out++ = l[i].z;
      if (l[i].z.imag() > 0) *out++ = std::conj(l[i].z);
    }
}
}  // namespace detail

/// Isotropic-leg hexapod model (3.1): A_i^* = 0, A_i = mE, A_i^0 = m0 E, C_i = cE, B_i = βE,
/// B_i^0 = β0 E, G_i = γE for every stance leg. Validated once at construction.
template <class Lazy = void>
class BasicIsotropicModel {
  // Eigen's 6×6 and 6×1 matrices, spelled through Lazy (the same types): the member bodies
  // are analysed where the class is instantiated, not in every file that includes this header.
  using Matrix6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>;
  using Vector6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 1>, Lazy>;

 public:
  /// Simultaneous diagonalisation of §5.2: R'LR = E, R'AR = diag(Mn), Mn ascending.
  struct NormalModes {
    Matrix6 R;   ///< columns r_n (A r_n = M_n L r_n), L-orthonormal
    Vector6 Mn;  ///< modal masses M_n, ascending
    Matrix6 L;   ///< L = Σ L_i'L_i
  };

  /// A: 6×6 body inertia with fixed feet (symmetric to `symmetry_tol` relative, positive
  /// definite; stored symmetrised); feet: N ≥ 3 foot positions r_i (body frame), not all on
  /// one line (so that L = Σ L_i'L_i is positive definite); leg: validated by leg.validate().
  BasicIsotropicModel(const Matrix6& A, std::vector<Eigen::Vector3d> feet,
                      const IsotropicLeg& leg, double symmetry_tol = 1e-10);

  const Eigen::Matrix<double, 6, 6>& A() const { return A_; }
  const std::vector<Eigen::Vector3d>& feet() const { return feet_; }
  const IsotropicLeg& leg() const { return leg_; }
  /// Number of stance legs N.
  Eigen::Index num_legs() const { return static_cast<Eigen::Index>(feet_.size()); }
  /// Degrees of freedom 6 + 3N.
  Eigen::Index dimension() const { return 6 + 3 * num_legs(); }
  /// Number of characteristic roots 6N + 12.
  Eigen::Index num_roots() const { return 2 * dimension(); }
  /// L_i = [E, −[r_i]×] (1.1).
  Eigen::Matrix<double, 3, 6> L(Eigen::Index i) const {
    require<InvalidArgument>(i >= 0 && i < num_legs(), arg_context("IsotropicModel::L", "i"),
                             "leg index ", i, " out of range [0, ", num_legs(), ")");
    return detail::isotropic_foot_L(feet_[static_cast<std::size_t>(i)]);
  }
  /// The normal modes of §5.2 (computed at construction).
  const NormalModes& normal_modes() const { return modes_; }

  /// The same system as a generic SmallMotionModel, legs by (3.1).
  SmallMotionModel to_small_motion_model() const;

  /// The six quartics (3.6) (corrected a2), mode n = 0..5 in the order of normal_modes().Mn.
  std::vector<poly::Polynomial<double>> quartics(double k) const;
  /// The six quartics split as p0 + k p1 (for gain-interval analysis).
  std::vector<AffineQuartic> quartics_affine() const;
  /// The six quartics with the a2 printed in the paper (without ββ0: the misprint of §11.12).
  std::vector<poly::Polynomial<double>> printed_quartics(double k) const;
  /// The redistribution pair (5.1) (it occurs 3N − 6 times).
  poly::Polynomial<double> redistribution_quadratic(double k) const {
    return hexapod::redistribution_quadratic(leg_, k);
  }
  /// The six rigid-leg quadratics (3.5).
  std::vector<poly::Polynomial<double>> rigid_leg_quadratics(double k) const;

  /// All 6N + 12 characteristic roots: the roots of the six quartics (3.6) and 3N − 6 copies
  /// of the redistribution pair (5.1), in walker::poly's order.
  Eigen::VectorXcd roots(double k) const;
  /// As roots(k), into `out` (size 6N + 12). Each quartic goes through an allocation-free
  /// Bairstow fast path seeded by the rigid-leg quadratic (3.5), accepted only at backward
  /// error <= 16 eps per root (detail::isotropic_quartic_roots_fast), else through
  /// walker::poly::RootSolver; the pair (5.1) by the stable quadratic formula.
  void roots(double k, Eigen::Ref<Eigen::VectorXcd> out) const;

  /// Hurwitz test of each mode's quartic (3.6) (exact Routh–Sturm count, walker::poly).
  std::array<bool, 6> mode_hurwitz(double k) const;
  /// Asymptotic stability: every quartic and the redistribution pair Hurwitz.
  bool is_stable(double k) const;
  /// Exact stability degree δ = −max Re z over all 6N + 12 roots (> 0 iff stable; +0.0, never
  /// −0.0, when the dominant root is exactly on the axis, e.g. k = −1 − γ/c exactly).
  double stability_degree(double k) const { return 0.0 - roots(k)[0].real(); }
  /// (3.7): the k → ∞ leading term min_n δ_n = (cβ0 + γβ)/(2 k c max M_n); k > 0. Valid only
  /// when the slow pairs are oscillatory (hexapod.md §5.4).
  double stability_degree_asymptote(double k) const {
    return hexapod::stability_degree_asymptote(leg_, modes_.Mn.maxCoeff(), k);
  }
  /// The section-4 closed-form estimates (§5.5) for this leg with reduced mass M at gain k.
  Section4Estimates section4_estimates(double k, double M) const {
    return hexapod::section4_estimates(leg_, M, k);
  }

 private:
  Matrix6 A_;
  std::vector<Eigen::Vector3d> feet_;
  IsotropicLeg leg_;
  NormalModes modes_;
};

/// The isotropic-leg model (the class template is instantiated only on use, see
/// walker/instance.hpp).
using IsotropicModel = BasicIsotropicModel<>;

template <class Lazy>
BasicIsotropicModel<Lazy>::BasicIsotropicModel(const Matrix6& A,
                                               std::vector<Eigen::Vector3d> feet,
                                               const IsotropicLeg& leg, double symmetry_tol)
    : feet_(std::move(feet)), leg_(leg) {
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  using Matrix3X = walker::detail::lazy_t<Eigen::Matrix<double, 3, Eigen::Dynamic>, Lazy>;
  using Matrix36 = walker::detail::lazy_t<Eigen::Matrix<double, 3, 6>, Lazy>;
  constexpr const char* where = "IsotropicModel";
  leg_.validate(where);
  require_finite(A, where, "A");
  require(std::isfinite(symmetry_tol) && symmetry_tol >= 0,
          arg_context(where, "symmetry_tol"), "must be finite and >= 0, got ", symmetry_tol);
  const double asym = (A - A.transpose()).norm(), an = A.norm();
  require(asym <= symmetry_tol * an, arg_context(where, "A"),
          "is not symmetric: ||A - A'|| = ", asym, " > ", symmetry_tol, " * ||A|| = ",
          symmetry_tol * an);
  A_ = (A + A.transpose()) / 2;
  Eigen::LLT<Matrix6> llt_a(A_);
  require(llt_a.info() == Eigen::Success && an > 0, arg_context(where, "A"),
          "is not positive definite (Cholesky failed)");

  const auto N = static_cast<Eigen::Index>(feet_.size());
  require<DimensionError>(N >= 3, arg_context(where, "feet"),
                          "needs at least 3 feet, got ", N);
  Vector3 centroid = Vector3::Zero();
  for (Eigen::Index i = 0; i < N; ++i) {
    const auto& r = feet_[static_cast<std::size_t>(i)];
    for (int j = 0; j < 3; ++j)
      require(std::isfinite(r[j]), arg_context(where, "feet"), "foot ", i, " coordinate ", j,
              " is not finite (", r[j], ")");
    centroid += r;
  }
  centroid /= static_cast<double>(N);
  // L = Σ L_i'L_i is singular iff the feet lie on one line (a rotation about that line moves
  // no foot): rank of the centred foot cloud, scale-free (singular values are accurate to
  // ~eps σ1 absolute, so σ2 <= 1e-8 σ1 is numerically collinear; L then has cond >~ 1e16).
  Matrix3X P(3, N);
  for (Eigen::Index i = 0; i < N; ++i)
    P.col(i) = feet_[static_cast<std::size_t>(i)] - centroid;
  const Vector3 sv = Eigen::JacobiSVD<Matrix3X>(P).singularValues();
  require(sv[0] > 0 && sv[1] > 1e-8 * sv[0], arg_context(where, "feet"), "the ", N,
          " feet are collinear (or coincident): L = sum L_i'L_i is singular (singular values "
          "of the centred foot positions ", sv[0], ", ", sv[1], ", ", sv[2], ")");

  // §5.2: generalized symmetric eigenproblem A r = M_n L r (Cholesky of L, then L^-1 A L^-T).
  Matrix6 L = Matrix6::Zero();
  for (const auto& r : feet_) {
    const Matrix36 Li = detail::isotropic_foot_L(r);
    L.noalias() += Li.transpose() * Li;
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6> ges(
      A_, L, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  require<NumericalError>(ges.info() == Eigen::Success, where,
                          ": the generalized eigenproblem A r = M_n L r failed");
  modes_.L = L;
  modes_.Mn = ges.eigenvalues();
  modes_.R = ges.eigenvectors();
  for (int n = 0; n < 6; ++n) {  // deterministic sign: largest |entry| of each column > 0
    Eigen::Index imax = 0;
    modes_.R.col(n).cwiseAbs().maxCoeff(&imax);
    if (modes_.R(imax, n) < 0) modes_.R.col(n) *= -1;
    require<NumericalError>(std::isfinite(modes_.Mn[n]) && modes_.Mn[n] > 0, where,
                            ": modal mass ", n, " is not positive (", modes_.Mn[n], ")");
  }
}

template <class Lazy>
SmallMotionModel BasicIsotropicModel<Lazy>::to_small_motion_model() const {
  std::vector<Leg> legs;
  legs.reserve(feet_.size());
  using Matrix3 = walker::detail::lazy_t<Eigen::Matrix3d, Lazy>;
  const Matrix3 E = Matrix3::Identity();
  for (const auto& r : feet_) {
    Leg g;
    g.r = r;
    g.has_L = false;
    g.L = detail::isotropic_foot_L(r);  // unused (has_L = false); equal to what r gives
    g.A = leg_.m * E;
    g.A0 = leg_.m0 * E;
    g.A_star.setZero();
    g.B = leg_.beta * E;
    g.B0 = leg_.beta0 * E;
    g.C = leg_.c * E;
    g.G = leg_.gamma * E;
    legs.push_back(g);
  }
  return SmallMotionModel(A_, std::move(legs));
}

template <class Lazy>
std::vector<poly::Polynomial<double>> BasicIsotropicModel<Lazy>::quartics(double k) const {
  std::vector<poly::Polynomial<double>> q;
  q.reserve(6);
  for (int n = 0; n < 6; ++n) q.push_back(isotropic_quartic(leg_, modes_.Mn[n], k));
  return q;
}

template <class Lazy>
std::vector<AffineQuartic> BasicIsotropicModel<Lazy>::quartics_affine() const {
  std::vector<AffineQuartic> q;
  q.reserve(6);
  for (int n = 0; n < 6; ++n) q.push_back(isotropic_quartic_affine(leg_, modes_.Mn[n]));
  return q;
}

template <class Lazy>
std::vector<poly::Polynomial<double>> BasicIsotropicModel<Lazy>::printed_quartics(
    double k) const {
  std::vector<poly::Polynomial<double>> q;
  q.reserve(6);
  for (int n = 0; n < 6; ++n) q.push_back(printed_quartic(leg_, modes_.Mn[n], k));
  return q;
}

template <class Lazy>
std::vector<poly::Polynomial<double>> BasicIsotropicModel<Lazy>::rigid_leg_quadratics(
    double k) const {
  std::vector<poly::Polynomial<double>> q;
  q.reserve(6);
  for (int n = 0; n < 6; ++n) q.push_back(rigid_leg_quadratic(leg_, modes_.Mn[n], k));
  return q;
}

template <class Lazy>
Eigen::VectorXcd BasicIsotropicModel<Lazy>::roots(double k) const {
  Eigen::VectorXcd out(num_roots());
  roots(k, out);
  return out;
}

template <class Lazy>
void BasicIsotropicModel<Lazy>::roots(double k, Eigen::Ref<Eigen::VectorXcd> out) const {
  constexpr const char* where = "IsotropicModel::roots";
  if (!std::isfinite(k))
    fail<InvalidArgument>(arg_context(where, "k"), "is not finite (", k, ")");
  if (out.size() != num_roots())
    fail<DimensionError>(arg_context(where, "out"), "has size ", out.size(),
                         ", expected 6N + 12 = ", num_roots());
  detail::RootLeader lead[26];
  int nl = 0;
  std::complex<double> r4[4];
  for (int n = 0; n < 6; ++n) {  // (3.6)
    const double Mn = modes_.Mn[n];
    const Eigen::Matrix<double, 5, 1> a = detail::quartic_coefficients(leg_, Mn, k);
    const double mr = (1 + k) * Mn + leg_.m0;  // rigid-leg start (3.5)
    if (!(mr > 0 && detail::isotropic_quartic_roots_fast(a, leg_.beta0 / mr, leg_.gamma / mr,
                                                         r4))) {
      poly::RootSolver<double> solver(4);
      Eigen::Vector4d b4;
      solver.solve_strided(a.data(), 1, 5, r4, b4.data(), where, "quartic");
    }
    for (int j = 0; j < 4; ++j)
      if (r4[j].imag() >= 0) lead[nl++] = {r4[j], 1};
  }
  const Eigen::Vector3d a2 = detail::redistribution_coefficients(leg_, k);  // (5.1)
  const Eigen::Index copies = 3 * num_legs() - 6;
  if (a2[0] == 0) {  // k = −1 − γ/c exactly: a zero root
    lead[nl++] = {0.0, copies};
    lead[nl++] = {-a2[1] / a2[2] + 0.0, copies};
  } else {
    detail::stable_quadratic(a2[2], a2[1], a2[0], r4[0], r4[1]);
    lead[nl++] = {r4[0], copies};
    if (r4[1].imag() == 0) lead[nl++] = {r4[1], copies};
  }
  detail::emit_sorted(lead, nl, out.data());
}

template <class Lazy>
std::array<bool, 6> BasicIsotropicModel<Lazy>::mode_hurwitz(double k) const {
  std::array<bool, 6> h{};
  const auto q = quartics(k);
  for (int n = 0; n < 6; ++n) h[static_cast<std::size_t>(n)] = poly::is_hurwitz(q[n]);
  return h;
}

template <class Lazy>
bool BasicIsotropicModel<Lazy>::is_stable(double k) const {
  const auto h = mode_hurwitz(k);
  return std::all_of(h.begin(), h.end(), [](bool b) { return b; }) &&
         poly::is_hurwitz(redistribution_quadratic(k));
}

WALKER_INSTANCE(hexapod_isotropic_model, class BasicIsotropicModel<void>)

}  // namespace walker::hexapod
