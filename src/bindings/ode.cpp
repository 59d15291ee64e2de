// walker._core.ode: the CVODE layer (walker/ode/integrator.hpp) for Python.
//
// Models defined in C++ (walker.hexapod.simulate, the biped) integrate without touching
// Python. solve() with Python callables is the convenience path: every right-hand side,
// Jacobian and event evaluation calls back into Python (the GIL is taken per call and
// released in between), which is orders of magnitude slower than a C++ model — documented.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/ode/integrator.hpp"
#include "walker/ode/linear.hpp"
#include "walker/ode/sundials.hpp"

namespace py = pybind11;
namespace wo = walker::ode;

namespace walker::bindings {
namespace {

/// The result of a Python callable as a real vector of length n (GIL held).
void copy_result(const py::object& r, Eigen::Ref<Eigen::VectorXd> out, const char* where,
                 const char* name) {
  const Eigen::VectorXd v = as_vector(r, where, name);
  require<DimensionError>(v.size() == out.size(), arg_context(where, name), "returned ",
                          v.size(), " values, expected ", out.size());
  out = v;
}

/// A NumPy copy of y (callbacks must not keep views into CVODE's memory).
py::array_t<double> to_array(const Eigen::Ref<const Eigen::VectorXd>& y) {
  py::array_t<double> a(y.size());
  std::copy(y.data(), y.data() + y.size(), a.mutable_data());
  return a;
}

/// y with one column per output time, (n, len(t)) as scipy.integrate.solve_ivp (the C++
/// results hold one row per output time).
Eigen::MatrixXd by_columns(const Eigen::MatrixXd& y) { return y.transpose(); }

constexpr const char* kReachedEnd =
    "The solver successfully reached the end of the integration interval.";
constexpr const char* kTerminated = "A termination event occurred.";

/// solve_ivp's t_events: one 1-D array per event function (None without event functions).
py::object t_events(const wo::Solution& s) {
  if (s.num_event_functions == 0) return py::none();
  py::list out;
  for (int i = 0; i < s.num_event_functions; ++i) {
    std::vector<double> ts;
    for (const wo::Event& e : s.events)
      if (std::find(e.functions.begin(), e.functions.end(), i) != e.functions.end())
        ts.push_back(e.t);
    py::array_t<double> a(static_cast<py::ssize_t>(ts.size()));
    std::copy(ts.begin(), ts.end(), a.mutable_data());
    out.append(a);
  }
  return out;
}

/// solve_ivp's y_events: one (events of function i, n) array per event function.
py::object y_events(const wo::Solution& s) {
  if (s.num_event_functions == 0) return py::none();
  const auto n = static_cast<py::ssize_t>(s.y_final.size());
  py::list out;
  for (int i = 0; i < s.num_event_functions; ++i) {
    std::vector<const wo::Event*> hits;
    for (const wo::Event& e : s.events)
      if (std::find(e.functions.begin(), e.functions.end(), i) != e.functions.end())
        hits.push_back(&e);
    py::array_t<double> a({static_cast<py::ssize_t>(hits.size()), n});
    auto r = a.mutable_unchecked<2>();
    for (py::ssize_t k = 0; k < static_cast<py::ssize_t>(hits.size()); ++k)
      for (py::ssize_t j = 0; j < n; ++j) r(k, j) = hits[static_cast<std::size_t>(k)]->y[j];
    out.append(a);
  }
  return out;
}

}  // namespace

wo::Method ode_method(const std::string& s, const char* where) {
  if (s == "bdf" || s == "BDF") return wo::Method::BDF;
  if (s == "adams" || s == "Adams") return wo::Method::Adams;
  fail<InvalidArgument>(arg_context(where, "method"), "must be 'bdf' or 'adams', got '", s, "'");
}

void bind_ode(py::module_& m) {
  m.attr("sundials_version") = wo::sundials_version();

  py::class_<wo::Trajectory>(m, "Trajectory",
                             "The result of solve_linear, laid out as scipy.integrate.solve_ivp's:\n"
                             "y[:, j] is the state at t[j].")
      .def_readonly("t", &wo::Trajectory::t, "The output times (the `times` argument).")
      .def_property_readonly(
          "y", [](const wo::Trajectory& t) { return by_columns(t.y); },
          "States, (n, len(t)) as solve_ivp: y[:, j] = y(t[j]).")
      .def_property_readonly(
          "status", [](const wo::Trajectory&) { return 0; },
          "0: the last output time was reached (solve_ivp's code; failures raise).")
      .def_property_readonly(
          "message", [](const wo::Trajectory&) { return std::string(kReachedEnd); },
          "solve_ivp's sentence for status 0.")
      .def_property_readonly(
          "success", [](const wo::Trajectory&) { return true; },
          "Always True: a failed solve raises SolverError instead.")
      .def_readonly("steps", &wo::Trajectory::steps, "CVODE steps taken.")
      .def_readonly("rhs_evals", &wo::Trajectory::rhs_evals, "Right-hand side evaluations.")
      .def_readonly("jac_evals", &wo::Trajectory::jac_evals, "Jacobian evaluations.")
      .def("__repr__", [](const wo::Trajectory& t) {
        return "Trajectory(t=" + repr_array(t.t) + ", y=" + repr_array(by_columns(t.y)) +
               ", steps=" + std::to_string(t.steps) + ", rhs_evals=" + std::to_string(t.rhs_evals) +
               ", jac_evals=" + std::to_string(t.jac_evals) + ")";
      });

  py::class_<wo::Statistics>(m, "Statistics", "CVODE's counters of one solve (over restarts).")
      .def_readonly("steps", &wo::Statistics::steps, "Internal steps taken.")
      .def_readonly("rhs_evals", &wo::Statistics::rhs_evals,
                    "right-hand side evaluations (not those of difference-quotient Jacobians)")
      .def_readonly("jac_evals", &wo::Statistics::jac_evals, "Jacobian evaluations.")
      .def_readonly("linear_setups", &wo::Statistics::linear_setups, "Linear solver setups (Newton matrix factorisations).")
      .def_readonly("error_test_failures", &wo::Statistics::error_test_failures, "Local error test failures.")
      .def_readonly("nonlinear_iterations", &wo::Statistics::nonlinear_iterations, "Nonlinear (Newton) iterations.")
      .def_readonly("nonlinear_failures", &wo::Statistics::nonlinear_failures, "Nonlinear solver convergence failures.")
      .def_readonly("root_evals", &wo::Statistics::root_evals, "Event-function evaluations by CVODE.")
      .def_readonly("restarts", &wo::Statistics::restarts, "CVodeReInit calls (events with 'restart', breakpoints).")
      .def_readonly("last_order", &wo::Statistics::last_order, "Method order of the last step.")
      .def_readonly("last_step", &wo::Statistics::last_step, "Size of the last step (time units of t).")
      .def("__repr__", [](const wo::Statistics& s) {
        return "Statistics(steps=" + std::to_string(s.steps) + ", rhs_evals=" +
               std::to_string(s.rhs_evals) + ", jac_evals=" + std::to_string(s.jac_evals) +
               ", error_test_failures=" + std::to_string(s.error_test_failures) +
               ", nonlinear_failures=" + std::to_string(s.nonlinear_failures) +
               ", restarts=" + std::to_string(s.restarts) + ", last_order=" +
               std::to_string(s.last_order) + ", last_step=" + repr_num(s.last_step) + ")";
      });

  py::class_<wo::Event>(m, "Event", "One located event.")
      .def_readonly("t", &wo::Event::t, "Time of the event.")
      .def_readonly("y", &wo::Event::y, "State at t (before any on_event change).")
      .def_readonly("functions", &wo::Event::functions,
                    "indices of the event functions with a root at t")
      .def_readonly("directions", &wo::Event::directions,
                    "+1: increasing through zero, -1: decreasing (one per function)")
      .def_readonly("by_monitor", &wo::Event::by_monitor,
                    "found by the interior-sample monitor (event_samples > 0), not by CVODE")
      .def("__repr__", [](const wo::Event& e) {
        std::string f;
        for (int i : e.functions) f += (f.empty() ? "" : ", ") + std::to_string(i);
        std::string d;
        for (int i : e.directions) d += (d.empty() ? "" : ", ") + std::to_string(i);
        return "Event(t=" + repr_num(e.t) + ", functions=[" + f + "], directions=[" + d +
               "], by_monitor=" + repr_bool(e.by_monitor) + ")";
      });

  py::class_<wo::Solution>(m, "Solution",
                           "The result of solve, laid out as scipy.integrate.solve_ivp's: y[:, j] is\n"
                           "the state at t[j] (the output times reached); t_events / y_events per\n"
                           "event function; status, message, success.")
      .def_readonly("t", &wo::Solution::t, "The output times reached (a prefix of `times` if stopped).")
      .def_property_readonly(
          "y", [](const wo::Solution& s) { return by_columns(s.y); },
          "States, (n, len(t)) as solve_ivp: y[:, j] = y(t[j]).")
      .def_property_readonly(
          "status", [](const wo::Solution& s) { return s.stopped_by_event ? 1 : 0; },
          "solve_ivp's codes: 0 the last output time was reached, 1 a termination event\n"
          "(on_event returned 'stop') ended the run; failures raise SolverError instead of -1.")
      .def_property_readonly(
          "message",
          [](const wo::Solution& s) {
            return std::string(s.stopped_by_event ? kTerminated : kReachedEnd);
          },
          "solve_ivp's sentence for the status.")
      .def_property_readonly(
          "success", [](const wo::Solution&) { return true; },
          "Always True (status >= 0): a failed solve raises SolverError instead.")
      .def_property_readonly(
          "t_events", &t_events,
          "One 1-D array per event function (index i of the `events` values), the times of its\n"
          "located events in time order, the stopping one included; None without `events`.")
      .def_property_readonly(
          "y_events", &y_events,
          "One (len(t_events[i]), n) array per event function: the states at those times\n"
          "(before any on_event change); None without `events`.")
      .def_readonly("num_event_functions", &wo::Solution::num_event_functions,
                    "n_events of the solve (0 without events): len(t_events).")
      .def_readonly("events", &wo::Solution::events, "The located events (Event objects), in time order.")
      .def_readonly("stopped_by_event", &wo::Solution::stopped_by_event, "True when on_event returned 'stop'.")
      .def_readonly("t_final", &wo::Solution::t_final, "Where the integration ended.")
      .def_readonly("y_final", &wo::Solution::y_final, "State at t_final.")
      .def_readonly("event_min_abs", &wo::Solution::event_min_abs,
                    "smallest |g_i| seen by the monitor (event_samples > 0), else empty")
      .def_readonly("event_min_time", &wo::Solution::event_min_time, "Where event_min_abs was seen (else empty).")
      .def_readonly("stats", &wo::Solution::stats, "CVODE counters (Statistics) of the whole solve.")
      .def("__repr__", [](const wo::Solution& s) {
        return "Solution(t=" + repr_array(s.t) + ", y=" + repr_array(by_columns(s.y)) +
               ", status=" + std::to_string(s.stopped_by_event ? 1 : 0) +
               ", events=" + std::to_string(s.events.size()) +
               ", stopped_by_event=" + repr_bool(s.stopped_by_event) +
               ", t_final=" + repr_num(s.t_final) + ", steps=" + std::to_string(s.stats.steps) + ")";
      });

  m.def(
      "solve_linear",
      [](const Eigen::MatrixXd& A, const Eigen::VectorXd& y0, const Eigen::VectorXd& times,
         double rtol, double atol, long max_steps) {
        wo::LinearOdeOptions opt;
        opt.rtol = rtol;
        opt.atol = atol;
        opt.max_steps = max_steps;
        return wo::solve_linear(A, y0, times, opt);
      },
      py::arg("A"), py::arg("y0"), py::arg("times"), py::kw_only(), py::arg("rtol") = 1e-8,
      py::arg("atol") = 1e-10, py::arg("max_steps") = 100000,
      py::call_guard<py::gil_scoped_release>(),
      "Integrate y' = A y from y(times[0]) = y0 with CVODE (BDF, exact Jacobian) and return\n"
      "the states at every entry of the strictly increasing `times` as a Trajectory\n"
      "(y is (n, len(times)), as scipy.integrate.solve_ivp).\n\n"
      "A: n x n constant matrix; y0: initial state (length n); rtol, atol: CVODE's relative\n"
      "and absolute tolerances; max_steps: steps allowed for the whole solve (SolverError\n"
      "beyond). Releases the GIL.");

  m.def(
      "solve",
      [](py::object f, py::handle times_obj, py::handle y0_obj, py::object t0_obj,
         py::object jac, const std::string& method, double rtol, py::handle atol_obj,
         double max_step, double initial_step, int max_order, long max_steps, py::object events,
         int n_events, py::handle directions_obj, py::object on_event, int event_samples,
         py::handle breakpoints_obj, bool stald) {
        constexpr const char* where = "solve";
        require(PyCallable_Check(f.ptr()) != 0, arg_context(where, "f"), "must be callable");
        const Eigen::VectorXd times = as_vector(times_obj, where, "times");
        const Eigen::VectorXd y0 = as_vector(y0_obj, where, "y0");
        require<DimensionError>(times.size() >= 1, arg_context(where, "times"), "is empty");
        const double t0 = t0_obj.is_none() ? times[0] : t0_obj.cast<double>();
        wo::IntegratorOptions o;
        o.method = ode_method(method, where);
        o.rtol = rtol;
        if (PyFloat_Check(atol_obj.ptr()) || PyLong_Check(atol_obj.ptr()))
          o.atol = atol_obj.cast<double>();
        else
          o.atol_vector = as_vector(atol_obj, where, "atol", y0.size());
        o.max_step = max_step;
        o.initial_step = initial_step;
        o.max_order = max_order;
        o.max_steps = max_steps;
        o.event_samples = event_samples;
        o.stability_limit_detection = stald;
        const Eigen::Index n = y0.size();
        require<DimensionError>(n > 0, arg_context(where, "y0"), "is empty");

        wo::Integrator I(
            n,
            [f](double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                   Eigen::Ref<Eigen::VectorXd> dy) {
              py::gil_scoped_acquire gil;
              copy_result(f(t, to_array(y)), dy, "solve", "f");
            },
            o);
        if (!jac.is_none()) {
          require(PyCallable_Check(jac.ptr()) != 0, arg_context(where, "jac"),
                  "must be callable or None");
          I.set_jacobian([jac, n](double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                  Eigen::Ref<Eigen::MatrixXd> J) {
            py::gil_scoped_acquire gil;
            const Eigen::MatrixXd Jv = as_matrix(jac(t, to_array(y)), "solve", "jac", n, n);
            J = Jv;
          });
        }
        if (!events.is_none()) {
          require(PyCallable_Check(events.ptr()) != 0, arg_context(where, "events"),
                  "must be callable or None");
          require(n_events > 0, arg_context(where, "n_events"),
                  "must be positive when events is given, got ", n_events);
          std::vector<int> dirs;
          if (!directions_obj.is_none()) dirs = directions_obj.cast<std::vector<int>>();
          I.set_events(
              n_events,
              [events](double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                       Eigen::Ref<Eigen::VectorXd> g) {
                py::gil_scoped_acquire gil;
                copy_result(events(t, to_array(y)), g, "solve", "events");
              },
              std::move(dirs));
        }
        wo::EventHandler handler;
        if (!on_event.is_none()) {
          require(PyCallable_Check(on_event.ptr()) != 0, arg_context(where, "on_event"),
                  "must be callable or None");
          handler = [on_event](const wo::Event& ev, Eigen::Ref<Eigen::VectorXd> y) {
            py::gil_scoped_acquire gil;
            const py::object r = on_event(ev);
            if (r.is_none()) return wo::EventAction::Continue;
            if (py::isinstance<py::str>(r)) {
              const auto s = r.cast<std::string>();
              if (s == "continue") return wo::EventAction::Continue;
              if (s == "stop") return wo::EventAction::Stop;
              if (s == "restart") return wo::EventAction::Restart;
            } else if (py::isinstance<py::tuple>(r) && py::len(r) == 2 &&
                       py::isinstance<py::str>(r.cast<py::tuple>()[0]) &&
                       r.cast<py::tuple>()[0].cast<std::string>() == "restart") {
              copy_result(r.cast<py::tuple>()[1], y, "solve", "on_event");
              return wo::EventAction::Restart;
            }
            fail<InvalidArgument>(arg_context("solve", "on_event"),
                                  "must return None, 'continue', 'stop', 'restart' or "
                                  "('restart', new_y), got ", std::string(py::repr(r)));
          };
        }
        std::vector<double> bps;
        if (!breakpoints_obj.is_none()) {
          const Eigen::VectorXd b = as_vector(breakpoints_obj, where, "breakpoints");
          bps.assign(b.data(), b.data() + b.size());
        }
        py::gil_scoped_release release;
        return I.solve(t0, y0, times, handler, std::move(bps));
      },
      py::arg("f"), py::arg("times"), py::arg("y0"), py::kw_only(), py::arg("t0") = py::none(),
      py::arg("jac") = py::none(), py::arg("method") = "bdf", py::arg("rtol") = 1e-8,
      py::arg("atol") = 1e-10, py::arg("max_step") = 0.0, py::arg("initial_step") = 0.0,
      py::arg("max_order") = 0, py::arg("max_steps") = 100000, py::arg("events") = py::none(),
      py::arg("n_events") = 0, py::arg("directions") = py::none(),
      py::arg("on_event") = py::none(), py::arg("event_samples") = 0,
      py::arg("breakpoints") = py::none(), py::arg("stability_limit_detection") = false,
      "Integrate y' = f(t, y) with CVODE and return the states at `times` (CVODE's\n"
      "interpolant) as a Solution laid out as scipy.integrate.solve_ivp's result (y is\n"
      "(n, len(t)); status, message, t_events, y_events). SLOW: f, jac and events are Python callables called once per\n"
      "evaluation; models defined in C++ (walker.hexapod.simulate) do not call Python.\n\n"
      "times: increasing output times; y0: initial state (length n) at t0 (None: times[0]);\n"
      "rtol / atol: relative / absolute tolerances; max_step, initial_step (0: CVODE's\n"
      "choice) in time units; max_order: the largest method order (0: CVODE's default,\n"
      "5 for BDF, 12 for Adams).\n"
      "f(t, y) -> dy/dt; jac(t, y) -> n x n (None: CVODE's difference quotients);\n"
      "method 'bdf' (stiff) or 'adams'; atol scalar or per component; max_steps: steps of\n"
      "the whole solve. events(t, y) -> n_events values, roots located by CVODE, directions\n"
      "(+1 rising, -1 falling, 0 both); on_event(event) returns None / 'continue', 'stop',\n"
      "'restart' or ('restart', new_y). event_samples > 0 samples the event functions inside\n"
      "every step to catch double crossings and grazes (Solution.event_min_abs).\n"
      "breakpoints: discontinuities of f; the integration stops and restarts there.\n"
      "stability_limit_detection: CVODE's BDF order reduction for lightly damped modes.");
}

}  // namespace walker::bindings
