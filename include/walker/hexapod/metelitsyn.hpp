// walker/hexapod/metelitsyn.hpp — Metelitsyn's sufficient stability conditions (2.7), (2.12) as
// computable margins (hexapod.md §4.3).
//
// Generic problem det(𝒜 w² + ℬ w + 𝒫) = 0 with 𝒜 = 𝒜' > 0, ℬ = ℬ' > 0, 𝒫 = 𝒫_s + 𝒫_a.
// For an eigenvector u = u_1 + i u_2, u*u = 1: a = u*𝒜u, b = u*ℬu, p = u*𝒫_s u, u*𝒫_a u = i e
// with e = 2 u_1'𝒫_a u_2; the eigenvalue solves a w² + b w + p + i e = 0, whose two roots lie in
// the open left half plane iff a, b, p > 0 and b²p > e²a (the exact per-eigenvector test).
// With b0 = λmin(ℬ) and e0² = σmax(𝒫_a)² (>= e² since 2|u_1||u_2| <= 1) the sufficient forms:
//   matrix:  μ = λmin(b0² 𝒫_s - e0² 𝒜) > 0   ⇔  ρ = b0² λmin(𝒫_s, 𝒜) / e0² > 1,
//   scalar:  μ_scalar = b0² λmin(𝒫_s) - e0² λmax(𝒜) > 0  ⇔  ρ_scalar > 1;
// scalar ⇒ matrix ⇒ exact ⇒ stable.
// Assignments: fast (2.7): (𝒜, ℬ, 𝒫) = (Λ, 𝓜, 𝓝); slow (2.12) in the w = 1/z form (2.11):
// (𝒜, ℬ, 𝒫) = (G_q, B_q, A_q + k A_F), each 6x6 matrix X replaced by S X S,
// S = diag(E3, E3/ℓ) (rotations measured as ℓφ; the spec's ℓ is l_d = l_0 + l_1 + a/2 of the
// section-5 model, hexapod.md §6.4 — supplied by the caller, there is no default here).
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <limits>

