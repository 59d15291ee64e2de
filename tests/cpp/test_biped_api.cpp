// walker::biped API additions: user load-transfer laws Λ(s) of (1.5) (functions, tables),
// the Euler-rate maps of (4.6) in both directions, simulate_balancer with an initial time
// before the first output, reduced_rhs with given full momenta (biped.md §9.2) and the
// normalised ankle direction of three_link_ik (§6).
#include "catch.hpp"

#include <walker/biped/balancer_simulate.hpp>
#include <walker/biped/legs.hpp>
#include <walker/biped/reduced_model.hpp>

#include <cmath>
#include <random>

using namespace walker::biped;

namespace {

// Names carry an api_ prefix: this TU shares a unity group with the other biped tests.
struct ApiGait {
  Body body{70, 9.81, Eigen::Vector3d(9, 8, 3).asDiagonal().toDenseMatrix(), Eigen::Vector3d(0.02, -0.01, 0.1)};
  SuspensionTrajectory path = uniform_line(Eigen::Vector3d(0, 0, 0.9), Eigen::Vector3d(1.0, 0, 0));
  FootprintTrack track(const LoadTransfer& law) const {
    ComfortableGaitSpec s;
    s.V = 1.0;
    s.T = 1.0;
    s.y0 = 0.1;
    s.steps = 4;
    s.double_support = 0.1;
    s.transfer = law;
    return comfortable_gait_track(s);
  }
  BalancerMotion run(const LoadTransfer& law) const {
    return simulate_balancer(body, path, track(law), BalancerState::from_euler(0.02, -0.03, 0.0),
                             Eigen::VectorXd::LinSpaced(31, 0.0, 1.2));
  }
};

double api_max_diff(const BalancerMotion& a, const BalancerMotion& b) {
  double d = (a.q - b.q).cwiseAbs().maxCoeff();
  d = std::max(d, (a.omega_body - b.omega_body).cwiseAbs().maxCoeff());
  for (int leg = 0; leg < 2; ++leg) d = std::max(d, (a.R_leg[leg] - b.R_leg[leg]).cwiseAbs().maxCoeff() / 700.0);
  return d;
}

}  // namespace

TEST_CASE("LoadTransfer: a user function equal to a built-in shape reproduces the built-in simulation to 1e-12 (invariant)",
          "[biped][transfer]") {
  const ApiGait g;
  const BalancerMotion ref = g.run(LoadTransfer::diagonal(TransferShape::Smoothstep, TransferShape::Linear,
                                                          TransferShape::Cosine));
  const LoadTransfer user = LoadTransfer::function([](double s) {
    return Eigen::Vector3d(s * s * (3 - 2 * s), s, 0.5 * (1 - std::cos(3.14159265358979323846 * s)));
  });
  CHECK_FALSE(user.is_scalar());
  const BalancerMotion mine = g.run(user);
  CHECK(api_max_diff(ref, mine) <= 1e-12);
  // a two-sample table is the linear shape exactly
  const LoadTransfer table = LoadTransfer::table(Eigen::Vector2d(0, 1), Eigen::RowVector2d(0, 1));
  CHECK(table.is_scalar());
  CHECK(api_max_diff(g.run(LoadTransfer::scalar(TransferShape::Linear)), g.run(table)) <= 1e-12);
  // the double-support phases really carry the law: the front leg's share is λ_k R_k
  const double s = 0.37;
  const Eigen::Vector3d w = user.weights(s);
  CHECK(std::abs(w[0] - s * s * (3 - 2 * s)) <= 1e-15);
}

