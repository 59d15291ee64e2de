// The 3-D balancer (biped.md §3, §4, §7): the link to the reduced model (4.7), the momentum
// closed forms (4.3)–(4.5) and (3.1), the (4.4) growth law, identities of the weighted (1.4)
// over random inputs, an independent Newton–Euler check by finite differences, event-located
// switching, trajectories and bad input.
#include "catch.hpp"

#include <walker/biped/balancer_simulate.hpp>
#include <walker/biped/comfortable_gait.hpp>
#include <walker/biped/gait_feasibility.hpp>
#include <walker/biped/periodic_gait.hpp>
#include <walker/biped/periodic_motion.hpp>

#include <cmath>
#include <random>

using namespace walker::biped;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

/// Physical inputs giving n0, n1, K0 (M = 70 kg, g = 9.81, V = 1.2 m/s, T = 1.2 s).
struct LinkCase {
  double M = 70, g = 9.81, V = 1.2, T = 1.2, x0 = 0.0, z0 = 0.9;
  double A = 0, C = 0, y0 = 0;
  LinkCase(double n0, double n1, double K0) {
    const double P = M * g, T0 = T / 4;
    A = P * V * T0 * T0 * T0 / n0;
    C = A / K0;
    y0 = n1 * A / (P * T0 * T0);
  }
  double T0() const { return T / 4; }
  double P() const { return M * g; }
  Body body() const { return Body::symmetric(M, g, A, C); }
  FootprintTrack track(int steps, double Delta0 = std::numeric_limits<double>::quiet_NaN()) const {
    ComfortableGaitSpec s;
    s.V = V;
    s.T = T;
    s.y0 = y0;
    s.x0 = x0;
    s.steps = steps;
    s.Delta0 = Delta0;
    return comfortable_gait_track(s);
  }
  SuspensionTrajectory trajectory() const { return comfortable_line(x0, z0, V); }
  /// The general-model state of a reduced solution (biped.md §10, link to the 3-D model).
  BalancerState initial(double ly0, double psi0, double theta0, double phi0, double lx0 = 0) const {
    const Vector3d L0(P() * y0 * T0() * (lx0 - 1), P() * V * T0() * T0() * (ly0 + 1.0 / 3), 0);
    return BalancerState::from_momentum(body(), rotation_from_euler(psi0, theta0, phi0), L0);
  }
};

Matrix3d random_spd(std::mt19937& g, double scale) {
  std::normal_distribution<double> N;
  Matrix3d X;
  for (int i = 0; i < 9; ++i) X(i / 3, i % 3) = N(g);
  return scale * (X * X.transpose() + 0.5 * Matrix3d::Identity());
}

Vector3d random_vec(std::mt19937& g, double scale) {
  std::normal_distribution<double> N;
  return scale * Vector3d(N(g), N(g), N(g));
}

Matrix3d random_rotation(std::mt19937& g) {
  return Eigen::Quaterniond(Eigen::Vector4d(random_vec(g, 1).homogeneous())).normalized().toRotationMatrix();
}

}  // namespace

TEST_CASE("balancer: the 3-D model reproduces the Euler angles of the reduced model (4.7) over three periods (biped.md §10.6)",
          "[biped][balancer]") {
  for (const double theta0 : {0.0, 0.05}) {
    const LinkCase c(1, 1, 2);
    const PeriodicGait gait = find_periodic_gait(1, 1, 2, theta0);
    const int periods = 3;
    VectorXd taus = VectorXd::LinSpaced(4 * periods * 10 + 1, 0, 4.0 * periods);
    const BalancerMotion m = simulate_balancer(c.body(), c.trajectory(), c.track(2 * periods + 1),
                                               c.initial(gait.ly0(), gait.psi0, theta0, 0), taus * c.T0(),
                                               {walker::ode::Method::Adams, 1e-12, 1e-14});
    const ReducedTrajectory r = integrate_reduced(gait.params, theta0, gait.psi0, 0, taus);
    double err = 0;
    for (Eigen::Index j = 0; j < taus.size(); ++j) {
      err = std::max(err, std::abs(m.euler(1, j) - r.angles(j, 0)));  // θ
      err = std::max(err, std::abs(m.euler(0, j) - r.angles(j, 1)));  // ψ
      err = std::max(err, std::abs(m.euler(2, j) - r.angles(j, 2)));  // φ
    }
    CAPTURE(theta0, err);
    REQUIRE(err < 1e-9);
    REQUIRE(m.phases.size() == static_cast<std::size_t>(2 * periods));
  }
}

