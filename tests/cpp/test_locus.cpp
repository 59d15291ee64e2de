// Tests of walker/locus (root_locus.hpp, adaptive.hpp, crossings.hpp): branch continuity against
// closed-form root sets (a block-diagonal family with exact crossings and collisions, the
// isotropic model of hexapod.md §5) with a greedy nearest-neighbour baseline that swaps, the
// sensitivities (L1) against the closed form, the adaptive sweep against a dense grid, the
// crossings against walker::poly's exact gain intervals, against dense bisection and against a
// crossing built by a spectral shift, thread-count independence (bit for bit), bad input; the
// columns on coarse grids against the branches of a fine continuation (an independent tracker
// on the values alone, below), the real root through z = 0 on coarse grids against its closed
// form, the fast grid step without allocation.
#include "alloc_counter.hpp"
#include "hexapod_model_util.hpp"
#include "instrumented.hpp"

#include "catch.hpp"

#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/locus/adaptive.hpp>
#include <walker/locus/asymptotics.hpp>
#include <walker/locus/batch.hpp>
#include <walker/locus/crossings.hpp>
#include <walker/locus/gain_family.hpp>
#include <walker/hexapod/physical_model.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/locus/root_locus.hpp>
#include <walker/poly/gain_intervals.hpp>

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace walker_test;
using walker::locus::AffineQep;
using walker::locus::Crossing;
using walker::locus::LocusOptions;
using walker::locus::RootLocus;
using cd = std::complex<double>;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

namespace {

MatrixXd locus_random_orthogonal(std::mt19937& g, Eigen::Index n) {
  std::normal_distribution<double> N;
  MatrixXd X(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) X(i, j) = N(g);
  Eigen::HouseholderQR<MatrixXd> qr(X);
  return qr.householderQ() * MatrixXd::Identity(n, n);
}

/// Label of z: index of the root set holding the nearest exact root; -1 if two sets are within
/// `amb` (relative) of each other there (a crossing point: either label is right).
int label_of(cd z, const std::vector<std::vector<cd>>& sets, double amb = 1e-6) {
  double best = std::numeric_limits<double>::infinity(), second = best;
  int lb = -1;
  for (std::size_t m = 0; m < sets.size(); ++m) {
    double d = std::numeric_limits<double>::infinity();
    for (const cd& r : sets[m]) d = std::min(d, std::abs(z - r));
    if (d < best) {
      second = best;
      best = d;
      lb = static_cast<int>(m);
    } else if (d < second) {
      second = d;
    }
  }
  if (second - best <= amb * (1 + std::abs(z))) return -1;
  return lb;
}

/// Number of label changes along the columns of `roots` (rows = grid points); also the largest
/// distance of a root to its labelled set.
struct SwapCount {
  int swaps = 0;
  double max_dist = 0;
};
template <class Sets>
SwapCount count_swaps(const Eigen::MatrixXcd& roots, const VectorXd& ps, Sets&& sets_at) {
  SwapCount sc;
  std::vector<int> last(static_cast<std::size_t>(roots.cols()), -1);
  for (Eigen::Index i = 0; i < roots.rows(); ++i) {
    const auto sets = sets_at(ps[i]);
    for (Eigen::Index b = 0; b < roots.cols(); ++b) {
      const cd z = roots(i, b);
      const int l = label_of(z, sets);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& s : sets)
        for (const cd& r : s) d = std::min(d, std::abs(z - r));
      sc.max_dist = std::max(sc.max_dist, d / (1 + std::abs(z)));
      if (l < 0) continue;
      auto& lb = last[static_cast<std::size_t>(b)];
      if (lb >= 0 && lb != l) ++sc.swaps;
      lb = l;
    }
  }
  return sc;
}

/// Greedy nearest-neighbour baseline: column order of the first row, then each column in turn
/// takes the nearest unused root of the next row (the naive tracker).
Eigen::MatrixXcd greedy_track(const Eigen::MatrixXcd& sorted_rows) {
  Eigen::MatrixXcd out = sorted_rows;
  const Eigen::Index N = sorted_rows.cols();
  for (Eigen::Index i = 1; i < sorted_rows.rows(); ++i) {
    std::vector<char> used(static_cast<std::size_t>(N), 0);
    for (Eigen::Index b = 0; b < N; ++b) {
      Eigen::Index best = -1;
      double bd = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < N; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double d = std::abs(sorted_rows(i, j) - out(i - 1, b));
        if (d < bd) {
          bd = d;
          best = j;
        }
      }
      used[static_cast<std::size_t>(best)] = 1;
      out(i, b) = sorted_rows(i, best);
    }
  }
  return out;
}

/// Solver-ordered roots per grid point (the raw input of any tracker).
Eigen::MatrixXcd raw_rows(const AffineQep& q, const VectorXd& ps) {
  const Eigen::Index n = q.M0.rows();
  Eigen::MatrixXcd rows(ps.size(), 2 * n);
  for (Eigen::Index i = 0; i < ps.size(); ++i) {
    const double p = ps[i];
    rows.row(i) = walker::linalg::quadratic_eigen(q.M0 + p * q.M1, q.D0 + p * q.D1, q.K0 + p * q.K1)
                      .values.transpose();
  }
  return rows;
}

/// Block family z² + d_j z + (a_j + p b_j), rotated by a random orthogonal Q (M = E).
struct Blocks {
  std::vector<double> d, a, b;
  AffineQep qep(std::mt19937& g) const {
    const auto n = static_cast<Eigen::Index>(d.size());
    const MatrixXd Q = locus_random_orthogonal(g, n);
    auto rot = [&](const std::vector<double>& v) {
      VectorXd x(n);
      for (Eigen::Index i = 0; i < n; ++i) x[i] = v[static_cast<std::size_t>(i)];
      MatrixXd R = Q * x.asDiagonal() * Q.transpose();
      return MatrixXd((R + R.transpose()) / 2);
    };
    return walker::locus::stiffness_family(MatrixXd::Identity(n, n), rot(d), rot(a), rot(b));
  }
  std::vector<std::vector<cd>> sets(double p) const {
    std::vector<std::vector<cd>> s;
    for (std::size_t j = 0; j < d.size(); ++j) {
      const cd disc = std::sqrt(cd(d[j] * d[j] / 4 - a[j] - p * b[j], 0.0));
      s.push_back({-d[j] / 2 + disc, -d[j] / 2 - disc});
    }
    return s;
  }
};

// three blocks with equal damping whose pairs cross exactly at p = 3, 5 and 7.5; two blocks with
// real-axis collisions: real -> complex at p = 6, complex -> real at p = 6.875
const Blocks kBlocks{{1, 1, 1, 4, 3}, {4, 10, 1, 1, 5}, {1, 0.2, 2, 0.5, -0.4}};

/// Exact root sets of the isotropic model at k: the six quartics (3.6) and the pair (5.1).
std::vector<std::vector<cd>> isotropic_sets(const walker::hexapod::IsotropicModel& m, double k) {
  std::vector<std::vector<cd>> s;
  for (const auto& q : m.quartics(k)) {
    const auto r = walker::poly::roots(q).values;
    s.emplace_back(r.data(), r.data() + r.size());
  }
  const auto r2 = walker::poly::roots(m.redistribution_quadratic(k)).values;
  s.emplace_back(r2.data(), r2.data() + r2.size());
  return s;
}

double max_real_at(const AffineQep& q, double p) {
  const auto z = walker::linalg::quadratic_eigen(q.M0 + p * q.M1, q.D0 + p * q.D1, q.K0 + p * q.K1).values;
  return max_real(z);
}

/// base with its roots shifted by -s, s = Re of its rightmost root at p = kstar (Q(z + s) =
/// z² M + z (D + 2sM) + (K + sD + s² M)): that root lies on the imaginary axis at kstar.
/// Returns the rightmost root of base at kstar through `top`.
AffineQep shifted_family(const AffineQep& base, double kstar, cd& top) {
  const auto z = walker::linalg::quadratic_eigen(base.M0, base.D0, base.K0 + kstar * base.K1).values;
  top = z[0];  // rightmost root (documented order)
  const double s = top.real();
  AffineQep q = base;
  q.D0 = base.D0 + 2 * s * base.M0;
  q.K0 = base.K0 + s * base.D0 + s * s * base.M0;
  return q;
}

