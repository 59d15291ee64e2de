// walker/ode/linear.hpp — transients of linear time-invariant systems y' = A y on CVODE.
//
// The free response of the small-motion systems (M z'' + D z' + K z = 0 in first-order form)
// is of this kind. BDF with the exact dense Jacobian A; output at the requested times is
// CVODE's own interpolant (CV_NORMAL mode), not a step to each time.
#pragma once

#include <Eigen/Core>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <memory>
#include <type_traits>

#include "walker/error.hpp"
#include "walker/ode/sundials.hpp"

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

namespace detail {
struct CvodeMemDeleter {
  void operator()(void* mem) const noexcept { CVodeFree(&mem); }
};
struct NVectorDeleter {
  void operator()(N_Vector v) const noexcept { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const noexcept { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver s) const noexcept { SUNLinSolFree(s); }
};

struct LinearProblem {
  Eigen::Map<const Eigen::MatrixXd> A;
};

inline int linear_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  const auto* p = static_cast<const LinearProblem*>(data);
  const auto n = p->A.rows();
  Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), n);
  Eigen::Map<Eigen::VectorXd> dv(N_VGetArrayPointer(ydot), n);
  dv.noalias() = p->A * yv;
  return yv.allFinite() ? 0 : 1;  // recoverable: CVODE retries with a smaller step
}

inline int linear_jac(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector, N_Vector) {
  const auto* p = static_cast<const LinearProblem*>(data);
  const auto n = p->A.rows();
  // SUNDenseMatrix storage is column-major with leading dimension n.
  Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(J), n, n) = p->A;
  return 0;
}
}  // namespace detail

/// Integrate y' = A y, y(times(0)) = y0, and return y at every entry of `times`
/// (strictly increasing). Throws InvalidArgument on bad input, SolverError when CVODE fails.
inline Trajectory solve_linear(const Eigen::Ref<const Eigen::MatrixXd>& A,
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

  const Eigen::MatrixXd Acopy = A;  // contiguous column-major storage for the Map
  detail::LinearProblem problem{Eigen::Map<const Eigen::MatrixXd>(Acopy.data(), Acopy.rows(),
                                                                  Acopy.cols())};
  const auto n = static_cast<sunindextype>(A.rows());

  Context ctx;
  ErrorLog log;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, detail::NVectorDeleter> y(N_VNew_Serial(n, ctx));
  require<SolverError>(y != nullptr, "N_VNew_Serial failed");
  Eigen::Map<Eigen::VectorXd> yv(N_VGetArrayPointer(y.get()), n);
  yv = y0;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, detail::MatrixDeleter> J(SUNDenseMatrix(n, n, ctx));
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, detail::LinSolDeleter> LS(
      SUNLinSol_Dense(y.get(), J.get(), ctx));
  require<SolverError>(J != nullptr && LS != nullptr, "SUNDenseMatrix/SUNLinSol_Dense failed");
  // Declared after the solver objects, so CVodeFree runs first on destruction.
  std::unique_ptr<void, detail::CvodeMemDeleter> mem(CVodeCreate(CV_BDF, ctx));
  require<SolverError>(mem != nullptr, "CVodeCreate failed");
  install_error_log(ctx, mem.get(), &log);
  check_cvode(CVodeInit(mem.get(), detail::linear_rhs, times(0), y.get()), "CVodeInit", &log);
  check_cvode(CVodeSetUserData(mem.get(), &problem), "CVodeSetUserData", &log);
  check_cvode(CVodeSStolerances(mem.get(), options.rtol, options.atol), "CVodeSStolerances", &log);
  check_cvode(CVodeSetMaxNumSteps(mem.get(), options.max_steps), "CVodeSetMaxNumSteps", &log);
  check_cvode(CVodeSetLinearSolver(mem.get(), LS.get(), J.get()), "CVodeSetLinearSolver", &log);
  check_cvode(CVodeSetJacFn(mem.get(), detail::linear_jac), "CVodeSetJacFn", &log);

  Trajectory out;
  out.t = times;
  out.y.resize(times.size(), A.rows());
  out.y.row(0) = y0.transpose();
  for (Eigen::Index j = 1; j < times.size(); ++j) {
    sunrealtype t_reached = times(j - 1);
    check_cvode(CVode(mem.get(), times(j), y.get(), &t_reached, CV_NORMAL), "CVode", &log);
    out.y.row(j) = yv.transpose();
  }
  CVodeGetNumSteps(mem.get(), &out.steps);
  CVodeGetNumRhsEvals(mem.get(), &out.rhs_evals);
  CVodeGetNumJacEvals(mem.get(), &out.jac_evals);
  return out;
}

}  // namespace walker::ode
