// walker/biped/periodic_gait.hpp — the natural periodic solution of the reduced equations (4.7)
// of the comfortable gait (biped.md §10): l_x⁰ = l_z = 0, unknowns x = (l_y⁰, ψ0) for given
// (n0, n1, K0, θ0), defined by the half-period conditions θ(2) = θ0, ψ(2) = −ψ0.
//
// Methods:
//   * Newton (default, §10 "recommended algorithm") on F(x) = (θ(2) − θ0, ψ(2) + ψ0), with the
//     exact Jacobian from the variational equations of the axis form (the sensitivity
//     ∂e/∂l_y⁰ and Φ(2) ∂e(0)/∂ψ0, reduced_model.hpp), all by the Taylor axis integrator;
//   * FixedPoint: the paper's scheme — start from (4.10) with ψ0 = 0, get (l_y⁰, ψ0) from the
//     integrals (4.8) of the current solution, re-integrate, repeat.
// φ is a quadrature of the known φ'(τ, e(τ)) (Gauss–Legendre, 20 nodes per panel of width
// ≤ 2 / max(1, |Ω|)), e from the Taylor series at the nodes. The second half period is
// integrated with the second branch of (4.5) (restart at τ = 2), not by the symmetry, so the
// symmetries of §10 remain checks.
//
// n0 = 0 exactly (θ ≡ θ0, no θ condition): l_y⁰ is defined as the limit n0 → 0, i.e. (4.8) with
// ψ = ψ1 (§10), ψ0 = 0.
#pragma once

#include <walker/biped/approximations.hpp>
#include <walker/biped/reduced_model.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>
#include <walker/linalg/detail/balance.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <complex>
#include <limits>