TEST_CASE("balancer: with rho = 0 L(t) follows (4.5) exactly and R = -P (closed forms, biped.md §5, §8)",
          "[biped][balancer]") {
  const LinkCase c(0.7, 1.3, 1.5);
  const double ly0 = -0.01;
  const VectorXd taus = VectorXd::LinSpaced(161, 0, 8.0);
  const BalancerMotion m = simulate_balancer(c.body(), c.trajectory(), c.track(5), c.initial(ly0, 0.1, -0.05, 0.3),
                                             taus * c.T0(), {walker::ode::Method::Adams, 1e-11, 1e-13});
  const double Lx_scale = c.P() * c.y0 * c.T0(), Ly_scale = c.P() * c.V * c.T0() * c.T0();
  double err = 0, errR = 0;
  for (Eigen::Index j = 0; j < taus.size(); ++j) {
    const DeltaL d = delta_l(taus[j]);
    err = std::max(err, std::abs(m.L(0, j) / Lx_scale - d.x));
    err = std::max(err, std::abs(m.L(1, j) / Ly_scale - (ly0 + d.y)));
    err = std::max(err, std::abs(m.L(2, j)) / Ly_scale);
    errR = std::max(errR, (m.R.col(j) - Vector3d(0, 0, c.P())).norm() / c.P());
    // the loaded leg carries everything, the swing leg nothing (1.3)
    const int loaded = m.foothold(0, j) >= 0 ? 0 : 1;
    REQUIRE(m.foothold(1 - loaded, j) == -1);
    REQUIRE((m.R_leg[loaded].col(j) - m.R.col(j)).norm() == 0.0);
    REQUIRE(m.R_leg[1 - loaded].col(j).norm() == 0.0);
  }
  CAPTURE(err, errR);
  REQUIRE(err < 1e-8);
  REQUIRE(errR < 1e-14);
}

TEST_CASE("balancer: (4.4) Delta0 = -VT/4 keeps |L| bounded over 50 periods, any other Delta0 grows L_y at the rate P (Delta0 + VT/4) (closed form)",
          "[biped][balancer]") {
  const LinkCase c(1, 1, 2);
  const int periods = 50;
  const VectorXd t = VectorXd::LinSpaced(periods * 8 + 1, 0, periods * c.T);
  const BalancerState x0 = c.initial(-0.0066, 0, 0, 0);
  const BalancerMotion feasible = simulate_balancer(c.body(), c.trajectory(), c.track(2 * periods + 1), x0, t,
                                                    {walker::ode::Method::Adams, 1e-9, 1e-11});
  double first = 0, all = 0;
  for (Eigen::Index j = 0; j < t.size(); ++j) {
    if (t[j] <= c.T) first = std::max(first, feasible.L.col(j).norm());
    all = std::max(all, feasible.L.col(j).norm());
  }
  CAPTURE(first, all);
  REQUIRE(all <= first * (1 + 1e-7));

  const double Delta0 = -c.V * c.T / 4 + 0.03;
  const BalancerMotion drift = simulate_balancer(c.body(), c.trajectory(), c.track(2 * periods + 1, Delta0), x0, t,
                                                 {walker::ode::Method::Adams, 1e-9, 1e-11});
  // L_y at the period starts: a straight line of slope P (Δ0 + VT/4) (4.3)
  VectorXd tp(periods + 1), Ly(periods + 1);
  for (int p = 0; p <= periods; ++p) {
    tp[p] = t[8 * p];
    Ly[p] = drift.L(1, 8 * p);
  }
  Eigen::MatrixXd X(periods + 1, 2);
  X.col(0).setOnes();
  X.col(1) = tp;
  const Eigen::Vector2d fit = X.colPivHouseholderQr().solve(Ly);
  const double slope = c.P() * (Delta0 + c.V * c.T / 4);
  CAPTURE(fit[1], slope);
  REQUIRE(std::abs(fit[1] - slope) <= 1e-7 * std::abs(slope));
  REQUIRE((X * fit - Ly).cwiseAbs().maxCoeff() <= 1e-7 * Ly.cwiseAbs().maxCoeff());
}

