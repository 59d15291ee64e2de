// walker/biped/legs.hpp — leg inverse kinematics and joint torques of biped.md §6: the
// 2-link leg (hip, knee, contact; thigh l0, shank l1) in the plane spanned by the hip–foot line
// and a reference direction f, knee forward (σ = +1, "human") or backward (σ = −1, "bird"); the
// 3-link leg with the ankle fixed by the unit direction ĉ from the contact to the ankle; the
// joint torques (2.3) u^i = (r^i − r_ν) × R_ν; the kinematic reachability of §5 item 4.
//
// Numerics: the knee offset h is 2·area/D of the triangle (l0, l1, D), the area by Kahan's
// stable Heron formula on exactly (power-of-two) rescaled sides, so that a fully stretched or
// fully folded leg gives h = 0 exactly and h is accurate near the boundary, where the textbook
// h = √(l0² − a²) loses half the digits. A distance D outside [|l0 − l1|, l0 + l1] by no more
// than rounding (8 ε (l0 + l1 + |hip|∞ + |foot|∞)) counts as reachable and is clamped onto the
// boundary (h = 0, |a| ≤ l0).
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace walker::biped {

/// Knee configuration of a 2-link leg (the sign σ of §6).
enum class KneeConfiguration {
  Forward,   ///< σ = +1, the knee on the +b̂ side (towards the reference direction): "human"
  Backward,  ///< σ = −1, the knee on the −b̂ side: "bird"
};

/// σ of §6: +1 for Forward, −1 for Backward.
inline double knee_sign(KneeConfiguration knee) {
  return knee == KneeConfiguration::Forward ? 1.0 : -1.0;
}

/// Joint positions of a 2-link leg and the quantities of §6 that produced them:
/// knee = hip + a ê + σ h b̂.
struct TwoLinkJoints {
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();    ///< joint 0, r^0 = r_0
  Eigen::Vector3d knee = Eigen::Vector3d::Zero();   ///< joint 1, r^1
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();   ///< contact point (end of link 1)
  double D = 0;                                     ///< |foot − hip|
  double a = 0;                                     ///< (l0² − l1² + D²)/(2D), along ê from the hip
  double h = 0;                                     ///< √(l0² − a²) ≥ 0, along σ b̂
  double sigma = 1;                                 ///< +1 Forward, −1 Backward
  Eigen::Vector3d e_hat = Eigen::Vector3d::UnitZ();  ///< (foot − hip)/D
  Eigen::Vector3d b_hat = Eigen::Vector3d::UnitX();  ///< unit f − (f·ê)ê, ⟂ ê
};

/// Joint positions of a 3-link leg (hip, knee, ankle, contact; links l0, l1, l2).
struct ThreeLinkJoints {
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();    ///< joint 0
  Eigen::Vector3d knee = Eigen::Vector3d::Zero();   ///< joint 1
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();  ///< joint 2, r^2 = r_ν + l2 ĉ
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();   ///< contact point (end of link 2)
  Eigen::Vector3d c_hat = Eigen::Vector3d::UnitZ();  ///< unit direction contact → ankle
  TwoLinkJoints upper;  ///< the 2-link solution hip → ankle (upper.foot == ankle): a, h, ê, b̂
};

namespace detail {
using walker::detail::lazy_t;  // walker/instance.hpp
/// Eigen::Vector3d, spelled through Lazy: the bodies below are analysed on use.
template <class Lazy>
using Vector3 = lazy_t<Eigen::Vector3d, Lazy>;

inline void legs_require_length(const char* where, const char* name, double l) {
  require(std::isfinite(l) && l > 0, arg_context(where, name), "must be finite and positive, got ",
          l);
}

inline void legs_require_lengths(const char* where, double l0, double l1) {
  legs_require_length(where, "l0", l0);
  legs_require_length(where, "l1", l1);
  require(std::isfinite(l0 + l1), arg_context(where, "l1"), "l0 + l1 overflows (l0 = ", l0,
          ", l1 = ", l1, ")");
}

/// Rounding allowance of the reachability test on D = |target − hip|.
template <class Lazy = void>
double legs_reach_tolerance(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& target,
                            double l0, double l1) {
  return 8 * std::numeric_limits<double>::epsilon() *
         (l0 + l1 + hip.cwiseAbs().maxCoeff() + target.cwiseAbs().maxCoeff());
}

/// |l0 − l1| ≤ D ≤ l0 + l1 up to the rounding allowance tol, and D > 0 (§5 item 4).
inline bool legs_in_reach(double D, double l0, double l1, double tol) {
  return D > 0 && D >= std::abs(l0 - l1) - tol && D <= l0 + l1 + tol;
}

/// |v| without overflow of the squares (+inf only if |v| itself overflows).
template <class Lazy = void>
double legs_norm(const detail::Vector3<Lazy>& v) {
  const double m = v.cwiseAbs().maxCoeff();
  if (!(m > 0) || !std::isfinite(m)) return m;
  return m * (v / m).norm();
}

/// v/|v| without overflow; the zero vector for v = 0.
template <class Lazy = void>
Eigen::Vector3d legs_unit(const detail::Vector3<Lazy>& v) {
  const double m = v.cwiseAbs().maxCoeff();
  if (m == 0) return detail::Vector3<Lazy>::Zero();
  return (v / m).normalized();
}

/// ĉ = c/|c|: any finite non-zero direction, normalised (without overflow).
template <class Lazy = void>
Eigen::Vector3d legs_ankle_direction(const char* where, const detail::Vector3<Lazy>& c) {
  require_finite(c, where, "ankle_direction");
  require(c.cwiseAbs().maxCoeff() > 0, arg_context(where, "ankle_direction"),
          "is the zero vector (a direction is needed)");
  return legs_unit<Lazy>(c);
}

/// Triangle with sides l0, l1, D (D > 0, within reach up to rounding): returns (a, h) of §6,
/// a clamped to [−l0, l0], h = 2·area/D ≥ 0 by Kahan's Heron formula.
inline std::pair<double, double> legs_triangle(double l0, double l1, double D) {
  // Exact rescaling by a power of two: sides of order 1, no overflow in the products.
  const int k = std::ilogb(std::max({l0, l1, D}));
  const double x = std::scalbn(l0, -k), y = std::scalbn(l1, -k), z = std::scalbn(D, -k);
  if (z == 0) return {0.5 * D, l0};  // D below the rounding of l0, l1 (≈ l0 = l1): a ≈ 0, h ≈ l0
  const double a = std::clamp(0.5 * ((x - y) * (x + y) / z + z), -x, x);  // (§6) a
  double p = x, q = y, r = z;  // sorted p ≥ q ≥ r
  if (p < q) std::swap(p, q);
  if (q < r) std::swap(q, r);
  if (p < q) std::swap(p, q);
  const double f2 = r - (p - q);  // the only factor that can be negative (outside the reach)
  const double area16 =
      f2 <= 0 ? 0.0 : (p + (q + r)) * f2 * (r + (p - q)) * (p + (q - r));  // 16 area²
  const double h = std::sqrt(area16) / (2 * z);
  return {std::scalbn(a, k), std::scalbn(h, k)};
}

/// The 2-link IK of §6 on validated input. target_ctx names the target argument(s) in errors,
/// target_name the target point ("foot", or "ankle" for the 3-link leg).
template <class Lazy = void>
TwoLinkJoints legs_two_link(const char* where, const std::string& target_ctx,
                            const char* target_name, const detail::Vector3<Lazy>& hip,
                            const Eigen::Vector3d& target, double l0, double l1,
                            KneeConfiguration knee, const Eigen::Vector3d& reference) {
  const detail::Vector3<Lazy> d = target - hip;
  const double D = legs_norm(d);
  require(std::isfinite(D), target_ctx, "the distance |", target_name,
          " - hip| overflows");
  require(D > 0, target_ctx, "coincides with 'hip' (D = 0): the leg direction e = (",
          target_name, " - hip)/D is undefined (degenerate leg)");
  const double lo = std::abs(l0 - l1), hi = l0 + l1;
  require(legs_in_reach(D, l0, l1, legs_reach_tolerance(hip, target, l0, l1)), target_ctx,
          "is unreachable: the distance from 'hip' D = ", D,
          " is outside the admissible interval [|l0 - l1|, l0 + l1] = [", lo, ", ", hi, "]");

  detail::lazy_t<TwoLinkJoints, Lazy> j;
  j.hip = hip;
  j.foot = target;
  j.D = D;
  j.sigma = knee_sign(knee);
  j.e_hat = d / D;
  // b̂ = (f − (f·ê)ê)/|f − (f·ê)ê| (§6), with a second Gram–Schmidt pass for orthogonality
  const detail::Vector3<Lazy> f = legs_unit(reference);
  const detail::Vector3<Lazy> p = f - f.dot(j.e_hat) * j.e_hat;
  const double pn = p.norm();
  require(pn > 1e-12, arg_context(where, "reference"),
          "is parallel to the hip-", target_name, " line (|f - (f.e)e| = ", pn,
          " |f| <= 1e-12 |f|): the leg plane is undefined");
  detail::Vector3<Lazy> b = p / pn;
  b -= b.dot(j.e_hat) * j.e_hat;
  j.b_hat = b.normalized();
  const auto ah = legs_triangle(l0, l1, D);
  j.a = ah.first;
  j.h = ah.second;
  j.knee = hip + j.a * j.e_hat + j.sigma * j.h * j.b_hat;  // r^1 = r_h + a ê + σ h b̂ (§6)
  return j;
}

template <class Lazy = void>
void legs_require_reference(const char* where, const detail::Vector3<Lazy>& reference) {
  require_finite(reference, where, "reference");
  require(reference.cwiseAbs().maxCoeff() > 0, arg_context(where, "reference"),
          "has zero length: the leg plane is undefined");
}

}  // namespace detail

/// 2-link leg IK (§6): knee position of the leg hip → foot with thigh l0 and shank l1 in the
/// plane of ê = (foot − hip)/D and the reference direction f (default +x, the course).
/// Throws InvalidArgument for non-finite points, non-positive/non-finite lengths, foot at the
/// hip or out of reach ([|l0 − l1|, l0 + l1] up to rounding), f = 0 or f ∥ ê
/// (|f − (f·ê)ê| ≤ 1e-12 |f|).
template <class Lazy = void>
TwoLinkJoints two_link_ik(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& foot,
                          double l0, double l1,
                          KneeConfiguration knee = KneeConfiguration::Forward,
                          const Eigen::Vector3d& reference = Eigen::Vector3d::UnitX()) {
  constexpr const char* where = "two_link_ik";
  require_finite(hip, where, "hip");
  require_finite(foot, where, "foot");
  detail::legs_require_lengths(where, l0, l1);
  detail::legs_require_reference(where, reference);
  return detail::legs_two_link(where, arg_context(where, "foot"), "foot", hip, foot, l0, l1,
                               knee, reference);
}

/// 3-link leg IK (§6): ankle = foot + l2 ĉ (ĉ = ankle_direction/|ankle_direction|: any
/// finite non-zero direction from the contact to the ankle, normalised), then the 2-link IK
/// hip → ankle for the knee. Errors as two_link_ik, plus a non-finite or zero ankle_direction
/// and a non-positive l2.
template <class Lazy = void>
ThreeLinkJoints three_link_ik(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& foot,
                              double l0, double l1, double l2,
                              const Eigen::Vector3d& ankle_direction,
                              KneeConfiguration knee = KneeConfiguration::Forward,
                              const Eigen::Vector3d& reference = Eigen::Vector3d::UnitX()) {
  constexpr const char* where = "three_link_ik";
  require_finite(hip, where, "hip");
  require_finite(foot, where, "foot");
  detail::legs_require_lengths(where, l0, l1);
  detail::legs_require_length(where, "l2", l2);
  const detail::Vector3<Lazy> c = detail::legs_ankle_direction(where, ankle_direction);
  detail::legs_require_reference(where, reference);
  detail::lazy_t<ThreeLinkJoints, Lazy> j;
  j.hip = hip;
  j.foot = foot;
  j.c_hat = c;
  j.ankle = foot + l2 * c;  // r^2 = r_ν + l2 ĉ (§6)
  const std::string ctx = std::string(where) +
                          ": arguments 'foot', 'l2', 'ankle_direction': the ankle "
                          "(foot + l2 ankle_direction) ";
  require(j.ankle.allFinite(), ctx, "overflows");
  j.upper = detail::legs_two_link(where, ctx, "ankle", hip, j.ankle, l0, l1, knee, reference);
  j.knee = j.upper.knee;
  return j;
}

/// Torque (2.3) in one joint: u^i = (r^i − r_contact) × R, the moment across the joint on the
/// distal part of the leg (§6 sign convention). The body receives −u^0 at the hip.
template <class Lazy = void>
Eigen::Vector3d joint_torque(const detail::Vector3<Lazy>& joint, const Eigen::Vector3d& contact,
                             const Eigen::Vector3d& R) {
  constexpr const char* where = "joint_torque";
  require_finite(joint, where, "joint");
  require_finite(contact, where, "contact");
  require_finite(R, where, "R");
  return (joint - contact).cross(R);  // (2.3)
}

/// Joint torques (2.3) of a 2-link support leg with reaction R at its contact: columns
/// u^0 (hip), u^1 (knee).
template <class Lazy = void>
Eigen::Matrix<double, 3, 2> joint_torques(const detail::lazy_t<TwoLinkJoints, Lazy>& leg,
                                          const Eigen::Vector3d& R) {
  constexpr const char* where = "joint_torques";
  require_finite(R, where, "R");
  require_finite(leg.hip, where, "leg.hip");
  require_finite(leg.knee, where, "leg.knee");
  require_finite(leg.foot, where, "leg.foot");
  detail::lazy_t<Eigen::Matrix<double, 3, 2>, Lazy> u;
  u.col(0) = (leg.hip - leg.foot).cross(R);   // (2.3), i = 0
  u.col(1) = (leg.knee - leg.foot).cross(R);  // (2.3), i = 1
  return u;
}

/// Joint torques (2.3) of a 3-link support leg: columns u^0 (hip), u^1 (knee), u^2 (ankle).
template <class Lazy = void>
Eigen::Matrix3d joint_torques(const detail::lazy_t<ThreeLinkJoints, Lazy>& leg,
                              const Eigen::Vector3d& R) {
  constexpr const char* where = "joint_torques";
  require_finite(R, where, "R");
  require_finite(leg.hip, where, "leg.hip");
  require_finite(leg.knee, where, "leg.knee");
  require_finite(leg.ankle, where, "leg.ankle");
  require_finite(leg.foot, where, "leg.foot");
  detail::lazy_t<Eigen::Matrix3d, Lazy> u;
  u.col(0) = (leg.hip - leg.foot).cross(R);    // (2.3), i = 0
  u.col(1) = (leg.knee - leg.foot).cross(R);   // (2.3), i = 1
  u.col(2) = (leg.ankle - leg.foot).cross(R);  // (2.3), i = 2
  return u;
}

/// Signed reachability margin of a 2-link leg (§5 item 4): min(D − |l0 − l1|, l0 + l1 − D),
/// D = |foot − hip|; ≥ 0 iff |l0 − l1| ≤ D ≤ l0 + l1 (before the rounding allowance).
template <class Lazy = void>
double reachability_margin(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& foot,
                           double l0, double l1) {
  constexpr const char* where = "reachability_margin";
  require_finite(hip, where, "hip");
  require_finite(foot, where, "foot");
  detail::legs_require_lengths(where, l0, l1);
  const double D = detail::legs_norm(foot - hip);
  return std::min(D - std::abs(l0 - l1), l0 + l1 - D);
}

/// Signed reachability margin of a 3-link leg: that of the 2-link chain hip → ankle,
/// ankle = foot + l2 ĉ.
template <class Lazy = void>
double reachability_margin(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& foot,
                           double l0, double l1, double l2,
                           const Eigen::Vector3d& ankle_direction) {
  constexpr const char* where = "reachability_margin";
  require_finite(hip, where, "hip");
  require_finite(foot, where, "foot");
  detail::legs_require_lengths(where, l0, l1);
  detail::legs_require_length(where, "l2", l2);
  const detail::Vector3<Lazy> c = detail::legs_ankle_direction(where, ankle_direction);
  const double D = detail::legs_norm(foot + l2 * c - hip);
  return std::min(D - std::abs(l0 - l1), l0 + l1 - D);
}

/// Whether two_link_ik(hip, foot, l0, l1, ...) finds the foot within reach (§5 item 4):
/// |l0 − l1| ≤ D ≤ l0 + l1 up to rounding, and D > 0 (a foot at the hip is degenerate and
/// reported unreachable even for l0 = l1). Throws only for invalid arguments.
template <class Lazy = void>
bool is_reachable(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& foot, double l0,
                  double l1) {
  constexpr const char* where = "is_reachable";
  require_finite(hip, where, "hip");
  require_finite(foot, where, "foot");
  detail::legs_require_lengths(where, l0, l1);
  const double D = detail::legs_norm(foot - hip);
  return std::isfinite(D) &&
         detail::legs_in_reach(D, l0, l1, detail::legs_reach_tolerance(hip, foot, l0, l1));
}

/// Whether three_link_ik(hip, foot, l0, l1, l2, ankle_direction, ...) finds the ankle
/// foot + l2 ĉ within reach of the hip.
template <class Lazy = void>
bool is_reachable(const detail::Vector3<Lazy>& hip, const Eigen::Vector3d& foot, double l0,
                  double l1, double l2, const Eigen::Vector3d& ankle_direction) {
  constexpr const char* where = "is_reachable";
  require_finite(hip, where, "hip");
  require_finite(foot, where, "foot");
  detail::legs_require_lengths(where, l0, l1);
  detail::legs_require_length(where, "l2", l2);
  const detail::Vector3<Lazy> c = detail::legs_ankle_direction(where, ankle_direction);
  const detail::Vector3<Lazy> ankle = foot + l2 * c;
  if (!ankle.allFinite()) return false;
  const double D = detail::legs_norm(ankle - hip);
  return std::isfinite(D) &&
         detail::legs_in_reach(D, l0, l1, detail::legs_reach_tolerance(hip, ankle, l0, l1));
}

WALKER_INSTANCE(biped_legs, double detail::legs_reach_tolerance<>(const Eigen::Vector3d&,
                                                                 const Eigen::Vector3d&, double,
                                                                 double))
WALKER_INSTANCE(biped_legs, double detail::legs_norm<>(const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs, Eigen::Vector3d detail::legs_unit<>(const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs,
                Eigen::Vector3d detail::legs_ankle_direction<>(const char*, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs,
                TwoLinkJoints detail::legs_two_link<>(const char*, const std::string&, const char*,
                                                      const Eigen::Vector3d&,
                                                      const Eigen::Vector3d&, double, double,
                                                      KneeConfiguration, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs,
                void detail::legs_require_reference<>(const char*, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs,
                TwoLinkJoints two_link_ik<>(const Eigen::Vector3d&, const Eigen::Vector3d&, double,
                                            double, KneeConfiguration, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs,
                ThreeLinkJoints three_link_ik<>(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                double, double, double, const Eigen::Vector3d&,
                                                KneeConfiguration, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs, Eigen::Vector3d joint_torque<>(const Eigen::Vector3d&,
                                                           const Eigen::Vector3d&,
                                                           const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs, Eigen::Matrix<double, 3, 2> joint_torques<>(const TwoLinkJoints&,
                                                                        const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs,
                Eigen::Matrix3d joint_torques<>(const ThreeLinkJoints&, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs, double reachability_margin<>(const Eigen::Vector3d&,
                                                         const Eigen::Vector3d&, double, double))
WALKER_INSTANCE(biped_legs,
                double reachability_margin<>(const Eigen::Vector3d&, const Eigen::Vector3d&, double,
                                             double, double, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_legs, bool is_reachable<>(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                double, double))
WALKER_INSTANCE(biped_legs,
                bool is_reachable<>(const Eigen::Vector3d&, const Eigen::Vector3d&, double, double,
                                    double, const Eigen::Vector3d&))

}  // namespace walker::biped