namespace walker::biped {

enum class PeriodicMethod { Newton, FixedPoint };

struct PeriodicOptions {
  PeriodicMethod method = PeriodicMethod::Newton;
  double tolerance = 1e-13;  ///< on ‖F‖∞ (Newton) / on the change of (l_y⁰, ψ0) (fixed point)
  int max_iterations = 50;
  /// Starting point; NaN: the paper's l_y⁰ = −(2/315) n1², ψ0 = 0 (Newton only).
  double ly0_guess = std::numeric_limits<double>::quiet_NaN();
  double psi0_guess = std::numeric_limits<double>::quiet_NaN();
  TaylorOptions taylor;
};

/// The half-period residual F = (θ(2) − θ0, ψ(2) + ψ0) (ψ part reduced to (−π, π]) and its
/// Jacobian J = ∂F/∂(l_y⁰, ψ0).
struct HalfPeriodResidual {
  Eigen::Vector2d F = Eigen::Vector2d::Zero();
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  Eigen::Vector3d e2 = Eigen::Vector3d::Zero();  ///< the axis at τ = 2
};

/// F and J at p.ly0, (θ0, ψ0) (p.lx0 and p.lz as given; the natural solution has them 0).
template <class Lazy = void>
HalfPeriodResidual half_period_residual(const ReducedParams& p, double theta0, double psi0,
                                        const TaylorOptions& o = {}) {
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  constexpr const char* where = "half_period_residual";
  constexpr double two_pi = 6.283185307179586476925286766559;
  validate(p, where);
  require(std::isfinite(theta0) && std::abs(theta0) < 1.5707963267948966,
          arg_context(where, "theta0"), "must be finite with |θ0| < π/2, got ", theta0);
  require(std::isfinite(psi0), arg_context(where, "psi0"), "is not finite (", psi0, ")");
  walker::detail::lazy_t<Eigen::Matrix<double, 3, 2>, Lazy> X, G;
  X.col(0) = axis_from_angles(theta0, psi0);
  X.col(1) << 0.0, -std::cos(theta0) * std::cos(psi0), -std::cos(theta0) * std::sin(psi0);
  G.setZero();
  propagate_axis_sensitivity<2>(p, 0.0, 2.0, X, G, o);
  const Vector3 e = X.col(0);
  const double r2 = e.y() * e.y() + e.z() * e.z(), r = std::sqrt(r2);
  if (!(r > 1e-14))
    fail<NumericalError>(where, ": θ reached ±π/2 at τ = 2 (θ = ", std::atan2(e.x(), r),
                         ", cos θ = ", r, "): the Euler angles of (4.7) are singular");
  const double n2 = e.squaredNorm();
  auto dtheta = [&](const Vector3& v) {
    return (r * v.x() - e.x() * (e.y() * v.y() + e.z() * v.z()) / r) / n2;
  };
  auto dpsi = [&](const Vector3& v) { return (e.y() * v.z() - e.z() * v.y()) / r2; };
  walker::detail::lazy_t<HalfPeriodResidual, Lazy> out;
  out.e2 = e;
  out.F[0] = std::atan2(e.x(), r) - theta0;
  out.F[1] = std::remainder(std::atan2(-e.y(), e.z()) + psi0, two_pi);
  const Vector3 g = G.col(0), d = X.col(1);
  out.J << dtheta(g), dtheta(d),  //
      dpsi(g), dpsi(d) + 1.0;
  return out;
}

/// Sampled (θ, ψ, φ) of (4.7); angles.row(j) at tau[j]; ψ continuous (unwrapped).
struct ReducedTrajectory {
  Eigen::VectorXd tau;
  Eigen::MatrixXd angles;  ///< columns θ, ψ, φ
};

namespace detail {

/// 20-point Gauss–Legendre nodes/weights on [−1, 1] (Newton on P_20).
struct GaussLegendre20 {
  static constexpr int n = 20;
  std::array<double, n> x{}, w{};
  GaussLegendre20() {
    constexpr double pi = 3.141592653589793238462643383279;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[static_cast<std::size_t>(n - 1 - i)] = z;  // ascending
      w[static_cast<std::size_t>(n - 1 - i)] = 2 / ((1 - z * z) * dp * dp);
    }
  }
};

/// Walks e(τ) forward with the Taylor integrator and accumulates φ and the unwrapped ψ;
/// `visit(τ, θ, ψ, φ', weight)` is called at every quadrature node.
template <class Lazy = void>
class BasicAxisWalker {
 public:
  BasicAxisWalker(const ReducedParams& p, double theta0, double psi0, double phi0,
                  const TaylorOptions& o)
      : p_(p), o_(o), e_(axis_from_angles(theta0, psi0)), psi_(psi0), phi_(phi0) {
    const double om = std::abs(p.n1) * (std::abs(p.lx0) + 1) +
                      std::abs(p.n0) * (std::abs(p.ly0) + 1.0 / 3.0 + std::abs(p.lz));
    width_ = 2.0 / std::max(1.0, om);
  }
  double tau() const { return t_; }
  double phi() const { return phi_; }
  double psi() const { return psi_; }
  double theta() const { return std::atan2(e_.x(), std::hypot(e_.y(), e_.z())); }

  /// Advance to t1 ≥ tau() (panels split at even τ and every `width`).
  template <class Visit>
  void advance(double t1, Visit&& visit) {
    while (t_ < t1) {
      const double kink = 2.0 * (std::floor(t_ / 2.0) + 1.0);
      const double b = std::min({t1, t_ + width_, kink});
      panel(t_, b, visit);
    }
  }
  void advance(double t1);

