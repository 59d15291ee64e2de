// walker/locus/root_locus.hpp — root locus of an affine QEP family (locus/affine_qep.hpp) on a
// given grid p_0 < p_1 < ... (or strictly decreasing), with the roots sorted into BRANCHES: column
// b of RootLocus::roots is one root followed continuously in p.
//
// Method
//  * Per grid point: the 2n roots with right and left eigenvectors (linalg::QuadraticEigenSolver,
//    one solver per thread) and the first-order sensitivities dz/dp of (L1)
//      dz/dp = −vᴴ(z² M1 + z D1 + K1)u / vᴴ(2zM + D)u.
//    A sensitivity is declared unreliable (stored as NaN) when |vᴴ(2zM + D)u| <=
//    kSlopeGuard (2|z| ||M|| + ||D||) (unit u, v: a (near-)multiple eigenvalue, whose left vector
//    is not unique) or for an infinite root.
//  * Predictor (T1): z_pred,b = z_b(p_{i-1}) + (p_i − p_{i-1}) dz_b/dp, the secant of the last
//    step when the sensitivity is unreliable, 0 (constant predictor) at the first step. The
//    assignment (T2) and its certificate (A5) use this predictor with the curvature term
//    h² c_b / 2 added where the branch has a previous point (c_b from the quadratic through the
//    previous value and the current value and slope: a second-order predictor).
//  * Corrector (T2): optimal assignment (linalg::optimal_assignment, Hungarian; never greedy) of
//    branches to the new roots with the cost
//      c(b, j) = |w_j − z_pred,b| / (|z_pred,b| + s0) + vector_weight (1 − |u_bᴴ û_j|),
//    u_b the branch's previous (unit) right eigenvector, û_j the new ones, s0 = 1e-8 max|w| + tiny
//    (relative distance: roots of very different size do not compete; the eigenvector term
//    separates crossing roots of decoupled modes, where the positions alone are ambiguous).
//    The eigenvector term is dropped (T5) where a vector is not determined by its root: for a
//    new root j that is (near-)multiple, and for a branch whose stored vector is older than its
//    previous point (multiple for two points or more: a persistently repeated root, e.g. of
//    symmetric legs, whose vectors are an arbitrary basis of the eigenspace and near a collision
//    may correlate better with the other root's than with its own).
//    Infinite roots are matched among themselves (finite-infinite pairs cost kBigCost).
//  * (Near-)multiple roots (T4): a root within kMultipleTol (|z_j| + |z_k|) of another one
//    (an exact crossing met at a grid point, a collision, the repeated redistribution roots of
//    hexapod.md §5.1) has no unique eigenvector and (L1) does not apply: its sensitivity is
//    NaN (the predictor takes the secant of the branch's last step) and the branch keeps the
//    eigenvector of its last simple point.
//  * Predictor error (T3): RootLocus::predictor_error(i, b) = |z_pred − z_b(p_i)| of the
//    first-order predictor (T1) (on a grid: the largest over the internal steps that led from
//    p_{i-1} to p_i), and per column max_i of it / (1 + |z_b(p_i)|) (the adaptive step
//    criterion, locus/adaptive.hpp).
//  * Grid points are output points, not steps (T7): from p_{i-1} to p_i the branches are
//    continued by as many internal steps as the predictor and the separation of the roots
//    need, each one accepted by the rule of the adaptive sweep (locus/step_rule.hpp: (A1) with
//    LocusOptions::sweep_tol, and the certified assignment (A5)); a step is retried smaller
//    until its assignment is certified, and one that cannot be certified at
//    LocusOptions::min_step raises NumericalError naming p. RootLocus::internal_steps counts
//    the accepted steps (n_p − 1 when every grid step is certified as it stands).
//  * Fast step on grids (T6; LocusOptions::vectors = false): the points are solved for their
//    values only (in parallel); the predictor extrapolates each branch through its last three
//    points (quadratic; linear at the second point) and each branch takes its nearest new
//    root. The step to p_i is accepted in one go when these choices are a permutation and (A5)
//    certifies it with the error radius |quadratic − linear extrapolation| per branch (no
//    eigenvectors, no collision groups): then every branch's root is kMargin times nearer to its
//    prediction than any other candidate, so the choice IS the optimal assignment (T2) of the
//    distance cost and no eigenvector could change it. Otherwise (crossings, collisions, coarse
//    grids) the interval is continued by internal steps with eigenvectors (T7): its start
//    re-solved with eigenvectors and matched to the branches, then (T1)–(T5) and (A5) per step.
//    RootLocus::slope is NaN at points reached by the fast step.
//  * Parallelism: the eigenproblems of the grid points are solved in chunks on a std::thread
//    pool (LocusOptions::threads, 0 = std::thread::hardware_concurrency()), each thread with its
//    own solver; the tracking pass, with its internal steps, is sequential afterwards. Every
//    point is solved by the same deterministic code from the same inputs, so the result is bit
//    for bit independent of the thread count (tested).
#pragma once

#include <walker/detail/parallel_for.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/locus/affine_qep.hpp>
#include <walker/locus/qep_callback.hpp>
#include <walker/locus/step_rule.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstddef>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

