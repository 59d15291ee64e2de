// walker/hexapod/physical_model.hpp — the physical hexapod of section 5 of the paper
// (hexapod.md §6–§7): plain-data description of the machine, stance inverse kinematics (§6.2),
// the kinetic-energy decomposition into A, A_i, A_i^*, A_i^0 (§6.3), drives and sensor (§6.4),
// and the assembly into the small-motion model (1.6) (SmallMotionModel).
//
// Frames and conventions (§6.1): body frame Oxyz, x along the body, z up. Leg i is suspended at
// s_i (body frame), side σ_i = ±1, outward unit vector e_o = (0, σ_i, 0), e_z = (0, 0, 1),
// joint-2/3 axis n = (σ_i, 0, 0) (n × e_o = e_z: a positive angle lifts the link). Joint 1 at
// s_i (axis e_z), link l0 from s_i to p_2 = s_i + l0 (cos ε e_o + sin ε e_z) (ε = l0_elevation,
// 0 = horizontal as the paper assumes, §6.6), link l1 from p_2 to p_3, link l2 (the shank = force
// sensor) from p_3 to the foot f. Joint angles: θ1 = 0 at the stance (leg plane ⟂ x), θ2 = femur
// angle relative to link l0 (= femur elevation above the horizontal when ε = 0), θ3 = tibia angle
// relative to the femur. Legs are numbered from 0 (0-based) everywhere.
#pragma once

#include <walker/error.hpp>
#include <walker/hexapod/small_motion_model.hpp>
#include <walker/linalg/skew.hpp>
#include <walker/instance.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace walker::hexapod {

// ---- plain data ---------------------------------------------------------------------------

/// The body (§6.1): mass M_c, centre of mass (body frame) and central inertia (body axes).
struct PhysicalBody {
  double mass = 0;                                            ///< M_c [kg], > 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();              ///< centre of mass c [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();          ///< central inertia, SPD [kg m²]
};

/// One leg (§6.1, §6.4). Rods are uniform (CoM at the midpoint, inertia (m l²/12)(E − e e')).
struct PhysicalLeg {
  Eigen::Vector3d suspension = Eigen::Vector3d::Zero();  ///< s_i, body frame [m]
  double side = 1;           ///< σ_i = ±1: outward e_o = (0, σ, 0)
  double l0 = 0, l1 = 0, l2 = 0;  ///< link lengths [m]: l0 >= 0, l1, l2 > 0
  double m1 = 0, m2 = 0, m3 = 0;  ///< rod masses of links l0, l1, l2 [kg], >= 0
  double M1 = 0, M2 = 0, M3 = 0;  ///< point masses at joints 1, 2, 3 [kg], >= 0
  Eigen::Vector3d gear = Eigen::Vector3d::Ones();  ///< gear ratios n_1..n_3, > 0
  double rotor_inertia = 0;  ///< rotor inertia J [kg m²], > 0 (rotor spin n_j θ̇_j)
  double gamma0 = 0;         ///< servo stiffness per unit gear: γ_j = n_j γ0 [N m/rad], > 0
  double b0 = 0;             ///< motor damping per unit gear²: b_j = n_j² b0 [N m s/rad], > 0
  double l0_elevation = 0;   ///< orientation ε of link l0 above the horizontal (§6.6), |ε| < π/2
};

/// Knee branch of the inverse kinematics (§6.2): Up = knee above the line joint 2 – foot
/// (θ2 = ψ + β, assumed by hexapod.md §6.2: the paper does not say), Down = the mirrored
/// branch θ2 = ψ − β.
enum class KneeBranch { Up, Down };

/// Sensor stiffness model (§6.4): (a) diagonal in the shank frame, (b) compliance in the joints.
enum class SensorModel { ShankDiagonal, JointCompliance };

/// Sensor data (§6.4). ShankDiagonal uses c_axial, c_lateral; JointCompliance uses
/// joint_stiffness. Damping B_i = τ C_i.
struct SensorSpec {
  SensorModel model = SensorModel::ShankDiagonal;
  double c_axial = 0;          ///< c_a [N/m], > 0 (model a)
  double c_lateral = 0;        ///< c_l [N/m], > 0 (model a)
  double joint_stiffness = 0;  ///< κ [N m/rad], > 0 (model b)
  double tau = 0;              ///< τ [s], > 0
};

/// The whole machine.
struct PhysicalHexapod {
  PhysicalBody body;
  std::vector<PhysicalLeg> legs;  ///< >= 3 legs (6 for the MSU machine)
  SensorSpec sensor;
  KneeBranch knee = KneeBranch::Up;
  double length_unit = 0;         ///< ℓ for (2.12) [m], > 0 (carried along, not used here)
  std::vector<int> tripod;        ///< 0-based indices of the tripod stance legs (distinct)
};