 private:
  template <class Visit>
  void panel(double a, double b, Visit& visit) {
    const double c = 0.5 * (a + b), hw = 0.5 * (b - a);
    walker::detail::lazy_t<Eigen::Vector3d, Lazy> e = e_;
    double t = a, dphi = 0;
    for (int i = 0; i < GaussLegendre20::n; ++i) {
      const double tn = c + hw * gl_.x[static_cast<std::size_t>(i)];
      e = propagate_axis(p_, t, tn, e, o_);
      t = tn;
      const double f = phi_rate(tn, e, p_);
      const double w = hw * gl_.w[static_cast<std::size_t>(i)];
      dphi += w * f;
      const double th = std::atan2(e.x(), std::hypot(e.y(), e.z()));
      const double raw = std::atan2(-e.y(), e.z());
      const double psi = psi_ + std::remainder(raw - psi_, 6.283185307179586476925286766559);
      if (!(std::abs(psi - psi_) < 1.5707963267948966))
        fail<NumericalError>("reduced model (4.7): θ reached ±π/2 near τ = ", tn, " (θ = ", th,
                             " there, ψ jumped by ", psi - psi_,
                             " rad between quadrature nodes: the axis passed a pole, where the "
                             "Euler angles of (4.7) are singular)");
      psi_ = psi;
      visit(tn, th, psi, f, w);
    }
    // close the panel: from the last node to b, keeping e exact at b (branch of [a, b])
    e_ = propagate_axis(p_, t, b, e, o_);
    const double raw = std::atan2(-e_.y(), e_.z());
    psi_ += std::remainder(raw - psi_, 6.283185307179586476925286766559);
    phi_ += dphi;
    t_ = b;
  }

  ReducedParams p_;
  TaylorOptions o_;
  static const GaussLegendre20& gl() {
    static const GaussLegendre20 table;  // computed once (thread-safe initialisation)
    return table;
  }
  const GaussLegendre20& gl_ = gl();
  walker::detail::lazy_t<Eigen::Vector3d, Lazy> e_;
  double t_ = 0, psi_ = 0, phi_ = 0, width_ = 1.0;
};

template <class Lazy>
void BasicAxisWalker<Lazy>::advance(double t1) {
  advance(t1, [](double, double, double, double, double) {});
}

using AxisWalker = BasicAxisWalker<>;

inline void check_start(double theta0, double psi0, double phi0, const char* where) {
  require(std::isfinite(theta0) && std::abs(theta0) < 1.5707963267948966,
          arg_context(where, "theta0"), "must be finite with |θ0| < π/2, got ", theta0);
  require(std::isfinite(psi0), arg_context(where, "psi0"), "is not finite (", psi0, ")");
  require(std::isfinite(phi0), arg_context(where, "phi0"), "is not finite (", phi0, ")");
}

/// (l_y⁰, ψ0) from the integrals (4.8) of the solution started at (θ0, ψ0) with p.ly0 — or,
/// if `first`, of the first approximation (4.10) (θ1, ψ1 with ψ0 = psi0). The new l_y⁰ is used
/// in the ψ0 integral.
template <class = void>
Eigen::Vector2d fixed_point_map(const ReducedParams& p, double theta0, double psi0,
                                bool first, const TaylorOptions& o) {
  // ∫Δl_y sin²(ψ/2), ∫sin²(ψ/2), ∫Δl_y tanθ sinψ, ∫tanθ sinψ over [0, 2]
  double I_num = 0, I_den = 0, I_dts = 0, I_ts = 0;
  auto visit = [&](double t, double th, double ps, double, double w) {
    if (first) {
      th = theta_first(t, p.n0, theta0);
      ps = psi_first(t, p.n1, psi0);
    }
    const double s = std::sin(0.5 * ps), dly = delta_l(t).y, ts = std::tan(th) * std::sin(ps);
    I_num += w * dly * s * s;
    I_den += w * s * s;
    I_dts += w * dly * ts;
    I_ts += w * ts;
  };
  AxisWalker walk(p, theta0, psi0, 0.0, o);
  walk.advance(2.0, visit);
  const double ly0 = I_num / (1.0 - I_den);         // (4.8)
  return {ly0, -0.5 * p.n0 * (I_dts + ly0 * I_ts)};  // (4.8)
}

}  // namespace detail

