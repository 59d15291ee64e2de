// walker/biped/periodic_motion.hpp — periodic gaits of the full 3-D balancer (biped.md §10,
// beyond the reduced model): the initial attitude and body angular velocity for which the
// state after one period returns, or — for gaits with the comfortable gait's mirror symmetry
// d(t + T/2) = S d(t), S = diag(1, −1, 1) — the state after half a period, mirrored
// (Q ↦ S Q S, ω_b ↦ −S ω_b), returns. Newton's method with a central-difference Jacobian and
// SVD steps: the natural gaits come in families (any point of the great circle of §10), so
// the Jacobian is rank-deficient there and the minimum-norm step picks the nearest member.
#pragma once

#include <walker/biped/balancer_simulate.hpp>
#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>

namespace walker::biped {

struct PeriodicMotionOptions {
  bool mirror = true;          ///< half period + the mirror S (else: the full period)
  double tolerance = 1e-10;    ///< on ‖residual‖∞ (rotation angle, and ω·T/(2π))
  int max_iterations = 25;
  double fd_step = 1e-6;       ///< central differences of the residual
  double rank_tolerance = 1e-7;  ///< singular values below this × the largest are dropped
  BalancerOptions integration{ode::Method::Adams, 1e-12, 1e-14};
};

struct PeriodicMotion {
  BalancerState initial;        ///< the periodic initial state at t0
  double residual = 0;          ///< ‖F‖∞ at the solution
  int iterations = 0;
  int rank = 0;                 ///< numerical rank of the Jacobian at the solution
  Eigen::Matrix<double, 6, 1> singular_values = Eigen::Matrix<double, 6, 1>::Zero();
};

namespace detail {

template <class Lazy = void>
struct BasicPeriodicProblem {
  // Eigen's types spelled through Lazy (the same types): the bodies are analysed on use
  using Vector3 = walker::detail::lazy_t<Eigen::Vector3d, Lazy>;
  using Vector6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 1>, Lazy>;
  using Matrix3 = walker::detail::lazy_t<Eigen::Matrix3d, Lazy>;

  const Body& body;
  const SuspensionTrajectory& trajectory;
  const FootprintTrack& track;
  double t0, period;
  const PeriodicMotionOptions& o;

  double span() const { return o.mirror ? 0.5 * period : period; }

  BalancerState state(const Matrix3& Qref, const Vector6& x) const;

