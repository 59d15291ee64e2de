// Tests of the Metelitsyn sufficient conditions (2.7), (2.12) (hexapod.md §4.3).
#include "catch.hpp"
#include "hexapod_model_util.hpp"
#include "instrumented.hpp"
#include "test_util.hpp"

#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/metelitsyn.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/linalg/symmetric.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

using namespace walker::hexapod;
using walker_test::max_real;
using walker_test::random_model;
using walker_test::random_model_data;
using walker_test::log_uniform;
using walker_test::random_spd;
using walker_test::RandomModelSpec;

namespace {

/// Tallies of one family of random cases.
struct Tally {
  int cases = 0, stable = 0, matrix = 0, scalar = 0, exact = 0, stable_not_exact = 0;
  std::string str() const {
    std::ostringstream os;
    os << cases << " cases: " << stable << " stable, exact " << exact << ", matrix " << matrix
       << ", scalar " << scalar
       << ", stable but exact test false " << stable_not_exact;
    return os.str();
  }
};

/// The sample covered every kind of case: nearly all samples counted, and each verdict (stable,
/// unstable, matrix and scalar condition) on at least the given fraction of `trials`.
void check_coverage(const Tally& t, int trials, int unstable_per) {
  INFO(t.str());
  CHECK(t.cases > trials * 95 / 100);
  CHECK(t.stable > trials / 10);
  CHECK(t.cases - t.stable > trials / unstable_per);
  CHECK(t.matrix > trials / 20);
  CHECK(t.scalar > trials / 100);
}

/// The implications every sample must satisfy; `roots` are the problem's own roots computed
/// independently of the margins.
void check_implications(const MetelitsynMargins& m, const Eigen::VectorXcd& roots, Tally& t) {
  const bool stable = max_real(roots) < 0;
  ++t.cases;
  t.stable += stable;
  t.matrix += m.matrix_condition;
  t.scalar += m.scalar_condition;
  t.exact += m.exact_condition;
  // never declares an unstable problem stable
  if (m.matrix_condition) CHECK(stable);
  if (m.scalar_condition) CHECK(stable);
  if (m.exact_condition) CHECK(stable);
  // scalar ⇒ matrix ⇒ exact
  if (m.scalar_condition) CHECK(m.matrix_condition);
  if (m.matrix_condition) CHECK(m.exact_condition);
  // the exact per-eigenvector test is sufficient, not necessary (see the counterexample test)
  t.stable_not_exact += stable && !m.exact_condition;
  // ρ > 1 ⇔ μ > 0 (away from the boundary), same for the scalar form
  if (std::abs(m.rho - 1) > 1e-9) CHECK((m.rho > 1) == m.matrix_condition);
  if (std::abs(m.rho_scalar - 1) > 1e-9) CHECK((m.rho_scalar > 1) == m.scalar_condition);
  if (m.rho_scalar > 0) CHECK(m.rho_scalar <= m.rho * (1 + 1e-12));
}

}  // namespace

