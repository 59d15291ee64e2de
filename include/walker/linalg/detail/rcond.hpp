// walker/linalg/detail/rcond.hpp — allocation-free 1-norm reciprocal condition estimate
// from an LU factorisation.
//
// Eigen's PartialPivLU::rcond() allocates its work vectors on every call; this is the same
// estimator (Hager, "Condition estimates", SIAM J. Sci. Stat. Comput. 5 (1984); Higham,
// "FORTRAN codes for estimating the one-norm of a real or complex matrix", ACM TOMS 14 (1988),
// Alg. 4.1 with the alternative vector x_i = (-1)^i (1 + i/(n-1))) on caller-owned workspace.
#pragma once

#include <walker/instance.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace walker::linalg::detail {

/// Workspace for rcond1(); reserve(n) once, then no allocation.
struct RcondWork {
  Eigen::VectorXd x, y, z, s;
  void reserve(Eigen::Index n) {
    if (x.size() != n) {
      x.resize(n);
      y.resize(n);
      z.resize(n);
      s.resize(n);
    }
  }
};

/// Estimate of 1 / (||A||_1 ||A^{-1}||_1) from lu = PartialPivLU(A); a_norm1 = ||A||_1.
/// Returns 0 for an exactly singular factor (zero or non-finite pivot) or a zero matrix.
template <class Lazy = void>
double rcond1(const Eigen::PartialPivLU<walker::detail::lazy_t<Eigen::MatrixXd, Lazy>>& lu,
              double a_norm1, walker::detail::lazy_t<RcondWork, Lazy>& w) {
  const Eigen::Index n = lu.matrixLU().rows();
  if (n == 0 || !(a_norm1 > 0)) return 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = lu.matrixLU()(i, i);
    if (u == 0.0 || !std::isfinite(u)) return 0.0;
  }
  w.reserve(n);
  w.x.setConstant(1.0 / static_cast<double>(n));
  double est = 0.0;
  for (int iter = 0; iter < 5; ++iter) {
    w.y.noalias() = lu.solve(w.x);  // y = A^{-1} x
    const double e = w.y.template lpNorm<1>();
    if (!std::isfinite(e)) return 0.0;
    if (iter > 0 && e <= est) break;
    est = e;
    for (Eigen::Index i = 0; i < n; ++i) w.s[i] = w.y[i] >= 0 ? 1.0 : -1.0;  // sign(y)
    // z = A^{-T} sign(y): A = P^T L U, A^{-T} = P^T L^{-T} U^{-T}. (Not lu.transpose().solve():
    // Eigen 3.4's SolverBase::transpose() copies the whole decomposition.)
    lu.matrixLU().template triangularView<Eigen::Upper>().transpose().solveInPlace(w.s);
    lu.matrixLU().template triangularView<Eigen::UnitLower>().transpose().solveInPlace(w.s);
    w.z.noalias() = lu.permutationP().transpose() * w.s;
    Eigen::Index j;
    const double zmax = w.z.cwiseAbs().maxCoeff(&j);
    if (iter > 0 && zmax <= w.z.dot(w.x)) break;  // x is a local maximum
    w.x.setZero();
    w.x[j] = 1.0;
  }
  // Higham's alternative estimate guards against the rare underestimates of Hager's method.
  for (Eigen::Index i = 0; i < n; ++i)
    w.x[i] = (i % 2 ? -1.0 : 1.0) *
             (1.0 + (n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0));
  w.y.noalias() = lu.solve(w.x);
  const double alt = 2.0 * w.y.template lpNorm<1>() / (3.0 * static_cast<double>(n));
  est = std::max(est, alt);
  if (!std::isfinite(est) || est <= 0) return 0.0;
  return 1.0 / (a_norm1 * est);
}

WALKER_INSTANCE(linalg_detail_rcond,
                double rcond1<>(const Eigen::PartialPivLU<Eigen::MatrixXd>&, double, RcondWork&))

}  // namespace walker::linalg::detail
