// walker/biped/gait_feasibility.hpp — a simulated gait's reactions checked against the contact
// conditions of biped.md §5 at every output time (no lift-off, the friction cone (2.1), the
// push condition (2.2), leg reachability), with the first time each is violated; and the legs'
// joint positions and joint torques (2.3) over the motion (§6).
#pragma once

#include <walker/biped/balancer_simulate.hpp>
#include <walker/biped/feasibility.hpp>
#include <walker/biped/footprint_track.hpp>
#include <walker/biped/legs.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <vector>

namespace walker::biped {

/// A leg's geometry: 2 links (l0, l1) or 3 links (l0, l1, l2 with the prescribed unit
/// direction ĉ from the contact point to the ankle), the knee configuration and the reference
/// direction f of the leg plane (§6).
struct LegGeometry {
  std::vector<double> lengths{0.5, 0.5};
  KneeConfiguration knee = KneeConfiguration::Forward;
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX();
  Eigen::Vector3d ankle_direction = Eigen::Vector3d::UnitZ();  ///< 3-link legs only

  void validate(const char* where) const {
    require(lengths.size() == 2 || lengths.size() == 3, arg_context(where, "leg.lengths"),
            "must have 2 or 3 links, got ", lengths.size());
  }
};

/// The ground at the contacts and what the legs may do.
struct FeasibilityOptions {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit surface normal n
  double friction = 0.6;                              ///< friction coefficient K
  bool require_push = true;                           ///< (2.2); false for suction cups / claws
  bool check_reach = false;                           ///< check leg reachability with `leg`
  LegGeometry leg{};
};

/// One condition over the motion: its worst margin and the first time it was violated.
struct ConditionReport {
  bool satisfied = true;
  double first_violation = std::numeric_limits<double>::quiet_NaN();  ///< NaN: never
  double worst_margin = std::numeric_limits<double>::infinity();
  double worst_time = std::numeric_limits<double>::quiet_NaN();

  void add(double margin, double t, bool ok) {
    if (std::isnan(margin)) return;
    if (margin < worst_margin) {
      worst_margin = margin;
      worst_time = t;
    }
    if (!ok && satisfied) {
      satisfied = false;
      first_violation = t;
    }
  }
};

/// Per output time and leg (row = leg) the contact quantities of §5, NaN where the leg swings,
/// and the verdict.
struct GaitFeasibility {
  Eigen::Matrix2Xd normal_force;     ///< n · R_j
  Eigen::Matrix2Xd friction_margin;  ///< K (R·n) − |R − n(R·n)| (2.1)
  Eigen::Matrix2Xd push;             ///< (R·τ̂)(e_ν·τ̂) (2.2); NaN also where ṙ0 = 0
  Eigen::Matrix2Xd reach_margin;     ///< min(D − |l0 − l1|, l0 + l1 − D) (check_reach)
  ConditionReport lift_off, friction, push_condition, reach;

  /// The paper's "feasible gait": every checked condition holds at every output time.
  bool feasible() const {
    return lift_off.satisfied && friction.satisfied && push_condition.satisfied && reach.satisfied;
  }
};

/// Check the §5 conditions on a simulated motion (the track it was simulated with).
template <class Lazy = void>
GaitFeasibility gait_feasibility(const walker::detail::lazy_t<BalancerMotion, Lazy>& m, const FootprintTrack& track,
                                 const FeasibilityOptions& o = {}) {
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  constexpr const char* where = "gait_feasibility";
  require(std::isfinite(o.friction) && o.friction >= 0, arg_context(where, "friction"),
          "must be finite and >= 0, got ", o.friction);
  if (o.check_reach) o.leg.validate(where);
  const Eigen::Index n = m.t.size();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  walker::detail::lazy_t<GaitFeasibility, Lazy> f;
  f.normal_force = walker::detail::lazy_t<Eigen::Matrix2Xd, Lazy>::Constant(2, n, nan);
  f.friction_margin = f.normal_force;
  f.push = f.normal_force;
  f.reach_margin = f.normal_force;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int leg = 0; leg < 2; ++leg) {
      const int k = m.foothold(leg, j);
      if (k < 0) continue;
      require(k < track.steps(), arg_context(where, "track"), "has no foothold ", k,
              " (not the track of this motion)");
      const Vector3 R = m.R_leg[leg].col(j), foot = track.footholds.col(k);
      const bool moving = m.v0.col(j).norm() > 0 && (m.r0.col(j) - foot).norm() > 0;
      const ContactConditions c = contact_conditions(R, o.normal, o.friction, m.r0.col(j), foot,
                                                     m.v0.col(j), o.require_push && moving);
      f.normal_force(leg, j) = c.normal_force;
      f.friction_margin(leg, j) = c.friction_margin;
      if (moving) f.push(leg, j) = c.push;
      f.lift_off.add(c.normal_force, m.t[j], c.lift_off_ok);
      f.friction.add(c.friction_margin, m.t[j], c.friction_ok);
      if (o.require_push && moving) f.push_condition.add(c.push, m.t[j], c.push_ok);
      if (o.check_reach) {
        const auto& l = o.leg.lengths;
        const double r = l.size() == 2
                             ? reachability_margin(m.r0.col(j), foot, l[0], l[1])
                             : reachability_margin(m.r0.col(j), foot, l[0], l[1], l[2], o.leg.ankle_direction);
        f.reach_margin(leg, j) = r;
        f.reach.add(r, m.t[j], r >= 0);
      }
    }
  }
  return f;
}

