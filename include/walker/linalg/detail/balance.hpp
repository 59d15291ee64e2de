// walker/linalg/detail/balance.hpp — diagonal balancing of a real square matrix.
//
// Parlett & Reinsch, "Balancing a matrix for calculation of eigenvalues and eigenvectors",
// Numer. Math. 13 (1969), in the form of LAPACK >= 3.5 dgebal (scaling only, no permutation;
// 2-norms of rows and columns, James, Langou & Lowery, "On matrix balancing and eigenvector
// computation", arXiv:1401.5766): find D = diag(d), d_i powers of 2 (exact), such that
// D^{-1} A D has rows and columns of comparable norm. Eigenvalues are unchanged (similarity);
// an eigenvector v_b of the balanced matrix gives v = D v_b for A.
#pragma once

#include <walker/instance.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace walker::linalg::detail {

/// Balance A in place (A <- D^{-1} A D) and MULTIPLY d by the scaling (pass d = ones).
/// Returns the number of sweeps used (<= max_sweeps). No allocation.
template <class Lazy = void>
int balance(walker::detail::lazy_t<Eigen::Ref<Eigen::MatrixXd>, Lazy> A,
            walker::detail::lazy_t<Eigen::Ref<Eigen::VectorXd>, Lazy> d, int max_sweeps = 100) {
  constexpr double radix = 2.0;
  constexpr double factor = 0.95;
  const double sfmin1 = std::numeric_limits<double>::min() / std::numeric_limits<double>::epsilon();
  const double sfmax1 = 1.0 / sfmin1;
  const double sfmin2 = sfmin1 * radix;
  const double sfmax2 = 1.0 / sfmin2;
  const Eigen::Index N = A.rows();
  int sweep = 0;
  bool noconv = true;
  while (noconv && sweep < max_sweeps) {
    ++sweep;
    noconv = false;
    for (Eigen::Index i = 0; i < N; ++i) {
      double c = A.col(i).norm();
      double r = A.row(i).norm();
      if (c == 0.0 || r == 0.0) continue;
      if (!std::isfinite(c) || !std::isfinite(r)) return sweep;  // leave it to the solver
      // (LAPACK also tracks the largest entries for its over/underflow guards; the 2-norms
      // bound them from above, which is enough away from the extremes of the range.)
      double g = r / radix;
      double f = 1.0;
      const double s = c + r;
      while (c < g && std::max(f, c) < sfmax2 && std::min(r, g) > sfmin2) {
        f *= radix;
        c *= radix;
        r /= radix;
        g /= radix;
      }
      g = c / radix;
      while (g >= r && r < sfmax2 && std::min({f, c, g}) > sfmin2) {
        f /= radix;
        c /= radix;
        g /= radix;
        r *= radix;
      }
      if (c + r >= factor * s) continue;  // not worth it
      if (f < 1.0 && d[i] < 1.0 && f * d[i] <= sfmin1) continue;
      if (f > 1.0 && d[i] > 1.0 && d[i] >= sfmax1 / f) continue;
      d[i] *= f;
      noconv = true;
      A.row(i) *= 1.0 / f;  // exact: f is a power of 2
      A.col(i) *= f;
    }
  }
  return sweep;
}

WALKER_INSTANCE(linalg_detail_balance,
                int balance<>(Eigen::Ref<Eigen::MatrixXd>, Eigen::Ref<Eigen::VectorXd>, int))

}  // namespace walker::linalg::detail
