// Tests of walker/linalg/quadratic_eigen.hpp: closed forms (diagonal problems against
// walker::poly::roots, the 1-DOF oscillator, a singular M), residual invariants (backward
// errors of right and left eigenpairs, independently recomputed), path agreement
// (Companion vs QZ), condition numbers against first-order perturbation, the documented
// order, errors, reuse, and the allocation-free eigenvalues-only path.
#include "alloc_counter.hpp"
#include "instrumented.hpp"
#include "test_util.hpp"

#include <walker/linalg.hpp>

#include "catch.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <cstdlib>

using namespace walker_test;
using walker::linalg::QepMethod;
using walker::linalg::QepOptions;
using walker::linalg::QepResult;
using walker::linalg::QuadraticEigenSolver;
using walker::linalg::quadratic_eigen;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;

namespace {

constexpr double kInfD = std::numeric_limits<double>::infinity();

MatrixXd randn(std::mt19937& g, Eigen::Index r, Eigen::Index c, double s = 1.0) {
  std::normal_distribution<double> N;
  MatrixXd m(r, c);
  for (Eigen::Index j = 0; j < c; ++j)
    for (Eigen::Index i = 0; i < r; ++i) m(i, j) = s * N(g);
  return m;
}

MatrixXd random_orthogonal(std::mt19937& g, Eigen::Index n) {
  Eigen::HouseholderQR<MatrixXd> qr(randn(g, n, n));
  return qr.householderQ() * MatrixXd::Identity(n, n);
}

// SPD with eigenvalues log-uniform in [lo, hi]
MatrixXd random_spd(std::mt19937& g, Eigen::Index n, double lo, double hi) {
  std::uniform_real_distribution<double> U(std::log(lo), std::log(hi));
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) d[i] = std::exp(U(g));
  const MatrixXd Q = random_orthogonal(g, n);
  return Q * d.asDiagonal() * Q.transpose();
}

struct Qep {
  MatrixXd M, D, K;
};

// Well-conditioned random QEP (general, non-symmetric).
Qep random_qep(std::mt19937& g, Eigen::Index n) {
  Qep q;
  q.M = randn(g, n, n) + 2.0 * std::sqrt(static_cast<double>(n)) * MatrixXd::Identity(n, n);
  q.D = randn(g, n, n);
  q.K = randn(g, n, n);
  return q;
}

// The stiff-leg case: ||M|| ~ 10, ||K|| ~ 1e8 (eigenvalues spread over 1e2..1e8),
// ||D|| ~ 1e3, with a non-symmetric coupling, and a diagonal congruence S (entries spread
// over 1e-1..1e1: different units of the coordinates) that leaves the eigenvalues unchanged.
Qep stiff_leg_qep(std::mt19937& g, Eigen::Index n) {
  Qep q;
  q.M = random_spd(g, n, 1.0, 10.0);
  q.K = random_spd(g, n, 1e2, 1e8) + randn(g, n, n, 1e5);
  q.D = 1e-5 * q.K + 0.01 * q.M + randn(g, n, n, 30.0);
  std::uniform_real_distribution<double> U(std::log(0.1), std::log(10.0));
  Eigen::VectorXd s(n);
  for (Eigen::Index i = 0; i < n; ++i) s[i] = std::exp(U(g));
  q.M = s.asDiagonal() * q.M * s.asDiagonal();
  q.D = s.asDiagonal() * q.D * s.asDiagonal();
  q.K = s.asDiagonal() * q.K * s.asDiagonal();
  q.M *= 10.0 / q.M.norm();  // the brief's magnitudes exactly
  q.D *= 1e3 / q.D.norm();
  q.K *= 1e8 / q.K.norm();
  return q;
}

MatrixXcd Qz(const Qep& q, cd z) {
  return (z * z) * q.M.cast<cd>() + z * q.D.cast<cd>() + q.K.cast<cd>();
}

double weight(const Qep& q, cd z) {
  const double a = std::abs(z);
  return a * a * q.M.norm() + a * q.D.norm() + q.K.norm();
}

