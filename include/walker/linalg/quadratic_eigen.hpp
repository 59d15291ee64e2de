// walker/linalg/quadratic_eigen.hpp — the quadratic eigenvalue problem (QEP)
//
//   Q(z) x = (z^2 M + z D + K) x = 0,      y^H Q(z) = 0,
//
// for real n x n M, D, K (general: symmetry is not assumed), i.e. the characteristic roots of
// M q'' + D q' + K q = 0 (the second-order systems of hexapod.md §3). There are 2n eigenvalues.
//
// Method
//  * Scaling (Fan, Lin & Van Dooren, "Normwise scaling of second order polynomial matrices",
//    SIAM J. Matrix Anal. Appl. 26 (2004) 252–256), when QepOptions::scale: z = γ μ with
//    γ = sqrt(||K|| / ||M||) and δ = 2 / (||K|| + γ ||D||); the scaled polynomial
//    δ Q(γ μ) = μ² (γ²δ M) + μ (γδ D) + δ K has coefficients of norm <= ~1 and the
//    linearisations below are then backward stable for the QEP when ||D|| <~ sqrt(||M|| ||K||)
//    (Higham, Mackey, Tisseur & Garvey, IJNME 73 (2008)). γ and δ are rounded to the nearest
//    power of 2 (same scaling within a factor sqrt(2); applying and undoing it is exact).
//    A zero norm skips the factor it would enter (γ = 1 when ||K|| or ||M|| is 0, δ = 1 when
//    ||K|| + γ||D|| is 0). Norms are Frobenius norms throughout (scaling, backward errors,
//    condition numbers).
//  * Companion path (M well conditioned): the first companion form with M solved away,
//      C = [[0, E], [-M~^{-1} K~, -M~^{-1} D~]] = [[0, E], [-M^{-1}K / γ², -M^{-1}D / γ]]
//    (δ cancels), with M^{-1}K, M^{-1}D from the LU of M (no explicit inverse). C is
//    diagonally balanced (Parlett–Reinsch, powers of 2: detail/balance.hpp; Eigen::EigenSolver
//    does not balance) and its eigenvalues come from Eigen::EigenSolver (Hessenberg + Francis
//    double-shift QR). Measured on the stiff-leg case of the tests (||M|| = 10, ||D|| = 1e3,
//    ||K|| = 1e8, stiffnesses spread over 1e2..1e8, coordinates in mixed units; n = 6..48),
//    max eigenvalue backward error sigma_min(Q(z)) / (|z|²||M|| + |z|||D|| + ||K||):
//    neither scaling nor balancing 278..25632 eps; balancing only <= 0.25 eps; scaling only
//    <= 1.2 eps; both (the default) <= 0.25 eps. Balancing costs ~2% of the eigenvalue time
//    (benchmarks/bench_qep.cpp), so it stays on as insurance for badly scaled coordinates.
//  * QZ path (M singular or ill conditioned): the pencil A - μB,
//      A = [[0, E], [-K~, -D~]],  B = [[E, 0], [0, M~]],
//    by Eigen::GeneralizedEigenSolver (real QZ; no balancing). An eigenvalue with
//    |β| <= 8·2n·eps·||B||_F is infinite and is reported as complex(inf, 0); if then also
//    |α| <= 8·2n·eps·||A||_F the polynomial is singular (det Q(z) ≡ 0: M, D, K have a common
//    null vector) and NumericalError is thrown.
//  * QepMethod::Auto takes the companion path when the 1-norm reciprocal condition estimate
//    of M (Hager/Higham, from its LU: detail/rcond.hpp) exceeds kCompanionMinRcond = 1e-10,
//    else QZ. Explicit QepMethod::Companion with a singular or numerically singular M
//    (rcond <= eps: solving with M has no correct digits) throws NumericalError naming 'M'
//    and the estimate (it does not switch to QZ silently).
//  * Nearly singular M on the QZ path (stated behaviour): the eigenvalues that go
//    to infinity as M becomes singular are finite but of modulus ~ ||K||/(σ_min(M)·|z|) or
//    ~||D||/σ_min(M); an eigenvalue whose |β| is below the tolerance above is reported as
//    complex(inf, 0) even when it is (mathematically) finite — e.g. M = diag(1, 1e-20):
//    values (-1, -2, -2, inf) for the finite -1e20; with M = diag(1, 1e-12) the -1e12 is
//    returned finite. Infinite eigenvalues are never dropped: values always has 2n entries,
//    the infinite ones last (backward_error = ||Mx||/(||M|| ||x||), condition = inf).
//
// Eigenvectors (QepOptions::eigenvectors)
//  * Right: from the linearisation's eigenvector v = [x; μx] (companion: EigenSolver's
//    pseudo-eigenvectors, un-balanced; QZ: GeneralizedEigenSolver's eigenvectors), taking
//    the block — top or bottom — of smaller QEP backward error (Higham, Li & Tisseur,
//    "Backward error of polynomial eigenproblems solved by linearization", SIMAX 29 (2007));
//    for an infinite eigenvalue the bottom block (a null vector of M). If that backward error
//    exceeds kQepRefineBackwardError (= 64 eps) the vector gets up to 2 steps of inverse
//    iteration x <- Q(z)^{-1} x (complex LU of Q(z), or of M for an infinite eigenvalue; a
//    pivot below eps·||Q(z)||_F is set to that size), kept when they lower the backward error.
//    Measured: the linearisation vectors of finite eigenvalues are already at <= 3.5 eps
//    (random and stiff-leg cases, n = 6..48, both paths), so refinement does not trigger for
//    them; it is needed for infinite eigenvalues, where Eigen 3.4's GeneralizedEigenSolver
//    returns the Schur basis vector Z^T e_i (not an eigenvector: backward error ~1e15 eps
//    before, <= 3 eps after). The eigenvalues are never changed by the vector computation
//    (a sweep with and without vectors sees the same roots).
//  * Left (QepOptions::left_eigenvectors): with right vectors on the companion path, from the
//    same eigendecomposition C P = P Λ: the rows of P^{-1} are the companion's left vectors,
//    and the bottom half w₂ of one gives y = M^{-T} w₂ (one LU of P, one transposed solve per
//    vector; about a fifth of the cost of inverse iteration at n = 24). A vector whose backward
//    error is above 64 eps (ill-conditioned P: near-multiple eigenvalues) and every other case
//    take inverse iteration on Q(z)^H (2 steps, a third if the backward error is still above
//    64 eps), started from conj(x) (which is the answer for symmetric M, D, K) or a fixed
//    vector when right vectors are not computed. Infinite eigenvalues: left null vector of M.
//  * Columns have unit 2-norm and the phase that makes their largest-modulus entry real
//    positive; the columns of a conjugate pair are exact conjugates.
//  * Multiple eigenvalues: right vectors of a semisimple multiple eigenvalue come from the
//    linearisation and span its eigenspace; left vectors come from inverse iteration and of
//    a multiple eigenvalue may coincide — their condition numbers are then not meaningful.
//  * backward_error(j) = ||Q(z)x|| / ((|z|²||M|| + |z|||D|| + ||K||)||x||) (evaluated divided
//    by |z|² when |z| > 1: no overflow); for an infinite eigenvalue its limit
//    ||M x|| / (||M|| ||x||) (the backward error of 0 as an eigenvalue of the reversed
//    polynomial). A 0/0 (e.g. z = 0 and K = 0) is reported as 0.
//  * condition(j) = (|z|²||M|| + |z|||D|| + ||K||) ||y|| ||x|| / (|z| |y^H Q'(z) x|),
//    Q'(z) = 2zM + D (Tisseur, "Backward error and condition of polynomial eigenvalue
//    problems", Linear Algebra Appl. 309 (2000), Thm 5: the relative condition number);
//    +inf for z = 0, for infinite eigenvalues and when y^H Q'(z) x = 0. Computed (with both
//    vector sets) when QepOptions::condition_numbers, or when eigenvectors and
//    left_eigenvectors are both requested; empty otherwise.
//
// ROOT ORDER (as walker::poly): real part DESCENDING, ties |imag| ascending, a conjugate pair
// adjacent with the +imag member first (pairs exactly conjugate, real roots with imag exactly
// 0; an exactly repeated pair appears as (+, -, +, -)); infinite eigenvalues last.
//
// Allocation: QuadraticEigenSolver owns every workspace. For a fixed n, compute() /
// compute_stiffness() / compute_affine() in the eigenvalues-only companion path perform no
// heap allocation (tested with a counting operator new); the QZ and eigenvector paths
// allocate (Eigen's GeneralizedEigenSolver / eigenvector extraction).
#pragma once