TEST_CASE("LoadTransfer: a table interpolates linearly between its samples (closed form) and is validated once",
          "[biped][transfer]") {
  Eigen::VectorXd s(3);
  s << 0, 0.25, 1;
  Eigen::MatrixXd v(3, 3);
  v << 0, 0.5, 1,  //
      0, 0.1, 1,   //
      0, 0.9, 1;
  const LoadTransfer t = LoadTransfer::table(s, v);
  const Eigen::Vector3d w = t.weights(0.625);  // halfway between 0.25 and 1
  CHECK(std::abs(w[0] - 0.75) <= 1e-15);
  CHECK(std::abs(w[1] - 0.55) <= 1e-15);
  CHECK(std::abs(w[2] - 0.95) <= 1e-15);
  CHECK((t.weights(-1) - Eigen::Vector3d::Zero()).norm() == 0);  // clamped to [0, 1]
  using walker::InvalidArgument;
  Eigen::VectorXd bad_s(4);
  bad_s << 0, 0.5, 0.5, 1;
  REQUIRE_THROWS_WITH(LoadTransfer::table(bad_s, Eigen::RowVector4d(0, 0.5, 0.6, 1)), Catch::Contains("argument 's'") &&
                                                                                    Catch::Contains("strictly increasing"));
  REQUIRE_THROWS_WITH(LoadTransfer::table(Eigen::Vector2d(0, 0.9), Eigen::RowVector2d(0, 1)), Catch::Contains("from 0 to 1"));
  REQUIRE_THROWS_WITH(LoadTransfer::table(Eigen::Vector2d(0, 1), Eigen::RowVector2d(0, 0.8)), Catch::Contains("Lambda(1) = E"));
  REQUIRE_THROWS_WITH(LoadTransfer::table(Eigen::Vector2d(0, 1), Eigen::RowVector2d(NAN, 1)), Catch::Contains("argument 'values'"));
  REQUIRE_THROWS_AS(LoadTransfer::function([](double x) { return Eigen::Vector3d::Constant(x + 0.1); }), InvalidArgument);
  REQUIRE_THROWS_WITH(LoadTransfer::function([](double x) { return Eigen::Vector3d::Constant(x + 0.1); }),
                      Catch::Contains("Lambda(0) = 0"));
  const LoadTransfer nan_inside = LoadTransfer::function(
      [](double x) { return Eigen::Vector3d::Constant(x == 0.5 ? NAN : x); }, true);
  REQUIRE_THROWS_AS(nan_inside.weights(0.5), walker::NumericalError);
}

TEST_CASE("euler rates (4.6): body rate and back round-trip to 1e-14, and dQ/dt = Q [omega_b]x by finite differences (invariant)",
          "[biped][body]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-3.0, 3.0), pitch(-1.3, 1.3), rate(-2.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    const EulerAngles a{ang(rng), pitch(rng), ang(rng)};
    const Eigen::Vector3d d(rate(rng), rate(rng), rate(rng));
    const Eigen::Vector3d w = body_rate_from_euler_rates(a, d[0], d[1], d[2]);
    CHECK((euler_rates_from_body_rate(a, w) - d).cwiseAbs().maxCoeff() <= 1e-14 * (1 + 1 / std::cos(a.theta)));
    const double h = 1e-6;
    const Eigen::Matrix3d Qp = rotation_from_euler(a.psi + h * d[0], a.theta + h * d[1], a.phi + h * d[2]);
    const Eigen::Matrix3d Qm = rotation_from_euler(a.psi - h * d[0], a.theta - h * d[1], a.phi - h * d[2]);
    const Eigen::Matrix3d Q = rotation_from_euler(a.psi, a.theta, a.phi);
    CHECK((Q.transpose() * (Qp - Qm) / (2 * h) - cross_matrix(w)).cwiseAbs().maxCoeff() <= 1e-8);
  }
  REQUIRE_THROWS_AS(euler_rates_from_body_rate({0.1, 1.5707963267948966, 0.2}, Eigen::Vector3d(1, 0, 0)),
                    walker::NumericalError);
  REQUIRE_THROWS_WITH(euler_rates_from_body_rate({0.1, 1.5707963267948966, 0.2}, Eigen::Vector3d(1, 0, 0)),
                      Catch::Contains("gimbal singularity"));
  REQUIRE_THROWS_WITH(body_rate_from_euler_rates({0.1, NAN, 0.2}, 0, 0, 0), Catch::Contains("argument 'angles'"));
}