/// Quadratic companion form of the degree-2n family p0 + k p1 (ASCENDING coefficients):
/// rows 0..n-2 [.. z², −1 ..], last row r_j = c_{2j} + c_{2j+1} z, r_{n-1} adds c_{2n} z²;
/// det Q(z; k) = p0(z) + k p1(z).
AffineQep companion_family(const VectorXd& a, const VectorXd& b) {
  const Eigen::Index n = (a.size() - 1) / 2;
  AffineQep q;
  for (MatrixXd* X : {&q.M0, &q.M1, &q.D0, &q.D1, &q.K0, &q.K1}) X->setZero(n, n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    q.M0(i, i) = 1;
    q.K0(i, i + 1) = -1;
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    q.K0(n - 1, j) = a[2 * j];
    q.K1(n - 1, j) = b[2 * j];
    q.D0(n - 1, j) = a[2 * j + 1];
    q.D1(n - 1, j) = b[2 * j + 1];
  }
  q.M0(n - 1, n - 1) = a[2 * n];
  q.M1(n - 1, n - 1) = b[2 * n];
  return q;
}

/// Real monic polynomial (ASCENDING) with the given conjugate-closed roots.
VectorXd poly_from_roots(const std::vector<cd>& r) {
  std::vector<cd> c{1.0};
  for (const cd& z : r) {
    std::vector<cd> nc(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      nc[i + 1] += c[i];
      nc[i] -= c[i] * z;
    }
    c = nc;
  }
  VectorXd v(static_cast<Eigen::Index>(c.size()));
  for (std::size_t i = 0; i < c.size(); ++i) v[static_cast<Eigen::Index>(i)] = c[i].real();
  return v;
}

bool bitwise_equal(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols()) return false;
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const cd x = A(i, j), y = B(i, j);
      const bool nx = std::isnan(x.real()) || std::isnan(x.imag());
      const bool ny = std::isnan(y.real()) || std::isnan(y.imag());
      if (nx != ny || (!nx && !(x == y))) return false;
    }
  return true;
}


struct FineUnionFind {
  std::vector<int> parent;
  explicit FineUnionFind(Eigen::Index n) : parent(static_cast<std::size_t>(n)) {
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  }
  int find(Eigen::Index a) {
    auto u = static_cast<std::size_t>(a);
    while (parent[u] != static_cast<int>(u)) {
      parent[u] = parent[static_cast<std::size_t>(parent[u])];
      u = static_cast<std::size_t>(parent[u]);
    }
    return static_cast<int>(u);
  }
  void unite(Eigen::Index a, Eigen::Index b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

/// The fine continuation of the roots of q through the points outs: rows (outs.size() x 2n, in
/// the reference's branch order) and, per interval [outs[i], outs[i + 1]], the labels of the
/// branches that were exchangeable on the way (one label per group).
struct FineContinuation {
  Eigen::MatrixXcd rows;
  std::vector<std::vector<int>> groups;
  long steps = 0, rejected = 0;
};

/// Values only (walker::linalg::QuadraticEigenSolver per step; no eigenvectors, no
/// sensitivities, no root_locus code). Roots within `cluster` (relative) of each other form a
/// cluster, predicted by the cubic extrapolation of its centroid through the last four points
/// (the centroid of an isolated cluster is smooth, also through a collision inside it) plus each
/// member's offset. A step is taken only if every branch's nearest new root lies in one cluster
/// and every root of another cluster is 100 times farther from the prediction than both its
/// observed error and its error estimate |cubic − quadratic extrapolation|: the steps are 100
/// times finer than the spacing of the roots requires. Otherwise the step is halved; only at the
/// minimum step (1e-10 of the span) are unresolved branches accepted as exchangeable (their
/// history restarts). Exchangeable for an interval: the members of one cluster, and branches
/// accepted together at the minimum step, anywhere on the interval.
inline FineContinuation fine_continuation(const AffineQep& q, const VectorXd& outs,
                                          double cluster = 1e-3) {
  const Eigen::Index N = 2 * q.M0.rows();
  walker::linalg::QuadraticEigenSolver solver;
  auto solve = [&](double p) -> VectorXcd {
    const MatrixXd M = q.M0 + p * q.M1, D = q.D0 + p * q.D1, K = q.K0 + p * q.K1;
    return solver.compute(M, D, K).values;
  };
  auto same_cluster = [&](cd a, cd b) {
    return std::abs(a - b) <= 0.5 * cluster * (std::abs(a) + std::abs(b)) + 1e-300;
  };
  auto clusters = [&](const VectorXcd& v, FineUnionFind& uf) {
    for (Eigen::Index a = 0; a < N; ++a)
      for (Eigen::Index b = a + 1; b < N; ++b)
        if (same_cluster(v[a], v[b])) uf.unite(a, b);
  };
  auto side = [](cd z) { return std::abs(z.imag()) <= 1e-10 * std::abs(z) ? 0 : (z.imag() > 0 ? 1 : -1); };
  const double span = std::abs(outs[outs.size() - 1] - outs[0]);
  const double h_max = span / 1000, h_min = 1e-10 * span;
  const double dir = outs.size() > 1 && outs[1] < outs[0] ? -1.0 : 1.0;
  FineContinuation fc;
  fc.rows.resize(outs.size(), N);
  std::vector<double> hp;        // the last <= 4 points
  std::vector<VectorXcd> hz;     // branch values there
  std::vector<int> valid(static_cast<std::size_t>(N), 4);  // trusted history points per branch
  double p = outs[0];
  VectorXcd z = solve(p);
  hp.push_back(p);
  hz.push_back(z);
  fc.rows.row(0) = z.transpose();
  double h = h_min;  // a tiny first step: the constant predictor separates every pair
  VectorXcd zp(N), w;
  VectorXd est(N);
  for (Eigen::Index i = 1; i < outs.size(); ++i) {
    const double x = outs[i];
    FineUnionFind interval(N);
    clusters(z, interval);
    while (dir * (x - p) > 0) {
      const bool last = h >= std::abs(x - p) * (1 - 1e-12);
      const double pn = last ? x : p + dir * h;
      const double hh = std::abs(pn - p);
      w = solve(pn);
      // predictions: the centroid of b's current cluster, extrapolated, plus b's offset
      FineUnionFind cz(N);
      clusters(z, cz);
      for (Eigen::Index b = 0; b < N; ++b) {
        int m = static_cast<int>(hp.size());
        for (Eigen::Index a = 0; a < N; ++a)
          if (cz.find(a) == cz.find(b)) m = std::min(m, valid[static_cast<std::size_t>(a)]);
        m = std::max(m, 1);
        auto centroid = [&](std::size_t k) {
          cd s = 0;
          int c = 0;
          for (Eigen::Index a = 0; a < N; ++a)
            if (cz.find(a) == cz.find(b)) {
              s += hz[k][a];
              ++c;
            }
          return s / static_cast<double>(c);
        };
        auto lagrange = [&](int pts) {
          const std::size_t k0 = hp.size() - static_cast<std::size_t>(pts);
          cd acc = 0;
          for (std::size_t a = k0; a < hp.size(); ++a) {
            double L = 1;
            for (std::size_t c = k0; c < hp.size(); ++c)
              if (c != a) L *= (pn - hp[c]) / (hp[a] - hp[c]);
            acc += L * centroid(a);
          }
          return acc;
        };
        const cd c3 = lagrange(m), c2 = m > 1 ? lagrange(m - 1) : c3;
        zp[b] = c3 + (z[b] - centroid(hp.size() - 1));
        est[b] = std::abs(c3 - c2);
      }
      // groups of new roots: their clusters, and every root within 100 x the error of a
      // prediction (not across the real axis: a complex root meets it only with its conjugate)
      FineUnionFind cw(N), g(N);
      clusters(w, cw);
      clusters(w, g);
      std::vector<Eigen::Index> nearest(static_cast<std::size_t>(N));
      for (Eigen::Index b = 0; b < N; ++b) {
        Eigen::Index j = 0;
        for (Eigen::Index k = 1; k < N; ++k)
          if (std::abs(w[k] - zp[b]) < std::abs(w[j] - zp[b])) j = k;
        nearest[static_cast<std::size_t>(b)] = j;
        const double r = 100 * std::max(std::abs(w[j] - zp[b]), est[b]);
        const int s = side(z[b]) == side(w[j]) ? side(z[b]) : 0;
        for (Eigen::Index k = 0; k < N; ++k)
          if (std::abs(w[k] - zp[b]) <= r && !(s != 0 && side(w[k]) == -s)) g.unite(k, j);
      }
      std::vector<int> roots_in(static_cast<std::size_t>(N), 0), preds_in(static_cast<std::size_t>(N), 0);
      std::vector<char> unresolved(static_cast<std::size_t>(N), 0);
      for (Eigen::Index k = 0; k < N; ++k) {
        ++roots_in[static_cast<std::size_t>(g.find(k))];
        for (Eigen::Index k2 = 0; k2 < N; ++k2)
          if (g.find(k) == g.find(k2) && cw.find(k) != cw.find(k2)) unresolved[static_cast<std::size_t>(g.find(k))] = 1;
      }
      for (Eigen::Index b = 0; b < N; ++b) ++preds_in[static_cast<std::size_t>(g.find(nearest[static_cast<std::size_t>(b)]))];
      const bool counts = roots_in == preds_in;
      const bool any_unresolved = std::find(unresolved.begin(), unresolved.end(), 1) != unresolved.end();
      if ((!counts || any_unresolved) && h > h_min && hh > h_min) {
        h = std::max(hh / 2, h_min);
        ++fc.rejected;
        continue;
      }
      if (!counts) throw std::runtime_error("fine continuation: no step at p = " + std::to_string(p));
      // inside each group: the optimal assignment of the distance to the predictions
      VectorXcd znew(N);
      for (Eigen::Index root = 0; root < N; ++root) {
        if (g.find(root) != root) continue;
        std::vector<Eigen::Index> bs, js;
        for (Eigen::Index b = 0; b < N; ++b)
          if (g.find(nearest[static_cast<std::size_t>(b)]) == root) bs.push_back(b);
        for (Eigen::Index k = 0; k < N; ++k)
          if (g.find(k) == root) js.push_back(k);
        MatrixXd cost(static_cast<Eigen::Index>(bs.size()), static_cast<Eigen::Index>(js.size()));
        for (std::size_t a = 0; a < bs.size(); ++a)
          for (std::size_t c = 0; c < js.size(); ++c)
            cost(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c)) = std::min(std::abs(w[js[c]] - zp[bs[a]]), 1e12);
        const auto pa = walker::linalg::optimal_assignment(cost);
        for (std::size_t a = 0; a < bs.size(); ++a) {
          znew[bs[a]] = w[js[static_cast<std::size_t>(pa[a])]];
          if (bs.size() > 1) interval.unite(bs[a], bs[0]);
          if (unresolved[static_cast<std::size_t>(root)]) valid[static_cast<std::size_t>(bs[a])] = 0;
        }
      }
      z = znew;
      p = pn;
      ++fc.steps;
      hp.push_back(p);
      hz.push_back(z);
      if (hp.size() > 4) {
        hp.erase(hp.begin());
        hz.erase(hz.begin());
      }
      for (auto& v : valid) v = std::min(v + 1, 4);
      h = std::min(hh * 1.5, h_max);
      if (last) break;
    }
    clusters(z, interval);
    fc.rows.row(i) = z.transpose();
    std::vector<int> lab(static_cast<std::size_t>(N));
    for (Eigen::Index b = 0; b < N; ++b) lab[static_cast<std::size_t>(b)] = interval.find(b);
    fc.groups.push_back(lab);
  }
  return fc;
}

/// Rows of `coarse` (the points outs[0], outs[stride], ... of fc) whose columns do not equal
/// the fine continuation's branches: column b must hold, at every row, the reference branch it
/// started as (matched by value at row 0), up to exchanges inside the groups met since the
/// previous row; values compared to rtol (1 + |z|). The first mismatch is described in `first`.
inline int fine_mismatches(const Eigen::MatrixXcd& coarse, const FineContinuation& fc,
                           Eigen::Index stride, double rtol, std::string* first = nullptr) {
  const Eigen::Index N = coarse.cols();
  std::vector<Eigen::Index> pi(static_cast<std::size_t>(N)), next;
  auto match = [&](Eigen::Index ci, Eigen::Index ri, const std::vector<int>* lab) {
    MatrixXd cost(N, N);
    for (Eigen::Index b = 0; b < N; ++b)
      for (Eigen::Index c = 0; c < N; ++c) {
        const cd r = fc.rows(ri, c);
        const bool allowed = !lab || (*lab)[static_cast<std::size_t>(pi[static_cast<std::size_t>(b)])] == (*lab)[static_cast<std::size_t>(c)];
        cost(b, c) = allowed ? std::min(std::abs(coarse(ci, b) - r) / (1 + std::abs(r)), 1e6) : 1e6;
      }
    next = walker::linalg::optimal_assignment(cost);
    double worst = 0;
    for (Eigen::Index b = 0; b < N; ++b) worst = std::max(worst, cost(b, next[static_cast<std::size_t>(b)]));
    return worst;
  };
  match(0, 0, nullptr);
  pi = next;
  int bad = 0;
  for (Eigen::Index i = 1; i < coarse.rows(); ++i) {
    FineUnionFind uf(N);
    for (Eigen::Index t = (i - 1) * stride; t < i * stride; ++t)
      for (Eigen::Index b = 0; b < N; ++b) uf.unite(b, fc.groups[static_cast<std::size_t>(t)][static_cast<std::size_t>(b)]);
    std::vector<int> lab(static_cast<std::size_t>(N));
    for (Eigen::Index b = 0; b < N; ++b) lab[static_cast<std::size_t>(b)] = uf.find(b);
    const double worst = match(i, i * stride, &lab);
    if (worst > rtol) {
      if (bad == 0 && first) *first = "row " + std::to_string(i) + ": |dz| / (1 + |z|) = " + std::to_string(worst);
      ++bad;
      match(i, i * stride, nullptr);  // resynchronise
    }
    pi = next;
  }
  return bad;
}

}  // namespace

