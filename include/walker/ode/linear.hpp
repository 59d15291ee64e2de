// walker/ode/linear.hpp — transients of linear time-invariant systems y' = A y on CVODE.
//
// The free response of the small-motion systems (M z'' + D z' + K z = 0 in first-order form)
// is of this kind. BDF with the exact dense Jacobian A on walker::ode::Integrator; output at
// the requested times is CVODE's own interpolant, not a step to each time.
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "walker/error.hpp"
#include "walker/instance.hpp"
#include "walker/ode/integrator.hpp"

namespace walker::ode {

/// Options of solve_linear(). Tolerances are CVODE's (local error per step).
struct LinearOdeOptions {
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 100000;
};

/// Result of solve_linear(): y.row(j) is the state at t(j).
struct Trajectory {
  Eigen::VectorXd t;
  Eigen::MatrixXd y;
  long steps = 0;
  long rhs_evals = 0;
  long jac_evals = 0;
};

/// Integrate y' = A y, y(times(0)) = y0, and return y at every entry of `times`
/// (strictly increasing). Throws InvalidArgument on bad input, SolverError when CVODE fails.
template <class = void>
Trajectory solve_linear(const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& y0,
                        const Eigen::Ref<const Eigen::VectorXd>& times,
                        const LinearOdeOptions& options = {}) {
  constexpr const char* where = "solve_linear";
  require<DimensionError>(A.rows() == A.cols() && A.rows() > 0, arg_context(where, "A"),
                          "must be a non-empty square matrix, got ", A.rows(), "x", A.cols());
  require<DimensionError>(y0.size() == A.rows(), arg_context(where, "y0"), "has size ",
                          y0.size(), ", expected ", A.rows());
  require<DimensionError>(times.size() >= 1, arg_context(where, "times"), "is empty");
  require_finite(A, where, "A");
  require_finite(y0, where, "y0");
  require_finite(times, where, "times");
  for (Eigen::Index j = 1; j < times.size(); ++j)
    require(times(j) > times(j - 1), arg_context(where, "times"),
            "must be strictly increasing (times[", j, "] <= times[", j - 1, "])");
  require(options.rtol > 0 && std::isfinite(options.rtol), arg_context(where, "rtol"),
          "must be positive and finite, got ", options.rtol);
  require(options.atol > 0 && std::isfinite(options.atol), arg_context(where, "atol"),
          "must be positive and finite, got ", options.atol);
  require(options.max_steps > 0, arg_context(where, "max_steps"), "must be positive");

  IntegratorOptions io;
  io.method = Method::BDF;
  io.rtol = options.rtol;
  io.atol = options.atol;
  io.max_steps = options.max_steps;
  const Eigen::MatrixXd Ac = A;
  Integrator integrator(
      A.rows(),
      [&Ac](double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
        dy.noalias() = Ac * y;
      },
      io);
  integrator.set_jacobian(
      [&Ac](double, const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) {
        J = Ac;
      });
  const Solution s = integrator.solve(times(0), y0, times);
  Trajectory out;
  out.t = s.t;
  out.y = s.y;
  out.steps = s.stats.steps;
  out.rhs_evals = s.stats.rhs_evals;
  out.jac_evals = s.stats.jac_evals;
  return out;
}

WALKER_INSTANCE(ode_linear,
                Trajectory solve_linear<>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                          const Eigen::Ref<const Eigen::VectorXd>&,
                                          const Eigen::Ref<const Eigen::VectorXd>&,
                                          const LinearOdeOptions&))

}  // namespace walker::ode