TEST_CASE("simulate_balancer: outputs starting after t0 equal those of a run that also reports t0 (invariant)",
          "[biped][balancer]") {
  const ApiGait g;
  const FootprintTrack track = g.track(LoadTransfer::scalar(TransferShape::Smoothstep));
  const BalancerState init = BalancerState::from_euler(0.02, -0.03, 0.0, Eigen::Vector3d(0.1, 0, 0));
  const Eigen::VectorXd all = Eigen::VectorXd::LinSpaced(26, 0.0, 1.25);
  const BalancerMotion ref = simulate_balancer(g.body, g.path, track, init, all);
  const Eigen::VectorXd late = all.tail(10);  // first output 0.8 > t0 = 0, in the third step
  const BalancerMotion m = simulate_balancer(g.body, g.path, track, init, 0.0, late);
  REQUIRE(m.t.size() == 10);
  CHECK((m.q - ref.q.rightCols(10)).cwiseAbs().maxCoeff() <= 1e-9);
  CHECK((m.omega_body - ref.omega_body.rightCols(10)).cwiseAbs().maxCoeff() <= 1e-9);
  CHECK((m.foothold - ref.foothold.rightCols(10)).cwiseAbs().maxCoeff() == 0);
  REQUIRE_THROWS_WITH(simulate_balancer(g.body, g.path, track, init, 0.5, all), Catch::Contains("before the initial time"));
  REQUIRE_THROWS_WITH(simulate_balancer(g.body, g.path, track, init, -1.0, all), Catch::Contains("argument 't0'"));
}

TEST_CASE("reduced_rhs: given full momenta l0 + Delta l(tau) it equals the comfortable-gait form, and any l follows biped.md §9.2 (closed form)",
          "[biped][reduced]") {
  const ReducedParams p{0.7, 0.4, 1.3, 0.05, -0.02, 0.1};
  const Eigen::Vector3d y(0.2, -0.3, 0.4);
  for (double tau : {0.1, 1.3, 2.7, 3.9})
    CHECK((reduced_rhs_momentum(y, momentum(tau, p), p) - reduced_rhs(tau, y, p)).cwiseAbs().maxCoeff() == 0);
  const Eigen::Vector3d l(0.3, -0.8, 0.25);
  const Eigen::Vector3d r = reduced_rhs_momentum(y, l, p);
  const double th = y[0], ps = y[1];
  CHECK(std::abs(r[0] - p.n0 * (l[1] * std::cos(ps) + l[2] * std::sin(ps))) <= 1e-15);
  CHECK(std::abs(r[1] - (p.n1 * l[0] + p.n0 * (l[1] * std::sin(ps) - l[2] * std::cos(ps)) * std::tan(th))) <= 1e-15);
  REQUIRE_THROWS_WITH(reduced_rhs_momentum(y, Eigen::Vector3d(0, NAN, 0), p), Catch::Contains("argument 'momentum'"));
}

TEST_CASE("three_link_ik: a non-unit ankle direction is normalised (the same joints as the unit one), zero or non-finite raises",
          "[biped][legs]") {
  const Eigen::Vector3d hip(0, 0, 0.9), foot(0.1, 0.05, 0);
  const Eigen::Vector3d c(0.1, 0, 1);
  const ThreeLinkJoints unit = three_link_ik(hip, foot, 0.45, 0.4, 0.08, c.normalized());
  for (double scale : {0.3, 7.0, 1e200}) {
    const ThreeLinkJoints j = three_link_ik(hip, foot, 0.45, 0.4, 0.08, scale * c);
    CHECK((j.ankle - unit.ankle).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK((j.knee - unit.knee).cwiseAbs().maxCoeff() <= 1e-14);
    CHECK(std::abs(j.c_hat.norm() - 1) <= 1e-15);
  }
  REQUIRE_THROWS_WITH(three_link_ik(hip, foot, 0.45, 0.4, 0.08, Eigen::Vector3d::Zero()),
                      Catch::Contains("three_link_ik: argument 'ankle_direction'") && Catch::Contains("zero"));
  REQUIRE_THROWS_AS(three_link_ik(hip, foot, 0.45, 0.4, 0.08, Eigen::Vector3d(0, INFINITY, 1)), walker::InvalidArgument);
}
