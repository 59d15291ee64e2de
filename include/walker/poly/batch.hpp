// walker/poly/batch.hpp — roots of many polynomials of one degree, in parallel.
//
// COEFFICIENT ORDER HERE IS DESCENDING (the Python/numpy-facing layout): row i of
// descending_coeffs is  d[i,0] z^n + d[i,1] z^(n-1) + ... + d[i,n].
// (Polynomial and RootSolver use ASCENDING order.)
// ROOT ORDER per row: as roots() — real part descending, ties |imag| ascending, conjugate
// pairs adjacent with positive imaginary part first (see roots.hpp).
//
// Parallelism: walker's one pool (walker/detail/parallel_for.hpp) over chunks of 256 rows, one
// RootSolver per worker (no allocation inside the loop). Every row is computed by the same
// deterministic code, so the result is bit-identical for any thread count. A chunk stops at
// its first bad row and the lowest failing chunk's exception is rethrown in the caller: the
// one with the smallest row index. No global state: threads live for one call.
#pragma once

#include <walker/detail/parallel_for.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/poly/polynomial.hpp>
#include <walker/poly/roots.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <complex>
#include <exception>
#include <string>
#include <vector>

namespace walker::poly {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixXcd =
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

namespace detail {

/// Rows per chunk of the shared pool (walker/detail/parallel_for.hpp): fixed, so the split
/// does not depend on the thread count.
inline constexpr std::size_t kBatchChunk = 256;

/// Re-raise e (a walker::Error or other std::exception) with a row/entry prefix, same type.
template <class Prefix>
[[noreturn]] inline void rethrow_with(const std::exception& e, const Prefix& prefix) {
  if (dynamic_cast<const DimensionError*>(&e)) fail<DimensionError>(prefix, e.what());
  if (dynamic_cast<const InvalidArgument*>(&e)) fail<InvalidArgument>(prefix, e.what());
  if (dynamic_cast<const NumericalError*>(&e)) fail<NumericalError>(prefix, e.what());
  fail<Error>(prefix, e.what());
}

}  // namespace detail

/// Roots of each ROW of descending_coeffs (DESCENDING coefficients, one polynomial per row,
/// all of degree cols-1, every leading coefficient nonzero). Result row i holds the roots of
/// row i in the documented order. threads: 0 = hardware_concurrency(), 1 = serial in the
/// calling thread. Throws InvalidArgument naming the first bad row.
template <class Lazy = void>
RowMatrixXcd roots_batch(const walker::detail::lazy_t<Eigen::Ref<const RowMatrixXd>, Lazy>& descending_coeffs,
                         int threads = 0) {
  using Solver = RootSolver<walker::detail::lazy_t<double, Lazy>>;  // RootSolver<double>, analysed on use
  constexpr const char* where = "roots_batch";
  const Eigen::Index rows = descending_coeffs.rows(), cols = descending_coeffs.cols();
  if (cols < 2)
    fail<DimensionError>(arg_context(where, "descending_coeffs"), "has ", cols,
                         " columns: need degree >= 1 (at least 2 coefficients per row)");
  if (cols - 1 > kMaxDegree)
    fail<InvalidArgument>(arg_context(where, "descending_coeffs"), "degree ", cols - 1,
                          " exceeds kMaxDegree = ", kMaxDegree);
  walker::detail::ParallelOptions po;
  po.threads = walker::detail::resolve_threads(threads, static_cast<std::size_t>(rows), where);
  po.chunk = detail::kBatchChunk;
  walker::detail::lazy_t<RowMatrixXcd, Lazy> out(rows, cols - 1);
  if (rows == 0) return out;
  std::vector<Solver> solvers(po.threads, Solver(cols - 1));
  std::vector<std::vector<double>> bounds(po.threads,
                                          std::vector<double>(static_cast<std::size_t>(cols - 1)));
  walker::detail::parallel_for(static_cast<std::size_t>(rows), po, [&](unsigned w, std::size_t b0,
                                                                        std::size_t e0) {
    Solver& solver = solvers[w];
    std::vector<double>& bound = bounds[w];
    const auto b = static_cast<Eigen::Index>(b0), e = static_cast<Eigen::Index>(e0);
    for (Eigen::Index i = b; i < e; ++i) {
      const double* row = descending_coeffs.data() + i * descending_coeffs.outerStride();
      if (row[0] == 0.0)
        fail<InvalidArgument>(arg_context(where, "descending_coeffs"), "row ", i,
                              ": leading coefficient is zero (all rows must have degree ",
                              cols - 1, ")");
      try {
        // stride -1 from the last entry reads the DESCENDING row as ASCENDING, in place
        solver.solve_strided(row + (cols - 1), -1, cols, out.data() + i * out.outerStride(),
                             bound.data(), where, "descending_coeffs");
      } catch (const std::exception& ex) {
        detail::rethrow_with(ex, std::string("row ") + std::to_string(i) + ": ");
      }
    }
  });
  return out;
}

/// Roots of p0 + k p1 for each k in ks (row j = roots at ks[j], documented order); degree =
/// max(trimmed degrees of p0, p1). No branch tracking. Throws InvalidArgument naming the k at
/// which the leading coefficient vanishes (degree drop) or if ks has a non-finite entry.
template <class Lazy = void>
RowMatrixXcd roots_sweep(const Polynomial<double>& p0, const Polynomial<double>& p1,
                         const Eigen::Ref<const Eigen::VectorXd>& ks, int threads = 0) {
  using Solver = RootSolver<walker::detail::lazy_t<double, Lazy>>;  // RootSolver<double>, analysed on use
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  constexpr const char* where = "roots_sweep";
  require_finite(ks, where, "ks");
  const Polynomial<walker::detail::lazy_t<double, Lazy>> q0 = p0.trimmed(), q1 = p1.trimmed();
  const Eigen::Index n = std::max(q0.degree(), q1.degree());
  if (n < 1)
    fail<InvalidArgument>(arg_context(where, "p0"),
                          "p0 and p1 are both constant: p0 + k p1 has no roots");
  Vec c0 = Vec::Zero(n + 1), c1 = Vec::Zero(n + 1);
  c0.head(q0.degree() + 1) = q0.coefficients();
  c1.head(q1.degree() + 1) = q1.coefficients();
  const Eigen::Index rows = ks.size();
  walker::detail::ParallelOptions po;
  po.threads = walker::detail::resolve_threads(threads, static_cast<std::size_t>(rows), where);
  po.chunk = detail::kBatchChunk;
  walker::detail::lazy_t<RowMatrixXcd, Lazy> out(rows, n);
  if (rows == 0) return out;
  std::vector<Solver> solvers(po.threads, Solver(n));
  std::vector<std::vector<double>> bounds(po.threads, std::vector<double>(static_cast<std::size_t>(n)));
  std::vector<std::vector<double>> cs(po.threads, std::vector<double>(static_cast<std::size_t>(n + 1)));
  walker::detail::parallel_for(static_cast<std::size_t>(rows), po, [&](unsigned w, std::size_t b0,
                                                                        std::size_t e0) {
    Solver& solver = solvers[w];
    std::vector<double>& bound = bounds[w];
    std::vector<double>& c = cs[w];
    const auto b = static_cast<Eigen::Index>(b0), e = static_cast<Eigen::Index>(e0);
    for (Eigen::Index j = b; j < e; ++j) {
      const double k = ks[j];
      for (Eigen::Index i = 0; i <= n; ++i) c[i] = c0[i] + k * c1[i];
      if (c[n] == 0.0)
        fail<InvalidArgument>(arg_context(where, "ks"), "entry ", j, " (k = ", k,
                              "): the leading coefficient of p0 + k*p1 vanishes (degree drop)");
      try {
        solver.solve_strided(c.data(), 1, n + 1, out.data() + j * out.outerStride(),
                             bound.data(), where, "p0 + k*p1");
      } catch (const std::exception& ex) {
        detail::rethrow_with(ex, std::string("entry ") + std::to_string(j) + " (k = " +
                                     std::to_string(k) + "): ");
      }
    }
  });
  return out;
}

WALKER_INSTANCE(poly_batch, RowMatrixXcd roots_batch<>(const Eigen::Ref<const RowMatrixXd>&, int))
WALKER_INSTANCE(poly_batch,
                RowMatrixXcd roots_sweep<>(const Polynomial<double>&, const Polynomial<double>&,
                                           const Eigen::Ref<const Eigen::VectorXd>&, int))

}  // namespace walker::poly