  /// F = (log(Q0ᵀ Q1'), (ω_b1' − ω_b0) · span/(2π)), primes: mirrored when o.mirror.
  Eigen::Matrix<double, 6, 1> residual(const BalancerState& s0) const;
};

template <class Lazy>
BalancerState BasicPeriodicProblem<Lazy>::state(const Matrix3& Qref, const Vector6& x) const {
  using AngleAxis = walker::detail::lazy_t<Eigen::AngleAxisd, Lazy>;
  const Vector3 d = x.template head<3>();
  const double a = d.norm();
  const Matrix3 dQ = a > 0 ? AngleAxis(a, d / a).toRotationMatrix() : Matrix3::Identity();
  return {quaternion_from_rotation(Qref * dQ), x.template tail<3>()};
}

template <class Lazy>
Eigen::Matrix<double, 6, 1> BasicPeriodicProblem<Lazy>::residual(const BalancerState& s0) const {
  const walker::detail::lazy_t<BalancerMotion, Lazy> m = simulate_balancer(
      body, trajectory, track, s0, Eigen::Vector2d(t0, t0 + span()), o.integration);
  const Matrix3 Q0 = rotation_from_quaternion(s0.q);
  Matrix3 Q1 = m.rotation(1);
  Vector3 w1 = m.omega_body.col(1);
  if (o.mirror) {
    const Matrix3 S = Vector3(1, -1, 1).asDiagonal();
    Q1 = S * Q1 * S;
    w1 = -(S * w1);
  }
  const walker::detail::lazy_t<Eigen::AngleAxisd, Lazy> aa(Q0.transpose() * Q1);
  Vector6 F;
  F.template head<3>() = aa.angle() * aa.axis();
  F.template tail<3>() = (w1 - s0.omega_body) * (span() / (2 * 3.14159265358979323846));
  return F;
}

using PeriodicProblem = BasicPeriodicProblem<>;

}  // namespace detail

/// Newton search for a periodic motion from `guess` at t0 over `period` (see the header).
/// SolverError (with the residual and the iteration count) when it does not converge.
template <class Lazy = void>
PeriodicMotion find_periodic_motion(const Body& body, const SuspensionTrajectory& trajectory,
                                    const FootprintTrack& track, double t0, double period,
                                    const BalancerState& guess, const PeriodicMotionOptions& o = {}) {
  constexpr const char* where = "find_periodic_motion";
  require(std::isfinite(t0), arg_context(where, "t0"), "is not finite");
  require(std::isfinite(period) && period > 0, arg_context(where, "period"), "must be finite and positive, got ",
          period);
  require(std::isfinite(o.tolerance) && o.tolerance > 0, arg_context(where, "tolerance"), "must be positive");
  require(o.max_iterations >= 1, arg_context(where, "max_iterations"), "must be >= 1");
  require(std::isfinite(o.fd_step) && o.fd_step > 0, arg_context(where, "fd_step"), "must be positive");
  require_finite(guess.q, where, "guess.q");
  require_finite(guess.omega_body, where, "guess.omega_body");
  using Vector6 = walker::detail::lazy_t<Eigen::Matrix<double, 6, 1>, Lazy>;
  using Mat = walker::detail::lazy_t<Eigen::MatrixXd, Lazy>;
  const detail::BasicPeriodicProblem<Lazy> prob{body, trajectory, track, t0, period, o};
  walker::detail::lazy_t<Eigen::Matrix3d, Lazy> Qref = rotation_from_quaternion(guess.q);
  Vector6 x = Vector6::Zero();
  x.template tail<3>() = guess.omega_body;
  const double w_scale = 2 * 3.14159265358979323846 / prob.span();  // ω per unit of the residual
  walker::detail::lazy_t<PeriodicMotion, Lazy> out;
  Vector6 F = prob.residual(prob.state(Qref, x));
  for (int it = 0;; ++it) {
    out.residual = F.cwiseAbs().maxCoeff();
    walker::detail::lazy_t<Eigen::Matrix<double, 6, 6>, Lazy> J;
    for (int k = 0; k < 6; ++k) {
      const double h = o.fd_step * (k < 3 ? 1.0 : w_scale);
      Vector6 xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      J.col(k) = (prob.residual(prob.state(Qref, xp)) - prob.residual(prob.state(Qref, xm))) / (2 * h);
      if (k >= 3) J.col(k) *= w_scale;  // columns in the residual's units
    }
    // dynamic size: GCC 12 warns (maybe-uninitialized) inside the fixed-size 6×6 JacobiSVD
    const Eigen::JacobiSVD<Mat> svd(Mat(J), Eigen::ComputeFullU | Eigen::ComputeFullV);
    out.singular_values = svd.singularValues();
    out.rank = 0;
    for (int k = 0; k < 6; ++k)
      if (out.singular_values[k] > o.rank_tolerance * out.singular_values[0]) ++out.rank;
    if (out.residual < o.tolerance) break;
    if (it >= o.max_iterations || !std::isfinite(out.residual))
      fail<SolverError>(where, ": Newton did not converge: residual ", out.residual, " after ", it,
                        " iterations (tolerance ", o.tolerance, ")");
    Vector6 step = Vector6::Zero();
    const walker::detail::lazy_t<Eigen::VectorXd, Lazy> b = svd.matrixU().transpose() * F;
    for (int k = 0; k < out.rank; ++k) step += svd.matrixV().col(k) * (b[k] / out.singular_values[k]);
    step.template tail<3>() *= w_scale;
    // damped Newton: halve until the residual decreases
    double lambda = 1;
    Vector6 x_new, F_new;
    for (int half = 0; half < 30; ++half, lambda *= 0.5) {
      x_new = x - lambda * step;
      F_new = prob.residual(prob.state(Qref, x_new));
      if (F_new.cwiseAbs().maxCoeff() < out.residual) break;
    }
    // re-centre the attitude parametrisation at the new point
    const BalancerState s = prob.state(Qref, x_new);
    Qref = rotation_from_quaternion(s.q);
    x.template head<3>().setZero();
    x.template tail<3>() = x_new.template tail<3>();
    F = F_new;
    out.iterations = it + 1;
  }
  out.initial = prob.state(Qref, x);
  return out;
}

WALKER_INSTANCE(biped_periodic_motion, struct detail::BasicPeriodicProblem<void>)
WALKER_INSTANCE(biped_periodic_motion,
                PeriodicMotion find_periodic_motion<>(const Body&, const SuspensionTrajectory&,
                                                      const FootprintTrack&, double, double,
                                                      const BalancerState&,
                                                      const PeriodicMotionOptions&))

}  // namespace walker::biped