namespace detail {
using walker::detail::lazy_t;

// `who` is a message prefix streamed only when a check fails (ArgContext, LegWho, a string).
template <class Who>
void require_finite_scalar(double x, const Who& who, const char* name) {
  require(std::isfinite(x), who, "'", name, "' is not finite (", x, ")");
}
template <class Who>
void require_positive_scalar(double x, const Who& who, const char* name) {
  require(std::isfinite(x) && x > 0, who, "'", name, "' must be finite and > 0, got ", x);
}
template <class Who>
void require_nonnegative_scalar(double x, const Who& who, const char* name) {
  require(std::isfinite(x) && x >= 0, who, "'", name, "' must be finite and >= 0, got ", x);
}
template <class Who>
void require_finite_vec(const Eigen::Vector3d& v, const Who& who, const char* name) {
  for (int i = 0; i < 3; ++i)
    require(std::isfinite(v[i]), who, "'", name, "' entry ", i, " is not finite (", v[i], ")");
}
/// The prefix "where: argument 'legs': leg i: " of validate(PhysicalLeg) (no "leg i: " for
/// index < 0), streamed only on failure.
struct LegWho {
  const char* where;
  int index;
};
inline std::ostream& operator<<(std::ostream& os, const LegWho& w) {
  os << arg_context(w.where, "legs");
  if (w.index >= 0) os << "leg " << w.index << ": ";
  return os;
}
}  // namespace detail

/// Validate one leg (InvalidArgument naming `where`, the leg index and the field).
inline void validate(const PhysicalLeg& leg, const char* where = "validate", int index = -1) {
  const detail::LegWho who{where, index};
  detail::require_finite_vec(leg.suspension, who, "suspension");
  require(leg.side == 1.0 || leg.side == -1.0, who, "'side' must be +1 or -1, got ", leg.side);
  detail::require_nonnegative_scalar(leg.l0, who, "l0");
  detail::require_positive_scalar(leg.l1, who, "l1");
  detail::require_positive_scalar(leg.l2, who, "l2");
  detail::require_nonnegative_scalar(leg.m1, who, "m1");
  detail::require_nonnegative_scalar(leg.m2, who, "m2");
  detail::require_nonnegative_scalar(leg.m3, who, "m3");
  detail::require_nonnegative_scalar(leg.M1, who, "M1");
  detail::require_nonnegative_scalar(leg.M2, who, "M2");
  detail::require_nonnegative_scalar(leg.M3, who, "M3");
  for (int j = 0; j < 3; ++j)
    require(std::isfinite(leg.gear[j]) && leg.gear[j] > 0, who, "'gear' entry ", j,
            " must be finite and > 0, got ", leg.gear[j]);
  detail::require_positive_scalar(leg.rotor_inertia, who, "rotor_inertia");
  detail::require_positive_scalar(leg.gamma0, who, "gamma0");
  detail::require_positive_scalar(leg.b0, who, "b0");
  require(std::isfinite(leg.l0_elevation) && std::abs(leg.l0_elevation) < 1.5707963267948966,
          who, "'l0_elevation' must be finite with |l0_elevation| < pi/2, got ",
          leg.l0_elevation);
}

/// Validate the whole description once (InvalidArgument): body mass > 0, com finite, inertia
/// finite, symmetric (relative 1e-12) and positive definite; every leg (validate(PhysicalLeg));
/// at least 3 legs; sensor constants of the chosen model > 0, τ > 0; length_unit > 0;
/// tripod indices in range and distinct.
template <class Lazy = void>
void validate(const detail::lazy_t<PhysicalHexapod, Lazy>& h) {
  using Matrix3 = detail::lazy_t<Eigen::Matrix3d, Lazy>;
  constexpr const char* where = "PhysicalHexapod";
  const ArgContext body = arg_context(where, "body");
  detail::require_positive_scalar(h.body.mass, body, "mass");
  detail::require_finite_vec(h.body.com, body, "com");
  const Matrix3& I = h.body.inertia;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      require(std::isfinite(I(r, c)), body, "'inertia' entry (", r, ", ", c,
              ") is not finite (", I(r, c), ")");
  require((I - I.transpose()).norm() <= 1e-12 * I.norm(), body,
          "'inertia' is not symmetric (||I - I'|| = ", (I - I.transpose()).norm(), ")");
  {
    const Eigen::LLT<Matrix3> llt(I);
    require(I.norm() > 0 && llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > 0,
            body, "'inertia' is not positive definite");
  }
  require(h.legs.size() >= 3, arg_context(where, "legs"), "at least 3 legs are needed, got ",
          h.legs.size());
  for (std::size_t i = 0; i < h.legs.size(); ++i) validate(h.legs[i], where, static_cast<int>(i));
  const ArgContext sen = arg_context(where, "sensor");
  if (h.sensor.model == SensorModel::ShankDiagonal) {
    detail::require_positive_scalar(h.sensor.c_axial, sen, "c_axial");
    detail::require_positive_scalar(h.sensor.c_lateral, sen, "c_lateral");
  } else {
    detail::require_positive_scalar(h.sensor.joint_stiffness, sen, "joint_stiffness");
  }
  detail::require_positive_scalar(h.sensor.tau, sen, "tau");
  detail::require_positive_scalar(h.length_unit, arg_context(where, "length_unit"), "");
  const int nl = static_cast<int>(h.legs.size());
  for (std::size_t t = 0; t < h.tripod.size(); ++t) {
    const int i = h.tripod[t];
    require(i >= 0 && i < nl, arg_context(where, "tripod"), "leg index ", i,
            " out of range [0, ", nl, ")");
    for (std::size_t u = 0; u < t; ++u)
      require(h.tripod[u] != i, arg_context(where, "tripod"), "leg ", i, " listed twice");
  }
}

