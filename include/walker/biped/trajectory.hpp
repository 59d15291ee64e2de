// walker/biped/trajectory.hpp — prescribed trajectories r0(t) of the suspension point O
// (biped.md §1, §4: C² inside each phase) with their first and second derivatives: the uniform
// straight line (4.1), a line with a periodic bob, an interpolating cubic spline through given
// points (Eigen's unsupported Splines module), and any user functor.
#pragma once

#include <walker/error.hpp>
#include <walker/instance.hpp>

#include <Eigen/Core>
#include <unsupported/Eigen/Splines>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace walker::biped {

/// r0, ṙ0, r̈0 at one time (fixed frame).
struct SuspensionState {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
};

/// A prescribed suspension-point trajectory: a callable t ↦ (r0, ṙ0, r̈0). Every value it
/// returns is checked for finiteness (a NaN from a user functor raises, naming the time).
template <class Lazy = void>
class BasicSuspensionTrajectory {
 public:
  using Function = std::function<SuspensionState(double t)>;

  BasicSuspensionTrajectory(Function f, std::string name = "user functor")
      : f_(std::move(f)), name_(std::move(name)) {
    require(static_cast<bool>(f_), arg_context("SuspensionTrajectory", "f"), "is empty");
  }

  SuspensionState operator()(double t) const;
  const std::string& name() const noexcept { return name_; }

 private:
  Function f_;
  std::string name_;
};

using SuspensionTrajectory = BasicSuspensionTrajectory<>;

template <class Lazy>
SuspensionState BasicSuspensionTrajectory<Lazy>::operator()(double t) const {
  walker::detail::lazy_t<SuspensionState, Lazy> s = f_(t);  // not const: returned by move
  if (!(s.r.allFinite() && s.v.allFinite() && s.a.allFinite()))
    fail<NumericalError>("SuspensionTrajectory (", name_, "): non-finite r0, r0' or r0'' at t = ", t);
  return s;
}

namespace detail {
using walker::detail::lazy_t;  // walker/instance.hpp

template <class = void>
void require_finite3(const Eigen::Vector3d& v, const char* where, const char* name) {
  require_finite(v, where, name);
}
}  // namespace detail

/// (4.1) generalised: r0(t) = start + velocity · t.
template <class Lazy = void>
SuspensionTrajectory uniform_line(const detail::lazy_t<Eigen::Vector3d, Lazy>& start,
                                  const detail::lazy_t<Eigen::Vector3d, Lazy>& velocity) {
  detail::require_finite3(start, "uniform_line", "start");
  detail::require_finite3(velocity, "uniform_line", "velocity");
  return SuspensionTrajectory(
      [start, velocity](double t) {
        return detail::lazy_t<SuspensionState, Lazy>{start + velocity * t, velocity,
                                                     Eigen::Vector3d::Zero()};
      },
      "uniform line");
}

/// The paper's comfortable-gait trajectory (4.1): r0 = (x0 + V t, 0, z0).
template <class = void>
SuspensionTrajectory comfortable_line(double x0, double z0, double V) {
  return uniform_line(Eigen::Vector3d(x0, 0, z0), Eigen::Vector3d(V, 0, 0));
}

/// A straight line with a periodic bob: r0 = start + velocity·t + amplitude · sin(ω t + phase)
/// (amplitude (0, 0, a): vertical bob; (0, a, 0): lateral sway).
template <class Lazy = void>
SuspensionTrajectory bobbing_line(const detail::lazy_t<Eigen::Vector3d, Lazy>& start,
                                  const detail::lazy_t<Eigen::Vector3d, Lazy>& velocity,
                                  const detail::lazy_t<Eigen::Vector3d, Lazy>& amplitude,
                                  double omega, double phase = 0) {
  constexpr const char* where = "bobbing_line";
  detail::require_finite3(start, where, "start");
  detail::require_finite3(velocity, where, "velocity");
  detail::require_finite3(amplitude, where, "amplitude");
  require(std::isfinite(omega) && omega > 0, arg_context(where, "omega"),
          "must be finite and positive, got ", omega);
  require(std::isfinite(phase), arg_context(where, "phase"), "is not finite (", phase, ")");
  return SuspensionTrajectory(
      [=](double t) {
        const double s = std::sin(omega * t + phase), c = std::cos(omega * t + phase);
        return detail::lazy_t<SuspensionState, Lazy>{start + velocity * t + amplitude * s,
                                                     velocity + amplitude * (omega * c),
                                                     amplitude * (-omega * omega * s)};
      },
      "bobbing line");
}

