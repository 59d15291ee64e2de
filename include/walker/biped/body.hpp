// walker/biped/body.hpp — the balancer (biped.md §1–§3): a heavy rigid body of mass M with
// its inertia tensor I about the suspension point O (body axes; any symmetric positive definite
// tensor) and the offset ρ_b from O to the centre of mass, plus the attitude conventions of §2:
// unit quaternion q = (w, x, y, z) (Hamilton, v_fixed = Q(q) v_body), the rotation matrix Q and
// the paper's Euler angles Q = R_x(ψ) R_y(θ) R_z(φ).
#pragma once

#include <walker/error.hpp>
#include <walker/linalg/skew.hpp>
#include <walker/instance.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace walker::biped {

/// The balancer: plain data, validated once at construction.
template <class Lazy = void>
struct BasicBody {
  double mass = 1;                                          ///< M > 0
  double g = 9.81;                                          ///< gravitational acceleration, ≥ 0
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();    ///< I about O, body axes (SPD)
  Eigen::Vector3d rho = Eigen::Vector3d::Zero();            ///< ρ_b: O → centre of mass, body axes

  BasicBody() = default;
  BasicBody(double M, double gravity, const Eigen::Matrix3d& I, const Eigen::Vector3d& rho_b = Eigen::Vector3d::Zero())
      : mass(M), g(gravity), inertia(I), rho(rho_b) {
    validate();
  }

  /// The dynamically symmetric body I = diag(A, A, C) with ρ = 0 (biped.md §8).
  static BasicBody symmetric(double M, double gravity, double A, double C) {
    using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
    return BasicBody(M, gravity, Vector3(A, A, C).asDiagonal().toDenseMatrix());
  }

  double weight() const { return mass * g; }  ///< P = Mg
  /// The gravity force P = (0, 0, −Mg) (fixed frame, z up).
  Eigen::Vector3d gravity_force() const { return {0.0, 0.0, -mass * g}; }

  /// Checks M > 0, g ≥ 0 (finite), ρ finite, I symmetric (relative 1e-12) and positive definite.
  void validate() const;
};

using Body = BasicBody<>;

template <class Lazy>
void BasicBody<Lazy>::validate() const {
  constexpr const char* where = "Body";
  require(std::isfinite(mass) && mass > 0, arg_context(where, "mass"),
          "must be finite and positive, got ", mass);
  require(std::isfinite(g) && g >= 0, arg_context(where, "g"), "must be finite and >= 0, got ", g);
  using Matrix3 = walker::detail::lazy_t<Eigen::Matrix3d, Lazy>;
  const Matrix3& I = inertia;
  require_finite(I, where, "inertia");
  require_finite(rho, where, "rho");
  const double scale = I.cwiseAbs().maxCoeff();
  require(scale > 0, arg_context(where, "inertia"), "is zero");
  require((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale,
          arg_context(where, "inertia"), "is not symmetric (max |I - I^T| = ",
          (I - I.transpose()).cwiseAbs().maxCoeff(), ")");
  const Matrix3 sym = 0.5 * (I + I.transpose());
  const Eigen::LLT<Matrix3> llt(sym);
  require(llt.info() == Eigen::Success && llt.rcond() > 1e-14, arg_context(where, "inertia"),
          "is not positive definite (Cholesky ",
          llt.info() == Eigen::Success ? "reciprocal condition " : "failed", 
          llt.info() == Eigen::Success ? llt.rcond() : 0.0, ")");
}

/// [a]×: the cross-product matrix, [a]× b = a × b.
inline Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) { return linalg::skew(a); }

/// Q(q) for q = (w, x, y, z), normalised first (§2: v_fixed = Q v_body).
template <class Lazy = void>
Eigen::Matrix3d rotation_from_quaternion(const walker::detail::lazy_t<Eigen::Vector4d, Lazy>& q) {
  using Quaternion = walker::detail::lazy_t<Eigen::Quaterniond, Lazy>;
  const double n = q.norm();
  require(std::isfinite(n) && n > 0, arg_context("rotation_from_quaternion", "q"),
          "must be a finite non-zero quaternion");
  return Quaternion(q[0] / n, q[1] / n, q[2] / n, q[3] / n).toRotationMatrix();
}

/// Unit quaternion (w ≥ 0) of a rotation matrix.
template <class Lazy = void>
Eigen::Vector4d quaternion_from_rotation(const Eigen::Matrix3d& Q) {
  using Vector4 = walker::detail::lazy_t<Eigen::Vector4d, Lazy>;
  walker::detail::lazy_t<Eigen::Quaterniond, Lazy> q(Q);
  q.normalize();
  Vector4 v(q.w(), q.x(), q.y(), q.z());
  return v[0] < 0 ? Vector4(-v) : v;
}