TEST_CASE("root_locus: block family with exact crossings and real-axis collisions, every column "
          "stays in one block's closed-form root set and the sensitivities equal -b/(2z+d), a "
          "greedy nearest-neighbour tracker swaps (closed form)",
          "[locus]") {
  std::mt19937 g(7001);
  const AffineQep q = kBlocks.qep(g);
  auto sets = [](double p) { return kBlocks.sets(p); };
  // grid B: the crossings fall inside steps; grid A (h = 0.25): exactly on grid points (T4)
  const VectorXd psB = walker::locus::uniform_grid(0, 10, 40);
  const RootLocus LB = walker::locus::root_locus(q, psB);
  const SwapCount trackedB = count_swaps(LB.roots, psB, sets);
  const SwapCount greedyB = count_swaps(greedy_track(raw_rows(q, psB)), psB, sets);
  const VectorXd ps = walker::locus::uniform_grid(0, 10, 41);
  const RootLocus L = walker::locus::root_locus(q, ps);
  REQUIRE(L.roots.rows() == 41);
  REQUIRE(L.roots.cols() == 10);
  const SwapCount tracked = count_swaps(L.roots, ps, sets);
  const SwapCount greedy = count_swaps(greedy_track(raw_rows(q, ps)), ps, sets);
  std::printf("[locus] blocks: grid B tracked swaps %d (max dist %.2e), greedy swaps %d; grid A "
              "(crossings on grid points) tracked swaps %d (max dist %.2e), greedy swaps %d; max "
              "rel predictor error %.3e\n",
              trackedB.swaps, trackedB.max_dist, greedyB.swaps, tracked.swaps, tracked.max_dist,
              greedy.swaps, L.max_predictor_error.maxCoeff());
  CHECK(trackedB.swaps == 0);
  CHECK(trackedB.max_dist <= 1e-8);
  CHECK(greedyB.swaps > 0);
  CHECK(tracked.swaps == 0);
  // grid A holds the collision p = 6 itself: a defective double root, computed to ~sqrt(eps)
  CHECK(tracked.max_dist <= 1e-7);
  // with eigenvectors at every point (LocusOptions::vectors): the same branches as the fast
  // step (T6), and (L1) everywhere
  LocusOptions ov;
  ov.vectors = true;
  const RootLocus LV = walker::locus::root_locus(q, ps, ov);
  CHECK(count_swaps(LV.roots, ps, sets).swaps == 0);
  const double fast_vs_vectors =
      ((L.roots - LV.roots).cwiseAbs().array() / (1.0 + LV.roots.cwiseAbs().array())).maxCoeff();
  std::printf("[locus] blocks: fast step vs vectors everywhere, max |dz| / (1 + |z|) = %.3e\n",
              fast_vs_vectors);
  CHECK(fast_vs_vectors <= 1e-7);  // (the defective double root at p = 6: ~sqrt(eps))
  // (L1) against the closed form dz/dp = -b/(2z + d) of the labelled block (away from collisions)
  double worst = 0;
  long compared = 0;
  for (Eigen::Index i = 0; i < LV.roots.rows(); ++i) {
    const auto s = kBlocks.sets(ps[i]);
    for (Eigen::Index b = 0; b < LV.roots.cols(); ++b) {
      const int l = label_of(LV.roots(i, b), s);
      if (l < 0) continue;
      const auto u = static_cast<std::size_t>(l);
      const cd den = 2.0 * LV.roots(i, b) + kBlocks.d[u];
      if (std::abs(den) < 0.2) continue;  // near a collision (derivative unbounded)
      const cd exact = -kBlocks.b[u] / den;
      const cd got = LV.slope(i, b);
      if (std::isnan(got.real())) continue;
      worst = std::max(worst, std::abs(got - exact) / (1 + std::abs(exact)));
      ++compared;
    }
  }
  std::printf("[locus] blocks: max |dz/dp - closed form| / (1 + |.|) = %.3e over %ld roots\n",
              worst, compared);
  CHECK(compared >= 300);
  CHECK(worst <= 1e-9);
}

