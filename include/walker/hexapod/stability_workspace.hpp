// walker/hexapod/stability_workspace.hpp — the stability degree (hexapod.md §3) and the
// Metelitsyn margins of the fast (2.7) and slow (2.12) conditions (§4.3), evaluated over and
// over (a controller's online loop, a sweep) in PREALLOCATED workspaces: once constructed for
// a number of stance legs N, nothing below allocates on the heap.
//
//   SmallMotionMatrices  the matrices of (1.6) for N legs in symmetric form (M_s, D_s,
//                        K0, K1 of §3) and the aggregates A_q, A_F, B_q, G_q of (2.10);
//                        assign(model) copies a validated SmallMotionModel into them.
//   StanceWorkspace      build_model() (§6.2–§6.5) of a physical hexapod for a stance
//                        (reach, depth) into a SmallMotionMatrices, for a fixed stance set.
//   MetelitsynWorkspace  (metelitsyn.hpp) the matrix and scalar Metelitsyn bounds μ, ρ, μ_scalar, ρ_scalar of
//                        det(𝒜 w² + ℬ w + 𝒫) = 0 (metelitsyn.hpp) for one size n, and (by
//                        default) the exact per-eigenvector test b²p > e²a.
//   StabilityWorkspace   all three per (matrices, k): δ = −max Re z of det(M_s z² + D_s z +
//                        K_s(k)) (walker::linalg::QuadraticEigenSolver, eigenvalues-only
//                        companion path), the fast problem (2.4)–(2.5) and (2.7), the slow
//                        problem (2.10)–(2.11) and (2.12); returns a plain StabilityReport.
//
// The physics is not repeated here: the workspaces call the library's own non-allocating
// kernels — leg_stance_into() and detail::assemble_stance() (physical_model.hpp; build_model()
// calls them too), detail::model_aggregates(), mass/damping/stiffness_blocks(),
// require_foot_inertia_rank(), require_mass_positive_definite() (small_motion_model.hpp;
// SmallMotionModel calls them too) and BasicMetelitsynWorkspace (metelitsyn.hpp; metelitsyn()
// is its allocating wrapper). The numbers are therefore those of stability_degree(),
// fast_metelitsyn(), slow_metelitsyn() on build_model() (the tests compare them to 1e-10, in
// practice they agree bit for bit). Of the
// per-eigenvector test only the verdict and the smallest margin are kept (not the vectors a,
// b, p, e, exact_margin of MetelitsynMargins).
//
// Allocation (verified by the tests with a counting malloc, and by examples/controller with a
// counting operator new plus Eigen's EIGEN_RUNTIME_NO_MALLOC check):
//   * constructors allocate; update(), assign(), evaluate() do not, for matrices of the size
//     the workspace was made for;
//   * every QEP must take the companion path (QepMethod::Auto does when rcond_1 of the
//     leading matrix > 1e-10: M_s, Λ, S G_q S are kinetic-energy or stiffness matrices, SPD);
//     the QZ fallback would allocate. The eigenvector path of QuadraticEigenSolver allocates
//     its vector workspace on first use: MetelitsynWorkspace's constructor runs it once;
//   * errors are thrown only on failure, and messages are built only then (arg_context() and
//     the stance prefixes are streamed lazily, so a passing check does not allocate). A stance
//     update that fails throws the exception and message build_model() throws, from the same
//     kernels.
// Not thread-safe: one workspace per thread.
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/quadratic_eigen.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

namespace walker::hexapod {

// ---- the model's matrices in preallocated storage -------------------------------------------

template <class Lazy>
class BasicStanceWorkspace;

/// The matrices of the small-motion model (1.6) for N stance legs, preallocated: the symmetric
/// form of hexapod.md §3 (M_s, D_s, K_s(k) = K0 + k K1; n = 6 + 3N) and the aggregates of
/// (2.10) (A_q, A_F, B_q, G_q), with the legs (symmetric matrices symmetrised) and their L_i.
/// Blocks that are structurally zero are zeroed once and never written.
template <class Lazy = void>
class BasicSmallMotionMatrices {
 public:
  using Index = Eigen::Index;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix36d = Eigen::Matrix<double, 3, 6>;

  /// Storage for num_legs >= 3 stance legs (allocates).
  explicit BasicSmallMotionMatrices(Index num_legs);

