// Tests of walker/biped/legs.hpp and walker/biped/feasibility.hpp (biped.md §5, §6): the 2- and
// 3-link leg inverse kinematics (link constraints (2.4), leg plane, knee side), the joint
// torques (2.3) and the closed forms of §6, the reachability boundary of §5 item 4, the
// friction cone (2.1) and push condition (2.2), and the argument checks.
#include "catch.hpp"

#include <walker/biped/feasibility.hpp>
#include <walker/biped/legs.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>

using namespace walker::biped;
using walker::InvalidArgument;

namespace {

// Names carry a legs_ prefix: this TU shares a unity group with the other biped tests.

Eigen::Vector3d legs_random_unit(std::mt19937& rng) {
  std::normal_distribution<double> N(0, 1);
  for (;;) {
    const Eigen::Vector3d v(N(rng), N(rng), N(rng));
    if (v.norm() > 1e-3) return v.normalized();
  }
}

Eigen::Vector3d legs_random_box(std::mt19937& rng, double r) {
  std::uniform_real_distribution<double> U(-r, r);
  return {U(rng), U(rng), U(rng)};
}

/// A random reachable 2-link leg well inside the workspace, with a reference direction at
/// least ~3 degrees off the hip-foot line.
struct LegsCase {
  Eigen::Vector3d hip, foot, f, R;
  double l0, l1;
};

LegsCase legs_random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> L(0.2, 1.5), S(0.001, 0.999);
  LegsCase c;
  c.hip = legs_random_box(rng, 1.0);
  c.l0 = L(rng);
  c.l1 = L(rng);
  const double lo = std::abs(c.l0 - c.l1), hi = c.l0 + c.l1;
  const Eigen::Vector3d u = legs_random_unit(rng);
  c.foot = c.hip + (lo + (hi - lo) * S(rng)) * u;
  do {
    c.f = legs_random_unit(rng) * L(rng);
  } while ((c.f.normalized() - c.f.normalized().dot(u) * u).norm() < 0.05);
  c.R = legs_random_box(rng, 1000.0);
  return c;
}

constexpr int kLegsCases = 300;

}  // namespace

TEST_CASE("legs: two-link IK satisfies the link constraints (2.4) to 1e-12 relative and a^2 + "
          "h^2 = l0^2 (biped.md §6.2)",
          "[biped][legs]") {
  std::mt19937 rng(20240501);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);
    for (KneeConfiguration k : {KneeConfiguration::Forward, KneeConfiguration::Backward}) {
      const TwoLinkJoints j = two_link_ik(c.hip, c.foot, c.l0, c.l1, k, c.f);
      CHECK(std::abs((j.knee - j.hip).norm() - c.l0) <= 1e-12 * c.l0);
      CHECK(std::abs((j.foot - j.knee).norm() - c.l1) <= 1e-12 * c.l1);
      CHECK(j.hip == c.hip);
      CHECK(j.foot == c.foot);
      CHECK(std::abs(j.D - (c.foot - c.hip).norm()) <= 1e-15 * j.D);
      CHECK(std::abs(j.a * j.a + j.h * j.h - c.l0 * c.l0) <= 1e-12 * c.l0 * c.l0);
      CHECK(std::abs(j.a - (c.l0 * c.l0 - c.l1 * c.l1 + j.D * j.D) / (2 * j.D)) <=
            1e-14 * (c.l0 + c.l1) * (c.l0 + c.l1) / j.D);
      CHECK(j.h > 0);
      CHECK(std::abs(j.e_hat.norm() - 1) <= 1e-15);
      CHECK(std::abs(j.b_hat.norm() - 1) <= 1e-15);
      CHECK(std::abs(j.e_hat.dot(j.b_hat)) <= 1e-15);
      CHECK((j.e_hat - (c.foot - c.hip) / j.D).norm() <= 1e-15);
    }
  }
}

TEST_CASE("legs: the knee lies in the leg plane spanned by e and the reference direction "
          "(biped.md §6.2)",
          "[biped][legs]") {
  std::mt19937 rng(11);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);
    const TwoLinkJoints j = two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Backward, c.f);
    const Eigen::Vector3d normal = j.e_hat.cross(c.f).normalized();
    CHECK(std::abs((j.knee - c.hip).dot(normal)) <= 1e-12 * c.l0);
    // b lies in the plane too, on the side of f
    CHECK(std::abs(j.b_hat.dot(normal)) <= 1e-14);
    CHECK(j.b_hat.dot(c.f) > 0);
  }
}

