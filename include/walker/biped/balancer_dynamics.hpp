// walker/biped/balancer_dynamics.hpp — the balancer's equations of motion (biped.md §3): the
// moment equation (1.4) in its general weighted form (single support W = E; double support
// with the load-transfer weights of (1.5)), solved for ω̇ as a 3×3 linear system when ρ ≠ 0,
// and the reactions R of (1.1) split as R_j = W_j R ((1.3), (1.5)).
#pragma once

#include <walker/biped/body.hpp>
#include <walker/biped/trajectory.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <cmath>

namespace walker::biped {

/// One loaded contact: the support point r_j and the diagonal of its weight W_j (§3; the
/// weights of all loaded contacts sum to E).
struct LoadedContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d weight = Eigen::Vector3d::Ones();
};

/// The loaded contacts at one instant: one (single support) or two (double support).
struct ContactLoads {
  int count = 1;
  std::array<LoadedContact, 2> contact{};
};

/// ω̇, the reactions and the conditioning of the ω̇ system at one instant.
struct BalancerAcceleration {
  Eigen::Vector3d omega_dot = Eigen::Vector3d::Zero();       ///< fixed frame
  Eigen::Vector3d omega_dot_body = Eigen::Vector3d::Zero();  ///< body frame, Qᵀ ω̇
  Eigen::Vector3d R = Eigen::Vector3d::Zero();               ///< total reaction (1.1)
  std::array<Eigen::Vector3d, 2> R_contact{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< W_j R
  double rcond = 1;  ///< reciprocal 1-norm condition number of the ω̇ matrix
};

/// The general weighted form of (1.4) (biped.md §3), s_j = r_j − r0, ρ = Q ρ_b, I_fix = Q I Qᵀ:
///   [I_fix + M Σ_j [s_j]× W_j [ρ]×] ω̇ = ρ × (P − M r̈0) − ω × I_fix ω
///                                      + Σ_j s_j × W_j (−P + M r̈0 + M ω × (ω × ρ)),
/// then R = −P + M(r̈0 + ω̇ × ρ + ω × (ω × ρ)) (1.1) and R_j = W_j R ((1.3), (1.5)).
/// NumericalError when the matrix's reciprocal condition number falls below min_rcond (it can
/// become singular for ρ ≠ 0 when ρ · (ρ + d) is sufficiently negative).
template <class Lazy = void>
BalancerAcceleration balancer_acceleration(const Body& body,
                                           const detail::lazy_t<Eigen::Matrix3d, Lazy>& Q,
                                           const Eigen::Vector3d& omega_body,
                                           const detail::lazy_t<SuspensionState, Lazy>& r0,
                                           const detail::lazy_t<ContactLoads, Lazy>& loads,
                                           double min_rcond = 1e-10, double t = 0) {
  using Vector3 = detail::lazy_t<Eigen::Vector3d, Lazy>;  // Eigen::Vector3d, analysed on use
  using Matrix3 = detail::lazy_t<Eigen::Matrix3d, Lazy>;  // Eigen::Matrix3d, analysed on use
  const double M = body.mass;
  const Vector3 P = body.gravity_force();
  const Vector3 rho = Q * body.rho;
  const Matrix3 I_fix = Q * body.inertia * Q.transpose();
  const Vector3 omega = Q * omega_body;
  const Vector3 centripetal = omega.cross(omega.cross(rho));  // ω × (ω × ρ)
  const Vector3 drive = -P + M * r0.a + M * centripetal;
  Matrix3 A = I_fix;
  Vector3 rhs = rho.cross(P - M * r0.a) - omega.cross(I_fix * omega);
  const Matrix3 rho_x = cross_matrix(rho);
  for (int j = 0; j < loads.count; ++j) {
    const auto& c = loads.contact[static_cast<std::size_t>(j)];
    const Vector3 s = c.point - r0.r;
    A.noalias() += M * cross_matrix(s) * c.weight.asDiagonal() * rho_x;
    rhs += s.cross(c.weight.cwiseProduct(drive));
  }
  detail::lazy_t<BalancerAcceleration, Lazy> out;
  const Matrix3 Ainv = A.inverse();  // 3×3: cofactor formula
  out.rcond = 1.0 / (A.cwiseAbs().colwise().sum().maxCoeff() * Ainv.cwiseAbs().colwise().sum().maxCoeff());
  if (!(out.rcond >= min_rcond))
    fail<NumericalError>("balancer_acceleration: the ω' matrix I + M Σ [s_j]x W_j [ρ]x is near "
                         "singular at t = ", t, " (reciprocal condition number ", out.rcond,
                         " < min_rcond = ", min_rcond, "; ρ · (ρ + d) = ",
                         rho.dot(rho + r0.r - loads.contact[0].point), ")");
  out.omega_dot = Ainv * rhs;
  out.omega_dot_body = Q.transpose() * out.omega_dot;
  out.R = -P + M * (r0.a + out.omega_dot.cross(rho) + centripetal);  // (1.1)
  for (int j = 0; j < loads.count; ++j)
    out.R_contact[static_cast<std::size_t>(j)] = loads.contact[static_cast<std::size_t>(j)].weight.cwiseProduct(out.R);
  return out;
}

/// Standing still (biped.md §7, (3.1)): with ρ = 0 and r0, r_ν constant,
/// L(t) = L(0) + t (r0 − r_ν) × P exactly, for any inertia tensor.
template <class Lazy = void>
Eigen::Vector3d standing_still_momentum(const Body& body,
                                        const detail::lazy_t<Eigen::Vector3d, Lazy>& r0,
                                        const Eigen::Vector3d& r_support,
                                        const Eigen::Vector3d& L0, double t) {
  constexpr const char* where = "standing_still_momentum";
  require_finite(r0, where, "r0");
  require_finite(r_support, where, "r_support");
  require_finite(L0, where, "L0");
  require(std::isfinite(t), arg_context(where, "t"), "is not finite (", t, ")");
  detail::lazy_t<Eigen::Vector3d, Lazy> L =  // not const: returned by move
      L0 + t * (r0 - r_support).cross(body.gravity_force());  // (3.1)
  require<NumericalError>(L.allFinite(), where, ": L(t) overflows the floating-point range (t = ", t,
                          ", |r0 - r_support| = ", (r0 - r_support).norm(), ")");
  return L;
}

WALKER_INSTANCE(biped_balancer_dynamics,
                BalancerAcceleration balancer_acceleration<>(const Body&, const Eigen::Matrix3d&,
                                                             const Eigen::Vector3d&,
                                                             const SuspensionState&,
                                                             const ContactLoads&, double, double))
WALKER_INSTANCE(biped_balancer_dynamics,
                Eigen::Vector3d standing_still_momentum<>(const Body&, const Eigen::Vector3d&,
                                                          const Eigen::Vector3d&,
                                                          const Eigen::Vector3d&, double))

}  // namespace walker::biped
