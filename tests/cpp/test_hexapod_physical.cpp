// Tests of walker::hexapod physical_model.hpp: the section-5 hexapod (hexapod.md §6–§7).
#include "catch.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/fast_slow.hpp>
#include <walker/hexapod/physical_model.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace walker::hexapod;

namespace {

constexpr double kPiRad = 3.141592653589793238462643383279;

/// Joint positions of a leg in the body frame at joint angles θ (independent forward
/// kinematics: a chain of rotations, joint 1 about e_z through s, joints 2, 3 about n).
struct LegPoints {
  Eigen::Vector3d p1, p2, p3, f;
};

LegPoints forward(const PhysicalLeg& leg, const Eigen::Vector3d& th) {
  const Eigen::Vector3d eo(0, leg.side, 0), ez(0, 0, 1), n(leg.side, 0, 0);
  const Eigen::Vector3d d0 =
      std::cos(leg.l0_elevation) * eo + std::sin(leg.l0_elevation) * ez;
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(th[0], ez).toRotationMatrix();
  const Eigen::Matrix3d R2 = R1 * Eigen::AngleAxisd(th[1], n).toRotationMatrix();
  const Eigen::Matrix3d R3 = R2 * Eigen::AngleAxisd(th[2], n).toRotationMatrix();
  LegPoints p;
  p.p1 = leg.suspension;
  p.p2 = p.p1 + leg.l0 * (R1 * d0);
  p.p3 = p.p2 + leg.l1 * (R2 * d0);
  p.f = p.p3 + leg.l2 * (R3 * d0);
  return p;
}

/// One point mass of the discretised machine: which leg (-1 = body) and how it is located.
struct MassPoint {
  double m;
  int leg;     ///< -1: body point at `p`; else a point of leg `leg`
  int link;    ///< 0: at joint 1 (body-fixed), 1: rod l0 / joint 2, 2: rod l1 / joint 3, 3: rod l2
  double t;    ///< position along the link (0..1) for rods; for joint masses: link end
};

/// Position (body frame) of a discretised mass of leg `leg` at joint angles th.
Eigen::Vector3d leg_point(const PhysicalLeg& leg, const Eigen::Vector3d& th, int link,
                          double t) {
  const LegPoints p = forward(leg, th);
  switch (link) {
    case 0: return p.p1;
    case 1: return p.p1 + t * (p.p2 - p.p1);
    case 2: return p.p2 + t * (p.p3 - p.p2);
    default: return p.p3 + t * (p.f - p.p3);
  }
}

/// The machine as point masses: body as a cloud with the right mass, CoM and (diagonal)
/// central inertia; each rod as K segments of 2 Gauss–Legendre points (a rigid rod's |v|² is
/// quadratic along it, so this reproduces its translational and rotational energy exactly);
/// joint point masses M1 (at s_i), M2 (t = 1 of rod l0), M3 (t = 1 of rod l1).
struct Discretised {
  std::vector<MassPoint> pts;
  std::vector<Eigen::Vector3d> body_pos;  ///< for body points (leg == -1), parallel indices
};

Discretised discretise(const PhysicalHexapod& h, int K = 20) {
  Discretised d;
  auto add_body = [&d](double m, const Eigen::Vector3d& p) {
    d.pts.push_back({m, -1, 0, 0});
    d.body_pos.push_back(p);
  };
  const Eigen::Matrix3d& I = h.body.inertia;
  REQUIRE((I - Eigen::Matrix3d(I.diagonal().asDiagonal())).norm() == 0);
  const double w = h.body.mass / 12, tr = I.trace();
  add_body(h.body.mass / 2, h.body.com);
  for (int k = 0; k < 3; ++k) {
    const double S = tr / 2 - I(k, k);  // second moment along axis k
    REQUIRE(S >= 0);
    const double a = std::sqrt(S / (2 * w));
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[k] = a;
    add_body(w, h.body.com + e);
    add_body(w, h.body.com - e);
  }
  const double g = 0.5 / std::sqrt(3.0);
  for (std::size_t i = 0; i < h.legs.size(); ++i) {
    const PhysicalLeg& leg = h.legs[i];
    const int li = static_cast<int>(i);
    auto push = [&](double m, int link, double t) {
      d.pts.push_back({m, li, link, t});
      d.body_pos.push_back(Eigen::Vector3d::Zero());
    };
    push(leg.M1, 0, 0);
    push(leg.M2, 1, 1);
    push(leg.M3, 2, 1);
    const double rods[3] = {leg.m1, leg.m2, leg.m3};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < K; ++k)
        for (double s : {-g, g}) push(rods[r] / (2 * K), r + 1, (k + 0.5 + s) / K);
  }
  return d;
}

