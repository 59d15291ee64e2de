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
// S = diag(E3, E3/ℓ) (rotations measured as ℓφ; for the section-5 model hexapod.md §6.4 takes
// ℓ = l_d = l_0 + l_1 + a/2 — supplied by the caller, there is no default here).
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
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

// ---- the one computation: in preallocated storage ----------------------------------------
// BasicMetelitsynWorkspace is the computation of the margins; metelitsyn() below validates its
// arguments and returns the workspace's full result (margins()), StabilityWorkspace
// (stability_workspace.hpp) keeps one per problem and calls evaluate() (no allocation).

/// The sufficient part of MetelitsynMargins for det(𝒜 w² + ℬ w + 𝒫) = 0.
struct MetelitsynBounds {
  double b0 = 0;          ///< λmin(ℬ)
  double e0_sq = 0;       ///< σmax(𝒫_a)²
  double mu = 0;          ///< λmin(b0² 𝒫_s − e0² 𝒜): > 0 is the matrix condition (2.7)/(2.12)
  double rho = 0;         ///< b0² λmin(𝒫_s, 𝒜) / e0²: > 1 ⇔ μ > 0 (±inf if 𝒫_a = 0)
  double mu_scalar = 0;   ///< b0² λmin(𝒫_s) − e0² λmax(𝒜): > 0 is the scalar condition
  double rho_scalar = 0;  ///< b0² λmin(𝒫_s) / (e0² λmax(𝒜)) (±inf if 𝒫_a = 0)
  bool matrix_condition = false;  ///< μ > 0
  bool scalar_condition = false;  ///< μ_scalar > 0
  /// The exact per-eigenvector test (metelitsyn.hpp: u the unit eigenvectors of the QEP,
  /// a = u*𝒜u, b = u*ℬu, p = u*𝒫_s u, e = 2 u_1'𝒫_a u_2): every eigenvector has a, b, p > 0
  /// and b²p > e²a. False when not computed (exact_tested = false).
  bool exact_condition = false;
  /// min over the eigenvectors of b²p − e²a (MetelitsynMargins::exact_margin.minCoeff()); NaN
  /// when not computed.
  double exact_margin_min = std::numeric_limits<double>::quiet_NaN();
  bool exact_tested = false;  ///< whether the per-eigenvector test ran
};

/// metelitsyn()'s bounds (μ, ρ, μ_scalar, ρ_scalar) and, when exact_test, its per-eigenvector
/// verdict for n x n problems, in preallocated storage. 𝒜, ℬ must be symmetric positive
/// definite (they are, for the fast and slow problems of a validated model; not re-checked for
/// symmetry here — a failed Cholesky of 𝒜 or λmin(ℬ) <= 0 throws NumericalError).
template <class Lazy = void>
class BasicMetelitsynWorkspace {
  // Eigen's types spelled through Lazy (the same types): the member bodies are analysed where
  // the class is instantiated, not in every file that includes this header.
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  using CVec = walker::detail::lazy_t<Eigen::VectorXcd, Lazy>;

 public:
  using Index = Eigen::Index;
  using MatrixRef = walker::detail::lazy_t<Eigen::Ref<const Eigen::MatrixXd>, Lazy>;

  /// Workspace for n x n problems (allocates). exact_test: also run the per-eigenvector test
  /// (the QEP with eigenvectors: the dearer part). preallocate: run the eigenvector path once
  /// now, so that evaluate() never allocates (false: the first evaluate() allocates; for a
  /// one-off use such as metelitsyn()).
  explicit BasicMetelitsynWorkspace(Index n, bool exact_test = true, bool preallocate = true);

  Index size() const { return n_; }
  bool exact_test() const { return exact_; }
  /// The roots of det(𝒜 w² + ℬ w + 𝒫) = 0 (QEP order) solved by the exact test of the last
  /// evaluate() or margins(); meaningful only with exact_test.
  const Eigen::VectorXcd& roots() const { return qep_.result().values; }