TEST_CASE("legs: sigma = +1 (Forward, human) puts the knee on the +b side and sigma = -1 "
          "(Backward, bird) on the -b side (biped.md §6.2)",
          "[biped][legs]") {
  std::mt19937 rng(12);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);
    const TwoLinkJoints F = two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Forward, c.f);
    const TwoLinkJoints B =
        two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Backward, c.f);
    CHECK(F.sigma == 1.0);
    CHECK(B.sigma == -1.0);
    CHECK(knee_sign(KneeConfiguration::Forward) == 1.0);
    CHECK(knee_sign(KneeConfiguration::Backward) == -1.0);
    CHECK(std::abs((F.knee - c.hip).dot(F.b_hat) - F.h) <= 1e-12 * c.l0);
    CHECK(std::abs((B.knee - c.hip).dot(B.b_hat) + B.h) <= 1e-12 * c.l0);
    // same a, h, e, b for both: the knees are mirror images in the hip-foot line
    CHECK(F.a == B.a);
    CHECK(F.h == B.h);
    CHECK(F.b_hat == B.b_hat);
    CHECK((F.knee + B.knee - 2 * (c.hip + F.a * F.e_hat)).norm() <= 1e-12 * c.l0);
    // Forward = towards the reference direction
    CHECK((F.knee - (c.hip + F.a * F.e_hat)).dot(c.f) > 0);
    CHECK((B.knee - (c.hip + B.a * B.e_hat)).dot(c.f) < 0);
  }
  // A standing human leg, default reference +x (course): the knee points forward (+x).
  const Eigen::Vector3d hip(0, 0, 0.9), foot(0.1, 0.05, 0);
  const TwoLinkJoints human = two_link_ik(hip, foot, 0.5, 0.5);
  const TwoLinkJoints bird = two_link_ik(hip, foot, 0.5, 0.5, KneeConfiguration::Backward);
  const Eigen::Vector3d mid = 0.5 * (hip + foot);
  CHECK(human.knee.x() > mid.x());
  CHECK(bird.knee.x() < mid.x());
}

TEST_CASE("legs: hip torque is identical for both knees and equals (r0 - r_nu) x R ((2.3), "
          "biped.md §6.1, §6.2)",
          "[biped][legs]") {
  std::mt19937 rng(13);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);
    const auto uF = joint_torques(
        two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Forward, c.f), c.R);
    const auto uB = joint_torques(
        two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Backward, c.f), c.R);
    CHECK(uF.col(0) == uB.col(0));
    const double tol = 1e-14 * (c.hip.norm() + c.foot.norm()) * c.R.norm();
    CHECK((uF.col(0) - (c.hip - c.foot).cross(c.R)).norm() <= tol);
    CHECK((joint_torque(c.hip, c.foot, c.R) - uF.col(0)).norm() <= tol);
    // the moment about the contact of the force R at the contact vanishes: u^i . R = 0
    for (int k = 0; k < 2; ++k) CHECK(std::abs(uF.col(k).dot(c.R)) <= 1e-9 * c.R.squaredNorm());
  }
}

TEST_CASE("legs: knee torque difference equals 2h b x R (closed form, biped.md §6.2)",
          "[biped][legs]") {
  std::mt19937 rng(14);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);
    const TwoLinkJoints F = two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Forward, c.f);
    const TwoLinkJoints B =
        two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Backward, c.f);
    const Eigen::Vector3d diff = joint_torques(F, c.R).col(1) - joint_torques(B, c.R).col(1);
    const Eigen::Vector3d closed = 2 * F.h * F.b_hat.cross(c.R);
    CHECK((diff - closed).norm() <= 1e-12 * (c.l0 + c.l1 + c.hip.norm()) * c.R.norm());
  }
}

TEST_CASE("legs: torque moment identity u^i - u^j = (r^i - r^j) x R for 2- and 3-link legs "
          "((2.3), biped.md §6.1)",
          "[biped][legs]") {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> L2(0.05, 0.3);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);
    const double tol = 1e-12 * (c.l0 + c.l1 + c.hip.norm()) * c.R.norm();
    const TwoLinkJoints j = two_link_ik(c.hip, c.foot, c.l0, c.l1, KneeConfiguration::Forward, c.f);
    const Eigen::Matrix<double, 3, 2> u = joint_torques(j, c.R);
    CHECK((u.col(0) - u.col(1) - (j.hip - j.knee).cross(c.R)).norm() <= tol);
    // 3 links: the same leg with the former foot as the ankle
    const double l2 = L2(rng);
    const Eigen::Vector3d ch = legs_random_unit(rng);
    const ThreeLinkJoints t =
        three_link_ik(c.hip, c.foot - l2 * ch, c.l0, c.l1, l2, ch, KneeConfiguration::Forward, c.f);
    const Eigen::Matrix3d w = joint_torques(t, c.R);
    const Eigen::Vector3d r[3] = {t.hip, t.knee, t.ankle};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        CHECK((w.col(a) - w.col(b) - (r[a] - r[b]).cross(c.R)).norm() <= tol);
    CHECK((w.col(2) - l2 * ch.cross(c.R)).norm() <= tol);  // u^2 = l2 c x R
  }
}