namespace walker::locus {

/// Options of root_locus(), root_locus_adaptive() and the crossing/stability functions.
struct LocusOptions {
  /// Worker threads for the eigenproblems of a grid (and the crossing refinements);
  /// 0 = std::thread::hardware_concurrency(). Results do not depend on it.
  unsigned threads = 0;
  /// Weight of the eigenvector term (1 − |u_prevᴴ u|) in the assignment cost (T2); >= 0.
  double vector_weight = 1.0;
  /// QEP method per point (linalg::QepMethod).
  linalg::QepMethod method = linalg::QepMethod::Auto;
  /// Grid sweeps: eigenvectors and sensitivities (L1) at every point (tracking by (T1)–(T5) at
  /// every step, RootLocus::slope everywhere). Default: values only, with the fast step (T6)
  /// and internal steps with vectors (T7) wherever (T6) is not certified.
  bool vectors = false;
  // ---- steps of the adaptive sweep (locus/adaptive.hpp) and internal steps of a grid (T7);
  // 0 = default, given as a fraction of the span |pmax − pmin| (a grid: |p_last − p_0|)
  double initial_step = 0;  ///< adaptive: first step; default span / 64
  double max_step = 0;      ///< largest step; default span / 8
  double min_step = 0;      ///< smallest step: accepted there even above tolerance, but never
                            ///< uncertified (NumericalError); default 1e-10 span
  double event_step = 0;    ///< adaptive: steps with a Re z sign change or a real-axis
                            ///< collision are halved down to this width; default 1e-3 span
  /// adaptive: NumericalError beyond this many points; a grid: beyond this many internal steps
  /// in addition to the grid's own
  std::size_t max_points = 200000;
  // ---- crossings (locus/crossings.hpp)
  double sweep_tol = 1e-2;       ///< tolerance (A1) of the adaptive sweep that brackets
                                 ///< crossings (its events (A2), (A4) split every bracket
                                 ///< apart), and of the internal steps of a grid (T7)
  double crossing_rtol = 1e-12;  ///< |Δp| <= crossing_rtol max(|p|, 1e-3 span) at the end
  int max_refine_iterations = 200;
};

/// Branches of the roots on a grid.
struct RootLocus {
  Eigen::VectorXd p;                    ///< the grid (n_p)
  Eigen::MatrixXcd roots;               ///< n_p x 2n; column b = branch b (continuous in p)
  Eigen::MatrixXcd slope;               ///< dz/dp by (L1) per root; NaN where unreliable
  Eigen::MatrixXd predictor_error;      ///< |z_pred − z| per step (T3); row 0 is 0
  Eigen::VectorXd max_predictor_error;  ///< per column: max_i predictor_error / (1 + |z|)
  /// steps accepted at min_step although above tolerance (A1)
  Eigen::Index forced_steps = 0;
  /// rejected trial steps (tolerance, certification (A5), event refinement; on a grid also the
  /// fast steps (T6) that were not certified)
  Eigen::Index rejected_steps = 0;
  /// accepted continuation steps from p_0 to p_last: adaptive n_p − 1; a grid n_p − 1 plus the
  /// internal steps between its points (T7)
  Eigen::Index internal_steps = 0;
};

namespace detail {

inline constexpr double kSlopeGuard = 1e-8;
inline constexpr double kBigCost = 1e12;
inline constexpr double kDistCap = 1e9;

inline Complex complex_nan() {
  return Complex(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
}

/// One solved point: roots (solver order), sensitivities (L1), unit right eigenvectors, and
/// which roots are (near-)multiple (T4).
struct PointData {
  double p = 0;
  Eigen::VectorXcd z, slope;
  Eigen::MatrixXcd U;
  std::vector<char> multiple;
};

/// Solves Q(·; p) with vectors and sensitivities, for an AffineQep or a QepCallback. One per
/// thread.
template <class Lazy = void>
class BasicPointSolver {
 public:
  BasicPointSolver(const AffineQep& q, linalg::QepMethod method);
  BasicPointSolver(const QepCallback& f, linalg::QepMethod method) : f_(&f), fixed_(false) {
    init(method);
  }

  /// Roots at p; with vectors: also U and the sensitivities (L1).
  void solve(double p, PointData& out, bool vectors = true);

 private:
  void init(linalg::QepMethod method) {
    opts_.method = method;
    opts_.eigenvectors = true;
    opts_.left_eigenvectors = true;
    vopts_.method = method;
  }
  void evaluate_callback(double p) {
    const Eigen::Index n = f_->n;
    for (Eigen::MatrixXd* m : {&pt_.M, &pt_.D, &pt_.K, &pt_.dM, &pt_.dD, &pt_.dK}) m->resize(n, n);
    evaluate(*f_, p, pt_);
  }

  const AffineQep* q_ = nullptr;
  const QepCallback* f_ = nullptr;
  bool fixed_;
  bool md_set_ = false;
  linalg::QepOptions opts_, vopts_;
  linalg::QuadraticEigenSolver solver_;
  Eigen::MatrixXd M_, D_, K_;
  QepPoint pt_;
  Eigen::MatrixXcd MU_, DU_, K1U_, M1U_, D1U_;
};
using PointSolver = BasicPointSolver<>;

template <class Lazy>
BasicPointSolver<Lazy>::BasicPointSolver(const AffineQep& q, linalg::QepMethod method)
    : q_(&q), fixed_(has_fixed_mass_damping(q)) {
  init(method);
}

template <class Lazy>
void BasicPointSolver<Lazy>::solve(double p, PointData& out, bool vectors) {
  const linalg::QepOptions& o = vectors ? opts_ : vopts_;
  const Eigen::MatrixXd *M1 = nullptr, *D1 = nullptr, *K1 = nullptr;
  const linalg::QepResult* r;
  if (f_) {
    evaluate_callback(p);
    r = &solver_.compute(pt_.M, pt_.D, pt_.K, o);
    M1 = &pt_.dM;
    D1 = &pt_.dD;
    K1 = &pt_.dK;
  } else {
    const AffineQep& q = *q_;
    K_ = q.K0 + p * q.K1;
    if (fixed_) {
      if (!md_set_) {
        solver_.set_mass_damping(q.M0, q.D0);
        md_set_ = true;
      }
      r = &solver_.compute_stiffness(K_, o);
    } else {
      M_ = q.M0 + p * q.M1;
      D_ = q.D0 + p * q.D1;
      r = &solver_.compute(M_, D_, K_, o);
      M1 = &q.M1;
      D1 = &q.D1;
    }
    K1 = &q.K1;
  }
  out.p = p;
  out.z = r->values;
  if (!vectors) return;
  out.U = r->right;
  const Eigen::MatrixXd& M = f_ ? pt_.M : (fixed_ ? q_->M0 : M_);
  const Eigen::MatrixXd& D = f_ ? pt_.D : (fixed_ ? q_->D0 : D_);
  const Eigen::Index N = out.z.size();
  out.slope.resize(N);
  MU_.noalias() = M.cast<Complex>() * out.U;
  DU_.noalias() = D.cast<Complex>() * out.U;
  K1U_.noalias() = K1->cast<Complex>() * out.U;
  if (M1) {
    M1U_.noalias() = M1->cast<Complex>() * out.U;
    D1U_.noalias() = D1->cast<Complex>() * out.U;
  }
  const double nM = M.norm(), nD = D.norm();
  out.multiple.assign(static_cast<std::size_t>(N), 0);
  for (Eigen::Index j = 0; j < N; ++j)  // (T4)
    for (Eigen::Index k = j + 1; k < N; ++k)
      if (finite(out.z[j]) && finite(out.z[k]) &&
          cabs(out.z[j] - out.z[k]) <=
              kMultipleTol * (cabs(out.z[j]) + cabs(out.z[k])) + 1e-300) {
        out.multiple[static_cast<std::size_t>(j)] = 1;
        out.multiple[static_cast<std::size_t>(k)] = 1;
      }
  for (Eigen::Index j = 0; j < N; ++j) {
    const Complex z = out.z[j];
    if (out.multiple[static_cast<std::size_t>(j)]) {
      out.slope[j] = complex_nan();
      continue;
    }
    if (j > 0 && z.imag() < 0 && z == std::conj(out.z[j - 1])) {  // exact conjugate partner
      out.slope[j] = std::conj(out.slope[j - 1]);
      continue;
    }
    if (!finite(z)) {
      out.slope[j] = complex_nan();
      continue;
    }
    const auto v = r->left.col(j);
    const Complex den = v.dot((2.0 * z) * MU_.col(j) + DU_.col(j));  // vᴴ(2zM + D)u
    Complex num = v.dot(K1U_.col(j));                                 // vᴴ(z²M1 + zD1 + K1)u
    if (M1) num += v.dot((z * z) * M1U_.col(j) + z * D1U_.col(j));
    const double guard = kSlopeGuard * (2.0 * std::abs(z) * nM + nD);
    const Complex s = -num / den;
    out.slope[j] = (std::abs(den) > guard && finite(s)) ? s : complex_nan();
  }
}

/// Branch state and the predictor–corrector step (T1)–(T3).
template <class Lazy = void>
class BasicTracker {
 public:
  explicit BasicTracker(double vector_weight = 1.0) : vw_(vector_weight) {}

  /// Branches = the roots of d in solver order.
  void start(const PointData& d);

  /// The branch values one point before the current one (the secant predictor's second point).
  void set_previous(double p, const Eigen::VectorXcd& z) {
    pprev_ = p;
    zprev_ = z;
    has_prev_ = true;
  }

  const Eigen::VectorXcd& values() const { return z_; }
  const Eigen::VectorXcd& slopes() const { return s_; }
  /// The current unit right eigenvectors, column b for branch b (those of the last point, also
  /// of (near-)multiple roots: a basis of their eigenspace).
  const Eigen::MatrixXcd& vectors() const { return Ucur_; }
  double p() const { return p_; }

  /// Predicted branch values at p_new (T1).
  void predict(double p_new, Eigen::VectorXcd& zp) const;

  /// The prediction of the assignment (T1 with the curvature term) at p_new.
  void predict_assignment(double p_new, Eigen::VectorXcd& zp) const;

  /// The assignment prediction of the last assign() (for the certificate (A5)).
  const Eigen::VectorXcd& assignment_prediction() const { return zq_; }

  /// Corrector (T2): perm[b] = index in d of branch b; err[b] = |z_pred − z| (T3), 0 for
  /// infinite–infinite. Returns max_b err[b] / (1 + |z_b|) over finite branches.
  double assign(const PointData& d, std::vector<Eigen::Index>& perm, Eigen::VectorXd& err);

  /// Move the branches to d with the assignment perm.
  void advance(const PointData& d, const std::vector<Eigen::Index>& perm);

 private:
  double vw_;
  double p_ = 0, pprev_ = 0;
  bool has_prev_ = false;
  Eigen::VectorXcd z_, s_, zprev_, zp_, zq_;
  Eigen::MatrixXcd U_, Ucur_, corr_;
  Eigen::MatrixXd cost_;
  std::vector<int> age_;  // points since U_.col(b) was refreshed, capped at 2 (T5)
};
using Tracker = BasicTracker<>;

template <class Lazy>
void BasicTracker<Lazy>::start(const PointData& d) {
  p_ = d.p;
  z_ = d.z;
  s_ = d.slope;
  U_ = d.U;
  Ucur_ = d.U;
  age_.assign(static_cast<std::size_t>(d.z.size()), 0);
  for (std::size_t b = 0; b < age_.size(); ++b)
    if (d.multiple[b]) age_[b] = 2;  // never seen simple (T5)
  has_prev_ = false;
}

template <class Lazy>
void BasicTracker<Lazy>::predict(double p_new, Eigen::VectorXcd& zp) const {
  const double h = p_new - p_;
  const Eigen::Index N = z_.size();
  zp.resize(N);
  for (Eigen::Index b = 0; b < N; ++b) {
    Complex s = s_[b];
    if (!finite(s)) s = (has_prev_ && finite(z_[b]) && finite(zprev_[b]))
                            ? (z_[b] - zprev_[b]) / (p_ - pprev_)
                            : Complex(0.0, 0.0);
    zp[b] = finite(z_[b]) ? z_[b] + h * s : z_[b];
  }
}

template <class Lazy>
void BasicTracker<Lazy>::predict_assignment(double p_new, Eigen::VectorXcd& zp) const {
  predict(p_new, zp);
  if (!has_prev_) return;
  const double h = p_new - p_, t = pprev_ - p_;
  for (Eigen::Index b = 0; b < z_.size(); ++b) {
    const Complex s = s_[b];
    if (!finite(s) || !finite(z_[b]) || !finite(zprev_[b])) continue;
    // q(τ) = z + s τ + c τ² / 2 through the previous value: q(t) = zprev
    const Complex c = 2.0 * (zprev_[b] - z_[b] - s * t) / (t * t);
    const Complex q = zp[b] + 0.5 * h * h * c;
    if (finite(q)) zp[b] = q;
  }
}

template <class Lazy>
double BasicTracker<Lazy>::assign(const PointData& d, std::vector<Eigen::Index>& perm,
                                  Eigen::VectorXd& err) {
  const Eigen::Index N = z_.size();
  require<DimensionError>(d.z.size() == N, "locus tracking: the number of roots changed (",
                          N, " -> ", d.z.size(), ")");
  predict(d.p, zp_);
  predict_assignment(d.p, zq_);
  double wmax = 0;
  for (Eigen::Index j = 0; j < N; ++j)
    if (finite(d.z[j])) wmax = std::max(wmax, cabs(d.z[j]));
  const double s0 = 1e-8 * wmax + 1e-300;
  corr_.noalias() = U_.adjoint() * d.U;  // u_bᴴ û_j (unit vectors)
  cost_.resize(N, N);
  for (Eigen::Index j = 0; j < N; ++j) {
    const bool fj = finite(d.z[j]);
    for (Eigen::Index b = 0; b < N; ++b) {
      const bool fb = finite(zq_[b]);
      const bool vec_ok = !d.multiple[static_cast<std::size_t>(j)] &&
                          age_[static_cast<std::size_t>(b)] <= 1;  // (T5)
      const double vec = vec_ok ? vw_ * std::max(0.0, 1.0 - cabs(corr_(b, j))) : 0.0;
      if (fb && fj) {
        const double dist = cabs(d.z[j] - zq_[b]) / (cabs(zq_[b]) + s0);
        cost_(b, j) = std::min(dist, kDistCap) + vec;
      } else if (!fb && !fj) {
        cost_(b, j) = vec;
      } else {
        cost_(b, j) = kBigCost;
      }
    }
  }
  perm = linalg::optimal_assignment(cost_);
  err.resize(N);
  double emax = 0;
  for (Eigen::Index b = 0; b < N; ++b) {
    const Complex w = d.z[perm[static_cast<std::size_t>(b)]];
    if (finite(w) && finite(zp_[b])) {
      err[b] = cabs(w - zp_[b]);
      emax = std::max(emax, err[b] / (1.0 + cabs(w)));
    } else {
      err[b] = finite(w) == finite(zp_[b]) ? 0.0 : std::numeric_limits<double>::infinity();
      if (!(err[b] == 0)) emax = std::numeric_limits<double>::infinity();
    }
  }
  return emax;
}

template <class Lazy>
void BasicTracker<Lazy>::advance(const PointData& d, const std::vector<Eigen::Index>& perm) {
  zprev_ = z_;
  pprev_ = p_;
  has_prev_ = true;
  const Eigen::Index N = z_.size();
  for (Eigen::Index b = 0; b < N; ++b) {
    const Eigen::Index j = perm[static_cast<std::size_t>(b)];
    z_[b] = d.z[j];
    s_[b] = d.slope[j];
    Ucur_.col(b) = d.U.col(j);
    auto& age = age_[static_cast<std::size_t>(b)];
    if (!d.multiple[static_cast<std::size_t>(j)]) {  // (T4)
      U_.col(b) = d.U.col(j);
      age = 0;
    } else if (age < 2) {
      ++age;
    }
  }
  p_ = d.p;
}

/// (T6): the fast, vector-free grid step. Holds the branch values at the last three points.
template <class Lazy = void>
class BasicFastStep {
 public:
  void start(double p, const Eigen::VectorXcd& z) {
    count_ = 1;
    p_[0] = p;
    z_[0] = z;
  }
  void push(double p, const Eigen::VectorXcd& z) {
    z_[2].swap(z_[1]);
    z_[1].swap(z_[0]);
    p_[2] = p_[1];
    p_[1] = p_[0];
    p_[0] = p;
    z_[0] = z;
    count_ = std::min(count_ + 1, 3);
  }
  double p() const { return p_[0]; }
  const Eigen::VectorXcd& values() const { return z_[0]; }
  bool has_previous() const { return count_ >= 2; }
  double p_previous() const { return p_[1]; }
  const Eigen::VectorXcd& previous() const { return z_[1]; }

  /// Lagrange extrapolation to x through the last min(order + 1, stored) points (order 2:
  /// quadratic).
  void predict(double x, Eigen::VectorXcd& zp, int order = 2) const;

  /// One step to the roots w at x: every branch takes its nearest root (one of a (near-)equal
  /// cluster). false: these are not a permutation. true: perm (branch b -> index in w) and err
  /// (|w − z_pred|) are set, check is (A5) with the error radius |quadratic − linear
  /// extrapolation| per branch (locus/step_rule.hpp; no eigenvectors, no groups) and e is
  /// max_b err_b / (1 + |w|) (A1).
  bool try_step(const Eigen::VectorXcd& w, double x, std::vector<Eigen::Index>& perm,
                Eigen::VectorXd& err, Certifier& certifier, StepCheck& check, double& e);

 private:
  int count_ = 0;
  double p_[3] = {0, 0, 0};
  Eigen::VectorXcd z_[3], zp_, zl_;
  Eigen::VectorXd radius_;
  std::vector<char> used_;
};
using FastStep = BasicFastStep<>;

template <class Lazy>
void BasicFastStep<Lazy>::predict(double x, Eigen::VectorXcd& zp, int order) const {
  const Eigen::Index N = z_[0].size();
  zp.resize(N);
  const int m = std::min(count_, order + 1);
  double w[3] = {1, 0, 0};
  if (m == 2) {
    w[0] = (x - p_[1]) / (p_[0] - p_[1]);
    w[1] = (x - p_[0]) / (p_[1] - p_[0]);
  } else if (m == 3) {
    w[0] = (x - p_[1]) * (x - p_[2]) / ((p_[0] - p_[1]) * (p_[0] - p_[2]));
    w[1] = (x - p_[0]) * (x - p_[2]) / ((p_[1] - p_[0]) * (p_[1] - p_[2]));
    w[2] = (x - p_[0]) * (x - p_[1]) / ((p_[2] - p_[0]) * (p_[2] - p_[1]));
  }
  for (Eigen::Index b = 0; b < N; ++b) {
    Complex z = w[0] * z_[0][b];
    for (int k = 1; k < m; ++k) z += w[k] * z_[static_cast<std::size_t>(k)][b];
    zp[b] = z;
  }
}

template <class Lazy>
bool BasicFastStep<Lazy>::try_step(const Eigen::VectorXcd& w, double x,
                                   std::vector<Eigen::Index>& perm, Eigen::VectorXd& err,
                                   Certifier& certifier, StepCheck& check, double& e) {
  if (count_ < 2) return false;  // a constant predictor has no error estimate
  predict(x, zp_, 2);
  predict(x, zl_, 1);
  const Eigen::Index N = w.size();
  used_.assign(static_cast<std::size_t>(N), 0);
  perm.assign(static_cast<std::size_t>(N), -1);
  err.resize(N);
  radius_.resize(N);
  for (Eigen::Index j = 0; j < N; ++j)
    if (!finite(w[j])) return false;
  e = 0;
  const double fw = root_floor(w);
  for (Eigen::Index b = 0; b < N; ++b) {
    const Complex zp = zp_[b];
    if (!finite(zp)) return false;
    Eigen::Index best = -1;
    double d1 = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < N; ++j) {
      const double dist = cabs(w[j] - zp);
      if (dist < d1) {
        d1 = dist;
        best = j;
      }
    }
    Eigen::Index pick = -1;  // an unused member of best's (near-)multiple cluster
    for (Eigen::Index j = 0; j < N && pick < 0; ++j)
      if ((j == best || near_equal(w[j], w[best], fw)) && !used_[static_cast<std::size_t>(j)])
        pick = j;
    if (pick < 0) return false;
    used_[static_cast<std::size_t>(pick)] = 1;
    perm[static_cast<std::size_t>(b)] = pick;
    err[b] = cabs(w[pick] - zp);
    radius_[b] = cabs(zp - zl_[b]);
    e = std::max(e, err[b] / (1.0 + cabs(w[pick])));
  }
  check = certifier.check(z_[0], zp_, &radius_, w, perm, nullptr, nullptr, false);
  return true;
}

/// (T7) start: d re-ordered so that root b is branch b of the values z (same p; the two
/// solves agree to rounding, matched by optimal assignment on the distance).
template <class = void>
void order_like(const Eigen::VectorXcd& z, PointData& d, Eigen::MatrixXd& cost, PointData& out) {
  const Eigen::Index N = z.size();
  cost.resize(N, N);
  for (Eigen::Index b = 0; b < N; ++b)
    for (Eigen::Index j = 0; j < N; ++j) {
      const bool fb = finite(z[b]), fj = finite(d.z[j]);
      cost(b, j) = (fb && fj) ? std::min(cabs(z[b] - d.z[j]), kDistCap)
                              : (fb == fj ? 0.0 : kBigCost);
    }
  const std::vector<Eigen::Index> perm = linalg::optimal_assignment(cost);
  out.p = d.p;
  out.z.resize(N);
  out.slope.resize(N);
  out.U.resize(d.U.rows(), N);
  out.multiple.assign(static_cast<std::size_t>(N), 0);
  for (Eigen::Index b = 0; b < N; ++b) {
    const Eigen::Index j = perm[static_cast<std::size_t>(b)];
    out.z[b] = d.z[j];
    out.slope[b] = d.slope[j];
    out.U.col(b) = d.U.col(j);
    out.multiple[static_cast<std::size_t>(b)] = d.multiple[static_cast<std::size_t>(j)];
  }
}

/// Workers for `work` independent solves (LocusOptions::threads, 0 = all cores), and the one
/// pool of walker's sweeps (walker/detail/parallel_for.hpp): f(worker, i) for i in [0, n), the
/// exception of the lowest failing index rethrown (deterministic).
inline unsigned resolve_threads(unsigned threads, std::size_t work) {
  return walker::detail::resolve_threads(threads, work, "LocusOptions");
}
using walker::detail::parallel_for_each;

/// The grid must be finite, non-empty and strictly monotone.
template <class = void>
void check_grid(const Eigen::VectorXd& ps, const char* where) {
  require<DimensionError>(ps.size() >= 1, arg_context(where, "ps"), "is empty");
  require_finite(ps, where, "ps");
  if (ps.size() < 2) return;
  const bool up = ps[1] > ps[0];
  for (Eigen::Index i = 1; i < ps.size(); ++i)
    require(up ? ps[i] > ps[i - 1] : ps[i] < ps[i - 1], arg_context(where, "ps"),
            "must be strictly monotone, but ps[", i - 1, "] = ", ps[i - 1], " and ps[", i,
            "] = ", ps[i]);
}

inline void check_options(const LocusOptions& o, const char* where) {
  require(std::isfinite(o.vector_weight) && o.vector_weight >= 0,
          arg_context(where, "options.vector_weight"), "must be finite and >= 0, got ",
          o.vector_weight);
}

/// Initialise the output arrays for n_p points and N roots.
template <class = void>
void init_locus(RootLocus& L, Eigen::Index np, Eigen::Index N) {
  L.p.resize(np);
  L.roots.resize(np, N);
  L.slope.resize(np, N);
  L.predictor_error.setZero(np, N);
  L.max_predictor_error.setZero(N);
}

/// The continuation along a grid (T6), (T7): row by row, sequential (the same steps whatever
/// the thread count that solved the grid points).
template <class Lazy = void>
class BasicGridSweep {
 public:
  BasicGridSweep(const LocusOptions& o, const Eigen::VectorXd& ps, Eigen::Index N,
                 const char* where);

