// Tests of walker/hexapod/frequency_response.hpp (hexapod.md §5.6): the full model's response
// against the exact per-mode response (3.8), the rigid-leg amplitude (3.10) in and out of its
// range of validity, and residual identities of H(iω).
#include "hexapod_model_util.hpp"
#include "test_util.hpp"

#include "catch.hpp"

#include <walker/hexapod/frequency_response.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/small_motion_model.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace walker_test;
using walker::hexapod::IsotropicLeg;
using walker::hexapod::IsotropicModel;

namespace {

/// A generic (non-isotropic) random model through the shared SmallMotionModel API.
walker::hexapod::SmallMotionModel random_generic_model(std::mt19937& g, int N) {
  std::normal_distribution<double> n01;
  std::vector<walker::hexapod::Leg> legs;
  for (const auto& r : random_feet(g, N)) {
    walker::hexapod::Leg leg;
    leg.r = r;
    leg.has_L = false;
    leg.L.setZero();
    leg.A = random_spd3(g, 0.5 * 0.5, 1.5 * 0.5);
    leg.A0 = random_spd3(g, 0.5 * 20, 1.5 * 20);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 6; ++j) leg.A_star(i, j) = 0.05 * n01(g);
    leg.B = random_spd3(g, 0.5 * 20, 1.5 * 20);
    leg.B0 = random_spd3(g, 0.5 * 200, 1.5 * 200);
    leg.C = random_spd3(g, 0.5 * 5e3, 1.5 * 5e3);
    leg.G = random_spd3(g, 0.5 * 1e3, 1.5 * 1e3);
    legs.push_back(leg);
  }
  return walker::hexapod::SmallMotionModel(random_inertia(g), std::move(legs));
}

Eigen::VectorXd logspace(double lo, double hi, int n) {
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i)
    w[i] = lo * std::pow(hi / lo, static_cast<double>(i) / static_cast<double>(n - 1));
  return w;
}

}  // namespace

TEST_CASE("frequency response: the full model forced mode by mode reproduces the exact per-mode "
          "response (3.8) with no cross-coupling (independent computation)") {
  std::mt19937 g(2718);
  const Eigen::VectorXd omega = logspace(0.01, 500, 60);
  for (int N : {3, 6}) {
    const IsotropicModel model = random_isotropic_model(g, N, moderate_leg());
    for (double k : {0.0, 100.0}) {
      const Eigen::MatrixXcd exact = walker::hexapod::mode_response(model, k, omega);
      const Eigen::MatrixXcd full = walker::hexapod::mode_response_full(model, k, omega);
      const auto T = walker::hexapod::modal_transfer_full(model, k, omega);
      REQUIRE(exact.rows() == omega.size());
      REQUIRE(exact.cols() == 6);
      REQUIRE(full.rows() == omega.size());
      REQUIRE(T.size() == static_cast<std::size_t>(omega.size()));
      double worst = 0, worst_coupling = 0;
      for (Eigen::Index j = 0; j < omega.size(); ++j)
        for (int n = 0; n < 6; ++n) {
          worst = std::max(worst, std::abs(full(j, n) - exact(j, n)) / std::abs(exact(j, n)));
          REQUIRE(T[static_cast<std::size_t>(j)](n, n) == full(j, n));
          for (int m = 0; m < 6; ++m)
            if (m != n)
              worst_coupling = std::max(worst_coupling,
                                        std::abs(T[static_cast<std::size_t>(j)](m, n)) /
                                            std::abs(exact(j, n)));
        }
      INFO("N = " << N << ", k = " << k << ": max relative deviation " << worst
                  << ", max cross-coupling " << worst_coupling);
      REQUIRE(worst <= 1e-10);
      REQUIRE(worst_coupling <= 1e-10);
    }
  }
}

TEST_CASE("frequency response: the rigid-leg amplitude (3.10) is within 5% below the slow "
          "frequency for stiff legs and off by more than 50% near the fast frequencies") {
  std::mt19937 g(161);
  IsotropicLeg leg = moderate_leg();
  leg.c = 1e6;  // c ≫ γ = 1e3: the Tikhonov regime (2.1)
  const double k = 20;
  const IsotropicModel model = random_isotropic_model(g, 6, leg);
  const auto& Mn = model.normal_modes().Mn;
  const Eigen::VectorXd omega = logspace(0.01, 1e4, 400);
  const Eigen::MatrixXcd exact = walker::hexapod::mode_response(model, k, omega);
  const Eigen::MatrixXd W = walker::hexapod::rigid_leg_amplitude(model, k, omega);
  for (int n = 0; n < 6; ++n) {
    const double slow = std::sqrt(leg.gamma / ((1 + k) * Mn[n] + leg.m0));  // (3.5), rad/s
    const double fast = std::sqrt(((1 + k) * leg.c + leg.gamma) / (leg.m + leg.m0));
    double below = 0, near_fast = 0;
    for (Eigen::Index j = 0; j < omega.size(); ++j) {
      const double rel = std::abs(W(j, n) - std::abs(exact(j, n))) / std::abs(exact(j, n));
      if (omega[j] <= slow) below = std::max(below, rel);
      if (omega[j] >= fast / 3 && omega[j] <= 3 * fast) near_fast = std::max(near_fast, rel);
    }
    INFO("mode " << n << ": slow " << slow << " rad/s, fast " << fast << " rad/s; max rel. "
                 "deviation below slow " << below << ", near fast " << near_fast);
    REQUIRE(below <= 0.05);
    REQUIRE(near_fast > 0.5);
  }
  // (3.10) closed form at one point
  const double w = 2.5, n0 = 0;
  const double expect = 1 / std::sqrt(std::pow(leg.gamma - w * w * (Mn[0] * (1 + k) + leg.m0), 2) +
                                      std::pow(leg.beta0 * w, 2));
  Eigen::VectorXd one(1);
  one << w;
  REQUIRE(walker::hexapod::rigid_leg_amplitude(model, k, one)(0, static_cast<int>(n0)) ==
          Approx(expect).epsilon(1e-14));
}