TEST_CASE("metelitsyn against hand-computed margins of a diagonal 2x2 problem",
          "[hexapod][metelitsyn]") {
  // 𝒜 = diag(1, 2), ℬ = diag(3, 4), 𝒫 = [[5, 1], [-1, 6]]: b0 = 3, 𝒫_a = [[0, 1], [-1, 0]],
  // e0² = 1, μ = λmin(9 diag(5, 6) - diag(1, 2)) = 44, λmin(𝒫_s, 𝒜) = min(5, 3) = 3, ρ = 27,
  // μ_scalar = 9·5 - 1·2 = 43, ρ_scalar = 45/2.
  Eigen::Matrix2d A, B, P;
  A << 1, 0, 0, 2;
  B << 3, 0, 0, 4;
  P << 5, 1, -1, 6;
  const MetelitsynMargins m = metelitsyn(A, B, P);
  CHECK(m.b0 == Approx(3));
  CHECK(m.e0_sq == Approx(1));
  CHECK(m.mu == Approx(44));
  CHECK(m.rho == Approx(27));
  CHECK(m.mu_scalar == Approx(43));
  CHECK(m.rho_scalar == Approx(22.5));
  CHECK(m.matrix_condition);
  CHECK(m.scalar_condition);
  CHECK(m.exact_condition);
  REQUIRE(m.roots.size() == 4);
  REQUIRE(m.exact_margin.size() == 4);
  CHECK(max_real(m.roots) < 0);
  CHECK(std::isnan(m.ell));
  // per-eigenvector quantities: a in [1, 2], b in [3, 4], p in [5, 6], |e| <= 1
  for (Eigen::Index j = 0; j < 4; ++j) {
    CHECK(m.a[j] >= 1 - 1e-14);
    CHECK(m.a[j] <= 2 + 1e-14);
    CHECK(m.b[j] >= 3 - 1e-14);
    CHECK(m.p[j] >= 5 - 1e-14);
    CHECK(std::abs(m.e[j]) <= 1 + 1e-14);
    // the eigenvalue solves a w² + b w + p + i e = 0
    const std::complex<double> w = m.roots[j];
    const std::complex<double> res = m.a[j] * w * w + m.b[j] * w + std::complex<double>(m.p[j], m.e[j]);
    CHECK(std::abs(res) < 1e-12 * (m.a[j] * std::norm(w) + m.b[j] * std::abs(w) + m.p[j]));
  }
  // symmetric 𝒫 > 0: ρ = +inf
  Eigen::Matrix2d Ps;
  Ps << 5, 0, 0, 6;
  const MetelitsynMargins s = metelitsyn(A, B, Ps);
  CHECK(s.e0_sq == 0);
  CHECK(s.rho == std::numeric_limits<double>::infinity());
  CHECK(s.rho_scalar == std::numeric_limits<double>::infinity());
  CHECK(s.matrix_condition);
  // symmetric indefinite 𝒫: unstable, every condition false, ρ = -inf
  Ps(1, 1) = -1;
  const MetelitsynMargins u = metelitsyn(A, B, Ps);
  CHECK(u.rho == -std::numeric_limits<double>::infinity());
  CHECK_FALSE(u.matrix_condition);
  CHECK_FALSE(u.exact_condition);
  CHECK(max_real(u.roots) > 0);
}

TEST_CASE("metelitsyn: the exact per-eigenvector test is sufficient but not necessary "
          "(a hand-checked stable counterexample)", "[hexapod][metelitsyn]") {
  // 𝒜 = E, ℬ = diag(4, 2), 𝒫 = [[-1, -3], [4, 5]]: det(𝒜w² + ℬw + 𝒫) =
  // (w² + 4w - 1)(w² + 2w + 5) + 12 = w⁴ + 6w³ + 12w² + 18w + 7, Hurwitz (6·12·18 = 1296 >
  // 18² + 7·36 = 576), so all four roots are stable; but the eigenvector of the real root
  // w ≈ -4.02 has p = u*𝒫_s u < 0 (𝒫_s is indefinite): its scalar quadratic
  // a w² + b w + p + ie has a second, unstable root that is not an eigenvalue.
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity(), B, P;
  B << 4, 0, 0, 2;
  P << -1, -3, 4, 5;
  const MetelitsynMargins m = metelitsyn(A, B, P);
  const double c[5] = {7, 18, 12, 6, 1};
  REQUIRE(m.roots.size() == 4);
  for (Eigen::Index j = 0; j < 4; ++j) {
    const std::complex<double> w = m.roots[j];
    std::complex<double> v = 0;
    for (int i = 4; i >= 0; --i) v = v * w + c[i];
    CHECK(std::abs(v) < 1e-12 * 100);
  }
  CHECK(max_real(m.roots) < 0);
  CHECK_FALSE(m.exact_condition);
  CHECK_FALSE(m.matrix_condition);
  int negative_p = 0;
  for (Eigen::Index j = 0; j < 4; ++j) negative_p += m.p[j] < 0;
  CHECK(negative_p == 1);
}