// Independent recomputation (complex arithmetic, no splitting) of the right/left residuals.
double right_residual(const Qep& q, cd z, const VectorXcd& x) {
  if (std::isinf(z.real())) return (q.M.cast<cd>() * x).norm() / (q.M.norm() * x.norm());
  return (Qz(q, z) * x).norm() / (weight(q, z) * x.norm());
}
double left_residual(const Qep& q, cd z, const VectorXcd& y) {
  if (std::isinf(z.real())) return (y.adjoint() * q.M.cast<cd>()).norm() / (q.M.norm() * y.norm());
  return (y.adjoint() * Qz(q, z)).norm() / (weight(q, z) * y.norm());
}
// Eigenvalue backward error independent of any vector: sigma_min(Q(z)) / weight.
double sigma_min_residual(const Qep& q, cd z) {
  Eigen::JacobiSVD<MatrixXcd> svd(Qz(q, z));
  return svd.singularValues()(svd.singularValues().size() - 1) / weight(q, z);
}

// The documented order (duplicated pairs allowed as (+, -, +, -)); infinite ones last.
bool in_qep_order(const VectorXcd& v) {
  Eigen::Index m = v.size();
  while (m > 0 && std::isinf(v[m - 1].real())) {
    if (v[m - 1] != cd(kInfD, 0.0)) return false;
    --m;
  }
  // items: real roots and +imag members of pairs
  std::vector<cd> items;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!std::isfinite(v[i].real()) || !std::isfinite(v[i].imag())) return false;
    if (v[i].imag() > 0) {
      if (i + 1 >= m || v[i + 1] != std::conj(v[i])) return false;
      items.push_back(v[i]);
      ++i;
    } else if (v[i].imag() < 0) {
      return false;
    } else {
      items.push_back(v[i]);
    }
  }
  for (std::size_t i = 0; i + 1 < items.size(); ++i) {
    if (items[i].real() < items[i + 1].real()) return false;
    if (items[i].real() == items[i + 1].real() && items[i].imag() > items[i + 1].imag())
      return false;
  }
  return true;
}

std::vector<cd> to_vec(const VectorXcd& v) { return std::vector<cd>(v.data(), v.data() + v.size()); }

QepOptions with(QepMethod m, bool vectors = false, bool left = false, bool scale = true,
                bool balance = true) {
  QepOptions o;
  o.method = m;
  o.eigenvectors = vectors;
  o.left_eigenvectors = left;
  o.scale = scale;
  o.balance = balance;
  return o;
}

double max_right_residual(const Qep& q, const QepResult& r) {
  double w = 0;
  for (Eigen::Index j = 0; j < r.values.size(); ++j)
    w = std::max(w, right_residual(q, r.values[j], r.right.col(j)));
  return w;
}
double max_left_residual(const Qep& q, const QepResult& r) {
  double w = 0;
  for (Eigen::Index j = 0; j < r.values.size(); ++j)
    w = std::max(w, left_residual(q, r.values[j], r.left.col(j)));
  return w;
}

}  // namespace

// ================================================================ closed forms

TEST_CASE("qep: diagonal M, D, K against the roots of the n scalar quadratics (walker::poly)") {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(0.5, 3.0), S(-2.0, 2.0);
  for (int n : {1, 2, 5, 12}) {
    Eigen::VectorXd m(n), d(n), k(n);
    std::vector<cd> expected;
    for (int i = 0; i < n; ++i) {
      m[i] = U(g);
      d[i] = S(g);
      k[i] = S(g) * 4.0;
      const auto r = walker::poly::roots(desc({m[i], d[i], k[i]}));
      expected.insert(expected.end(), r.values.data(), r.values.data() + 2);
    }
    const Qep q{m.asDiagonal(), d.asDiagonal(), k.asDiagonal()};
    for (QepMethod meth : {QepMethod::Auto, QepMethod::Companion, QepMethod::QZ}) {
      const QepResult r = quadratic_eigen(q.M, q.D, q.K, with(meth, true, true));
      INFO("n = " << n << ", method " << static_cast<int>(meth));
      REQUIRE(r.values.size() == 2 * n);
      CHECK(match_max_relative_error(r.values, expected) <= 1e-13);
      CHECK(in_qep_order(r.values));
      CHECK(max_right_residual(q, r) <= 1e-14);
      CHECK(max_left_residual(q, r) <= 1e-14);
      if (meth == QepMethod::Auto) CHECK(r.method_used == QepMethod::Companion);
    }
  }
}

