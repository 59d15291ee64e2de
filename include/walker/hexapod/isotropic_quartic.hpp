// walker/hexapod/isotropic_quartic.hpp — the isotropic-leg model's characteristic
// polynomials (hexapod.md §5, the paper's (3.1)–(3.7)) and the section-4 estimates.
//
// Per normal mode n (modal mass M_n) the 2-DOF determinant (3.4) expands to the quartic (3.6)
//   S_n(z) = a4 z^4 + a3 z^3 + a2 z^2 + a1 z + a0,
//   a4 = M_n(m+m0) + m m0,  a3 = β(M_n+m0) + β0(M_n+m),
//   a2 = γ(M_n+m) + c(M_n+m0) + k c M_n + β β0   (the printed a2 lacks ββ0; hexapod.md §11.12),
//   a1 = c β0 + γ β,  a0 = c γ,
// which is affine in the force-feedback gain k: S_n = p0 + k p1 with p1 = c M_n z^2.
#pragma once

#include <cmath>

#include "walker/error.hpp"
#include "walker/instance.hpp"
#include "walker/poly/polynomial.hpp"

namespace walker::hexapod {

/// Isotropic-leg parameters (3.1): A_i = mE, A_i^0 = m0 E, C_i = cE, B_i = βE, B_i^0 = β0 E,
/// G_i = γE, A_i^* = 0. SI units. Validated by validate().
struct IsotropicLeg {
  double m = 0;      ///< leg mass moving with the foot displacement y [kg], >= 0
  double m0 = 0;     ///< rotor inertia reduced to the foot [kg], > 0
  double c = 0;      ///< sensor (leg) stiffness [N/m], > 0
  double beta = 0;   ///< sensor damping [N s/m], > 0
  double beta0 = 0;  ///< motor damping reduced to the foot [N s/m], > 0
  double gamma = 0;  ///< position-servo stiffness reduced to the foot [N/m], > 0

