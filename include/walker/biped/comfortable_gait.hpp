// walker/biped/comfortable_gait.hpp — the comfortable gait of biped.md §8 (the paper's
// (4.1)–(4.5)): the suspension point moves uniformly along x, ρ = 0, footholds alternate at
// ±y0. Here: the zero-mean periodic part Δl(τ) of the dimensionless angular momentum (4.5),
// its τ-derivative, the feasibility condition (4.4) Δ0 = −VT/4, and the dimensionless
// parameters n0, n1, K0 of (4.7) from physical inputs.
#pragma once

#include <walker/error.hpp>

#include <algorithm>
#include <cmath>

namespace walker::biped {

/// Zero-mean periodic part of the dimensionless angular momentum (l_x, l_y), (4.5).
struct DeltaL {
  double x = 0;
  double y = 0;
};

namespace detail {
/// τ reduced to [0, 4) (period 4 of (4.5)).
inline double reduce_period4(double tau) {
  double s = tau - 4.0 * std::floor(tau / 4.0);
  if (s >= 4.0) s = 0.0;  // rounding of tiny negative τ
  if (s < 0.0) s = 0.0;
  return s;
}
}  // namespace detail

/// Δl(τ) of (4.5), extended with period 4; branch 2 ≤ τ < 4 at τ = 2 (continuous there).
inline DeltaL delta_l(double tau) {
  require(std::isfinite(tau), arg_context("delta_l", "tau"), "is not finite (", tau, ")");
  const double s = detail::reduce_period4(tau);
  if (s < 2.0) return {s - 1.0, 1.0 / 3.0 + 0.5 * s * s - s};  // (4.5), 0 ≤ τ < 2
  const double x = s - 2.0;
  return {3.0 - s, 1.0 / 3.0 + 0.5 * x * x - x};  // (4.5), 2 ≤ τ < 4
}

/// dΔl/dτ (the right derivative at the kinks τ = 0, 2 mod 4).
inline DeltaL delta_l_derivative(double tau) {
  require(std::isfinite(tau), arg_context("delta_l_derivative", "tau"), "is not finite (", tau,
          ")");
  const double s = detail::reduce_period4(tau);
  if (s < 2.0) return {1.0, s - 1.0};
  return {-1.0, s - 3.0};
}

/// Foothold offset Δ0 = x0 − x_ν⁰ of the feasible (bounded-momentum) gait, (4.4): −VT/4.
inline double feasible_offset(double V, double T) {
  constexpr const char* where = "feasible_offset";
  require(std::isfinite(V), arg_context(where, "V"), "is not finite (", V, ")");
  require(std::isfinite(T) && T > 0, arg_context(where, "T"), "must be finite and positive, got ",
          T);
  return -V * T / 4.0;  // (4.4)
}

/// Whether Δ0 satisfies (4.4) to |Δ0 + VT/4| ≤ rel_tol · max(|VT/4|, tiny) (L stays bounded).
inline bool is_feasible(double Delta0, double V, double T, double rel_tol = 1e-12) {
  require(std::isfinite(Delta0), arg_context("is_feasible", "Delta0"), "is not finite (", Delta0,
          ")");
  require(std::isfinite(rel_tol) && rel_tol >= 0, arg_context("is_feasible", "rel_tol"),
          "must be finite and non-negative, got ", rel_tol);
  const double d = feasible_offset(V, T);
  return std::abs(Delta0 - d) <= rel_tol * std::max(std::abs(d), 1e-300);
}

/// Physical inputs of the comfortable gait (SI units).
struct GaitPhysical {
  double P = 0;   ///< weight Mg > 0 [N]
  double V = 0;   ///< speed of O along x, ≥ 0 [m/s]
  double T = 0;   ///< gait period (two steps) > 0 [s]; T0 = T/4
  double y0 = 0;  ///< half track width ≥ 0 [m]
  double A = 0;   ///< equatorial moment of inertia about O > 0 [kg m²]
  double C = 0;   ///< polar moment of inertia > 0 [kg m²]
};

/// Dimensionless parameters of (4.7).
struct GaitParameters {
  double n0 = 0;  ///< P V T0³ / A
  double n1 = 0;  ///< P y0 T0² / A
  double K0 = 1;  ///< A / C
};

/// n0 = P V T0³/A, n1 = P y0 T0²/A, K0 = A/C with T0 = T/4 (§1, (4.7)).
inline GaitParameters dimensionless_parameters(const GaitPhysical& g) {
  constexpr const char* where = "dimensionless_parameters";
  auto positive = [&](double v, const char* name) {
    require(std::isfinite(v) && v > 0, arg_context(where, name),
            "must be finite and positive, got ", v);
  };
  auto non_negative = [&](double v, const char* name) {
    require(std::isfinite(v) && v >= 0, arg_context(where, name),
            "must be finite and non-negative, got ", v);
  };
  positive(g.P, "P");
  non_negative(g.V, "V");
  positive(g.T, "T");
  non_negative(g.y0, "y0");
  positive(g.A, "A");
  positive(g.C, "C");
  const double T0 = g.T / 4.0;
  GaitParameters out{g.P * g.V * T0 * T0 * T0 / g.A, g.P * g.y0 * T0 * T0 / g.A, g.A / g.C};
  // finite inputs can still overflow (V = 1.7e308, the hypothesis fuzz profile)
  require<NumericalError>(std::isfinite(out.n0) && std::isfinite(out.n1) && std::isfinite(out.K0) &&
                              (out.K0 > 0),
                          where, ": the parameters overflow or underflow the floating-point range (n0 = ",
                          out.n0, ", n1 = ", out.n1, ", K0 = ", out.K0, ")");
  return out;
}

}  // namespace walker::biped