TEST_CASE("qep: 1-DOF damped oscillator against the closed form -zeta w +- i w sqrt(1 - zeta^2)") {
  const double m = 2.0, c = 800.0;
  const double w = std::sqrt(c / m);
  for (double zeta : {0.0, 0.05, 0.7, 0.999}) {
    const double d = 2.0 * zeta * w * m;
    const Qep q{MatrixXd::Constant(1, 1, m), MatrixXd::Constant(1, 1, d), MatrixXd::Constant(1, 1, c)};
    QepOptions o;
    o.condition_numbers = true;
    for (QepMethod meth : {QepMethod::Companion, QepMethod::QZ}) {
      o.method = meth;
      const QepResult r = quadratic_eigen(q.M, q.D, q.K, o);
      INFO("zeta = " << zeta << ", method " << static_cast<int>(meth));
      const cd z(-zeta * w, w * std::sqrt(1 - zeta * zeta));
      REQUIRE(r.values.size() == 2);
      CHECK(std::abs(r.values[0] - z) <= 1e-14 * w);
      CHECK(r.values[1] == std::conj(r.values[0]));  // exact pair, +imag first
      CHECK(r.values[0].imag() > 0);
      // eigenvectors of a 1x1 problem: the unit scalar 1 (phase: largest entry real positive)
      CHECK(r.right(0, 0) == cd(1.0, 0.0));
      CHECK(r.left(0, 1) == cd(1.0, 0.0));
      CHECK(r.backward_error[0] <= 4 * kEps);
      // condition number closed form (|z|^2|m| + |z||d| + |k|) / (|z| |2zm + d|)
      const double az = std::abs(z);
      const double kappa = (az * az * m + az * d + c) / (az * std::abs(2.0 * z * m + d));
      CHECK(std::abs(r.condition[0] - kappa) <= 1e-12 * kappa);
      CHECK(r.condition[1] == r.condition[0]);
    }
  }
  // overdamped: two real roots (-d -+ sqrt(d^2 - 4mc)) / 2m, larger first
  const Qep q{MatrixXd::Constant(1, 1, 1.0), MatrixXd::Constant(1, 1, 10.0), MatrixXd::Constant(1, 1, 9.0)};
  const QepResult r = quadratic_eigen(q.M, q.D, q.K);
  CHECK(std::abs(r.values[0] - cd(-1.0, 0.0)) <= 1e-15);
  CHECK(r.values[0].imag() == 0.0);
  CHECK(std::abs(r.values[1] - cd(-9.0, 0.0)) <= 1e-14 * 9);
  CHECK(r.values[1].imag() == 0.0);
}

TEST_CASE("qep: M = diag(1, 0) gives the closed-form finite roots and one infinite eigenvalue") {
  // z^2 + 3z + 2 = 0 (roots -1, -2) and 4z + 8 = 0 (root -2), plus one infinite eigenvalue
  MatrixXd M = MatrixXd::Zero(2, 2), D = MatrixXd::Zero(2, 2), K = MatrixXd::Zero(2, 2);
  M(0, 0) = 1;
  D(0, 0) = 3;
  D(1, 1) = 4;
  K(0, 0) = 2;
  K(1, 1) = 8;
  const Qep q{M, D, K};
  QepOptions o;
  o.condition_numbers = true;
  const QepResult r = quadratic_eigen(M, D, K, o);
  CHECK(r.method_used == QepMethod::QZ);
  CHECK(r.mass_rcond == 0.0);
  REQUIRE(r.values.size() == 4);
  CHECK(std::abs(r.values[0] - cd(-1, 0)) <= 1e-14);
  CHECK(std::abs(r.values[1] - cd(-2, 0)) <= 1e-14);
  CHECK(std::abs(r.values[2] - cd(-2, 0)) <= 1e-14);
  CHECK(r.values[3] == cd(kInfD, 0));
  CHECK(in_qep_order(r.values));
  // the infinite eigenvector is the null vector e2 of M; its condition number is inf
  CHECK(std::abs(r.right(1, 3)) == Approx(1.0).epsilon(1e-14));
  CHECK(r.backward_error[3] <= 1e-15);
  CHECK(std::isinf(r.condition[3]));
  CHECK(max_right_residual(q, r) <= 1e-15);
  CHECK(max_left_residual(q, r) <= 1e-15);
  // the companion path needs a nonsingular M
  REQUIRE_THROWS_AS(quadratic_eigen(M, D, K, with(QepMethod::Companion)), walker::NumericalError);
  REQUIRE_THROWS_WITH(quadratic_eigen(M, D, K, with(QepMethod::Companion)),
                      Catch::Contains("'M'") && Catch::Contains("singular"));
}