/// Kinetic energy of the nonlinear multibody model at the equilibrium (q = 0, θ = θ*) moving
/// with rates (q̇, θ̇) (θ̇ of leg i = thdot[i]; zero for swing legs): absolute positions
/// X = R(t) + Q(t) p(θ* + θ̇ t) at t = ±dt, central differences, Σ ½ m v².
double multibody_energy(const PhysicalHexapod& h, const Discretised& d,
                        const std::vector<Eigen::Vector3d>& theta0,
                        const Eigen::Matrix<double, 6, 1>& qdot,
                        const std::vector<Eigen::Vector3d>& thdot, double dt = 1e-5) {
  const Eigen::Vector3d Rdot = qdot.head<3>(), phidot = qdot.tail<3>();
  auto position = [&](std::size_t k, double t) -> Eigen::Vector3d {
    const MassPoint& mp = d.pts[k];
    Eigen::Vector3d p;
    if (mp.leg < 0) {
      p = d.body_pos[k];
    } else {
      const std::size_t i = static_cast<std::size_t>(mp.leg);
      p = leg_point(h.legs[i], theta0[i] + t * thdot[i], mp.link, mp.t);
    }
    const double ang = phidot.norm() * t;
    const Eigen::Matrix3d Q =
        ang == 0 ? Eigen::Matrix3d::Identity()
                 : Eigen::AngleAxisd(ang, phidot.normalized()).toRotationMatrix();
    return Rdot * t + Q * p;
  };
  double T = 0;
  for (std::size_t k = 0; k < d.pts.size(); ++k) {
    const Eigen::Vector3d v = (position(k, dt) - position(k, -dt)) / (2 * dt);
    T += 0.5 * d.pts[k].m * v.squaredNorm();
  }
  return T;
}

/// Random stance inside the workspace of the MSU leg: s in [|l1-l2| + m, l1+l2 - m],
/// in-plane angle chosen so that reach >= 0.3 l2.
void random_stance(std::mt19937& g, const PhysicalLeg& leg, double& reach, double& depth) {
  std::uniform_real_distribution<double> U(0, 1);
  const double lo = std::abs(leg.l1 - leg.l2), hi = leg.l1 + leg.l2, m = 0.1 * (hi - lo);
  for (;;) {
    const double s = lo + m + (hi - lo - 2 * m) * U(g);
    const double psi = -kPiRad / 2 + (0.5 + 0.5 * U(g)) * kPiRad / 2 * (U(g) < 0.5 ? -1 : 1);
    reach = leg.l0 + s * std::cos(psi);
    depth = -s * std::sin(psi);
    if (reach > 0.3 * leg.l2) return;
  }
}

Eigen::Matrix<double, 6, 1> random6(std::mt19937& g, double lin, double ang) {
  std::normal_distribution<double> N;
  Eigen::Matrix<double, 6, 1> v;
  for (int i = 0; i < 3; ++i) v[i] = lin * N(g);
  for (int i = 3; i < 6; ++i) v[i] = ang * N(g);
  return v;
}

Eigen::Vector3d random3(std::mt19937& g, double s) {
  std::normal_distribution<double> N;
  return Eigen::Vector3d(s * N(g), s * N(g), s * N(g));
}

bool contains(const std::string& s, const std::string& sub) {
  return s.find(sub) != std::string::npos;
}

}  // namespace