TEST_CASE("legs: three-link IK puts the ankle at foot + l2 c and keeps every link exact "
          "(biped.md §6.3)",
          "[biped][legs]") {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> L2(0.05, 0.3);
  for (int i = 0; i < kLegsCases; ++i) {
    const LegsCase c = legs_random_case(rng);  // c.foot serves as the ankle target
    const double l2 = L2(rng);
    const Eigen::Vector3d ch = legs_random_unit(rng);
    const Eigen::Vector3d contact = c.foot - l2 * ch;
    for (KneeConfiguration k : {KneeConfiguration::Forward, KneeConfiguration::Backward}) {
      const ThreeLinkJoints t = three_link_ik(c.hip, contact, c.l0, c.l1, l2, ch, k, c.f);
      CHECK(std::abs((t.ankle - t.foot).norm() - l2) <= 1e-12 * l2);
      CHECK(((t.ankle - t.foot) / l2 - ch).norm() <= 1e-12);
      CHECK(std::abs((t.knee - t.hip).norm() - c.l0) <= 1e-12 * c.l0);
      CHECK(std::abs((t.ankle - t.knee).norm() - c.l1) <= 1e-12 * c.l1);
      CHECK(t.foot == contact);
      CHECK(t.upper.foot == t.ankle);
      CHECK(t.upper.knee == t.knee);
      // the hip-ankle sub-chain is the 2-link IK from the hip to the ankle
      const TwoLinkJoints two = two_link_ik(c.hip, t.ankle, c.l0, c.l1, k, c.f);
      CHECK(two.knee == t.knee);
      CHECK(is_reachable(c.hip, contact, c.l0, c.l1, l2, ch));
      CHECK(reachability_margin(c.hip, contact, c.l0, c.l1, l2, ch) ==
            Approx(reachability_margin(c.hip, t.ankle, c.l0, c.l1)).margin(1e-14));
    }
  }
}

TEST_CASE("legs: the fully stretched and fully folded legs are reachable with h = 0 "
          "(biped.md §5 item 4 boundary)",
          "[biped][legs]") {
  const Eigen::Vector3d hip(0.25, -0.5, 1.0), ex = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  const double l0 = 0.5, l1 = 0.75;  // dyadic: D = l0 + l1 and |l0 - l1| are exact
  SECTION("stretched D = l0 + l1 exactly") {
    const Eigen::Vector3d foot = hip + 1.25 * down;
    REQUIRE(is_reachable(hip, foot, l0, l1));
    CHECK(reachability_margin(hip, foot, l0, l1) == 0.0);
    for (KneeConfiguration k : {KneeConfiguration::Forward, KneeConfiguration::Backward}) {
      const TwoLinkJoints j = two_link_ik(hip, foot, l0, l1, k);
      CHECK(j.h == 0.0);
      CHECK(j.a == l0);
      CHECK(j.knee == hip + l0 * down);
    }
  }
  SECTION("folded D = |l0 - l1| exactly, knee behind the hip") {
    const Eigen::Vector3d foot = hip + 0.25 * down;
    REQUIRE(is_reachable(hip, foot, l0, l1));
    CHECK(reachability_margin(hip, foot, l0, l1) == 0.0);
    const TwoLinkJoints j = two_link_ik(hip, foot, l0, l1);
    CHECK(j.h == 0.0);
    CHECK(j.a == -l0);
    CHECK(j.knee == hip - l0 * down);
    CHECK((j.foot - j.knee).norm() == l1);
  }
  SECTION("one ulp beyond the boundary is rounding: clamped onto it") {
    const Eigen::Vector3d foot = hip + std::nextafter(1.25, 2.0) * down;
    REQUIRE(is_reachable(hip, foot, l0, l1));
    CHECK(reachability_margin(hip, foot, l0, l1) < 0);
    CHECK(reachability_margin(hip, foot, l0, l1) > -1e-15);
    const TwoLinkJoints j = two_link_ik(hip, foot, l0, l1);
    CHECK(j.h == 0.0);
    CHECK(j.a == l0);
  }
  SECTION("beyond rounding: unreachable") {
    for (double D : {1.25 * (1 + 1e-12), 2.0, 0.25 * (1 - 1e-12), 0.1}) {
      const Eigen::Vector3d foot = hip + D * down;
      CHECK_FALSE(is_reachable(hip, foot, l0, l1));
      CHECK(reachability_margin(hip, foot, l0, l1) < 0);
      CHECK_THROWS_AS(two_link_ik(hip, foot, l0, l1), InvalidArgument);
    }
  }
  SECTION("random directions and lengths: foot = hip + (l0 + l1) u is reachable, h tiny") {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> L(0.2, 1.5);
    for (int i = 0; i < kLegsCases; ++i) {
      const double a0 = L(rng), a1 = L(rng);
      const Eigen::Vector3d h0 = legs_random_box(rng, 1.0), u = legs_random_unit(rng);
      const Eigen::Vector3d f = u.cross(legs_random_unit(rng));
      for (double D : {a0 + a1, std::abs(a0 - a1)}) {
        const Eigen::Vector3d ft = h0 + D * u;
        REQUIRE(is_reachable(h0, ft, a0, a1));
        const TwoLinkJoints j = two_link_ik(h0, ft, a0, a1, KneeConfiguration::Forward, f);
        // h ~ sqrt(rounding): dh/dD is infinite on the boundary (and ~1/D when folded)
        if (D > 0.1) CHECK(j.h <= 1e-7 * (a0 + a1));
        CHECK(std::abs((j.knee - j.hip).norm() - a0) <= 1e-12 * a0);
        CHECK(std::abs((j.foot - j.knee).norm() - a1) <= 1e-12 * a1);
      }
    }
  }
  // the parallel reference is irrelevant to the length check but still degenerate
  CHECK_THROWS_AS(two_link_ik(hip, hip + 1.25 * ex, l0, l1), InvalidArgument);
}