TEST_CASE("qep invariant: random rank-deficient M: n - rank infinite eigenvalues, finite ones "
          "are singular points of Q(z)") {
  std::mt19937 g(5);
  for (int n : {4, 7, 12}) {
    const int rank = n - 2;
    Qep q = random_qep(g, n);
    q.M = randn(g, n, rank) * randn(g, rank, n);  // generic rank n - 2: n + rank finite roots
    QepOptions o;
    o.eigenvectors = true;
    o.left_eigenvectors = true;
    const QepResult r = quadratic_eigen(q.M, q.D, q.K, o);
    INFO("n = " << n);
    CHECK(r.method_used == QepMethod::QZ);
    CHECK(r.mass_rcond < 1e-14);
    CHECK(in_qep_order(r.values));
    int inf = 0;
    double worst = 0;
    for (Eigen::Index j = 0; j < r.values.size(); ++j) {
      if (std::isinf(r.values[j].real())) {
        ++inf;
        continue;
      }
      worst = std::max(worst, sigma_min_residual(q, r.values[j]));
    }
    CHECK(inf == n - rank);
    CHECK(worst <= 1e-13);
    CHECK(max_right_residual(q, r) <= 1e-13);
    CHECK(max_left_residual(q, r) <= 1e-13);
  }
}

// ================================================================ invariants

TEST_CASE("qep invariant: backward error <= 1e-13 for random well-conditioned M, D, K (n = 3..48)") {
  std::mt19937 g(7);
  for (int n : {3, 6, 11, 24, 48}) {
    const Qep q = random_qep(g, n);
    for (QepMethod meth : {QepMethod::Companion, QepMethod::QZ}) {
      QepOptions o = with(meth, true, true);
      const QepResult r = quadratic_eigen(q.M, q.D, q.K, o);
      INFO("n = " << n << ", method " << static_cast<int>(meth) << ": reported max "
                  << r.backward_error.maxCoeff() / kEps << " eps");
      REQUIRE(r.values.size() == 2 * n);
      REQUIRE(r.right.rows() == n);
      REQUIRE(r.right.cols() == 2 * n);
      REQUIRE(r.condition.size() == 2 * n);  // eigenvectors + left_eigenvectors give condition
      CHECK(in_qep_order(r.values));
      CHECK(r.backward_error.maxCoeff() <= 1e-13);
      CHECK(max_right_residual(q, r) <= 1e-13);
      CHECK(max_left_residual(q, r) <= 1e-13);
      // reported backward errors are the independently recomputed residuals
      for (Eigen::Index j = 0; j < r.values.size(); ++j) {
        const double be = right_residual(q, r.values[j], r.right.col(j));
        CHECK(std::abs(r.backward_error[j] - be) <= 0.1 * be + 4 * kEps);
        CHECK(std::abs(r.right.col(j).norm() - 1.0) <= 1e-14);
        CHECK(std::abs(r.left.col(j).norm() - 1.0) <= 1e-14);
        if (r.values[j].imag() < 0) {
          CHECK((r.right.col(j) - r.right.col(j - 1).conjugate()).norm() == 0.0);
          CHECK((r.left.col(j) - r.left.col(j - 1).conjugate()).norm() == 0.0);
        }
      }
      // the values do not depend on whether vectors were requested
      const QepResult v = quadratic_eigen(q.M, q.D, q.K, with(meth));
      CHECK((v.values.array() == r.values.array()).all());
      CHECK(v.right.size() == 0);
      CHECK(v.backward_error.size() == 0);
      CHECK(v.condition.size() == 0);
    }
  }
}