TEST_CASE("physical hexapod leg_stance: the foot is reproduced by forward kinematics with exact "
          "link lengths, for both knee branches",
          "[hexapod][physical]") {
  std::mt19937 g(61);
  for (double elev : {0.0, 0.3}) {
    MsuOptions o;
    o.l0_elevation = elev;
    const PhysicalHexapod h = msu_hexapod(o);
    for (int trial = 0; trial < 40; ++trial) {
      const PhysicalLeg& leg = h.legs[static_cast<std::size_t>(trial % 6)];
      double reach, depth;
      random_stance(g, leg, reach, depth);
      for (KneeBranch knee : {KneeBranch::Up, KneeBranch::Down}) {
        INFO("trial " << trial << ", elevation " << elev << ", reach " << reach << ", depth "
                      << depth << ", knee " << (knee == KneeBranch::Up ? "up" : "down"));
        const LegStance st = leg_stance(leg, reach, depth, knee);
        const LegPoints p = forward(leg, st.theta);
        const Eigen::Vector3d eo(0, leg.side, 0), ez(0, 0, 1);
        CHECK((st.foot - (leg.suspension + reach * eo - depth * ez)).norm() < 1e-15);
        CHECK((p.f - st.foot).norm() < 1e-14);
        CHECK((p.p2 - st.p2).norm() < 1e-15);
        CHECK((p.p3 - st.p3).norm() < 1e-14);
        CHECK(std::abs((st.p2 - st.p1).norm() - leg.l0) < 1e-15);
        CHECK(std::abs((st.p3 - st.p2).norm() - leg.l1) < 1e-15);
        CHECK(std::abs((st.foot - st.p3).norm() - leg.l2) < 1e-15);
        CHECK(st.theta[0] == 0);
        // Branch: the knee lies above (Up) / below (Down) the line joint 2 – foot
        // (e_o × e_z = n, so "p3 counter-clockwise from f" is a positive n-component).
        const Eigen::Vector3d n(leg.side, 0, 0);
        const double side_of_line = n.dot((st.foot - st.p2).cross(st.p3 - st.p2));
        CHECK((knee == KneeBranch::Up ? side_of_line > 0 : side_of_line < 0));
        CHECK(std::abs(st.d_axis - reach) == 0);
        CHECK(std::abs(st.d_out - (leg.l1 + leg.l2 - (st.foot - st.p2).norm())) < 1e-15);
        CHECK(std::abs(st.d_in - ((st.foot - st.p2).norm() - std::abs(leg.l1 - leg.l2))) <
              1e-15);
        CHECK((st.Jf * st.Jf_inv - Eigen::Matrix3d::Identity()).norm() < 1e-12);
      }
    }
  }
}

TEST_CASE("physical hexapod leg_stance: J_f against central finite differences of the forward "
          "kinematics",
          "[hexapod][physical]") {
  std::mt19937 g(62);
  for (double elev : {0.0, -0.2}) {
    MsuOptions o;
    o.l0_elevation = elev;
    const PhysicalHexapod h = msu_hexapod(o);
    for (int trial = 0; trial < 24; ++trial) {
      const PhysicalLeg& leg = h.legs[static_cast<std::size_t>(trial % 6)];
      double reach, depth;
      random_stance(g, leg, reach, depth);
      for (KneeBranch knee : {KneeBranch::Up, KneeBranch::Down}) {
        const LegStance st = leg_stance(leg, reach, depth, knee);
        Eigen::Matrix3d J;
        const double e = 1e-6;
        for (int j = 0; j < 3; ++j) {
          Eigen::Vector3d tp = st.theta, tm = st.theta;
          tp[j] += e;
          tm[j] -= e;
          J.col(j) = (forward(leg, tp).f - forward(leg, tm).f) / (2 * e);
        }
        INFO("trial " << trial << ", J_f =\n" << st.Jf << "\nFD =\n" << J);
        CHECK((J - st.Jf).norm() < 1e-8 * st.Jf.norm());
      }
    }
  }
}