#include <walker/detail/root_order.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/detail/balance.hpp>
#include <walker/linalg/detail/rcond.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace walker::linalg {

/// Which linearisation solves the QEP.
enum class QepMethod {
  Auto,       ///< Companion if M is well conditioned (rcond_1(M) > kCompanionMinRcond), else QZ
  Companion,  ///< first companion form with M solved away + Eigen::EigenSolver (needs M nonsingular)
  QZ          ///< pencil A - zB + Eigen::GeneralizedEigenSolver (M may be singular)
};

/// Auto's threshold on the reciprocal 1-norm condition estimate of M.
inline constexpr double kCompanionMinRcond = 1e-10;
/// Backward error above which a right eigenvector gets inverse-iteration refinement.
inline constexpr double kQepRefineBackwardError = 64 * std::numeric_limits<double>::epsilon();

/// Options of quadratic_eigen() / QuadraticEigenSolver.
struct QepOptions {
  QepMethod method = QepMethod::Auto;
  bool eigenvectors = false;       ///< right eigenvectors and their backward errors
  bool left_eigenvectors = false;  ///< left eigenvectors y^H Q(z) = 0
  bool scale = true;               ///< Fan–Lin–Van Dooren scaling
  bool balance = true;             ///< diagonal balancing of the companion matrix (companion path)
  bool condition_numbers = false;  ///< condition numbers (implies right and left eigenvectors)
};

/// Eigenvalues (and optionally eigenvectors, backward errors, condition numbers) of a QEP.
struct QepResult {
  /// 2n eigenvalues in the documented order (file header); infinite ones last as (inf, 0).
  Eigen::VectorXcd values;
  /// n x 2n right eigenvectors, column j for values(j), unit 2-norm; empty unless requested.
  Eigen::MatrixXcd right;
  /// n x 2n left eigenvectors, y^H Q(z) = 0, unit 2-norm; empty unless requested.
  Eigen::MatrixXcd left;
  /// ||Q(z)v|| / ((|z|²||M|| + |z|||D|| + ||K||)||v||) per root (Frobenius norms of M, D, K);
  /// size 2n when right eigenvectors were computed, else empty.
  Eigen::VectorXd backward_error;
  /// Relative eigenvalue condition numbers (Tisseur 2000); size 2n when computed, else empty.
  Eigen::VectorXd condition;
  QepMethod method_used = QepMethod::Auto;  ///< Companion or QZ
  double mass_rcond = 0;                    ///< reciprocal 1-norm condition estimate of M
};