TEST_CASE("legs: reachability margin is min(D - |l0 - l1|, l0 + l1 - D) and is_reachable agrees "
          "with two_link_ik (biped.md §5 item 4)",
          "[biped][legs]") {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> L(0.2, 1.5), Dd(0.0, 3.5);
  int reachable = 0;
  for (int i = 0; i < kLegsCases; ++i) {
    const double l0 = L(rng), l1 = L(rng);
    const Eigen::Vector3d hip = legs_random_box(rng, 1.0);
    const Eigen::Vector3d u = legs_random_unit(rng);
    const double D = Dd(rng);
    const Eigen::Vector3d foot = hip + D * u;
    const double Dc = (foot - hip).norm();
    const double m = reachability_margin(hip, foot, l0, l1);
    CHECK(m == Approx(std::min(Dc - std::abs(l0 - l1), l0 + l1 - Dc)).margin(1e-15));
    const bool r = is_reachable(hip, foot, l0, l1);
    CHECK(r == (m >= 0));  // away from the boundary (random D)
    bool ik_ok = true;
    try {
      (void)two_link_ik(hip, foot, l0, l1, KneeConfiguration::Forward, u.cross(legs_random_unit(rng)));
    } catch (const InvalidArgument&) {
      ik_ok = false;
    }
    CHECK(ik_ok == r);
    reachable += r ? 1 : 0;
  }
  CHECK(reachable > 50);
  CHECK(reachable < kLegsCases - 50);
  // the foot at the hip is degenerate, even for l0 = l1 (margin 0)
  const Eigen::Vector3d p(0.1, 0.2, 0.3);
  CHECK_FALSE(is_reachable(p, p, 0.5, 0.5));
  CHECK(reachability_margin(p, p, 0.5, 0.5) == 0.0);
}

TEST_CASE("feasibility (2.1): friction margin closed forms - R along n gives K|R|, tangential R "
          "gives -|R_t|, inside the cone iff the angle to n is at most atan K",
          "[biped][feasibility]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> Kd(0.0, 2.0), Mag(0.1, 1000.0), Ang(0.0, 3.14159);
  for (int i = 0; i < kLegsCases; ++i) {
    const Eigen::Vector3d n = legs_random_unit(rng);
    const double K = Kd(rng), mag = Mag(rng);
    CHECK(friction_margin(mag * n, n, K) == Approx(K * mag).epsilon(1e-14).margin(1e-14 * mag));
    CHECK(normal_force(mag * n, n) == Approx(mag).epsilon(1e-14));
    Eigen::Vector3d t = n.cross(legs_random_unit(rng)).normalized();
    CHECK(friction_margin(mag * t, n, K) == Approx(-mag).epsilon(1e-14));
    CHECK(std::abs(normal_force(mag * t, n)) <= 1e-12 * mag);
    // general R at angle g from n: margin = |R| (K cos g - sin g), >= 0 iff g <= atan K
    const double g = Ang(rng);
    const Eigen::Vector3d R = mag * (std::cos(g) * n + std::sin(g) * t);
    const double m = friction_margin(R, n, K);
    CHECK(m == Approx(mag * (K * std::cos(g) - std::sin(g))).margin(1e-11 * mag));
    if (std::abs(g - std::atan(K)) > 1e-9) CHECK((m >= 0) == (g <= std::atan(K)));
    // invariance: only the tangential magnitude and the normal component matter
    const Eigen::AngleAxisd spin(Ang(rng), n);
    CHECK(friction_margin(spin * R, n, K) == Approx(m).margin(1e-11 * mag));
  }
  // K = 0: the frictionless surface admits only normal reactions
  CHECK(friction_margin(Eigen::Vector3d(0, 0, 5), Eigen::Vector3d::UnitZ(), 0.0) == 0.0);
  CHECK(friction_margin(Eigen::Vector3d(1e-3, 0, 5), Eigen::Vector3d::UnitZ(), 0.0) < 0);
}