TEST_CASE("balancer: standing still spins up as L(0) + t (r0 - r_nu) x P for any inertia (closed form (3.1), biped.md §7)",
          "[biped][balancer]") {
  std::mt19937 g(5);
  for (int trial = 0; trial < 5; ++trial) {
    const Body body(50, 9.81, random_spd(g, 3.0));
    const Vector3d r0(0.1, -0.05, 1.0), foot = random_vec(g, 0.2) + Vector3d(0, 0, 0);
    FootprintTrack track(foot, Eigen::VectorXi::Zero(1), 0.0, VectorXd(0));
    const BalancerState x0{quaternion_from_rotation(random_rotation(g)), random_vec(g, 0.5)};
    const VectorXd t = VectorXd::LinSpaced(21, 0, 2.0);
    const BalancerMotion m = simulate_balancer(body, uniform_line(r0, Vector3d::Zero()), track, x0, t,
                                               {walker::ode::Method::Adams, 1e-11, 1e-13});
    const Vector3d L0 = m.L.col(0);
    double err = 0;
    for (Eigen::Index j = 0; j < t.size(); ++j)
      err = std::max(err, (m.L.col(j) - standing_still_momentum(body, r0, foot, L0, t[j])).norm() /
                              m.L.col(j).norm());
    CAPTURE(trial, err);
    REQUIRE(err < 1e-8);
    // the direction of L tends to the (horizontal) torque direction
    const Vector3d torque_dir = (r0 - foot).cross(body.gravity_force()).normalized();
    REQUIRE(m.L.col(t.size() - 1).normalized().dot(torque_dir) > m.L.col(0).normalized().dot(torque_dir));
  }
}

TEST_CASE("balancer_acceleration: the weighted (1.4) solves the moment equation (1.2) with R_j = W_j R, residual over random inputs (identity)",
          "[biped][balancer]") {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> U(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const Body body(10 + 50 * U(g), 9.81, random_spd(g, 2.0), random_vec(g, 0.1));
    const Matrix3d Q = random_rotation(g);
    const Vector3d wb = random_vec(g, 1.0);
    SuspensionState s{random_vec(g, 1.0), random_vec(g, 1.0), random_vec(g, 2.0)};
    ContactLoads loads;
    loads.count = trial % 2 == 0 ? 1 : 2;
    if (loads.count == 1) {
      loads.contact[0] = {random_vec(g, 0.5), Vector3d::Ones()};
    } else {
      const Vector3d lam(U(g), U(g), U(g));
      loads.contact[0] = {random_vec(g, 0.5), Vector3d::Ones() - lam};
      loads.contact[1] = {random_vec(g, 0.5), lam};
    }
    const BalancerAcceleration a = balancer_acceleration(body, Q, wb, s, loads, 0.0);
    const Matrix3d I = Q * body.inertia * Q.transpose();
    const Vector3d w = Q * wb, rho = Q * body.rho, P = body.gravity_force();
    // (1.1)
    const Vector3d R = -P + body.mass * (s.a + a.omega_dot.cross(rho) + w.cross(w.cross(rho)));
    // (1.2): I ω̇ + ω × I ω + M ρ × r̈0 = ρ × P − Σ (r0 − r_j) × R_j
    Vector3d rhs = rho.cross(P);
    Vector3d Rsum = Vector3d::Zero();
    for (int j = 0; j < loads.count; ++j) {
      rhs -= (s.r - loads.contact[j].point).cross(a.R_contact[j]);
      Rsum += a.R_contact[j];
    }
    const Vector3d lhs = I * a.omega_dot + w.cross(I * w) + body.mass * rho.cross(s.a);
    const double scale = body.mass * body.g + lhs.norm() + rhs.norm();
    CAPTURE(trial);
    REQUIRE((lhs - rhs).norm() <= 1e-12 * scale);
    REQUIRE((a.R - R).norm() <= 1e-12 * scale);
    REQUIRE((Rsum - a.R).norm() <= 1e-12 * scale);
    REQUIRE((a.omega_dot_body - Q.transpose() * a.omega_dot).norm() <= 1e-14 * (1 + a.omega_dot.norm()));
    if (loads.count == 2) {
      // a scalar weight is single support at r_λ = (1 − λ) r_π + λ r_ν (1.6)
      const double lam = U(g);
      loads.contact[0].weight.setConstant(1 - lam);
      loads.contact[1].weight.setConstant(lam);
      ContactLoads single;
      single.contact[0] = {(1 - lam) * loads.contact[0].point + lam * loads.contact[1].point, Vector3d::Ones()};
      const BalancerAcceleration a2 = balancer_acceleration(body, Q, wb, s, loads, 0.0);
      const BalancerAcceleration a1 = balancer_acceleration(body, Q, wb, s, single, 0.0);
      REQUIRE((a2.omega_dot - a1.omega_dot).norm() <= 1e-11 * (1 + a1.omega_dot.norm()));
    }
  }
}