/// One leg's joints and joint torques over a motion (§6, (2.3)): column j ↔ motion.t(j).
/// Joint 0 is the hip at O; the loaded leg's foot is its foothold; a swinging leg (whose foot
/// trajectory the model does not prescribe) has NaN joints and zero torques (u_π = 0).
// NOLINTNEXTLINE(bugprone-reserved-identifier): clang-tidy 14 flags the index variable __i0 of the implicit copy of the array member torque[3]
struct LegMotion {
  Eigen::Matrix3Xd hip, knee, ankle, foot;  ///< ankle: 3-link legs only (NaN otherwise)
  Eigen::Matrix3Xd torque[3];               ///< u^0 (hip), u^1 (knee), u^2 (ankle, 3-link)
  Eigen::VectorXi loaded;                   ///< 1 where the leg is on the ground
};

template <class Lazy = void>
LegMotion leg_motion(const walker::detail::lazy_t<BalancerMotion, Lazy>& m, const FootprintTrack& track, int leg,
                     const LegGeometry& geometry) {
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  using Matrix3X = walker::detail::lazy_t<Eigen::Matrix3Xd, Lazy>;
  constexpr const char* where = "leg_motion";
  require(leg == 0 || leg == 1, arg_context(where, "leg"), "must be 0 or 1, got ", leg);
  geometry.validate(where);
  const Eigen::Index n = m.t.size();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  walker::detail::lazy_t<LegMotion, Lazy> out;
  out.hip = m.r0;
  out.knee = Matrix3X::Constant(3, n, nan);
  out.ankle = out.knee;
  out.foot = out.knee;
  for (auto& u : out.torque) u = Matrix3X::Zero(3, n);
  out.loaded = walker::detail::lazy_t<Eigen::VectorXi, Lazy>::Zero(n);
  const auto& l = geometry.lengths;
  for (Eigen::Index j = 0; j < n; ++j) {
    const int k = m.foothold(leg, j);
    if (k < 0) continue;
    require(k < track.steps(), arg_context(where, "track"), "has no foothold ", k);
    out.loaded[j] = 1;
    const Vector3 foot = track.footholds.col(k), R = m.R_leg[leg].col(j);
    out.foot.col(j) = foot;
    if (l.size() == 2) {
      const TwoLinkJoints J = two_link_ik(m.r0.col(j), foot, l[0], l[1], geometry.knee, geometry.reference);
      out.knee.col(j) = J.knee;
      const walker::detail::lazy_t<Eigen::Matrix<double, 3, 2>, Lazy> u = joint_torques(J, R);  // (2.3)
      out.torque[0].col(j) = u.col(0);
      out.torque[1].col(j) = u.col(1);
    } else {
      const ThreeLinkJoints J = three_link_ik(m.r0.col(j), foot, l[0], l[1], l[2], geometry.ankle_direction,
                                              geometry.knee, geometry.reference);
      out.knee.col(j) = J.knee;
      out.ankle.col(j) = J.ankle;
      const walker::detail::lazy_t<Eigen::Matrix3d, Lazy> u = joint_torques(J, R);  // (2.3)
      for (int i = 0; i < 3; ++i) out.torque[i].col(j) = u.col(i);
    }
  }
  return out;
}

WALKER_INSTANCE(biped_gait_feasibility,
                GaitFeasibility gait_feasibility<>(const BalancerMotion&, const FootprintTrack&,
                                                   const FeasibilityOptions&))
WALKER_INSTANCE(biped_gait_feasibility,
                LegMotion leg_motion<>(const BalancerMotion&, const FootprintTrack&, int,
                                       const LegGeometry&))

}  // namespace walker::biped
