// walker/locus/qep_callback.hpp — a one-parameter QEP family given by a callback (any
// dependence on p, not only affine):
//
//   Q(z; p) = z² M(p) + z D(p) + K(p),   at(p, pt) fills pt.M, pt.D, pt.K and their
//   p-derivatives pt.dM, pt.dD, pt.dK (all n x n).
//
// The sweeps (root_locus, root_locus_adaptive, imaginary_axis_crossings, stable_intervals) take
// it wherever they take an AffineQep; (L1) becomes dz/dp = −vᴴ(z² M' + z D' + K')u / vᴴ(2zM + D)u
// with the derivatives from the callback. with_central_differences() supplies them for a
// callback that gives only M, D, K. The callback is called concurrently from the sweep's worker
// threads (it must be thread-safe) and must be deterministic (the thread-count independence of
// the results relies on it). Its output is checked at every call: sizes (DimensionError) and
// finiteness (InvalidArgument), naming the matrix and p.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <utility>

namespace walker::locus {

/// The matrices of a QepCallback at one p.
struct QepPoint {
  Eigen::MatrixXd M, D, K;     ///< Q(z; p) = z² M + z D + K
  Eigen::MatrixXd dM, dD, dK;  ///< their derivatives in p
};

/// A general family: dimension n >= 1 and the callback at(p, out).
struct QepCallback {
  Eigen::Index n = 0;
  std::function<void(double, QepPoint&)> at;
};

/// Validates n and the callback (InvalidArgument); returns n.
inline Eigen::Index validate(const QepCallback& f, const char* where) {
  require<DimensionError>(f.n >= 1, arg_context(where, "family.n"), "must be >= 1, got ", f.n);
  require(static_cast<bool>(f.at), arg_context(where, "family.at"), "is empty (no callback)");
  return f.n;
}

namespace detail {
/// Calls f at p and checks its output.
template <class Lazy = void>
void evaluate(const QepCallback& f, double p, QepPoint& pt) {
  f.at(p, pt);
  const walker::detail::lazy_t<Eigen::MatrixXd, Lazy>* mats[6] = {&pt.M, &pt.D, &pt.K, &pt.dM, &pt.dD, &pt.dK};
  const char* names[6] = {"M", "D", "K", "dM", "dD", "dK"};
  for (int i = 0; i < 6; ++i) {
    require<DimensionError>(mats[i]->rows() == f.n && mats[i]->cols() == f.n,
                            "QepCallback at p = ", p, ": '", names[i], "' has size ",
                            mats[i]->rows(), " x ", mats[i]->cols(), ", expected ", f.n, " x ",
                            f.n);
    require(mats[i]->allFinite(), "QepCallback at p = ", p, ": '", names[i],
            "' has a non-finite entry");
  }
}
}  // namespace detail

/// A QepCallback from matrices(p, M, D, K) with the derivatives by central differences of step
/// h = rel_step (1 + |p|) (error O(h²) for smooth families; rel_step > 0, default 1e-5).
template <class Lazy = void>
QepCallback with_central_differences(
    Eigen::Index n,
    std::function<void(double, Eigen::MatrixXd&, Eigen::MatrixXd&, Eigen::MatrixXd&)> matrices,
    double rel_step = 1e-5) {
  constexpr const char* where = "with_central_differences";
  require<DimensionError>(n >= 1, arg_context(where, "n"), "must be >= 1, got ", n);
  require(static_cast<bool>(matrices), arg_context(where, "matrices"), "is empty (no callback)");
  require(std::isfinite(rel_step) && rel_step > 0, arg_context(where, "rel_step"),
          "must be finite and > 0, got ", rel_step);
  QepCallback f;
  f.n = n;
  f.at = [n, matrices = std::move(matrices), rel_step](double p, QepPoint& pt) {
    const double h = rel_step * (1 + std::abs(p));
    walker::detail::lazy_t<Eigen::MatrixXd, Lazy> Mp(n, n), Dp(n, n), Kp(n, n), Mm(n, n), Dm(n, n), Km(n, n);
    pt.M.resize(n, n);
    pt.D.resize(n, n);
    pt.K.resize(n, n);
    matrices(p, pt.M, pt.D, pt.K);
    matrices(p + h, Mp, Dp, Kp);
    matrices(p - h, Mm, Dm, Km);
    pt.dM = (Mp - Mm) / (2 * h);
    pt.dD = (Dp - Dm) / (2 * h);
    pt.dK = (Kp - Km) / (2 * h);
  };
  return f;
}

WALKER_INSTANCE(locus_qep_callback,
                void detail::evaluate<>(const QepCallback&, double, QepPoint&))
WALKER_INSTANCE(locus_qep_callback,
                QepCallback with_central_differences<>(
                    Eigen::Index,
                    std::function<void(double, Eigen::MatrixXd&, Eigen::MatrixXd&,
                                       Eigen::MatrixXd&)>,
                    double))

}  // namespace walker::locus