/// The interpolating spline through points(:, j) at times(j) (strictly increasing, ≥ 2
/// points): cubic for ≥ 4 points (it reproduces cubic polynomials exactly), of degree n − 1
/// below. Outside [times(0), times(n−1)] it continues with the end point's value, velocity and
/// acceleration (constant acceleration), so an integration slightly past the end stays C².
template <class Lazy = void>
SuspensionTrajectory spline_trajectory(
    const detail::lazy_t<Eigen::Ref<const Eigen::VectorXd>, Lazy>& times,
    const detail::lazy_t<Eigen::Ref<const Eigen::Matrix3Xd>, Lazy>& points) {
  constexpr const char* where = "spline_trajectory";
  const Eigen::Index n = times.size();
  require<DimensionError>(n >= 2, arg_context(where, "times"), "needs at least 2 samples, got ", n);
  require<DimensionError>(points.cols() == n, arg_context(where, "points"), "has ", points.cols(),
                          " columns, expected one per time (", n, ")");
  require_finite(times, where, "times");
  require_finite(points, where, "points");
  for (Eigen::Index j = 1; j < n; ++j)
    require(times[j] > times[j - 1], arg_context(where, "times"),
            "must be strictly increasing (times[", j, "] = ", times[j], " <= times[", j - 1,
            "] = ", times[j - 1], ")");
  // runtime degree (the fixed Degree = 3 type broke below 4 points)
  using Spline = detail::lazy_t<Eigen::Spline<double, 3>, Lazy>;
  const double t0 = times[0], span = times[n - 1] - times[0];
  const detail::lazy_t<Eigen::RowVectorXd, Lazy> u = ((times.array() - t0) / span).transpose();
  const Eigen::DenseIndex degree = std::min<Eigen::DenseIndex>(3, n - 1);
  auto spline = std::make_shared<const Spline>(
      Eigen::SplineFitting<Spline>::Interpolate(Eigen::MatrixXd(points), degree, u));
  return SuspensionTrajectory(
      [spline, t0, span, degree](double t) {
        const double ut = (t - t0) / span;
        const double uc = std::clamp(ut, 0.0, 1.0);
        // derivatives beyond the degree are zero: Eigen's derivatives() must not be asked for
        // them (a degree-1 or -2 spline from 2 or 3 points returned non-finite values)
        const Eigen::DenseIndex order = std::min<Eigen::DenseIndex>(2, degree);
        const detail::lazy_t<Eigen::Matrix3Xd, Lazy> d = spline->derivatives(uc, order);
        detail::lazy_t<SuspensionState, Lazy> s{d.col(0), d.col(1) / span,
                          order >= 2 ? Eigen::Vector3d(d.col(2) / (span * span)) : Eigen::Vector3d::Zero()};
        const double dt = (ut - uc) * span;  // ≠ 0 only outside the samples
        if (dt != 0) {
          s.r += s.v * dt + 0.5 * s.a * dt * dt;
          s.v += s.a * dt;
        }
        return s;
      },
      "spline");
}

WALKER_INSTANCE(biped_trajectory, class BasicSuspensionTrajectory<void>)
WALKER_INSTANCE(biped_trajectory,
                void detail::require_finite3<>(const Eigen::Vector3d&, const char*, const char*))
WALKER_INSTANCE(biped_trajectory,
                SuspensionTrajectory uniform_line<>(const Eigen::Vector3d&, const Eigen::Vector3d&))
WALKER_INSTANCE(biped_trajectory, SuspensionTrajectory comfortable_line<>(double, double, double))
WALKER_INSTANCE(biped_trajectory,
                SuspensionTrajectory bobbing_line<>(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                    const Eigen::Vector3d&, double, double))
WALKER_INSTANCE(biped_trajectory,
                SuspensionTrajectory spline_trajectory<>(const Eigen::Ref<const Eigen::VectorXd>&,
                                                         const Eigen::Ref<const Eigen::Matrix3Xd>&))

}  // namespace walker::biped