TEST_CASE("frequency response invariant: (−ω²M + iωD + K) H = [0, E]' (residual identity) and "
          "H(0) = columns 6.. of K⁻¹") {
  std::mt19937 g(55);
  const Eigen::VectorXd omega = logspace(0.05, 2000, 25);
  for (int trial = 0; trial < 4; ++trial) {
    const int N = trial % 2 == 0 ? 3 : 6;
    const auto model =
        trial < 2 ? random_generic_model(g, N)
                  : random_isotropic_model(g, N, moderate_leg()).to_small_motion_model();
    const double k = 10.0 * trial;
    const auto fr = walker::hexapod::frequency_response(model, k, omega);
    const auto sys = model.matrices(k, walker::hexapod::Form::Paper);
    const Eigen::Index n = 6 + 3 * N;
    REQUIRE(fr.omega == omega);
    REQUIRE(fr.H.size() == static_cast<std::size_t>(omega.size()));
    Eigen::MatrixXcd B = Eigen::MatrixXcd::Zero(n, 3 * N);
    B.bottomRows(3 * N).setIdentity();
    for (Eigen::Index j = 0; j < omega.size(); ++j) {
      const auto& H = fr.H[static_cast<std::size_t>(j)];
      REQUIRE(H.rows() == n);
      REQUIRE(H.cols() == 3 * N);
      const double w = omega[j];
      Eigen::MatrixXcd Z = (sys.K - w * w * sys.M).cast<cd>();
      Z.imag() = w * sys.D;
      const double res = (Z * H - B).norm() / (Z.norm() * H.norm());
      INFO("trial " << trial << ", omega = " << w << ": residual " << res);
      REQUIRE(res <= 1e-13);
    }
    Eigen::VectorXd zero(1);
    zero << 0.0;
    const auto H0 = walker::hexapod::frequency_response(model, k, zero).H[0];
    const Eigen::MatrixXd Kinv = sys.K.fullPivLu().inverse();
    REQUIRE(H0.imag().norm() == 0);
    REQUIRE((H0.real() - Kinv.rightCols(3 * N)).norm() <= 1e-12 * Kinv.norm());
  }
}

TEST_CASE("frequency response errors: negative / NaN omega, singular at omega, bad dims, bad k") {
  std::mt19937 g(9);
  const IsotropicModel model = random_isotropic_model(g, 3, moderate_leg());
  const auto smm = model.to_small_motion_model();
  Eigen::VectorXd w(3);
  w << 1, -2, 3;
  REQUIRE_THROWS_AS(walker::hexapod::frequency_response(smm, 1, w), walker::InvalidArgument);
  REQUIRE_THROWS_WITH(walker::hexapod::frequency_response(smm, 1, w),
                      Catch::Contains("frequency_response: argument 'omega'") &&
                          Catch::Contains("entry 1") && Catch::Contains("negative"));
  REQUIRE_THROWS_WITH(walker::hexapod::mode_response(model, 1, w),
                      Catch::Contains("mode_response: argument 'omega'"));
  REQUIRE_THROWS_WITH(walker::hexapod::rigid_leg_amplitude(model, 1, w),
                      Catch::Contains("rigid_leg_amplitude: argument 'omega'"));
  REQUIRE_THROWS_WITH(walker::hexapod::mode_response_full(model, 1, w),
                      Catch::Contains("argument 'omega'"));
  w << 1, 2, std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(walker::hexapod::frequency_response(smm, 1, w),
                      Catch::Contains("argument 'omega'") && Catch::Contains("entry 2") &&
                          Catch::Contains("not finite"));
  w << 1, 2, std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_AS(walker::hexapod::mode_response(model, 1, w), walker::InvalidArgument);
  w << 1, 2, 3;
  REQUIRE_THROWS_WITH(walker::hexapod::frequency_response(
                          smm, std::numeric_limits<double>::quiet_NaN(), w),
                      Catch::Contains("argument 'k'"));
  // an undamped oscillator z'' + z = f is singular at omega = 1
  walker::hexapod::SecondOrderSystem s{Eigen::MatrixXd::Identity(2, 2),
                                       Eigen::MatrixXd::Zero(2, 2),
                                       Eigen::MatrixXd::Identity(2, 2)};
  const Eigen::MatrixXd in = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd w2(3);
  w2 << 0.5, 1.0, 2.0;
  REQUIRE_THROWS_AS(walker::hexapod::frequency_response(s, in, w2), walker::NumericalError);
  REQUIRE_THROWS_WITH(walker::hexapod::frequency_response(s, in, w2),
                      Catch::Contains("omega = 1 ") && Catch::Contains("singular"));
  Eigen::VectorXd w3(2);
  w3 << 0.5, 2.0;
  REQUIRE_NOTHROW(walker::hexapod::frequency_response(s, in, w3));
  REQUIRE_THROWS_AS(walker::hexapod::frequency_response(s, Eigen::MatrixXd::Identity(3, 3), w3),
                    walker::DimensionError);
  s.D = Eigen::MatrixXd::Zero(3, 3);
  REQUIRE_THROWS_WITH(walker::hexapod::frequency_response(s, in, w3),
                      Catch::Contains("argument 'sys.D'"));
}