TEST_CASE("physical hexapod build_model: the kinetic energy (1.2) equals a finite-difference "
          "kinetic energy of the discretised multibody model (hexapod.md §6.3)",
          "[hexapod][physical]") {
  std::mt19937 g(63);
  int checked = 0;
  double max_err = 0;
  for (KneeBranch knee : {KneeBranch::Up, KneeBranch::Down}) {
    for (double elev : {0.0, 0.25}) {
      MsuOptions o;
      o.knee = knee;
      o.l0_elevation = elev;
      const PhysicalHexapod h = msu_hexapod(o);
      const Discretised disc = discretise(h);
      for (int trial = 0; trial < 6; ++trial) {
        double reach, depth;
        random_stance(g, h.legs[0], reach, depth);
        const std::vector<int> stance = trial % 2 == 0 ? all_legs(h) : h.tripod;
        const BuiltModel bm = build_model(h, reach, depth, stance);
        std::vector<Eigen::Vector3d> theta0(h.legs.size()), thdot(h.legs.size(),
                                                                  Eigen::Vector3d::Zero());
        for (std::size_t i = 0; i < h.legs.size(); ++i) theta0[i] = bm.stances[i].theta;
        const Eigen::Matrix<double, 6, 1> qd = random6(g, 0.2, 0.8);
        // Model energy (1.2): ½q̇'Aq̇ + Σ(½ẋ'A0ẋ + ½ẏ'A_iẏ + ẏ'A_i*q̇), ẋ = J_f θ̇, ẏ = ẋ + L_i q̇.
        double T_mech = 0.5 * qd.dot(bm.model.A() * qd), T_rot_model = 0, T_rot = 0;
        for (std::size_t t = 0; t < stance.size(); ++t) {
          const std::size_t i = static_cast<std::size_t>(stance[t]);
          thdot[i] = random3(g, 1.0);
          const Leg& leg = bm.model.legs()[t];
          const Eigen::Vector3d xd = bm.stances[i].Jf * thdot[i];
          const Eigen::Vector3d yd = xd + bm.model.L(static_cast<Eigen::Index>(t)) * qd;
          T_mech += 0.5 * yd.dot(leg.A * yd) + yd.dot(leg.A_star * qd);
          T_rot_model += 0.5 * xd.dot(leg.A0 * xd);
          const PhysicalLeg& pl = h.legs[i];
          for (int j = 0; j < 3; ++j)
            T_rot += 0.5 * pl.rotor_inertia * std::pow(pl.gear[j] * thdot[i][j], 2);
        }
        const double T_mb = multibody_energy(h, disc, theta0, qd, thdot);
        INFO("knee " << (knee == KneeBranch::Up ? "up" : "down") << ", elevation " << elev
                     << ", reach " << reach << ", depth " << depth << ", legs "
                     << stance.size() << ": T_model = " << T_mech << ", T_multibody = " << T_mb
                     << ", rotor " << T_rot_model << " vs " << T_rot);
        CHECK(std::abs(T_mech - T_mb) < 1e-8 * T_mb);
        CHECK(std::abs(T_rot_model - T_rot) < 1e-12 * T_rot);
        CHECK(std::abs((T_mech + T_rot_model) - (T_mb + T_rot)) < 1e-8 * (T_mb + T_rot));
        max_err = std::max(max_err, std::abs(T_mech - T_mb) / T_mb);
        // Body motion with the feet fixed (ẏ = 0, θ̇_i = -J_f^{-1} L_i q̇): the multibody
        // energy without rotors is ½ q̇'A q̇.
        for (std::size_t t = 0; t < stance.size(); ++t) {
          const std::size_t i = static_cast<std::size_t>(stance[t]);
          thdot[i] = -bm.stances[i].Jf_inv * (bm.model.L(static_cast<Eigen::Index>(t)) * qd);
        }
        const double T_fixed = multibody_energy(h, disc, theta0, qd, thdot);
        const double T_A = 0.5 * qd.dot(bm.model.A() * qd);
        CHECK(std::abs(T_fixed - T_A) < 1e-8 * T_A);
        max_err = std::max(max_err, std::abs(T_fixed - T_A) / T_A);
        ++checked;
      }
    }
  }
  CHECK(checked == 24);
  std::cout << "kinetic energy (1.2) vs multibody: max relative difference " << max_err << "\n";
}