/// Reusable QEP workspace for sweeps. Two ways to use it:
///   * compute(M, D, K, opts): one problem (factorises M each time);
///   * set_mass_damping(M, D) once, then compute_stiffness(K, opts) or
///     compute_affine(K0, K1, k, opts) (K = K0 + k K1) per stiffness: M's LU, its condition
///     estimate and M^{-1}D are reused. compute_affine(M, D, K0, K1, k, opts) does the same,
///     re-factorising only when M or D differ (entrywise) from the stored ones.
/// The returned reference stays valid until the next compute call. Not thread-safe (one
/// solver per thread).
template <class Lazy = void>
class BasicQuadraticEigenSolver {
 public:
  using Index = Eigen::Index;
  using Complex = std::complex<double>;
  using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;

  /// Workspace for size n (n = 0: allocate on first use).
  explicit BasicQuadraticEigenSolver(Index n = 0) {
    if (n < 0)
      fail<InvalidArgument>(arg_context("QuadraticEigenSolver", "n"), "must be >= 0, got ", n);
    if (n > 0) reserve(n);
  }

  /// Allocate the workspace for size n (no-op when it already has that size).
  void reserve(Index n);

  /// Store and factorise M and D for the following compute_stiffness / compute_affine calls.
  void set_mass_damping(const MatrixRef& M, const MatrixRef& D);

  /// Solve with the stored M, D (set_mass_damping) and stiffness K.
  const QepResult& compute_stiffness(const MatrixRef& K, const QepOptions& opts = {});

  /// Solve with the stored M, D and K = K0 + k K1.
  const QepResult& compute_affine(const MatrixRef& K0, const MatrixRef& K1, double k,
                                  const QepOptions& opts = {});

  /// Solve with K = K0 + k K1; M and D are re-factorised only if they differ from the stored.
  const QepResult& compute_affine(const MatrixRef& M, const MatrixRef& D, const MatrixRef& K0,
                                  const MatrixRef& K1, double k, const QepOptions& opts = {});

  /// Solve one QEP (factorises M).
  const QepResult& compute(const MatrixRef& M, const MatrixRef& D, const MatrixRef& K,
                           const QepOptions& opts = {});

  /// The last result.
  const QepResult& result() const { return result_; }
  /// n of the stored M, D (0 before set_mass_damping / compute).
  Index size() const { return has_md_ ? cap_ : 0; }
  /// Reciprocal 1-norm condition estimate of the stored M (decides QepMethod::Auto).
  double mass_rcond() const { return rcond_; }

 private:
  template <class>
  friend QepResult quadratic_eigen(const MatrixRef&, const MatrixRef&, const MatrixRef&,
                                   const QepOptions&);

  static constexpr double kEps = std::numeric_limits<double>::epsilon();
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Eigen's MatrixXd, VectorXd, MatrixXcd, VectorXcd and MatrixRef, spelled through Lazy (the
  // same types): the member bodies are then analysed where the class is instantiated, not in
  // every file that includes this header.
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  using CMat = walker::detail::lazy_t<Eigen::MatrixXcd, Lazy>;
  using CVec = walker::detail::lazy_t<Eigen::VectorXcd, Lazy>;
  using Ref = walker::detail::lazy_t<MatrixRef, Lazy>;

  // ------------------------------------------------------------------ validation
  static void check_square(const Ref& A, const char* where, const char* name) {
    if (A.rows() != A.cols())
      fail<DimensionError>(arg_context(where, name), "must be square, got ", A.rows(), " x ",
                           A.cols());
    if (A.rows() == 0)
      fail<DimensionError>(arg_context(where, name), "is empty (0 x 0): the QEP needs n >= 1");
  }
  static void check_same(const Ref& A, Index n, const char* where, const char* name) {
    if (A.rows() != n || A.cols() != n)
      fail<DimensionError>(arg_context(where, name), "has size ", A.rows(), " x ", A.cols(),
                           ", expected ", n, " x ", n, " (the size of 'M')");
  }
  void check_stiffness(const Ref& K, const char* where, const char* name) const {
    check_same(K, cap_, where, name);
    require_finite(K, where, name);
  }
  void require_md(const char* where) const {
    if (!has_md_)
      fail<InvalidArgument>(where, ": no mass and damping matrices: call set_mass_damping(M, D) first");
  }
  bool same_mass_damping(const Ref& M, const Ref& D) const {
    if (!has_md_ || M.rows() != cap_ || M.cols() != cap_ || D.rows() != cap_ || D.cols() != cap_)
      return false;
    return (M.array() == M_.array()).all() && (D.array() == D_.array()).all();
  }

  void set_mass_damping_impl(const Ref& M, const Ref& D, const char* where) {
    check_square(M, where, "M");
    const Index n = M.rows();
    check_same(D, n, where, "D");
    require_finite(M, where, "M");
    require_finite(D, where, "D");
    reserve(n);
    M_ = M;
    D_ = D;
    normM_ = M_.norm();
    normD_ = D_.norm();
    lu_->compute(M_);
    const double norm1 = M_.cwiseAbs().colwise().sum().maxCoeff();
    rcond_ = detail::rcond1(*lu_, norm1, rcw_);
    if (rcond_ > 0) MinvD_.noalias() = lu_->solve(D_);
    has_md_ = true;
  }

  const QepResult& compute_affine_impl(const Ref& K0, const Ref& K1, double k,
                                       const QepOptions& opts, const char* where) {
    require_md(where);
    check_stiffness(K0, where, "K0");
    check_stiffness(K1, where, "K1");
    if (!std::isfinite(k)) fail<InvalidArgument>(arg_context(where, "k"), "is not finite (", k, ")");
    K_ = K0 + k * K1;
    // finite K0, K1 and k can still overflow (k = 1e300, the hypothesis fuzz profile)
    if (!K_.allFinite())
      fail<InvalidArgument>(arg_context(where, "k"), "K0 + k K1 overflows the floating-point range at k = ", k);
    return run(opts, where);
  }