/// θ, ψ, φ of (4.7) at the (non-decreasing, ≥ 0) times `taus`, started at τ = 0 from
/// (θ0, ψ0, φ0); any τ range (the branches of (4.5) switch at even τ). Throws NumericalError
/// if the axis reaches a pole (θ = ±π/2).
/// Near θ = ±π/2 (stated behaviour): the axis e is integrated in its regular linear
/// form, so θ = atan2(e_x, |(e_y, e_z)|) stays accurate (~1e-15 absolute) up to the pole and
/// is never NaN; a trajectory that approaches π/2 and turns back (θ_max = π/2 − 1e-9) is
/// returned. NumericalError, with θ and τ in the message, when the axis passes (through or
/// next to) a pole: ψ jumps by more than π/2 between two quadrature nodes, or cos θ <= 1e-14
/// at a node (φ' ~ 1/cos²θ, phi_rate); |θ0| >= π/2 is InvalidArgument naming 'theta0'.
template <class Lazy = void>
ReducedTrajectory integrate_reduced(const ReducedParams& p, double theta0, double psi0,
                                    double phi0, const Eigen::VectorXd& taus,
                                    const TaylorOptions& o = {}) {
  constexpr const char* where = "integrate_reduced";
  validate(p, where);
  detail::check_start(theta0, psi0, phi0, where);
  require_finite(taus, where, "taus");
  for (Eigen::Index j = 0; j < taus.size(); ++j) {
    require(taus[j] >= 0, arg_context(where, "taus"), "entry ", j, " is negative (", taus[j], ")");
    require(j == 0 || taus[j] >= taus[j - 1], arg_context(where, "taus"),
            "must be non-decreasing (entry ", j, ")");
  }
  walker::detail::lazy_t<ReducedTrajectory, Lazy> out;
  out.tau = taus;
  out.angles.resize(taus.size(), 3);
  detail::AxisWalker walk(p, theta0, psi0, phi0, o);
  for (Eigen::Index j = 0; j < taus.size(); ++j) {
    walk.advance(taus[j]);
    out.angles.row(j) << walk.theta(), walk.psi(), walk.phi();
  }
  return out;
}

/// The natural periodic solution.
struct PeriodicGait {
  ReducedParams params;  ///< n0, n1, K0 and the natural l_y⁰ (l_x⁰ = l_z = 0)
  double theta0 = 0;
  double psi0 = 0;
  double phi0 = 0;
  int iterations = 0;        ///< Newton updates / fixed-point sweeps
  double residual = 0;       ///< ‖F‖∞ of the half-period residual at the solution
  double delta_phi = 0;      ///< φ(2) − φ0
  PeriodicMethod method = PeriodicMethod::Newton;
  TaylorOptions taylor;

  double ly0() const { return params.ly0; }
};

namespace detail {
template <class Lazy = void>
void finish(walker::detail::lazy_t<PeriodicGait, Lazy>& g) {
  g.residual = half_period_residual(g.params, g.theta0, g.psi0, g.taylor).F.cwiseAbs().maxCoeff();
  AxisWalker walk(g.params, g.theta0, g.psi0, g.phi0, g.taylor);
  walk.advance(2.0);
  g.delta_phi = walk.phi() - g.phi0;
}
}  // namespace detail