TEST_CASE("physical hexapod build_model: the foot-velocity identity y_dot = J_f theta_dot + L_i "
          "q_dot against the finite-difference absolute foot velocity (hexapod.md §6.3)",
          "[hexapod][physical]") {
  std::mt19937 g(64);
  for (KneeBranch knee : {KneeBranch::Up, KneeBranch::Down}) {
    MsuOptions o;
    o.knee = knee;
    const PhysicalHexapod h = msu_hexapod(o);
    for (int trial = 0; trial < 8; ++trial) {
      double reach, depth;
      random_stance(g, h.legs[0], reach, depth);
      const BuiltModel bm = build_model(h, reach, depth, all_legs(h));
      const Eigen::Matrix<double, 6, 1> qd = random6(g, 0.2, 0.8);
      const Eigen::Vector3d Rd = qd.head<3>(), wd = qd.tail<3>();
      for (std::size_t i = 0; i < h.legs.size(); ++i) {
        const Eigen::Vector3d thd = random3(g, 1.0);
        const double dt = 1e-5;
        auto X = [&](double t) -> Eigen::Vector3d {
          const Eigen::Matrix3d Q =
              Eigen::AngleAxisd(wd.norm() * t, wd.normalized()).toRotationMatrix();
          return Rd * t + Q * forward(h.legs[i], bm.stances[i].theta + t * thd).f;
        };
        const Eigen::Vector3d v_fd = (X(dt) - X(-dt)) / (2 * dt);
        const Eigen::Vector3d v =
            bm.stances[i].Jf * thd + bm.model.L(static_cast<Eigen::Index>(i)) * qd;
        INFO("leg " << i << ": " << v.transpose() << " vs FD " << v_fd.transpose());
        CHECK((v - v_fd).norm() < 1e-8 * v_fd.norm());
      }
    }
  }
}

TEST_CASE("physical hexapod MSU machine: A(0,0) is of the order of the paper's M ~ 10 kg and the "
          "six slow natural frequencies at k = 160 differ by less than a factor of two (paper §12)",
          "[hexapod][physical]") {
  const PhysicalHexapod h = msu_hexapod();
  const PhysicalLeg& leg = h.legs[0];
  // Mid-workspace: s = (|l1-l2| + l1+l2)/2, 60 degrees below the horizontal from joint 2.
  const double s = 0.5 * (std::abs(leg.l1 - leg.l2) + leg.l1 + leg.l2);
  const double reach = leg.l0 + s * std::cos(kPiRad / 3), depth = s * std::sin(kPiRad / 3);
  const BuiltModel bm = build_model(h, reach, depth, all_legs(h));
  const double A00 = bm.model.A()(0, 0);
  std::cout << "MSU six-leg stance (reach " << reach << ", depth " << depth
            << "): A(0,0) = " << A00 << " kg\n";
  CHECK(A00 > 3);
  CHECK(A00 < 30);
  CHECK(bm.d_axis == reach);
  const double k = 160;
  const SlowReduced sr = slow_reduced(bm.model, k);
  const std::vector<ModePair> slow = mode_pairs(sr.roots);
  std::cout << "slow reduced roots (2.10) at k = 160:";
  for (const ModePair& m : slow)
    std::cout << " " << m.root << " (" << m.natural_frequency_hz << " Hz, zeta "
              << m.damping_ratio << ")";
  std::cout << "\n";
  const CharacteristicRoots full = characteristic_roots(bm.model, k);
  std::cout << "full model: 12 slowest modes at k = 160:";
  for (std::size_t i = 0; i < std::min<std::size_t>(12, full.modes.size()); ++i)
    std::cout << " " << full.modes[i].natural_frequency_hz << " Hz";
  std::cout << "\n";
  CHECK(sr.Ps_positive_definite);
  // Six oscillatory slow modes (12 roots = 6 conjugate pairs), all stable, frequencies within
  // a factor of two. (The slowest full-model roots at τ = 0.6 s are the sensor relaxation roots
  // near -1/τ, §11.14, hence the reduced problem.)
  REQUIRE(slow.size() == 6);
  double fmin = std::numeric_limits<double>::infinity(), fmax = 0;
  for (const ModePair& m : slow) {
    CHECK(m.root.imag() > 0);
    CHECK(m.root.real() < 0);
    fmin = std::min(fmin, m.natural_frequency_hz);
    fmax = std::max(fmax, m.natural_frequency_hz);
  }
  std::cout << "slow frequencies " << fmin << " .. " << fmax << " Hz, ratio " << fmax / fmin
            << "\n";
  CHECK(fmax / fmin < 2);
  CHECK(fmin > 0.3);  // of the order of the paper's ~1 Hz
  CHECK(fmax < 5);
  // Tripod: A(0,0) also of the order of 10 kg (swing legs rigid with the body).
  const BuiltModel tri = build_model(h, reach, depth, h.tripod);
  std::cout << "tripod A(0,0) = " << tri.model.A()(0, 0) << " kg\n";
  CHECK(tri.model.A()(0, 0) > 3);
  CHECK(tri.model.A()(0, 0) < 30);
  CHECK(tri.model.num_legs() == 3);
  // Cost of one build (a 60 x 60 map builds 3600 models).
  const auto t0 = std::chrono::steady_clock::now();
  double acc = 0;
  for (int it = 0; it < 200; ++it)
    acc += build_model(h, reach + 1e-4 * it, depth, all_legs(h)).model.A()(0, 0);
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      200;
  std::cout << "build_model (six legs): " << us << " us per call (" << acc << ")\n";
}