  const QepResult& compute_impl(const Ref& M, const Ref& D, const Ref& K,
                                const QepOptions& opts, const char* where) {
    check_square(M, where, "M");
    check_same(D, M.rows(), where, "D");
    check_same(K, M.rows(), where, "K");
    set_mass_damping_impl(M, D, where);  // checks M, D finite
    require_finite(K, where, "K");
    K_ = K;
    return run(opts, where);
  }

  // ------------------------------------------------------------------ driver
  static double pow2_round(double x) {  // nearest power of 2 (in the log sense)
    if (!(x > 0) || !std::isfinite(x)) return 1.0;
    const double p = std::exp2(std::round(std::log2(x)));
    return (p > 0 && std::isfinite(p)) ? p : 1.0;
  }

  const QepResult& run(const QepOptions& o, const char* where) {
    const bool want_right = o.eigenvectors || o.condition_numbers;
    const bool want_left = o.left_eigenvectors || o.condition_numbers;
    QepMethod method = o.method;
    if (method == QepMethod::Auto)
      method = rcond_ > kCompanionMinRcond ? QepMethod::Companion : QepMethod::QZ;
    if (method == QepMethod::Companion && !(rcond_ > 0))
      fail<NumericalError>(where, ": QepMethod::Companion needs a nonsingular 'M', but M is "
                           "singular (zero pivot in its LU); use QepMethod::QZ or Auto");
    // Numerically singular M: M^{-1}K, M^{-1}D carry no correct digits (and may overflow:
    // M = diag(1, 1e-300) gave the roots 0, 0, -3 for -1, -2, -2). Refuse.
    if (method == QepMethod::Companion && !(rcond_ > kEps))
      fail<NumericalError>(where, ": QepMethod::Companion needs a nonsingular 'M', but M is "
                           "numerically singular (reciprocal condition estimate ", rcond_,
                           " <= machine epsilon ", kEps, "); use QepMethod::QZ or Auto");
    normK_ = K_.norm();
    gamma_ = 1.0;
    delta_ = 1.0;
    if (o.scale) {
      if (normK_ > 0 && normM_ > 0) gamma_ = pow2_round(std::sqrt(normK_ / normM_));
      const double den = normK_ + gamma_ * normD_;
      if (den > 0) delta_ = pow2_round(2.0 / den);
    }
    if (method == QepMethod::Companion)
      companion_values(o.balance, want_right, where);
    else
      qz_values(want_right, where);
    pair_and_sort();
    const Index N = 2 * cap_;
    for (Index k = 0; k < N; ++k) {
      const int r = order_[static_cast<std::size_t>(k)];
      result_.values[k] = inf_[static_cast<std::size_t>(r)]
                              ? Complex(kInf, 0.0)
                              : Complex(raw_[r].real() + 0.0, raw_[r].imag() + 0.0);
    }
    if (want_right || want_left)
      compute_vectors(method, want_right, want_left);
    else
      clear_vectors();
    result_.method_used = method;
    result_.mass_rcond = rcond_;
    return result_;
  }

  void companion_values(bool balance, bool vectors, const char* where) {
    const Index n = cap_;
    C_.topLeftCorner(n, n).setZero();
    C_.topRightCorner(n, n).setIdentity();
    C_.bottomLeftCorner(n, n).noalias() = lu_->solve(K_);  // M^{-1} K
    C_.bottomLeftCorner(n, n) *= -1.0 / (gamma_ * gamma_);
    C_.bottomRightCorner(n, n) = (-1.0 / gamma_) * MinvD_;
    bal_.setOnes();
    if (balance) detail::balance(C_, bal_);
    es_->compute(C_, vectors);
    if (es_->info() != Eigen::Success)
      fail<NumericalError>(where, ": the QR iteration on the ", 2 * n, " x ", 2 * n,
                           " companion matrix did not converge");
    for (Index i = 0; i < 2 * n; ++i) {
      raw_[i] = gamma_ * es_->eigenvalues()[i];
      inf_[static_cast<std::size_t>(i)] = 0;
    }
  }

  void qz_values(bool vectors, const char* where) {
    const Index n = cap_, N = 2 * n;
    A_.setZero(N, N);
    B_.setZero(N, N);
    A_.topRightCorner(n, n).setIdentity();
    A_.bottomLeftCorner(n, n) = -delta_ * K_;
    A_.bottomRightCorner(n, n) = -(gamma_ * delta_) * D_;
    B_.topLeftCorner(n, n).setIdentity();
    B_.bottomRightCorner(n, n) = (gamma_ * gamma_ * delta_) * M_;
    if (!ges_) ges_.emplace(N);
    ges_->compute(A_, B_, vectors);
    if (ges_->info() != Eigen::Success)
      fail<NumericalError>(where, ": the QZ iteration on the ", N, " x ", N,
                           " pencil did not converge");
    const double tola = 8.0 * static_cast<double>(N) * kEps * A_.norm();
    const double tolb = 8.0 * static_cast<double>(N) * kEps * B_.norm();
    for (Index i = 0; i < N; ++i) {
      const Complex alpha = ges_->alphas()[i];
      const double beta = ges_->betas()[i];
      if (std::abs(beta) <= tolb) {
        if (std::abs(alpha) <= tola)
          fail<NumericalError>(where, ": the quadratic matrix polynomial is singular "
                               "(det Q(z) = 0 for all z: 'M', 'D' and 'K' have a common null "
                               "vector); its eigenvalues are undefined");
        inf_[static_cast<std::size_t>(i)] = 1;
        raw_[i] = Complex(kInf, 0.0);
      } else {
        inf_[static_cast<std::size_t>(i)] = 0;
        raw_[i] = gamma_ * (alpha / beta);
      }
    }
    if (vectors) V_ = ges_->eigenvectors();
  }

