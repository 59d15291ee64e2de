// Tests of walker::hexapod::SmallMotionModel (1.6) and characteristic_roots (hexapod.md §3).
#include "catch.hpp"
#include "hexapod_model_util.hpp"
#include "instrumented.hpp"
#include "test_util.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/isotropic_quartic.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/quadratic_eigen.hpp>
#include <walker/linalg/symmetric.hpp>
#include <walker/poly/roots.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

using namespace walker::hexapod;
using walker_test::random_model;
using walker_test::random_model_data;
using walker_test::log_uniform;
using walker_test::RandomModelSpec;
using walker_test::rel_diff;

namespace {

Eigen::VectorXcd roots_of(const SecondOrderSystem& s) {
  return walker::linalg::quadratic_eigen(s.M, s.D, s.K).values;
}

/// max over the optimal matching of |a - b| / max|b|.
double set_distance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const auto m = walker::linalg::match_roots(a, b);
  return m.max_error / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("SmallMotionModel invariant: paper and symmetric forms have the same roots (multiset)",
          "[hexapod][model]") {
  std::mt19937 g(20240601);
  for (int N : {3, 6}) {
    for (int trial = 0; trial < 20; ++trial) {
      RandomModelSpec spec;
      spec.legs = N;
      const SmallMotionModel model = random_model(g, spec);
      const double k = trial == 0 ? 0.0 : log_uniform(g, 1e-2, 1e3);
      const Eigen::VectorXcd zp = roots_of(model.matrices(k, Form::Paper));
      const Eigen::VectorXcd zs = roots_of(model.matrices(k, Form::Symmetric));
      REQUIRE(zs.size() == 6 * N + 12);
      REQUIRE(zp.size() == zs.size());
      INFO("N = " << N << ", trial " << trial << ", k = " << k);
      CHECK(set_distance(zp, zs) < 1e-12);
    }
  }
}

TEST_CASE("SmallMotionModel invariant: M_s, D_s, K0 symmetric positive definite, K1 not symmetric",
          "[hexapod][model]") {
  std::mt19937 g(7);
  for (int N : {3, 6}) {
    for (int trial = 0; trial < 20; ++trial) {
      RandomModelSpec spec;
      spec.legs = N;
      const SmallMotionModel model = random_model(g, spec);
      const SecondOrderSystem s = model.matrices(0.0, Form::Symmetric);
      const AffineStiffness ks = model.stiffness(Form::Symmetric);
      CHECK(walker::linalg::relative_asymmetry(s.M) < 1e-15);
      CHECK(walker::linalg::relative_asymmetry(s.D) < 1e-15);
      CHECK(walker::linalg::relative_asymmetry(ks.K0) < 1e-15);
      CHECK(walker::linalg::lambda_min(s.M) > 0);
      CHECK(walker::linalg::lambda_min(s.D) > 0);
      CHECK(walker::linalg::lambda_min(ks.K0) > 0);
      CHECK(walker::linalg::relative_asymmetry(ks.K1) > 0.1);  // circulatory term
      CHECK(rel_diff(s.K, ks.K0) == 0);
    }
  }
}

TEST_CASE("SmallMotionModel against the energy forms (1.2)-(1.5): M_s, D_s, K0, K1 by selection "
          "matrices", "[hexapod][model]") {
  // Independent assembly: x_i = y_i - L_i q = P_i z, y_i = E_i z. T (1.2), R (1.4), Π + servo
  // energy (1.3, 1.5) are quadratic forms in z; the feedback force -k C_i y_i acts on x_i.
  std::mt19937 g(99);
  for (int N : {3, 6}) {
    RandomModelSpec spec;
    spec.legs = N;
    const SmallMotionModel model = random_model(g, spec);
    const double k = 17.5;
    const Eigen::Index n = model.dimension();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), D = M, K0 = M, K1 = M;
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(6, n);
    Q.leftCols(6).setIdentity();
    M += Q.transpose() * model.A() * Q;
    for (Eigen::Index i = 0; i < N; ++i) {
      const Leg& leg = model.legs()[static_cast<std::size_t>(i)];
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(3, n);
      E.middleCols(6 + 3 * i, 3).setIdentity();
      const Eigen::MatrixXd P = E - model.L(i) * Q;
      M += P.transpose() * leg.A0 * P + E.transpose() * leg.A * E +
           E.transpose() * leg.A_star * Q + Q.transpose() * leg.A_star.transpose() * E;
      D += E.transpose() * leg.B * E + P.transpose() * leg.B0 * P;
      K0 += E.transpose() * leg.C * E + P.transpose() * leg.G * P;
      K1 += P.transpose() * leg.C * E;
    }
    const SecondOrderSystem s = model.matrices(k, Form::Symmetric);
    CHECK(rel_diff(s.M, M) < 1e-14);
    CHECK(rel_diff(s.D, D) < 1e-14);
    CHECK(rel_diff(s.K, K0 + k * K1) < 1e-14);
    const AffineStiffness ks = model.stiffness(Form::Symmetric);
    CHECK(rel_diff(ks.K0, K0) < 1e-14);
    CHECK(rel_diff(ks.K1, K1) < 1e-14);
    // Forcing: the generalized force f_i on x_i is P_i' f_i.
    Eigen::MatrixXd F(n, 3 * N);
    for (Eigen::Index i = 0; i < N; ++i) {
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(3, n);
      E.middleCols(6 + 3 * i, 3).setIdentity();
      F.middleCols(3 * i, 3) = (E - model.L(i) * Q).transpose();
    }
    CHECK(rel_diff(model.input_matrix(Form::Symmetric), F) == 0);
  }
}