  /// Copy a validated model of the same number of legs (DimensionError otherwise). No allocation.
  void assign(const SmallMotionModel& model);

  Index num_legs() const { return N_; }
  /// n = 6 + 3N.
  Index dimension() const { return 6 + 3 * N_; }
  /// Body kinetic-energy matrix A (6x6, symmetrised).
  const Matrix6d& A() const { return A_; }
  /// Stance leg j (0-based, in the order of the model / the stance set).
  const Leg& leg(Index j) const { return legs_[static_cast<std::size_t>(j)]; }
  /// L_j = [E, -[r_j]x] (1.1) (or the leg's explicit L).
  const Matrix36d& L(Index j) const { return L_[static_cast<std::size_t>(j)]; }
  /// Σ L_i'L_i, A_q, A_F, B_q, G_q (2.10) — as SmallMotionModel's accessors.
  const Matrix6d& foot_inertia() const { return Lsum_; }
  const Matrix6d& A_q() const { return Aq_; }
  const Matrix6d& A_F() const { return AF_; }
  const Matrix6d& B_q() const { return Bq_; }
  const Matrix6d& G_q() const { return Gq_; }
  /// M_s, D_s, K0, K1 of the symmetric form (§3): = SmallMotionModel::mass_matrix(),
  /// damping_matrix(), stiffness() with Form::Symmetric.
  const Eigen::MatrixXd& M() const { return M_; }
  const Eigen::MatrixXd& D() const { return D_; }
  const Eigen::MatrixXd& K0() const { return K0_; }
  const Eigen::MatrixXd& K1() const { return K1_; }

 private:
  template <class>
  friend class BasicStanceWorkspace;

  // The aggregates of hexapod.md §4.2 from A_, legs_, L_ (SmallMotionModel's kernel).
  void aggregate() { detail::model_aggregates(A_, legs_, L_, Lsum_, Aq_, AF_, Bq_, Gq_); }

  // The nonzero blocks of M_s, D_s, K0, K1 (hexapod.md §3; SmallMotionModel's kernels).
  void assemble_blocks() {
    detail::mass_blocks(Form::Symmetric, Aq_, AF_, legs_, L_, M_);
    detail::damping_blocks(Form::Symmetric, Bq_, legs_, L_, D_);
    detail::stiffness_blocks(Form::Symmetric, Gq_, legs_, L_, K0_, K1_);
  }

  Index N_ = 0;
  std::vector<Leg> legs_;
  std::vector<Matrix36d> L_;
  Matrix6d A_, Lsum_, Aq_, AF_, Bq_, Gq_;
  Eigen::MatrixXd M_, D_, K0_, K1_;
};

using SmallMotionMatrices = BasicSmallMotionMatrices<>;

template <class Lazy>
BasicSmallMotionMatrices<Lazy>::BasicSmallMotionMatrices(Index num_legs) {
  if (num_legs < 3)
    fail<InvalidArgument>(arg_context("SmallMotionMatrices", "num_legs"),
                          "at least 3 stance legs are needed, got ", num_legs);
  N_ = num_legs;
  const Index n = dimension();
  legs_.assign(static_cast<std::size_t>(N_), Leg{});
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;
  L_.assign(static_cast<std::size_t>(N_), walker::detail::lazy_t<Matrix36d, Lazy>::Zero());
  M_ = Mat::Zero(n, n);
  D_ = Mat::Zero(n, n);
  K0_ = Mat::Zero(n, n);
  K1_ = Mat::Zero(n, n);
  A_.setZero();
  Lsum_.setZero();
  Aq_.setZero();
  AF_.setZero();
  Bq_.setZero();
  Gq_.setZero();
}

template <class Lazy>
void BasicSmallMotionMatrices<Lazy>::assign(const SmallMotionModel& model) {
  if (model.num_legs() != N_)
    fail<DimensionError>(arg_context("SmallMotionMatrices::assign", "model"), "has ",
                         model.num_legs(), " stance legs, this workspace is for ", N_);
  A_ = model.A();
  for (Index j = 0; j < N_; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const Leg& leg = model.legs()[u];
    legs_[u] = leg;
    // (the same matrix as model.L(j), without its range check)
    L_[u] = leg.has_L ? leg.L : SmallMotionModel::foot_L(leg.r);
  }
  Lsum_ = model.foot_inertia();
  Aq_ = model.A_q();
  AF_ = model.A_F();
  Bq_ = model.B_q();
  Gq_ = model.G_q();
  assemble_blocks();
}

// ---- the physical hexapod at a new stance ---------------------------------------------------

/// build_model(machine, reach, depth, stance_legs, opt) (hexapod.md §6.2–§6.5) for a fixed
/// machine and stance set, into preallocated storage: construct once (validates and
/// allocates), then update(reach, depth) per stance — every foot at f = s_i + ρ e_o − h e_z,
/// the other legs swinging rigid with the body, exactly as build_model() — without allocating.
template <class Lazy = void>
class BasicStanceWorkspace {
 public:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  /// machine: validated here (validate()); stance_legs: 0-based, distinct, >= 3 (the order is
  /// the order of the model's legs). InvalidArgument naming the argument otherwise.
  BasicStanceWorkspace(const PhysicalHexapod& machine, std::vector<int> stance_legs,
                       const StanceOptions& opt = {});

