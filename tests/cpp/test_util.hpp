// tests/cpp/test_util.hpp — helpers shared by the walker::poly tests.
#pragma once

#include <walker/poly.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

namespace walker_test {

using Poly = walker::poly::Polynomial<double>;
using cd = std::complex<double>;
using cld = std::complex<long double>;
inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Polynomial from DESCENDING coefficients, as written in textbooks: desc({1, 2, 3}) = z^2+2z+3.
inline Poly desc(std::initializer_list<double> d) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(d.size()));
  Eigen::Index i = 0;
  for (double x : d) v[i++] = x;
  return Poly::from_descending(v);
}

/// Random polynomial of degree n, standard normal coefficients (ASCENDING).
/// exp(uniform(log lo, log hi)): a log-uniform sample in [lo, hi].
inline double log_uniform(std::mt19937& g, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(g));
}

inline Eigen::VectorXd random_coeffs(std::mt19937& g, int n) {
  std::normal_distribution<double> N;
  Eigen::VectorXd c(n + 1);
  for (int i = 0; i <= n; ++i) c[i] = N(g);
  return c;
}

/// Monic polynomial with the given roots, computed in long double (ASCENDING).
inline std::vector<cld> poly_from_roots_ld(const std::vector<cd>& r) {
  std::vector<cld> c{cld(1)};
  for (const cd& z : r) {
    std::vector<cld> n(c.size() + 1, cld(0));
    for (std::size_t i = 0; i < c.size(); ++i) {
      n[i + 1] += c[i];
      n[i] -= c[i] * cld(z.real(), z.imag());
    }
    c = n;
  }
  return c;
}

/// Real coefficients (rounded to double) of the monic polynomial with a conjugate-closed root set.
inline Eigen::VectorXd real_coeffs_from_roots(const std::vector<cd>& r) {
  const auto c = poly_from_roots_ld(r);
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
  for (std::size_t i = 0; i < c.size(); ++i) v[static_cast<Eigen::Index>(i)] = double(c[i].real());
  return v;
}

/// Normwise backward error of z as a root of c (ASCENDING), in long double:
/// |p(z)| / sum |c_i| |z|^i.
inline double backward_error(const Eigen::VectorXd& c, cd z) {
  const cld zz(z.real(), z.imag());
  cld y = 0;
  long double s = 0;
  const long double az = std::abs(zz);
  for (Eigen::Index i = c.size() - 1; i >= 0; --i) {
    y = y * zz + static_cast<long double>(c[i]);
    s = s * az + std::abs(static_cast<long double>(c[i]));
  }
  if (s == 0) return 0;
  return static_cast<double>(std::abs(y) / s);
}

/// Reversed-polynomial backward error for |z| > 1 (avoids overflow for huge roots).
inline double backward_error_any(const Eigen::VectorXd& c, cd z) {
  if (std::abs(z) <= 1) return backward_error(c, z);
  return backward_error(c.reverse(), 1.0 / z);
}

/// Max backward error of a root set.
inline double max_backward_error(const Eigen::VectorXd& c, const Eigen::VectorXcd& r) {
  double w = 0;
  for (Eigen::Index i = 0; i < r.size(); ++i) w = std::max(w, backward_error_any(c, r[i]));
  return w;
}

/// Optimal assignment (Hungarian algorithm, O(n^3)): perm[i] = column matched to row i,
/// minimising the sum of cost(i, perm[i]).
inline std::vector<int> hungarian(const std::vector<std::vector<double>>& cost) {
  const int n = static_cast<int>(cost.size());
  const double INF = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1), v(n + 1), minv(n + 1);
  std::vector<int> p(n + 1), way(n + 1);
  std::vector<char> used(n + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), INF);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = INF;
      int j1 = 0;
      for (int j = 1; j <= n; ++j)
        if (!used[j]) {
          const double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
          if (cur < minv[j]) {
            minv[j] = cur;
            way[j] = j0;
          }
          if (minv[j] < delta) {
            delta = minv[j];
            j1 = j;
          }
        }
      for (int j = 0; j <= n; ++j)
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> perm(n);
  for (int j = 1; j <= n; ++j) perm[p[j] - 1] = j - 1;
  return perm;
}

/// Multiset distance: max over the optimal matching (by squared distance) of the relative
/// error |computed - expected| / max(1, |expected|).
inline double match_max_relative_error(const Eigen::VectorXcd& computed,
                                       const std::vector<cd>& expected) {
  const int n = static_cast<int>(expected.size());
  std::vector<std::vector<double>> cost(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) cost[i][j] = std::norm(computed[i] - expected[j]);
  const auto perm = hungarian(cost);
  double w = 0;
  for (int i = 0; i < n; ++i)
    w = std::max(w, std::abs(computed[i] - expected[perm[i]]) /
                        std::max(1.0, std::abs(expected[perm[i]])));
  return w;
}

/// True if r is in the documented order with exact conjugate pairs.
inline bool in_documented_order(const Eigen::VectorXcd& r) {
  for (Eigen::Index i = 0; i + 1 < r.size(); ++i) {
    const cd a = r[i], b = r[i + 1];
    if (a.real() < b.real()) return false;
    if (a.real() == b.real()) {
      if (std::abs(a.imag()) > std::abs(b.imag())) return false;
      if (std::abs(a.imag()) == std::abs(b.imag()) && a.imag() < b.imag()) return false;
    }
  }
  // every non-real root has its exact conjugate right after (positive first)
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    if (r[i].imag() > 0) {
      if (i + 1 >= r.size() || r[i + 1] != std::conj(r[i])) return false;
      ++i;
    } else if (r[i].imag() < 0) {
      return false;
    }
  }
  return true;
}

}  // namespace walker_test