TEST_CASE("SmallMotionModel invariant: (M, D, K)_paper = T (M, D, K)_sym and det M_paper = det M_s",
          "[hexapod][model]") {
  std::mt19937 g(1234);
  for (int N : {3, 6}) {
    for (int trial = 0; trial < 10; ++trial) {
      RandomModelSpec spec;
      spec.legs = N;
      const SmallMotionModel model = random_model(g, spec);
      const double k = log_uniform(g, 1e-2, 1e3);
      const SecondOrderSystem p = model.matrices(k, Form::Paper);
      const SecondOrderSystem s = model.matrices(k, Form::Symmetric);
      const Eigen::MatrixXd T = model.paper_from_symmetric_transform();
      CHECK(T.determinant() == Approx(1.0).epsilon(1e-14));
      CHECK(rel_diff(p.M, T * s.M) < 1e-14);
      CHECK(rel_diff(p.D, T * s.D) < 1e-14);
      CHECK(rel_diff(p.K, T * s.K) < 1e-14);
      CHECK(rel_diff(model.input_matrix(Form::Paper), T * model.input_matrix(Form::Symmetric)) <
            1e-15);
      const AffineStiffness kp = model.stiffness(Form::Paper), ksy = model.stiffness(Form::Symmetric);
      CHECK(rel_diff(kp.K0, T * ksy.K0) < 1e-14);
      CHECK(rel_diff(kp.K1, T * ksy.K1) < 1e-14);
      const double dp = p.M.determinant(), ds = s.M.determinant();
      CHECK(ds > 0);
      CHECK(std::abs(dp - ds) <= 1e-12 * std::abs(ds));
      // The paper form's q-block of M is A_F = A + Σ L_i'A_i^* (non-symmetric).
      CHECK(rel_diff(p.M.topLeftCorner(6, 6), model.A_F()) == 0);
      CHECK(walker::linalg::relative_asymmetry(p.M) > 1e-3);
    }
  }
}

TEST_CASE("characteristic_roots invariant: k = 0 is stable on 200 random models (50 under "
          "sanitizers) (dissipativity)",
          "[hexapod][model]") {
  std::mt19937 g(31337);
  int count = 0;
  const int trials = walker_test::instrumented_count(200, 50);
  for (int trial = 0; trial < trials; ++trial) {
    RandomModelSpec spec;
    spec.legs = trial % 2 ? 3 : 6;
    spec.a_star_scale = log_uniform(g, 1e-3, 3.0);
    const SmallMotionModel model = random_model(g, spec);
    const CharacteristicRoots r = characteristic_roots(model, 0.0);
    INFO("trial " << trial << ": delta = " << r.stability_degree);
    CHECK(r.stable);
    CHECK(r.stability_degree > 0);
    CHECK(r.stability_degree == Approx(-r.qep.values[0].real()));
    CHECK(stability_degree(model, 0.0) == Approx(r.stability_degree).epsilon(1e-10));
    CHECK(is_stable(model, 0.0));
    count += r.stable;
  }
  CHECK(count == trials);
}

