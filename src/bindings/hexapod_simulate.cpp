// walker._core.hexapod, time domain: Forcing, simulate (1.6) and simulate_slow (§4.2)
// (walker/hexapod/simulate.hpp). The hexapod domain is bound in two translation units
// (hexapod.cpp: the analysis) so that they compile in parallel; bind_hexapod runs first, so
// SmallMotionModel is registered when these functions are defined.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/hexapod/simulate.hpp"

namespace py = pybind11;
namespace wh = walker::hexapod;

namespace walker::bindings {
namespace {

wh::SimulationOptions sim_options(const char* where, const std::string& method, double rtol,
                                  double atol, bool analytic_jacobian, long max_steps,
                                  double max_step) {
  wh::SimulationOptions o;
  o.method = ode_method(method, where);
  o.rtol = rtol;
  o.atol = atol;
  o.analytic_jacobian = analytic_jacobian;
  o.max_steps = max_steps;
  o.max_step = max_step;
  return o;
}

std::vector<wh::Forcing> as_forces(py::handle obj, const char* where) {
  std::vector<wh::Forcing> out;
  if (obj.is_none()) return out;
  if (py::isinstance<wh::Forcing>(obj)) return {obj.cast<wh::Forcing>()};
  const auto seq = as_sequence(obj, where, "forces", "walker.hexapod.Forcing (or one Forcing)");
  for (std::size_t i = 0; i < seq.size(); ++i) {
    if (!py::isinstance<wh::Forcing>(seq[i]))
      fail<InvalidArgument>(arg_context(where, "forces"), "item ", i,
                            " is not a walker.hexapod.Forcing");
    out.push_back(seq[i].cast<wh::Forcing>());
  }
  return out;
}

const char* kind_name(wh::Forcing::Kind k) {
  switch (k) {
    case wh::Forcing::Kind::Step: return "step";
    case wh::Forcing::Kind::Pulse: return "pulse";
    case wh::Forcing::Kind::Harmonic: return "harmonic";
    case wh::Forcing::Kind::Sampled: return "sampled";
  }
  return "?";
}

}  // namespace

void bind_hexapod_simulate(py::module_& m) {
  py::class_<wh::Forcing>(m, "Forcing",
                          "One force profile f(t) in R^3 [N] on one stance leg (legs numbered\n"
                          "from 0), added to the drive force Q_i of (1.5). Build with the static\n"
                          "constructors step, pulse, harmonic, sampled.")
      .def_static(
          "step",
          [](int leg, py::handle F, double t0) {
            return wh::Forcing::step(leg, as_vector3(F, "Forcing.step", "F"), t0);
          },
          py::arg("leg"), py::arg("F"), py::arg("t0") = 0.0,
          "Step on stance leg `leg` (0-based): f = F (3-vector [N]) for t >= t0 [s], 0 before.")
      .def_static(
          "pulse",
          [](int leg, py::handle impulse, double t0, double duration) {
            return wh::Forcing::pulse(leg, as_vector3(impulse, "Forcing.pulse", "impulse"), t0,
                                      duration);
          },
          py::arg("leg"), py::arg("impulse"), py::arg("t0"), py::arg("duration"),
          "Rectangular approximation of an impulse (3-vector [N s]) on stance leg `leg`:\n"
          "f = impulse/duration on [t0, t0 + duration) [s].")
      .def_static(
          "harmonic",
          [](int leg, py::handle a, double omega, py::handle b) {
            const Eigen::Vector3d bv = b.is_none() ? Eigen::Vector3d::Zero()
                                                   : as_vector3(b, "Forcing.harmonic", "sin_amplitude");
            return wh::Forcing::harmonic(leg, as_vector3(a, "Forcing.harmonic", "cos_amplitude"), bv,
                                         omega);
          },
          py::arg("leg"), py::arg("cos_amplitude"), py::arg("omega"),
          py::arg("sin_amplitude") = py::none(),
          "Harmonic force on stance leg `leg`: f = a cos(omega t) + b sin(omega t) for all t,\n"
          "a = cos_amplitude, b = sin_amplitude (3-vectors [N]; None: 0), omega [rad/s].")
      .def_static(
          "sampled",
          [](int leg, py::handle times, py::handle values) {
            const Eigen::VectorXd t = as_vector(times, "Forcing.sampled", "times");
            const Eigen::MatrixXd v = as_matrix(values, "Forcing.sampled", "values", t.size(), 3);
            return wh::Forcing::sampled(leg, t, v);
          },
          py::arg("leg"), py::arg("times"), py::arg("values"),
          "Force on stance leg `leg`: piecewise-linear interpolation of the (len(times), 3)\n"
          "values [N] at the increasing times [s], 0 outside; every sample\n"
          "time is a breakpoint (CVODE restarts there), so prefer a closed-form profile.")
      .def_property_readonly("kind", [](const wh::Forcing& f) { return kind_name(f.kind); },
                             "'step', 'pulse', 'harmonic' or 'sampled'.")
      .def_readonly("leg", &wh::Forcing::leg, "The stance leg (0-based) the force acts on.")
      .def("__call__", &wh::Forcing::at<>, py::arg("t"), "f(t), a 3-vector [N].")
      .def("breakpoints", &wh::Forcing::breakpoints,
           "Times [s] where f(t) is discontinuous (the integrator restarts there).")
      .def("__repr__", [](const wh::Forcing& f) {
        std::string s = std::string("Forcing(kind='") + kind_name(f.kind) + "', leg=" + std::to_string(f.leg);
        switch (f.kind) {
          case wh::Forcing::Kind::Step:
            s += ", F=" + repr_array(f.amplitude) + ", t0=" + repr_num(f.t0);
            break;
          case wh::Forcing::Kind::Pulse:
            s += ", impulse=" + repr_array(f.amplitude) + ", t0=" + repr_num(f.t0) +
                 ", duration=" + repr_num(f.duration);
            break;
          case wh::Forcing::Kind::Harmonic:
            s += ", cos_amplitude=" + repr_array(f.amplitude) + ", sin_amplitude=" +
                 repr_array(f.sin_amplitude) + ", omega=" + repr_num(f.omega);
            break;
          case wh::Forcing::Kind::Sampled:
            s += ", times=" + repr_array(f.times) + ", values=" + repr_array(f.values);
            break;
        }
        return s + ")";
      });

  py::class_<wh::Transient>(m, "Transient",
                            "simulate(): row j of each array is the state at t[j]; y, ydot, F\n"
                            "have columns 3i..3i+2 for leg i.")
      .def_readonly("t", &wh::Transient::t, "Output times (nt,) [s].")
      .def_readonly("q", &wh::Transient::q, "body translation and rotation (nt, 6) [m, rad]")
      .def_readonly("qdot", &wh::Transient::qdot, "body velocities (nt, 6) [m/s, rad/s]")
      .def_readonly("y", &wh::Transient::y, "foot displacements (nt, 3N) [m]")
      .def_readonly("ydot", &wh::Transient::ydot, "foot velocities (nt, 3N) [m/s]")
      .def_readonly("F", &wh::Transient::F,
                    "support-reaction deviations F_i = C_i y_i (1.5), (nt, 3N) [N]")
      .def_readonly("energy", &wh::Transient::energy,
                    "E = 1/2 z'' M_s z' + 1/2 z' K_0 z [J] (a Lyapunov function at k = 0, f = 0)")
      .def_readonly("stats", &wh::Transient::stats, "CVODE counters (walker.ode.Statistics).")
      .def("__repr__", [](const wh::Transient& r) {
        return "Transient(t=" + repr_array(r.t) + ", q=" + repr_array(r.q) + ", y=" +
               repr_array(r.y) + ", energy=" + repr_array(r.energy) +
               ", steps=" + std::to_string(r.stats.steps) + ")";
      });

  py::class_<wh::SlowTransient>(m, "SlowTransient",
                                "simulate_slow(): the forced slow model of section 4.2.")
      .def_readonly("t", &wh::SlowTransient::t, "Output times (nt,) [s].")
      .def_readonly("q", &wh::SlowTransient::q, "body translation and rotation (nt, 6) [m, rad]")
      .def_readonly("qdot", &wh::SlowTransient::qdot, "body velocities (nt, 6) [m/s, rad/s]")
      .def_readonly("stats", &wh::SlowTransient::stats, "CVODE counters (walker.ode.Statistics).")
      .def("__repr__", [](const wh::SlowTransient& r) {
        return "SlowTransient(t=" + repr_array(r.t) + ", q=" + repr_array(r.q) +
               ", steps=" + std::to_string(r.stats.steps) + ")";
      });

  m.def(
      "simulate",
      [](const wh::SmallMotionModel& model, double k, py::handle times, py::handle q0,
         py::handle qdot0, py::handle y0, py::handle ydot0, py::handle forces,
         const std::string& method, double rtol, double atol, bool analytic_jacobian,
         long max_steps, double max_step) {
        constexpr const char* where = "simulate";
        const Eigen::VectorXd t = as_vector(times, where, "times");
        const Eigen::Index m3 = 3 * model.num_legs();
        wh::InitialState x0;
        if (!q0.is_none()) x0.q = as_vector(q0, where, "q0", 6);
        if (!qdot0.is_none()) x0.qdot = as_vector(qdot0, where, "qdot0", 6);
        if (!y0.is_none()) x0.y = as_vector(y0, where, "y0", m3);
        if (!ydot0.is_none()) x0.ydot = as_vector(ydot0, where, "ydot0", m3);
        require_finite(x0.q, where, "q0");
        require_finite(x0.qdot, where, "qdot0");
        require_finite(x0.y, where, "y0");
        require_finite(x0.ydot, where, "ydot0");
        const auto f = as_forces(forces, where);
        const auto o = sim_options(where, method, rtol, atol, analytic_jacobian, max_steps,
                                   max_step);
        py::gil_scoped_release release;
        return wh::simulate(model, k, t, x0, f, o);
      },
      py::arg("model"), py::arg("k"), py::arg("times"), py::kw_only(),
      py::arg("q0") = py::none(), py::arg("qdot0") = py::none(), py::arg("y0") = py::none(),
      py::arg("ydot0") = py::none(), py::arg("forces") = py::none(), py::arg("method") = "bdf",
      py::arg("rtol") = 1e-8, py::arg("atol") = 1e-12, py::arg("analytic_jacobian") = true,
      py::arg("max_steps") = 1000000, py::arg("max_step") = 0.0,
      "Transient of (1.6) at gain k from the initial state at times[0] under the leg forces\n"
      "(a Forcing or a list): CVODE BDF with the exact Jacobian (first-order form of the\n"
      "symmetric system), output at `times`. atol is absolute in m / rad (velocities get\n"
      "atol times the slowest natural frequency). Entirely in C++; releases the GIL.\n\n"
      "model: SmallMotionModel; k: gain (dimensionless); times: increasing output times [s];\n"
      "q0, qdot0: initial body displacement (6,) [m, rad] and velocity [m/s, rad/s] (None: 0);\n"
      "y0, ydot0: initial foot displacements (3N,) [m] and velocities [m/s] (None: 0);\n"
      "forces: the leg forces; method: 'bdf' or 'adams'; rtol: relative tolerance; atol:\n"
      "absolute tolerance in m / rad; analytic_jacobian: the exact Jacobian (False: CVODE's\n"
      "difference quotients); max_steps: CVODE steps allowed in total; max_step: largest step\n"
      "[s] (0: no limit). Returns a Transient.");

  m.def(
      "simulate_slow",
      [](const wh::SmallMotionModel& model, double k, py::handle times, py::handle q0,
         py::handle qdot0, py::handle forces, const std::string& method, double rtol,
         double atol, bool analytic_jacobian, long max_steps, double max_step) {
        constexpr const char* where = "simulate_slow";
        const Eigen::VectorXd t = as_vector(times, where, "times");
        Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero(), v = q;
        if (!q0.is_none()) q = as_vector(q0, where, "q0", 6);
        if (!qdot0.is_none()) v = as_vector(qdot0, where, "qdot0", 6);
        require_finite(q, where, "q0");
        require_finite(v, where, "qdot0");
        const auto f = as_forces(forces, where);
        const auto o = sim_options(where, method, rtol, atol, analytic_jacobian, max_steps,
                                   max_step);
        py::gil_scoped_release release;
        return wh::simulate_slow(model, k, t, q, v, f, o);
      },
      py::arg("model"), py::arg("k"), py::arg("times"), py::kw_only(),
      py::arg("q0") = py::none(), py::arg("qdot0") = py::none(), py::arg("forces") = py::none(),
      py::arg("method") = "bdf", py::arg("rtol") = 1e-8, py::arg("atol") = 1e-12,
      py::arg("analytic_jacobian") = true, py::arg("max_steps") = 1000000,
      py::arg("max_step") = 0.0,
      "The forced slow (Tikhonov) model of section 4.2, [(A_q + k A_F) D^2 + B_q D + G_q] q =\n"
      "-sum L_i' f_i, integrated like simulate(). Releases the GIL.\n\n"
      "model: SmallMotionModel; k: gain (dimensionless); times: increasing output times [s];\n"
      "q0, qdot0: initial body displacement (6,) [m, rad] and velocity [m/s, rad/s] (None: 0);\n"      "forces: the leg forces; method: 'bdf' or 'adams'; rtol: relative tolerance; atol:\n"
      "absolute tolerance in m / rad; analytic_jacobian: the exact Jacobian (False: CVODE's\n"
      "difference quotients); max_steps: CVODE steps allowed in total; max_step: largest step\n"
      "[s] (0: no limit). Returns a SlowTransient.");
}

}  // namespace walker::bindings