/// The paper's attitude angles (§2): ψ about fixed x, θ about the new y, φ about body z'.
struct EulerAngles {
  double psi = 0;
  double theta = 0;
  double phi = 0;
};

/// Q = R_x(ψ) R_y(θ) R_z(φ) (§2, the corrected direction-cosine table).
template <class Lazy = void>
Eigen::Matrix3d rotation_from_euler(double psi, double theta, double phi) {
  using AngleAxis = walker::detail::lazy_t<Eigen::AngleAxisd, Lazy>;
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  return (AngleAxis(psi, Vector3::UnitX()) * AngleAxis(theta, Vector3::UnitY()) *
          AngleAxis(phi, Vector3::UnitZ()))
      .toRotationMatrix();
}

/// Inverse of rotation_from_euler for |θ| < π/2 (§2): θ = asin Q13, ψ = atan2(−Q23, Q33),
/// φ = atan2(−Q12, Q11).
inline EulerAngles euler_from_rotation(const Eigen::Matrix3d& Q) {
  EulerAngles a;
  a.theta = std::asin(std::clamp(Q(0, 2), -1.0, 1.0));
  a.psi = std::atan2(-Q(1, 2), Q(2, 2));
  a.phi = std::atan2(-Q(0, 1), Q(0, 0));
  return a;
}

/// Body components of ω from the Euler rates (4.6) (the angles of §2, Q = R_x(ψ) R_y(θ) R_z(φ)).
inline Eigen::Vector3d body_rate_from_euler_rates(const EulerAngles& a, double psi_dot,
                                                  double theta_dot, double phi_dot) {
  constexpr const char* where = "body_rate_from_euler_rates";
  require(std::isfinite(a.psi) && std::isfinite(a.theta) && std::isfinite(a.phi),
          arg_context(where, "angles"), "is not finite (", a.psi, ", ", a.theta, ", ", a.phi, ")");
  require(std::isfinite(psi_dot) && std::isfinite(theta_dot) && std::isfinite(phi_dot),
          arg_context(where, "rates"), "is not finite (", psi_dot, ", ", theta_dot, ", ", phi_dot, ")");
  const double ct = std::cos(a.theta), st = std::sin(a.theta);
  const double cf = std::cos(a.phi), sf = std::sin(a.phi);
  return {psi_dot * ct * cf + theta_dot * sf,   // (4.6) ω_x'
          -psi_dot * ct * sf + theta_dot * cf,  // (4.6) ω_y'
          psi_dot * st + phi_dot};              // (4.6) ω_z'
}

/// The Euler rates (ψ̇, θ̇, φ̇) from the body components of ω, (4.6) solved:
/// ψ̇ = (ω_x' cos φ − ω_y' sin φ)/cos θ, θ̇ = ω_x' sin φ + ω_y' cos φ, φ̇ = ω_z' − ψ̇ sin θ.
/// NumericalError at the gimbal singularity |cos θ| ≤ 1e-12 (θ = ±π/2: ψ̇ and φ̇ are not
/// determined by ω there).
inline Eigen::Vector3d euler_rates_from_body_rate(const EulerAngles& a, const Eigen::Vector3d& omega_b) {
  constexpr const char* where = "euler_rates_from_body_rate";
  require(std::isfinite(a.psi) && std::isfinite(a.theta) && std::isfinite(a.phi),
          arg_context(where, "angles"), "is not finite (", a.psi, ", ", a.theta, ", ", a.phi, ")");
  require_finite(omega_b, where, "omega_body");
  const double ct = std::cos(a.theta), st = std::sin(a.theta);
  require<NumericalError>(std::abs(ct) > 1e-12, where, ": theta = ", a.theta,
                          " is at the gimbal singularity of (4.6) (|cos theta| = ", std::abs(ct),
                          " <= 1e-12): psi' and phi' are not determined by the body rate");
  const double cf = std::cos(a.phi), sf = std::sin(a.phi);
  const double psi_dot = (omega_b.x() * cf - omega_b.y() * sf) / ct;  // (4.6) solved
  return {psi_dot, omega_b.x() * sf + omega_b.y() * cf, omega_b.z() - psi_dot * st};
}

WALKER_INSTANCE(biped_body, struct BasicBody<void>)
WALKER_INSTANCE(biped_body, Eigen::Matrix3d rotation_from_quaternion<>(const Eigen::Vector4d&))
WALKER_INSTANCE(biped_body, Eigen::Vector4d quaternion_from_rotation<>(const Eigen::Matrix3d&))
WALKER_INSTANCE(biped_body, Eigen::Matrix3d rotation_from_euler<>(double, double, double))

}  // namespace walker::biped