/// The natural periodic solution for (n0, n1, K0, θ0) (biped.md §10). Throws InvalidArgument
/// for bad input, SolverError if the iteration does not converge (message: residual and
/// iteration count), NumericalError if the Euler angles become singular (θ = ±π/2 reached:
/// the message names θ and τ — a Newton iterate that meets the pole gives SolverError (a
/// NumericalError) with that message inside; a converged solution whose axis passes a pole
/// gives the NumericalError of integrate_reduced). Never a NaN result.
template <class Lazy = void>
PeriodicGait find_periodic_gait(double n0, double n1, double K0, double theta0 = 0,
                                const PeriodicOptions& opt = {}) {
  using Vector2 = walker::detail::lazy_t<Eigen::Vector2d, Lazy>;
  constexpr const char* where = "find_periodic_gait";
  PeriodicGait g;
  g.params.n0 = n0;
  g.params.n1 = n1;
  g.params.K0 = K0;
  validate(g.params, where);
  require(std::isfinite(theta0) && std::abs(theta0) < 1.5707963267948966,
          arg_context(where, "theta0"), "must be finite with |θ0| < π/2, got ", theta0);
  require(std::isfinite(opt.tolerance) && opt.tolerance > 0, arg_context(where, "tolerance"),
          "must be finite and positive, got ", opt.tolerance);
  require(opt.max_iterations >= 1, arg_context(where, "max_iterations"),
          "must be at least 1, got ", opt.max_iterations);
  g.theta0 = theta0;
  g.method = opt.method;
  g.taylor = opt.taylor;

  if (n0 == 0) {  // θ ≡ θ0: the limit n0 → 0 of (4.8) with ψ = ψ1, ψ0 = 0 (§10)
    g.psi0 = 0;
    g.params.ly0 = detail::fixed_point_map(g.params, theta0, 0.0, false, g.taylor)[0];
    g.iterations = 1;
    detail::finish(g);
    return g;
  }

  if (opt.method == PeriodicMethod::FixedPoint) {
    // start: (4.10) with ψ0 = 0, then (4.8)
    Vector2 x = detail::fixed_point_map(g.params, theta0, 0.0, true, g.taylor);
    int it = 1;
    double change = std::numeric_limits<double>::infinity();
    for (; it <= opt.max_iterations; ++it) {
      ReducedParams q = g.params;
      q.ly0 = x[0];
      const Vector2 xn = detail::fixed_point_map(q, theta0, x[1], false, g.taylor);
      require<SolverError>(xn.allFinite(), where, ": fixed-point iteration produced a non-finite ",
                           "iterate after ", it, " iterations");
      change = (xn - x).cwiseAbs().maxCoeff();
      x = xn;
      if (change < opt.tolerance) break;
    }
    g.params.ly0 = x[0];
    g.psi0 = x[1];
    g.iterations = std::min(it, opt.max_iterations);
    detail::finish(g);
    if (!(change < opt.tolerance))
      fail<SolverError>(where, ": fixed-point iteration did not converge in ", opt.max_iterations,
                        " iterations (last change ", change, ", residual ", g.residual, ")");
    return g;
  }

  // Newton on the half-period residual (§10)
  Vector2 x(std::isnan(opt.ly0_guess) ? ly0_first(n1) : opt.ly0_guess,
            std::isnan(opt.psi0_guess) ? 0.0 : opt.psi0_guess);
  require(x.allFinite(), arg_context(where, "ly0_guess/psi0_guess"), "is not finite");
  double prev_step = std::numeric_limits<double>::infinity(), fn = 0;
  int it = 0;
  for (;; ++it) {
    ReducedParams q = g.params;
    q.ly0 = x[0];
    walker::detail::lazy_t<HalfPeriodResidual, Lazy> r;
    try {
      r = half_period_residual(q, theta0, x[1], g.taylor);
    } catch (const NumericalError& e) {
      fail<SolverError>(where, ": Newton iteration failed after ", it, " iterations at l_y⁰ = ",
                        x[0], ", ψ0 = ", x[1], ": ", e.what());
    }
    fn = r.F.cwiseAbs().maxCoeff();
    const double det = r.J.determinant();
    require<SolverError>(std::isfinite(fn) && std::isfinite(det) && det != 0, where,
                         ": Newton iteration failed after ", it, " iterations: residual ", fn,
                         ", Jacobian determinant ", det);
    const Vector2 dx = -r.J.inverse() * r.F;
    const double step = dx.cwiseAbs().maxCoeff();
    // converged: residual below tolerance and the next step negligible or at rounding level
    if (fn < opt.tolerance && (step <= 1e-11 * (1 + x.cwiseAbs().maxCoeff()) ||
                               step >= 0.5 * prev_step))
      break;
    if (it >= opt.max_iterations)
      fail<SolverError>(where, ": Newton iteration did not converge in ", it,
                        " iterations: residual ‖F‖∞ = ", fn, " (tolerance ", opt.tolerance,
                        ") at l_y⁰ = ", x[0], ", ψ0 = ", x[1]);
    x += dx;
    prev_step = step;
  }
  g.params.ly0 = x[0];
  g.psi0 = std::remainder(x[1], 6.283185307179586476925286766559);  // ψ0 in [−π, π]
  g.iterations = it;
  detail::finish(g);
  return g;
}