  /// The model at the stance (reach, depth) [m] (§6.2): the numbers of
  /// build_model(machine, reach, depth, stance_legs, opt).model. No allocation. Errors are
  /// build_model()'s (the same kernels throw them): InvalidArgument for a foot outside the
  /// workspace or a near-singular stance, NumericalError for a singular foot Jacobian, and the
  /// model's validation (collinear feet, M_s not positive definite). After an error the
  /// matrices are unspecified until the next successful update.
  const BasicSmallMotionMatrices<Lazy>& update(double reach, double depth);

  /// The matrices of the last successful update().
  const BasicSmallMotionMatrices<Lazy>& matrices() const { return matrices_; }
  /// The geometry of every machine leg at the last stance (index = machine leg).
  const std::vector<LegStance>& stances() const { return stances_; }
  /// Minima over the stance legs of the distances to the singular sets (§6.2) [m].
  double d_axis() const { return d_axis_; }
  double d_out() const { return d_out_; }
  double d_in() const { return d_in_; }
  const std::vector<int>& stance_legs() const { return stance_; }
  const PhysicalHexapod& machine() const { return machine_; }

 private:
  void assemble(double reach, double depth) {
    Matrix6d A = body_A_;
    const StanceDistances d = detail::assemble_stance(machine_, reach, depth, stance_, in_stance_,
                                                      opt_, stances_, A, matrices_.legs_);
    for (std::size_t t = 0; t < stance_.size(); ++t)
      matrices_.L_[t] = SmallMotionModel::foot_L(matrices_.legs_[t].r);
    matrices_.A_ = A;
    matrices_.aggregate();
    // SmallMotionModel's validation that can fail for a physical machine (its kernels, its
    // messages): rank of Σ L_i'L_i (collinear feet) and M_s > 0 (the per-leg matrices are
    // SPD / PSD by construction).
    detail::require_foot_inertia_rank(matrices_.Lsum_, ModelTolerances{}.rank);
    matrices_.assemble_blocks();
    detail::require_mass_positive_definite(matrices_.M_, ms_llt_);
    d_axis_ = d.d_axis;
    d_out_ = d.d_out;
    d_in_ = d.d_in;
  }

