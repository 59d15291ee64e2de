// walker/hexapod/small_motion_model.hpp — the linear small-motion model (1.6) of a walking
// machine with support-reaction (force) feedback (Gorinevsky & Shneider; hexapod.md §1–§3).
//
// State z = (q', y_1', ..., y_N')' of dimension n = 6 + 3N: q = (R', φ')' the small body
// translation and rotation, y_i the absolute small displacement of foot i (= sensor
// deformation). The equations of motion are the block second-order system
//     M z'' + D z' + K(k) z = (0, f_1', ..., f_N')'    (paper form), K(k) = K0 + k K1,
// in one of two equivalent forms (hexapod.md §3):
//   Form::Paper     — rows = Lagrange equations in q (at fixed x) and in x_i, as printed (1.6)
//                     (with the corrections of hexapod.md §11); M non-symmetric;
//   Form::Symmetric — rows = Lagrange equations in (q, y_i); M_s, D_s, K0 symmetric positive
//                     definite, K1 non-symmetric (the circulatory force-feedback term).
// (M, D, K)_paper = T (M, D, K)_sym with T = [[E6, L_1', ..., L_N'], [0, E_3N]], det T = 1,
// so both forms have the same characteristic polynomial S(z) = det(M z^2 + D z + K(k)).
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/skew.hpp>
#include <walker/linalg/symmetric.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace walker::hexapod {

/// One stance leg: foot position and the 3x3 / 3x6 matrices of hexapod.md §1 (SI units).
/// Symmetric matrices are symmetrised by SmallMotionModel after the symmetry check; A_star is
/// taken as is. Every matrix defaults to zero (so an unset positive-definite matrix is
/// reported by the model's validation).
struct Leg {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  ///< foot position r_i in the body frame [m]
  bool has_L = false;                           ///< use the explicit L below instead of r
  Eigen::Matrix<double, 3, 6> L = Eigen::Matrix<double, 3, 6>::Zero();  ///< explicit L_i
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();    ///< A_i: leg kinetic energy in y_i', >= 0 [kg]
  Eigen::Matrix3d A0 = Eigen::Matrix3d::Zero();   ///< A_i^0: rotor inertia at the foot, > 0 [kg]
  Eigen::Matrix<double, 3, 6> A_star = Eigen::Matrix<double, 3, 6>::Zero();  ///< A_i^*: cross term y_i'' A_i^* q'
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();    ///< B_i: sensor damping, > 0 [N s/m]
  Eigen::Matrix3d B0 = Eigen::Matrix3d::Zero();   ///< B_i^0: motor damping at the foot, > 0 [N s/m]
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();    ///< C_i: sensor stiffness, > 0 [N/m]
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();    ///< G_i: position-servo stiffness at the foot, > 0 [N/m]
};

/// Which rows of (1.6) form the system (see the file header).
enum class Form { Paper, Symmetric };

/// M z'' + D z' + K z (n x n, n = 6 + 3N).
struct SecondOrderSystem {
  Eigen::MatrixXd M, D, K;
};

/// K(k) = K0 + k K1.
struct AffineStiffness {
  Eigen::MatrixXd K0, K1;
};

/// Tolerances of the construction-time validation.
struct ModelTolerances {
  /// Relative symmetry tolerance: a matrix X that must be symmetric passes if
  /// ||X - X'||_F <= symmetry * ||X||_F. Also the relative tolerance of the A_i >= 0 check
  /// (λmin(A_i) >= -symmetry ||A_i||_F).
  double symmetry = 1e-10;
  /// Relative rank tolerance of the foot-point inertia L = Σ L_i'L_i: the feet are accepted
  /// if λmin(L) > rank * λmax(L) (collinear feet give λmin(L) = 0).
  double rank = 1e-10;
};

