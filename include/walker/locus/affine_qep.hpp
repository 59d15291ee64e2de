// walker/locus/affine_qep.hpp — a one-parameter affine family of quadratic eigenvalue problems
//
//   Q(z; p) = z² M(p) + z D(p) + K(p),   M(p) = M0 + p M1,  D(p) = D0 + p D1,  K(p) = K0 + p K1,
//
// (real n x n, general: symmetry is not assumed) — the root locus of hexapod.md §3 in the
// force-feedback gain p = k is the case M1 = D1 = 0 (gain_family(), locus/gain_family.hpp).
// The 2n roots of Q(·; p) are the eigenvalues of walker::linalg::quadratic_eigen.
//
// Eigenvalue derivative (simple eigenvalue z with right/left vectors u, v: Q u = 0, vᴴ Q = 0;
// differentiate vᴴ Q(z(p); p) u = 0):
//   dz/dp = −vᴴ (z² M1 + z D1 + K1) u / vᴴ (2 z M + D) u.                             (L1)
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <cmath>

namespace walker::locus {

/// Q(z; p) = z²(M0 + p M1) + z(D0 + p D1) + (K0 + p K1); all six real n x n, n >= 1.
struct AffineQep {
  Eigen::MatrixXd M0, M1, D0, D1, K0, K1;
};

/// The family with fixed M, D and K(p) = K0 + p K1 (M1 = D1 = 0).
template <class Lazy = void>
AffineQep stiffness_family(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D,
                           const Eigen::MatrixXd& K0, const Eigen::MatrixXd& K1) {
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;  // Eigen::MatrixXd, analysed on use
  AffineQep q;
  q.M0 = M;
  q.D0 = D;
  q.K0 = K0;
  q.K1 = K1;
  q.M1 = Mat::Zero(M.rows(), M.cols());
  q.D1 = Mat::Zero(D.rows(), D.cols());
  return q;
}

/// Validate sizes (M0 square, n >= 1, the other five n x n: DimensionError) and finiteness
/// (InvalidArgument), naming the matrix; returns n.
template <class = void>
Eigen::Index validate(const AffineQep& q, const char* where) {
  const Eigen::Index n = q.M0.rows();
  require<DimensionError>(q.M0.cols() == n, arg_context(where, "qep.M0"), "must be square, got ",
                          q.M0.rows(), " x ", q.M0.cols());
  require<DimensionError>(n >= 1, arg_context(where, "qep.M0"),
                          "is empty (0 x 0): the family needs n >= 1");
  const Eigen::MatrixXd* mats[6] = {&q.M0, &q.M1, &q.D0, &q.D1, &q.K0, &q.K1};
  const char* names[6] = {"qep.M0", "qep.M1", "qep.D0", "qep.D1", "qep.K0", "qep.K1"};
  for (int i = 0; i < 6; ++i) {
    require<DimensionError>(mats[i]->rows() == n && mats[i]->cols() == n,
                            arg_context(where, names[i]), "has size ", mats[i]->rows(), " x ",
                            mats[i]->cols(), ", expected ", n, " x ", n, " (the size of 'M0')");
    require_finite(*mats[i], where, names[i]);
  }
  return n;
}

/// True when M1 = D1 = 0 exactly (M, D fixed: one factorisation of M serves the whole sweep).
template <class Lazy = void>
bool has_fixed_mass_damping(const walker::detail::lazy_t<AffineQep, Lazy>& q) {
  return (q.M1.array() == 0.0).all() && (q.D1.array() == 0.0).all();
}

WALKER_INSTANCE(locus_affine_qep,
                AffineQep stiffness_family<>(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                             const Eigen::MatrixXd&, const Eigen::MatrixXd&))
WALKER_INSTANCE(locus_affine_qep, Eigen::Index validate<>(const AffineQep&, const char*))
WALKER_INSTANCE(locus_affine_qep, bool has_fixed_mass_damping<>(const AffineQep&))

}  // namespace walker::locus
