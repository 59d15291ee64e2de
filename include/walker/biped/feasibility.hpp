// walker/biped/feasibility.hpp — the per-contact feasibility conditions of biped.md §5 on a
// support reaction R_j at a contact with unit surface normal n_j and friction coefficient K^j:
//   no lift-off          n·R > 0,
//   friction cone (2.1)  m = K (R·n) − |R − n (R·n)| ≥ 0,
//   push (2.2)           (R·τ̂)(e_ν·τ̂) ≥ 0,  τ̂ = ṙ0/|ṙ0|,  e_ν = (r0 − r_ν)/|r0 − r_ν|
// (the surface pushes the leg; dropped for suction cups or claws, §5 item 3). For ρ = 0 and
// r̈0 = 0 (standing still, comfortable gait) R = (0, 0, Mg): on horizontal ground m = K M g
// and on a horizontal path the push quantity is 0 (2.2 holds with equality).
// The kinematic condition of §5 item 4 (reachability) is in legs.hpp.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace walker::biped {

/// The three conditions of §5 at one contact: the values and whether each holds.
struct ContactConditions {
  double normal_force = 0;     ///< n·R
  double friction_margin = 0;  ///< K (R·n) − |R − n (R·n)|, (2.1)
  double push = 0;             ///< (R·τ̂)(e_ν·τ̂), (2.2); NaN if undefined and not required
  bool lift_off_ok = false;    ///< n·R > 0
  bool friction_ok = false;    ///< friction_margin ≥ 0
  bool push_ok = false;        ///< push ≥ 0, or true when (2.2) is not required
  /// All three conditions hold.
  bool feasible() const { return lift_off_ok && friction_ok && push_ok; }
};

namespace detail {
using walker::detail::lazy_t;  // walker/instance.hpp

/// v/|v| without overflow; the zero vector for v = 0.
template <class Lazy = void>
Eigen::Vector3d feasibility_unit(const detail::lazy_t<Eigen::Vector3d, Lazy>& v) {
  const double m = v.cwiseAbs().maxCoeff();
  if (m == 0) return detail::lazy_t<Eigen::Vector3d, Lazy>::Zero();
  return (v / m).normalized();
}

/// n validated (finite, |n| = 1 to 1e-12) and renormalised.
template <class Lazy = void>
Eigen::Vector3d feasibility_normal(const char* where, const detail::lazy_t<Eigen::Vector3d, Lazy>& n) {
  require_finite(n, where, "n");
  const double nn = n.norm();
  require(std::abs(nn - 1) <= 1e-12, arg_context(where, "n"),
          "must be a unit surface normal (|n| = ", nn, ", tolerance 1e-12)");
  return n / nn;
}

inline void feasibility_require_K(const char* where, double K) {
  require(std::isfinite(K) && K >= 0, arg_context(where, "K"),
          "friction coefficient must be finite and non-negative, got ", K);
}

/// K (R·n) − |R − n (R·n)| for a unit n, (2.1).
template <class Lazy = void>
double feasibility_friction(const detail::lazy_t<Eigen::Vector3d, Lazy>& R, const Eigen::Vector3d& n, double K) {
  const double Rn = R.dot(n);
  return K * Rn - (R - n * Rn).norm();  // (2.1)
}

/// τ̂ and e_ν of (2.2), or an error naming r0dot / r_support when they are undefined.
template <class Lazy = void>
double feasibility_push(const char* where, const Eigen::Vector3d& R,
                        const detail::lazy_t<Eigen::Vector3d, Lazy>& r0, const Eigen::Vector3d& r_support,
                        const Eigen::Vector3d& r0dot) {
  using Vector3 = detail::lazy_t<Eigen::Vector3d, Lazy>;
  const Vector3 tau = feasibility_unit(r0dot);
  require(tau.squaredNorm() > 0, arg_context(where, "r0dot"),
          "is zero: the tangent tau = r0dot/|r0dot| of the path of O is undefined");
  const Vector3 d = r0 - r_support;
  require(d.allFinite(), arg_context(where, "r_support"), "r0 - r_support overflows");
  const Vector3 e = feasibility_unit(d);
  require(e.squaredNorm() > 0, arg_context(where, "r_support"),
          "coincides with 'r0': e_nu = (r0 - r_nu)/|r0 - r_nu| is undefined");
  return R.dot(tau) * e.dot(tau);  // (2.2)
}

}  // namespace detail

/// Normal component n·R of the reaction (§5 item 1: no lift-off iff > 0); n unit to 1e-12.
template <class Lazy = void>
double normal_force(const detail::lazy_t<Eigen::Vector3d, Lazy>& R, const Eigen::Vector3d& n) {
  constexpr const char* where = "normal_force";
  require_finite(R, where, "R");
  const detail::lazy_t<Eigen::Vector3d, Lazy> nh = detail::feasibility_normal(where, n);
  return R.dot(nh);
}