TEST_CASE("balancer: rho != 0 on a bobbing line, R and the moment about the contact against finite differences of the simulated momenta (independent Newton-Euler)",
          "[biped][balancer]") {
  const Body body(60, 9.81, (Matrix3d() << 9, 0.3, -0.2, 0.3, 8, 0.1, -0.2, 0.1, 3).finished(), Vector3d(0.01, -0.02, 0.05));
  const SuspensionTrajectory traj = bobbing_line(Vector3d(0, 0, 0.95), Vector3d(1.0, 0, 0), Vector3d(0, 0, 0.02), 2 * M_PI / 0.6);
  ComfortableGaitSpec gs;
  gs.V = 1.0;
  gs.T = 1.2;
  gs.y0 = 0.1;
  gs.steps = 3;
  gs.double_support = 0.1;
  gs.transfer = LoadTransfer::diagonal(TransferShape::Linear, TransferShape::Smoothstep, TransferShape::Cosine);
  const FootprintTrack track = comfortable_gait_track(gs);
  const BalancerState x0 = BalancerState::from_euler(0.02, -0.03, 0.0, Vector3d(0.1, -0.2, 0.05));
  const double h = 1e-4;
  // sample points in single support (0.2), double support (0.65) and the next single (0.9)
  for (const double tc : {0.2, 0.65, 0.9}) {
    const VectorXd t = (VectorXd(5) << 0, tc - h, tc, tc + h, 1.1).finished();
    const BalancerMotion m = simulate_balancer(body, traj, track, x0, t, {walker::ode::Method::Adams, 1e-13, 1e-15});
    auto com_velocity = [&](int j) {  // ṙ_c = ṙ0 + ω × ρ
      return Vector3d(m.v0.col(j) + m.omega.col(j).cross(m.rotation(j) * body.rho));
    };
    const Vector3d R_fd = body.mass * (com_velocity(3) - com_velocity(1)) / (2 * h) - body.gravity_force();
    CAPTURE(tc, R_fd.transpose(), m.R.col(2).transpose());
    REQUIRE((R_fd - m.R.col(2)).norm() <= 1e-5 * m.R.col(2).norm());
    // the moment about N: d/dt [I_C ω + M r_c × ṙ_c] = r_c × P + Σ r_j × R_j
    auto H = [&](int j) {
      const Matrix3d Q = m.rotation(j);
      const Vector3d rho = Q * body.rho;
      const Matrix3d I_C = Q * body.inertia * Q.transpose() -
                           body.mass * (rho.squaredNorm() * Matrix3d::Identity() - rho * rho.transpose());
      const Vector3d rc = m.r0.col(j) + rho;
      return Vector3d(I_C * m.omega.col(j) + body.mass * rc.cross(com_velocity(j)));
    };
    const Vector3d dH = (H(3) - H(1)) / (2 * h);
    Vector3d moment = (m.r0.col(2) + m.rotation(2) * body.rho).cross(body.gravity_force());
    int loaded = 0;
    for (int leg = 0; leg < 2; ++leg)
      if (m.foothold(leg, 2) >= 0) {
        moment += track.footholds.col(m.foothold(leg, 2)).cross(m.R_leg[leg].col(2));
        ++loaded;
      }
    REQUIRE(loaded == (tc == 0.65 ? 2 : 1));
    CAPTURE(dH.transpose(), moment.transpose());
    REQUIRE((dH - moment).norm() <= 1e-5 * (moment.norm() + body.weight()));
  }
}