TEST_CASE("root_locus: isotropic model (hexapod.md §5), every tracked column stays within one "
          "exact mode's root set (quartic (3.6) or pair (5.1)) for every k, a greedy "
          "nearest-neighbour baseline on the same grid swaps",
          "[locus]") {
  std::mt19937 g(7002);
  const walker::hexapod::IsotropicModel model = random_isotropic_model(g, 3, moderate_leg());
  const AffineQep q = walker::locus::gain_family(model.to_small_motion_model());
  const VectorXd ps = walker::locus::uniform_grid(0, 40, 81);
  const RootLocus L = walker::locus::root_locus(q, ps);
  auto sets = [&](double k) { return isotropic_sets(model, k); };
  const SwapCount tracked = count_swaps(L.roots, ps, sets);
  const SwapCount greedy = count_swaps(greedy_track(raw_rows(q, ps)), ps, sets);
  std::printf("[locus] isotropic N=3: tracked swaps %d (max dist %.2e), greedy swaps %d, max rel "
              "predictor error %.3e\n",
              tracked.swaps, tracked.max_dist, greedy.swaps, L.max_predictor_error.maxCoeff());
  CHECK(tracked.swaps == 0);
  LocusOptions ov;
  ov.vectors = true;  // the (T1)-(T5) step at every point tracks the same exact branches
  const SwapCount trackedV = count_swaps(walker::locus::root_locus(q, ps, ov).roots, ps, sets);
  CHECK(trackedV.swaps == 0);
  CHECK(trackedV.max_dist <= 1e-10);
  CHECK(tracked.max_dist <= 1e-8);
  CHECK(greedy.swaps > 0);
}

TEST_CASE("root_locus and crossings: results are bit for bit identical for 1, 2, 3 and "
          "hardware threads (random hexapod model)",
          "[locus][threads]") {
  std::mt19937 g(7003);
  cd top;  // a crossing at k = 12 (shifted_family), so that crossings are compared too
  const AffineQep q = shifted_family(walker::locus::gain_family(random_model(g)), 12, top);
  // (33 points under sanitizers: tests/cpp/instrumented.hpp)
  const VectorXd ps = walker::locus::uniform_grid(0, 30, walker_test::instrumented_count(97, 33));
  LocusOptions o1;
  o1.threads = 1;
  const RootLocus ref = walker::locus::root_locus(q, ps, o1);
  const auto cref = walker::locus::imaginary_axis_crossings(q, 0, 30, o1);
  std::printf("[locus] threads: %ld points x %ld roots, %zu crossings compared bit for bit\n",
              static_cast<long>(ref.roots.rows()), static_cast<long>(ref.roots.cols()), cref.size());
  REQUIRE_FALSE(cref.empty());
  LocusOptions ov1 = o1;
  ov1.vectors = true;
  const RootLocus refv = walker::locus::root_locus(q, ps, ov1);
  for (unsigned t : {2u, 3u, 0u}) {
    LocusOptions o;
    o.threads = t;
    LocusOptions ov = o;
    ov.vectors = true;
    const RootLocus LV = walker::locus::root_locus(q, ps, ov);
    CHECK(bitwise_equal(LV.roots, refv.roots));
    CHECK(bitwise_equal(LV.slope, refv.slope));
    const RootLocus L = walker::locus::root_locus(q, ps, o);
    CHECK(bitwise_equal(L.roots, ref.roots));
    CHECK(bitwise_equal(L.slope, ref.slope));
    CHECK(bitwise_equal(L.predictor_error.cast<cd>(), ref.predictor_error.cast<cd>()));
    const auto c = walker::locus::imaginary_axis_crossings(q, 0, 30, o);
    REQUIRE(c.size() == cref.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      CHECK(c[i].p == cref[i].p);
      CHECK(c[i].z == cref[i].z);
      CHECK(c[i].branch == cref[i].branch);
    }
  }
}

TEST_CASE("root_locus_adaptive: reaches the predictor tolerance and matches a dense reference "
          "grid (linear interpolation of the branches) with far fewer points (random hexapod "
          "model)",
          "[locus]") {
  std::mt19937 g(7004);
  RandomModelSpec spec;
  spec.legs = 3;
  const AffineQep q = walker::locus::gain_family(random_model(g, spec));
  const double tol = 1e-4;
  const RootLocus A = walker::locus::root_locus_adaptive(q, 0, 20, tol);
  // (1001 reference points under sanitizers: tests/cpp/instrumented.hpp)
  const VectorXd dense = walker::locus::uniform_grid(0, 20, walker_test::instrumented_count(4001, 1001));
  const Eigen::MatrixXcd ref = raw_rows(q, dense);
  double worst = 0;
  Eigen::Index seg = 0;
  for (Eigen::Index i = 0; i < dense.size(); ++i) {
    const double p = dense[i];
    while (seg + 2 < A.p.size() && A.p[seg + 1] < p) ++seg;
    const double t = (p - A.p[seg]) / (A.p[seg + 1] - A.p[seg]);
    const VectorXcd zi = ((1 - t) * A.roots.row(seg) + t * A.roots.row(seg + 1)).transpose();
    const VectorXcd zr = ref.row(i).transpose();
    const auto m = walker::linalg::match_roots(zi, zr);
    for (Eigen::Index b = 0; b < zi.size(); ++b)
      worst = std::max(worst, m.error[b] / (1 + std::abs(zr[m.index[static_cast<std::size_t>(b)]])));
  }
  std::printf("[locus] adaptive tol %.0e: %ld points (dense reference %ld), rejected %ld, forced "
              "%ld, max rel predictor error %.3e, max interpolation error vs dense %.3e\n",
              tol, static_cast<long>(A.p.size()), static_cast<long>(dense.size()),
              static_cast<long>(A.rejected_steps), static_cast<long>(A.forced_steps),
              A.max_predictor_error.maxCoeff(), worst);
  CHECK(A.p[0] == 0);
  CHECK(A.p[A.p.size() - 1] == 20);
  CHECK(A.forced_steps == 0);
  CHECK(A.max_predictor_error.maxCoeff() <= tol);
  CHECK(worst <= tol);
  CHECK(A.p.size() * 10 < 4001);
}

TEST_CASE("imaginary_axis_crossings: isotropic model over negative k, crossings equal "
          "walker::poly::stable_gain_intervals of the six quartics (3.6) and the pair (5.1) "
          "(k and omega), stable_intervals equal the exact stable set",
          "[locus]") {
  std::mt19937 g(7005);
  const walker::hexapod::IsotropicModel model = random_isotropic_model(g, 3, moderate_leg());
  const AffineQep q = walker::locus::gain_family(model.to_small_motion_model());
  const double kmax = 3;
  // exact: union of the crossings of the seven polynomial families (each quartic crosses once,
  // where its Hurwitz determinant a1a2a3 - a1²a4 - a0a3², linear in k, vanishes: §5.3)
  std::vector<walker::poly::GainCrossing> exact;
  std::vector<std::vector<walker::poly::GainInterval>> stable_sets;
  auto exact_on = [&](double lo) {
    exact.clear();
    stable_sets.clear();
    for (const auto& f : model.quartics_affine()) {
      const auto s = walker::poly::stable_gain_intervals(f.p0, f.p1, lo, kmax);
      for (const auto& c : s.crossings) exact.push_back(c);
      stable_sets.push_back(s.intervals);
    }
    const auto r0 = model.redistribution_quadratic(0), r1 = model.redistribution_quadratic(1);
    const walker::poly::Polynomial<double> p1 = r1 - r0;
    const auto s = walker::poly::stable_gain_intervals(r0, p1, lo, kmax);
    for (const auto& c : s.crossings) exact.push_back(c);
    stable_sets.push_back(s.intervals);
  };
  exact_on(-1e3);
  double kmin = 0;
  for (const auto& c : exact) kmin = std::min(kmin, 1.1 * c.k);
  exact_on(kmin);
  std::sort(exact.begin(), exact.end(),
            [](const walker::poly::GainCrossing& a, const walker::poly::GainCrossing& b) {
              return a.k < b.k;
            });
  const auto got = walker::locus::imaginary_axis_crossings(q, kmin, kmax);
  std::printf("[locus] isotropic crossings on [%.2f, %.0f]: %zu exact (poly), %zu found\n", kmin,
              kmax, exact.size(), got.size());
  REQUIRE(exact.size() == 7);
  REQUIRE(got.size() == exact.size());
  double dk = 0, dw = 0;
  int mult = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    dk = std::max(dk, std::abs(got[i].p - exact[i].k) / (1 + std::abs(exact[i].k)));
    dw = std::max(dw, std::abs(got[i].omega - exact[i].omega) / (1 + exact[i].omega));
    mult = std::max(mult, got[i].multiplicity);
    CHECK(got[i].direction == walker::locus::CrossingDirection::Stabilising);
  }
  std::printf("[locus] isotropic crossings: max |dk|/(1+|k|) = %.3e, max |domega|/(1+omega) = "
              "%.3e, largest multiplicity %d (3N - 6 = 3 redistribution copies)\n",
              dk, dw, mult);
  CHECK(mult == 3);
  CHECK(dk <= 1e-9);
  CHECK(dw <= 1e-8);
  // stable set: the intersection of the seven; here (k*, kmax] with k* the largest crossing
  const auto st = walker::locus::stable_intervals(q, kmin, kmax);
  REQUIRE(st.size() == 1);
  CHECK(std::abs(st[0].lower - exact.back().k) <= 1e-9 * (1 + std::abs(exact.back().k)));
  CHECK_FALSE(st[0].lower_closed);
  CHECK(st[0].upper == kmax);
  CHECK(st[0].upper_closed);
  for (const auto& s : stable_sets) {
    REQUIRE_FALSE(s.empty());
    CHECK(s.back().upper == kmax);
    CHECK(s.back().lower <= st[0].lower + 1e-9);
  }
}