TEST_CASE("metelitsyn invariant on 2000 random generic problems: conditions never declare an "
          "unstable problem stable, and scalar ⇒ matrix ⇒ exact ⇒ stable", "[hexapod][metelitsyn]") {
  std::mt19937 g(9001);
  std::normal_distribution<double> N;
  Tally t;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 6;
    const Eigen::MatrixXd A = random_spd(g, n, 0.1, 10), B = random_spd(g, n, 0.1, 10);
    // 𝒫_s: SPD, shifted to be occasionally indefinite; 𝒫_a of random size
    Eigen::MatrixXd Ps = random_spd(g, n, 0.1, 10);
    if (trial % 3 == 0) Ps -= 0.5 * log_uniform(g, 1e-2, 10) * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd X(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) X(i, j) = N(g);
    const Eigen::MatrixXd Pa = log_uniform(g, 1e-3, 30) * (X - X.transpose()) / 2;
    const MetelitsynMargins m = metelitsyn(A, B, Ps + Pa);
    // independent roots: companion matrix of the same problem
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    C.topRightCorner(n, n).setIdentity();
    C.bottomLeftCorner(n, n) = -A.llt().solve(Ps + Pa);
    C.bottomRightCorner(n, n) = -A.llt().solve(B);
    const Eigen::VectorXcd z = Eigen::ComplexEigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
    INFO("trial " << trial << ", n = " << n << ", max Re = " << max_real(z));
    if (std::abs(max_real(z)) < 1e-9) continue;  // too close to the boundary to decide
    check_implications(m, z, t);
  }
  INFO(t.str());
  CHECK(t.cases > 1900);
  CHECK(t.stable > 200);
  CHECK(t.cases - t.stable > 200);
  CHECK(t.scalar > 50);
  CHECK(t.matrix > t.scalar);
  CHECK(t.exact > t.matrix);
}

TEST_CASE("fast_metelitsyn (2.7) invariant on 1000 random models (250 under sanitizers): never "
          "declares an unstable fast problem stable, and scalar ⇒ matrix ⇒ exact ⇒ stable",
          "[hexapod][metelitsyn]") {
  std::mt19937 g(4242);
  Tally t;
  const int trials = walker_test::instrumented_count(1000, 250);
  for (int trial = 0; trial < trials; ++trial) {
    RandomModelSpec spec;
    spec.legs = trial % 2 ? 3 : 6;
    spec.a_star_scale = log_uniform(g, 1e-3, 1.0);
    const SmallMotionModel model = random_model(g, spec);
    const double k = trial % 50 == 0 ? 0.0 : log_uniform(g, 1e-3, 1e3);
    const MetelitsynMargins m = fast_metelitsyn(model, k);
    const FastReduced f = fast_reduced(model, k);
    INFO("trial " << trial << ", k = " << k << ", max Re = " << max_real(f.roots));
    if (std::abs(max_real(f.roots)) < 1e-9) continue;
    check_implications(m, f.roots, t);
  }
  check_coverage(t, trials, 20);
}

TEST_CASE("slow_metelitsyn (2.12) invariant on 1000 random models (250 under sanitizers): never "
          "declares an unstable slow problem stable, and scalar ⇒ matrix ⇒ exact ⇒ stable",
          "[hexapod][metelitsyn]") {
  std::mt19937 g(777);
  Tally t;
  const int trials = walker_test::instrumented_count(1000, 250);
  for (int trial = 0; trial < trials; ++trial) {
    RandomModelSpec spec;
    spec.legs = trial % 2 ? 3 : 6;
    spec.a_star_scale = log_uniform(g, 1e-2, 10.0);
    spec.body_scale = log_uniform(g, 1e-2, 1.0);  // light bodies: sym(A_F) can lose definiteness
    const SmallMotionModel model = random_model(g, spec);
    const double k = trial % 50 == 0 ? 0.0 : log_uniform(g, 1e-3, 1e3);
    const double ell = log_uniform(g, 0.2, 1.0);
    const MetelitsynMargins m = slow_metelitsyn(model, k, ell);
    CHECK(m.ell == ell);
    // the slow problem's own roots z (2.10); the margins' problem is in w = 1/z (2.11)
    const SlowReduced s = slow_reduced(model, k);
    INFO("trial " << trial << ", k = " << k << ", max Re z = " << max_real(s.roots));
    if (std::abs(max_real(s.roots)) < 1e-9 || !std::isfinite(max_real(s.roots))) continue;
    check_implications(m, s.roots, t);
    CHECK((max_real(m.roots) < 0) == (max_real(s.roots) < 0));
  }
  check_coverage(t, trials, 25);
}