TEST_CASE("balancer: state-dependent switching at (r0 - r_k).u = d is located at the closed-form time (events)",
          "[biped][balancer]") {
  const Body body = Body::symmetric(70, 9.81, 10, 4);
  const double V = 1.1, d = 0.2;
  Eigen::Matrix3Xd feet(3, 4);
  feet << 0.1, 0.5, 0.95, 1.3, 0.1, -0.1, 0.1, -0.1, 0, 0, 0, 0;
  for (const double tds : {0.0, 0.08}) {
    FootprintTrack track(feet, (Eigen::VectorXi(4) << 0, 1, 0, 1).finished(), 0.0, VectorXd(0), tds, {},
                         DistanceSwitch{Vector3d::UnitX(), d});
    const VectorXd t = VectorXd::LinSpaced(41, 0, 1.6);
    const BalancerMotion m = simulate_balancer(body, comfortable_line(0, 0.9, V), track, BalancerState{}, t);
    std::vector<double> switches;
    for (const Phase& p : m.phases)
      if (!p.double_support() && p.front > 0) switches.push_back(p.t_begin - tds);
    REQUIRE(switches.size() == 3);
    for (int k = 0; k < 3; ++k) {
      const double exact = (feet(0, k) + d) / V;
      CAPTURE(tds, k, switches[k], exact);
      REQUIRE(std::abs(switches[k] - exact) < 1e-9);
    }
  }
}

TEST_CASE("spline_trajectory: reproduces a cubic polynomial and its derivatives exactly (closed form)", "[biped][trajectory]") {
  auto p = [](double t) { return Vector3d(1 + 2 * t - t * t + 0.5 * t * t * t, 0.3 * t * t, -t + 0.1 * t * t * t); };
  auto dp = [](double t) { return Vector3d(2 - 2 * t + 1.5 * t * t, 0.6 * t, -1 + 0.3 * t * t); };
  auto ddp = [](double t) { return Vector3d(-2 + 3 * t, 0.6, 0.6 * t); };
  const VectorXd times = (VectorXd(7) << 0, 0.3, 0.5, 1.1, 1.2, 1.7, 2.0).finished();
  Eigen::Matrix3Xd pts(3, times.size());
  for (Eigen::Index j = 0; j < times.size(); ++j) pts.col(j) = p(times[j]);
  const SuspensionTrajectory s = spline_trajectory(times, pts);
  for (double t = 0; t <= 2.0; t += 0.01) {
    const SuspensionState v = s(t);
    REQUIRE((v.r - p(t)).norm() < 1e-12);
    REQUIRE((v.v - dp(t)).norm() < 1e-11);
    REQUIRE((v.a - ddp(t)).norm() < 1e-9);
  }
  const SuspensionState b = bobbing_line(Vector3d(1, 2, 3), Vector3d(1, 0, 0), Vector3d(0, 0, 0.1), 3.0, 0.2)(0.7);
  REQUIRE((b.r - Vector3d(1.7, 2, 3 + 0.1 * std::sin(2.3))).norm() < 1e-15);
  REQUIRE(std::abs(b.a.z() + 0.9 * std::sin(2.3)) < 1e-15);
}

TEST_CASE("balancer: attitude conventions, Euler angles (4.6) and quaternion round trips (identities)", "[biped][body]") {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> U(-1.2, 1.2);
  for (int trial = 0; trial < 200; ++trial) {
    const double psi = 2 * U(g), theta = U(g), phi = 2 * U(g);
    const Matrix3d Q = rotation_from_euler(psi, theta, phi);
    // the corrected direction-cosine table (§2)
    REQUIRE(std::abs(Q(2, 1) - (std::sin(theta) * std::cos(psi) * std::sin(phi) + std::sin(psi) * std::cos(phi))) < 1e-15);
    REQUIRE(std::abs(Q(1, 2) + std::cos(theta) * std::sin(psi)) < 1e-15);
    const EulerAngles e = euler_from_rotation(Q);
    REQUIRE(std::abs(e.psi - psi) < 1e-12);
    REQUIRE(std::abs(e.theta - theta) < 1e-12);
    REQUIRE(std::abs(e.phi - phi) < 1e-12);
    REQUIRE((rotation_from_quaternion(quaternion_from_rotation(Q)) - Q).norm() < 1e-14);
    // (4.6) against a finite difference of Q: [ω_b]× = Qᵀ Q'
    const double dpsi = 0.3, dth = -0.7, dphi = 1.1, h = 1e-6;
    const Matrix3d Qd = (rotation_from_euler(psi + h * dpsi, theta + h * dth, phi + h * dphi) -
                         rotation_from_euler(psi - h * dpsi, theta - h * dth, phi - h * dphi)) / (2 * h);
    const Matrix3d W = Q.transpose() * Qd;
    const Vector3d wb = body_rate_from_euler_rates(e, dpsi, dth, dphi);
    REQUIRE((Vector3d(W(2, 1), W(0, 2), W(1, 0)) - wb).norm() < 1e-8);
  }
}