  // Pair conjugates exactly (average when not already exact: as walker::poly), then sort.
  void pair_and_sort() {
    const int N = static_cast<int>(2 * cap_);
    auto U = [](int i) { return static_cast<std::size_t>(i); };
    for (int i = 0; i < N; ++i) partner_[U(i)] = -1;
    for (int i = 0; i < N; ++i) {
      if (inf_[U(i)] || partner_[U(i)] >= 0 || !(raw_[i].imag() > 0)) continue;
      // fast path: EigenSolver returns a pair as (+, -) exact conjugates, adjacent
      if (i + 1 < N && !inf_[U(i + 1)] && partner_[U(i + 1)] < 0 &&
          raw_[i + 1] == std::conj(raw_[i])) {
        partner_[U(i)] = i + 1;
        partner_[U(i + 1)] = i;
        continue;
      }
      int best = -1;
      double bd = kInf;
      for (int j = 0; j < N; ++j) {
        if (j == i || inf_[U(j)] || partner_[U(j)] >= 0 || !(raw_[j].imag() < 0)) continue;
        const double d = std::norm(raw_[j] - std::conj(raw_[i]));
        if (d < bd) {
          bd = d;
          best = j;
        }
      }
      if (best < 0) continue;
      if (raw_[best] != std::conj(raw_[i])) {
        const double re = 0.5 * (raw_[i].real() + raw_[best].real());
        const double im = 0.5 * (raw_[i].imag() - raw_[best].imag());
        raw_[i] = Complex(re, im);
        raw_[best] = Complex(re, -im);
      }
      partner_[U(i)] = best;
      partner_[U(best)] = i;
    }
    items_.clear();
    for (int i = 0; i < N; ++i) {
      if (!inf_[U(i)] && partner_[U(i)] < 0 && raw_[i].imag() != 0)
        raw_[i] = Complex(raw_[i].real(), 0.0);  // unpaired: real (not reached for real input)
      if (inf_[U(i)] || partner_[U(i)] < 0 || raw_[i].imag() > 0) items_.push_back(i);
    }
    std::sort(items_.begin(), items_.end(), [this](int a, int b) {
      const bool ia = inf_[static_cast<std::size_t>(a)] != 0;
      const bool ib = inf_[static_cast<std::size_t>(b)] != 0;
      if (ia != ib) return ib;
      if (ia) return a < b;
      // the items are the +imag members and the real roots: walker's root order
      if (raw_[a] != raw_[b]) return walker::detail::root_order_less(raw_[a], raw_[b]);
      return a < b;
    });
    std::size_t k = 0;
    for (int i : items_) {
      order_[k] = i;
      conj_out_[k++] = 0;
      if (partner_[U(i)] >= 0) {
        order_[k] = partner_[U(i)];
        conj_out_[k++] = 1;
      }
    }
  }

  // ------------------------------------------------------------------ eigenvectors
  void clear_vectors() {
    result_.right.resize(0, 0);
    result_.left.resize(0, 0);
    result_.backward_error.resize(0);
    result_.condition.resize(0);
  }

  void reserve_vector_work() {
    const Index n = cap_;
    if (xr_.size() == n && lin_.size() == 2 * n && luc_) return;
    xr_.resize(n);
    xi_.resize(n);
    tr_.resize(n);
    ti_.resize(n);
    ax_.resize(n);
    bx_.resize(n);
    cx_.resize(n);
    res_.resize(n);
    x_.resize(n);
    xb_.resize(n);
    y_.resize(n);
    w_.resize(n);
    lin_.resize(2 * n);
    Qc_.resize(n, n);
    LUc_.resize(n, n);
    luc_.emplace(n);
    plu_.emplace(2 * n);
    pu_.resize(2 * n);
    pv_.resize(2 * n);
    ps_.resize(2 * n);
  }

  // out = A x (transpose: A^T x) for real A and complex x, through the real/imag parts.
  void apply(const Mat& A, const CVec& x, bool transpose, CVec& out) {
    xr_ = x.real();
    xi_ = x.imag();
    if (transpose) {
      tr_.noalias() = A.transpose() * xr_;
      ti_.noalias() = A.transpose() * xi_;
    } else {
      tr_.noalias() = A * xr_;
      ti_.noalias() = A * xi_;
    }
    out.real() = tr_;
    out.imag() = ti_;
  }

  // Normwise backward error of (z, x) for Q (or of y for Q^H: transpose with conj(z)).
  double backward_error(Complex z, bool infinite, const CVec& x, bool left) {
    const double nx = x.norm();
    if (!(nx > 0) || !std::isfinite(nx)) return kInf;
    double num, den;
    if (infinite) {
      apply(M_, x, left, ax_);
      num = ax_.norm();
      den = normM_ * nx;
    } else {
      const Complex s = left ? std::conj(z) : z;  // Q(z)^H y = Q(conj z)^T y
      apply(M_, x, left, ax_);
      apply(D_, x, left, bx_);
      apply(K_, x, left, cx_);
      const double az = std::abs(s);
      if (az <= 1.0) {
        res_ = cx_ + s * (bx_ + s * ax_);
        den = (az * az * normM_ + az * normD_ + normK_) * nx;
      } else {
        const Complex w = 1.0 / s;
        const double aw = std::abs(w);
        res_ = ax_ + w * (bx_ + w * cx_);
        den = (normM_ + aw * normD_ + aw * aw * normK_) * nx;
      }
      num = res_.norm();
    }
    if (den == 0) return num == 0 ? 0.0 : kInf;
    return num / den;
  }

