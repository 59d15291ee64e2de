// walker/biped/reduced_model.hpp — the reduced Euler-angle equations (4.7) of the comfortable
// gait (biped.md §9), general form with l_z, and their exact linear form for the symmetry axis
//   e' = Ω(τ) × e,   Ω = (n1 l_x, n0 l_y, n0 l_z),   e = (sin θ, −cos θ sin ψ, cos θ cos ψ).
//
// Fast path: Ω is a polynomial of degree ≤ 2 in τ on each half period [2k, 2k + 2) (the kinks
// of (4.5) are at even τ), so e is an entire function there and its Taylor coefficients follow
// from the linear recurrence
//   (k+1) c_{k+1} = Σ_{j=0..2} W_j × c_{k−j},   Ω(τa + h) = W0 + W1 h + W2 h².
// propagate_axis() sums it on steps with ρ = Σ_j |W_j| |h|^{j+1} ≤ rho_max (default 3: one
// half period in 2–4 steps for n0, n1 ~ 1) and adaptive order (stop when three consecutive
// terms are below tolerance·|sum|, default 1e-17, i.e. truncation below rounding). No
// allocation. The sensitivity ∂e/∂l_y⁰ solves g' = Ω × g + (0, n0, 0) × e — the same recurrence
// with a source — and is carried along for Newton (periodic_gait.hpp).
//
// Speed (benchmarks/bench_biped.cpp, n0 = n1 = 1): one half period ~1.2 µs at ~1e-16 error
// (with the Newton sensitivities ~3.8 µs), against ~220 µs for CVODE Adams at rtol 1e-12
// (error ~5e-12).
#pragma once

#include <walker/biped/comfortable_gait.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace walker::biped {

/// Parameters of (4.7): n0, n1, K0 (= A/C), the mean momenta l_x⁰, l_y⁰ and l_z (constant).
struct ReducedParams {
  double n0 = 0;
  double n1 = 0;
  double K0 = 1;
  double lx0 = 0;
  double ly0 = 0;
  double lz = 0;
};

/// Throws InvalidArgument unless every parameter is finite and K0 > 0.
inline void validate(const ReducedParams& p, const char* where) {
  auto finite = [&](double v, const char* name) {
    require(std::isfinite(v), arg_context(where, name), "is not finite (", v, ")");
  };
  finite(p.n0, "n0");
  finite(p.n1, "n1");
  finite(p.K0, "K0");
  finite(p.lx0, "lx0");
  finite(p.ly0, "ly0");
  finite(p.lz, "lz");
  require(p.K0 > 0, arg_context(where, "K0"), "must be positive (K0 = A/C), got ", p.K0);
}

/// l = l⁰ + Δl(τ) (4.5): (l_x, l_y, l_z).
inline Eigen::Vector3d momentum(double tau, const ReducedParams& p) {
  const DeltaL d = delta_l(tau);
  return {p.lx0 + d.x, p.ly0 + d.y, p.lz};
}

/// Ω(τ) = (n1 l_x, n0 l_y, n0 l_z) of the axis form.
inline Eigen::Vector3d axis_omega(double tau, const ReducedParams& p) {
  const Eigen::Vector3d l = momentum(tau, p);
  return {p.n1 * l.x(), p.n0 * l.y(), p.n0 * l.z()};
}

/// e = Q (0, 0, 1)ᵀ = (sin θ, −cos θ sin ψ, cos θ cos ψ).
inline Eigen::Vector3d axis_from_angles(double theta, double psi) {
  const double c = std::cos(theta);
  return {std::sin(theta), -c * std::sin(psi), c * std::cos(psi)};
}

struct AxisAngles {
  double theta = 0;  ///< in [−π/2, π/2]
  double psi = 0;    ///< in (−π, π]
};

/// (θ, ψ) of a (not necessarily unit) axis e; θ = atan2(e_x, |(e_y, e_z)|), ψ = atan2(−e_y, e_z).
inline AxisAngles angles_from_axis(const Eigen::Vector3d& e) {
  const double r = std::hypot(e.y(), e.z());
  return {std::atan2(e.x(), r), std::atan2(-e.y(), e.z())};
}