  PhysicalHexapod machine_;
  std::vector<int> stance_;
  StanceOptions opt_;
  BasicSmallMotionMatrices<Lazy> matrices_;
  Eigen::LLT<walker::detail::lazy_t<Eigen::MatrixXd, Lazy>> ms_llt_;
  std::vector<char> in_stance_;
  std::vector<LegStance> stances_;
  Matrix6d body_A_;
  double d_axis_ = 0, d_out_ = 0, d_in_ = 0;
};

using StanceWorkspace = BasicStanceWorkspace<>;

template <class Lazy>
BasicStanceWorkspace<Lazy>::BasicStanceWorkspace(const PhysicalHexapod& machine,
                                                 std::vector<int> stance_legs,
                                                 const StanceOptions& opt)
    : machine_(machine),
      stance_(std::move(stance_legs)),
      opt_(opt),
      matrices_(static_cast<Eigen::Index>(std::max<std::size_t>(stance_.size(), 3))),
      ms_llt_(6 + 3 * static_cast<Eigen::Index>(std::max<std::size_t>(stance_.size(), 3))) {
  constexpr const char* where = "StanceWorkspace";
  validate(machine_);
  const int nl = static_cast<int>(machine_.legs.size());
  require(stance_.size() >= 3, arg_context(where, "stance_legs"),
          "at least 3 stance legs are needed, got ", stance_.size());
  in_stance_.assign(machine_.legs.size(), 0);
  for (int i : stance_) {
    require(i >= 0 && i < nl, arg_context(where, "stance_legs"), "leg index ", i,
            " out of range [0, ", nl, ")");
    require(!in_stance_[static_cast<std::size_t>(i)], arg_context(where, "stance_legs"),
            "leg ", i, " listed twice");
    in_stance_[static_cast<std::size_t>(i)] = 1;
  }
  require(std::isfinite(opt_.min_distance) && opt_.min_distance >= 0 &&
              std::isfinite(opt_.min_jacobian_det) && opt_.min_jacobian_det >= 0,
          arg_context(where, "opt"), "tolerances must be finite and >= 0, got min_distance = ",
          opt_.min_distance, ", min_jacobian_det = ", opt_.min_jacobian_det);
  stances_.assign(machine_.legs.size(), LegStance{});
  body_A_ = body_inertia(machine_.body);
}

template <class Lazy>
const BasicSmallMotionMatrices<Lazy>& BasicStanceWorkspace<Lazy>::update(double reach,
                                                                         double depth) {
  assemble(reach, depth);  // throws build_model()'s errors
  return matrices_;
}

// ---- the whole evaluation ---------------------------------------------------------------------

/// One evaluation of StabilityWorkspace: the model at gain k.
struct StabilityReport {
  double k = 0;                 ///< force-feedback gain
  double stability_degree = 0;  ///< δ = −max Re z of det(M_s z² + D_s z + K_s(k)) (§3) [1/s]
  bool stable = false;          ///< δ > 0
  MetelitsynBounds fast;        ///< (2.7): metelitsyn(Λ, 𝓜, 𝓝) of the fast problem (2.4)–(2.5)
  MetelitsynBounds slow;        ///< (2.12): metelitsyn(S G_q S, S B_q S, S (A_q + k A_F) S) (2.11)
  double ell = 0;               ///< the length unit ℓ of (2.12) [m], S = diag(E3, E3/ℓ)
};

/// δ (§3) and the fast (2.7) and slow (2.12) Metelitsyn bounds of a model with N stance legs,
/// per gain, in preallocated storage (see the file header). evaluate() equals
///   stability_degree(model, k), fast_metelitsyn(model, k), slow_metelitsyn(model, k, ell)
/// (the b0, e0², μ, ρ, μ_scalar, ρ_scalar fields, the conditions, and with exact_test the
/// exact_condition and the smallest exact_margin) of the allocating functions.
template <class Lazy = void>
class BasicStabilityWorkspace {
  // Eigen's types spelled through Lazy (the same types): the member bodies are analysed where
  // the class is instantiated, not in every file that includes this header.
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;
  using Matrix6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>;

 public:
  using Index = Eigen::Index;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  /// Workspace for num_legs >= 3 stance legs (allocates everything). exact_test: run the
  /// per-eigenvector Metelitsyn test as well (the QEPs (2.4) and (2.11) with eigenvectors);
  /// false keeps the bounds only.
  explicit BasicStabilityWorkspace(Index num_legs, bool exact_test = true);

  Index num_legs() const { return N_; }

  /// Evaluate at gain k with the slow condition's length unit ell [m] (> 0; the l_d of
  /// hexapod.md §6.4 is PhysicalHexapod::length_unit). No allocation. InvalidArgument for a
  /// non-finite k or a bad ell, DimensionError for matrices of another number of legs,
  /// NumericalError from the solvers.
  StabilityReport evaluate(const BasicSmallMotionMatrices<Lazy>& s, double k, double ell);

  /// evaluate() on a validated model of N legs (copied into the workspace's own storage).
  StabilityReport evaluate(const SmallMotionModel& model, double k, double ell);