  /// The bounds for (𝒜, ℬ, 𝒫) = (Acal, Bcal, Pcal), each n x n (DimensionError otherwise).
  MetelitsynBounds evaluate(const MatrixRef& Acal, const MatrixRef& Bcal, const MatrixRef& Pcal);

  /// The full MetelitsynMargins of (Acal, Bcal, Pcal) (n x n, not re-validated: metelitsyn()
  /// validates), with the per-eigenvector a, b, p, e, exact_margin and the roots when
  /// exact_test (else those are empty and exact_condition is false). Allocates the vectors.
  MetelitsynMargins margins(const MatrixRef& Acal, const MatrixRef& Bcal, const MatrixRef& Pcal);

 private:
  static linalg::QepOptions vector_options() {
    linalg::QepOptions o;
    o.eigenvectors = true;
    return o;
  }

  // The exact per-eigenvector test on As_, Bs_, Ps_, Pa_ of compute(); with `full`, also its
  // per-eigenvector quantities and the roots.
  void exact(const MatrixRef& Pcal, MetelitsynBounds& m, MetelitsynMargins* full) {
    const walker::detail::lazy_t<linalg::QepResult, Lazy>& q =
        qep_.compute(As_, Bs_, Pcal, vector_options());
    m.exact_tested = true;
    m.exact_condition = true;
    m.exact_margin_min = std::numeric_limits<double>::infinity();
    const Index nv = q.values.size();
    if (full) {
      full->roots = q.values;
      for (Eigen::VectorXd* v : {&full->a, &full->b, &full->p, &full->e, &full->exact_margin})
        v->resize(nv);
    }
    for (Index j = 0; j < nv; ++j) {
      u_ = q.right.col(j);
      const double nu = u_.norm();
      if (!(nu > 0 && std::isfinite(nu)))
        fail<NumericalError>(full ? "metelitsyn" : "MetelitsynWorkspace", ": eigenvector ", j,
                             " is zero or not finite");
      u_ /= nu;
      u1_ = u_.real();
      u2_ = u_.imag();
      // u*Xu = u1'Xu1 + u2'Xu2 for symmetric X
      const double a = quad(As_, u1_) + quad(As_, u2_);
      const double b = quad(Bs_, u1_) + quad(Bs_, u2_);
      const double p = quad(Ps_, u1_) + quad(Ps_, u2_);
      t_.noalias() = Pa_ * u2_;
      const double e = 2 * u1_.dot(t_);
      const double margin = b * b * p - e * e * a;
      if (full) {
        full->a[j] = a;
        full->b[j] = b;
        full->p[j] = p;
        full->e[j] = e;
        full->exact_margin[j] = margin;
      }
      m.exact_margin_min = std::min(m.exact_margin_min, margin);
      if (!(a > 0 && b > 0 && p > 0 && margin > 0)) m.exact_condition = false;
    }
  }

  // The bounds (and, with exact_, the exact test) of (Acal, Bcal, Pcal): the operations of
  // linalg::{sym, asym, lambda_min, lambda_max, sigma_max, generalized_lambda_min}, in
  // metelitsyn()'s order. full: margins() (no check of λmin(ℬ) > 0: metelitsyn() reports b0).
  void compute(const MatrixRef& Acal, const MatrixRef& Bcal, const MatrixRef& Pcal,
               MetelitsynBounds& m, MetelitsynMargins* full);

  double quad(const Mat& X, const Vec& v) {  // v'Xv
    t_.noalias() = X * v;
    return v.dot(t_);
  }

  static Index checked_size(Index n) {
    if (n < 1) fail<InvalidArgument>(arg_context("MetelitsynWorkspace", "n"), "must be >= 1, got ", n);
    return n;
  }

  // λmin / λmax of sym(X) (linalg::lambda_min / lambda_max); X is overwritten by sym(X).
  double lambda(Mat& X, bool largest) {
    C_ = 0.5 * X + 0.5 * X.transpose();  // linalg::sym
    X = C_;
    es_.compute(X, Eigen::EigenvaluesOnly);
    if (es_.info() != Eigen::Success)
      fail<NumericalError>("MetelitsynWorkspace: symmetric eigensolver failed");
    return largest ? es_.eigenvalues()(n_ - 1) : es_.eigenvalues()(0);
  }