TEST_CASE("imaginary_axis_crossings: random affine polynomial families p0 + k p1 of degree 4 and "
          "6 as quadratic companion QEPs (M1, D1, K1 != 0) equal walker::poly::"
          "stable_gain_intervals (k, omega, stable intervals)",
          "[locus]") {
  std::mt19937 g(7006);
  std::normal_distribution<double> N;
  std::uniform_real_distribution<double> U(0.2, 2.0);
  int total = 0, iters = 0;
  double dk = 0, dw = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const int n = trial % 2 == 0 ? 2 : 3;
    std::vector<cd> r;
    for (int j = 0; j < n; ++j) {
      const double re = -U(g) * 0.5, im = U(g);
      r.push_back({re, im});
      r.push_back({re, -im});
    }
    const VectorXd a = poly_from_roots(r);  // Hurwitz at k = 0, monic
    VectorXd b(2 * n + 1);
    for (int j = 0; j < 2 * n; ++j) b[j] = N(g);
    b[2 * n] = 0.05 * std::clamp(N(g), -1.0, 1.0);  // leading coefficient 1 + k b stays > 0
    const AffineQep q = companion_family(a, b);
    const double kmin = -4, kmax = 4;
    const auto ex = walker::poly::stable_gain_intervals(walker::poly::Polynomial<double>(a),
                                                        walker::poly::Polynomial<double>(b), kmin, kmax);
    std::vector<walker::poly::GainCrossing> exact;
    for (const auto& c : ex.crossings)
      if (c.kind != 2) exact.push_back(c);
    const auto got = walker::locus::imaginary_axis_crossings(q, kmin, kmax);
    INFO("trial " << trial);
    REQUIRE(got.size() == exact.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      dk = std::max(dk, std::abs(got[i].p - exact[i].k) / (1 + std::abs(exact[i].k)));
      dw = std::max(dw, std::abs(got[i].omega - exact[i].omega) / (1 + exact[i].omega));
    }
    total += static_cast<int>(got.size());
    for (const auto& c : got) iters += c.iterations;
    const auto st = walker::locus::stable_intervals(q, kmin, kmax);
    REQUIRE(st.size() == ex.intervals.size());
    for (std::size_t i = 0; i < st.size(); ++i) {
      CHECK(std::abs(st[i].lower - ex.intervals[i].lower) <= 1e-9 * (1 + std::abs(st[i].lower)));
      CHECK(std::abs(st[i].upper - ex.intervals[i].upper) <= 1e-9 * (1 + std::abs(st[i].upper)));
      CHECK(st[i].lower_closed == ex.intervals[i].lower_closed);
      CHECK(st[i].upper_closed == ex.intervals[i].upper_closed);
    }
  }
  std::printf("[locus] companion families: %d crossings (%.1f eigenproblems each in the "
              "refinement), max |dk|/(1+|k|) = %.3e, max |domega|/(1+omega) = %.3e\n",
              total, static_cast<double>(iters) / std::max(total, 1), dk, dw);
  CHECK(total >= 8);
  CHECK(dk <= 1e-9);
  CHECK(dw <= 1e-8);
}

TEST_CASE("stable_intervals: random hexapod models, the interval ends equal dense bisection on "
          "max Re z (independent of tracking)",
          "[locus]") {
  std::mt19937 g(7007);
  int boundaries = 0;
  double worst = 0;
  // (one model of 3 and one of 6 legs under sanitizers: tests/cpp/instrumented.hpp)
  for (int trial = 0; trial < walker_test::instrumented_count(4, 2); ++trial) {
    RandomModelSpec spec;
    spec.legs = trial % 2 == 0 ? 3 : 6;
    spec.a_star_scale = 0.3;
    const AffineQep q = walker::locus::gain_family(random_model(g, spec));
    const double kmax = 200;
    // reference: sign changes of max Re z on a dense grid, bisected to 1e-14 relative
    const VectorXd grid = walker::locus::uniform_grid(0, kmax, 801);
    std::vector<double> ref;
    double prev = max_real_at(q, grid[0]);
    for (Eigen::Index i = 1; i < grid.size(); ++i) {
      const double cur = max_real_at(q, grid[i]);
      if ((prev < 0) != (cur < 0)) {
        double a = grid[i - 1], b = grid[i];
        const bool a_neg = prev < 0;
        while (b - a > 1e-14 * std::max(1.0, std::abs(a))) {
          const double m = a + (b - a) / 2;
          if ((max_real_at(q, m) < 0) == a_neg) a = m;
          else b = m;
        }
        ref.push_back(a + (b - a) / 2);
      }
      prev = cur;
    }
    const auto st = walker::locus::stable_intervals(q, 0, kmax);
    std::vector<double> ends;
    for (const auto& s : st) {
      if (s.lower > 0) ends.push_back(s.lower);
      if (s.upper < kmax) ends.push_back(s.upper);
    }
    INFO("trial " << trial);
    REQUIRE(ends.size() == ref.size());
    for (std::size_t i = 0; i < ends.size(); ++i)
      worst = std::max(worst, std::abs(ends[i] - ref[i]) / (1 + std::abs(ref[i])));
    boundaries += static_cast<int>(ref.size());
    REQUIRE_FALSE(st.empty());
    CHECK(st[0].lower == 0);  // stable at k = 0 (hexapod.md §3)
    CHECK(st[0].lower_closed);
  }
  std::printf("[locus] random models: %d stability boundaries, max |dk|/(1+k) vs bisection = %.3e\n",
              boundaries, worst);
  CHECK(worst <= 1e-9);
}

TEST_CASE("imaginary_axis_crossings: a random model shifted so that its rightmost root lies on "
          "the imaginary axis at a chosen k (z -> z + s) crosses exactly there with omega = Im z "
          "(closed form)",
          "[locus]") {
  std::mt19937 g(7008);
  double dk = 0, dw = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const AffineQep base = walker::locus::gain_family(random_model(g));
    const double kstar = 1.0 + 3.7 * trial;
    cd top;
    const AffineQep q = shifted_family(base, kstar, top);
    const auto cr = walker::locus::imaginary_axis_crossings(q, 0, 2 * kstar + 2);
    const Crossing* best = nullptr;
    for (const auto& c : cr)
      if (!best || std::abs(c.p - kstar) < std::abs(best->p - kstar)) best = &c;
    INFO("trial " << trial);
    REQUIRE(best != nullptr);
    dk = std::max(dk, std::abs(best->p - kstar) / kstar);
    dw = std::max(dw, std::abs(best->omega - std::abs(top.imag())) / (1 + std::abs(top.imag())));
  }
  std::printf("[locus] shifted roots: max |dk|/k = %.3e, max |domega|/(1+omega) = %.3e\n", dk, dw);
  CHECK(dk <= 1e-9);
  CHECK(dw <= 1e-9);
}