/// All leg indices 0 .. legs.size()-1 (the six-leg stance).
inline std::vector<int> all_legs(const PhysicalHexapod& h) {
  std::vector<int> v(h.legs.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>(i);
  return v;
}

// ---- stance: inverse kinematics (§6.2) -------------------------------------------------------

/// Tolerances of the stance check.
struct StanceOptions {
  /// A stance is rejected as near-singular (InvalidArgument) if one of the distances d_axis,
  /// d_out, d_in (§6.2) is below min_distance * (l1 + l2). Outside the open workspace
  /// (a distance <= 0) it is rejected as unreachable (InvalidArgument).
  double min_distance = 1e-6;
  /// NumericalError if the scaled determinant |det J_f| / (l0 + l1 + l2)³ of the foot Jacobian
  /// is below this (det J_f = ± reach · l1 l2 sin θ3 for l0 horizontal).
  double min_jacobian_det = 1e-12;
};

/// The equilibrium geometry of one leg at a stance (body frame).
struct LegStance {
  double reach = 0, depth = 0;  ///< the stance: f = s + reach e_o − depth e_z
  Eigen::Vector3d foot, p1, p2, p3;  ///< foot f = r_i, joint 1 (= s_i), joint 2, joint 3 [m]
  Eigen::Vector3d theta;        ///< joint angles θ1 (= 0), θ2, θ3 [rad] (file header)
  Eigen::Matrix3d Jf;           ///< foot Jacobian ∂x/∂θ = [e_z×(f−s), n×(f−p2), n×(f−p3)] [m/rad]
  Eigen::Matrix3d Jf_inv;       ///< J_f^{-1}
  double s = 0;                 ///< distance joint 2 – foot [m]
  double d_axis = 0;            ///< distance to the joint-1 axis, = reach [m]
  double d_out = 0;             ///< l1 + l2 − s (stretched knee) [m]
  double d_in = 0;              ///< s − |l1 − l2| (folded knee) [m]
};

namespace detail {
/// The prefix "where: leg i, stance (reach = r, depth = d): " of the stance errors (no " i"
/// for index < 0), streamed (17 digits, as fail()) only when a check fails.
struct StanceWho {
  const char* where;
  int index;
  double reach, depth;
};
inline std::ostream& operator<<(std::ostream& os, const StanceWho& w) {
  const std::streamsize precision = os.precision(17);
  os << w.where << ": leg";
  if (w.index >= 0) os << ' ' << w.index;
  os << ", stance (reach = " << w.reach << ", depth = " << w.depth << "): ";
  os.precision(precision);
  return os;
}
}  // namespace detail

/// Inverse kinematics of §6.2 for f = s + reach e_o − depth e_z (the leg is not re-validated;
/// call validate() once). `index` only names the leg in messages.
/// Errors (messages name the leg, the stance and the distance):
///   InvalidArgument — reach/depth not finite; foot outside the open workspace (d_axis < 0,
///                     d_out < 0 or d_in < 0: "unreachable"); foot exactly on a singular set
///                     (a distance == 0: "singular stance"); near-singular stance (a distance
///                     d with 0 < d < opt.min_distance (l1 + l2), default 1e-6 (l1 + l2):
///                     "near-singular", with d and the tolerance; d >= the tolerance is
///                     accepted — stated behaviour: a stance 1e-9 m from a singular
///                     set is rejected with the default options);
///   NumericalError  — J_f numerically singular (|det J_f| / (l0 + l1 + l2)³ below opt.min_jacobian_det).
/// leg_stance_into() writes the stance into `st` and allocates nothing unless it throws (the
/// per-tick kernel of StanceWorkspace); leg_stance() returns it.
template <class Lazy = void>
void leg_stance_into(const PhysicalLeg& leg, double reach, double depth, KneeBranch knee,
                     const StanceOptions& opt, int index, detail::lazy_t<LegStance, Lazy>& st) {
  using Vector3 = detail::lazy_t<Eigen::Vector3d, Lazy>;
  constexpr const char* where = "leg_stance";
  require(std::isfinite(opt.min_distance) && opt.min_distance >= 0 &&
              std::isfinite(opt.min_jacobian_det) && opt.min_jacobian_det >= 0,
          arg_context(where, "opt"), "tolerances must be finite and >= 0, got min_distance = ",
          opt.min_distance, ", min_jacobian_det = ", opt.min_jacobian_det);
  require(std::isfinite(reach) && std::isfinite(depth), detail::StanceWho{where, index, reach, depth},
          "reach and depth must be finite");
  const double sg = leg.side;
  const Vector3 eo(0, sg, 0), ez(0, 0, 1), n(sg, 0, 0);
  const double ce = std::cos(leg.l0_elevation), se = std::sin(leg.l0_elevation);
  st.reach = reach;
  st.depth = depth;
  st.p1 = leg.suspension;
  st.foot = leg.suspension + reach * eo - depth * ez;
  st.p2 = leg.suspension + leg.l0 * (ce * eo + se * ez);
  // In-plane foot relative to joint 2 (coordinates along e_o, e_z).
  const double u = reach - leg.l0 * ce, v = -depth - leg.l0 * se;
  st.s = std::hypot(u, v);
  st.d_axis = reach;
  st.d_out = leg.l1 + leg.l2 - st.s;
  st.d_in = st.s - std::abs(leg.l1 - leg.l2);
  const double tol = opt.min_distance * (leg.l1 + leg.l2);
  auto check = [&](double d, const char* name, const char* set) {
    if (d == 0)  // reachable, but exactly on the singular set (was "unreachable")
      fail<InvalidArgument>(detail::StanceWho{where, index, reach, depth},
                            "singular stance: the foot is exactly on the singular set, ", name,
                            " = 0 (", set, ")");
    if (d < 0)
      fail<InvalidArgument>(detail::StanceWho{where, index, reach, depth},
                            "foot unreachable: outside the open workspace, ", name, " = ", d,
                            " < 0 (", set, ")");
    if (d < tol)
      fail<InvalidArgument>(detail::StanceWho{where, index, reach, depth},
                            "near-singular stance: distance ", name, " = ", d, " to the ", set,
                            " is below the tolerance ", tol);
  };
  check(st.d_axis, "d_axis", "joint-1 axis, reach = 0");
  check(st.d_out, "d_out", "stretched knee, s = l1 + l2");
  check(st.d_in, "d_in", "folded knee, s = |l1 - l2|");
  const double psi = std::atan2(v, u);
  const double cb = std::clamp(
      (leg.l1 * leg.l1 + st.s * st.s - leg.l2 * leg.l2) / (2 * leg.l1 * st.s), -1.0, 1.0);
  const double beta = std::acos(cb);
  const double th2abs = knee == KneeBranch::Up ? psi + beta : psi - beta;  // femur elevation
  st.p3 = st.p2 + leg.l1 * (std::cos(th2abs) * eo + std::sin(th2abs) * ez);
  const double alpha =
      std::atan2(v - leg.l1 * std::sin(th2abs), u - leg.l1 * std::cos(th2abs));  // tibia
  constexpr double pi = 3.141592653589793238462643383279;
  double th3 = std::remainder(alpha - th2abs, 2 * pi);
  st.theta << 0, std::remainder(th2abs - leg.l0_elevation, 2 * pi), th3;
  st.Jf.col(0) = ez.cross(st.foot - st.p1);
  st.Jf.col(1) = n.cross(st.foot - st.p2);
  st.Jf.col(2) = n.cross(st.foot - st.p3);
  const double det = st.Jf.determinant();
  const double scale = leg.l0 + leg.l1 + leg.l2;
  const double scaled = std::abs(det) / (scale * scale * scale);
  if (!(scaled >= opt.min_jacobian_det))
    fail<NumericalError>(detail::StanceWho{where, index, reach, depth},
                         "foot Jacobian J_f is numerically singular (det = ", det,
                         ", |det| / (l0 + l1 + l2)^3 = ", scaled, " < ", opt.min_jacobian_det,
                         "; distances d_axis = ", st.d_axis, ", d_out = ", st.d_out,
                         ", d_in = ", st.d_in, ")");
  st.Jf_inv = st.Jf.inverse();
}

template <class = void>
LegStance leg_stance(const PhysicalLeg& leg, double reach, double depth, KneeBranch knee,
                     const StanceOptions& opt = {}, int index = -1) {
  LegStance st;
  leg_stance_into(leg, reach, depth, knee, opt, index, st);
  return st;
}

// ---- kinetic energy (§6.3) ----------------------------------------------------------------

using Matrix9d = Eigen::Matrix<double, 9, 9>;

namespace detail {
/// -[p]x (so that v = Ṙ - [p]x φ̇).
inline Eigen::Matrix3d neg_cross(const Eigen::Vector3d& p) { return -linalg::skew(p); }

/// Adds one rigid body of mass m, CoM pc, central inertia I driven by joints 1..nj to M_leg:
/// v = Ṙ − [pc]× φ̇ + Σ θ̇_j a_j × (pc − o_j), ω = φ̇ + Σ θ̇_j a_j (§6.3).
template <class Lazy = void>
void add_body(lazy_t<Matrix9d, Lazy>& M, double m, const lazy_t<Eigen::Vector3d, Lazy>& pc,
              const Eigen::Matrix3d& I, int nj, const Eigen::Vector3d* axes,
              const Eigen::Vector3d* origins) {
  using Matrix39 = lazy_t<Eigen::Matrix<double, 3, 9>, Lazy>;
  Matrix39 Jv = Matrix39::Zero();
  Matrix39 Jw = Matrix39::Zero();
  Jv.template leftCols<3>().setIdentity();
  Jv.template middleCols<3>(3) = neg_cross(pc);
  Jw.template middleCols<3>(3).setIdentity();
  for (int j = 0; j < nj; ++j) {
    Jv.col(6 + j) = axes[j].cross(pc - origins[j]);
    Jw.col(6 + j) = axes[j];
  }
  M.noalias() += m * Jv.transpose() * Jv;
  M.noalias() += Jw.transpose() * I * Jw;
}

/// Uniform rod of mass m from a to b: CoM at the midpoint, central inertia (m l²/12)(E − e e').
template <class Lazy = void>
void add_rod(Matrix9d& M, double m, const lazy_t<Eigen::Vector3d, Lazy>& a,
             const Eigen::Vector3d& b, int nj, const Eigen::Vector3d* axes,
             const Eigen::Vector3d* origins) {
  using Vector3 = lazy_t<Eigen::Vector3d, Lazy>;
  using Matrix3 = lazy_t<Eigen::Matrix3d, Lazy>;
  if (m == 0) return;
  const Vector3 d = b - a;
  const double l2 = d.squaredNorm();
  Matrix3 I = Matrix3::Zero();
  if (l2 > 0) I = (m / 12) * (l2 * Matrix3::Identity() - d * d.transpose());
  add_body(M, m, 0.5 * (a + b), I, nj, axes, origins);
}
}  // namespace detail

/// Leg mass matrix M_leg (9×9) in ν = (Ṙ, φ̇, θ̇1, θ̇2, θ̇3) at the stance (§6.3): rod m1
/// (joint 1), point M2 at p2 (joint 1), rod m2 and point M3 at p3 (joints 1, 2), rod m3 (joints
/// 1, 2, 3). The point mass M1 at s_i moves with the body and is NOT included (it is in A).
template <class Lazy = void>
Matrix9d leg_mass_matrix(const PhysicalLeg& leg, const LegStance& st) {
  using Vector3 = detail::lazy_t<Eigen::Vector3d, Lazy>;
  using Matrix3 = detail::lazy_t<Eigen::Matrix3d, Lazy>;
  const Vector3 ez(0, 0, 1), n(leg.side, 0, 0);
  const Vector3 axes[3] = {ez, n, n};
  const Vector3 origins[3] = {st.p1, st.p2, st.p3};
  detail::lazy_t<Matrix9d, Lazy> M = Matrix9d::Zero();
  const Matrix3 Z = Matrix3::Zero();
  detail::add_rod(M, leg.m1, st.p1, st.p2, 1, axes, origins);
  if (leg.M2 != 0) detail::add_body(M, leg.M2, st.p2, Z, 1, axes, origins);
  detail::add_rod(M, leg.m2, st.p2, st.p3, 2, axes, origins);
  if (leg.M3 != 0) detail::add_body(M, leg.M3, st.p3, Z, 2, axes, origins);
  detail::add_rod(M, leg.m3, st.p3, st.foot, 3, axes, origins);
  return M;
}

/// The per-leg matrices of §6.3–§6.4 (raw; A_i^* unsymmetrised, the others symmetrised §9).
struct LegMatrices {
  Eigen::Matrix<double, 6, 6> A_leg;   ///< A^(i) = M_(q,y)[q,q]: leg inertia in q̇ with the foot fixed
  Eigen::Matrix3d A;                   ///< A_i = M_(q,y)[y,y]
  Eigen::Matrix<double, 3, 6> A_star;  ///< A_i^* = M_(q,y)[y,q]
  Eigen::Matrix3d A0;                  ///< J_f^{-T} diag(n_j² J) J_f^{-1}
  Eigen::Matrix3d G;                   ///< J_f^{-T} diag(n_j γ0) J_f^{-1}
  Eigen::Matrix3d B0;                  ///< J_f^{-T} diag(n_j² b0) J_f^{-1}
  Eigen::Matrix3d C;                   ///< sensor stiffness, model (a) or (b)
  Eigen::Matrix3d B;                   ///< τ C
};

/// §6.3–§6.4 for one stance leg: coordinate change θ̇ = J_f^{-1}(ẏ − L_i q̇),
/// 𝐓_i = [[E6, 0], [−J_f^{-1}L_i, J_f^{-1}]], M_(q,y) = 𝐓_i' M_leg 𝐓_i.
template <class Lazy = void>
LegMatrices stance_leg_matrices(const PhysicalLeg& leg, const detail::lazy_t<LegStance, Lazy>& st,
                                const SensorSpec& sensor) {
  using Vector3 = detail::lazy_t<Eigen::Vector3d, Lazy>;
  using Matrix3 = detail::lazy_t<Eigen::Matrix3d, Lazy>;
  using Matrix6 = detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>;
  using Matrix9 = detail::lazy_t<Matrix9d, Lazy>;
  const Matrix9 Mleg = leg_mass_matrix(leg, st);
  const detail::lazy_t<Eigen::Matrix<double, 3, 6>, Lazy> L = SmallMotionModel::foot_L(st.foot);
  Matrix9 T = Matrix9::Zero();
  T.template topLeftCorner<6, 6>().setIdentity();
  T.template bottomLeftCorner<3, 6>().noalias() = -st.Jf_inv * L;
  T.template bottomRightCorner<3, 3>() = st.Jf_inv;
  Matrix9 Mqy;
  Mqy.noalias() = T.transpose() * Mleg * T;
  LegMatrices r;
  auto sym6 = [](const Matrix6& X) -> Matrix6 { return 0.5 * (X + X.transpose()); };
  auto sym3 = [](const Matrix3& X) -> Matrix3 { return 0.5 * (X + X.transpose()); };
  r.A_leg = sym6(Mqy.template topLeftCorner<6, 6>());
  r.A_star = Mqy.template bottomLeftCorner<3, 6>();
  r.A = sym3(Mqy.template bottomRightCorner<3, 3>());
  // Joint-space diagonal forms reduced to the foot: J_f^{-T} diag(d) J_f^{-1}.
  auto reduce = [&st, &sym3](const Vector3& d) -> Matrix3 {
    return sym3(st.Jf_inv.transpose() * d.asDiagonal() * st.Jf_inv);
  };
  const Vector3& gear = leg.gear;
  const Vector3 n2 = gear.cwiseProduct(gear);
  r.A0 = reduce(leg.rotor_inertia * n2);
  r.G = reduce(leg.gamma0 * gear);
  r.B0 = reduce(leg.b0 * n2);
  if (sensor.model == SensorModel::ShankDiagonal) {
    const Vector3 et = (st.foot - st.p3).normalized();
    const Matrix3 P = et * et.transpose();
    r.C = sym3(sensor.c_axial * P + sensor.c_lateral * (Matrix3::Identity() - P));
  } else {
    r.C = reduce(Vector3::Constant(sensor.joint_stiffness));
  }
  r.B = sensor.tau * r.C;
  return r;
}

/// The assembled model of §6.3–§6.5.
struct BuiltModel {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  SmallMotionModel model;         ///< (1.6); model.legs()[t] is stance leg stance_legs[t], with
                                  ///< r = foot, A_i, A_i^*, A_i^0, G_i, B_i^0, C_i, B_i
  std::vector<int> stance_legs;   ///< 0-based machine leg indices, in the given order
  std::vector<LegStance> stances; ///< geometry of every machine leg (index = machine leg)
  Matrix6d A;                     ///< A = A_body + Σ_all M1 L_s'L_s + Σ_swing M_leg[q,q] + Σ_stance A^(i)
  double d_axis, d_out, d_in;     ///< minima over the stance legs [m]
};

/// A_body = M_c L_c'L_c + [0 E]' I [0 E] (§6.3).
template <class Lazy = void>
Eigen::Matrix<double, 6, 6> body_inertia(const PhysicalBody& b) {
  const detail::lazy_t<Eigen::Matrix<double, 3, 6>, Lazy> Lc = SmallMotionModel::foot_L(b.com);
  detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy> A;
  A.noalias() = b.mass * Lc.transpose() * Lc;
  A.template bottomRightCorner<3, 3>() += b.inertia;
  return A;
}

/// Minima over the stance legs of the distances to the singular sets (§6.2) [m].
struct StanceDistances {
  double d_axis, d_out, d_in;
};

namespace detail {
/// The one stance assembly (§6.2–§6.5) of build_model() and StanceWorkspace::update(), into
/// caller storage: every machine leg's stance into stances[i] (leg_stance_into(), its errors),
/// the body matrix A (in: body_inertia(h.body); out: A + Σ_all M1 L_s'L_s + Σ_swing
/// M_leg[q,q] + Σ_stance A^(i), symmetrised §9), stance leg t into legs[t] (r = foot, no
/// explicit L). in_stance[i]: whether machine leg i is in stance_legs. Sizes: stances =
/// h.legs, legs = stance_legs. Allocates nothing unless it throws.
template <class Lazy = void>
StanceDistances assemble_stance(const PhysicalHexapod& h, double reach, double depth,
                                const std::vector<int>& stance_legs,
                                const std::vector<char>& in_stance, const StanceOptions& opt,
                                lazy_t<std::vector<LegStance>, Lazy>& stances,
                                lazy_t<Eigen::Matrix<double, 6, 6>, Lazy>& A,
                                std::vector<Leg>& legs) {
  const int nl = static_cast<int>(h.legs.size());
  for (int i = 0; i < nl; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const PhysicalLeg& leg = h.legs[u];
    leg_stance_into(leg, reach, depth, h.knee, opt, i, stances[u]);
    const lazy_t<Eigen::Matrix<double, 3, 6>, Lazy> Ls = SmallMotionModel::foot_L(leg.suspension);
    A.noalias() += leg.M1 * Ls.transpose() * Ls;  // M1 moves with the body (all legs)
    if (!in_stance[u])
      A += leg_mass_matrix(leg, stances[u]).template topLeftCorner<6, 6>();  // swing leg, rigid
  }
  double da = std::numeric_limits<double>::infinity(), dout = da, din = da;
  for (std::size_t t = 0; t < stance_legs.size(); ++t) {
    const auto u = static_cast<std::size_t>(stance_legs[t]);
    const auto& st = stances[u];
    const LegMatrices m = stance_leg_matrices(h.legs[u], st, h.sensor);
    A += m.A_leg;
    Leg& leg = legs[t];
    leg.r = st.foot;
    leg.has_L = false;
    leg.A = m.A;
    leg.A0 = m.A0;
    leg.A_star = m.A_star;
    leg.B = m.B;
    leg.B0 = m.B0;
    leg.C = m.C;
    leg.G = m.G;
    da = std::min(da, st.d_axis);
    dout = std::min(dout, st.d_out);
    din = std::min(din, st.d_in);
  }
  A = (0.5 * (A + A.transpose())).eval();  // §9
  return StanceDistances{da, dout, din};
}
}  // namespace detail

/// Build the small-motion model (1.6) of the machine at the stance (reach, depth) — the same for
/// every leg, left/right legs mirror images (§6.1) — with the given stance legs (0-based,
/// distinct, >= 3); the other legs swing, frozen at the same joint angles and rigid with the body.
/// Validates `h` (validate()); stance errors as leg_stance() (every leg, stance and swing, must
/// be at an admissible stance); SmallMotionModel's own validation on the result.
template <class = void>
BuiltModel build_model(const PhysicalHexapod& h, double reach, double depth,
                       const std::vector<int>& stance_legs, const StanceOptions& opt = {}) {
  constexpr const char* where = "build_model";
  validate(h);
  const int nl = static_cast<int>(h.legs.size());
  require(stance_legs.size() >= 3, arg_context(where, "stance_legs"),
          "at least 3 stance legs are needed, got ", stance_legs.size());
  std::vector<char> in_stance(h.legs.size(), 0);
  for (int i : stance_legs) {
    require(i >= 0 && i < nl, arg_context(where, "stance_legs"), "leg index ", i,
            " out of range [0, ", nl, ")");
    require(!in_stance[static_cast<std::size_t>(i)], arg_context(where, "stance_legs"), "leg ",
            i, " listed twice");
    in_stance[static_cast<std::size_t>(i)] = 1;
  }
  std::vector<LegStance> stances(h.legs.size());
  std::vector<Leg> legs(stance_legs.size());
  Eigen::Matrix<double, 6, 6> A = body_inertia(h.body);
  const StanceDistances d =
      detail::assemble_stance(h, reach, depth, stance_legs, in_stance, opt, stances, A, legs);
  return BuiltModel{SmallMotionModel(A, std::move(legs)), stance_legs, std::move(stances), A,
                    d.d_axis, d.d_out, d.d_in};
}

// ---- the MSU machine (§7) -------------------------------------------------------------------

/// Options of msu_hexapod().
struct MsuOptions {
  double tau = 0.6;                             ///< B_i = τ C_i [s] (printed value, §11.14)
  KneeBranch knee = KneeBranch::Up;
  SensorModel sensor = SensorModel::ShankDiagonal;
  double axial_ratio = 1;                       ///< c_a / c_l, with c_a c_l = 25e8 N²/m² (model a)
  double joint_stiffness = 1e3;                 ///< κ [N m/rad] (model b)
  std::vector<int> tripod{0, 3, 4};             ///< legs 1, 4, 5 (1-based), §6.4
  double l0_elevation = 0;                      ///< §6.6
  double length_unit = std::numeric_limits<double>::quiet_NaN();  ///< NaN: l_d = l0 + l1 + a/2
};

/// The section-5 machine with the parameter table of §7: legs numbered as §6.1 (0-based leg i:
/// x0 = a/2, 0, −a/2 for i/2 = 0, 1, 2; y0 = +b/2 for even i (σ = +1), −b/2 for odd i).
template <class = void>
PhysicalHexapod msu_hexapod(const MsuOptions& o = {}) {
  constexpr double l0 = 0.075, l1 = 0.1, l2 = 0.174, a = 0.7, b = 0.21, d = 0.05;
  PhysicalHexapod h;
  h.body.mass = 4.0;
  h.body.com = Eigen::Vector3d(0, 0, d);
  h.body.inertia = Eigen::Vector3d(0.02, 0.16, 0.18).asDiagonal();
  for (int i = 0; i < 6; ++i) {
    PhysicalLeg leg;
    const double x0 = i < 2 ? a / 2 : (i < 4 ? 0.0 : -a / 2);
    leg.side = i % 2 == 0 ? 1.0 : -1.0;
    leg.suspension = Eigen::Vector3d(x0, leg.side * b / 2, 0);
    leg.l0 = l0;
    leg.l1 = l1;
    leg.l2 = l2;
    leg.m1 = leg.m2 = leg.m3 = 0.3;
    leg.M1 = leg.M2 = leg.M3 = 0.7;
    leg.gear = Eigen::Vector3d(1e3, 2e3, 1.5e3);
    leg.rotor_inertia = 2.9e-6;
    leg.gamma0 = 0.82;
    leg.b0 = 7.25e-5;
    leg.l0_elevation = o.l0_elevation;
    h.legs.push_back(leg);
  }
  h.sensor.model = o.sensor;
  // every option is checked, also the one the chosen sensor model does not use (it is stored)
  require(std::isfinite(o.joint_stiffness) && o.joint_stiffness > 0,
          arg_context("msu_hexapod", "joint_stiffness"), "must be finite and > 0, got ", o.joint_stiffness);
  require(std::isfinite(o.axial_ratio) && o.axial_ratio > 0,
          arg_context("msu_hexapod", "axial_ratio"), "must be finite and > 0, got ",
          o.axial_ratio);
  h.sensor.c_lateral = std::sqrt(25e8 / o.axial_ratio);
  h.sensor.c_axial = o.axial_ratio * h.sensor.c_lateral;
  h.sensor.joint_stiffness = o.joint_stiffness;
  h.sensor.tau = o.tau;
  h.knee = o.knee;
  h.length_unit = std::isnan(o.length_unit) ? l0 + l1 + a / 2 : o.length_unit;
  h.tripod = o.tripod;
  validate(h);
  return h;
}

// ---- compiled instances (walker/instance.hpp) -----------------------------------------------

WALKER_INSTANCE(hexapod_physical_model, void validate<>(const PhysicalHexapod&))
WALKER_INSTANCE(hexapod_physical_model,
                void leg_stance_into<>(const PhysicalLeg&, double, double, KneeBranch,
                                       const StanceOptions&, int, LegStance&))
WALKER_INSTANCE(hexapod_physical_model,
                LegStance leg_stance<>(const PhysicalLeg&, double, double, KneeBranch,
                                       const StanceOptions&, int))
WALKER_INSTANCE(hexapod_physical_model,
                void detail::add_body<>(Matrix9d&, double, const Eigen::Vector3d&,
                                        const Eigen::Matrix3d&, int, const Eigen::Vector3d*,
                                        const Eigen::Vector3d*))
WALKER_INSTANCE(hexapod_physical_model,
                void detail::add_rod<>(Matrix9d&, double, const Eigen::Vector3d&,
                                       const Eigen::Vector3d&, int, const Eigen::Vector3d*,
                                       const Eigen::Vector3d*))
WALKER_INSTANCE(hexapod_physical_model,
                Matrix9d leg_mass_matrix<>(const PhysicalLeg&, const LegStance&))
WALKER_INSTANCE(hexapod_physical_model,
                LegMatrices stance_leg_matrices<>(const PhysicalLeg&, const LegStance&,
                                                  const SensorSpec&))
WALKER_INSTANCE(hexapod_physical_model,
                Eigen::Matrix<double, 6, 6> body_inertia<>(const PhysicalBody&))
WALKER_INSTANCE(hexapod_physical_model,
                StanceDistances detail::assemble_stance<>(
                    const PhysicalHexapod&, double, double, const std::vector<int>&,
                    const std::vector<char>&, const StanceOptions&, std::vector<LegStance>&,
                    Eigen::Matrix<double, 6, 6>&, std::vector<Leg>&))
WALKER_INSTANCE(hexapod_physical_model,
                BuiltModel build_model<>(const PhysicalHexapod&, double, double,
                                         const std::vector<int>&, const StanceOptions&))
WALKER_INSTANCE(hexapod_physical_model, PhysicalHexapod msu_hexapod<>(const MsuOptions&))

}  // namespace walker::hexapod
