// Tests of the fast/slow reduced problems (2.4)-(2.5), (2.10) and the root split (hexapod.md §4, §9).
#include "catch.hpp"
#include "hexapod_model_util.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>
#include <walker/poly/roots.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <sstream>
#include <vector>

using namespace walker::hexapod;
using walker_test::max_real;
using walker_test::isotropic_data;
using walker_test::ModelData;
using walker_test::random_model;
using walker_test::random_model_data;
using walker_test::RandomModelSpec;
using walker_test::rel_diff;
using walker_test::some_isotropic_leg;

namespace {

}  // namespace

TEST_CASE("fast_reduced against an independent Schur-complement construction from M_s and K_s",
          "[hexapod][fast_slow]") {
  // Λ = M_s[yy] - M_s[yq] A_q^{-1} M_s[qy]; 𝓝 = K_C[yy] - M_s[yq] A_q^{-1} K_C[qy], K_C the
  // part of K_s(k) linear in the C_i, obtained as K_s(k; 2C) - K_s(k; C).
  std::mt19937 g(404);
  for (int N : {3, 6}) {
    RandomModelSpec spec;
    spec.legs = N;
    spec.a_star_scale = 0.3;
    const ModelData d = random_model_data(g, spec);
    ModelData d2 = d;
    for (auto& leg : d2.legs) leg.C *= 2;
    const SmallMotionModel model = d.build(), model2 = d2.build();
    const double k = 12.5;
    const Eigen::MatrixXd Ms = model.matrices(k).M;
    const Eigen::MatrixXd KC = model2.matrices(k).K - model.matrices(k).K;
    const Eigen::Index m = 3 * N;
    const Eigen::MatrixXd Aq = Ms.topLeftCorner(6, 6);
    const Eigen::MatrixXd Myq = Ms.bottomLeftCorner(m, 6);
    const Eigen::MatrixXd Lambda =
        Ms.bottomRightCorner(m, m) - Myq * Aq.llt().solve(Ms.topRightCorner(6, m));
    const Eigen::MatrixXd Ncal =
        KC.bottomRightCorner(m, m) - Myq * Aq.llt().solve(KC.topRightCorner(6, m));
    const FastReduced f = fast_reduced(model, k);
    CHECK(rel_diff(f.Lambda, Lambda) < 1e-13);
    CHECK(rel_diff(f.Ncal, Ncal) < 1e-13);
    Eigen::MatrixXd Mcal = Eigen::MatrixXd::Zero(m, m);
    for (int j = 0; j < N; ++j) Mcal.block(3 * j, 3 * j, 3, 3) = model.legs()[j].B;
    CHECK(rel_diff(f.Mcal, Mcal) == 0);
    CHECK(walker::linalg::relative_asymmetry(f.Lambda) == 0);
    CHECK(walker::linalg::lambda_min(f.Lambda) > 0);  // Schur complement of an SPD matrix
    CHECK(walker::linalg::relative_asymmetry(f.Ncal) > 1e-3);  // 𝓝 non-symmetric (A_i^* != 0)
    REQUIRE(f.roots.size() == 6 * N);
    // every root is an eigenvalue: smallest singular value of Λw² + 𝓜w + 𝓝 at rounding level
    for (Eigen::Index i = 0; i < f.roots.size(); ++i) {
      const std::complex<double> w = f.roots[i];
      const Eigen::MatrixXcd Q = f.Lambda.cast<std::complex<double>>() * (w * w) +
                                 f.Mcal.cast<std::complex<double>>() * w +
                                 f.Ncal.cast<std::complex<double>>();
      const double smin = Eigen::JacobiSVD<Eigen::MatrixXcd>(Q).singularValues()(m - 1);
      const double scale = std::norm(w) * f.Lambda.norm() + std::abs(w) * f.Mcal.norm() + f.Ncal.norm();
      CHECK(smin / scale < 1e-13);
    }
  }
}

TEST_CASE("fast_reduced against the closed form: symmetric 𝓝 and stability for all k when "
          "A_i^* = 0, C_i = α A_i^0", "[hexapod][fast_slow]") {
  std::mt19937 g(77);
  for (int N : {3, 6}) {
    RandomModelSpec spec;
    spec.legs = N;
    ModelData d = random_model_data(g, spec);
    for (auto& leg : d.legs) {
      leg.A_star.setZero();
      leg.C = 40.0 * leg.A0;
    }
    const SmallMotionModel model = d.build();
    for (double k : {0.0, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5}) {
      INFO("N = " << N << ", k = " << k);
      const FastReduced f = fast_reduced(model, k);
      CHECK(walker::linalg::relative_asymmetry(f.Ncal) < 1e-13);
      CHECK(walker::linalg::lambda_min(f.Ncal) > 0);
      CHECK(max_real(f.roots) < 0);
    }
  }
}