  /// The fast problem (2.4)–(2.5) of the last evaluate(): Λ, 𝓜, 𝓝 (3N x 3N).
  const Eigen::MatrixXd& Lambda() const { return fw_.Lambda; }
  const Eigen::MatrixXd& Mcal() const { return fw_.Mcal; }
  const Eigen::MatrixXd& Ncal() const { return fw_.Ncal; }
  /// The roots of the last evaluate() (QEP order, linalg::QuadraticEigenSolver).
  const Eigen::VectorXcd& roots() const { return qep_.result().values; }

 private:
  static Index checked_legs(Index num_legs) {
    if (num_legs < 3)
      fail<InvalidArgument>(arg_context("StabilityWorkspace", "num_legs"),
                            "at least 3 stance legs are needed, got ", num_legs);
    return num_legs;
  }

  Index N_;
  BasicSmallMotionMatrices<Lazy> own_;
  linalg::BasicQuadraticEigenSolver<Lazy> qep_;
  BasicMetelitsynWorkspace<Lazy> fast_, slow_;
  Eigen::LLT<Matrix6> aq_llt_;
  detail::FastReducedWork fw_;  // the fast problem (2.5)
  Mat G6_, B6_, P6_;            // the scaled slow problem (2.11)
};

using StabilityWorkspace = BasicStabilityWorkspace<>;

template <class Lazy>
BasicStabilityWorkspace<Lazy>::BasicStabilityWorkspace(Index num_legs, bool exact_test)
    : N_(checked_legs(num_legs)),
      own_(num_legs),
      qep_(6 + 3 * num_legs),
      fast_(3 * num_legs, exact_test),
      slow_(6, exact_test),
      fw_(num_legs) {
  G6_.setZero(6, 6);
  B6_.setZero(6, 6);
  P6_.setZero(6, 6);
}

template <class Lazy>
StabilityReport BasicStabilityWorkspace<Lazy>::evaluate(const BasicSmallMotionMatrices<Lazy>& s,
                                                        double k, double ell) {
  constexpr const char* where = "StabilityWorkspace::evaluate";
  if (s.num_legs() != N_)
    fail<DimensionError>(arg_context(where, "matrices"), "have ", s.num_legs(),
                         " stance legs, this workspace is for ", N_);
  if (!std::isfinite(k)) fail<InvalidArgument>(arg_context(where, "k"), "is not finite (", k, ")");
  if (!(std::isfinite(ell) && ell > 0))
    fail<InvalidArgument>(arg_context(where, "ell"), "length unit must be positive and finite, got ", ell);
  StabilityReport r;
  r.k = k;
  r.ell = ell;
  // §3: the 6N + 12 roots (M, D are re-factorised only when they changed)
  const walker::detail::lazy_t<linalg::QepResult, Lazy>& q =
      qep_.compute_affine(s.M(), s.D(), s.K0(), s.K1(), k);
  double mx = -std::numeric_limits<double>::infinity();
  for (Index i = 0; i < q.values.size(); ++i) {
    const std::complex<double> z = q.values[i];
    if (std::isfinite(z.real()) && std::isfinite(z.imag())) mx = std::max(mx, z.real());
  }
  r.stability_degree = -mx;
  r.stable = r.stability_degree > 0;
  detail::fast_reduced_into(s, k, aq_llt_, fw_, "StabilityWorkspace");
  r.fast = fast_.evaluate(fw_.Lambda, fw_.Mcal, fw_.Ncal);  // (2.7)
  detail::slow_scaled_into(s, k, ell, G6_, B6_, P6_);
  r.slow = slow_.evaluate(G6_, B6_, P6_);  // (2.12)
  return r;
}

template <class Lazy>
StabilityReport BasicStabilityWorkspace<Lazy>::evaluate(const SmallMotionModel& model, double k,
                                                        double ell) {
  own_.assign(model);
  return evaluate(own_, k, ell);
}

// ---- compiled instances (walker/instance.hpp) -----------------------------------------------

WALKER_INSTANCE(hexapod_stability_workspace, class BasicSmallMotionMatrices<void>)
WALKER_INSTANCE(hexapod_stability_workspace, class BasicStanceWorkspace<void>)
WALKER_INSTANCE(hexapod_stability_workspace, class BasicStabilityWorkspace<void>)

}  // namespace walker::hexapod
