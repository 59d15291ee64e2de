// walker/linalg/symmetric.hpp — small helpers for symmetric matrices (hexapod.md §1 notation):
// sym/asym parts, a relative symmetry check, positive-(semi)definiteness checks with clear
// errors, extreme eigenvalues λmin/λmax, the smallest generalized eigenvalue λmin(X, Y) and the
// largest singular value σmax.
//
// Conventions: every check takes the caller's function and argument names and builds its
// message with walker::arg_context, e.g.
//   "SmallMotionModel: argument 'legs': leg 2: matrix 'C' is not symmetric positive definite
//    (smallest eigenvalue -3.2)".
// Symmetry is RELATIVE: X passes if ||X - X'||_F <= tol * ||X||_F (the zero matrix passes).
// Eigenvalue helpers read the symmetric part sym(X) (never only one triangle), so a
// slightly non-symmetric input gives the eigenvalues of its symmetric part.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <string>

namespace walker::linalg {

/// sym X = (X + X')/2, computed as X/2 + X'/2 (no overflow for entries near the largest double;
/// the same bits as (X + X')/2 except for subnormal entries).
template <class Derived>
typename Derived::PlainObject sym(const Eigen::MatrixBase<Derived>& X) {
  const typename Derived::Scalar h(0.5);
  return h * X + h * X.transpose();
}

/// asym X = (X - X')/2, computed as X/2 - X'/2.
template <class Derived>
typename Derived::PlainObject asym(const Eigen::MatrixBase<Derived>& X) {
  const typename Derived::Scalar h(0.5);
  return h * X - h * X.transpose();
}

/// Relative asymmetry ||X - X'||_F / ||X||_F (0 for the zero matrix; +inf if X is not square).
template <class Derived>
typename Derived::RealScalar relative_asymmetry(const Eigen::MatrixBase<Derived>& X) {
  using R = typename Derived::RealScalar;
  if (X.rows() != X.cols()) return std::numeric_limits<R>::infinity();
  const R nx = X.norm();
  if (nx == R(0)) return R(0);
  return (X - X.transpose()).norm() / nx;
}

/// True if X is square and ||X - X'||_F <= tol ||X||_F.
template <class Derived>
bool is_symmetric(const Eigen::MatrixBase<Derived>& X, double tol) {
  return static_cast<double>(relative_asymmetry(X)) <= tol;
}

/// Smallest eigenvalue of sym(X).
template <class Derived>
typename Derived::RealScalar lambda_min(const Eigen::MatrixBase<Derived>& X) {
  using M = typename Derived::PlainObject;
  Eigen::SelfAdjointEigenSolver<M> es(sym(X), Eigen::EigenvaluesOnly);
  require<NumericalError>(es.info() == Eigen::Success, "lambda_min: symmetric eigensolver failed");
  return es.eigenvalues()(0);
}

/// Largest eigenvalue of sym(X).
template <class Derived>
typename Derived::RealScalar lambda_max(const Eigen::MatrixBase<Derived>& X) {
  using M = typename Derived::PlainObject;
  Eigen::SelfAdjointEigenSolver<M> es(sym(X), Eigen::EigenvaluesOnly);
  require<NumericalError>(es.info() == Eigen::Success, "lambda_max: symmetric eigensolver failed");
  return es.eigenvalues()(es.eigenvalues().size() - 1);
}

/// Largest singular value σmax(X) (0 for an empty matrix).
template <class Derived>
typename Derived::RealScalar sigma_max(const Eigen::MatrixBase<Derived>& X) {
  using M = typename Derived::PlainObject;
  if (X.size() == 0) return 0;
  Eigen::JacobiSVD<M> svd(X);
  return svd.singularValues()(0);
}

/// True if sym(X) is positive definite (its Cholesky factorisation succeeds and the factor
/// has a positive diagonal).
template <class Derived>
bool is_positive_definite(const Eigen::MatrixBase<Derived>& X) {
  using M = typename Derived::PlainObject;
  if (X.rows() != X.cols() || X.size() == 0) return false;
  Eigen::LLT<M> llt(sym(X));
  if (llt.info() != Eigen::Success) return false;
  return (llt.matrixLLT().diagonal().array() > 0).all();
}

/// Throw InvalidArgument unless X is square, finite and symmetric to the relative tolerance tol.
/// `what` names the matrix inside the argument (e.g. "leg 2: matrix 'C'"); may be empty.
template <class Derived>
void require_symmetric(const Eigen::MatrixBase<Derived>& X, double tol, const char* where,
                       const char* argument, const std::string& what = "matrix") {
  require<DimensionError>(X.rows() == X.cols(), arg_context(where, argument), what,
                          " must be square, got ", X.rows(), "x", X.cols());
  const double asy = static_cast<double>(relative_asymmetry(X));
  require(asy <= tol, arg_context(where, argument), what,
          " is not symmetric (relative asymmetry ||X - X'||/||X|| = ", asy, " > tolerance ", tol,
          ")");
}

/// Throw InvalidArgument unless sym(X) is positive definite (Cholesky); the message gives the
/// smallest eigenvalue.
template <class Derived>
void require_positive_definite(const Eigen::MatrixBase<Derived>& X, const char* where,
                               const char* argument, const std::string& what = "matrix") {
  require<DimensionError>(X.rows() == X.cols() && X.size() > 0, arg_context(where, argument),
                          what, " must be square and non-empty, got ", X.rows(), "x", X.cols());
  if (!is_positive_definite(X))
    fail<InvalidArgument>(arg_context(where, argument), what,
                          " is not symmetric positive definite (smallest eigenvalue ",
                          lambda_min(X), ")");
}

/// Throw InvalidArgument unless sym(X) is positive semi-definite to the relative tolerance tol:
/// λmin(sym X) >= -tol * ||X||_F (the zero matrix passes).
template <class Derived>
void require_positive_semidefinite(const Eigen::MatrixBase<Derived>& X, double tol,
                                   const char* where, const char* argument,
                                   const std::string& what = "matrix") {
  require<DimensionError>(X.rows() == X.cols(), arg_context(where, argument), what,
                          " must be square, got ", X.rows(), "x", X.cols());
  if (X.size() == 0) return;
  const double lmin = static_cast<double>(lambda_min(X));
  require(lmin >= -tol * static_cast<double>(X.norm()), arg_context(where, argument), what,
          " is not symmetric positive semi-definite (smallest eigenvalue ", lmin, ")");
}

/// Smallest generalized eigenvalue λmin(X, Y) of sym(X) v = λ sym(Y) v, Y positive definite.
/// Computed as λmin(L^{-1} X L^{-T}) with Y = L L' (Cholesky). Throws InvalidArgument if the
/// sizes differ or Y is not positive definite.
template <class DX, class DY>
typename DX::RealScalar generalized_lambda_min(const Eigen::MatrixBase<DX>& X,
                                               const Eigen::MatrixBase<DY>& Y) {
  using M = typename DX::PlainObject;
  constexpr const char* where = "generalized_lambda_min";
  require<DimensionError>(X.rows() == X.cols() && Y.rows() == Y.cols() && X.rows() == Y.rows(),
                          arg_context(where, "X, Y"), "must be square of equal size, got ",
                          X.rows(), "x", X.cols(), " and ", Y.rows(), "x", Y.cols());
  require_positive_definite(Y, where, "Y");
  Eigen::LLT<M> llt(sym(Y));
  M C = llt.matrixL().solve(M(sym(X)));
  C = llt.matrixL().solve(M(C.transpose()));  // L^{-1} X L^{-T} (X symmetric)
  return lambda_min(C);
}

// Instances for the matrix types walker's own models pass (dynamic, the 6 x 6 body and 3 x 3
// leg blocks, Ref arguments); every other type is instantiated where it is used.
WALKER_INSTANCE(linalg_symmetric, double lambda_min<>(const Eigen::MatrixBase<Eigen::MatrixXd>&))
WALKER_INSTANCE(linalg_symmetric, double lambda_max<>(const Eigen::MatrixBase<Eigen::MatrixXd>&))
WALKER_INSTANCE(linalg_symmetric, double sigma_max<>(const Eigen::MatrixBase<Eigen::MatrixXd>&))
WALKER_INSTANCE(linalg_symmetric,
                bool is_positive_definite<>(const Eigen::MatrixBase<Eigen::MatrixXd>&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_definite<>(const Eigen::MatrixBase<Eigen::MatrixXd>&,
                                                 const char*, const char*, const std::string&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_semidefinite<>(const Eigen::MatrixBase<Eigen::MatrixXd>&,
                                                     double, const char*, const char*,
                                                     const std::string&))
WALKER_INSTANCE(linalg_symmetric,
                double generalized_lambda_min<>(const Eigen::MatrixBase<Eigen::MatrixXd>&,
                                                const Eigen::MatrixBase<Eigen::MatrixXd>&))
WALKER_INSTANCE(linalg_symmetric,
                double lambda_min<>(const Eigen::MatrixBase<Eigen::Matrix<double, 6, 6>>&))
WALKER_INSTANCE(linalg_symmetric,
                double lambda_max<>(const Eigen::MatrixBase<Eigen::Matrix<double, 6, 6>>&))
WALKER_INSTANCE(linalg_symmetric,
                bool is_positive_definite<>(const Eigen::MatrixBase<Eigen::Matrix<double, 6, 6>>&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_definite<>(
                    const Eigen::MatrixBase<Eigen::Matrix<double, 6, 6>>&, const char*, const char*,
                    const std::string&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_semidefinite<>(
                    const Eigen::MatrixBase<Eigen::Matrix<double, 6, 6>>&, double, const char*,
                    const char*, const std::string&))
WALKER_INSTANCE(linalg_symmetric, double lambda_min<>(const Eigen::MatrixBase<Eigen::Matrix3d>&))
WALKER_INSTANCE(linalg_symmetric, double lambda_max<>(const Eigen::MatrixBase<Eigen::Matrix3d>&))
WALKER_INSTANCE(linalg_symmetric,
                bool is_positive_definite<>(const Eigen::MatrixBase<Eigen::Matrix3d>&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_definite<>(const Eigen::MatrixBase<Eigen::Matrix3d>&,
                                                 const char*, const char*, const std::string&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_semidefinite<>(const Eigen::MatrixBase<Eigen::Matrix3d>&,
                                                     double, const char*, const char*,
                                                     const std::string&))
WALKER_INSTANCE(linalg_symmetric,
                double lambda_min<>(const Eigen::MatrixBase<Eigen::Ref<const Eigen::MatrixXd>>&))
WALKER_INSTANCE(linalg_symmetric,
                bool is_positive_definite<>(
                    const Eigen::MatrixBase<Eigen::Ref<const Eigen::MatrixXd>>&))
WALKER_INSTANCE(linalg_symmetric,
                void require_positive_definite<>(
                    const Eigen::MatrixBase<Eigen::Ref<const Eigen::MatrixXd>>&, const char*,
                    const char*, const std::string&))

}  // namespace walker::linalg