TEST_CASE("qep invariant: stiff-leg case (||K|| ~ 1e8, ||M|| ~ 10, ||D|| ~ 1e3): backward "
          "error <= 1e-12 with scaling and balancing (n = 6..48, 6..24 under sanitizers)") {
  std::mt19937 g(8);
  // the n = 48 case costs 768 complex 48 x 48 SVDs (the vector-free reference): a minute under
  // ASan, where n = 24 runs the same code paths (tests/cpp/instrumented.hpp)
  for (int n : {6, 12, 24, 48}) {
    if (n > walker_test::instrumented_count(48, 24)) continue;
    const Qep q = stiff_leg_qep(g, n);
    double be[2][2][2], bv[2][2][2];  // [method][scale][balance]: eigenvalue, eigenpair
    for (int mi = 0; mi < 2; ++mi)
      for (int sc = 0; sc < 2; ++sc)
        for (int ba = 0; ba < 2; ++ba) {
          const QepMethod meth = mi ? QepMethod::QZ : QepMethod::Companion;
          const QepResult r = quadratic_eigen(q.M, q.D, q.K, with(meth, true, false, sc, ba));
          // eigenvalue backward error independent of the vectors (sigma_min of Q(z))
          double w = 0;
          for (Eigen::Index j = 0; j < r.values.size(); ++j)
            w = std::max(w, sigma_min_residual(q, r.values[j]));
          be[mi][sc][ba] = w;
          bv[mi][sc][ba] = r.backward_error.maxCoeff();
          if (sc && (ba || mi)) {
            CHECK(r.backward_error.maxCoeff() <= 1e-12);
            CHECK(max_right_residual(q, r) <= 1e-12);
          }
        }
    INFO("n = " << n << "  ||M|| = " << q.M.norm() << "  ||D|| = " << q.D.norm()
                << "  ||K|| = " << q.K.norm());
    INFO("max sigma_min(Q(z))/weight in eps, companion [scale][balance]: off/off "
         << be[0][0][0] / kEps << ", off/on " << be[0][0][1] / kEps << ", on/off "
         << be[0][1][0] / kEps << ", on/on " << be[0][1][1] / kEps);
    INFO("QZ [scale]: off " << be[1][0][0] / kEps << ", on " << be[1][1][0] / kEps);
    INFO("max eigenpair backward error in eps, companion [scale][balance]: off/off "
         << bv[0][0][0] / kEps << ", off/on " << bv[0][0][1] / kEps << ", on/off "
         << bv[0][1][0] / kEps << ", on/on " << bv[0][1][1] / kEps << "; QZ off "
         << bv[1][0][0] / kEps << ", on " << bv[1][1][0] / kEps);
    CHECK(be[0][1][1] <= 1e-12);  // the default: scaled and balanced companion
    CHECK(be[1][1][0] <= 1e-12);  // scaled QZ
  }
}

TEST_CASE("qep: Companion and QZ paths agree (multiset, relative 1e-10) on random problems") {
  std::mt19937 g(9);
  for (int n : {2, 5, 10, 20, 40}) {
    const Qep q = random_qep(g, n);
    const QepResult a = quadratic_eigen(q.M, q.D, q.K, with(QepMethod::Companion));
    const QepResult b = quadratic_eigen(q.M, q.D, q.K, with(QepMethod::QZ));
    CHECK(a.method_used == QepMethod::Companion);
    CHECK(b.method_used == QepMethod::QZ);
    CHECK(match_max_relative_error(a.values, to_vec(b.values)) <= 1e-10);
  }
}