/// Friction-cone margin (2.1): K (R·n) − |R − n (R·n)|; the reaction is inside the cone iff
/// ≥ 0. n unit to 1e-12, K ≥ 0 finite.
template <class Lazy = void>
double friction_margin(const detail::lazy_t<Eigen::Vector3d, Lazy>& R, const Eigen::Vector3d& n, double K) {
  constexpr const char* where = "friction_margin";
  require_finite(R, where, "R");
  const detail::lazy_t<Eigen::Vector3d, Lazy> nh = detail::feasibility_normal(where, n);
  detail::feasibility_require_K(where, K);
  return detail::feasibility_friction(R, nh, K);
}

/// Push quantity (2.2): (R·τ̂)(e_ν·τ̂) with τ̂ = ṙ0/|ṙ0| and e_ν = (r0 − r_ν)/|r0 − r_ν|; the
/// surface pushes the leg iff ≥ 0. Throws InvalidArgument for ṙ0 = 0 or r0 = r_ν.
template <class Lazy = void>
double push_quantity(const Eigen::Vector3d& R, const Eigen::Vector3d& r0,
                     const Eigen::Vector3d& r_support, const Eigen::Vector3d& r0dot) {
  constexpr const char* where = "push_quantity";
  require_finite(R, where, "R");
  require_finite(r0, where, "r0");
  require_finite(r_support, where, "r_support");
  require_finite(r0dot, where, "r0dot");
  return detail::feasibility_push(where, R, r0, r_support, r0dot);
}

/// All conditions of §5 at one contact. With require_push = false (suction cups, claws: §5
/// item 3) (2.2) is not checked (push_ok = true); push is still reported when defined and is
/// NaN when ṙ0 = 0 or r0 = r_ν (with require_push = true these raise InvalidArgument).
/// Lift-off and (2.1) are always checked as stated (biped.md §5 gives no relaxed form).
template <class Lazy = void>
ContactConditions contact_conditions(const Eigen::Vector3d& R, const Eigen::Vector3d& n,
                                     double K, const detail::lazy_t<Eigen::Vector3d, Lazy>& r0,
                                     const Eigen::Vector3d& r_support,
                                     const Eigen::Vector3d& r0dot,
                                     bool require_push = true) {
  constexpr const char* where = "contact_conditions";
  require_finite(R, where, "R");
  const detail::lazy_t<Eigen::Vector3d, Lazy> nh = detail::feasibility_normal(where, n);
  detail::feasibility_require_K(where, K);
  require_finite(r0, where, "r0");
  require_finite(r_support, where, "r_support");
  require_finite(r0dot, where, "r0dot");
  ContactConditions c;
  c.normal_force = R.dot(nh);
  c.friction_margin = detail::feasibility_friction(R, nh, K);  // (2.1)
  if (require_push) {
    c.push = detail::feasibility_push(where, R, r0, r_support, r0dot);  // (2.2)
    c.push_ok = c.push >= 0;
  } else {
    const bool defined = r0dot.cwiseAbs().maxCoeff() > 0 && (r0 - r_support).allFinite() &&
                         (r0 - r_support).cwiseAbs().maxCoeff() > 0;
    c.push = defined ? detail::feasibility_push(where, R, r0, r_support, r0dot)
                     : std::numeric_limits<double>::quiet_NaN();
    c.push_ok = true;
  }
  c.lift_off_ok = c.normal_force > 0;
  c.friction_ok = c.friction_margin >= 0;
  return c;
}

WALKER_INSTANCE(biped_feasibility, Eigen::Vector3d detail::feasibility_unit<>(const Eigen::Vector3d&))
WALKER_INSTANCE(biped_feasibility,
                Eigen::Vector3d detail::feasibility_normal<>(const char*, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_feasibility,
                double detail::feasibility_friction<>(const Eigen::Vector3d&,
                                                      const Eigen::Vector3d&, double))
WALKER_INSTANCE(biped_feasibility,
                double detail::feasibility_push<>(const char*, const Eigen::Vector3d&,
                                                  const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                  const Eigen::Vector3d&))
WALKER_INSTANCE(biped_feasibility,
                double normal_force<>(const Eigen::Vector3d&, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_feasibility,
                double friction_margin<>(const Eigen::Vector3d&, const Eigen::Vector3d&, double))
WALKER_INSTANCE(biped_feasibility,
                double push_quantity<>(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                       const Eigen::Vector3d&, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_feasibility,
                ContactConditions contact_conditions<>(const Eigen::Vector3d&,
                                                       const Eigen::Vector3d&, double,
                                                       const Eigen::Vector3d&,
                                                       const Eigen::Vector3d&,
                                                       const Eigen::Vector3d&, bool))

}  // namespace walker::biped