TEST_CASE("balancer: bad input raises (non-SPD inertia, track out of time order, near-singular omega' matrix, bad times)",
          "[biped][balancer][errors]") {
  using walker::InvalidArgument;
  using walker::NumericalError;
  REQUIRE_THROWS_AS(Body(1, 9.81, Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()), InvalidArgument);
  REQUIRE_THROWS_WITH(Body(1, 9.81, Vector3d(1, -1, 1).asDiagonal().toDenseMatrix()), Catch::Contains("positive definite"));
  REQUIRE_THROWS_WITH(Body(1, 9.81, (Matrix3d() << 1, 0.5, 0, 0, 1, 0, 0, 0, 1).finished()), Catch::Contains("not symmetric"));
  REQUIRE_THROWS_WITH(Body(-1, 9.81, Matrix3d::Identity()), Catch::Contains("mass"));
  REQUIRE_THROWS_WITH(Body(1, 9.81, Matrix3d::Identity(), Vector3d(0, NAN, 0)), Catch::Contains("rho"));
  Eigen::Matrix3Xd feet = Eigen::Matrix3Xd::Zero(3, 3);
  REQUIRE_THROWS_WITH(FootprintTrack(feet, (Eigen::VectorXi(3) << 0, 1, 0).finished(), 0.0, Eigen::Vector2d(0.5, 0.4)),
                      Catch::Contains("out of time order"));
  REQUIRE_THROWS_WITH(FootprintTrack(feet, (Eigen::VectorXi(3) << 0, 0, 1).finished(), 0.0, Eigen::Vector2d(0.5, 1.0)),
                      Catch::Contains("same leg"));
  REQUIRE_THROWS_WITH(FootprintTrack(feet, (Eigen::VectorXi(3) << 0, 1, 0).finished(), 0.0, Eigen::Vector2d(0.5, 1.0), 0.6),
                      Catch::Contains("double_support"));
  // I + M((d·ρ)E − ρ dᵀ) = diag(a − M r, a − M r, a) is singular for a = M r (d = e_z, ρ = −r e_z)
  const double a = 2.0, M = 10.0;
  const Body singular(M, 9.81, Vector3d(a, a, 1).asDiagonal().toDenseMatrix(), Vector3d(0, 0, -a / M));
  FootprintTrack one(Eigen::Vector3d::Zero(), Eigen::VectorXi::Zero(1), 0.0, VectorXd(0));
  REQUIRE_THROWS_AS(simulate_balancer(singular, uniform_line(Vector3d(0, 0, 1), Vector3d::Zero()), one,
                                      BalancerState{}, Eigen::Vector2d(0, 1)),
                    NumericalError);
  REQUIRE_THROWS_WITH(simulate_balancer(singular, uniform_line(Vector3d(0, 0, 1), Vector3d::Zero()), one,
                                        BalancerState{}, Eigen::Vector2d(0, 1)),
                      Catch::Contains("near singular"));
  const Body ok = Body::symmetric(1, 9.81, 1, 1);
  REQUIRE_THROWS_WITH(simulate_balancer(ok, uniform_line(Vector3d(0, 0, 1), Vector3d::Zero()), one, BalancerState{},
                                        Eigen::Vector2d(1, 0)),
                      Catch::Contains("non-decreasing"));
  REQUIRE_THROWS_WITH(simulate_balancer(ok, uniform_line(Vector3d(0, 0, 1), Vector3d::Zero()), one,
                                        BalancerState{Eigen::Vector4d(2, 0, 0, 0), Vector3d::Zero()}, Eigen::Vector2d(0, 1)),
                      Catch::Contains("unit quaternion"));
  REQUIRE_THROWS_WITH(spline_trajectory(Eigen::Vector2d(0, 0), Eigen::Matrix3Xd::Zero(3, 2)), Catch::Contains("strictly increasing"));
  const SuspensionTrajectory bad([](double) { return SuspensionState{Vector3d(NAN, 0, 0), Vector3d::Zero(), Vector3d::Zero()}; });
  REQUIRE_THROWS_AS(simulate_balancer(ok, bad, one, BalancerState{}, Eigen::Vector2d(0, 1)), NumericalError);
}