/// Right-hand side (θ', ψ', φ') of the reduced equations in their general form (biped.md
/// §9.2) for given full dimensionless momenta l = (l_x, l_y, l_z) at the instant (any l: the
/// rates follow from L = Q I ω_b and (4.6) for every L, I = diag(A, A, C), ρ = 0); only n0, n1
/// and K0 of p are used. Throws NumericalError when |θ| ≥ π/2.
inline Eigen::Vector3d reduced_rhs_momentum(const Eigen::Vector3d& y, const Eigen::Vector3d& l,
                                            const ReducedParams& p, double tau = 0) {
  constexpr const char* where = "reduced_rhs";
  constexpr double half_pi = 1.5707963267948966192313216916398;
  require(std::isfinite(y[0]) && std::isfinite(y[1]) && std::isfinite(y[2]),
          arg_context(where, "y"), "is not finite (", y[0], ", ", y[1], ", ", y[2], ")");
  require_finite(l, where, "momentum");
  const double ct = std::cos(y[0]);
  require<NumericalError>(std::abs(y[0]) < half_pi && ct > 1e-14, where,
                          ": θ reached ±π/2 at τ = ", tau, " (θ = ", y[0],
                          "): the Euler angles of (4.7) are singular");
  const double st = std::sin(y[0]), sp = std::sin(y[1]), cp = std::cos(y[1]);
  const double tt = st / ct;
  return {p.n0 * (l.y() * cp + l.z() * sp),                                   // (4.7)
          p.n1 * l.x() + p.n0 * (l.y() * sp - l.z() * cp) * tt,              // (4.7)
          p.n1 * (p.K0 - 1) * l.x() * st +
              p.n0 * (l.z() * cp - l.y() * sp) * (st * st + p.K0 * ct * ct) / ct};  // (4.7)
}

/// Right-hand side (θ', ψ', φ') of (4.7), general form with l_z (biped.md §9), y = (θ, ψ, φ),
/// with the comfortable gait's momenta l = l⁰ + Δl(τ) (4.5).
/// Throws NumericalError when |θ| ≥ π/2 (cos θ → 0: the Euler angles are singular).
inline Eigen::Vector3d reduced_rhs(double tau, const Eigen::Vector3d& y, const ReducedParams& p) {
  require(std::isfinite(tau), arg_context("reduced_rhs", "tau"), "is not finite (", tau, ")");
  return reduced_rhs_momentum(y, momentum(tau, p), p, tau);
}

/// φ' of (4.7) in terms of the axis e (valid for any e off the poles e_x = ±1):
/// φ' = n1 (K0−1) l_x e_x + n0 (l_z e_z + l_y e_y)(e_x² + K0 (1 − e_x²)) / (1 − e_x²), |e| = 1.
inline double phi_rate(double tau, const Eigen::Vector3d& e, const ReducedParams& p) {
  const Eigen::Vector3d l = momentum(tau, p);
  const double c2 = e.y() * e.y() + e.z() * e.z();  // cos²θ
  if (!(c2 > 1e-28))
    fail<NumericalError>("phi_rate: θ reached ±π/2 at τ = ", tau, " (θ = ",
                         std::atan2(e.x(), std::sqrt(c2)), ", cos²θ = ", c2,
                         "): the Euler angles of (4.7) are singular");
  const double s2 = e.x() * e.x();
  return p.n1 * (p.K0 - 1) * l.x() * e.x() +
         p.n0 * (l.z() * e.z() + l.y() * e.y()) * (s2 + p.K0 * c2) / c2;
}

/// Controls of the Taylor axis integrator.
struct TaylorOptions {
  double tolerance = 1e-17;  ///< relative size of three consecutive terms that ends a series
  double rho_max = 3.0;      ///< step bound Σ_j |W_j| |h|^{j+1}
  int max_order = 60;        ///< a series not converged by then halves the step
};