TEST_CASE("characteristic_roots against the isotropic closed forms (3.6) and the redistribution "
          "pairs (5.1)", "[hexapod][model][isotropic]") {
  std::mt19937 g(2718);
  const IsotropicLeg iso = walker_test::some_isotropic_leg();
  for (int N : {3, 6}) {
    const SmallMotionModel model = walker_test::isotropic_data(g, N, iso).build();
    for (double k : {0.0, 10.0, 160.0}) {
      INFO("N = " << N << ", k = " << k);
      const Eigen::VectorXcd full = characteristic_roots(model, k).qep.values;
      // (5.1): 3N - 6 copies of the redistribution pair.
      const auto pr = walker::poly::roots(redistribution_quadratic(iso, k)).values;
      Eigen::VectorXcd red(2 * (3 * N - 6));
      for (int c = 0; c < 3 * N - 6; ++c) red.segment(2 * c, 2) = pr;
      const auto contain = walker::linalg::match_roots(red, full);
      CHECK(contain.max_error / pr.cwiseAbs().maxCoeff() < 1e-9);
      // Normal modes: A r = M_n L r; the quartics (3.6) give the other 24 roots.
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> ges(
          model.A(), model.foot_inertia(), Eigen::EigenvaluesOnly);
      Eigen::VectorXcd expected(full.size());
      expected.head(red.size()) = red;
      for (int mode = 0; mode < 6; ++mode) {
        const auto qr = walker::poly::roots(isotropic_quartic(iso, ges.eigenvalues()[mode], k)).values;
        expected.segment(red.size() + 4 * mode, 4) = qr;
      }
      CHECK(set_distance(full, expected) < 1e-9);
    }
  }
}