TEST_CASE("branch_power_fits: isotropic model for k -> infinity, 6N branches fit |z| ~ k^(1/2) and "
          "12 fit |z| ~ k^(-1/2), the slow ones with coefficient (gamma/M_n)^(1/2) (hexapod.md "
          "§4, §5.4)",
          "[locus]") {
  std::mt19937 g(7010);
  const int legs = 3;
  const walker::hexapod::IsotropicModel model = random_isotropic_model(g, legs, moderate_leg());
  const AffineQep q = walker::locus::gain_family(model.to_small_motion_model());
  VectorXd ps(41);
  for (Eigen::Index i = 0; i < ps.size(); ++i) ps[i] = std::pow(10.0, 4.0 + 2.0 * i / 40.0);
  const RootLocus L = walker::locus::root_locus(q, ps);
  const auto fits = walker::locus::branch_power_fits(L, 1e5);
  int fast = 0, slow = 0;
  double worst = 0;
  std::vector<double> slow_coeffs;
  for (const auto& f : fits) {
    if (std::abs(f.exponent - 0.5) <= 0.01) ++fast;
    if (std::abs(f.exponent + 0.5) <= 0.01) {
      ++slow;
      slow_coeffs.push_back(f.coefficient);
    }
    worst = std::max(worst, std::min(std::abs(f.exponent - 0.5), std::abs(f.exponent + 0.5)));
  }
  std::printf("[locus] power fits k in [1e5, 1e6]: %d fast (1/2), %d slow (-1/2), max |alpha "
              "-+ 1/2| = %.2e\n",
              fast, slow, worst);
  CHECK(fast == 6 * legs);
  CHECK(slow == 12);
  // slow coefficients: (γ/M_n)^{1/2}, each twice (a conjugate pair)
  std::sort(slow_coeffs.begin(), slow_coeffs.end());
  std::vector<double> expect;
  for (int n = 0; n < 6; ++n) {
    const double c = std::sqrt(moderate_leg().gamma / model.normal_modes().Mn[n]);
    expect.push_back(c);
    expect.push_back(c);
  }
  std::sort(expect.begin(), expect.end());
  REQUIRE(slow_coeffs.size() == expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i)
    CHECK(std::abs(slow_coeffs[i] - expect[i]) <= 1e-2 * expect[i]);
  CHECK_THROWS_AS(walker::locus::branch_power_fits(L, 0), walker::InvalidArgument);
  CHECK_THROWS_AS(walker::locus::branch_power_fits(L, 1e7), walker::InvalidArgument);
}

TEST_CASE("locus: bad input raises (sizes, NaN, non-monotone grid, bad range, tolerance and "
          "options)",
          "[locus]") {
  std::mt19937 g(7009);
  const AffineQep good = kBlocks.qep(g);
  const VectorXd ps = walker::locus::uniform_grid(0, 1, 5);
  AffineQep bad = good;
  bad.K1 = MatrixXd::Zero(4, 4);
  CHECK_THROWS_AS(walker::locus::root_locus(bad, ps), walker::DimensionError);
  bad = good;
  bad.M0 = MatrixXd::Zero(5, 4);
  CHECK_THROWS_AS(walker::locus::root_locus(bad, ps), walker::DimensionError);
  bad = good;
  bad.D1(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(walker::locus::root_locus(bad, ps), walker::InvalidArgument);
  VectorXd back = ps;
  back[3] = back[1];
  CHECK_THROWS_AS(walker::locus::root_locus(good, back), walker::InvalidArgument);
  CHECK_THROWS_AS(walker::locus::root_locus(good, VectorXd()), walker::DimensionError);
  VectorXd nan_grid = ps;
  nan_grid[2] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(walker::locus::root_locus(good, nan_grid), walker::InvalidArgument);
  CHECK_THROWS_AS(walker::locus::root_locus_adaptive(good, 1, 0, 1e-3), walker::InvalidArgument);
  CHECK_THROWS_AS(walker::locus::root_locus_adaptive(good, 0, 1, 0), walker::InvalidArgument);
  CHECK_THROWS_AS(walker::locus::root_locus_adaptive(good, 0, 1, -1), walker::InvalidArgument);
  LocusOptions o;
  o.vector_weight = -1;
  CHECK_THROWS_AS(walker::locus::root_locus(good, ps, o), walker::InvalidArgument);
  o = {};
  o.max_points = 3;
  CHECK_THROWS_AS(walker::locus::root_locus_adaptive(good, 0, 10, 1e-12, o), walker::NumericalError);
  CHECK_THROWS_AS(walker::locus::imaginary_axis_crossings(good, 0,
                                                          std::numeric_limits<double>::quiet_NaN()),
                  walker::InvalidArgument);
  CHECK_THROWS_AS(walker::locus::stable_intervals(good, 2, 2), walker::InvalidArgument);
  CHECK_THROWS_WITH(walker::locus::root_locus(bad, ps), Catch::Contains("qep.D1"));
}

TEST_CASE("locus batches: every family result equals its one-by-one call, bit for bit "
          "(invariant, random hexapod models with a crossing each)",
          "[locus][threads]") {
  std::mt19937 g(7010);
  std::vector<AffineQep> qs;
  for (int i = 0; i < walker_test::instrumented_count(3, 2); ++i) {
    cd top;
    qs.push_back(shifted_family(walker::locus::gain_family(random_model(g)), 5.0 + 4.0 * i, top));
  }
  LocusOptions o;
  o.threads = 2;
  const VectorXd ps = walker::locus::uniform_grid(0, 20, 41);
  const auto grid = walker::locus::root_locus_batch(qs, ps, o);
  const auto adaptive = walker::locus::root_locus_adaptive_batch(qs, 0, 20, 1e-2, o);
  const auto cross = walker::locus::imaginary_axis_crossings_batch(qs, 0, 20, o);
  REQUIRE(grid.size() == qs.size());
  REQUIRE(cross.size() == qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) {
    CHECK(bitwise_equal(grid[i].roots, walker::locus::root_locus(qs[i], ps).roots));
    CHECK(bitwise_equal(adaptive[i].roots,
                        walker::locus::root_locus_adaptive(qs[i], 0, 20, 1e-2).roots));
    const auto one = walker::locus::imaginary_axis_crossings(qs[i], 0, 20);
    REQUIRE(cross[i].size() == one.size());
    REQUIRE_FALSE(one.empty());
    for (std::size_t c = 0; c < one.size(); ++c) CHECK(cross[i][c].p == one[c].p);
  }
}

TEST_CASE("QepCallback: a non-affine family D(p) = diag(sin p - c_i) crosses at p = asin(c_i) with "
          "omega = w_i (closed form), exact and central-difference derivatives, an affine family "
          "as a callback equals its AffineQep",
          "[locus]") {
  const double c[3] = {0.3, 0.6, 0.9}, w[3] = {1.0, 2.0, 3.0};
  walker::locus::QepCallback exact;
  exact.n = 3;
  exact.at = [&](double p, walker::locus::QepPoint& pt) {
    pt.M.setIdentity();
    pt.D.setZero();
    pt.K.setZero();
    pt.dM.setZero();
    pt.dD.setZero();
    pt.dK.setZero();
    for (int i = 0; i < 3; ++i) {
      pt.D(i, i) = std::sin(p) - c[i];
      pt.dD(i, i) = std::cos(p);
      pt.K(i, i) = w[i] * w[i];
    }
  };
  const walker::locus::QepCallback fd = walker::locus::with_central_differences(
      3, [&](double p, MatrixXd& M, MatrixXd& D, MatrixXd& K) {
        M.setIdentity();
        D.setZero();
        K.setZero();
        for (int i = 0; i < 3; ++i) {
          D(i, i) = std::sin(p) - c[i];
          K(i, i) = w[i] * w[i];
        }
      });
  const walker::locus::QepCallback* fams[2] = {&exact, &fd};
  for (const walker::locus::QepCallback* f : fams) {
    const auto cr = walker::locus::imaginary_axis_crossings(*f, 0.0, 1.5);
    REQUIRE(cr.size() == 3);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(cr[static_cast<std::size_t>(i)].p - std::asin(c[i])) <= 1e-12);
      CHECK(std::abs(cr[static_cast<std::size_t>(i)].omega - w[i]) <= 1e-10);
      CHECK(cr[static_cast<std::size_t>(i)].direction ==
            walker::locus::CrossingDirection::Stabilising);
    }
    const auto iv = walker::locus::stable_intervals(*f, 0.0, 1.5, cr);
    REQUIRE(iv.size() == 1);
    CHECK(iv[0].lower == cr[2].p);
    CHECK(iv[0].upper == 1.5);
  }
  // (L1) with the callback's derivative: dz/dp = -z cos p / (2z + d) for z² + d z + w² = 0
  LocusOptions ov;
  ov.vectors = true;
  const VectorXd ps = walker::locus::uniform_grid(0.05, 1.45, 15);
  const RootLocus L = walker::locus::root_locus(exact, ps, ov);
  const RootLocus Lfd = walker::locus::root_locus(fd, ps, ov);
  double worst = 0, worst_fd = 0;
  long not_finite = 0;
  for (Eigen::Index i = 0; i < L.roots.rows(); ++i)
    for (Eigen::Index b = 0; b < L.roots.cols(); ++b) {
      const cd z = L.roots(i, b);
      if (!std::isfinite(std::abs(L.slope(i, b))) || !std::isfinite(std::abs(Lfd.slope(i, b))))
        ++not_finite;
      int blk = 0;  // the block whose quadratic z solves
      for (int k = 1; k < 3; ++k)
        if (std::abs(z * z + (std::sin(ps[i]) - c[k]) * z + w[k] * w[k]) <
            std::abs(z * z + (std::sin(ps[i]) - c[blk]) * z + w[blk] * w[blk]))
          blk = k;
      const cd exact_slope = -z * std::cos(ps[i]) / (2.0 * z + (std::sin(ps[i]) - c[blk]));
      worst = std::max(worst, std::abs(L.slope(i, b) - exact_slope) / (1 + std::abs(exact_slope)));
      worst_fd = std::max(worst_fd, std::abs(Lfd.slope(i, b) - exact_slope) /
                                        (1 + std::abs(exact_slope)));
    }
  std::printf("[locus] callback: dz/dp vs closed form %.2e (exact derivative), %.2e (central "
              "differences)\n",
              worst, worst_fd);
  CHECK(not_finite == 0);
  CHECK(worst <= 1e-12);
  CHECK(worst_fd <= 1e-8);
  // an affine family as a callback: the same roots (to rounding) and crossings
  std::mt19937 g(7011);
  cd top;
  const AffineQep q = shifted_family(walker::locus::gain_family(random_model(g)), 6, top);
  walker::locus::QepCallback qc;
  qc.n = q.M0.rows();
  qc.at = [&](double p, walker::locus::QepPoint& pt) {
    pt.M = q.M0 + p * q.M1;
    pt.D = q.D0 + p * q.D1;
    pt.K = q.K0 + p * q.K1;
    pt.dM = q.M1;
    pt.dD = q.D1;
    pt.dK = q.K1;
  };
  const auto ca = walker::locus::imaginary_axis_crossings(q, 0, 12);
  const auto cc = walker::locus::imaginary_axis_crossings(qc, 0, 12);
  REQUIRE(ca.size() == cc.size());
  REQUIRE_FALSE(ca.empty());
  for (std::size_t i = 0; i < ca.size(); ++i)
    CHECK(std::abs(ca[i].p - cc[i].p) <= 1e-11 * (1 + std::abs(ca[i].p)));
  // bad callbacks raise, naming the matrix
  walker::locus::QepCallback bad = exact;
  bad.at = [](double, walker::locus::QepPoint& pt) { pt.M.resize(2, 2); };
  CHECK_THROWS_AS(walker::locus::root_locus(bad, ps), walker::DimensionError);
  walker::locus::QepCallback nan = exact;
  nan.at = [&](double p, walker::locus::QepPoint& pt) {
    exact.at(p, pt);
    pt.dK(0, 0) = std::numeric_limits<double>::quiet_NaN();
  };
  CHECK_THROWS_WITH(walker::locus::root_locus(nan, ps), Catch::Contains("'dK'"));
  walker::locus::QepCallback empty;
  empty.n = 3;
  CHECK_THROWS_AS(walker::locus::root_locus(empty, ps), walker::InvalidArgument);
}