TEST_CASE("qep: repeated eigenvalues (isotropic blocks): (+,-,+,-) order, right vectors span the "
          "eigenspace") {
  const int n = 4;
  const Qep q{2.0 * MatrixXd::Identity(n, n), 0.4 * MatrixXd::Identity(n, n),
              50.0 * MatrixXd::Identity(n, n)};
  const QepResult r = quadratic_eigen(q.M, q.D, q.K, with(QepMethod::Auto, true));
  const cd z(-0.1, std::sqrt(25.0 - 0.01));
  CHECK(in_qep_order(r.values));
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    CHECK(std::abs(r.values[j] - (j % 2 ? std::conj(z) : z)) <= 1e-13 * std::abs(z));
  }
  MatrixXcd X(n, n);
  for (int j = 0; j < n; ++j) X.col(j) = r.right.col(2 * j);
  Eigen::JacobiSVD<MatrixXcd> svd(X);
  CHECK(svd.singularValues()(n - 1) >= 1e-6);  // n independent eigenvectors of the +imag root
  CHECK(max_right_residual(q, r) <= 1e-15);
}

TEST_CASE("qep: condition numbers against first-order perturbation (worst-case and random)") {
  std::mt19937 g(10);
  const int n = 5;
  const Qep q = random_qep(g, n);
  const QepResult r = quadratic_eigen(q.M, q.D, q.K, [] {
    QepOptions o;
    o.condition_numbers = true;
    return o;
  }());
  REQUIRE(r.condition.size() == 2 * n);
  const double eps_p = 1e-7;
  int real_checked = 0;
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    const cd z = r.values[j];
    const double kappa = r.condition[j];
    REQUIRE(std::isfinite(kappa));
    // random relative perturbations dA = eps ||A|| E, ||E||_F = 1: |dz| / (eps |z|) <= kappa
    for (int t = 0; t < 5; ++t) {
      MatrixXd E1 = randn(g, n, n), E2 = randn(g, n, n), E3 = randn(g, n, n);
      E1 /= E1.norm();
      E2 /= E2.norm();
      E3 /= E3.norm();
      const MatrixXd Mp = q.M + eps_p * q.M.norm() * E1, Dp = q.D + eps_p * q.D.norm() * E2,
                     Kp = q.K + eps_p * q.K.norm() * E3;
      const QepResult p = quadratic_eigen(Mp, Dp, Kp);
      double dz = kInfD;
      for (Eigen::Index i = 0; i < p.values.size(); ++i) dz = std::min(dz, std::abs(p.values[i] - z));
      CHECK(dz / (eps_p * std::abs(z)) <= kappa * 1.01);
    }
    // worst case for a real eigenvalue (real x, y): dA_i = eps ||A_i|| s_i y x^T with the
    // signs aligning the three terms: first order |dz| = eps |z| kappa exactly.
    if (z.imag() == 0) {
      ++real_checked;
      const Eigen::VectorXd x = r.right.col(j).real(), y = r.left.col(j).real();
      REQUIRE(r.right.col(j).imag().norm() == 0.0);
      REQUIRE(r.left.col(j).imag().norm() == 0.0);
      const MatrixXd E = y * x.transpose();
      const double sz = z.real() >= 0 ? 1.0 : -1.0;
      const MatrixXd Mp = q.M + eps_p * q.M.norm() * E, Dp = q.D + eps_p * q.D.norm() * sz * E,
                     Kp = q.K + eps_p * q.K.norm() * E;
      const QepResult p = quadratic_eigen(Mp, Dp, Kp);
      double dz = kInfD;
      for (Eigen::Index i = 0; i < p.values.size(); ++i) dz = std::min(dz, std::abs(p.values[i] - z));
      INFO("real eigenvalue " << z << ", kappa " << kappa);
      CHECK(dz / (eps_p * std::abs(z)) == Approx(kappa).epsilon(1e-4));
    }
  }
  CHECK(real_checked >= 1);
}

TEST_CASE("qep invariant: documented order and exact conjugate pairs on random problems") {
  std::mt19937 g(12);
  for (int t = 0; t < 40; ++t) {
    const int n = 1 + t % 9;
    const Qep q = random_qep(g, n);
    const QepResult r = quadratic_eigen(q.M, q.D, q.K);
    REQUIRE(in_qep_order(r.values));
  }
}