/// The validated model (1.6): body inertia A (6x6) and N >= 3 stance legs.
///
/// Validation at construction (InvalidArgument, messages name the leg and the matrix):
///  * every entry finite; A symmetric (relative tolerance tol.symmetry) and positive definite;
///  * per leg: A_i symmetric >= 0; A_i^0, B_i, B_i^0, C_i, G_i symmetric > 0; A_i^* any 3x6;
///  * N >= 3 and the foot-point inertia L = Σ L_i'L_i positive definite (rank 6: the feet are
///    not collinear), relative rank tolerance tol.rank;
///  * the kinetic-energy matrix M_s of the symmetric form (the quadratic form (1.2) in
///    (q', y_i')) positive definite — it fails only if the cross terms A_i^* are too large.
/// Symmetric matrices are stored symmetrised (hexapod.md §9). Legs are numbered from 0 (their
/// position in `legs`), in messages and in L(i).
class SmallMotionModel {
 public:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix36d = Eigen::Matrix<double, 3, 6>;

  /// Validates (see above) and builds the model; a template only so that an `#include` compiles
  /// nothing (walker/instance.hpp).
  template <class = void>
  SmallMotionModel(const Matrix6d& A, std::vector<Leg> legs, ModelTolerances tol = {});

  /// Body kinetic-energy matrix A (6x6, symmetrised).
  const Matrix6d& A() const { return A_; }
  /// The stance legs (symmetric matrices symmetrised).
  const std::vector<Leg>& legs() const { return legs_; }
  /// Stance leg i.
  const Leg& leg(Eigen::Index i) const {
    require(i >= 0 && i < num_legs(), arg_context("SmallMotionModel::leg", "i"),
            "leg index out of range [0, ", num_legs(), "), got ", i);
    return legs_[static_cast<std::size_t>(i)];
  }
  /// Number of stance legs N.
  Eigen::Index num_legs() const { return static_cast<Eigen::Index>(legs_.size()); }
  /// State dimension n = 6 + 3N.
  Eigen::Index dimension() const { return 6 + 3 * num_legs(); }
  /// The tolerances used at construction.
  const ModelTolerances& tolerances() const { return tol_; }

  /// L_i = [E, -[r_i]x] (1.1), or the leg's explicit L.
  Matrix36d L(Eigen::Index i) const {
    require(i >= 0 && i < num_legs(), arg_context("SmallMotionModel::L", "i"),
            "leg index out of range [0, ", num_legs(), "), got ", i);
    return L_[static_cast<std::size_t>(i)];
  }

  /// L_p = [E, -[p]x]: the small displacement of the body point p is L_p q (1.1).
  static Matrix36d foot_L(const Eigen::Vector3d& p) {
    Matrix36d Lp;
    Lp.leftCols<3>().setIdentity();
    Lp.rightCols<3>() = -linalg::skew(p);  // -[p]x
    return Lp;
  }

  /// Foot-point inertia L = Σ L_i'L_i (6x6, positive definite).
  const Matrix6d& foot_inertia() const { return Lsum_; }
  /// A_q = A + Σ L_i'A_i^0 L_i (2.10): kinetic energy of the body with rigid legs, > 0.
  const Matrix6d& A_q() const { return Aq_; }
  /// A_F = A + Σ L_i'A_i^* (2.10), non-symmetric in general.
  const Matrix6d& A_F() const { return AF_; }
  /// B_q = Σ L_i'B_i^0 L_i (2.10), > 0.
  const Matrix6d& B_q() const { return Bq_; }
  /// G_q = Σ L_i'G_i L_i (2.10), > 0.
  const Matrix6d& G_q() const { return Gq_; }

  /// The block second-order system at gain k (any finite k; physically k >= 0), in the given
  /// form: the two tables of hexapod.md §3.
  template <class = void>
  SecondOrderSystem matrices(double k, Form form = Form::Symmetric) const;

  /// K(k) = K0 + k K1 in the given form (hexapod.md §3).
  template <class = void>
  AffineStiffness stiffness(Form form = Form::Symmetric) const;

  /// The mass matrix M of the given form (hexapod.md §3).
  template <class = void>
  Eigen::MatrixXd mass_matrix(Form form = Form::Symmetric) const;

  /// The damping matrix D of the given form (hexapod.md §3).
  template <class = void>
  Eigen::MatrixXd damping_matrix(Form form = Form::Symmetric) const;

  /// 𝐓 = [[E6, L_1', ..., L_N'], [0, E_3N]]: (M, D, K)_paper = 𝐓 (M, D, K)_sym (hexapod.md §3).
  template <class = void>
  Eigen::MatrixXd paper_from_symmetric_transform() const;