TEST_CASE("feasibility §5: R = (0, 0, Mg) on horizontal ground gives friction margin K M g and "
          "push quantity 0 on a horizontal path",
          "[biped][feasibility]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> M(1.0, 100.0), Kd(0.1, 1.5), V(-2.0, 2.0);
  const double g = 9.81;
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < kLegsCases; ++i) {
    const double Mass = M(rng), K = Kd(rng);
    const Eigen::Vector3d R(0, 0, Mass * g);
    const Eigen::Vector3d r0 = legs_random_box(rng, 1.0) + Eigen::Vector3d(0, 0, 2.0);
    const Eigen::Vector3d rs(V(rng), V(rng), 0.0);
    Eigen::Vector3d v(V(rng), V(rng), 0.0);
    if (v.norm() < 1e-3) v = Eigen::Vector3d(1, 0, 0);
    CHECK(friction_margin(R, n, K) == K * (Mass * g));
    CHECK(normal_force(R, n) == Mass * g);
    CHECK(push_quantity(R, r0, rs, v) == 0.0);
    const ContactConditions cc = contact_conditions(R, n, K, r0, rs, v);
    CHECK(cc.lift_off_ok);
    CHECK(cc.friction_ok);
    CHECK(cc.push_ok);  // (2.2) with equality
    CHECK(cc.feasible());
    CHECK(cc.push == 0.0);
    CHECK(cc.friction_margin == K * (Mass * g));
  }
}

TEST_CASE("feasibility (2.2): push quantity closed form |R| (e.tau)^2 for a reaction along the "
          "leg, sign flip for a pulling leg, invariance under tau -> -tau and path speed",
          "[biped][feasibility]") {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> Mag(0.1, 1000.0), S(0.01, 10.0);
  for (int i = 0; i < kLegsCases; ++i) {
    const Eigen::Vector3d r0 = legs_random_box(rng, 1.0), rs = legs_random_box(rng, 1.0);
    const Eigen::Vector3d v = legs_random_box(rng, 2.0);
    const Eigen::Vector3d e = (r0 - rs).normalized(), tau = v.normalized();
    const double mag = Mag(rng);
    // a one-link leg (no hip torque) transmits R along e: the surface pushes, (2.2) >= 0
    const double p = push_quantity(mag * e, r0, rs, v);
    CHECK(p == Approx(mag * e.dot(tau) * e.dot(tau)).margin(1e-12 * mag));
    CHECK(p >= -1e-15 * mag);
    CHECK(push_quantity(-mag * e, r0, rs, v) == Approx(-p).margin(1e-12 * mag));
    // τ̂ enters twice: even in r0dot and independent of the speed
    const Eigen::Vector3d R = legs_random_box(rng, 1000.0);
    const double q = push_quantity(R, r0, rs, v);
    CHECK(push_quantity(R, r0, rs, -v) == Approx(q).margin(1e-12 * 1000));
    CHECK(push_quantity(R, r0, rs, S(rng) * v) == Approx(q).margin(1e-12 * 1000));
    CHECK(q == Approx(R.dot(tau) * e.dot(tau)).margin(1e-12 * 1000));
    // only the direction of the leg matters
    CHECK(push_quantity(R, rs + S(rng) * (r0 - rs), rs, v) == Approx(q).margin(1e-11 * 1000));
  }
}