namespace detail {

/// Ω(τa + h) = W0 + W1 h + W2 h² on the half period [lo, lo + 2] that contains [τa, τa + h]
/// (`second`: the branch 2 ≤ τ mod 4 < 4 of (4.5)).
inline void omega_poly(double tau_a, double lo, bool second, const ReducedParams& p,
                       Eigen::Vector3d W[3]) {
  const double x = tau_a - lo;                               // position inside the branch
  const double lx = p.lx0 + (second ? 1.0 - x : x - 1.0);    // (4.5)
  const double ly = p.ly0 + 1.0 / 3.0 + 0.5 * x * x - x;     // (4.5)
  W[0] = {p.n1 * lx, p.n0 * ly, p.n0 * p.lz};
  W[1] = {second ? -p.n1 : p.n1, p.n0 * (x - 1.0), 0.0};
  W[2] = {0.0, 0.5 * p.n0, 0.0};
}

template <int K>
using Block = Eigen::Matrix<double, 3, K>;

template <int K>
inline void cross_cols(const Eigen::Vector3d& a, const Block<K>& b, Block<K>& out, bool add) {
  for (int c = 0; c < K; ++c) {
    const Eigen::Vector3d v = a.cross(b.col(c));
    if (add)
      out.col(c) += v;
    else
      out.col(c) = v;
  }
}

/// One Taylor step X(τa) → X(τa + h) (and G = ∂X/∂l_y⁰ if Sens), V_j = W_j h^{j+1}.
/// Returns false if the series did not converge within max_order terms.
template <int K, bool Sens>
inline bool taylor_step(const Eigen::Vector3d V[3], const Eigen::Vector3d& bh, Block<K>& X,
                        Block<K>& G, const TaylorOptions& o) {
  Block<K> d[3], g[3];  // rolling: d[k % 3]
  d[0] = X;
  d[1].setZero();
  d[2].setZero();
  g[0] = G;
  g[1].setZero();
  g[2].setZero();
  Block<K> sx = X, sg = G, nx, ng;
  double tail_prev1 = X.cwiseAbs().maxCoeff() + (Sens ? G.cwiseAbs().maxCoeff() : 0.0);
  double tail_prev2 = 0;
  for (int k = 0; k < o.max_order; ++k) {
    const Block<K>& d0 = d[k % 3];
    const Block<K>& d1 = d[(k + 2) % 3];  // d_{k−1}
    const Block<K>& d2 = d[(k + 1) % 3];  // d_{k−2}
    cross_cols<K>(V[0], d0, nx, false);
    cross_cols<K>(V[1], d1, nx, true);
    cross_cols<K>(V[2], d2, nx, true);
    const double inv = 1.0 / (k + 1);
    nx *= inv;
    double tail = nx.cwiseAbs().maxCoeff();
    if constexpr (Sens) {
      const Block<K>& g0 = g[k % 3];
      const Block<K>& g1 = g[(k + 2) % 3];
      const Block<K>& g2 = g[(k + 1) % 3];
      cross_cols<K>(V[0], g0, ng, false);
      cross_cols<K>(V[1], g1, ng, true);
      cross_cols<K>(V[2], g2, ng, true);
      cross_cols<K>(bh, d0, ng, true);
      ng *= inv;
      tail += ng.cwiseAbs().maxCoeff();
      g[(k + 1) % 3] = ng;
      sg += ng;
    }
    d[(k + 1) % 3] = nx;
    sx += nx;
    const double scale = sx.cwiseAbs().maxCoeff() + (Sens ? sg.cwiseAbs().maxCoeff() : 0.0);
    if (k >= 2 && tail + tail_prev1 + tail_prev2 <= o.tolerance * scale) {
      X = sx;
      if constexpr (Sens) G = sg;
      return true;
    }
    tail_prev2 = tail_prev1;
    tail_prev1 = tail;
  }
  return false;
}

/// Propagate on [t0, t1] inside one half period (branch `second`), either direction.
template <int K, bool Sens>
inline void propagate_branch(const ReducedParams& p, double t0, double t1, double lo, bool second,
                             Block<K>& X, Block<K>& G, const TaylorOptions& o) {
  const Eigen::Vector3d b(0.0, p.n0, 0.0);  // ∂Ω/∂l_y⁰
  double t = t0, h = t1 - t0;
  int guard = 0;
  while (t != t1) {
    double rem = t1 - t;
    if (std::abs(h) > std::abs(rem)) h = rem;
    Eigen::Vector3d W[3];
    omega_poly(t, lo, second, p, W);
    const double w0 = W[0].norm(), w1 = W[1].norm(), w2 = W[2].norm();
    auto rho = [&](double hh) {
      const double a = std::abs(hh);
      return a * (w0 + a * (w1 + a * w2));
    };
    while (rho(h) > o.rho_max) h *= 0.5;
    for (;;) {
      require<NumericalError>(++guard < 1000000, "propagate_axis: step size underflow at τ = ", t);
      Eigen::Vector3d V[3] = {W[0] * h, W[1] * (h * h), W[2] * (h * h * h)};
      Block<K> Xn = X, Gn = G;
      if (taylor_step<K, Sens>(V, b * h, Xn, Gn, o)) {
        X = Xn;
        if constexpr (Sens) G = Gn;
        break;
      }
      h *= 0.5;
    }
    t = (std::abs(rem - h) == 0.0) ? t1 : t + h;
    h *= 2.0;  // try a longer step next (bounded by rho_max again)
  }
}

/// Propagate over [t0, t1] splitting at the kinks (even τ) of (4.5).
template <int K, bool Sens>
inline void propagate(const ReducedParams& p, double t0, double t1, Block<K>& X, Block<K>& G,
                      const TaylorOptions& o) {
  if (t1 == t0) return;
  const bool fwd = t1 > t0;
  double t = t0;
  while (t != t1) {
    // the half period [2m, 2m + 2] the next piece lies in
    const double m = fwd ? std::floor(t / 2.0) : std::ceil(t / 2.0) - 1.0;
    const double lo = 2.0 * m, hi = lo + 2.0;
    const double end = fwd ? std::min(t1, hi) : std::max(t1, lo);
    const bool second = (static_cast<long long>(std::floor(m)) % 2 + 2) % 2 == 1;
    propagate_branch<K, Sens>(p, t, end, lo, second, X, G, o);
    t = end;
  }
}

/// Longest interval |tau1 - tau0| the propagators accept (dimensionless time).
constexpr double kMaxInterval = 1e5;

inline void check_interval(const ReducedParams& p, double t0, double t1, const char* where) {
  validate(p, where);
  require(std::isfinite(t0), arg_context(where, "tau0"), "is not finite (", t0, ")");
  require(std::isfinite(t1), arg_context(where, "tau1"), "is not finite (", t1, ")");
  // The work grows with |tau1 - tau0| (a 4-periodic Omega: a few Taylor steps per period); beyond
  // 1e5 (25 000 periods, ~1 s) the caller should use the monodromy matrix Phi(4)^m instead.
  require(std::abs(t1 - t0) <= kMaxInterval, arg_context(where, "tau1"), "is ", std::abs(t1 - t0),
          " from tau0; intervals longer than ", kMaxInterval,
          " are refused (use monodromy_matrix powers for many periods)");
}

}  // namespace detail