  /// Input matrix of the foot forces f = (f_1', ..., f_N')' (n x 3N): the right-hand side is
  /// input_matrix(form) * f — (0, f) in the paper form, (-Σ L_i'f_i, f) in the symmetric form.
  template <class = void>
  Eigen::MatrixXd input_matrix(Form form = Form::Symmetric) const;

 private:
  template <int R, int C>
  using Matrix = Eigen::Matrix<double, R, C>;

  Matrix6d A_;
  std::vector<Leg> legs_;
  ModelTolerances tol_;
  std::vector<Matrix36d> L_;
  Matrix6d Lsum_, Aq_, AF_, Bq_, Gq_;
};

namespace detail {
using walker::detail::lazy_t;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;

// The one implementation of the model's aggregates, symmetric-form blocks and the two
// validation checks that depend on the legs jointly: SmallMotionModel's constructor and
// accessors call them on freshly allocated storage, BasicSmallMotionMatrices /
// BasicStanceWorkspace (stability_workspace.hpp) on preallocated storage. None allocates
// unless it throws.

/// The aggregates of hexapod.md §4.2 / (2.10) from A, the legs and their L_i:
/// Σ L_i'L_i, A_q, A_F, B_q, G_q (symmetric ones symmetrised, linalg::sym).
template <class Lazy = void>
void model_aggregates(const Matrix6d& A, const lazy_t<std::vector<Leg>, Lazy>& legs,
                      const std::vector<Matrix36d>& L, lazy_t<Matrix6d, Lazy>& Lsum,
                      Matrix6d& Aq, Matrix6d& AF, Matrix6d& Bq, Matrix6d& Gq) {
  using M36 = lazy_t<Matrix36d, Lazy>;
  Lsum.setZero();
  Aq = A;
  AF = A;
  Bq.setZero();
  Gq.setZero();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const M36& Li = L[i];
    const auto& leg = legs[i];
    Lsum += Li.transpose() * Li;
    Aq += Li.transpose() * leg.A0 * Li;
    AF += Li.transpose() * leg.A_star;
    Bq += Li.transpose() * leg.B0 * Li;
    Gq += Li.transpose() * leg.G * Li;
  }
  Lsum = linalg::sym(Lsum);
  Aq = linalg::sym(Aq);
  Bq = linalg::sym(Bq);
  Gq = linalg::sym(Gq);
}

/// The nonzero blocks of the mass matrix M of the given form (hexapod.md §3) into M
/// (n x n; the structurally zero blocks are not written).
template <class Lazy = void>
void mass_blocks(Form form, const Matrix6d& Aq, const Matrix6d& AF, const lazy_t<std::vector<Leg>, Lazy>& legs,
                 const std::vector<Matrix36d>& L, lazy_t<Eigen::MatrixXd, Lazy>& M) {
  using Matrix63d = lazy_t<Eigen::Matrix<double, 6, 3>, Lazy>;
  using M36 = lazy_t<Matrix36d, Lazy>;
  const bool paper = form == Form::Paper;
  M.template topLeftCorner<6, 6>() = paper ? AF : Aq;              // A_F | A_q
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const auto& leg = legs[j];
    const M36& Lj = L[j];
    const Eigen::Index c = 6 + 3 * static_cast<Eigen::Index>(j);
    M.template block<6, 3>(0, c) = paper ? Matrix63d(Lj.transpose() * leg.A + leg.A_star.transpose())
                                : Matrix63d(leg.A_star.transpose() - Lj.transpose() * leg.A0);
    M.template block<3, 6>(c, 0) = leg.A_star - leg.A0 * Lj;         // A_i^* - A_i^0 L_i
    M.template block<3, 3>(c, c) = leg.A + leg.A0;
  }
}