namespace {
/// Runs f, expects exception E whose message contains every string of `parts`.
template <class E, class F>
void expect_error(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    FAIL("no exception thrown");
  } catch (const E& e) {
    const std::string msg = e.what();
    INFO("message: " << msg);
    for (const std::string& p : parts) CHECK(contains(msg, p));
  }
}
}  // namespace

TEST_CASE("physical hexapod stances: singular (reach -> 0, stretched and folded knee) and "
          "unreachable feet raise InvalidArgument naming the leg and the distance, det J_f ~ 0 "
          "raises NumericalError",
          "[hexapod][physical]") {
  const PhysicalHexapod h = msu_hexapod();
  const PhysicalLeg& leg = h.legs[2];
  const double l0 = leg.l0, l1 = leg.l1, l2 = leg.l2;
  const std::vector<int> six = all_legs(h);
  // Near-singular: distances inside (0, 1e-6 (l1 + l2)).
  expect_error<walker::InvalidArgument>([&] { build_model(h, 1e-9, 0.2, six); },
                                        {"leg 0", "near-singular", "d_axis = 1.0000000000000001e-09"});
  expect_error<walker::InvalidArgument>(
      [&] { leg_stance(leg, l0 + l1 + l2 - 1e-9, 0, KneeBranch::Up, {}, 2); },
      {"leg 2", "near-singular", "d_out = ", "stretched"});
  expect_error<walker::InvalidArgument>(
      [&] { leg_stance(leg, l0 + std::abs(l1 - l2) + 1e-9, 0, KneeBranch::Down, {}, 2); },
      {"leg 2", "near-singular", "d_in = ", "folded"});
  // Unreachable: outside the open workspace.
  expect_error<walker::InvalidArgument>([&] { build_model(h, -0.01, 0.2, six); },
                                        {"leg 0", "unreachable", "d_axis = -0.01"});
  expect_error<walker::InvalidArgument>([&] { build_model(h, l0 + l1 + l2 + 0.01, 0.0, six); },
                                        {"leg 0", "unreachable", "d_out = "});
  expect_error<walker::InvalidArgument>(
      [&] { leg_stance(leg, l0 + 0.5 * std::abs(l1 - l2), 0, KneeBranch::Up, {}, 4); },
      {"leg 4", "unreachable", "d_in = "});
  expect_error<walker::InvalidArgument>([&] { leg_stance(leg, NAN, 0.1, KneeBranch::Up); },
                                        {"must be finite", "reach = nan"});
  // With the distance check off, a foot 1e-15 m from the joint-1 axis: det J_f ~ 0.
  StanceOptions off;
  off.min_distance = 0;
  expect_error<walker::NumericalError>(
      [&] { leg_stance(leg, 1e-15, 0.2, KneeBranch::Up, off, 3); },
      {"leg 3", "numerically singular", "d_axis = 1.0000000000000001e-15"});
  // A stance close to but beyond the tolerance is accepted and reports its distances.
  const LegStance st = leg_stance(leg, l0 + l1 + l2 - 1e-4, 0, KneeBranch::Up);
  CHECK(std::abs(st.d_out - 1e-4) < 1e-15);
}