namespace walker::hexapod {

/// Margins of the Metelitsyn conditions for det(𝒜 w² + ℬ w + 𝒫) = 0 (see the file header).
struct MetelitsynMargins {
  double b0;          ///< λmin(ℬ)
  double e0_sq;       ///< σmax(𝒫_a)²
  double mu;          ///< λmin(b0² 𝒫_s - e0² 𝒜)
  double rho;         ///< b0² λmin(𝒫_s, 𝒜) / e0² (±inf if 𝒫_a = 0: sign of λmin(𝒫_s, 𝒜))
  double mu_scalar;   ///< b0² λmin(𝒫_s) - e0² λmax(𝒜)
  double rho_scalar;  ///< b0² λmin(𝒫_s) / (e0² λmax(𝒜)) (±inf if 𝒫_a = 0)
  bool matrix_condition;  ///< μ > 0
  bool scalar_condition;  ///< μ_scalar > 0
  /// Per eigenvector of the QEP (column j of the eigenvector matrix, eigenvalue roots[j]):
  /// b²p - e²a.
  Eigen::VectorXd exact_margin;
  bool exact_condition;  ///< every eigenvector has a, b, p > 0 and b²p > e²a
  Eigen::VectorXd a, b, p, e;  ///< the per-eigenvector quantities of the exact test
  Eigen::VectorXcd roots;      ///< the 2n eigenvalues w of the problem (QEP order)
  double ell = std::numeric_limits<double>::quiet_NaN();  ///< length unit used (slow only)
};

/// Metelitsyn margins of det(𝒜 w² + ℬ w + 𝒫) = 0. 𝒜, ℬ must be symmetric (relative tolerance
/// symmetry_tol) and positive definite, 𝒫 any real square matrix of the same size.
template <class = void>
MetelitsynMargins metelitsyn(const Eigen::Ref<const Eigen::MatrixXd>& Acal,
                             const Eigen::Ref<const Eigen::MatrixXd>& Bcal,
                             const Eigen::Ref<const Eigen::MatrixXd>& Pcal,
                             double symmetry_tol = 1e-10) {
  constexpr const char* where = "metelitsyn";
  const Eigen::Index n = Acal.rows();
  require<DimensionError>(n > 0 && Acal.cols() == n && Bcal.rows() == n && Bcal.cols() == n &&
                              Pcal.rows() == n && Pcal.cols() == n,
                          arg_context(where, "Acal, Bcal, Pcal"),
                          "must be square, non-empty and of equal size, got ", Acal.rows(), "x",
                          Acal.cols(), ", ", Bcal.rows(), "x", Bcal.cols(), ", ", Pcal.rows(),
                          "x", Pcal.cols());
  require_finite(Acal, where, "Acal");
  require_finite(Bcal, where, "Bcal");
  require_finite(Pcal, where, "Pcal");
  linalg::require_symmetric(Acal, symmetry_tol, where, "Acal");
  linalg::require_symmetric(Bcal, symmetry_tol, where, "Bcal");
  linalg::require_positive_definite(Acal, where, "Acal");
  linalg::require_positive_definite(Bcal, where, "Bcal");
  const Eigen::MatrixXd As = linalg::sym(Acal), Bs = linalg::sym(Bcal);
  const Eigen::MatrixXd Ps = linalg::sym(Pcal), Pa = linalg::asym(Pcal);

  constexpr double inf = std::numeric_limits<double>::infinity();
  MetelitsynMargins m;
  m.b0 = linalg::lambda_min(Bs);
  const double e0 = linalg::sigma_max(Pa);
  m.e0_sq = e0 * e0;
  const double b0sq = m.b0 * m.b0;
  m.mu = linalg::lambda_min(Eigen::MatrixXd(b0sq * Ps - m.e0_sq * As));  // (2.7) matrix form
  const double gmin = linalg::generalized_lambda_min(Ps, As);
  const double ps_min = linalg::lambda_min(Ps), a_max = linalg::lambda_max(As);
  m.mu_scalar = b0sq * ps_min - m.e0_sq * a_max;  // (2.7)/(2.12) scalar form
  if (m.e0_sq > 0) {
    m.rho = b0sq * gmin / m.e0_sq;
    m.rho_scalar = b0sq * ps_min / (m.e0_sq * a_max);
  } else {
    m.rho = gmin > 0 ? inf : -inf;
    m.rho_scalar = ps_min > 0 ? inf : -inf;
  }
  m.matrix_condition = m.mu > 0;
  m.scalar_condition = m.mu_scalar > 0;

  // Exact per-eigenvector test.
  linalg::QepOptions opt;
  opt.eigenvectors = true;
  const linalg::QepResult q = linalg::quadratic_eigen(As, Bs, Pcal, opt);
  m.roots = q.values;
  const Eigen::Index nv = q.values.size();
  m.a.resize(nv);
  m.b.resize(nv);
  m.p.resize(nv);
  m.e.resize(nv);
  m.exact_margin.resize(nv);
  m.exact_condition = true;
  for (Eigen::Index j = 0; j < nv; ++j) {
    Eigen::VectorXcd u = q.right.col(j);
    const double nu = u.norm();
    require<NumericalError>(nu > 0 && std::isfinite(nu),
                            "metelitsyn: eigenvector ", j, " is zero or not finite");
    u /= nu;
    const Eigen::VectorXd u1 = u.real(), u2 = u.imag();
    // u*Xu = u1'Xu1 + u2'Xu2 for symmetric X.
    m.a[j] = u1.dot(As * u1) + u2.dot(As * u2);
    m.b[j] = u1.dot(Bs * u1) + u2.dot(Bs * u2);
    m.p[j] = u1.dot(Ps * u1) + u2.dot(Ps * u2);
    m.e[j] = 2 * u1.dot(Pa * u2);
    m.exact_margin[j] = m.b[j] * m.b[j] * m.p[j] - m.e[j] * m.e[j] * m.a[j];
    if (!(m.a[j] > 0 && m.b[j] > 0 && m.p[j] > 0 && m.exact_margin[j] > 0))
      m.exact_condition = false;
  }
  return m;
}

/// Fast condition (2.7): metelitsyn(Λ, 𝓜, 𝓝) of the fast reduced problem (2.4) at gain k.
template <class = void>
MetelitsynMargins fast_metelitsyn(const SmallMotionModel& model, double k) {
  const FastReduced f = fast_reduced(model, k, /*compute_roots=*/false);  // metelitsyn solves (2.4)
  return metelitsyn(f.Lambda, f.Mcal, f.Ncal);
}

/// Slow condition (2.12): metelitsyn(S G_q S, S B_q S, S (A_q + k A_F) S), S = diag(E3, E3/ℓ),
/// for the slow problem in the w = 1/z form (2.11). ell: the length unit [m] (> 0); the spec's
/// choice is l_d = l_0 + l_1 + a/2 of the section-5 model. The result records ell.
template <class = void>
MetelitsynMargins slow_metelitsyn(const SmallMotionModel& model, double k, double ell) {
  constexpr const char* where = "slow_metelitsyn";
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
  require(std::isfinite(ell) && ell > 0, arg_context(where, "ell"),
          "length unit must be positive and finite, got ", ell);
  Eigen::Matrix<double, 6, 1> sd;
  sd << 1, 1, 1, 1 / ell, 1 / ell, 1 / ell;
  const auto S = sd.asDiagonal();
  using M6 = Eigen::Matrix<double, 6, 6>;
  const M6 G = S * model.G_q() * S;
  const M6 B = S * model.B_q() * S;
  const M6 P = S * M6(model.A_q() + k * model.A_F()) * S;
  MetelitsynMargins m = metelitsyn(G, B, P);
  m.ell = ell;
  return m;
}

WALKER_INSTANCE(hexapod_metelitsyn,
                MetelitsynMargins metelitsyn<>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const Eigen::MatrixXd>&, double))
WALKER_INSTANCE(hexapod_metelitsyn,
                MetelitsynMargins fast_metelitsyn<>(const SmallMotionModel&, double))
WALKER_INSTANCE(hexapod_metelitsyn,
                MetelitsynMargins slow_metelitsyn<>(const SmallMotionModel&, double, double))

}  // namespace walker::hexapod