/// The nonzero blocks of the damping matrix D of the given form (hexapod.md §3) into D.
template <class Lazy = void>
void damping_blocks(Form form, const Matrix6d& Bq, const lazy_t<std::vector<Leg>, Lazy>& legs,
                    const std::vector<Matrix36d>& L,
                    lazy_t<Eigen::MatrixXd, Lazy>& D) {
  using Matrix63d = lazy_t<Eigen::Matrix<double, 6, 3>, Lazy>;
  using M36 = lazy_t<Matrix36d, Lazy>;
  const bool paper = form == Form::Paper;
  if (!paper) D.template topLeftCorner<6, 6>() = Bq;
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const auto& leg = legs[j];
    const M36& Lj = L[j];
    const Eigen::Index c = 6 + 3 * static_cast<Eigen::Index>(j);
    D.template block<6, 3>(0, c) = paper ? Matrix63d(Lj.transpose() * leg.B)
                                : Matrix63d(-Lj.transpose() * leg.B0);
    D.template block<3, 6>(c, 0) = -leg.B0 * Lj;                     // -B_i^0 L_i
    D.template block<3, 3>(c, c) = leg.B + leg.B0;
  }
}

/// The nonzero blocks of K(k) = K0 + k K1 of the given form (hexapod.md §3) into K0, K1.
template <class Lazy = void>
void stiffness_blocks(Form form, const Matrix6d& Gq, const lazy_t<std::vector<Leg>, Lazy>& legs,
                      const std::vector<Matrix36d>& L,
                      lazy_t<Eigen::MatrixXd, Lazy>& K0,
                      lazy_t<Eigen::MatrixXd, Lazy>& K1) {
  using M36 = lazy_t<Matrix36d, Lazy>;
  const bool paper = form == Form::Paper;
  if (!paper) K0.template topLeftCorner<6, 6>() = Gq;
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const auto& leg = legs[j];
    const M36& Lj = L[j];
    const Eigen::Index c = 6 + 3 * static_cast<Eigen::Index>(j);
    if (paper) {
      K0.template block<6, 3>(0, c) = Lj.transpose() * leg.C;    // row q: L_j'C_j (k-independent)
    } else {
      K0.template block<6, 3>(0, c) = -Lj.transpose() * leg.G;   // -L_j'(G_j + k C_j)
      K1.template block<6, 3>(0, c) = -Lj.transpose() * leg.C;
    }
    K0.template block<3, 6>(c, 0) = -leg.G * Lj;                  // -G_i L_i (both forms)
    K0.template block<3, 3>(c, c) = leg.C + leg.G;                // (1+k)C_i + G_i
    K1.template block<3, 3>(c, c) = leg.C;
  }
}

/// SmallMotionModel's rank check of the foot-point inertia Σ L_i'L_i (InvalidArgument
/// "SmallMotionModel: argument 'legs': ..." when λmin <= rank λmax: collinear feet).
template <class Lazy = void>
void require_foot_inertia_rank(const Matrix6d& Lsum, double rank) {
  const Eigen::SelfAdjointEigenSolver<lazy_t<Matrix6d, Lazy>> es(Lsum, Eigen::EigenvaluesOnly);
  const double lmin = es.eigenvalues()(0), lmax = es.eigenvalues()(5);
  require(lmin > rank * lmax, arg_context("SmallMotionModel", "legs"),
          "the foot-point inertia L = sum L_i'L_i is singular (eigenvalues ", lmin, " .. ",
          lmax, "): the feet are collinear (or the explicit L_i are degenerate); rank 6 "
          "needs at least 3 non-collinear feet");
}

/// SmallMotionModel's check that M_s is positive definite (linalg::is_positive_definite: the
/// Cholesky factorisation of sym(M_s), computed into `llt`, succeeds with a positive
/// diagonal); InvalidArgument "SmallMotionModel: argument 'legs': ..." otherwise.
template <class Lazy = void>
void require_mass_positive_definite(const lazy_t<Eigen::MatrixXd, Lazy>& Ms,
                                    lazy_t<Eigen::LLT<Eigen::MatrixXd>, Lazy>& llt) {
  llt.compute(0.5 * Ms + 0.5 * Ms.transpose());  // sym(M_s) (linalg::sym), into llt's storage
  if (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().array() > 0).all())
    fail<InvalidArgument>(arg_context("SmallMotionModel", "legs"),
                          "the kinetic-energy matrix M_s of (1.2) in (q', y') is not "
                          "positive definite (smallest eigenvalue ",
                          linalg::lambda_min(Ms), "): the cross terms A_i^* are too large");
}
}  // namespace detail