TEST_CASE("imaginary_axis_crossings: twelve real roots crossing z = 0 together at k = -1 - gamma/c "
          "(isotropic six-leg model) report multiplicity 12, the change of the right-half-plane "
          "root count across k (regression: real roots with Im z = -1e-14 were dropped as mirrors)",
          "[locus]") {
  walker::hexapod::IsotropicLeg leg;
  leg.m = 0.5;
  leg.m0 = 1e3;
  leg.c = 5e4;
  leg.beta = 50;
  leg.beta0 = 3e4;
  leg.gamma = 1.5e5;
  std::vector<Eigen::Vector3d> feet;
  for (double x : {0.35, 0.0, -0.35})
    for (double y : {0.3, -0.3}) feet.emplace_back(x, y, -0.2);
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A.diagonal() << 16, 16, 16, 1.2, 1.5, 2.0;
  const walker::hexapod::IsotropicModel model(A, feet, leg);
  const AffineQep q = walker::locus::gain_family(model.to_small_motion_model());
  const double kstar = -1 - leg.gamma / leg.c;
  auto rhp = [&](double p) {
    const auto z = walker::linalg::quadratic_eigen(q.M0 + p * q.M1, q.D0 + p * q.D1, q.K0 + p * q.K1).values;
    return static_cast<int>((z.real().array() > 0).count());
  };
  const int jump = rhp(kstar - 1e-3) - rhp(kstar + 1e-3);
  for (int grid : {0, 101}) {  // adaptive sweep, and a given 101-point grid locus
    const auto got = grid == 0 ? walker::locus::imaginary_axis_crossings(q, -10.0, 0.0)
                               : walker::locus::imaginary_axis_crossings(
                                     q, walker::locus::root_locus(q, walker::locus::uniform_grid(-10.0, 0.0, grid)));
    const auto it = std::find_if(got.begin(), got.end(), [&](const walker::locus::Crossing& c) {
      return std::abs(c.p - kstar) <= 1e-9;
    });
    REQUIRE(it != got.end());
    std::printf("[locus] real crossing at k = %.15g (grid %d): multiplicity %d, RHP count change %d\n",
                it->p, grid, it->multiplicity, jump);
    CHECK(jump == 12);
    CHECK(it->multiplicity == jump);
    CHECK(it->direction == walker::locus::CrossingDirection::Stabilising);
    CHECK(std::abs(it->omega) <= 1e-9);
  }
}

namespace {
AffineQep msu_family(double tau, double reach, double depth) {
  walker::hexapod::MsuOptions mo;
  mo.tau = tau;
  const walker::hexapod::PhysicalHexapod h = walker::hexapod::msu_hexapod(mo);
  return walker::locus::gain_family(walker::hexapod::build_model(h, reach, depth, {0, 1, 2, 3, 4, 5}).model);
}

/// np uniform points from p0 to p1 (decreasing when p1 < p0).
VectorXd grid_from_to(double p0, double p1, Eigen::Index np) {
  if (p0 < p1) return walker::locus::uniform_grid(p0, p1, np);
  return walker::locus::uniform_grid(p1, p0, np).reverse();
}

/// Every grid in `grids` (point counts dividing 400 evenly) from p0 to p1 against the fine
/// continuation through the 401-point grid; returns the mismatched rows over all grids.
int coarse_vs_fine(const AffineQep& q, double p0, double p1, const std::vector<int>& grids,
                   const char* what, const LocusOptions& o = {}) {
  const FineContinuation fc = fine_continuation(q, grid_from_to(p0, p1, 401));
  int bad = 0;
  for (int np : grids) {
    const VectorXd ps = grid_from_to(p0, p1, np);
    const RootLocus L = walker::locus::root_locus(q, ps, o);
    std::string first;
    const int b = fine_mismatches(L.roots, fc, 400 / (np - 1), 1e-7, &first);
    std::printf("[locus] %s, %d points from %g to %g: %ld internal steps (%ld rejected), fine "
                "continuation %ld steps, mismatched rows %d %s\n",
                what, np, p0, p1, static_cast<long>(L.internal_steps),
                static_cast<long>(L.rejected_steps), fc.steps, b, first.c_str());
    CHECK(L.p == ps);
    CHECK(L.internal_steps >= np - 1);
    bad += b;
  }
  return bad;
}
}  // namespace