TEST_CASE("mode_pairs, dominant_roots, stability degree against hand-computed values",
          "[hexapod][model]") {
  const double two_pi = 2 * 3.14159265358979323846;
  Eigen::VectorXcd z(5);
  z << std::complex<double>(-1, 2), std::complex<double>(-1, -2), -3.0,
      std::complex<double>(-0.5, -0.1), std::complex<double>(-0.5, 0.1);
  const auto modes = mode_pairs(z);
  REQUIRE(modes.size() == 3);
  // ascending natural frequency: |-0.5+0.1i| = 0.5099, |-1+2i| = 2.236, 3
  CHECK(modes[0].root == std::complex<double>(-0.5, 0.1));
  CHECK(modes[0].natural_frequency_hz == Approx(std::sqrt(0.26) / two_pi));
  CHECK(modes[0].damping_ratio == Approx(0.5 / std::sqrt(0.26)));
  CHECK(modes[1].root == std::complex<double>(-1, 2));
  CHECK(modes[1].natural_frequency_hz == Approx(std::sqrt(5.0) / two_pi));
  CHECK(modes[1].damping_ratio == Approx(1 / std::sqrt(5.0)));
  CHECK(modes[2].natural_frequency_hz == Approx(3 / two_pi));
  CHECK(modes[2].damping_ratio == Approx(1.0));
  const Eigen::VectorXcd d = dominant_roots(z, 3);
  REQUIRE(d.size() == 3);
  CHECK(d[0] == std::complex<double>(-0.5, 0.1));
  CHECK(d[1] == std::complex<double>(-0.5, -0.1));
  CHECK(d[2] == std::complex<double>(-1, 2));
  REQUIRE_THROWS_WITH(dominant_roots(z, 6), Catch::Contains("dominant_roots: argument 'count'"));
  // regression (hypothesis under the clang ASan build): a NaN root came back as the
  // "dominant" one; NaN has no order, +-inf (an infinite eigenvalue) has
  Eigen::VectorXcd zn = z;
  zn[2] = std::complex<double>(std::nan(""), 0.0);
  REQUIRE_THROWS_AS(dominant_roots(zn, 1), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(dominant_roots(zn, 1), Catch::Contains("argument 'roots': entry 2 is NaN"));
  zn[2] = std::complex<double>(-std::numeric_limits<double>::infinity(), 0.0);
  CHECK(dominant_roots(zn, 5)[4] == zn[2]);
  Eigen::VectorXcd bad(2);
  bad << std::complex<double>(-1, 2), std::complex<double>(-1, 3);
  REQUIRE_THROWS_WITH(mode_pairs(bad), Catch::Contains("not closed under conjugation"));
  // Model-level: modes are one per pair/real root and cover all roots.
  std::mt19937 g(5);
  const SmallMotionModel model = random_model(g);
  const CharacteristicRoots r = characteristic_roots(model, 50.0);
  std::size_t weight = 0;
  for (const auto& m : r.modes) weight += m.root.imag() > 0 ? 2 : 1;
  CHECK(weight == static_cast<std::size_t>(r.qep.values.size()));
  for (std::size_t i = 1; i < r.modes.size(); ++i)
    CHECK(r.modes[i - 1].natural_frequency_hz <= r.modes[i].natural_frequency_hz);
}

TEST_CASE("SmallMotionModel errors: clear messages naming the leg and the matrix",
          "[hexapod][model][errors]") {
  std::mt19937 g(11);
  const auto good = random_model_data(g);
  REQUIRE_NOTHROW(good.build());
  {
    auto d = good;
    d.legs[2].C(1, 1) = std::nan("");
    REQUIRE_THROWS_AS(d.build(), walker::InvalidArgument);
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("SmallMotionModel: argument 'legs'") &&
                                       Catch::Contains("leg 2") &&
                                       Catch::Contains("matrix 'C'") &&
                                       Catch::Contains("not finite"));
  }
  {
    auto d = good;
    d.legs[4].A_star(0, 5) = std::numeric_limits<double>::infinity();
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("leg 4") && Catch::Contains("'A_star'"));
  }
  {
    auto d = good;
    d.A(3, 3) = -50;
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("argument 'A'") &&
                                       Catch::Contains("not symmetric positive definite") &&
                                       Catch::Contains("smallest eigenvalue"));
  }
  {
    auto d = good;
    d.A(0, 1) += 1.0;  // not symmetric
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("argument 'A'") &&
                                       Catch::Contains("not symmetric"));
  }
  {
    auto d = good;
    d.legs[1].C(0, 2) += 5.0;
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("leg 1") && Catch::Contains("matrix 'C'") &&
                                       Catch::Contains("not symmetric"));
  }
  {
    auto d = good;
    d.legs[3].G = -d.legs[3].G;
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("leg 3") && Catch::Contains("matrix 'G'") &&
                                       Catch::Contains("positive definite"));
  }
  {
    auto d = good;
    d.legs[0].A = -Eigen::Matrix3d::Identity();
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("leg 0") && Catch::Contains("matrix 'A'") &&
                                       Catch::Contains("semi-definite"));
    d.legs[0].A.setZero();  // A_i = 0 is admissible
    REQUIRE_NOTHROW(d.build());
  }
  {
    auto d = good;
    d.legs.resize(2);
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("at least 3 stance legs") &&
                                       Catch::Contains("got 2"));
  }
  {
    auto d = good;
    d.legs.resize(3);
    d.legs[0].r << 0.3, 0.1, -0.2;
    d.legs[1].r << 0.0, 0.2, -0.2;
    d.legs[2].r << -0.3, 0.3, -0.2;  // on one line
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("collinear"));
    d.legs[2].r << -0.3, -0.3, -0.2;
    REQUIRE_NOTHROW(d.build());
    // explicit L: the same degenerate geometry through has_L
    d.legs[2].has_L = true;
    d.legs[2].L = SmallMotionModel::foot_L(Eigen::Vector3d(-0.3, 0.3, -0.2));
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("collinear"));
  }
  {
    auto d = good;
    for (auto& leg : d.legs) leg.A_star *= 1e4;  // kinetic energy indefinite
    REQUIRE_THROWS_WITH(d.build(), Catch::Contains("kinetic-energy matrix M_s"));
  }
  const SmallMotionModel m = good.build();
  REQUIRE_THROWS_WITH(m.matrices(std::nan("")), Catch::Contains("argument 'k'"));
  REQUIRE_THROWS_WITH(m.L(6), Catch::Contains("argument 'i'"));
  // Stored symmetrised: a tiny asymmetry within tolerance is removed.
  {
    auto d = good;
    d.legs[0].C(0, 1) += 1e-13 * d.legs[0].C.norm();
    const SmallMotionModel ms = d.build();
    CHECK(ms.legs()[0].C == ms.legs()[0].C.transpose());
  }
}