TEST_CASE("Metelitsyn invariants: (2.7) unchanged under C, B -> λ²C, λB, and ρ of (2.12) "
          "unchanged by an overall scale but not by the length unit ℓ", "[hexapod][metelitsyn]") {
  std::mt19937 g(606);
  const auto d = random_model_data(g, RandomModelSpec{6, 0.05, 1, true});
  auto d2 = d;
  for (auto& leg : d2.legs) {
    leg.C *= 100.0 * 100.0;
    leg.B *= 100.0;
  }
  const SmallMotionModel m1 = d.build(), m2 = d2.build();
  for (double k : {0.1, 1.0, 10.0}) {
    const MetelitsynMargins a = fast_metelitsyn(m1, k), b = fast_metelitsyn(m2, k);
    CHECK(b.rho == Approx(a.rho).epsilon(1e-9));
    CHECK(b.rho_scalar == Approx(a.rho_scalar).epsilon(1e-9));
    CHECK(b.matrix_condition == a.matrix_condition);
    CHECK(b.mu == Approx(a.mu * 1e8).epsilon(1e-9));  // μ scales like λ^4 (b0² λ² · 𝒫 λ²)
  }
  // (2.12): the four matrices scaled together leave ρ unchanged
  const double k = 50, ell = 0.45;
  const MetelitsynMargins s = slow_metelitsyn(m1, k, ell);
  Eigen::Matrix<double, 6, 1> sd;
  sd << 1, 1, 1, 1 / ell, 1 / ell, 1 / ell;
  const Eigen::Matrix<double, 6, 6> S = sd.asDiagonal();
  const Eigen::Matrix<double, 6, 6> P = m1.A_q() + k * m1.A_F();
  const MetelitsynMargins s3 = metelitsyn(3 * S * m1.G_q() * S, 3 * S * m1.B_q() * S, 3 * S * P * S);
  CHECK(s3.rho == Approx(s.rho).epsilon(1e-10));
  CHECK(s3.rho_scalar == Approx(s.rho_scalar).epsilon(1e-10));
  // ℓ changes the scalar form (unit dependence) but not the exact test (a congruence)
  const MetelitsynMargins s_other = slow_metelitsyn(m1, k, 3 * ell);
  CHECK(s_other.exact_condition == s.exact_condition);
  CHECK(s_other.rho_scalar != Approx(s.rho_scalar).epsilon(1e-3));
}

TEST_CASE("metelitsyn errors: non-SPD 𝒜/ℬ, size mismatch, bad ℓ", "[hexapod][metelitsyn][errors]") {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity(), B = Eigen::Matrix2d::Identity(), P;
  P << 1, 2, 3, 4;
  Eigen::Matrix2d bad;
  bad << 1, 0, 0, -1;
  REQUIRE_THROWS_WITH(metelitsyn(bad, B, P), Catch::Contains("metelitsyn: argument 'Acal'") &&
                                                 Catch::Contains("positive definite"));
  REQUIRE_THROWS_WITH(metelitsyn(A, bad, P), Catch::Contains("argument 'Bcal'"));
  Eigen::Matrix2d nonsym;
  nonsym << 1, 0.5, 0, 1;
  REQUIRE_THROWS_WITH(metelitsyn(A, nonsym, P), Catch::Contains("'Bcal'") &&
                                                    Catch::Contains("not symmetric"));
  REQUIRE_THROWS_AS(metelitsyn(A, B, Eigen::Matrix3d::Identity()), walker::DimensionError);
  P(0, 0) = std::nan("");
  REQUIRE_THROWS_WITH(metelitsyn(A, B, P), Catch::Contains("'Pcal'") && Catch::Contains("not finite"));
  std::mt19937 g(3);
  const SmallMotionModel model = random_model(g);
  REQUIRE_THROWS_WITH(slow_metelitsyn(model, 1.0, 0.0), Catch::Contains("slow_metelitsyn: argument 'ell'"));
  REQUIRE_THROWS_WITH(slow_metelitsyn(model, 1.0, -1.0), Catch::Contains("'ell'"));
}