TEST_CASE("physical hexapod validation: bad plain data (negative mass, NaN, zero length, "
          "non-SPD inertia, bad side, bad tripod, bad stance set) raise InvalidArgument",
          "[hexapod][physical]") {
  const PhysicalHexapod good = msu_hexapod();
  CHECK_NOTHROW(validate(good));
  auto bad = [&](auto&& edit, std::initializer_list<std::string> parts) {
    PhysicalHexapod h = good;
    edit(h);
    expect_error<walker::InvalidArgument>([&] { validate(h); }, parts);
    expect_error<walker::InvalidArgument>([&] { build_model(h, 0.16, 0.15, all_legs(good)); },
                                          parts);
  };
  bad([](PhysicalHexapod& h) { h.body.mass = -1; }, {"body", "mass"});
  bad([](PhysicalHexapod& h) { h.legs[3].m2 = -0.1; }, {"leg 3", "m2"});
  bad([](PhysicalHexapod& h) { h.legs[1].M3 = NAN; }, {"leg 1", "M3"});
  bad([](PhysicalHexapod& h) { h.body.com[2] = NAN; }, {"body", "com"});
  bad([](PhysicalHexapod& h) { h.legs[5].l2 = 0; }, {"leg 5", "l2"});
  bad([](PhysicalHexapod& h) { h.legs[0].l1 = 0; }, {"leg 0", "l1"});
  bad([](PhysicalHexapod& h) { h.legs[0].l0 = -0.01; }, {"leg 0", "l0"});
  bad([](PhysicalHexapod& h) { h.body.inertia(2, 2) = -0.1; }, {"inertia", "positive definite"});
  bad([](PhysicalHexapod& h) { h.body.inertia(0, 1) = 0.01; }, {"inertia", "symmetric"});
  bad([](PhysicalHexapod& h) { h.legs[2].side = 0.5; }, {"leg 2", "side"});
  bad([](PhysicalHexapod& h) { h.legs[2].gear[1] = 0; }, {"leg 2", "gear"});
  bad([](PhysicalHexapod& h) { h.legs[4].rotor_inertia = 0; }, {"leg 4", "rotor_inertia"});
  bad([](PhysicalHexapod& h) { h.sensor.tau = 0; }, {"sensor", "tau"});
  bad([](PhysicalHexapod& h) { h.sensor.c_axial = NAN; }, {"sensor", "c_axial"});
  bad([](PhysicalHexapod& h) { h.length_unit = -1; }, {"length_unit"});
  bad([](PhysicalHexapod& h) { h.tripod = {0, 3, 3}; }, {"tripod", "twice"});
  bad([](PhysicalHexapod& h) { h.tripod = {0, 3, 6}; }, {"tripod", "out of range"});
  bad([](PhysicalHexapod& h) { h.legs.resize(2); }, {"at least 3 legs"});
  expect_error<walker::InvalidArgument>([&] { build_model(good, 0.16, 0.15, {0, 1}); },
                                        {"stance_legs", "at least 3"});
  expect_error<walker::InvalidArgument>([&] { build_model(good, 0.16, 0.15, {0, 1, 1}); },
                                        {"stance_legs", "twice"});
  expect_error<walker::InvalidArgument>([&] { build_model(good, 0.16, 0.15, {0, 1, 7}); },
                                        {"stance_legs", "out of range"});
  MsuOptions o;
  o.axial_ratio = 0;
  expect_error<walker::InvalidArgument>([&] { msu_hexapod(o); }, {"axial_ratio"});
}