TEST_CASE("fast_reduced invariant: unstable for large k when Λ^{-1}𝓝_∞ has a non-real "
          "eigenvalue (the 𝓝_a != 0 instability of §4.1)", "[hexapod][fast_slow]") {
  // For k -> ∞, w = sqrt(k) ξ with det(Λ ξ² + 𝓝_∞) = 0, 𝓝_∞ = d𝓝/dk: ξ = ± i sqrt(μ), μ an
  // eigenvalue of Λ^{-1}𝓝_∞. A non-real μ gives a root with Re ξ = |Im sqrt μ| > 0 (the O(1)
  // damping cannot compensate a sqrt(k) growth); a real positive spectrum leaves the verdict to
  // the damping, so the printed "unstable for sufficiently large k" is generic, not universal.
  std::mt19937 g(8080);
  int decided = 0;
  for (int trial = 0; trial < 20; ++trial) {
    RandomModelSpec spec;
    spec.legs = trial % 2 ? 3 : 6;
    spec.a_star_scale = 0.3;
    const SmallMotionModel model = random_model(g, spec);
    INFO("trial " << trial);
    CHECK(max_real(fast_reduced(model, 0.0).roots) < 0);
    const FastReduced f1 = fast_reduced(model, 1.0), f2 = fast_reduced(model, 2.0);
    const Eigen::MatrixXd Ninf = f2.Ncal - f1.Ncal;
    const Eigen::Index m = Ninf.rows();
    const Eigen::VectorXcd xi =  // roots ξ of det(Λ ξ² + 𝓝_∞) = 0
        walker::linalg::quadratic_eigen(f1.Lambda, Eigen::MatrixXd::Zero(m, m), Ninf).values;
    const double growth = max_real(xi);  // = max |Im sqrt(mu)| (ξ come in ± pairs)
    if (growth > 1e-3) {
      ++decided;
      const double k = 1e8;
      CHECK(max_real(fast_reduced(model, k).roots) > 0.5 * std::sqrt(k) * growth);
    }
  }
  CHECK(decided >= 10);
}

TEST_CASE("fast and slow reduced problems against the isotropic closed forms (5.1), (3.5)",
          "[hexapod][fast_slow][isotropic]") {
  // Isotropic legs: the slow problem (2.10) in normal coordinates is the rigid-leg limit (3.5)
  // [(1+k)M_n + m0] z² + β0 z + γ; the fast problem holds 3N-6 copies of the redistribution
  // pattern's fast pair (m + m0) w² + β w + (1+k) c (the pair (5.1) without γ, β0).
  std::mt19937 g(31);
  const IsotropicLeg iso = some_isotropic_leg();
  for (int N : {3, 6}) {
    const SmallMotionModel model = isotropic_data(g, N, iso).build();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> ges(
        model.A(), model.foot_inertia(), Eigen::EigenvaluesOnly);
    for (double k : {0.0, 40.0, 320.0}) {
      INFO("N = " << N << ", k = " << k);
      const SlowReduced s = slow_reduced(model, k);
      Eigen::VectorXcd expected(12);
      for (int mode = 0; mode < 6; ++mode)
        expected.segment(2 * mode, 2) =
            walker::poly::roots(rigid_leg_quadratic(iso, ges.eigenvalues()[mode], k)).values;
      const auto ms = walker::linalg::match_roots(s.roots, expected);
      CHECK(ms.max_error / expected.cwiseAbs().maxCoeff() < 1e-11);
      CHECK(s.Ps_positive_definite);
      CHECK(s.min_eig_Ps > 0);
      CHECK(s.det_Ps > 0);
      CHECK(rel_diff(s.Pa, Eigen::MatrixXd::Zero(6, 6)) == 0);  // A_F = A symmetric here
      const FastReduced f = fast_reduced(model, k);
      Eigen::Vector3d c;
      c << (1 + k) * iso.c, iso.beta, iso.m + iso.m0;
      const auto pair = walker::poly::roots(walker::poly::Polynomial<double>(c)).values;
      Eigen::VectorXcd red(2 * (3 * N - 6));
      for (int j = 0; j < 3 * N - 6; ++j) red.segment(2 * j, 2) = pair;
      const auto mf = walker::linalg::match_roots(red, f.roots);
      CHECK(mf.max_error / pair.cwiseAbs().maxCoeff() < 1e-9);
    }
  }
}