TEST_CASE("feasibility: contact_conditions reports each condition and require_push = false drops "
          "(2.2) for suction cups and claws (biped.md §5 item 3)",
          "[biped][feasibility]") {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d r0(0, 0, 1), rs(0.2, 0, 0), v(1, 0, 0);
  // e_nu = (-0.2, 0, 1)/|.|, tau = +x: e.tau < 0, so a forward push R_x > 0 violates (2.2)
  const Eigen::Vector3d R(10, 0, 100);
  ContactConditions c = contact_conditions(R, n, 0.5, r0, rs, v);
  CHECK(c.normal_force == 100.0);
  CHECK(c.friction_margin == Approx(0.5 * 100 - 10).epsilon(1e-15));
  CHECK(c.push == Approx(10 * (-0.2 / std::sqrt(1.04))).epsilon(1e-14));
  CHECK(c.lift_off_ok);
  CHECK(c.friction_ok);
  CHECK_FALSE(c.push_ok);
  CHECK_FALSE(c.feasible());
  c = contact_conditions(R, n, 0.5, r0, rs, v, false);
  CHECK(c.push_ok);
  CHECK(c.feasible());
  CHECK(c.push < 0);  // still reported
  // friction and lift-off violations
  c = contact_conditions(Eigen::Vector3d(60, 0, 100), n, 0.5, r0, rs, v, false);
  CHECK_FALSE(c.friction_ok);
  CHECK(c.friction_margin == Approx(-10).epsilon(1e-14));
  c = contact_conditions(Eigen::Vector3d(0, 0, -1), n, 0.5, r0, rs, v, false);
  CHECK_FALSE(c.lift_off_ok);
  CHECK(c.normal_force == -1.0);
  c = contact_conditions(Eigen::Vector3d::Zero(), n, 0.5, r0, rs, v);
  CHECK_FALSE(c.lift_off_ok);  // n.R > 0 is strict
  CHECK(c.friction_ok);
  // standing still (r0dot = 0): (2.2) undefined; raises if required, NaN if dropped
  CHECK_THROWS_AS(contact_conditions(R, n, 0.5, r0, rs, Eigen::Vector3d::Zero()), InvalidArgument);
  c = contact_conditions(R, n, 0.5, r0, rs, Eigen::Vector3d::Zero(), false);
  CHECK(std::isnan(c.push));
  CHECK(c.push_ok);
  CHECK(c.feasible());
  c = contact_conditions(R, n, 0.5, r0, r0, v, false);
  CHECK(std::isnan(c.push));
}