/// e(τ1) of e' = Ω(τ) × e from e(τ0) = e0 (Taylor series; either direction; any τ0, τ1).
template <class = void>
Eigen::Vector3d propagate_axis(const ReducedParams& p, double tau0, double tau1,
                               const Eigen::Vector3d& e0, const TaylorOptions& o = {}) {
  detail::check_interval(p, tau0, tau1, "propagate_axis");
  require_finite(e0, "propagate_axis", "e0");
  detail::Block<1> X = e0, G;
  G.setZero();
  detail::propagate<1, false>(p, tau0, tau1, X, G, o);
  return X;
}

/// Fundamental matrix Φ(τ1, τ0) of e' = Ω × e (a rotation: ΦᵀΦ = E, det Φ = 1).
template <class = void>
Eigen::Matrix3d axis_fundamental_matrix(const ReducedParams& p, double tau0, double tau1,
                                        const TaylorOptions& o = {}) {
  detail::check_interval(p, tau0, tau1, "axis_fundamental_matrix");
  detail::Block<3> X = Eigen::Matrix3d::Identity(), G;
  G.setZero();
  detail::propagate<3, false>(p, tau0, tau1, X, G, o);
  return X;
}

/// X(τ1) and G(τ1) = ∂X/∂l_y⁰ for K columns of e' = Ω × e started at X(τ0), G(τ0).
template <int K>
void propagate_axis_sensitivity(const ReducedParams& p, double tau0, double tau1,
                                Eigen::Matrix<double, 3, K>& X,
                                Eigen::Matrix<double, 3, K>& G,
                                const TaylorOptions& o = {}) {
  detail::check_interval(p, tau0, tau1, "propagate_axis_sensitivity");
  require_finite(X, "propagate_axis_sensitivity", "X");
  require_finite(G, "propagate_axis_sensitivity", "G");
  detail::propagate<K, true>(p, tau0, tau1, X, G, o);
}

WALKER_INSTANCE(biped_reduced_model,
                Eigen::Vector3d propagate_axis<>(const ReducedParams&, double, double,
                                                 const Eigen::Vector3d&, const TaylorOptions&))
WALKER_INSTANCE(biped_reduced_model,
                Eigen::Matrix3d axis_fundamental_matrix<>(const ReducedParams&, double, double,
                                                          const TaylorOptions&))
// the sensitivity for the two columns (e, ∂e(0)/∂ψ0) of periodic_gait.hpp's Newton
WALKER_INSTANCE(biped_reduced_model,
                void propagate_axis_sensitivity<2>(const ReducedParams&, double, double,
                                                   Eigen::Matrix<double, 3, 2>&,
                                                   Eigen::Matrix<double, 3, 2>&,
                                                   const TaylorOptions&))

}  // namespace walker::biped