  // x <- A^{-T} x for the real LU P A = L U (A^T = U^T L^T P): x real, `tmp` scratch.
  static void solve_transposed(const Eigen::PartialPivLU<Mat>& lu, Vec& x, Vec& tmp) {
    lu.matrixLU().template triangularView<Eigen::Upper>().transpose().solveInPlace(x);
    lu.matrixLU().template triangularView<Eigen::UnitLower>().transpose().solveInPlace(x);
    tmp.noalias() = lu.permutationP().transpose() * x;
    x = tmp;
  }

  // The left eigenvector of finite eigenvalue raw_[r] from the companion's eigendecomposition,
  // into y_ (unit norm); false if it is not accurate (backward error above
  // kQepRefineBackwardError) or not finite. With C P = P Λ (P the real pseudo-eigenvectors of
  // the balanced companion, Λ block diagonal), the rows of P^{-1} are left (pseudo-)vectors:
  // rows u, v of a pair (a ± ib) give w^H = u ∓ i v, and w^H C = ζ w^H for the scaled companion
  // [[0, E], [-M^{-1}K/γ², -M^{-1}D/γ]] gives y^H Q(z) = 0 with y = M^{-T} w₂ (w₂ the bottom
  // half of w, z = γζ). One transposed solve with the LU of P per row and one with the LU of M.
  bool left_from_companion(int r, Complex z) {
    const Index n = cap_, N = 2 * n;
    const double im = es_->eigenvalues()[r].imag();
    const Index ru = im >= 0 ? r : r - 1;  // the real-part row of the pair (or the real root)
    auto inverse_row = [&](Index row, Vec& out) {
      out.setZero();
      out[row] = 1.0;
      solve_transposed(*plu_, out, ps_);
    };
    inverse_row(ru, pu_);
    if (im != 0) {
      inverse_row(ru + 1, pv_);
    } else {
      pv_.setZero();
    }
    const double sgn = im > 0 ? 1.0 : (im < 0 ? -1.0 : 0.0);
    // w = conj(w^H)^T: real part u, imaginary part ±v (w^H = u − i v for the +imag member);
    // the unbalanced row is (row of P^{-1}) / bal; y = M^{-T} w₂ by parts
    xr_ = pu_.tail(n).cwiseQuotient(bal_.tail(n));
    xi_ = (sgn * pv_.tail(n)).cwiseQuotient(bal_.tail(n));
    solve_transposed(*lu_, xr_, tr_);
    solve_transposed(*lu_, xi_, ti_);
    y_.real() = xr_;
    y_.imag() = xi_;
    if (!normalize(y_)) return false;
    (void)N;
    return backward_error(z, false, y_, true) <= kQepRefineBackwardError;
  }

  // Complex LU of Q(z) (or of M for an infinite eigenvalue); tiny pivots lifted to eps||Q||.
  void factor(Complex z, bool infinite) {
    if (infinite) {
      Qc_.real() = M_;
      Qc_.imag().setZero();
    } else {
      const double a = z.real(), b = z.imag();
      Qc_.real() = (a * a - b * b) * M_ + a * D_ + K_;
      Qc_.imag() = (2.0 * a * b) * M_ + b * D_;
    }
    double tiny = kEps * Qc_.norm();
    if (!(tiny > 0)) tiny = std::numeric_limits<double>::min();
    luc_->compute(Qc_);
    LUc_ = luc_->matrixLU();
    for (Index i = 0; i < cap_; ++i) {
      const Complex u = LUc_(i, i);
      const double au = std::abs(u);
      if (!(au >= tiny)) LUc_(i, i) = (au > 0 && std::isfinite(au)) ? u * (tiny / au) : Complex(tiny, 0);
    }
  }
  // x <- Q^{-1} x  (P Q = L U)
  void solve_right(CVec& x) {
    w_.noalias() = luc_->permutationP() * x;
    LUc_.template triangularView<Eigen::UnitLower>().solveInPlace(w_);
    LUc_.template triangularView<Eigen::Upper>().solveInPlace(w_);
    x = w_;
  }
  // y <- Q^{-H} y  (Q^H = U^H L^H P)
  void solve_left(CVec& y) {
    w_ = y;
    LUc_.template triangularView<Eigen::Upper>().adjoint().solveInPlace(w_);
    LUc_.template triangularView<Eigen::UnitLower>().adjoint().solveInPlace(w_);
    y.noalias() = luc_->permutationP().transpose() * w_;
  }
  static bool normalize(CVec& x) {
    const double nx = x.norm();
    if (!(nx > 0) || !std::isfinite(nx)) return false;
    x /= nx;
    return true;
  }
  // unit norm, largest-modulus entry real positive
  static void normalize_phase(CVec& x) {
    // the largest |x_i| by |x_i|² (no hypot per entry); by |x_i| when a square overflows
    Index j = 0;
    double best2 = -1;
    for (Index i = 0; i < x.size(); ++i)
      if (std::norm(x[i]) > best2) {
        best2 = std::norm(x[i]);
        j = i;
      }
    if (!(best2 < std::numeric_limits<double>::infinity())) {
      double b = -1;
      for (Index i = 0; i < x.size(); ++i)
        if (std::abs(x[i]) > b) {
          b = std::abs(x[i]);
          j = i;
        }
    }
    const double best = std::abs(x[j]);
    if (best > 0) x *= std::conj(x[j]) / best;
    normalize(x);
    x[j] = Complex(x[j].real(), 0.0);
  }
  void start_vector(CVec& x) const {  // fixed, generic start for inverse iteration
    for (Index i = 0; i < x.size(); ++i)
      x[i] = Complex(1.0 + 0.37 * std::sin(1.0 + 2.0 * static_cast<double>(i)),
                     0.29 * std::cos(3.0 * static_cast<double>(i)));
  }