template <class Lazy>
SmallMotionModel::SmallMotionModel(const Matrix6d& A, std::vector<Leg> legs,
                                   ModelTolerances tol)
    : A_(A), legs_(std::move(legs)), tol_(tol) {
  constexpr const char* where = "SmallMotionModel";
  require(std::isfinite(tol_.symmetry) && tol_.symmetry >= 0 && std::isfinite(tol_.rank) &&
              tol_.rank >= 0,
          arg_context(where, "tol"), "tolerances must be finite and >= 0, got symmetry = ",
          tol_.symmetry, ", rank = ", tol_.rank);
  require_finite(A_, where, "A");
  linalg::require_symmetric(A_, tol_.symmetry, where, "A", "matrix 'A'");
  linalg::require_positive_definite(A_, where, "A", "matrix 'A'");
  A_ = linalg::sym(A_);
  require(legs_.size() >= 3, arg_context(where, "legs"),
          "at least 3 stance legs are needed (L = sum L_i'L_i must have rank 6), got ",
          legs_.size());
  L_.reserve(legs_.size());
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    Leg& leg = legs_[i];
    const std::string who = "leg " + std::to_string(i) + ": ";
    auto finite = [&](const auto& X, const char* name) {
      for (Eigen::Index c = 0; c < X.cols(); ++c)
        for (Eigen::Index r = 0; r < X.rows(); ++r)
          if (!std::isfinite(X(r, c)))
            fail<InvalidArgument>(arg_context(where, "legs"), who, "matrix '", name,
                                  "' entry (", r, ", ", c, ") is not finite (", X(r, c), ")");
    };
    auto spd = [&](Eigen::Matrix3d& X, const char* name) {
      finite(X, name);
      const std::string what = who + "matrix '" + name + "'";
      linalg::require_symmetric(X, tol_.symmetry, where, "legs", what);
      linalg::require_positive_definite(X, where, "legs", what);
      X = linalg::sym(X);
    };
    if (leg.has_L) finite(leg.L, "L");
    else finite(leg.r, "r");
    finite(leg.A, "A");
    {
      const std::string what = who + "matrix 'A'";
      linalg::require_symmetric(leg.A, tol_.symmetry, where, "legs", what);
      linalg::require_positive_semidefinite(leg.A, tol_.symmetry, where, "legs", what);
      leg.A = linalg::sym(leg.A);
    }
    spd(leg.A0, "A0");
    finite(leg.A_star, "A_star");
    spd(leg.B, "B");
    spd(leg.B0, "B0");
    spd(leg.C, "C");
    spd(leg.G, "G");
    L_.push_back(leg.has_L ? leg.L : foot_L(leg.r));
  }
  // Aggregates (hexapod.md §4.2) and the joint checks of the legs.
  detail::model_aggregates(A_, legs_, L_, Lsum_, Aq_, AF_, Bq_, Gq_);
  detail::require_foot_inertia_rank(Lsum_, tol_.rank);
  {
    const detail::lazy_t<Eigen::MatrixXd, Lazy> Ms = mass_matrix(Form::Symmetric);
    detail::lazy_t<Eigen::LLT<Eigen::MatrixXd>, Lazy> llt(Ms.rows());
    detail::require_mass_positive_definite(Ms, llt);
  }
}

template <class Lazy>
SecondOrderSystem SmallMotionModel::matrices(double k, Form form) const {
  require(std::isfinite(k), arg_context("SmallMotionModel::matrices", "k"), "is not finite (",
          k, ")");
  SecondOrderSystem s;
  s.M = mass_matrix(form);
  s.D = damping_matrix(form);
  const detail::lazy_t<AffineStiffness, Lazy> ks = stiffness(form);
  s.K = ks.K0 + k * ks.K1;
  return s;
}

template <class Lazy>
AffineStiffness SmallMotionModel::stiffness(Form form) const {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const Eigen::Index n = dimension();
  AffineStiffness s;
  s.K0 = Mat::Zero(n, n);
  s.K1 = Mat::Zero(n, n);
  detail::stiffness_blocks(form, Gq_, legs_, L_, s.K0, s.K1);
  return s;
}

template <class Lazy>
Eigen::MatrixXd SmallMotionModel::mass_matrix(Form form) const {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const Eigen::Index n = dimension();
  Mat M = Mat::Zero(n, n);
  detail::mass_blocks(form, Aq_, AF_, legs_, L_, M);
  return M;
}