TEST_CASE("slow_reduced against its definition (2.10) and the definiteness report (§4.2)",
          "[hexapod][fast_slow]") {
  std::mt19937 g(555);
  const SmallMotionModel model = random_model(g, RandomModelSpec{6, 0.3, 1, true});
  const double k = 250;
  const SlowReduced s = slow_reduced(model, k);
  CHECK(rel_diff(s.Aq, model.A_q()) == 0);
  CHECK(rel_diff(s.P, model.A_q() + k * model.A_F()) == 0);
  CHECK(rel_diff(s.Ps + s.Pa, s.P) < 1e-16);
  CHECK(rel_diff(s.Ps, s.Ps.transpose()) == 0);
  CHECK(rel_diff(s.Pa, -s.Pa.transpose()) == 0);
  CHECK(s.min_eig_Ps == Approx(Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(s.Ps)
                                   .eigenvalues()(0)));
  CHECK(s.Ps_positive_definite == (s.min_eig_Ps > 0));
  CHECK(s.det_Ps == Approx(s.Ps.determinant()));
  REQUIRE(s.roots.size() == 12);
  for (Eigen::Index i = 0; i < 12; ++i) {
    const std::complex<double> z = s.roots[i];
    const Eigen::MatrixXcd Q = s.P.cast<std::complex<double>>() * (z * z) +
                               s.Bq.cast<std::complex<double>>() * z + s.Gq.cast<std::complex<double>>();
    const double smin = Eigen::JacobiSVD<Eigen::MatrixXcd>(Q).singularValues()(5);
    CHECK(smin / (std::norm(z) * s.P.norm() + std::abs(z) * s.Bq.norm() + s.Gq.norm()) < 1e-13);
  }
  // B_q, G_q are the sums of L_i' X L_i
  Eigen::Matrix<double, 6, 6> Bq = Eigen::Matrix<double, 6, 6>::Zero(), Gq = Bq;
  for (Eigen::Index i = 0; i < model.num_legs(); ++i) {
    Bq += model.L(i).transpose() * model.legs()[i].B0 * model.L(i);
    Gq += model.L(i).transpose() * model.legs()[i].G * model.L(i);
  }
  CHECK(rel_diff(s.Bq, Bq) < 1e-15);
  CHECK(rel_diff(s.Gq, Gq) < 1e-15);
}

TEST_CASE("split_roots asymptotics on the stiff family (2.1): |z_fast - λw| = O(1), "
          "|z_slow - z'| = O(1/λ)", "[hexapod][fast_slow]") {
  std::mt19937 g(2024);
  RandomModelSpec spec;
  spec.legs = 6;
  spec.a_star_scale = 0.2;
  const ModelData base = random_model_data(g, spec);  // C^1, B^1
  const double k = 5;
  const std::vector<double> lambdas{10, 30, 100, 300, 1000, 3000};
  std::vector<double> fast_err, slow_err, sep;
  for (double lam : lambdas) {
    ModelData d = base;
    for (auto& leg : d.legs) {
      leg.C *= lam * lam;
      leg.B *= lam;
    }
    const SmallMotionModel model = d.build();
    const CharacteristicRoots full = characteristic_roots(model, k);
    const RootSplit r = split_roots(model, k, full.qep.values);
    REQUIRE(r.fast.size() == 36);
    REQUIRE(r.slow.size() == 12);
    REQUIRE(r.fast_match_error.size() == 36);
    REQUIRE(r.slow_match_error.size() == 12);
    CHECK(r.Ps_positive_definite);
    fast_err.push_back(r.fast_match_error.maxCoeff());
    slow_err.push_back(r.slow_match_error.maxCoeff());
    sep.push_back(r.separation);
    // the overload computes the same split
    const RootSplit r2 = split_roots(model, k);
    CHECK(r2.fast == r.fast);
    // every index appears once
    std::vector<Eigen::Index> all(r.fast);
    all.insert(all.end(), r.slow.begin(), r.slow.end());
    std::sort(all.begin(), all.end());
    for (Eigen::Index i = 0; i < 48; ++i) CHECK(all[static_cast<std::size_t>(i)] == i);
    // the matched references are the reduced roots
    CHECK(walker::linalg::match_roots(r.slow_reference, slow_reduced(model, k).roots).max_error ==
          0);
  }
  std::ostringstream table;
  for (std::size_t i = 0; i < lambdas.size(); ++i)
    table << "λ = " << lambdas[i] << ": fast " << fast_err[i] << ", slow " << slow_err[i]
          << ", separation " << sep[i] << "\n";
  INFO(table.str());
  // fast: bounded independent of λ
  const double f100 = fast_err[2], fmax = fast_err.back();
  CHECK(fmax < 3 * f100);
  CHECK(fmax > f100 / 3);
  // slow: log-log slope -1
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(lambdas.size());
  for (std::size_t i = 0; i < lambdas.size(); ++i) {
    const double x = std::log(lambdas[i]), y = std::log(slow_err[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  INFO("slow log-log slope " << slope);
  CHECK(slope > -1.2);
  CHECK(slope < -0.8);
  // separation grows like λ
  for (std::size_t i = 1; i < sep.size(); ++i) CHECK(sep[i] > sep[i - 1]);
  CHECK(sep.back() > 100);
}

TEST_CASE("split_roots errors: wrong number of roots", "[hexapod][fast_slow][errors]") {
  std::mt19937 g(1);
  const SmallMotionModel model = random_model(g);
  REQUIRE_THROWS_AS(split_roots(model, 1.0, Eigen::VectorXcd::Zero(10)), walker::DimensionError);
  REQUIRE_THROWS_WITH(split_roots(model, 1.0, Eigen::VectorXcd::Zero(10)),
                      Catch::Contains("split_roots: argument 'full_roots'") &&
                          Catch::Contains("48"));
  REQUIRE_THROWS_WITH(fast_reduced(model, std::nan("")), Catch::Contains("fast_reduced: argument 'k'"));
  REQUIRE_THROWS_WITH(slow_reduced(model, std::nan("")), Catch::Contains("slow_reduced: argument 'k'"));
}