TEST_CASE("gait_feasibility: the comfortable gait with rho = 0 has friction margin K P and push 0 at every time and is feasible (closed form, biped.md §5)",
          "[biped][feasibility]") {
  const LinkCase c(1, 1, 2);
  const VectorXd t = VectorXd::LinSpaced(97, 0, 2 * c.T);
  const BalancerMotion m = simulate_balancer(c.body(), c.trajectory(), c.track(5), c.initial(-0.0066, 0, 0, 0), t);
  FeasibilityOptions o;
  o.friction = 0.4;
  const GaitFeasibility f = gait_feasibility(m, c.track(5), o);
  REQUIRE(f.feasible());
  for (Eigen::Index j = 0; j < t.size(); ++j)
    for (int leg = 0; leg < 2; ++leg) {
      if (m.foothold(leg, j) < 0) {
        REQUIRE(std::isnan(f.friction_margin(leg, j)));
        continue;
      }
      REQUIRE(std::abs(f.friction_margin(leg, j) - 0.4 * c.P()) <= 1e-12 * c.P());
      REQUIRE(std::abs(f.normal_force(leg, j) - c.P()) <= 1e-12 * c.P());
      REQUIRE(std::abs(f.push(leg, j)) <= 1e-12 * c.P());
    }
  // legs too short: reach is first lost at the first output where |r0 − r_ν| > l0 + l1
  o.check_reach = true;
  o.leg.lengths = {0.47, 0.47};
  const GaitFeasibility r = gait_feasibility(m, c.track(5), o);
  REQUIRE_FALSE(r.feasible());
  double first = NAN;
  const FootprintTrack tr = c.track(5);
  for (Eigen::Index j = 0; j < t.size() && std::isnan(first); ++j) {
    const int leg = m.foothold(0, j) >= 0 ? 0 : 1;
    if ((m.r0.col(j) - tr.footholds.col(m.foothold(leg, j))).norm() > 0.94) first = t[j];
  }
  REQUIRE(!std::isnan(first));
  REQUIRE(r.reach.first_violation == first);
  REQUIRE(r.lift_off.satisfied);
  REQUIRE(r.friction.satisfied);
}

TEST_CASE("leg_motion: over a rho != 0 gait the hip torque is (r0 - r_nu) x R_nu for both knees and the knee torques differ by 2h b x R (biped.md §6)",
          "[biped][legs]") {
  const Body body(60, 9.81, (Matrix3d() << 9, 0.3, -0.2, 0.3, 8, 0.1, -0.2, 0.1, 3).finished(), Vector3d(0.01, -0.02, 0.05));
  const SuspensionTrajectory traj = bobbing_line(Vector3d(0, 0, 0.85), Vector3d(1.0, 0, 0), Vector3d(0, 0, 0.02), 2 * M_PI / 0.6);
  ComfortableGaitSpec gs;
  gs.V = 1.0;
  gs.T = 1.2;
  gs.y0 = 0.1;
  gs.steps = 3;
  gs.double_support = 0.1;
  const FootprintTrack track = comfortable_gait_track(gs);
  const VectorXd t = VectorXd::LinSpaced(61, 0, 1.2);
  const BalancerMotion m = simulate_balancer(body, traj, track, BalancerState{}, t);
  LegGeometry fwd;
  fwd.lengths = {0.5, 0.48};
  LegGeometry back = fwd;
  back.knee = KneeConfiguration::Backward;
  int loaded = 0;
  for (int leg = 0; leg < 2; ++leg) {
    const LegMotion a = leg_motion(m, track, leg, fwd), b = leg_motion(m, track, leg, back);
    for (Eigen::Index j = 0; j < t.size(); ++j) {
      if (!a.loaded[j]) {
        REQUIRE(a.torque[0].col(j).norm() == 0.0);
        continue;
      }
      ++loaded;
      const Vector3d R = m.R_leg[leg].col(j), foot = a.foot.col(j);
      REQUIRE((a.torque[0].col(j) - (m.r0.col(j) - foot).cross(R)).norm() <= 1e-12 * R.norm());
      REQUIRE((a.torque[0].col(j) - b.torque[0].col(j)).norm() == 0.0);
      const TwoLinkJoints J = two_link_ik(m.r0.col(j), foot, 0.5, 0.48);
      REQUIRE((a.torque[1].col(j) - b.torque[1].col(j) - 2 * J.h * J.b_hat.cross(R)).norm() <= 1e-11 * R.norm());
      REQUIRE(std::abs((a.knee.col(j) - a.hip.col(j)).norm() - 0.5) < 1e-12);
    }
  }
  REQUIRE(loaded > static_cast<int>(t.size()));  // double support loads both legs
}