TEST_CASE("qep: Auto picks Companion for well-conditioned M and QZ for ill-conditioned M") {
  std::mt19937 g(13);
  const int n = 6;
  Qep q = random_qep(g, n);
  QuadraticEigenSolver s(n);
  CHECK(s.compute(q.M, q.D, q.K).method_used == QepMethod::Companion);
  CHECK(s.mass_rcond() > 1e-3);
  // rcond estimate within a factor n of the true 1-norm reciprocal condition number
  const double true_rcond = 1.0 / (q.M.cwiseAbs().colwise().sum().maxCoeff() *
                                   q.M.inverse().cwiseAbs().colwise().sum().maxCoeff());
  CHECK(s.mass_rcond() >= true_rcond * 0.999);
  CHECK(s.mass_rcond() <= true_rcond * n);
  q.M = random_orthogonal(g, n) * Eigen::VectorXd::LinSpaced(n, 1.0, 1e-13).asDiagonal() *
        random_orthogonal(g, n);
  const QepResult r = s.compute(q.M, q.D, q.K);
  CHECK(r.method_used == QepMethod::QZ);
  CHECK(r.mass_rcond < 1e-10);
}

// ================================================================ reuse, errors, allocation

TEST_CASE("qep: QuadraticEigenSolver reuse equals quadratic_eigen, compute_affine equals K0 + kK1") {
  std::mt19937 g(14);
  const int n = 8;
  const Qep q = random_qep(g, n);
  const MatrixXd K1 = randn(g, n, n);
  QuadraticEigenSolver s(n);
  s.set_mass_damping(q.M, q.D);
  CHECK(s.size() == n);
  for (double k : {0.0, 0.5, -3.0, 100.0}) {
    const MatrixXd K = q.K + k * K1;
    const QepResult ref = quadratic_eigen(q.M, q.D, K);
    const QepResult& a = s.compute_affine(q.K, K1, k);
    CHECK((a.values.array() == ref.values.array()).all());
    const QepResult& b = s.compute_stiffness(K);
    CHECK((b.values.array() == ref.values.array()).all());
    const QepResult& c = s.compute_affine(q.M, q.D, q.K, K1, k);  // same M, D: no refactorisation
    CHECK((c.values.array() == ref.values.array()).all());
    const QepResult& d = s.compute(q.M, q.D, K, with(QepMethod::Auto, true));
    CHECK((d.values.array() == ref.values.array()).all());
    CHECK(d.right.cols() == 2 * n);
  }
  // a different size reallocates and still works
  const Qep q3 = random_qep(g, 3);
  const QepResult& r3 = s.compute(q3.M, q3.D, q3.K);
  CHECK(r3.values.size() == 6);
  CHECK(s.size() == 3);
  CHECK((r3.values.array() == quadratic_eigen(q3.M, q3.D, q3.K).values.array()).all());
  // changing M through compute_affine(M, D, ...) is picked up
  const Qep q4 = random_qep(g, 3);
  const QepResult& r4 = s.compute_affine(q4.M, q4.D, q4.K, MatrixXd::Zero(3, 3), 1.0);
  CHECK((r4.values.array() == quadratic_eigen(q4.M, q4.D, q4.K).values.array()).all());
}