  Index n_;
  bool exact_;
  Eigen::SelfAdjointEigenSolver<Mat> es_;
  Eigen::JacobiSVD<Mat> svd_;
  Eigen::LLT<Mat> llt_;
  linalg::BasicQuadraticEigenSolver<Lazy> qep_;
  Mat As_, Bs_, Ps_, Pa_, W_, C_, T_;
  CVec u_;
  Vec u1_, u2_, t_;
};

using MetelitsynWorkspace = BasicMetelitsynWorkspace<>;

template <class Lazy>
BasicMetelitsynWorkspace<Lazy>::BasicMetelitsynWorkspace(Index n, bool exact_test,
                                                         bool preallocate)
    : n_(checked_size(n)), exact_(exact_test), es_(n_), svd_(n_, n_), llt_(n_), qep_(n_) {
  for (Mat* X : {&As_, &Bs_, &Ps_, &Pa_, &W_, &C_, &T_}) X->setZero(n, n);
  for (Vec* v : {&u1_, &u2_, &t_}) v->setZero(n);
  u_.setZero(n);
  if (exact_ && preallocate) {  // first use of the eigenvector path allocates its workspace: do it now
    Vec d = Vec::LinSpaced(n, 3.0, 3.0 + static_cast<double>(n));
    const Mat E = Mat::Identity(n, n);
    (void)qep_.compute(E, Mat(d.asDiagonal()), E, vector_options());
  }
}

template <class Lazy>
MetelitsynBounds BasicMetelitsynWorkspace<Lazy>::evaluate(const MatrixRef& Acal,
                                                         const MatrixRef& Bcal,
                                                         const MatrixRef& Pcal) {
  constexpr const char* where = "MetelitsynWorkspace::evaluate";
  for (const MatrixRef* X : {&Acal, &Bcal, &Pcal})
    if (X->rows() != n_ || X->cols() != n_)
      fail<DimensionError>(arg_context(where, "Acal, Bcal, Pcal"), "must be ", n_, " x ", n_,
                           " (the workspace size), got ", X->rows(), " x ", X->cols());
  MetelitsynBounds m;
  compute(Acal, Bcal, Pcal, m, nullptr);
  return m;
}

template <class Lazy>
MetelitsynMargins BasicMetelitsynWorkspace<Lazy>::margins(const MatrixRef& Acal,
                                                         const MatrixRef& Bcal,
                                                         const MatrixRef& Pcal) {
  MetelitsynMargins r;
  MetelitsynBounds m;
  compute(Acal, Bcal, Pcal, m, &r);
  r.b0 = m.b0;
  r.e0_sq = m.e0_sq;
  r.mu = m.mu;
  r.rho = m.rho;
  r.mu_scalar = m.mu_scalar;
  r.rho_scalar = m.rho_scalar;
  r.matrix_condition = m.matrix_condition;
  r.scalar_condition = m.scalar_condition;
  r.exact_condition = m.exact_condition;
  return r;
}