TEST_CASE("find_periodic_motion: the 3-D periodic gait of the comfortable gait has the natural l_y0 of the reduced model and closes over a full period (biped.md §10.6)",
          "[biped][periodic]") {
  const LinkCase c(1, 1, 2);
  const PeriodicGait reduced = find_periodic_gait(1, 1, 2);
  const FootprintTrack track = c.track(4);
  // start from the first approximation: l_y0 = -(2/315) n1^2, psi0 = theta0 = 0 (4.10)
  const BalancerState guess = c.initial(-2.0 / 315, 0.0, 0.0, 0.0);
  const PeriodicMotion p = find_periodic_motion(c.body(), c.trajectory(), track, 0.0, c.T, guess);
  CAPTURE(p.iterations, p.residual, p.rank);
  REQUIRE(p.residual < 1e-10);
  const Matrix3d Q0 = rotation_from_quaternion(p.initial.q);
  const Vector3d L0 = Q0 * (c.body().inertia * p.initial.omega_body);
  const double ly0 = L0.y() / (c.P() * c.V * c.T0() * c.T0()) - 1.0 / 3;
  const double lx0 = L0.x() / (c.P() * c.y0 * c.T0()) + 1.0;
  CAPTURE(ly0, reduced.ly0(), lx0);
  REQUIRE(std::abs(ly0 - reduced.ly0()) < 1e-8);
  REQUIRE(std::abs(lx0) < 1e-8);
  REQUIRE(p.rank < 6);  // the natural gaits form a family (biped.md §10.5)
  // a full period returns to the start
  const BalancerMotion m = simulate_balancer(c.body(), c.trajectory(), track, p.initial, Eigen::Vector2d(0, c.T),
                                             {walker::ode::Method::Adams, 1e-12, 1e-14});
  const Eigen::AngleAxisd back(Q0.transpose() * m.rotation(1));
  REQUIRE(back.angle() < 1e-8);
  REQUIRE((m.omega_body.col(1) - p.initial.omega_body).norm() < 1e-8 * p.initial.omega_body.norm());
}

TEST_CASE("find_periodic_motion: a Newton solve that does not converge is reported with its residual (bad input)",
          "[biped][periodic][errors]") {
  const LinkCase c(1, 1, 2);
  PeriodicMotionOptions o;
  o.max_iterations = 1;
  o.tolerance = 1e-15;
  const BalancerState far = c.initial(0.2, 0.4, 0.3, 0.0);
  REQUIRE_THROWS_AS(find_periodic_motion(c.body(), c.trajectory(), c.track(4), 0.0, c.T, far, o), walker::SolverError);
  REQUIRE_THROWS_WITH(find_periodic_motion(c.body(), c.trajectory(), c.track(4), 0.0, c.T, far, o),
                      Catch::Contains("did not converge: residual"));
  REQUIRE_THROWS_WITH(find_periodic_motion(c.body(), c.trajectory(), c.track(4), 0.0, -1.0, far, o),
                      Catch::Contains("period"));
}