  void validate(const char* where = "IsotropicLeg") const {
    auto check = [where](double v, const char* name, bool allow_zero) {
      require(std::isfinite(v), arg_context(where, name), "is not finite (", v, ")");
      require(allow_zero ? v >= 0 : v > 0, arg_context(where, name), "must be ",
              allow_zero ? "non-negative" : "positive", ", got ", v);
    };
    check(m, "m", true);
    check(m0, "m0", false);
    check(c, "c", false);
    check(beta, "beta", false);
    check(beta0, "beta0", false);
    check(gamma, "gamma", false);
  }
};

namespace detail {
inline void check_modal_mass(double Mn, const char* where) {
  require(std::isfinite(Mn) && Mn > 0, arg_context(where, "Mn"),
          "modal mass must be positive and finite, got ", Mn);
}
inline void check_gain(double k, const char* where) {
  require(std::isfinite(k), arg_context(where, "k"), "is not finite (", k, ")");
}
}  // namespace detail

/// The affine parts (p0, p1) of the quartic (3.6): S_n(z; k) = p0(z) + k p1(z).
struct AffineQuartic {
  poly::Polynomial<double> p0;
  poly::Polynomial<double> p1;
};

/// (3.6) split as p0 + k p1 (coefficients ascending inside Polynomial).
template <class = void>
AffineQuartic isotropic_quartic_affine(const IsotropicLeg& leg, double Mn) {
  constexpr const char* where = "isotropic_quartic_affine";
  leg.validate(where);
  detail::check_modal_mass(Mn, where);
  const double m = leg.m, m0 = leg.m0, c = leg.c, b = leg.beta, b0 = leg.beta0, g = leg.gamma;
  Eigen::Matrix<double, 5, 1> a0;
  a0 << c * g,                                   // a0
      c * b0 + g * b,                            // a1
      g * (Mn + m) + c * (Mn + m0) + b * b0,     // a2 at k = 0
      b * (Mn + m0) + b0 * (Mn + m),             // a3
      Mn * (m + m0) + m * m0;                    // a4
  Eigen::Matrix<double, 3, 1> a1;
  a1 << 0, 0, c * Mn;                            // k c M_n z^2
  return {poly::Polynomial<double>(a0), poly::Polynomial<double>(a1)};
}

/// The quartic (3.6) at gain k.
template <class = void>
poly::Polynomial<double> isotropic_quartic(const IsotropicLeg& leg, double Mn, double k) {
  detail::check_gain(k, "isotropic_quartic");
  const auto parts = isotropic_quartic_affine(leg, Mn);
  return parts.p0 + parts.p1 * k;
}

/// The quartic (3.6) with a2 AS PRINTED in the paper, i.e. WITHOUT the +ββ0 term — a misprint
/// (hexapod.md §11.12): its roots do not reproduce the full model's. Provided only so that
/// tests can show the mismatch; use isotropic_quartic() for anything else.
template <class = void>
poly::Polynomial<double> printed_quartic(const IsotropicLeg& leg, double Mn, double k) {
  constexpr const char* where = "printed_quartic";
  detail::check_gain(k, where);
  auto c = isotropic_quartic(leg, Mn, k).coefficients();
  c[2] -= leg.beta * leg.beta0;  // the printed a2 lacks ββ0
  return poly::Polynomial<double>(c);
}

namespace detail {
/// Unchecked ascending coefficients of (3.6) at gain k (fixed size, no allocation); for inner
/// loops on parameters validated elsewhere. Same formula as isotropic_quartic_affine().
inline Eigen::Matrix<double, 5, 1> quartic_coefficients(const IsotropicLeg& leg, double Mn,
                                                        double k) {
  const double m = leg.m, m0 = leg.m0, c = leg.c, b = leg.beta, b0 = leg.beta0, g = leg.gamma;
  Eigen::Matrix<double, 5, 1> a;
  a << c * g, c * b0 + g * b, g * (Mn + m) + c * (Mn + m0) + k * c * Mn + b * b0,
      b * (Mn + m0) + b0 * (Mn + m), Mn * (m + m0) + m * m0;
  return a;
}
/// Unchecked ascending coefficients of the redistribution pair (5.1) at gain k.
inline Eigen::Vector3d redistribution_coefficients(const IsotropicLeg& leg, double k) {
  return Eigen::Vector3d((1 + k) * leg.c + leg.gamma, leg.beta + leg.beta0, leg.m + leg.m0);
}
}  // namespace detail

/// The redistribution pair of §5.1: (m+m0) z^2 + (β+β0) z + (1+k)c + γ (3N−6 copies).
template <class = void>
poly::Polynomial<double> redistribution_quadratic(const IsotropicLeg& leg, double k) {
  constexpr const char* where = "redistribution_quadratic";
  leg.validate(where);
  detail::check_gain(k, where);
  Eigen::Vector3d a;
  a << (1 + k) * leg.c + leg.gamma, leg.beta + leg.beta0, leg.m + leg.m0;
  return poly::Polynomial<double>(a);
}

/// The rigid-leg limit (3.5): [(1+k)M_n + m0] z^2 + β0 z + γ.
template <class = void>
poly::Polynomial<double> rigid_leg_quadratic(const IsotropicLeg& leg, double Mn, double k) {
  constexpr const char* where = "rigid_leg_quadratic";
  leg.validate(where);
  detail::check_modal_mass(Mn, where);
  detail::check_gain(k, where);
  Eigen::Vector3d a;
  a << leg.gamma, leg.beta0, (1 + k) * Mn + leg.m0;
  return poly::Polynomial<double>(a);
}

/// Leading term of the stability degree (3.7) for k -> ∞: δ_n ≈ (cβ0 + γβ)/(2 k c M_n).
inline double stability_degree_asymptote(const IsotropicLeg& leg, double Mn, double k) {
  constexpr const char* where = "stability_degree_asymptote";
  leg.validate(where);
  detail::check_modal_mass(Mn, where);
  require(std::isfinite(k) && k > 0, arg_context(where, "k"), "must be positive, got ", k);
  const double delta = (leg.c * leg.beta0 + leg.gamma * leg.beta) / (2 * k * leg.c * Mn);
  // a tiny k (5e-324, the hypothesis fuzz profile) overflows the k -> inf asymptote
  require<NumericalError>(std::isfinite(delta), where, ": the asymptote (3.7) overflows the "
                          "floating-point range at k = ", k, " (it is the leading term for k -> inf)");
  return delta;
}

/// The paper's section-4 closed-form estimates (hexapod.md §5.5), in Hz and dimensionless.
struct Section4Estimates {
  double fast_hz;        ///< ν_f = (k c / m0)^{1/2} / 2π
  double slow_hz;        ///< ν_s = [γ/(m0 + k M)]^{1/2} / 2π
  double xi_paper;       ///< ξ = β0 [γ(m0 + k M)]^{-1/2}, the paper's "damping coefficient"
  double zeta_rigid;     ///< damping ratio of (3.5): β0 / (2 [γ(m0 + (1+k) M)]^{1/2})
};

inline Section4Estimates section4_estimates(const IsotropicLeg& leg, double M, double k) {
  constexpr const char* where = "section4_estimates";
  leg.validate(where);
  detail::check_modal_mass(M, where);
  require(std::isfinite(k) && k >= 0, arg_context(where, "k"), "must be >= 0, got ", k);
  const double two_pi = 2 * 3.14159265358979323846;
  Section4Estimates e;
  e.fast_hz = std::sqrt(k * leg.c / leg.m0) / two_pi;
  e.slow_hz = std::sqrt(leg.gamma / (leg.m0 + k * M)) / two_pi;
  e.xi_paper = leg.beta0 / std::sqrt(leg.gamma * (leg.m0 + k * M));
  e.zeta_rigid = leg.beta0 / (2 * std::sqrt(leg.gamma * (leg.m0 + (1 + k) * M)));
  return e;
}

WALKER_INSTANCE(hexapod_isotropic_quartic,
                AffineQuartic isotropic_quartic_affine<>(const IsotropicLeg&, double))
WALKER_INSTANCE(hexapod_isotropic_quartic,
                poly::Polynomial<double> isotropic_quartic<>(const IsotropicLeg&, double, double))
WALKER_INSTANCE(hexapod_isotropic_quartic,
                poly::Polynomial<double> printed_quartic<>(const IsotropicLeg&, double, double))
WALKER_INSTANCE(hexapod_isotropic_quartic,
                poly::Polynomial<double> redistribution_quadratic<>(const IsotropicLeg&, double))
WALKER_INSTANCE(hexapod_isotropic_quartic,
                poly::Polynomial<double> rigid_leg_quadratic<>(const IsotropicLeg&, double,
                                                               double))

}  // namespace walker::hexapod