TEST_CASE("physical hexapod build_model: drives and sensor matrices against their joint-space "
          "definitions (hexapod.md §6.4) and the assembly of A against its parts "
          "(hexapod.md §6.3)",
          "[hexapod][physical]") {
  for (SensorModel sm : {SensorModel::ShankDiagonal, SensorModel::JointCompliance}) {
    for (double ratio : {1.0, 0.25, 4.0}) {
      MsuOptions o;
      o.sensor = sm;
      o.axial_ratio = ratio;
      o.tau = 1e-3;
      const PhysicalHexapod h = msu_hexapod(o);
      CHECK(std::abs(h.sensor.c_axial * h.sensor.c_lateral - 25e8) < 1e-6 * 25e8);
      CHECK(std::abs(h.sensor.c_axial / h.sensor.c_lateral - ratio) < 1e-14);
      CHECK(std::abs(h.length_unit - (0.075 + 0.1 + 0.35)) < 1e-15);
      const BuiltModel bm = build_model(h, 0.2, 0.12, h.tripod);
      REQUIRE(bm.stance_legs == h.tripod);
      REQUIRE(bm.stances.size() == 6);
      for (std::size_t t = 0; t < 3; ++t) {
        const std::size_t i = static_cast<std::size_t>(bm.stance_legs[t]);
        const PhysicalLeg& pl = h.legs[i];
        const LegStance& st = bm.stances[i];
        const Leg& leg = bm.model.legs()[t];
        const Eigen::Matrix3d Jt = st.Jf.transpose();
        const Eigen::Vector3d n2 = pl.gear.cwiseProduct(pl.gear);
        auto joint = [&](const Eigen::Matrix3d& X) -> Eigen::Matrix3d { return Jt * X * st.Jf; };
        CHECK((joint(leg.G) - Eigen::Matrix3d((pl.gamma0 * pl.gear).asDiagonal())).norm() <
              1e-12 * pl.gamma0 * pl.gear.maxCoeff());
        CHECK((joint(leg.B0) - Eigen::Matrix3d((pl.b0 * n2).asDiagonal())).norm() <
              1e-12 * pl.b0 * n2.maxCoeff());
        CHECK((joint(leg.A0) - Eigen::Matrix3d((pl.rotor_inertia * n2).asDiagonal())).norm() <
              1e-12 * pl.rotor_inertia * n2.maxCoeff());
        CHECK((leg.B - o.tau * leg.C).norm() < 1e-14 * leg.B.norm());
        CHECK((leg.r - st.foot).norm() == 0);
        if (sm == SensorModel::ShankDiagonal) {
          const Eigen::Vector3d et = (st.foot - st.p3) / pl.l2;
          CHECK((leg.C * et - h.sensor.c_axial * et).norm() < 1e-10 * h.sensor.c_axial);
          const Eigen::Vector3d w = et.cross(Eigen::Vector3d(1, 0, 0)).normalized();
          CHECK((leg.C * w - h.sensor.c_lateral * w).norm() < 1e-10 * h.sensor.c_lateral);
        } else {
          CHECK((joint(leg.C) - 1e3 * Eigen::Matrix3d::Identity()).norm() < 1e-9);
        }
      }
      // A = A_body + Σ_all M1 L_s'L_s + Σ_swing M_leg[q,q] + Σ_stance A^(i).
      Eigen::Matrix<double, 6, 6> A = body_inertia(h.body);
      for (std::size_t i = 0; i < 6; ++i) {
        const PhysicalLeg& pl = h.legs[i];
        const auto Ls = SmallMotionModel::foot_L(pl.suspension);
        A += pl.M1 * Ls.transpose() * Ls;
        const bool stance =
            std::find(h.tripod.begin(), h.tripod.end(), static_cast<int>(i)) != h.tripod.end();
        if (stance)
          A += stance_leg_matrices(pl, bm.stances[i], h.sensor).A_leg;
        else
          A += leg_mass_matrix(pl, bm.stances[i]).topLeftCorner<6, 6>();
      }
      CHECK((A - bm.A).norm() < 1e-13 * A.norm());
      CHECK((bm.A - bm.model.A()).norm() == 0);
      CHECK(bm.A(0, 0) > h.body.mass);
      CHECK((bm.A - bm.A.transpose()).norm() == 0);
    }
  }
}
