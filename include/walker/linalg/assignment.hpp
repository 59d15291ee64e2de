// walker/linalg/assignment.hpp — optimal assignment (Hungarian algorithm) and multiset matching
// of root sets.
//
// Root sets are compared as MULTISETS, never by index (hexapod.md §3): match_roots() pairs
// every computed root with a distinct reference root so that the sum of squared distances is
// minimal, then reports the per-root distances.
//
// Algorithm: the O(n^2 m) shortest-augmenting-path form of the Hungarian method with
// potentials (Kuhn 1955, Munkres 1957; the Jonker–Volgenant style formulation), for an
// n x m cost matrix with n <= m (every row gets a distinct column).
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace walker::linalg {

/// Optimal assignment for an n x m cost matrix, n <= m: returns col[i] (distinct columns)
/// minimising sum_i cost(i, col[i]). Costs must be finite (+inf is not allowed; use a large
/// finite penalty). An empty matrix gives an empty assignment.
template <class = void>
std::vector<Eigen::Index> optimal_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost) {
  constexpr const char* where = "optimal_assignment";
  const Eigen::Index n = cost.rows(), m = cost.cols();
  require<DimensionError>(n <= m, arg_context(where, "cost"),
                          "needs at most as many rows as columns, got ", n, "x", m);
  require_finite(cost, where, "cost");
  std::vector<Eigen::Index> result(static_cast<std::size_t>(n), -1);
  if (n == 0) return result;
  const double INF = std::numeric_limits<double>::infinity();
  // 1-based potentials u (rows), v (columns); p[j] = row matched to column j (0 = none).
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<Eigen::Index> p(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  for (Eigen::Index i = 1; i <= n; ++i) {
    p[0] = i;
    Eigen::Index j0 = 0;
    std::fill(minv.begin(), minv.end(), INF);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const Eigen::Index i0 = p[j0];
      double delta = INF;
      Eigen::Index j1 = 0;
      for (Eigen::Index j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (Eigen::Index j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const Eigen::Index j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (Eigen::Index j = 1; j <= m; ++j)
    if (p[j] != 0) result[static_cast<std::size_t>(p[j] - 1)] = j - 1;
  return result;
}

/// Result of match_roots().
struct RootMatch {
  std::vector<Eigen::Index> index;  ///< index[i]: reference root matched to computed root i
  Eigen::VectorXd error;            ///< |computed(i) - reference(index[i])|
  double max_error = 0;             ///< max of error (0 for empty input)
};

/// Multiset matching: each of the n computed roots gets a distinct one of the m >= n reference
/// roots, minimising the sum of squared distances. Non-finite roots (e.g. infinite QEP
/// eigenvalues) are matched among themselves first: a pair with a non-finite member costs a
/// large penalty (so finite roots prefer finite partners) and reports error +inf unless both
/// are infinite, which counts as an exact match.
template <class = void>
RootMatch match_roots(const Eigen::Ref<const Eigen::VectorXcd>& computed,
                      const Eigen::Ref<const Eigen::VectorXcd>& reference) {
  constexpr const char* where = "match_roots";
  const Eigen::Index n = computed.size(), m = reference.size();
  require<DimensionError>(n <= m, arg_context(where, "reference"),
                          "must hold at least as many roots as 'computed' (", n, "), got ", m);
  auto finite = [](const std::complex<double>& z) {
    return std::isfinite(z.real()) && std::isfinite(z.imag());
  };
  // Penalty larger than any finite-finite cost (scaled to the data).
  double scale = 1;
  for (Eigen::Index i = 0; i < n; ++i)
    if (finite(computed[i])) scale = std::max(scale, std::norm(computed[i]));
  for (Eigen::Index j = 0; j < m; ++j)
    if (finite(reference[j])) scale = std::max(scale, std::norm(reference[j]));
  const double big = 16 * scale * static_cast<double>(std::max<Eigen::Index>(m, 1)) + 1;
  Eigen::MatrixXd cost(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      const bool fi = finite(computed[i]), fj = finite(reference[j]);
      if (fi && fj) cost(i, j) = std::norm(computed[i] - reference[j]);
      else if (!fi && !fj) cost(i, j) = 0;
      else cost(i, j) = big;
    }
  RootMatch r;
  r.index = optimal_assignment(cost);
  r.error.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> a = computed[i], b = reference[r.index[static_cast<std::size_t>(i)]];
    const bool fa = finite(a), fb = finite(b);
    r.error[i] = (fa && fb) ? std::abs(a - b) : ((!fa && !fb) ? 0.0
                                                             : std::numeric_limits<double>::infinity());
    r.max_error = std::max(r.max_error, r.error[i]);
  }
  return r;
}

WALKER_INSTANCE(linalg_assignment,
                std::vector<Eigen::Index> optimal_assignment<>(
                    const Eigen::Ref<const Eigen::MatrixXd>&))
WALKER_INSTANCE(linalg_assignment,
                RootMatch match_roots<>(const Eigen::Ref<const Eigen::VectorXcd>&,
                                        const Eigen::Ref<const Eigen::VectorXcd>&))

}  // namespace walker::linalg