TEST_CASE("legs: bad input raises walker::InvalidArgument naming the argument and the reason",
          "[biped][legs][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d hip(0, 0, 1), foot(0.1, 0, 0.2), bad(0, nan, 0);
  const Eigen::Vector3d c = Eigen::Vector3d::UnitZ();
  using K = KneeConfiguration;
  for (double l : {0.0, -0.5, nan, inf}) {
    REQUIRE_THROWS_AS(two_link_ik(hip, foot, l, 0.5), InvalidArgument);
    REQUIRE_THROWS_WITH(two_link_ik(hip, foot, l, 0.5),
                        Catch::Contains("two_link_ik: argument 'l0'") &&
                            Catch::Contains("finite and positive"));
    REQUIRE_THROWS_WITH(two_link_ik(hip, foot, 0.5, l), Catch::Contains("argument 'l1'"));
    REQUIRE_THROWS_WITH(three_link_ik(hip, foot, 0.5, 0.5, l, c),
                        Catch::Contains("three_link_ik: argument 'l2'"));
    REQUIRE_THROWS_WITH(is_reachable(hip, foot, l, 0.5), Catch::Contains("argument 'l0'"));
    REQUIRE_THROWS_WITH(reachability_margin(hip, foot, 0.5, l), Catch::Contains("argument 'l1'"));
  }
  REQUIRE_THROWS_WITH(two_link_ik(hip, foot, 1e308, 1e308), Catch::Contains("overflows"));
  REQUIRE_THROWS_AS(two_link_ik(bad, foot, 0.5, 0.5), InvalidArgument);
  REQUIRE_THROWS_WITH(two_link_ik(bad, foot, 0.5, 0.5),
                      Catch::Contains("argument 'hip'") && Catch::Contains("not finite"));
  REQUIRE_THROWS_WITH(two_link_ik(hip, bad, 0.5, 0.5), Catch::Contains("argument 'foot'"));
  REQUIRE_THROWS_WITH(three_link_ik(hip, bad, 0.5, 0.5, 0.1, c),
                      Catch::Contains("argument 'foot'"));
  REQUIRE_THROWS_WITH(is_reachable(hip, bad, 0.5, 0.5), Catch::Contains("argument 'foot'"));
  // unreachable: distance and interval in the message
  const Eigen::Vector3d far(0, 0, -2);  // D = 3
  REQUIRE_THROWS_AS(two_link_ik(hip, far, 0.5, 1.0), InvalidArgument);
  REQUIRE_THROWS_WITH(two_link_ik(hip, far, 0.5, 1.0),
                      Catch::Contains("two_link_ik: argument 'foot': is unreachable") &&
                          Catch::Contains("D = 3 ") && Catch::Contains("[0.5, 1.5]"));
  REQUIRE_THROWS_WITH(two_link_ik(hip, Eigen::Vector3d(0, 0, 0.9), 0.5, 1.0),
                      Catch::Contains("unreachable") && Catch::Contains("[0.5, 1.5]"));
  // foot at the hip: degenerate even for l0 = l1
  REQUIRE_THROWS_AS(two_link_ik(hip, hip, 0.5, 0.5), InvalidArgument);
  REQUIRE_THROWS_WITH(two_link_ik(hip, hip, 0.5, 0.5),
                      Catch::Contains("argument 'foot': coincides with 'hip'"));
  // reference direction: zero, non-finite, parallel to the hip-foot line (relative 1e-12)
  const Eigen::Vector3d e = (foot - hip).normalized();
  REQUIRE_THROWS_WITH(two_link_ik(hip, foot, 0.5, 0.5, K::Forward, Eigen::Vector3d::Zero()),
                      Catch::Contains("argument 'reference': has zero length"));
  REQUIRE_THROWS_WITH(two_link_ik(hip, foot, 0.5, 0.5, K::Forward, bad),
                      Catch::Contains("argument 'reference'"));
  for (double s : {1.0, -3.0, 1e-200, 1e200}) {
    REQUIRE_THROWS_AS(two_link_ik(hip, foot, 0.5, 0.5, K::Forward, s * e), InvalidArgument);
    REQUIRE_THROWS_WITH(two_link_ik(hip, foot, 0.5, 0.5, K::Backward, s * e),
                        Catch::Contains("argument 'reference': is parallel"));
  }
  // ... but 1e-9 off the line is a valid (if ill-conditioned) plane
  const Eigen::Vector3d off = e + 1e-9 * e.cross(Eigen::Vector3d::UnitY()).normalized();
  const TwoLinkJoints j = two_link_ik(hip, foot, 0.5, 0.5, K::Forward, off);
  CHECK(std::abs(j.b_hat.dot(j.e_hat)) <= 1e-15);
  CHECK(std::abs((j.knee - hip).norm() - 0.5) <= 1e-12);
  // the default reference +x is parallel to a horizontal leg along x
  REQUIRE_THROWS_WITH(two_link_ik(hip, hip + Eigen::Vector3d(0.7, 0, 0), 0.5, 0.5),
                      Catch::Contains("argument 'reference': is parallel to the hip-foot line"));
  // ankle direction: zero, non-finite (a non-unit one is normalised)
  for (const Eigen::Vector3d& cbad : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, inf, 0), bad}) {
    REQUIRE_THROWS_AS(three_link_ik(hip, foot, 0.5, 0.5, 0.1, cbad), InvalidArgument);
    REQUIRE_THROWS_WITH(three_link_ik(hip, foot, 0.5, 0.5, 0.1, cbad),
                        Catch::Contains("three_link_ik: argument 'ankle_direction'"));
    REQUIRE_THROWS_WITH(is_reachable(hip, foot, 0.5, 0.5, 0.1, cbad),
                        Catch::Contains("argument 'ankle_direction'"));
  }
  CHECK_NOTHROW(three_link_ik(hip, foot, 0.5, 0.5, 0.1, Eigen::Vector3d(0, 0, 1 + 1e-13)));
  CHECK_NOTHROW(three_link_ik(hip, foot, 0.5, 0.5, 0.1, Eigen::Vector3d(0, 0, 0.5)));
  // 3 links: the ankle out of reach or at the hip names the arguments that place it
  REQUIRE_THROWS_WITH(three_link_ik(hip, Eigen::Vector3d(0, 0, -3), 0.5, 0.5, 0.1, c),
                      Catch::Contains("three_link_ik: arguments 'foot', 'l2', 'ankle_direction'") &&
                          Catch::Contains("unreachable"));
  REQUIRE_THROWS_WITH(three_link_ik(hip, Eigen::Vector3d(0, 0, 0.9), 0.5, 0.5, 0.1, c),
                      Catch::Contains("coincides with 'hip'"));
  REQUIRE_THROWS_WITH(three_link_ik(hip, foot, 0.5, 0.5, 0.1, c, K::Forward, foot + 0.1 * c - hip),
                      Catch::Contains("argument 'reference': is parallel to the hip-ankle line"));
  // torques: non-finite reaction or joints
  const TwoLinkJoints ok = two_link_ik(hip, foot, 0.5, 0.5);
  REQUIRE_THROWS_AS(joint_torques(ok, bad), InvalidArgument);
  REQUIRE_THROWS_WITH(joint_torques(ok, bad), Catch::Contains("joint_torques: argument 'R'"));
  TwoLinkJoints broken = ok;
  broken.knee = bad;
  REQUIRE_THROWS_WITH(joint_torques(broken, c), Catch::Contains("argument 'leg.knee'"));
  const ThreeLinkJoints ok3 = three_link_ik(hip, foot, 0.5, 0.5, 0.1, c);
  REQUIRE_THROWS_WITH(joint_torques(ok3, bad), Catch::Contains("joint_torques: argument 'R'"));
  REQUIRE_THROWS_WITH(joint_torque(hip, bad, c), Catch::Contains("joint_torque: argument 'contact'"));
}