  // Linearisation eigenvector of raw eigenvalue r (un-balanced), into lin_.
  void linearisation_vector(QepMethod method, int r) {
    if (method == QepMethod::Companion) {
      const Mat& P = es_->pseudoEigenvectors();
      const double im = es_->eigenvalues()[r].imag();
      if (im > 0) {
        lin_.real() = P.col(r);
        lin_.imag() = P.col(r + 1);
      } else if (im < 0) {
        lin_.real() = P.col(r - 1);
        lin_.imag() = -P.col(r);
      } else {
        lin_.real() = P.col(r);
        lin_.imag().setZero();
      }
      lin_ = lin_.cwiseProduct(bal_.template cast<Complex>());
    } else {
      lin_ = V_.col(r);
    }
  }

  void compute_vectors(QepMethod method, bool want_right, bool want_left) {
    reserve_vector_work();
    const Index n = cap_, N = 2 * n;
    const bool cond = want_right && want_left;
    if (want_right) {
      result_.right.resize(n, N);
      result_.backward_error.resize(N);
    } else {
      result_.right.resize(0, 0);
      result_.backward_error.resize(0);
    }
    if (want_left)
      result_.left.resize(n, N);
    else
      result_.left.resize(0, 0);
    if (cond)
      result_.condition.resize(N);
    else
      result_.condition.resize(0);
    // left vectors from the companion's pseudo-eigenvectors (left_from_companion) when the
    // eigendecomposition computed them; inverse iteration on Q(z)^H otherwise, and for a vector
    // that is not accurate
    const bool schur_left = want_left && want_right && method == QepMethod::Companion;
    if (schur_left) plu_->compute(es_->pseudoEigenvectors());

    for (Index k = 0; k < N; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      if (conj_out_[ku]) {  // the -imag member: exact conjugate of column k-1
        if (want_right) {
          result_.right.col(k) = result_.right.col(k - 1).conjugate();
          result_.backward_error[k] = result_.backward_error[k - 1];
        }
        if (want_left) result_.left.col(k) = result_.left.col(k - 1).conjugate();
        if (cond) result_.condition[k] = result_.condition[k - 1];
        continue;
      }
      const int r = order_[ku];
      const bool infinite = inf_[static_cast<std::size_t>(r)] != 0;
      const Complex z = raw_[r];
      bool factored = false;
      double be = kInf;
      if (want_right) {
        linearisation_vector(method, r);
        // Higham–Li–Tisseur: the block of v = [x; z x] with the smaller backward error.
        x_ = lin_.tail(n);
        double be_bottom = backward_error(z, infinite, x_, false);
        if (!infinite) {
          xb_ = lin_.head(n);
          const double be_top = backward_error(z, infinite, xb_, false);
          if (be_top <= be_bottom || !(be_bottom < kInf)) {
            x_ = xb_;
            be_bottom = be_top;
          }
        }
        be = be_bottom;
        if (!(be <= kQepRefineBackwardError)) {
          factor(z, infinite);
          factored = true;
          if (!(be < kInf)) start_vector(x_);
          xb_ = x_;  // iterate on xb_, keep the best in x_
          for (int step = 0; step < 2 && !(be <= kQepRefineBackwardError); ++step) {
            solve_right(xb_);
            if (!normalize(xb_)) break;
            const double be2 = backward_error(z, infinite, xb_, false);
            if (be2 < be) {
              x_ = xb_;
              be = be2;
            }
          }
        }
        normalize_phase(x_);
        be = backward_error(z, infinite, x_, false);
        result_.right.col(k) = x_;
        result_.backward_error[k] = be;
      }
      if (want_left && schur_left && !infinite && left_from_companion(r, z)) {
        normalize_phase(y_);
        result_.left.col(k) = y_;
      } else if (want_left) {
        if (!factored) factor(z, infinite);
        if (want_right)
          y_ = x_.conjugate();
        else
          start_vector(y_);
        for (int step = 0; step < 3; ++step) {
          solve_left(y_);
          if (!normalize(y_)) {
            start_vector(y_);
            continue;
          }
          if (step >= 1 && backward_error(z, infinite, y_, true) <= kQepRefineBackwardError) break;
        }
        normalize_phase(y_);
        result_.left.col(k) = y_;
      }
      if (cond) result_.condition[k] = condition_number(z, infinite);
    }
  }

  // Tisseur (2000): (|z|²||M|| + |z|||D|| + ||K||) ||y|| ||x|| / (|z| |y^H (2zM + D) x|),
  // with x_, y_ of unit norm; divided through by |z|² when |z| > 1.
  double condition_number(Complex z, bool infinite) {
    const double az = std::abs(z);
    if (infinite || az == 0) return kInf;
    apply(M_, x_, false, ax_);
    apply(D_, x_, false, bx_);
    double num, den;
    if (az <= 1.0) {
      res_ = (2.0 * z) * ax_ + bx_;
      num = az * az * normM_ + az * normD_ + normK_;
      den = az * std::abs(y_.dot(res_));
    } else {
      res_ = 2.0 * ax_ + bx_ / z;
      num = normM_ + normD_ / az + normK_ / (az * az);
      den = std::abs(y_.dot(res_));
    }
    if (!(den > 0)) return kInf;
    return num / den;
  }