  /// Row 0: the roots d at ps[0] (with eigenvectors when options.vectors).
  void start(const PointData& d, RootLocus& L);

  /// Row `row`: the roots d at ps[row] (with eigenvectors when options.vectors), reached from
  /// the previous row by the fast step (T6) or by internal steps solved by `solver` (T7).
  void step_to(const PointData& d, PointSolver& solver, RootLocus& L, Eigen::Index row);

  /// The step counts into L.
  void finish(RootLocus& L) const {
    L.internal_steps = steps_;
    L.rejected_steps = rejected_;
    L.forced_steps = forced_;
  }

 private:
  void store(RootLocus& L, Eigen::Index row, double p, const Eigen::VectorXcd& z,
             const Eigen::VectorXcd& slope);

  const char* where_;
  bool vectors_;
  double tol_, h_min_, h_max_, h_;
  std::size_t max_extra_;
  Eigen::Index N_, steps_ = 0, rejected_ = 0, forced_ = 0;
  bool have_vectors_ = false;  // the tracker holds the branches at the last row (with vectors)
  Tracker tracker_;
  FastStep fast_;
  Certifier certifier_;
  PointData dprev_, dord_, dnew_;
  Eigen::MatrixXd cost_;
  Eigen::VectorXcd znew_, no_slope_;
  Eigen::VectorXd err_, err_row_;
  std::vector<Eigen::Index> perm_;
};
using GridSweep = BasicGridSweep<>;

template <class Lazy>
BasicGridSweep<Lazy>::BasicGridSweep(const LocusOptions& o, const Eigen::VectorXd& ps,
                                     Eigen::Index N, const char* where)
    : where_(where), vectors_(o.vectors), tol_(o.sweep_tol), max_extra_(o.max_points), N_(N),
      tracker_(o.vector_weight) {
  require(std::isfinite(o.sweep_tol) && o.sweep_tol > 0, arg_context(where, "options.sweep_tol"),
          "must be finite and > 0, got ", o.sweep_tol);
  const double span = ps.size() > 1 ? std::abs(ps[ps.size() - 1] - ps[0]) : 1.0;
  h_max_ = step_option(o.max_step, span / 8, where, "options.max_step");
  h_min_ = std::min(step_option(o.min_step, 1e-10 * span, where, "options.min_step"), h_max_);
  h_ = ps.size() > 1 ? std::clamp(std::abs(ps[1] - ps[0]), h_min_, h_max_) : h_max_;
  znew_.resize(N);
  no_slope_ = Eigen::VectorXcd::Constant(N, complex_nan());
  err_row_.setZero(N);
}

template <class Lazy>
void BasicGridSweep<Lazy>::store(RootLocus& L, Eigen::Index row, double p,
                                 const Eigen::VectorXcd& z, const Eigen::VectorXcd& slope) {
  L.p[row] = p;
  L.roots.row(row) = z.transpose();
  L.slope.row(row) = slope.transpose();
  L.predictor_error.row(row) = err_row_.transpose();
  for (Eigen::Index b = 0; b < N_; ++b) {
    const double rel = finite(z[b]) ? err_row_[b] / (1.0 + cabs(z[b])) : err_row_[b];
    L.max_predictor_error[b] = std::max(L.max_predictor_error[b], rel);
  }
}

template <class Lazy>
void BasicGridSweep<Lazy>::start(const PointData& d, RootLocus& L) {
  fast_.start(d.p, d.z);
  if (vectors_) {
    tracker_.start(d);
    have_vectors_ = true;
  }
  err_row_.setZero(N_);
  store(L, 0, d.p, d.z, vectors_ ? d.slope : no_slope_);
}

template <class Lazy>
void BasicGridSweep<Lazy>::step_to(const PointData& d, PointSolver& solver, RootLocus& L,
                                   Eigen::Index row) {
  const double x = d.p;
  err_row_.setZero(N_);
  if (!vectors_) {  // (T6): the whole step to x on the values alone
    StepCheck check;
    double e = 0;
    if (fast_.try_step(d.z, x, perm_, err_, certifier_, check, e) &&
        step_verdict(e, tol_, check, false).accept) {
      for (Eigen::Index b = 0; b < N_; ++b) znew_[b] = d.z[perm_[static_cast<std::size_t>(b)]];
      h_ = std::max(h_, std::min(std::abs(x - fast_.p()), h_max_));
      fast_.push(x, znew_);
      have_vectors_ = false;
      ++steps_;
      err_row_ = err_;
      store(L, row, x, znew_, no_slope_);
      return;
    }
    ++rejected_;
    if (!have_vectors_) {  // (T7) from the last row, re-solved with eigenvectors
      solver.solve(fast_.p(), dprev_, true);
      order_like(fast_.values(), dprev_, cost_, dord_);
      tracker_.start(dord_);
      if (fast_.has_previous()) tracker_.set_previous(fast_.p_previous(), fast_.previous());
      have_vectors_ = true;
    }
  }
  // (T7): internal steps with eigenvectors, each accepted by the rule of locus/step_rule.hpp
  double p = tracker_.p();
  const double dir = x > p ? 1.0 : -1.0;
  // the first trial is the whole step when its end is already solved with eigenvectors
  double h = vectors_ ? std::abs(x - p) : std::min(h_, std::abs(x - p));
  for (;;) {
    const double rest = std::abs(x - p);
    const bool last = h >= rest * (1 - 1e-12);
    const double pn = last ? x : p + dir * h;
    const double hh = std::abs(pn - p);
    const PointData* dn = &d;
    if (!(last && vectors_)) {
      solver.solve(pn, dnew_, true);
      dn = &dnew_;
    }
    const double e = tracker_.assign(*dn, perm_, err_);
    const StepCheck check =
        certifier_.check(tracker_.values(), tracker_.assignment_prediction(), nullptr, dn->z,
                         perm_, &tracker_.vectors(), &dn->U, true);
    const bool at_min = h <= h_min_ || hh <= h_min_;
    const StepVerdict v = step_verdict(e, tol_, check, at_min);
    if (!v.accept) {
      if (!check.certified && at_min)
        fail_uncertified(where_, p, pn, h_min_, check, tracker_.values());
      ++rejected_;
      h = std::max(hh * v.factor, h_min_);
      continue;
    }
    if (v.forced) ++forced_;
    tracker_.advance(*dn, perm_);
    fast_.push(pn, tracker_.values());
    err_row_ = err_row_.cwiseMax(err_);
    ++steps_;
    require<NumericalError>(static_cast<std::size_t>(steps_ - row) <= max_extra_, where_,
                            ": more than ", max_extra_,
                            " internal steps needed between the grid points (near p = ", pn,
                            "); raise options.max_points");
    h = std::clamp(hh * v.factor, h_min_, h_max_);
    p = pn;
    if (last) break;
  }
  h_ = h;
  store(L, row, x, tracker_.values(), tracker_.slopes());
}

}  // namespace detail

/// Root locus of the family (an AffineQep or a QepCallback) on the grid ps (strictly monotone,
/// finite): all 2n roots per point as branches (columns), continued between the points by
/// certified internal steps (T7), with sensitivities and predictor errors (file header).
/// Columns at ps[0] are in linalg::quadratic_eigen's order. Throws DimensionError /
/// InvalidArgument for bad input (naming the argument), NumericalError from the eigensolver or
/// when a step cannot be certified at options.min_step (naming p).
template <class Family>
RootLocus root_locus(const Family& qep, const Eigen::VectorXd& ps, const LocusOptions& options = {}) {
  constexpr const char* where = "root_locus";
  const Eigen::Index n = validate(qep, where);
  detail::check_grid(ps, where);
  detail::check_options(options, where);
  const Eigen::Index np = ps.size(), N = 2 * n;
  const unsigned T = detail::resolve_threads(options.threads, static_cast<std::size_t>(np));
  std::vector<detail::PointSolver> solvers;
  solvers.reserve(T);
  for (unsigned w = 0; w < T; ++w) solvers.emplace_back(qep, options.method);

  RootLocus L;
  detail::init_locus(L, np, N);
  detail::GridSweep sweep(options, ps, N, where);
  // chunks bound the memory of the stored points; the solves inside are independent
  const Eigen::Index chunk = std::max<Eigen::Index>(32, 8 * static_cast<Eigen::Index>(T));
  std::vector<detail::PointData> pts(static_cast<std::size_t>(std::min(chunk, np)));
  for (Eigen::Index c0 = 0; c0 < np; c0 += chunk) {
    const Eigen::Index m = std::min(chunk, np - c0);
    detail::parallel_for_each(static_cast<std::size_t>(m), T, [&](unsigned w, std::size_t i) {
      solvers[w].solve(ps[c0 + static_cast<Eigen::Index>(i)], pts[i], options.vectors);
    });
    for (Eigen::Index i = 0; i < m; ++i) {  // sequential: the same steps whatever T
      const detail::PointData& d = pts[static_cast<std::size_t>(i)];
      const Eigen::Index row = c0 + i;
      if (row == 0)
        sweep.start(d, L);
      else
        sweep.step_to(d, solvers[0], L, row);
    }
  }
  sweep.finish(L);
  return L;
}

/// Convenience: a uniform grid of `count` >= 2 points on [pmin, pmax].
template <class = void>
Eigen::VectorXd uniform_grid(double pmin, double pmax, Eigen::Index count) {
  constexpr const char* where = "uniform_grid";
  require(std::isfinite(pmin) && std::isfinite(pmax) && pmin < pmax, arg_context(where, "pmin"),
          "needs finite pmin < pmax, got [", pmin, ", ", pmax, "]");
  require(count >= 2, arg_context(where, "count"), "must be >= 2, got ", count);
  Eigen::VectorXd ps(count);
  for (Eigen::Index i = 0; i < count; ++i)
    ps[i] = pmin + (pmax - pmin) * static_cast<double>(i) / static_cast<double>(count - 1);
  ps[count - 1] = pmax;
  return ps;
}

WALKER_INSTANCE(locus_root_locus, class detail::BasicPointSolver<void>)
WALKER_INSTANCE(locus_root_locus, class detail::BasicTracker<void>)
WALKER_INSTANCE(locus_root_locus, class detail::BasicFastStep<void>)
WALKER_INSTANCE(locus_root_locus,
                void detail::order_like<>(const Eigen::VectorXcd&, detail::PointData&,
                                          Eigen::MatrixXd&, detail::PointData&))
WALKER_INSTANCE(locus_root_locus, void detail::check_grid<>(const Eigen::VectorXd&, const char*))
WALKER_INSTANCE(locus_root_locus,
                void detail::init_locus<>(RootLocus&, Eigen::Index, Eigen::Index))
WALKER_INSTANCE(locus_root_locus, class detail::BasicGridSweep<void>)
WALKER_INSTANCE(locus_root_locus,
                RootLocus root_locus<AffineQep>(const AffineQep&, const Eigen::VectorXd&,
                                                const LocusOptions&))
WALKER_INSTANCE(locus_root_locus,
                RootLocus root_locus<QepCallback>(const QepCallback&, const Eigen::VectorXd&,
                                                  const LocusOptions&))
WALKER_INSTANCE(locus_root_locus, Eigen::VectorXd uniform_grid<>(double, double, Eigen::Index))

}  // namespace walker::locus
