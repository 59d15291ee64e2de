// tests/cpp/hexapod_model_util.hpp — random admissible small-motion models (1.6) and
// isotropic-leg models (§5) shared by the walker::hexapod tests and benchmarks.
#pragma once

#include <walker/hexapod/isotropic_model.hpp>
#include <walker/hexapod/small_motion_model.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace walker_test {

/// Random symmetric positive definite n x n matrix Q diag(d) Q', d log-uniform in [lo, hi].
inline Eigen::MatrixXd random_spd(std::mt19937& g, int n, double lo, double hi) {
  std::normal_distribution<double> N;
  std::uniform_real_distribution<double> U(std::log(lo), std::log(hi));
  Eigen::MatrixXd X(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) X(i, j) = N(g);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(X).householderQ();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = std::exp(U(g));
  Eigen::MatrixXd S = Q * d.asDiagonal() * Q.transpose();
  return (S + S.transpose()) / 2;
}

inline Eigen::Matrix3d random_spd3(std::mt19937& g, double lo, double hi) {
  return random_spd(g, 3, lo, hi);
}

/// Parameters of random_model_data().
struct RandomModelSpec {
  int legs = 6;               ///< 3 (tripod: legs 1, 4, 5 of the hexapod pattern) or 6
  double a_star_scale = 0.1;  ///< entries of A_i^* ~ scale * N(0, 1) (shrunk until M_s > 0)
  double stiff = 1;           ///< λ of (2.1): C = λ² C^1, B = λ B^1
  bool psd_leg_mass = true;   ///< occasionally make A_i singular (>= 0 allowed)
  double body_scale = 1;      ///< eigenvalues of A in body_scale * [2, 20]
};

struct ModelData {
  Eigen::Matrix<double, 6, 6> A;
  std::vector<walker::hexapod::Leg> legs;
  walker::hexapod::SmallMotionModel build() const { return {A, legs}; }
};

/// Random admissible model: SPD matrices via Q diag Q', feet on a rough rectangle
/// (x in {a/2, 0, -a/2}, y = ±(b/2 + reach), z = -h, all jittered).
inline ModelData random_model_data(std::mt19937& g, const RandomModelSpec& model_spec = {}) {
  std::normal_distribution<double> N;
  std::uniform_real_distribution<double> U(-1, 1);
  ModelData d;
  d.A = random_spd(g, 6, 2 * model_spec.body_scale, 20 * model_spec.body_scale);
  const double a = 0.7 * (1 + 0.3 * U(g)), b = 0.2 * (1 + 0.3 * U(g)),
               reach = 0.25 * (1 + 0.3 * U(g)), h = 0.2 * (1 + 0.3 * U(g));
  const int pattern6[6] = {0, 1, 2, 3, 4, 5};
  const int pattern3[3] = {0, 3, 4};
  const int* pat = model_spec.legs == 3 ? pattern3 : pattern6;
  for (int t = 0; t < model_spec.legs; ++t) {
    const int i = pat[t];
    const double x0 = (i < 2 ? a / 2 : (i < 4 ? 0.0 : -a / 2));
    const double side = (i % 2 == 0) ? 1.0 : -1.0;
    walker::hexapod::Leg leg;
    leg.r << x0 + 0.05 * U(g), side * (b / 2 + reach) + 0.05 * U(g), -h + 0.05 * U(g);
    leg.A = random_spd3(g, 0.05, 0.5);
    if (model_spec.psd_leg_mass && std::uniform_real_distribution<double>(0, 1)(g) < 0.2) {
      Eigen::Vector3d v(N(g), N(g), N(g));
      v.normalize();
      // singular PSD: drop one direction
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - v * v.transpose();
      leg.A = P * leg.A * P;
      leg.A = (leg.A + leg.A.transpose()).eval() / 2;
    }
    leg.A0 = random_spd3(g, 1, 10);
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 3; ++r) leg.A_star(r, c) = model_spec.a_star_scale * N(g);
    leg.B = model_spec.stiff * random_spd3(g, 0.5, 5);
    leg.B0 = random_spd3(g, 1, 10);
    leg.C = model_spec.stiff * model_spec.stiff * random_spd3(g, 10, 100);
    leg.G = random_spd3(g, 5, 50);
    d.legs.push_back(leg);
  }
  // Shrink the cross terms until the kinetic energy (1.2) is positive definite.
  for (int it = 0; it < 60; ++it) {
    try {
      (void)d.build();
      return d;
    } catch (const walker::InvalidArgument&) {
      for (auto& leg : d.legs) leg.A_star *= 0.5;
    }
  }
  d.build();  // let the last error propagate
  return d;
}