  // ------------------------------------------------------------------ state
  Index cap_ = -1;
  bool has_md_ = false;
  Mat M_, D_, K_, MinvD_;
  double normM_ = 0, normD_ = 0, normK_ = 0, rcond_ = 0, gamma_ = 1, delta_ = 1;
  std::optional<Eigen::PartialPivLU<Mat>> lu_;
  detail::RcondWork rcw_;
  Mat C_;
  Vec bal_;
  std::optional<Eigen::EigenSolver<Mat>> es_;
  Mat A_, B_;
  std::optional<Eigen::GeneralizedEigenSolver<Mat>> ges_;
  CMat V_;
  CVec raw_;
  std::vector<unsigned char> inf_, conj_out_;
  std::vector<int> partner_, items_, order_;
  walker::detail::lazy_t<QepResult, Lazy> result_;
  // eigenvector workspace (allocated on first use)
  Vec xr_, xi_, tr_, ti_;
  CVec ax_, bx_, cx_, res_, x_, xb_, y_, w_, lin_;
  CMat Qc_, LUc_;
  std::optional<Eigen::PartialPivLU<CMat>> luc_;
  std::optional<Eigen::PartialPivLU<Mat>> plu_;  // LU of the companion's pseudo-eigenvectors
  Vec pu_, pv_, ps_;
};

template <class Lazy>
void BasicQuadraticEigenSolver<Lazy>::reserve(Index n) {
  if (n == cap_) return;
  const Index N = 2 * n;
  M_.resize(n, n);
  D_.resize(n, n);
  K_.resize(n, n);
  MinvD_.resize(n, n);
  lu_.emplace(n);  // (emplace: assigning a sized Eigen decomposition trips -Wmaybe-uninitialized)
  rcw_.reserve(n);
  C_.resize(N, N);
  bal_.resize(N);
  es_.emplace(N);
  ges_.reset();
  luc_.reset();
  raw_.resize(N);
  inf_.assign(static_cast<std::size_t>(N), 0);
  partner_.assign(static_cast<std::size_t>(N), -1);
  items_.reserve(static_cast<std::size_t>(N));
  order_.assign(static_cast<std::size_t>(N), 0);
  conj_out_.assign(static_cast<std::size_t>(N), 0);
  result_.values.resize(N);
  cap_ = n;
  has_md_ = false;
}

template <class Lazy>
void BasicQuadraticEigenSolver<Lazy>::set_mass_damping(const MatrixRef& M, const MatrixRef& D) {
  set_mass_damping_impl(M, D, "QuadraticEigenSolver::set_mass_damping");
}

template <class Lazy>
const QepResult& BasicQuadraticEigenSolver<Lazy>::compute_stiffness(const MatrixRef& K,
                                                                   const QepOptions& opts) {
  const char* where = "QuadraticEigenSolver::compute_stiffness";
  require_md(where);
  check_stiffness(K, where, "K");
  K_ = K;
  return run(opts, where);
}

template <class Lazy>
const QepResult& BasicQuadraticEigenSolver<Lazy>::compute_affine(const MatrixRef& K0,
                                                                const MatrixRef& K1, double k,
                                                                const QepOptions& opts) {
  return compute_affine_impl(K0, K1, k, opts, "QuadraticEigenSolver::compute_affine");
}

template <class Lazy>
const QepResult& BasicQuadraticEigenSolver<Lazy>::compute_affine(const MatrixRef& M,
                                                                const MatrixRef& D,
                                                                const MatrixRef& K0,
                                                                const MatrixRef& K1, double k,
                                                                const QepOptions& opts) {
  const char* where = "QuadraticEigenSolver::compute_affine";
  if (!same_mass_damping(M, D)) set_mass_damping_impl(M, D, where);
  return compute_affine_impl(K0, K1, k, opts, where);
}

template <class Lazy>
const QepResult& BasicQuadraticEigenSolver<Lazy>::compute(const MatrixRef& M, const MatrixRef& D,
                                                         const MatrixRef& K,
                                                         const QepOptions& opts) {
  return compute_impl(M, D, K, opts, "QuadraticEigenSolver::compute");
}

/// The QEP workspace (see BasicQuadraticEigenSolver).
using QuadraticEigenSolver = BasicQuadraticEigenSolver<>;

/// Eigenvalues (and, per opts, eigenvectors, backward errors, condition numbers) of
/// Q(z) = z²M + zD + K for real n x n M, D, K (n >= 1). Throws DimensionError (non-square,
/// empty or mismatched sizes) / InvalidArgument (NaN or Inf entries) naming 'M', 'D' or 'K';
/// NumericalError if the QR/QZ iteration fails, if the polynomial is singular
/// (det Q ≡ 0) or if QepMethod::Companion is forced with a singular M.
template <class Lazy = void>
QepResult quadratic_eigen(const Eigen::Ref<const Eigen::MatrixXd>& M,
                          const Eigen::Ref<const Eigen::MatrixXd>& D,
                          const Eigen::Ref<const Eigen::MatrixXd>& K, const QepOptions& opts = {}) {
  BasicQuadraticEigenSolver<Lazy> s;
  s.compute_impl(M, D, K, opts, "quadratic_eigen");
  return std::move(s.result_);
}

WALKER_INSTANCE(linalg_quadratic_eigen, class BasicQuadraticEigenSolver<void>)
WALKER_INSTANCE(linalg_quadratic_eigen,
                QepResult quadratic_eigen<>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                            const Eigen::Ref<const Eigen::MatrixXd>&,
                                            const Eigen::Ref<const Eigen::MatrixXd>&,
                                            const QepOptions&))

}  // namespace walker::linalg