TEST_CASE("feasibility: bad input raises walker::InvalidArgument naming the argument and the "
          "reason",
          "[biped][feasibility][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d R(1, 2, 30), n = Eigen::Vector3d::UnitZ(), bad(nan, 0, 0);
  const Eigen::Vector3d r0(0, 0, 1), rs(0.1, 0, 0), v(1, 0, 0);
  // n: unit to 1e-12
  for (const Eigen::Vector3d& nb :
       {Eigen::Vector3d(0, 0, 1 + 1e-11), Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 0)}) {
    REQUIRE_THROWS_AS(normal_force(R, nb), InvalidArgument);
    REQUIRE_THROWS_WITH(normal_force(R, nb),
                        Catch::Contains("normal_force: argument 'n'") && Catch::Contains("unit"));
    REQUIRE_THROWS_WITH(friction_margin(R, nb, 0.5),
                        Catch::Contains("friction_margin: argument 'n'"));
    REQUIRE_THROWS_WITH(contact_conditions(R, nb, 0.5, r0, rs, v),
                        Catch::Contains("contact_conditions: argument 'n'"));
  }
  CHECK_NOTHROW(normal_force(R, Eigen::Vector3d(0, 0, 1 - 1e-13)));
  REQUIRE_THROWS_WITH(normal_force(R, bad), Catch::Contains("argument 'n'"));
  REQUIRE_THROWS_WITH(normal_force(bad, n), Catch::Contains("normal_force: argument 'R'"));
  REQUIRE_THROWS_WITH(friction_margin(bad, n, 0.5), Catch::Contains("argument 'R'"));
  // K >= 0 finite
  for (double K : {-0.1, nan, inf}) {
    REQUIRE_THROWS_AS(friction_margin(R, n, K), InvalidArgument);
    REQUIRE_THROWS_WITH(friction_margin(R, n, K), Catch::Contains("friction_margin: argument 'K'"));
    REQUIRE_THROWS_WITH(contact_conditions(R, n, K, r0, rs, v),
                        Catch::Contains("contact_conditions: argument 'K'"));
  }
  // (2.2): r0dot = 0, r0 = r_support, non-finite points
  REQUIRE_THROWS_AS(push_quantity(R, r0, rs, Eigen::Vector3d::Zero()), InvalidArgument);
  REQUIRE_THROWS_WITH(push_quantity(R, r0, rs, Eigen::Vector3d::Zero()),
                      Catch::Contains("push_quantity: argument 'r0dot': is zero"));
  REQUIRE_THROWS_AS(push_quantity(R, r0, r0, v), InvalidArgument);
  REQUIRE_THROWS_WITH(push_quantity(R, r0, r0, v),
                      Catch::Contains("push_quantity: argument 'r_support': coincides with 'r0'"));
  REQUIRE_THROWS_WITH(contact_conditions(R, n, 0.5, r0, r0, v),
                      Catch::Contains("contact_conditions: argument 'r_support'"));
  REQUIRE_THROWS_WITH(push_quantity(bad, r0, rs, v), Catch::Contains("argument 'R'"));
  REQUIRE_THROWS_WITH(push_quantity(R, bad, rs, v), Catch::Contains("argument 'r0'"));
  REQUIRE_THROWS_WITH(push_quantity(R, r0, bad, v), Catch::Contains("argument 'r_support'"));
  REQUIRE_THROWS_WITH(push_quantity(R, r0, rs, bad), Catch::Contains("argument 'r0dot'"));
  REQUIRE_THROWS_WITH(contact_conditions(R, n, 0.5, r0, rs, bad, false),
                      Catch::Contains("contact_conditions: argument 'r0dot'"));
  // tiny but nonzero inputs are fine (no underflow in the normalisation)
  CHECK(push_quantity(R, r0, r0 + Eigen::Vector3d(1e-300, 0, 0), 1e-300 * v) ==
        Approx(-R.x()).epsilon(1e-14));
}