inline walker::hexapod::SmallMotionModel random_model(std::mt19937& g,
                                                      const RandomModelSpec& spec = {}) {
  return random_model_data(g, spec).build();
}

/// max Re z (−∞ for an empty set): −δ of the roots z.
inline double max_real(const Eigen::VectorXcd& z) {
  double m = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < z.size(); ++i) m = std::max(m, z[i].real());
  return m;
}

/// Relative Frobenius distance ||X - Y|| / max(||X||, ||Y||, tiny).
inline double rel_diff(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  const double s = std::max({X.norm(), Y.norm(), 1e-300});
  return (X - Y).norm() / s;
}

// ---- isotropic-leg models (hexapod.md §5) ------------------------------------------------

/// Random SPD body inertia: X X'/6 + diag(4 kg, 4, 4, 0.2 kg m², 0.2, 0.2).
inline Eigen::Matrix<double, 6, 6> random_inertia(std::mt19937& g) {
  std::normal_distribution<double> N;
  Eigen::Matrix<double, 6, 6> X;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) X(i, j) = N(g);
  Eigen::Matrix<double, 6, 1> d;
  d << 4, 4, 4, 0.2, 0.2, 0.2;
  Eigen::Matrix<double, 6, 6> A = X * X.transpose() / 6;
  A += d.asDiagonal();
  return (A + A.transpose()) / 2;
}

/// N random feet, spread ~0.3 m around the body origin, below it.
inline std::vector<Eigen::Vector3d> random_feet(std::mt19937& g, int N) {
  std::normal_distribution<double> n01;
  std::vector<Eigen::Vector3d> f;
  for (int i = 0; i < N; ++i)
    f.emplace_back(0.3 * n01(g), 0.3 * n01(g), -0.2 + 0.05 * n01(g));
  return f;
}

/// Moderate isotropic leg (roots O(1..100) 1/s).
inline walker::hexapod::IsotropicLeg moderate_leg() {
  walker::hexapod::IsotropicLeg leg;
  leg.m = 0.5;
  leg.m0 = 20;
  leg.c = 5e3;
  leg.beta = 20;
  leg.beta0 = 200;
  leg.gamma = 1e3;
  return leg;
}

/// A random isotropic model (inertia drawn before the feet: fixed evaluation order).
inline walker::hexapod::IsotropicModel random_isotropic_model(
    std::mt19937& g, int N, const walker::hexapod::IsotropicLeg& leg) {
  const auto A = random_inertia(g);
  return walker::hexapod::IsotropicModel(A, random_feet(g, N), leg);
}

/// A random_model_data() stance whose legs are all isotropic (hexapod.md §5): A_i = m E, ...,
/// A_i^* = 0.
inline ModelData isotropic_data(std::mt19937& g, int N, const walker::hexapod::IsotropicLeg& iso) {
  RandomModelSpec spec;
  spec.legs = N;
  spec.a_star_scale = 0;
  spec.psd_leg_mass = false;
  ModelData d = random_model_data(g, spec);
  for (auto& leg : d.legs) {
    leg.A_star.setZero();
    leg.A = iso.m * Eigen::Matrix3d::Identity();
    leg.A0 = iso.m0 * Eigen::Matrix3d::Identity();
    leg.C = iso.c * Eigen::Matrix3d::Identity();
    leg.B = iso.beta * Eigen::Matrix3d::Identity();
    leg.B0 = iso.beta0 * Eigen::Matrix3d::Identity();
    leg.G = iso.gamma * Eigen::Matrix3d::Identity();
  }
  return d;
}

/// A stiffer isotropic leg than moderate_leg() (fast and slow roots well apart).
inline walker::hexapod::IsotropicLeg some_isotropic_leg() {
  walker::hexapod::IsotropicLeg iso;
  iso.m = 0.8;
  iso.m0 = 30;
  iso.c = 5e4;
  iso.beta = 40;
  iso.beta0 = 300;
  iso.gamma = 1.5e4;
  return iso;
}

}  // namespace walker_test