template <class Lazy>
Eigen::MatrixXd SmallMotionModel::damping_matrix(Form form) const {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const Eigen::Index n = dimension();
  Mat D = Mat::Zero(n, n);
  detail::damping_blocks(form, Bq_, legs_, L_, D);
  return D;
}

template <class Lazy>
Eigen::MatrixXd SmallMotionModel::paper_from_symmetric_transform() const {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const Eigen::Index n = dimension();
  Mat T = Mat::Identity(n, n);
  for (Eigen::Index j = 0; j < num_legs(); ++j) {
    const detail::lazy_t<Matrix36d, Lazy>& Lj = L_[static_cast<std::size_t>(j)];
    T.template block<6, 3>(0, 6 + 3 * j) = Lj.transpose();
  }
  return T;
}

template <class Lazy>
Eigen::MatrixXd SmallMotionModel::input_matrix(Form form) const {
  using Mat = detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const Eigen::Index n = dimension(), m = 3 * num_legs();
  Mat F = Mat::Zero(n, m);
  F.bottomRows(m).setIdentity();
  if (form == Form::Symmetric)
    for (Eigen::Index j = 0; j < num_legs(); ++j) {
      const detail::lazy_t<Matrix36d, Lazy>& Lj = L_[static_cast<std::size_t>(j)];
      F.template block<6, 3>(0, 3 * j) = -Lj.transpose();
    }
  return F;
}

WALKER_INSTANCE(hexapod_small_motion_model,
                void detail::model_aggregates<>(const detail::Matrix6d&, const std::vector<Leg>&,
                                                const std::vector<detail::Matrix36d>&,
                                                detail::Matrix6d&, detail::Matrix6d&,
                                                detail::Matrix6d&, detail::Matrix6d&,
                                                detail::Matrix6d&))
WALKER_INSTANCE(hexapod_small_motion_model,
                void detail::mass_blocks<>(Form, const detail::Matrix6d&,
                                           const detail::Matrix6d&, const std::vector<Leg>&,
                                           const std::vector<detail::Matrix36d>&,
                                           Eigen::MatrixXd&))
WALKER_INSTANCE(hexapod_small_motion_model,
                void detail::damping_blocks<>(Form, const detail::Matrix6d&,
                                              const std::vector<Leg>&,
                                              const std::vector<detail::Matrix36d>&,
                                              Eigen::MatrixXd&))
WALKER_INSTANCE(hexapod_small_motion_model,
                void detail::stiffness_blocks<>(Form, const detail::Matrix6d&,
                                                const std::vector<Leg>&,
                                                const std::vector<detail::Matrix36d>&,
                                                Eigen::MatrixXd&, Eigen::MatrixXd&))
WALKER_INSTANCE(hexapod_small_motion_model,
                void detail::require_foot_inertia_rank<>(const detail::Matrix6d&, double))
WALKER_INSTANCE(hexapod_small_motion_model,
                void detail::require_mass_positive_definite<>(const Eigen::MatrixXd&,
                                                              Eigen::LLT<Eigen::MatrixXd>&))
WALKER_INSTANCE(hexapod_small_motion_model,
                SmallMotionModel::SmallMotionModel(const Matrix6d&, std::vector<Leg>,
                                                   ModelTolerances))
WALKER_INSTANCE(hexapod_small_motion_model,
                SecondOrderSystem SmallMotionModel::matrices<>(double, Form) const)
WALKER_INSTANCE(hexapod_small_motion_model,
                AffineStiffness SmallMotionModel::stiffness<>(Form) const)
WALKER_INSTANCE(hexapod_small_motion_model,
                Eigen::MatrixXd SmallMotionModel::mass_matrix<>(Form) const)
WALKER_INSTANCE(hexapod_small_motion_model,
                Eigen::MatrixXd SmallMotionModel::damping_matrix<>(Form) const)
WALKER_INSTANCE(hexapod_small_motion_model,
                Eigen::MatrixXd SmallMotionModel::paper_from_symmetric_transform<>() const)
WALKER_INSTANCE(hexapod_small_motion_model,
                Eigen::MatrixXd SmallMotionModel::input_matrix<>(Form) const)

}  // namespace walker::hexapod