/// θ, ψ, φ of the periodic solution at `taus` (≥ 0, non-decreasing).
template <class = void>
ReducedTrajectory sample(const PeriodicGait& g, const Eigen::VectorXd& taus) {
  return integrate_reduced(g.params, g.theta0, g.psi0, g.phi0, taus, g.taylor);
}

/// Monodromy matrix Φ(4) = (S Φ(2))², S = diag(1, −1, 1), of the axis form (§10); requires
/// l_x⁰ = l_z = 0 (the symmetry behind the formula).
template <class Lazy = void>
Eigen::Matrix3d monodromy_matrix(const ReducedParams& p, const TaylorOptions& o = {}) {
  using Matrix3 = walker::detail::lazy_t<Eigen::Matrix3d, Lazy>;
  constexpr const char* where = "monodromy_matrix";
  validate(p, where);
  require(p.lx0 == 0 && p.lz == 0, where, ": needs l_x⁰ = l_z = 0 (got ", p.lx0, ", ", p.lz, ")");
  const Matrix3 S = walker::detail::lazy_t<Eigen::Vector3d, Lazy>(1, -1, 1).asDiagonal();
  const Matrix3 M = S * axis_fundamental_matrix(p, 0.0, 2.0, o);
  return M * M;
}

/// Floquet multipliers = eigenvalues of the monodromy matrix (for a rotation: 1, e^{±iα}).
template <class Lazy = void>
Eigen::Vector3cd floquet_multipliers(const Eigen::Matrix3d& monodromy) {
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;
  using Vec = walker::detail::lazy_t<Eigen::VectorXd, Lazy>;
  require_finite(monodromy, "floquet_multipliers", "monodromy");
  // balanced first (D^-1 A D, D powers of 2: the same eigenvalues), as LAPACK's dgeev does:
  // Eigen's EigenSolver does not balance, and entries 1e-38 next to -10 gave real multipliers
  // +-9e-8 for +-3.4e-19 i (the hypothesis fuzz profile)
  Mat balanced = monodromy;
  Vec scaling = Vec::Ones(3);
  linalg::detail::balance(balanced, scaling);
  Eigen::EigenSolver<Mat> es(balanced, false);
  require<NumericalError>(es.info() == Eigen::Success,
                          "floquet_multipliers: the eigenvalue iteration did not converge");
  return es.eigenvalues();
}

WALKER_INSTANCE(biped_periodic_gait,
                HalfPeriodResidual half_period_residual<>(const ReducedParams&, double, double,
                                                          const TaylorOptions&))
WALKER_INSTANCE(biped_periodic_gait, class detail::BasicAxisWalker<void>)
WALKER_INSTANCE(biped_periodic_gait,
                Eigen::Vector2d detail::fixed_point_map<>(const ReducedParams&, double, double,
                                                          bool, const TaylorOptions&))
WALKER_INSTANCE(biped_periodic_gait,
                ReducedTrajectory integrate_reduced<>(const ReducedParams&, double, double, double,
                                                      const Eigen::VectorXd&,
                                                      const TaylorOptions&))
WALKER_INSTANCE(biped_periodic_gait, void detail::finish<>(PeriodicGait&))
WALKER_INSTANCE(biped_periodic_gait,
                PeriodicGait find_periodic_gait<>(double, double, double, double,
                                                  const PeriodicOptions&))
WALKER_INSTANCE(biped_periodic_gait,
                ReducedTrajectory sample<>(const PeriodicGait&, const Eigen::VectorXd&))
WALKER_INSTANCE(biped_periodic_gait,
                Eigen::Matrix3d monodromy_matrix<>(const ReducedParams&, const TaylorOptions&))
WALKER_INSTANCE(biped_periodic_gait,
                Eigen::Vector3cd floquet_multipliers<>(const Eigen::Matrix3d&))

}  // namespace walker::biped
