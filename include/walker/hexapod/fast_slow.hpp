// walker/hexapod/fast_slow.hpp — stiff legs: the fast and slow reduced problems of the
// small-motion model (hexapod.md §4, the paper's (2.1)–(2.11)) and the split of the full roots.
//
// Stiff family (2.1): C_i = λ² C_i^1, B_i = λ B_i^1, λ ≫ 1.
//  * Fast: 6N roots z_j = λ w_j + O(1), w_j the roots of det(Λ w² + 𝓜 w + 𝓝) = 0 (2.4)–(2.5).
//    Implemented with C^1 = C, B^1 = B (λ = 1), so the reduced roots ARE the leading-order
//    approximations of the fast roots: |z_fast - w| = O(1) absolute.
//  * Slow: 12 roots z = z'_j + O(1/λ), z'_j the roots of
//    det((A_q + k A_F) z² + B_q z + G_q) = 0 (2.10).
// Caveat (§4.2): where sym(A_q + k A_F) loses definiteness, a root of (2.10) passes through
// infinity; SlowReduced reports the definiteness alongside the roots.
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace walker::hexapod {

/// The fast reduced problem (2.4)–(2.5): det(Λ w² + 𝓜 w + 𝓝) = 0, 3N x 3N.
struct FastReduced {
  Eigen::MatrixXd Lambda;  ///< Λ = Λ0 - Λ1, symmetric positive definite (Schur complement of A_q in M_s)
  Eigen::MatrixXd Mcal;    ///< 𝓜 = diag(B_j), symmetric positive definite
  Eigen::MatrixXd Ncal;    ///< 𝓝 = 𝓝0 - 𝓝1, non-symmetric in general
  Eigen::VectorXcd roots;  ///< the 6N roots (QEP order)
};

/// The slow reduced problem (2.10): det(P z² + B_q z + G_q) = 0, P = A_q + k A_F, 6 x 6.
struct SlowReduced {
  Eigen::Matrix<double, 6, 6> Aq, AF, Bq, Gq;
  Eigen::Matrix<double, 6, 6> P;   ///< A_q + k A_F
  Eigen::Matrix<double, 6, 6> Ps;  ///< sym P
  Eigen::Matrix<double, 6, 6> Pa;  ///< asym P
  Eigen::VectorXcd roots;          ///< the 12 roots (QEP order; infinite ones last if P is singular)
  double min_eig_Ps;               ///< λmin(P_s)
  bool Ps_positive_definite;       ///< λmin(P_s) > 0
  double det_Ps;                   ///< det P_s (sign change = a root through infinity, §4.2)
};

namespace detail {

/// Λ, 𝓜, 𝓝 (3N x 3N) of the fast reduced problem and the scratch that computes them
/// (U, V, X: 6 x 3N; prod: 3N x 3N), sized once for N legs.
struct FastReducedWork {
  Eigen::MatrixXd U, V, X, Lambda, Mcal, Ncal, prod;
  explicit FastReducedWork(Eigen::Index num_legs)
      : U(6, 3 * num_legs), V(6, 3 * num_legs), X(6, 3 * num_legs),
        Lambda(3 * num_legs, 3 * num_legs), Mcal(3 * num_legs, 3 * num_legs),
        Ncal(3 * num_legs, 3 * num_legs), prod(3 * num_legs, 3 * num_legs) {}
};

/// (2.5) at gain k into w (sized for s.num_legs() legs), without allocation: the one
/// computation of fast_reduced() and StabilityWorkspace. `s` is a SmallMotionModel or a
/// workspace's SmallMotionMatrices (num_legs(), leg(j), L(j), A_q()); aq_llt receives the
/// Cholesky factor of A_q (failure: NumericalError naming `where`).
template <class Model>
void fast_reduced_into(
    const Model& s, double k,
    Eigen::LLT<walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Model>>& aq_llt,
    walker::detail::lazy_t<FastReducedWork, Model>& w, const char* where) {
  w.Lambda.setZero();
  w.Mcal.setZero();
  w.Ncal.setZero();
  for (Eigen::Index j = 0; j < s.num_legs(); ++j) {
    const auto& leg = s.leg(j);  // (auto: dependent on Model, analysed on use)
    const auto& Lj = s.L(j);
    w.U.template middleCols<3>(3 * j) = Lj.transpose() * leg.A0 - leg.A_star.transpose();
    w.V.template middleCols<3>(3 * j) = Lj.transpose() * leg.C;
    w.Lambda.template block<3, 3>(3 * j, 3 * j) = leg.A0 + leg.A;  // Λ0
    w.Mcal.template block<3, 3>(3 * j, 3 * j) = leg.B;             // 𝓜
    w.Ncal.template block<3, 3>(3 * j, 3 * j) = (1 + k) * leg.C;   // 𝓝0
  }
  aq_llt.compute(s.A_q());
  require<NumericalError>(aq_llt.info() == Eigen::Success, where,
                          ": Cholesky factorisation of A_q failed");
  w.X = w.U;
  aq_llt.solveInPlace(w.X);  // A_q^{-1} U
  w.prod.noalias() = w.U.transpose() * w.X;
  w.Lambda -= w.prod;  // Λ1 (2.5)
  w.prod.noalias() = 0.5 * w.Lambda + 0.5 * w.Lambda.transpose();  // linalg::sym
  w.Lambda.swap(w.prod);
  w.Ncal.noalias() -= k * (w.X.transpose() * w.V);  // 𝓝1 (2.5)
}

/// The scaled slow problem of condition (2.12), S = diag(E3, E3/ℓ) (2.11):
/// G = S G_q S, B = S B_q S, P = S (A_q + k A_F) S. `s` as for fast_reduced_into.
template <class Model, class Out>
void slow_scaled_into(const Model& s, double k, double ell, Out& G, Out& B, Out& P) {
  using M6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Model>;
  walker::detail::lazy_t<Eigen::Matrix<double, 6, 1>, Model> sd;
  sd << 1, 1, 1, 1 / ell, 1 / ell, 1 / ell;
  const auto S = sd.asDiagonal();
  G = S * s.G_q() * S;
  B = S * s.B_q() * S;
  P = S * M6(s.A_q() + k * s.A_F()) * S;
}

}  // namespace detail

/// Fast reduced problem (2.4)–(2.5) at gain k, with C^1 = C, B^1 = B:
///   U_i = L_i'A_i^0 - A_i^{*'} (6x3), A_q = A + Σ L_i'A_i^0 L_i,
///   Λ = diag(A_j^0 + A_j) - [U_i' A_q^{-1} U_j],  𝓜 = diag(B_j),
///   𝓝 = diag((1+k) C_j) - k [U_i' A_q^{-1} L_j' C_j].
/// compute_roots = false skips the 6N roots (for callers that solve (2.4) themselves, e.g. the
/// Metelitsyn test with eigenvectors); `roots` is then empty.
template <class Lazy = void>
FastReduced fast_reduced(const walker::detail::lazy_t<SmallMotionModel, Lazy>& model, double k,
                         bool compute_roots = true) {
  require(std::isfinite(k), arg_context("fast_reduced", "k"), "is not finite (", k, ")");
  detail::FastReducedWork w(model.num_legs());
  Eigen::LLT<walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>> llt;
  detail::fast_reduced_into(model, k, llt, w, "fast_reduced");
  walker::detail::lazy_t<FastReduced, Lazy> f;
  f.Lambda = std::move(w.Lambda);
  f.Mcal = std::move(w.Mcal);
  f.Ncal = std::move(w.Ncal);
  // finite k can still overflow 𝓝 (k = 1e300, the hypothesis fuzz profile)
  require(f.Ncal.allFinite(), arg_context("fast_reduced", "k"),
          "the stiffness term (1+k) C - k U'A_q^{-1}L'C (2.5) overflows the floating-point range at k = ", k);
  if (compute_roots) f.roots = linalg::quadratic_eigen(f.Lambda, f.Mcal, f.Ncal).values;  // (2.4)
  return f;
}

/// Slow reduced problem (2.10) at gain k.
template <class Lazy = void>
SlowReduced slow_reduced(const walker::detail::lazy_t<SmallMotionModel, Lazy>& model, double k) {
  require(std::isfinite(k), arg_context("slow_reduced", "k"), "is not finite (", k, ")");
  walker::detail::lazy_t<SlowReduced, Lazy> s;
  s.Aq = model.A_q();
  s.AF = model.A_F();
  s.Bq = model.B_q();
  s.Gq = model.G_q();
  s.P = s.Aq + k * s.AF;
  // finite k can still overflow P (k = 1e300, the hypothesis fuzz profile)
  require(s.P.allFinite(), arg_context("slow_reduced", "k"),
          "P = A_q + k A_F (2.10) overflows the floating-point range at k = ", k);
  s.Ps = linalg::sym(s.P);
  s.Pa = linalg::asym(s.P);
  s.min_eig_Ps = linalg::lambda_min(s.Ps);
  s.Ps_positive_definite = s.min_eig_Ps > 0;
  s.det_Ps = s.Ps.determinant();
  // det of a finite P_s can overflow (k = 1e300: 6 eigenvalues ~ 1e300; the hypothesis fuzz
  // profile)
  require<NumericalError>(std::isfinite(s.det_Ps), "slow_reduced: det P_s overflows the "
                          "floating-point range at k = ", k, " (λmin(P_s) = ", s.min_eig_Ps, ")");
  s.roots = linalg::quadratic_eigen(s.P, s.Bq, s.Gq).values;  // (2.10)
  return s;
}

/// Split of the full roots into fast and slow (hexapod.md §9) and their match to the reduced roots.
struct RootSplit {
  std::vector<Eigen::Index> fast;  ///< indices into the full root vector: the 6N largest moduli
  std::vector<Eigen::Index> slow;  ///< the other 12
  double separation;               ///< min |fast| / max |slow|: > 1 meaningful, ≫ 1 asymptotic
  bool Ps_positive_definite;       ///< of the slow problem (caveat §4.2)
  Eigen::VectorXd fast_match_error;  ///< |z_fast[i] - matched fast reduced root|, parallel to `fast`
  Eigen::VectorXd slow_match_error;  ///< |z_slow[i] - matched slow reduced root|, parallel to `slow`
  Eigen::VectorXcd fast_reference;   ///< the fast reduced root matched to fast[i]
  Eigen::VectorXcd slow_reference;   ///< the slow reduced root matched to slow[i]
};

/// Split `full_roots` (the 6N + 12 roots of the model at gain k) by modulus — the 6N largest
/// are fast — and match each group to the fast (2.4) / slow (2.10) reduced roots by optimal
/// assignment (minimal sum of squared distances).
template <class Lazy = void>
RootSplit split_roots(const walker::detail::lazy_t<SmallMotionModel, Lazy>& model, double k,
                      const Eigen::Ref<const Eigen::VectorXcd>& full_roots) {
  using CVec = walker::detail::lazy_t<Eigen::VectorXcd, Lazy>;
  constexpr const char* where = "split_roots";
  const Eigen::Index N = model.num_legs(), nf = 6 * N, n = nf + 12;
  require<DimensionError>(full_roots.size() == n, arg_context(where, "full_roots"),
                          "must hold the 6N + 12 = ", n, " roots of the model, got ",
                          full_roots.size());
  std::vector<Eigen::Index> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), Eigen::Index(0));
  std::stable_sort(idx.begin(), idx.end(), [&full_roots](Eigen::Index a, Eigen::Index b) {
    return std::abs(full_roots[a]) > std::abs(full_roots[b]);
  });
  RootSplit r;
  r.fast.assign(idx.begin(), idx.begin() + nf);
  r.slow.assign(idx.begin() + nf, idx.end());
  const double min_fast = std::abs(full_roots[r.fast.back()]);
  const double max_slow = std::abs(full_roots[r.slow.front()]);
  r.separation = max_slow > 0 ? min_fast / max_slow : std::numeric_limits<double>::infinity();

  const FastReduced f = fast_reduced(model, k);
  const SlowReduced s = slow_reduced(model, k);
  r.Ps_positive_definite = s.Ps_positive_definite;
  auto match = [&full_roots](const std::vector<Eigen::Index>& group, const CVec& ref,
                             Eigen::VectorXd& err, Eigen::VectorXcd& matched) {
    CVec z(static_cast<Eigen::Index>(group.size()));
    for (std::size_t i = 0; i < group.size(); ++i)
      z[static_cast<Eigen::Index>(i)] = full_roots[group[i]];
    const linalg::RootMatch mr = linalg::match_roots(z, ref);
    err = mr.error;
    matched.resize(z.size());
    for (Eigen::Index i = 0; i < z.size(); ++i)
      matched[i] = ref[mr.index[static_cast<std::size_t>(i)]];
  };
  match(r.fast, f.roots, r.fast_match_error, r.fast_reference);
  match(r.slow, s.roots, r.slow_match_error, r.slow_reference);
  return r;
}

/// split_roots() on the model's own roots at gain k (characteristic_roots()).
template <class Lazy = void>
RootSplit split_roots(const walker::detail::lazy_t<SmallMotionModel, Lazy>& model, double k) {
  return split_roots(model, k, characteristic_roots(model, k).qep.values);
}

WALKER_INSTANCE(hexapod_fast_slow,
                FastReduced fast_reduced<>(const SmallMotionModel&, double, bool))
WALKER_INSTANCE(hexapod_fast_slow, SlowReduced slow_reduced<>(const SmallMotionModel&, double))
WALKER_INSTANCE(hexapod_fast_slow,
                RootSplit split_roots<>(const SmallMotionModel&, double,
                                        const Eigen::Ref<const Eigen::VectorXcd>&))
WALKER_INSTANCE(hexapod_fast_slow, RootSplit split_roots<>(const SmallMotionModel&, double))

}  // namespace walker::hexapod