TEST_CASE("qep: errors name the argument (sizes, NaN, Inf, missing set_mass_damping)") {
  const MatrixXd I3 = MatrixXd::Identity(3, 3), I2 = MatrixXd::Identity(2, 2);
  MatrixXd nanD = I3, infK = I3;
  nanD(1, 2) = std::numeric_limits<double>::quiet_NaN();
  infK(0, 1) = kInfD;
  using walker::DimensionError;
  using walker::InvalidArgument;
  REQUIRE_THROWS_AS(quadratic_eigen(MatrixXd::Ones(2, 3), I2, I2), DimensionError);
  REQUIRE_THROWS_WITH(quadratic_eigen(MatrixXd::Ones(2, 3), I2, I2),
                      Catch::Contains("quadratic_eigen: argument 'M'") && Catch::Contains("square"));
  REQUIRE_THROWS_WITH(quadratic_eigen(MatrixXd(0, 0), MatrixXd(0, 0), MatrixXd(0, 0)),
                      Catch::Contains("argument 'M'") && Catch::Contains("empty"));
  REQUIRE_THROWS_AS(quadratic_eigen(I3, I2, I3), DimensionError);
  REQUIRE_THROWS_WITH(quadratic_eigen(I3, I2, I3), Catch::Contains("argument 'D'") &&
                                                       Catch::Contains("2 x 2") &&
                                                       Catch::Contains("3 x 3"));
  REQUIRE_THROWS_WITH(quadratic_eigen(I3, I3, I2), Catch::Contains("argument 'K'"));
  REQUIRE_THROWS_AS(quadratic_eigen(I3, nanD, I3), InvalidArgument);
  REQUIRE_THROWS_WITH(quadratic_eigen(I3, nanD, I3),
                      Catch::Contains("argument 'D'") && Catch::Contains("(1, 2)") &&
                          Catch::Contains("not finite"));
  REQUIRE_THROWS_WITH(quadratic_eigen(I3, I3, infK),
                      Catch::Contains("argument 'K'") && Catch::Contains("not finite"));
  REQUIRE_THROWS_WITH(quadratic_eigen(infK, I3, I3), Catch::Contains("argument 'M'"));

  QuadraticEigenSolver s;
  REQUIRE_THROWS_AS(s.compute_stiffness(I3), InvalidArgument);
  REQUIRE_THROWS_WITH(s.compute_stiffness(I3), Catch::Contains("set_mass_damping"));
  REQUIRE_THROWS_AS(QuadraticEigenSolver(-1), InvalidArgument);
  s.set_mass_damping(I3, I3);
  REQUIRE_THROWS_WITH(s.compute_stiffness(I2), Catch::Contains("compute_stiffness: argument 'K'"));
  REQUIRE_THROWS_WITH(s.compute_affine(I3, I2, 1.0), Catch::Contains("argument 'K1'"));
  REQUIRE_THROWS_WITH(s.compute_affine(infK, I3, 1.0), Catch::Contains("argument 'K0'"));
  REQUIRE_THROWS_WITH(s.compute_affine(I3, I3, std::nan("")), Catch::Contains("argument 'k'"));
  REQUIRE_THROWS_WITH(s.set_mass_damping(I3, nanD),
                      Catch::Contains("set_mass_damping: argument 'D'"));
  // singular polynomial: M, D, K share the null vector e1
  MatrixXd Ms = I2, Ds = I2, Ks = I2;
  Ms(0, 0) = Ds(0, 0) = Ks(0, 0) = 0;
  REQUIRE_THROWS_AS(quadratic_eigen(Ms, Ds, Ks), walker::NumericalError);
  REQUIRE_THROWS_WITH(quadratic_eigen(Ms, Ds, Ks), Catch::Contains("singular"));
}

TEST_CASE("qep: the eigenvalues-only companion path does not allocate (counting malloc)") {
  if (!kCanCountAllocations) {
    WARN("allocation counting unavailable (sanitizer or non-glibc build): not checked");
    return;
  }
  std::mt19937 g(15);
  const int n = 24;
  const Qep q = random_qep(g, n);
  const MatrixXd K1 = randn(g, n, n);
  QuadraticEigenSolver s(n);
  s.compute(q.M, q.D, q.K);  // warm-up
  s.compute(q.M, q.D, q.K, with(QepMethod::Auto, true, true));  // vector path, then back
  s.compute(q.M, q.D, q.K);
  // the counter itself works
  REQUIRE(count_allocations([] {
            void* volatile p = std::malloc(64);
            std::free(p);
          }) == 1);
  double acc = 0;
  const long allocs = count_allocations([&] {
    for (int t = 0; t < 5; ++t) {
      acc += s.compute(q.M, q.D, q.K).values[0].real();
      acc += s.compute_stiffness(q.K).values[0].real();
      acc += s.compute_affine(q.K, K1, 0.1 * t).values[0].real();
    }
  });
  CHECK(std::isfinite(acc));
  CHECK(allocs == 0);
}
