// walker/biped/approximations.hpp — the paper's analytic approximations of the natural periodic
// comfortable gait (biped.md §11): the first approximation (4.10), the mean momentum l_y⁰, the
// second approximation (4.11) (with the corrected 1728), the spin (4.12) with its continuation
// (4.13), and Δφ. Every function takes τ over the whole line (period 4) with the continuation
// rules of §11: θ(τ) → θ(ξ), ψ(τ) → −ψ(ξ), ξ = τ − 2 on [2, 4); φ by (4.13).
#pragma once

#include <walker/biped/comfortable_gait.hpp>
#include <walker/error.hpp>

#include <cmath>

namespace walker::biped {

namespace detail {
inline void require_finite_args(const char* where, double tau, double a, double b) {
  require(std::isfinite(tau), arg_context(where, "tau"), "is not finite (", tau, ")");
  require(std::isfinite(a) && std::isfinite(b), where, ": parameters are not finite (", a, ", ",
          b, ")");
}
/// τ mod 4 split into (ξ ∈ [0, 2), second half?).
inline double half_position(double tau, bool& second) {
  double s = reduce_period4(tau);
  second = s >= 2.0;
  return second ? s - 2.0 : s;
}
}  // namespace detail

/// θ1 = n0 τ(τ−1)(τ−2)/6 + θ0 (4.10), continued by θ(τ) → θ(ξ).
inline double theta_first(double tau, double n0, double theta0 = 0) {
  detail::require_finite_args("theta_first", tau, n0, theta0);
  bool second;
  const double x = detail::half_position(tau, second);
  return n0 * x * (x - 1) * (x - 2) / 6.0 + theta0;  // (4.10)
}

/// ψ1 = n1 τ(τ−2)/2 + ψ0 (4.10), continued by ψ(τ) → −ψ(ξ).
inline double psi_first(double tau, double n1, double psi0 = 0) {
  detail::require_finite_args("psi_first", tau, n1, psi0);
  bool second;
  const double x = detail::half_position(tau, second);
  const double v = 0.5 * n1 * x * (x - 2) + psi0;  // (4.10)
  return second ? -v : v;
}

/// l_y⁰ ≈ −(2/315) n1² (§11).
inline double ly0_first(double n1) {
  require(std::isfinite(n1), arg_context("ly0_first", "n1"), "is not finite (", n1, ")");
  return -2.0 / 315.0 * n1 * n1;
}

/// l_y⁰ ≈ −(2/315) n1² / (1 − n1²/15) (§11; requires n1² < 15).
inline double ly0_first_resummed(double n1) {
  require(std::isfinite(n1) && n1 * n1 < 15.0, arg_context("ly0_first_resummed", "n1"),
          "must be finite with n1² < 15, got ", n1);
  return -2.0 / 315.0 * n1 * n1 / (1.0 - n1 * n1 / 15.0);
}

/// Second-order correction θ2 = −n0 n1² τ(τ−1)(τ−2) P4(τ)/5040 of (4.11) (θ0 = ψ0 = 0).
inline double theta_second_correction(double tau, double n0, double n1) {
  detail::require_finite_args("theta_second_correction", tau, n0, n1);
  bool second;
  const double x = detail::half_position(tau, second);
  const double P4 = (((45 * x - 180) * x + 168) * x + 24) * x + 16;  // (4.11)
  return -n0 * n1 * n1 / 5040.0 * x * (x - 1) * (x - 2) * P4;
}

/// Second-order correction ψ2 = n0² n1 τ³(τ−2)³(3τ−4)(3τ−2)/1728 of (4.11) (corrected 1728).
inline double psi_second_correction(double tau, double n0, double n1) {
  detail::require_finite_args("psi_second_correction", tau, n0, n1);
  bool second;
  const double x = detail::half_position(tau, second);
  const double u = x * (x - 2);
  const double v = n0 * n0 * n1 / 1728.0 * u * u * u * (3 * x - 4) * (3 * x - 2);  // (4.11)
  return second ? -v : v;
}

/// θ ≈ θ1 + θ2 (4.10), (4.11), θ0 = 0.
inline double theta_second(double tau, double n0, double n1) {
  return theta_first(tau, n0) + theta_second_correction(tau, n0, n1);
}

/// ψ ≈ ψ1 + ψ2 (4.10), (4.11), ψ0 = 0.
inline double psi_second(double tau, double n0, double n1) {
  return psi_first(tau, n1) + psi_second_correction(tau, n0, n1);
}

/// φ − φ0 of (4.12) on [0, 2], continued by (4.13): φ(τ) → φ(2) + φ0 − φ(τ − 2) on [2, 4).
inline double phi_approx(double tau, double n0, double n1, double K0, double phi0 = 0) {
  detail::require_finite_args("phi_approx", tau, n0, n1);
  require(std::isfinite(K0) && K0 > 0, arg_context("phi_approx", "K0"),
          "must be finite and positive, got ", K0);
  require(std::isfinite(phi0), arg_context("phi_approx", "phi0"), "is not finite (", phi0, ")");
  auto f = [&](double x) {  // (4.12)
    const double P1 = 2 * (((3 * x - 15) * x + 25) * x - 15);
    const double P2 = ((9 * x - 45) * x + 70) * x - 30;
    return n1 * n0 / 180.0 * x * x * ((K0 - 1) * P1 - K0 * P2);
  };
  bool second;
  const double x = detail::half_position(tau, second);
  return second ? phi0 + f(2.0) - f(x) : phi0 + f(x);  // (4.13)
}

/// Δφ = φ(2) − φ0 ≈ (2/45) n0 n1 (1 − 2 K0) (§11).
inline double delta_phi_approx(double n0, double n1, double K0) {
  require(std::isfinite(n0) && std::isfinite(n1), "delta_phi_approx: parameters are not finite (",
          n0, ", ", n1, ")");
  require(std::isfinite(K0) && K0 > 0, arg_context("delta_phi_approx", "K0"),
          "must be finite and positive, got ", K0);
  return 2.0 / 45.0 * n0 * n1 * (1.0 - 2.0 * K0);
}

}  // namespace walker::biped
