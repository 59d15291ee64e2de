// walker._core.ode: CVODE-based time integration (the full event-aware layer comes later).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "walker/ode/linear.hpp"
#include "walker/ode/sundials.hpp"

namespace py = pybind11;

namespace walker::bindings {

void bind_ode(py::module_& m) {
  m.attr("sundials_version") = walker::ode::sundials_version();

  py::class_<walker::ode::Trajectory>(m, "Trajectory",
                                      "Solution samples: y[j, :] is the state at t[j].")
      .def_readonly("t", &walker::ode::Trajectory::t)
      .def_readonly("y", &walker::ode::Trajectory::y)
      .def_readonly("steps", &walker::ode::Trajectory::steps)
      .def_readonly("rhs_evals", &walker::ode::Trajectory::rhs_evals)
      .def_readonly("jac_evals", &walker::ode::Trajectory::jac_evals)
      .def("__repr__", [](const walker::ode::Trajectory& t) {
        return "<Trajectory " + std::to_string(t.t.size()) + " samples, " +
               std::to_string(t.y.cols()) + " states, " + std::to_string(t.steps) + " steps>";
      });

  m.def(
      "solve_linear",
      [](const Eigen::MatrixXd& A, const Eigen::VectorXd& y0, const Eigen::VectorXd& times,
         double rtol, double atol, long max_steps) {
        walker::ode::LinearOdeOptions opt;
        opt.rtol = rtol;
        opt.atol = atol;
        opt.max_steps = max_steps;
        return walker::ode::solve_linear(A, y0, times, opt);
      },
      py::arg("A"), py::arg("y0"), py::arg("times"), py::kw_only(), py::arg("rtol") = 1e-8,
      py::arg("atol") = 1e-10, py::arg("max_steps") = 100000,
      py::call_guard<py::gil_scoped_release>(),
      "Integrate y' = A y from y(times[0]) = y0 with CVODE (BDF, exact Jacobian) and return\n"
      "the states at every entry of the strictly increasing `times`.");
}

}  // namespace walker::bindings