TEST_CASE("root_locus: coarse grids (11 to 401 points on k in [0, 1000], not under sanitizers) "
          "of the MSU hexapod, "
          "three stances, tau = 0.6 s and 1e-3 s, equal the branches of a fine continuation at "
          "every point and for every branch",
          "[locus][coarse]") {
  struct Case {
    double tau, reach, depth;
    std::vector<int> grids;
  };
  const std::vector<Case> cases{{0.6, 0.162, 0.15, {11, 101, 401}},
                                {1e-3, 0.162, 0.15, {11, 101, 401}},
                                {0.6, 0.18, 0.13, {11, 401}},
                                {1e-3, 0.18, 0.13, {11, 401}},
                                {0.6, 0.16, 0.17, {11, 401}},
                                {1e-3, 0.16, 0.17, {11, 401}}};
  // Not under sanitizers (tests/cpp/instrumented.hpp): the fine continuation takes ~2500 solves
  // of 48 roots per case even on k in [0, 50] (a minute or more under ASan); the random models
  // of the next test run the same code there, and the Python tests compare the MSU grids
  // against their own fine continuation in the Release build.
  if (walker_test::kInstrumented) return;
  for (const Case& c : cases) {
    char what[96];
    std::snprintf(what, sizeof what, "MSU tau %g s, stance (%g, %g)", c.tau, c.reach, c.depth);
    CHECK(coarse_vs_fine(msu_family(c.tau, c.reach, c.depth), 0, 1000, c.grids, what) == 0);
  }
  // with eigenvectors at every grid point: the same branches
  LocusOptions ov;
  ov.vectors = true;
  CHECK(coarse_vs_fine(msu_family(0.6, 0.162, 0.15), 0, 1000, {101}, "MSU, vectors = true", ov) == 0);
}

TEST_CASE("root_locus: coarse grids (11 to 401 points, increasing and decreasing) of random "
          "hexapod models (3 and 6 legs) equal the branches of a fine continuation at every "
          "point and for every branch",
          "[locus][coarse]") {
  std::mt19937 g(7011);
  // (one model of 3 and one of 6 legs under sanitizers: tests/cpp/instrumented.hpp)
  for (int m = 0; m < walker_test::instrumented_count(4, 2); ++m) {
    RandomModelSpec spec;
    spec.legs = m % 2 == 0 ? 3 : 6;
    const AffineQep q = walker::locus::gain_family(random_model(g, spec));
    char what[64];
    std::snprintf(what, sizeof what, "random model %d (%d legs)", m, spec.legs);
    CHECK(coarse_vs_fine(q, 0, 40, {11, 101, 401}, what) == 0);
    if (m == 0) CHECK(coarse_vs_fine(q, 40, 0, {11, 401}, "random model 0, decreasing") == 0);
  }
}

TEST_CASE("root_locus: a grid step that cannot be certified at the minimum step raises "
          "NumericalError naming p (MSU hexapod, options.min_step = options.max_step = the span), "
          "and so do more internal steps than options.max_points",
          "[locus]") {
  const AffineQep q = msu_family(0.6, 0.162, 0.15);
  LocusOptions o;
  o.min_step = o.max_step = 1000;
  const VectorXd ps = walker::locus::uniform_grid(0, 1000, 11);
  CHECK_THROWS_AS(walker::locus::root_locus(q, ps, o), walker::NumericalError);
  CHECK_THROWS_WITH(walker::locus::root_locus(q, ps, o),
                    Catch::Contains("cannot be certified") && Catch::Contains("from p = 0 to p = 100"));
  // the internal steps are bounded by options.max_points (beyond the grid's own): the 11-point
  // grid needs some 300 of them, 5 are allowed
  LocusOptions om;
  om.max_points = 5;
  CHECK_THROWS_AS(walker::locus::root_locus(q, ps, om), walker::NumericalError);
  CHECK_THROWS_WITH(walker::locus::root_locus(q, ps, om),
                    Catch::Contains("more than 5 internal steps") && Catch::Contains("options.max_points"));
  // the adaptive sweep follows the same rule and counts its steps
  const RootLocus A = walker::locus::root_locus_adaptive(q, 30, 40, 1e-3);
  CHECK(A.internal_steps == A.p.size() - 1);
}

TEST_CASE("imaginary_axis_crossings: a real root through z = 0 next to a real-axis collision, "
          "bracketed on coarse grids (16, 64, 256 points), equals its closed form det K(p) = 0 to "
          "1e-12 like the default sweep (1 x 1 and 2 x 2 families)",
          "[locus]") {
  // 1.5 z² + (0.01 − p) z + 0.5 − 10 p: the pair crosses at p = 0.01 (D = 0), collides on the
  // real axis at p = 0.049975 and a real root passes z = 0 at p = 0.05 (K = 0)
  AffineQep q1;
  q1.M0 = MatrixXd::Constant(1, 1, 1.5);
  q1.D0 = MatrixXd::Constant(1, 1, 0.01);
  q1.K0 = MatrixXd::Constant(1, 1, 0.5);
  q1.M1 = MatrixXd::Zero(1, 1);
  q1.D1 = MatrixXd::Constant(1, 1, -1);
  q1.K1 = MatrixXd::Constant(1, 1, -10);
  // det(K0 + p K1) = 1.25 − 20 p − 200 p²: real roots through z = 0 at p = (−1 ± √3.5) / 20
  AffineQep q2;
  q2.M0 = q2.K0 = (MatrixXd(2, 2) << 1.5, 1, 1, 1.5).finished();
  q2.D0 = (MatrixXd(2, 2) << 1.01, 1, 1, 1.01).finished();
  q2.M1 = q2.D1 = MatrixXd::Zero(2, 2);
  q2.K1 = (MatrixXd(2, 2) << -10, 10, 10, 10).finished();
  const std::vector<double> exact1{0.01, 0.05};
  const std::vector<double> exact2{(-1 - std::sqrt(3.5)) / 20, (-1 + std::sqrt(3.5)) / 20};
  for (int f = 0; f < 2; ++f) {
    const AffineQep& q = f == 0 ? q1 : q2;
    const std::vector<double>& exact = f == 0 ? exact1 : exact2;
    for (int grid : {0, 16, 64, 256}) {
      const auto cr = grid == 0 ? walker::locus::imaginary_axis_crossings(q, -2.0, 0.1)
                                : walker::locus::imaginary_axis_crossings(
                                      q, walker::locus::root_locus(q, walker::locus::uniform_grid(-2.0, 0.1, grid)));
      std::printf("[locus] %dx%d family, grid %d:", f + 1, f + 1, grid);
      for (const Crossing& c : cr) std::printf(" %.15g", c.p);
      std::printf("\n");
      REQUIRE(cr.size() == exact.size());
      for (std::size_t i = 0; i < cr.size(); ++i) CHECK(std::abs(cr[i].p - exact[i]) <= 1e-12);
    }
  }
}

TEST_CASE("root_locus: the fast grid step (T6) with its certificate does not allocate once warm "
          "(counting malloc)",
          "[locus]") {
  if (!kCanCountAllocations) {
    WARN("allocation counting unavailable (sanitizer or non-glibc build): not checked");
    return;
  }
  // three well separated, slowly moving pairs: every grid step is certified in one values-only
  // step after the first
  const MatrixXd E = MatrixXd::Identity(3, 3);
  const VectorXd d = (VectorXd(3) << 1, 2, 3).finished(), a = (VectorXd(3) << 10, 40, 90).finished(),
                 b = (VectorXd(3) << 1, 2, 3).finished();
  const AffineQep q = walker::locus::stiffness_family(E, MatrixXd(d.asDiagonal()), MatrixXd(a.asDiagonal()),
                                                      MatrixXd(b.asDiagonal()));
  const VectorXd ps = walker::locus::uniform_grid(0, 1, 201);
  LocusOptions o;
  walker::locus::detail::GridSweep sweep(o, ps, 6, "test");
  walker::locus::detail::PointSolver solver(q, o.method);
  std::vector<walker::locus::detail::PointData> pts(static_cast<std::size_t>(ps.size()));
  for (Eigen::Index i = 0; i < ps.size(); ++i) solver.solve(ps[i], pts[static_cast<std::size_t>(i)], false);
  RootLocus L;
  walker::locus::detail::init_locus(L, ps.size(), 6);
  sweep.start(pts[0], L);
  for (Eigen::Index i = 1; i < 10; ++i) sweep.step_to(pts[static_cast<std::size_t>(i)], solver, L, i);
  sweep.finish(L);
  const Eigen::Index rejected = L.rejected_steps, steps = L.internal_steps;
  const long allocs = count_allocations([&] {
    for (Eigen::Index i = 10; i < ps.size(); ++i) sweep.step_to(pts[static_cast<std::size_t>(i)], solver, L, i);
  });
  sweep.finish(L);
  std::printf("[locus] fast grid steps: %ld steps, %ld rejected, %ld allocations\n",
              static_cast<long>(L.internal_steps - steps), static_cast<long>(L.rejected_steps - rejected), allocs);
  CHECK(L.rejected_steps == rejected);  // every step was a fast step
  CHECK(L.internal_steps - steps == ps.size() - 10);
  CHECK(allocs == 0);
}