template <class Lazy>
void BasicMetelitsynWorkspace<Lazy>::compute(const MatrixRef& Acal, const MatrixRef& Bcal,
                                             const MatrixRef& Pcal, MetelitsynBounds& m,
                                             MetelitsynMargins* full) {
  constexpr const char* where = "MetelitsynWorkspace::evaluate";
  As_ = 0.5 * Acal + 0.5 * Acal.transpose();  // linalg::sym, asym
  Bs_ = 0.5 * Bcal + 0.5 * Bcal.transpose();
  Ps_ = 0.5 * Pcal + 0.5 * Pcal.transpose();
  Pa_ = 0.5 * Pcal - 0.5 * Pcal.transpose();
  constexpr double inf = std::numeric_limits<double>::infinity();
  m.b0 = lambda(Bs_, false);
  if (!full && !(m.b0 > 0))
    fail<NumericalError>(where, ": 'Bcal' is not positive definite (smallest eigenvalue ", m.b0, ")");
  svd_.compute(Pa_);
  const double e0 = svd_.singularValues()(0);
  m.e0_sq = e0 * e0;
  const double b0sq = m.b0 * m.b0;
  W_ = b0sq * Ps_ - m.e0_sq * As_;
  m.mu = lambda(W_, false);  // (2.7) / (2.12), matrix form
  // λmin(𝒫_s, 𝒜) = λmin(L^{-1} 𝒫_s L^{-T}), 𝒜 = L L'
  llt_.compute(As_);
  if (llt_.info() != Eigen::Success || !(llt_.matrixLLT().diagonal().array() > 0).all())
    fail<NumericalError>(where, ": 'Acal' is not positive definite (Cholesky failed)");
  C_ = Ps_;
  llt_.matrixL().solveInPlace(C_);
  T_ = C_.transpose();
  llt_.matrixL().solveInPlace(T_);
  const double gmin = lambda(T_, false);
  const double ps_min = lambda(Ps_, false), a_max = lambda(As_, true);
  m.mu_scalar = b0sq * ps_min - m.e0_sq * a_max;  // scalar form
  if (m.e0_sq > 0) {
    m.rho = b0sq * gmin / m.e0_sq;
    m.rho_scalar = b0sq * ps_min / (m.e0_sq * a_max);
  } else {
    m.rho = gmin > 0 ? inf : -inf;
    m.rho_scalar = ps_min > 0 ? inf : -inf;
  }
  m.matrix_condition = m.mu > 0;
  m.scalar_condition = m.mu_scalar > 0;
  if (exact_) exact(Pcal, m, full);
}

/// Metelitsyn margins of det(𝒜 w² + ℬ w + 𝒫) = 0. 𝒜, ℬ must be symmetric (relative tolerance
/// symmetry_tol) and positive definite, 𝒫 any real square matrix of the same size.
template <class Lazy = void>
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
  // the computation (the operations below the validation) is the workspace's
  BasicMetelitsynWorkspace<Lazy> ws(n, /*exact_test=*/true, /*preallocate=*/false);
  return ws.margins(Acal, Bcal, Pcal);
}

/// Fast condition (2.7): metelitsyn(Λ, 𝓜, 𝓝) of the fast reduced problem (2.4) at gain k.
template <class = void>
MetelitsynMargins fast_metelitsyn(const SmallMotionModel& model, double k) {
  const FastReduced f = fast_reduced(model, k, /*compute_roots=*/false);  // metelitsyn solves (2.4)
  return metelitsyn(f.Lambda, f.Mcal, f.Ncal);
}

/// Slow condition (2.12): metelitsyn(S G_q S, S B_q S, S (A_q + k A_F) S), S = diag(E3, E3/ℓ),
/// for the slow problem in the w = 1/z form (2.11). ell: the length unit [m] (> 0);
/// hexapod.md §6.4 takes l_d = l_0 + l_1 + a/2 for the section-5 model. The result records ell.
template <class Lazy = void>
MetelitsynMargins slow_metelitsyn(const walker::detail::lazy_t<SmallMotionModel, Lazy>& model,
                                  double k, double ell) {
  constexpr const char* where = "slow_metelitsyn";
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
  require(std::isfinite(ell) && ell > 0, arg_context(where, "ell"),
          "length unit must be positive and finite, got ", ell);
  walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy> G, B, P;
  detail::slow_scaled_into(model, k, ell, G, B, P);
  MetelitsynMargins m = metelitsyn(G, B, P);
  m.ell = ell;
  return m;
}

WALKER_INSTANCE(hexapod_metelitsyn, class BasicMetelitsynWorkspace<void>)
WALKER_INSTANCE(hexapod_metelitsyn,
                MetelitsynMargins metelitsyn<>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const Eigen::MatrixXd>&, double))
WALKER_INSTANCE(hexapod_metelitsyn,
                MetelitsynMargins fast_metelitsyn<>(const SmallMotionModel&, double))
WALKER_INSTANCE(hexapod_metelitsyn,
                MetelitsynMargins slow_metelitsyn<>(const SmallMotionModel&, double, double))

}  // namespace walker::hexapod
