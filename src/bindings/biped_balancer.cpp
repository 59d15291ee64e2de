// walker._core.biped, the 3-D balancer (biped.md §3–§7, §10): Body, suspension trajectories,
// the footprint track, simulate_balancer, gait feasibility (§5), legs and joint torques (§6),
// the 3-D periodic-gait finder. The biped domain is bound in two translation units
// (biped.cpp: the reduced model and the approximations) so that they compile in parallel.
// Arrays: one row per time (n × 3), the Python convention; the C++ side stores columns.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "walker/biped/balancer_simulate.hpp"
#include "walker/biped/gait_feasibility.hpp"
#include "walker/biped/periodic_motion.hpp"
#include "walker/error.hpp"

namespace py = pybind11;
namespace wb = walker::biped;

namespace walker::bindings {
namespace {

/// (3, n) columns → (n, 3) rows.
Eigen::MatrixXd rows(const Eigen::Matrix3Xd& m) { return m.transpose(); }

/// An (n, 3) array → 3 × n columns.
Eigen::Matrix3Xd columns(py::handle obj, const char* where, const char* name) {
  const Eigen::MatrixXd a = as_matrix(obj, where, name, -1, 3);
  return a.transpose();
}

wb::TransferShape transfer_shape(const std::string& s, const char* where) {
  if (s == "linear") return wb::TransferShape::Linear;
  if (s == "smoothstep") return wb::TransferShape::Smoothstep;
  if (s == "cosine") return wb::TransferShape::Cosine;
  fail<InvalidArgument>(arg_context(where, "transfer"), "must be 'linear', 'smoothstep' or 'cosine' (or a ",
                        "sequence of three of them for a diagonal Λ), got '", s, "'");
}

/// A Python callable s ↦ λ (a number: scalar law) or (λ1, λ2, λ3) (diagonal law) as a
/// LoadTransfer. The callable is held through a shared_ptr whose deleter takes the GIL, so the
/// C++ side copies and destroys it without the GIL; each call takes the GIL (the simulation
/// runs with it released).
wb::LoadTransfer python_transfer(const py::object& f, const char* where) {
  require(PyCallable_Check(f.ptr()) != 0, arg_context(where, "transfer"), "must be callable");
  const py::object probe = f(0.0);
  const py::array a = as_numeric_array(probe, where, "transfer");
  require<DimensionError>(a.ndim() == 0 || (a.ndim() == 1 && a.size() == 3), arg_context(where, "transfer"),
                          "must return a number (scalar lambda) or 3 numbers (diagonal Lambda), got shape ",
                          a.ndim() == 1 ? std::to_string(a.size()) : "of rank " + std::to_string(a.ndim()));
  const bool scalar = a.ndim() == 0;
  std::shared_ptr<py::object> held(new py::object(f), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  auto law = [held, scalar](double x) -> Eigen::Vector3d {
    py::gil_scoped_acquire gil;
    const py::object r = (*held)(x);
    if (scalar) return Eigen::Vector3d::Constant(cast_arg<double>(r, "LoadTransfer", "f", "a number"));
    return as_vector3(r, "LoadTransfer", "f");
  };
  return wb::LoadTransfer::function(law, scalar, "Python callable " + std::string(py::repr(f)));
}

/// (s, values) → LoadTransfer.table: values (n,) (scalar λ) or (n, 3) (diagonal Λ).
wb::LoadTransfer table_transfer(py::handle s, py::handle values, const char* where) {
  const Eigen::VectorXd sv = as_vector(s, where, "s");
  const py::array a = as_numeric_array(values, where, "values");
  if (a.ndim() == 1) return wb::LoadTransfer::table(sv, as_vector(values, where, "values").transpose());
  require<DimensionError>(a.ndim() == 2, arg_context(where, "values"), "must have shape (n,) or (n, 3)");
  return wb::LoadTransfer::table(sv, as_matrix(values, where, "values", -1, 3).transpose());
}

wb::LoadTransfer load_transfer(py::handle obj, const char* where) {
  if (obj.is_none()) return {};
  if (py::isinstance<wb::LoadTransfer>(obj)) return obj.cast<wb::LoadTransfer>();
  if (py::isinstance<py::str>(obj)) return wb::LoadTransfer::scalar(transfer_shape(obj.cast<std::string>(), where));
  if (PyCallable_Check(obj.ptr()) != 0) return python_transfer(py::reinterpret_borrow<py::object>(obj), where);
  if (!py::isinstance<py::sequence>(obj))
    fail<InvalidArgument>(arg_context(where, "transfer"),
                          "must be a shape name, a sequence of three, a callable or a LoadTransfer");
  const auto seq = py::reinterpret_borrow<py::sequence>(obj);
  if (seq.size() != 3)
    fail<DimensionError>(arg_context(where, "transfer"), "needs 3 shapes (Λ = diag(λ1, λ2, λ3)), got ", seq.size());
  return wb::LoadTransfer::diagonal(transfer_shape(py::str(seq[0]), where), transfer_shape(py::str(seq[1]), where),
                                    transfer_shape(py::str(seq[2]), where));
}

/// balancer_acceleration's result with the number of loaded contacts.
struct AccelerationResult {
  wb::BalancerAcceleration acc;
  int count = 1;
};

/// A (4,) unit quaternion or a (3, 3) rotation matrix → Q.
Eigen::Matrix3d attitude_matrix(py::handle obj, const char* where) {
  const py::array a = as_numeric_array(obj, where, "attitude");
  if (a.ndim() == 1) {
    const Eigen::Vector4d q = as_vector(obj, where, "attitude", 4);
    require_finite(q, where, "attitude");
    require(std::abs(q.norm() - 1.0) <= 1e-8, arg_context(where, "attitude"),
            "must be a unit quaternion (w, x, y, z) (|q| = ", q.norm(), ")");
    return wb::rotation_from_quaternion(q);
  }
  require<DimensionError>(a.ndim() == 2, arg_context(where, "attitude"),
                          "must be a quaternion (4,) or a rotation matrix (3, 3)");
  Eigen::Matrix3d Q = as_matrix(obj, where, "attitude", 3, 3);
  require_finite(Q, where, "attitude");
  const double err = (Q.transpose() * Q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  require(err <= 1e-10 && Q.determinant() > 0, arg_context(where, "attitude"),
          "must be a rotation matrix (max |Q^T Q - E| = ", err, ", det = ", Q.determinant(), ")");
  return Q;
}

const char* shape_name(wb::TransferShape s) {
  switch (s) {
    case wb::TransferShape::Linear: return "linear";
    case wb::TransferShape::Smoothstep: return "smoothstep";
    case wb::TransferShape::Cosine: return "cosine";
  }
  return "linear";
}

wb::KneeConfiguration knee(const std::string& s, const char* where) {
  if (s == "forward" || s == "human") return wb::KneeConfiguration::Forward;
  if (s == "backward" || s == "bird") return wb::KneeConfiguration::Backward;
  fail<InvalidArgument>(arg_context(where, "knee"), "must be 'forward' (human) or 'backward' (bird), got '", s, "'");
}

wb::LegGeometry leg_geometry(py::handle lengths, const std::string& knee_s, py::handle reference,
                             py::handle ankle_direction, const char* where) {
  wb::LegGeometry g;
  const Eigen::VectorXd l = as_vector(lengths, where, "lengths");
  if (l.size() != 2 && l.size() != 3)
    fail<DimensionError>(arg_context(where, "lengths"), "must have 2 or 3 links, got ", l.size());
  g.lengths.assign(l.data(), l.data() + l.size());
  g.knee = knee(knee_s, where);
  g.reference = as_vector3(reference, where, "reference");
  g.ankle_direction = as_vector3(ankle_direction, where, "ankle_direction");
  return g;
}

py::dict condition_dict(const wb::ConditionReport& c) {
  py::dict d;
  d["satisfied"] = c.satisfied;
  d["first_violation"] = c.first_violation;
  d["worst_margin"] = c.worst_margin;
  d["worst_time"] = c.worst_time;
  return d;
}

}  // namespace

void bind_biped_balancer(py::module_& m) {
  py::class_<wb::Body>(m, "Body",
                       "The balancer (biped.md §1): mass M, gravity g, the inertia tensor about the "
                       "suspension point O in body axes (symmetric positive definite) and ρ_b from O "
                       "to the centre of mass. Validated at construction.\n\n"
                       "Body(mass, g, inertia, rho=None): mass M [kg] > 0, g [m/s²] >= 0, inertia I (3x3) "
                       "[kg m²], rho: ρ_b [m] (None: 0, the centre of mass at O). Bad values raise "
                       "InvalidArgumentError naming the argument.")
      .def(py::init([](double mass, double g, py::handle inertia, py::handle rho) {
             return wb::Body(mass, g, as_matrix(inertia, "Body", "inertia", 3, 3),
                             rho.is_none() ? Eigen::Vector3d::Zero() : as_vector3(rho, "Body", "rho"));
           }),
           py::arg("mass"), py::arg("g"), py::arg("inertia"), py::arg("rho") = py::none())
      .def_static("symmetric", &wb::Body::symmetric, py::arg("mass"), py::arg("g"), py::arg("A"), py::arg("C"),
                  "Axisymmetric body of the comfortable gait (§8): mass [kg], g [m/s²], I = diag(A, A, C)\n"
                  "[kg m²] (A equatorial, C polar moment about O), ρ = 0.")
      .def_readonly("mass", &wb::Body::mass, "Mass M [kg].")
      .def_readonly("g", &wb::Body::g, "Gravity g [m/s²].")
      .def_property_readonly("inertia", [](const wb::Body& b) { return Eigen::Matrix3d(b.inertia); },
                             "Inertia tensor I about O in body axes (3x3) [kg m²].")
      .def_property_readonly("rho", [](const wb::Body& b) { return Eigen::Vector3d(b.rho); },
                             "ρ_b from O to the centre of mass, body axes (3,) [m].")
      .def_property_readonly("weight", &wb::Body::weight, "P = M g [N].")
      .def("__repr__", [](const wb::Body& b) {
        return "Body(mass=" + repr_num(b.mass) + ", g=" + repr_num(b.g) + ", inertia_diag=" +
               repr_array(Eigen::Vector3d(b.inertia.diagonal())) + ", rho=" + repr_array(Eigen::Vector3d(b.rho)) + ")";
      });

  py::class_<wb::SuspensionTrajectory>(m, "SuspensionTrajectory",
                                       "A prescribed trajectory r0(t) of the suspension point O with ṙ0 "
                                       "and r̈0 (built in C++: uniform_line, comfortable_line, "
                                       "bobbing_line, spline_trajectory).")
      .def(
          "__call__",
          [](const wb::SuspensionTrajectory& s, double t) {
            const wb::SuspensionState v = s(t);
            return py::make_tuple(Eigen::Vector3d(v.r), Eigen::Vector3d(v.v), Eigen::Vector3d(v.a));
          },
          py::arg("t"), "(r0, r0', r0'') at time t [s]: position [m], velocity [m/s], acceleration [m/s²].")
      .def_property_readonly("name", &wb::SuspensionTrajectory::name, "Which constructor built it, with its data.")
      .def("__repr__", [](const wb::SuspensionTrajectory& s) { return "SuspensionTrajectory(" + s.name() + ")"; });

  m.def(
      "uniform_line",
      [](py::handle start, py::handle velocity) {
        return wb::uniform_line(as_vector3(start, "uniform_line", "start"), as_vector3(velocity, "uniform_line", "velocity"));
      },
      py::arg("start"), py::arg("velocity"),
      "r0(t) = start + velocity t ((4.1) generalised): start [m], velocity [m/s] (3-vectors).");
  m.def("comfortable_line", &wb::comfortable_line<>, py::arg("x0"), py::arg("z0"), py::arg("V"),
        "(4.1): r0 = (x0 + V t, 0, z0); x0, z0 [m], V [m/s].");
  m.def(
      "bobbing_line",
      [](py::handle start, py::handle velocity, py::handle amplitude, double omega, double phase) {
        constexpr const char* w = "bobbing_line";
        return wb::bobbing_line(as_vector3(start, w, "start"), as_vector3(velocity, w, "velocity"), as_vector3(amplitude, w, "amplitude"),
                                omega, phase);
      },
      py::arg("start"), py::arg("velocity"), py::arg("amplitude"), py::arg("omega"), py::arg("phase") = 0.0,
      "r0 = start + velocity t + amplitude sin(omega t + phase) (vertical bob: amplitude (0, 0, a));\n"
      "start, amplitude [m], velocity [m/s] (3-vectors), omega [rad/s], phase [rad].");
  m.def(
      "spline_trajectory",
      [](py::handle times, py::handle points) {
        constexpr const char* w = "spline_trajectory";
        return wb::spline_trajectory(as_vector(times, w, "times"), columns(points, w, "points"));
      },
      py::arg("times"), py::arg("points"),
      "The interpolating cubic spline through points[j] (shape (n, 3)) [m] at times[j] [s], splined in C++.");

  py::class_<wb::Phase>(m, "Phase", "One phase: single support on foothold `front` or double support from `rear` to `front`.")
      .def_readonly("t_begin", &wb::Phase::t_begin, "Start of the phase [s].")
      .def_readonly("t_end", &wb::Phase::t_end, "End of the phase [s].")
      .def_readonly("rear", &wb::Phase::rear, "Foothold index unloading (= front in single support).")
      .def_readonly("front", &wb::Phase::front, "Foothold index loading / carrying the body.")
      .def_property_readonly("double_support", &wb::Phase::double_support, "rear != front.")
      .def("__repr__", [](const wb::Phase& p) {
        return "Phase(t_begin=" + repr_num(p.t_begin) + ", t_end=" + repr_num(p.t_end) +
               ", rear=" + std::to_string(p.rear) + ", front=" + std::to_string(p.front) +
               ", double_support=" + repr_bool(p.double_support()) + ")";
      });

  py::class_<wb::LoadTransfer>(m, "LoadTransfer",
                               "The load-transfer weights Λ = diag(λ1, λ2, λ3) of double support (1.5) as a "
                               "function of the phase fraction s = (t - t_i)/τ_ds in [0, 1] (the same law in "
                               "every double-support phase): R_front = Λ R, R_rear = (E - Λ) R. Built-in shapes "
                               "(LoadTransfer.shape, LoadTransfer.diagonal) or a user law (LoadTransfer.function, "
                               "LoadTransfer.table), validated once: Λ(0) = 0 and Λ(1) = E to 1e-12 and finite "
                               "values ((1.5) asks nothing else; monotonicity and 0 <= λ <= 1 are not imposed).")
      .def_static(
          "shape", [](const std::string& name) { return wb::LoadTransfer::scalar(transfer_shape(name, "LoadTransfer.shape")); },
          py::arg("name"), "One built-in shape for all three weights, name: 'linear' (λ = s), 'smoothstep' "
          "(3s² - 2s³) or 'cosine' ((1 - cos πs)/2).")
      .def_static(
          "diagonal",
          [](const std::string& x, const std::string& y, const std::string& z) {
            constexpr const char* w = "LoadTransfer.diagonal";
            return wb::LoadTransfer::diagonal(transfer_shape(x, w), transfer_shape(y, w), transfer_shape(z, w));
          },
          py::arg("x"), py::arg("y"), py::arg("z"), "A built-in shape per fixed axis: x, y, z are the shape names of λ1, λ2, λ3 (as LoadTransfer.shape).")
      .def_static(
          "function", [](const py::object& f) { return python_transfer(f, "LoadTransfer.function"); }, py::arg("f"),
          "Any law: f(s) for s in [0, 1] returns a number (scalar λ) or three numbers (λ1, λ2, λ3). f is "
          "called with the GIL held (the simulation takes it for each call); f(0) = 0 and f(1) = 1 are "
          "checked here, later non-finite values raise NumericalError.")
      .def_static(
          "table", [](py::handle s, py::handle values) { return table_transfer(s, values, "LoadTransfer.table"); },
          py::arg("s"), py::arg("values"),
          "A sampled law, linearly interpolated between the samples: s (n,) strictly increasing from 0 to 1 "
          "(both included), values (n,) (scalar λ) or (n, 3) (λ1, λ2, λ3), finite, with values[0] = 0 and "
          "values[-1] = 1.")
      .def(
          "__call__", [](const wb::LoadTransfer& t, double x) { return Eigen::Vector3d(t.weights(x)); }, py::arg("s"),
          "(λ1, λ2, λ3) at the phase fraction s (clamped to [0, 1]).")
      .def_property_readonly("is_scalar", &wb::LoadTransfer::is_scalar, "λ1 = λ2 = λ3 (the virtual support point (1.6)).")
      .def_property_readonly("is_custom", &wb::LoadTransfer::is_custom, "A user law (function or table).")
      .def_property_readonly(
          "shapes",
          [](const wb::LoadTransfer& t) -> py::object {
            if (t.is_custom()) return py::none();
            return py::make_tuple(shape_name(t.shapes[0]), shape_name(t.shapes[1]), shape_name(t.shapes[2]));
          },
          "The built-in shapes of (λ1, λ2, λ3), or None for a user law.")
      .def("__repr__", [](const wb::LoadTransfer& t) {
        if (t.is_custom()) return "LoadTransfer(" + t.name + (t.custom_scalar ? ", scalar" : ", diagonal") + ")";
        return std::string("LoadTransfer(") + shape_name(t.shapes[0]) + ", " + shape_name(t.shapes[1]) + ", " +
               shape_name(t.shapes[2]) + ")";
      });

  py::class_<wb::FootprintTrack>(m, "FootprintTrack",
                                 "The footprint track and phase schedule (biped.md §3, §4): footholds "
                                 "(K, 3), the leg (0/1) of each, the start and the K - 1 switch times "
                                 "(timed), or a state-dependent switch distance (switch when "
                                 "(r0 - r_k).direction = distance, located by CVODE's events); "
                                 "double-support phases of duration double_support with the "
                                 "load-transfer weights Λ(t) of (1.5).\n\n"
                                 "footholds: (K, 3) [m]; legs: K integers 0/1 (None: alternating from 0); "
                                 "start [s]; switch_times: K - 1 increasing times [s] (timed track); "
                                 "double_support: duration [s]; transfer: 'linear', 'smoothstep', 'cosine' or "
                                 "three of them (diagonal Λ), a callable s -> λ or (λ1, λ2, λ3) of the phase "
                                 "fraction s = (t - t_i)/τ_ds, or a LoadTransfer (e.g. LoadTransfer.table); "
                                 "switch_distance [m] with the unit "
                                 "switch_direction (state-dependent switching instead of switch_times).")
      .def(py::init([](py::handle footholds, py::handle legs, double start, py::handle switch_times,
                       double double_support, py::handle transfer, py::handle switch_distance,
                       py::handle switch_direction) {
             constexpr const char* w = "FootprintTrack";
             const Eigen::Matrix3Xd F = columns(footholds, w, "footholds");
             Eigen::VectorXi L;
             if (legs.is_none()) {
               L.resize(F.cols());
               for (Eigen::Index k = 0; k < F.cols(); ++k) L[k] = static_cast<int>(k % 2);
             } else {
               const Eigen::VectorXd Ld = as_vector(legs, w, "legs");
               L = Ld.cast<int>();
               require((L.cast<double>() - Ld).cwiseAbs().maxCoeff() == 0, arg_context(w, "legs"),
                       "must be integers 0 or 1");
             }
             std::optional<wb::DistanceSwitch> ds;
             if (!switch_distance.is_none())
               ds = wb::DistanceSwitch{as_vector3(switch_direction, w, "switch_direction"),
                                       cast_arg<double>(switch_distance, w, "switch_distance", "a number [m] or None")};
             const Eigen::VectorXd sw = switch_times.is_none() ? Eigen::VectorXd() : as_vector(switch_times, w, "switch_times");
             return wb::FootprintTrack(F, L, start, sw, double_support, load_transfer(transfer, w), ds);
           }),
           py::arg("footholds"), py::arg("legs") = py::none(), py::arg("start") = 0.0,
           py::arg("switch_times") = py::none(), py::kw_only(), py::arg("double_support") = 0.0,
           py::arg("transfer") = py::none(), py::arg("switch_distance") = py::none(),
           py::arg_v("switch_direction", Eigen::Vector3d::UnitX(), "(1.0, 0.0, 0.0)"))
      .def_property_readonly("footholds", [](const wb::FootprintTrack& t) { return rows(t.footholds); },
                             "Foothold positions (K, 3) [m].")
      .def_property_readonly("legs", [](const wb::FootprintTrack& t) { return Eigen::VectorXi(t.legs); },
                             "The leg (0/1) of each foothold.")
      .def_readonly("start", &wb::FootprintTrack::start, "Start time [s].")
      .def_property_readonly("switch_times", [](const wb::FootprintTrack& t) { return Eigen::VectorXd(t.switch_times); },
                             "The K - 1 switch times [s] (empty for a distance-switched track).")
      .def_readonly("double_support", &wb::FootprintTrack::double_support, "Double-support duration [s].")
      .def_property_readonly("transfer",
                             [](const wb::FootprintTrack& t) -> py::tuple {
                               if (t.transfer.is_custom())
                                 return py::make_tuple(t.transfer.name, t.transfer.name, t.transfer.name);
                               return py::make_tuple(shape_name(t.transfer.shapes[0]), shape_name(t.transfer.shapes[1]),
                                                     shape_name(t.transfer.shapes[2]));
                             },
                             "The load-transfer shapes of (λ1, λ2, λ3) (1.5) (a user law: its description, "
                             "three times).")
      .def_property_readonly("load_transfer", [](const wb::FootprintTrack& t) { return t.transfer; },
                             "The load-transfer law Λ(s) (LoadTransfer).")
      .def_property_readonly("timed", &wb::FootprintTrack::timed, "True when the switches are at given times.")
      .def("phases", &wb::FootprintTrack::phases, py::arg("t_end"),
           "The phases (Phase list) of a timed track over [start, t_end] (t_end [s]).")
      .def("load_weights",
           [](const wb::FootprintTrack& t, double s) { return Eigen::Vector3d(t.transfer.weights(s)); },
           py::arg("s"), "(λ1, λ2, λ3) at s = (t - t_i)/τ_ds in [0, 1] (1.5).")
      .def("__len__", &wb::FootprintTrack::steps)
      .def("__repr__", [](const wb::FootprintTrack& t) {
        return "FootprintTrack(steps=" + std::to_string(t.steps()) + ", start=" + repr_num(t.start) +
               ", timed=" + repr_bool(t.timed()) + ", double_support=" + repr_num(t.double_support) +
               ", footholds=" + repr_array(Eigen::MatrixXd(t.footholds.transpose())) + ")";
      });

  m.def(
      "comfortable_gait_track",
      [](double V, double T, double y0, double x0, int steps, py::handle Delta0, double start, double double_support,
         py::handle transfer) {
        wb::ComfortableGaitSpec s;
        s.V = V;
        s.T = T;
        s.y0 = y0;
        s.x0 = x0;
        s.steps = steps;
        if (!Delta0.is_none())
          s.Delta0 = cast_arg<double>(Delta0, "comfortable_gait_track", "Delta0", "a number [m] or None");
        s.start = start;
        s.double_support = double_support;
        s.transfer = load_transfer(transfer, "comfortable_gait_track");
        return wb::comfortable_gait_track(s);
      },
      py::arg("V"), py::arg("T"), py::arg("y0"), py::kw_only(), py::arg("x0") = 0.0, py::arg("steps") = 8,
      py::arg("Delta0") = py::none(), py::arg("start") = 0.0, py::arg("double_support") = 0.0,
      py::arg("transfer") = py::none(),
      "The track of (4.2): step i at t_i = start + iT/2 on (x_ν⁰ + V t_i, (-1)^i y0, 0), x_ν⁰ = x0 - Δ0; "
      "Δ0 = -VT/4 (4.4) unless given.\n\n"
      "V: speed [m/s]; T: gait period (two steps) [s]; y0: half track width [m]; x0 [m]; steps: number of "
      "footholds; Delta0: the offset Δ0 [m] (None: the feasible -VT/4); start [s]; double_support: duration "
      "[s]; transfer: load-transfer law as FootprintTrack.");

  py::class_<wb::BalancerState>(m, "BalancerState",
                                "Attitude quaternion q = (w, x, y, z) and body angular velocity ω_b [rad/s] "
                                "(the initial state of simulate_balancer). BalancerState(q=(1, 0, 0, 0), "
                                "omega_body=(0, 0, 0)).")
      .def(py::init([](py::handle q, py::handle omega_body) {
             wb::BalancerState s;
             s.q = as_vector(q, "BalancerState", "q", 4);
             s.omega_body = as_vector3(omega_body, "BalancerState", "omega_body");
             return s;
           }),
           py::arg_v("q", Eigen::Vector4d(1, 0, 0, 0), "(1.0, 0.0, 0.0, 0.0)"),
           py::arg_v("omega_body", Eigen::Vector3d::Zero(), "(0.0, 0.0, 0.0)"))
      .def_static(
          "from_euler",
          [](double psi, double theta, double phi, py::handle w) {
            return wb::BalancerState::from_euler(psi, theta, phi, as_vector3(w, "BalancerState.from_euler", "omega_body"));
          },
          py::arg("psi"), py::arg("theta"), py::arg("phi"),
          py::arg_v("omega_body", Eigen::Vector3d::Zero(), "(0.0, 0.0, 0.0)"),
          "From the paper's Euler angles psi, theta, phi [rad] (§2: Q = R_x(ψ) R_y(θ) R_z(φ)) and\n"
          "the body angular velocity omega_body [rad/s].")
      .def_static(
          "from_momentum",
          [](const wb::Body& b, py::handle Q, py::handle L) {
            return wb::BalancerState::from_momentum(b, as_matrix(Q, "BalancerState.from_momentum", "Q", 3, 3),
                                                    as_vector3(L, "BalancerState.from_momentum", "L"));
          },
          py::arg("body"), py::arg("Q"), py::arg("L"),
          "Attitude Q (3x3 rotation) with ω_b = I⁻¹ Qᵀ L for the angular momentum L about O\n"
          "[kg m²/s] (fixed frame) of the Body body.")
      .def_property_readonly("q", [](const wb::BalancerState& s) { return Eigen::Vector4d(s.q); },
                             "Unit attitude quaternion (w, x, y, z).")
      .def_property_readonly("omega_body", [](const wb::BalancerState& s) { return Eigen::Vector3d(s.omega_body); },
                             "Body angular velocity ω_b [rad/s], body axes.")
      .def("__repr__", [](const wb::BalancerState& s) {
        return "BalancerState(q=" + repr_array(Eigen::Vector4d(s.q), 4) +
               ", omega_body=" + repr_array(Eigen::Vector3d(s.omega_body)) + ")";
      });

  py::class_<wb::BalancerMotion>(m, "BalancerMotion",
                                 "The balancer's motion (simulate_balancer; biped.md §4): one row per output time.")
      .def_property_readonly("t", [](const wb::BalancerMotion& r) { return Eigen::VectorXd(r.t); },
                             "Output times (n,) [s].")
      .def_property_readonly("q", [](const wb::BalancerMotion& r) { return Eigen::MatrixXd(r.q.transpose()); },
                             "Unit quaternions (w, x, y, z) per row, (n, 4).")
      .def_property_readonly("euler", [](const wb::BalancerMotion& r) { return rows(r.euler); },
                             "(psi, theta, phi) per row (§2), psi and phi unwrapped.")
      .def_property_readonly("psi", [](const wb::BalancerMotion& r) { return Eigen::VectorXd(r.euler.row(0).transpose()); },
                             "Euler angle ψ (n,) [rad], unwrapped.")
      .def_property_readonly("theta", [](const wb::BalancerMotion& r) { return Eigen::VectorXd(r.euler.row(1).transpose()); },
                             "Euler angle θ (n,) [rad].")
      .def_property_readonly("phi", [](const wb::BalancerMotion& r) { return Eigen::VectorXd(r.euler.row(2).transpose()); },
                             "Euler angle φ (n,) [rad], unwrapped.")
      .def_property_readonly("rotation",
                             [](const wb::BalancerMotion& r) {
                               py::array_t<double> out({static_cast<py::ssize_t>(r.t.size()), py::ssize_t(3), py::ssize_t(3)});
                               auto a = out.mutable_unchecked<3>();
                               for (Eigen::Index j = 0; j < r.t.size(); ++j) {
                                 const Eigen::Matrix3d Q = r.rotation(j);
                                 for (int i = 0; i < 3; ++i)
                                   for (int k = 0; k < 3; ++k) a(j, i, k) = Q(i, k);
                               }
                               return out;
                             },
                             "Attitude matrices Q per row, (n, 3, 3).")
      .def_property_readonly("omega_body", [](const wb::BalancerMotion& r) { return rows(r.omega_body); },
                             "Body angular velocity ω_b (n, 3) [rad/s], body axes.")
      .def_property_readonly("omega", [](const wb::BalancerMotion& r) { return rows(r.omega); },
                             "Angular velocity ω = Q ω_b (n, 3) [rad/s], fixed frame.")
      .def_property_readonly("L", [](const wb::BalancerMotion& r) { return rows(r.L); },
                             "Angular momentum about O, fixed frame (n, 3) [kg m²/s].")
      .def_property_readonly("r0", [](const wb::BalancerMotion& r) { return rows(r.r0); },
                             "Suspension point position (n, 3) [m].")
      .def_property_readonly("v0", [](const wb::BalancerMotion& r) { return rows(r.v0); },
                             "Suspension point velocity (n, 3) [m/s].")
      .def_property_readonly("a0", [](const wb::BalancerMotion& r) { return rows(r.a0); },
                             "Suspension point acceleration (n, 3) [m/s²].")
      .def_property_readonly("R", [](const wb::BalancerMotion& r) { return rows(r.R); },
                             "Total reaction (1.1), (n, 3) [N].")
      .def_property_readonly("R_leg",
                             [](const wb::BalancerMotion& r) {
                               py::array_t<double> out({py::ssize_t(2), static_cast<py::ssize_t>(r.t.size()), py::ssize_t(3)});
                               auto a = out.mutable_unchecked<3>();
                               for (int leg = 0; leg < 2; ++leg)
                                 for (Eigen::Index j = 0; j < r.t.size(); ++j)
                                   for (int i = 0; i < 3; ++i) a(leg, j, i) = r.R_leg[leg](i, j);
                               return out;
                             },
                             "Reactions on leg 0 and leg 1, shape (2, n, 3) [N] ((1.3), (1.5)).")
      .def_property_readonly("foothold", [](const wb::BalancerMotion& r) { return Eigen::MatrixXi(r.foothold.transpose()); },
                             "Foothold index carried by leg 0 / 1 per row, -1 when swinging.")
      .def_property_readonly("phase", [](const wb::BalancerMotion& r) { return Eigen::VectorXi(r.phase); },
                             "Index into `phases` per row.")
      .def_property_readonly("rcond", [](const wb::BalancerMotion& r) { return Eigen::VectorXd(r.rcond); },
                             "Reciprocal condition of the angular-acceleration matrix per row.")
      .def_readonly("phases", &wb::BalancerMotion::phases,
                    "The Phase list run (switch times located when state-dependent).")
      .def_property_readonly("steps", [](const wb::BalancerMotion& r) { return r.stats.steps; },
                             "CVODE steps summed over the phases.")
      .def_property_readonly("rhs_evals", [](const wb::BalancerMotion& r) { return r.stats.rhs_evals; },
                             "Right-hand side evaluations summed over the phases.")
      .def("__repr__", [](const wb::BalancerMotion& r) {
        std::string out = "BalancerMotion(t=" + repr_array(r.t) + ", phases=" + std::to_string(r.phases.size()) +
                          ", steps=" + std::to_string(r.stats.steps);
        if (r.t.size() > 0) {
          const Eigen::Index j = r.t.size() - 1;
          out += ", final_euler=(psi=" + repr_num(r.euler(0, j)) + ", theta=" + repr_num(r.euler(1, j)) +
                 ", phi=" + repr_num(r.euler(2, j)) + ")";
        }
        return out + ")";
      });

  m.def(
      "simulate_balancer",
      [](const wb::Body& body, const wb::SuspensionTrajectory& traj, const wb::FootprintTrack& track,
         const wb::BalancerState& initial, py::handle times, const std::string& method, double rtol, double atol,
         double max_step, long max_steps, double min_rcond, py::handle t0_obj) {
        constexpr const char* w = "simulate_balancer";
        const Eigen::VectorXd t = as_vector(times, w, "times");
        require<DimensionError>(t.size() >= 1, arg_context(w, "times"), "is empty");
        const double t0 = t0_obj.is_none() ? t[0] : cast_arg<double>(t0_obj, w, "t0", "a number [s] or None");
        wb::BalancerOptions o;
        o.method = ode_method(method, w);
        o.rtol = rtol;
        o.atol = atol;
        o.max_step = max_step;
        o.max_steps = max_steps;
        o.min_rcond = min_rcond;
        py::gil_scoped_release release;
        return wb::simulate_balancer(body, traj, track, initial, t0, t, o);
      },
      py::arg("body"), py::arg("trajectory"), py::arg("track"), py::arg("initial"), py::arg("times"), py::kw_only(),
      py::arg("method") = "adams", py::arg("rtol") = 1e-10, py::arg("atol") = 1e-12, py::arg("max_step") = 0.0,
      py::arg("max_steps") = 1000000, py::arg("min_rcond") = 1e-10, py::arg("t0") = py::none(),
      "Integrate the balancer ((1.4), weighted form) phase by phase on CVODE (biped.md §4).\n\n"
      "body: Body; trajectory: SuspensionTrajectory r0(t); track: FootprintTrack; initial: BalancerState at "
      "t0; times: non-decreasing output times [s], times[0] >= t0; t0: the initial time [s] (None: times[0]; "
      "the first output may come after it); method: 'adams' or 'bdf'; rtol, atol: tolerances; "
      "max_step [s] (0: unlimited); max_steps: over the whole run; min_rcond: conditioning floor of the "
      "angular-acceleration matrix (NumericalError below). Returns a BalancerMotion; releases the GIL.");

  m.def(
      "standing_still_momentum",
      [](const wb::Body& b, py::handle r0, py::handle r_support, py::handle L0, double t) {
        constexpr const char* w = "standing_still_momentum";
        return Eigen::Vector3d(wb::standing_still_momentum(b, as_vector3(r0, w, "r0"), as_vector3(r_support, w, "r_support"),
                                                           as_vector3(L0, w, "L0"), t));
      },
      py::arg("body"), py::arg("r0"), py::arg("r_support"), py::arg("L0"), py::arg("t"),
      "(3.1): L(t) = L(0) + t (r0 - r_ν) × P (ρ = 0, any inertia) [kg m²/s]: body: Body; r0: the fixed "
      "suspension point [m]; r_support: the support point r_ν [m]; L0: L(0) [kg m²/s]; t [s].");

  py::class_<AccelerationResult>(m, "BalancerAcceleration",
                                 "The balancer equations (1.1), (1.2) at one instant (balancer_acceleration): "
                                 "ω̇, the total reaction R and its split over the loaded contacts.")
      .def_property_readonly("omega_dot", [](const AccelerationResult& r) { return Eigen::Vector3d(r.acc.omega_dot); },
                             "Angular acceleration ω̇ (3,) [rad/s²], fixed frame.")
      .def_property_readonly("omega_dot_body",
                             [](const AccelerationResult& r) { return Eigen::Vector3d(r.acc.omega_dot_body); },
                             "Angular acceleration in body axes Qᵀ ω̇ (3,) [rad/s²] (the derivative of ω_b).")
      .def_property_readonly("R", [](const AccelerationResult& r) { return Eigen::Vector3d(r.acc.R); },
                             "Total reaction (1.1) (3,) [N].")
      .def_property_readonly("R_contact",
                             [](const AccelerationResult& r) {
                               Eigen::MatrixXd out(r.count, 3);
                               for (int j = 0; j < r.count; ++j)
                                 out.row(j) = r.acc.R_contact[static_cast<std::size_t>(j)].transpose();
                               return out;
                             },
                             "Reactions W_j R per loaded contact (k, 3) [N], in the order of `supports` ((1.3), (1.5)).")
      .def_property_readonly("rcond", [](const AccelerationResult& r) { return r.acc.rcond; },
                             "Reciprocal 1-norm condition number of the ω̇ matrix of biped.md §3.6.")
      .def("__repr__", [](const AccelerationResult& r) {
        return "BalancerAcceleration(omega_dot=" + repr_array(Eigen::Vector3d(r.acc.omega_dot)) +
               ", R=" + repr_array(Eigen::Vector3d(r.acc.R)) + ", contacts=" + std::to_string(r.count) +
               ", rcond=" + repr_num(r.acc.rcond) + ")";
      });

  m.def(
      "balancer_acceleration",
      [](const wb::Body& body, py::handle attitude, py::handle omega_body, py::handle trajectory, double t,
         py::handle supports, py::handle weights, double min_rcond) {
        constexpr const char* w = "balancer_acceleration";
        const Eigen::Matrix3d Q = attitude_matrix(attitude, w);
        const Eigen::Vector3d wb_ = as_vector3(omega_body, w, "omega_body");
        require_finite(wb_, w, "omega_body");
        require(std::isfinite(t), arg_context(w, "t"), "is not finite (", t, ")");
        require(std::isfinite(min_rcond) && min_rcond >= 0, arg_context(w, "min_rcond"),
                "must be finite and >= 0, got ", min_rcond);
        wb::SuspensionState st;
        if (py::isinstance<wb::SuspensionTrajectory>(trajectory)) {
          st = trajectory.cast<const wb::SuspensionTrajectory&>()(t);
        } else {
          const Eigen::MatrixXd rva = as_matrix(trajectory, w, "trajectory", 3, 3);
          require_finite(rva, w, "trajectory");
          st.r = rva.row(0).transpose();
          st.v = rva.row(1).transpose();
          st.a = rva.row(2).transpose();
        }
        const py::array sa = as_numeric_array(supports, w, "supports");
        Eigen::MatrixXd S;
        if (sa.ndim() == 1)
          S = as_vector3(supports, w, "supports").transpose();
        else
          S = as_matrix(supports, w, "supports", -1, 3);
        require<DimensionError>(S.rows() == 1 || S.rows() == 2, arg_context(w, "supports"),
                                "must hold 1 (single support) or 2 (double support: rear, front) points, got ",
                                S.rows());
        require_finite(S, w, "supports");
        wb::ContactLoads loads;
        loads.count = static_cast<int>(S.rows());
        if (loads.count == 1) {
          require(weights.is_none(), arg_context(w, "weights"),
                  "must be None in single support (the support carries R, (1.3))");
          loads.contact[0] = {S.row(0).transpose(), Eigen::Vector3d::Ones()};
        } else {
          require(!weights.is_none(), arg_context(w, "weights"),
                  "is needed in double support: Λ (a number or 3 numbers) of the front contact (1.5)");
          const py::array la = as_numeric_array(weights, w, "weights");
          const Eigen::Vector3d lambda = la.ndim() == 0
                                             ? Eigen::Vector3d::Constant(cast_arg<double>(weights, w, "weights", "a number"))
                                             : as_vector3(weights, w, "weights");
          require_finite(lambda, w, "weights");
          loads.contact[0] = {S.row(0).transpose(), Eigen::Vector3d::Ones() - lambda};  // (1.5) R_π
          loads.contact[1] = {S.row(1).transpose(), lambda};                            // (1.5) R_ν
        }
        AccelerationResult r;
        r.acc = wb::balancer_acceleration(body, Q, wb_, st, loads, min_rcond, t);
        r.count = loads.count;
        return r;
      },
      py::arg("body"), py::arg("attitude"), py::arg("omega_body"), py::arg("trajectory"), py::arg("t"),
      py::arg("supports"), py::arg("weights") = py::none(), py::kw_only(), py::arg("min_rcond") = 1e-10,
      "The balancer equations at one instant (biped.md §3.6): (1.2) with (1.1) solved for ω̇, then R by "
      "(1.1) and R_j = W_j R ((1.3), (1.5)); the right-hand side simulate_balancer integrates.\n\n"
      "body: Body; attitude: unit quaternion (w, x, y, z) or rotation matrix Q (3, 3); omega_body: ω_b "
      "[rad/s]; trajectory: SuspensionTrajectory (evaluated at t) or the rows (r0, r0', r0'') (3, 3) [m, "
      "m/s, m/s²]; t [s]; supports: one support point (3,) or (1, 3), or two (2, 3) in the order (rear π, "
      "front ν) [m]; weights: None in single support, Λ of the front contact (a number λ or (λ1, λ2, λ3)) in "
      "double support, the rear one taking E - Λ; min_rcond: conditioning floor (NumericalError below). "
      "Returns a BalancerAcceleration.");

  m.def(
      "body_rate_from_euler_rates",
      [](py::handle angles, py::handle rates) {
        constexpr const char* w = "body_rate_from_euler_rates";
        const Eigen::Vector3d a = as_vector3(angles, w, "angles"), d = as_vector3(rates, w, "rates");
        return Eigen::Vector3d(wb::body_rate_from_euler_rates({a[0], a[1], a[2]}, d[0], d[1], d[2]));
      },
      py::arg("angles"), py::arg("rates"),
      "(4.6): the body components ω_b = (ω_x', ω_y', ω_z') [rad/s] of the angular velocity from the angles "
      "(ψ, θ, φ) [rad] of §2 (Q = R_x(ψ) R_y(θ) R_z(φ), the order of BalancerMotion.euler) and their rates "
      "(ψ', θ', φ') [rad/s].");
  m.def(
      "euler_rates_from_body_rate",
      [](py::handle angles, py::handle omega_body) {
        constexpr const char* w = "euler_rates_from_body_rate";
        const Eigen::Vector3d a = as_vector3(angles, w, "angles");
        return Eigen::Vector3d(wb::euler_rates_from_body_rate({a[0], a[1], a[2]}, as_vector3(omega_body, w, "omega_body")));
      },
      py::arg("angles"), py::arg("omega_body"),
      "(4.6) solved for the rates: (ψ', θ', φ') [rad/s] from the angles (ψ, θ, φ) [rad] of §2 and the body "
      "rate omega_body = ω_b [rad/s]. Raises NumericalError at the gimbal singularity |cos θ| <= 1e-12.");

  // ---- §5, §6 --------------------------------------------------------------------------------
  m.def(
      "friction_margin",
      [](py::handle R, py::handle n, double K) {
        return wb::friction_margin(as_vector3(R, "friction_margin", "R"), as_vector3(n, "friction_margin", "n"), K);
      },
      py::arg("R"), py::arg("n"), py::arg("K"),
      "(2.1): K (R·n) - |R - n (R·n)| [N] for the reaction R [N], the unit ground normal n and the "
      "friction coefficient K (>= 0: inside the friction cone).");
  m.def(
      "push_quantity",
      [](py::handle R, py::handle r0, py::handle rs, py::handle v) {
        constexpr const char* w = "push_quantity";
        return wb::push_quantity(as_vector3(R, w, "R"), as_vector3(r0, w, "r0"), as_vector3(rs, w, "r_support"), as_vector3(v, w, "r0dot"));
      },
      py::arg("R"), py::arg("r0"), py::arg("r_support"), py::arg("r0dot"),
      "(2.2): (R·τ̂)(e_ν·τ̂) for the reaction R [N], the suspension point r0 [m] moving with r0dot "
      "[m/s] and the support point r_support [m] (> 0: the leg pushes).");
  m.def(
      "two_link_ik",
      [](py::handle hip, py::handle foot, double l0, double l1, const std::string& k, py::handle ref) {
        constexpr const char* w = "two_link_ik";
        const wb::TwoLinkJoints J = wb::two_link_ik(as_vector3(hip, w, "hip"), as_vector3(foot, w, "foot"), l0, l1, knee(k, w),
                                                    as_vector3(ref, w, "reference"));
        py::dict d;
        d["hip"] = J.hip;
        d["knee"] = J.knee;
        d["foot"] = J.foot;
        d["a"] = J.a;
        d["h"] = J.h;
        d["e_hat"] = J.e_hat;
        d["b_hat"] = J.b_hat;
        return d;
      },
      py::arg("hip"), py::arg("foot"), py::arg("l0"), py::arg("l1"), py::arg("knee") = "forward",
      py::arg_v("reference", Eigen::Vector3d::UnitX(), "(1.0, 0.0, 0.0)"),
      "2-link leg inverse kinematics (§6): hip and foot positions [m], link lengths l0, l1 [m], knee "
      "'forward' (human) or 'backward' (bird), reference: the direction that fixes the knee plane. Returns a "
      "dict (hip, knee, foot, a, h, e_hat, b_hat).");
  m.def(
      "three_link_ik",
      [](py::handle hip, py::handle foot, double l0, double l1, double l2, py::handle c, const std::string& k,
         py::handle ref) {
        constexpr const char* w = "three_link_ik";
        const wb::ThreeLinkJoints J =
            wb::three_link_ik(as_vector3(hip, w, "hip"), as_vector3(foot, w, "foot"), l0, l1, l2, as_vector3(c, w, "ankle_direction"),
                              knee(k, w), as_vector3(ref, w, "reference"));
        py::dict d;
        d["hip"] = J.hip;
        d["knee"] = J.knee;
        d["ankle"] = J.ankle;
        d["foot"] = J.foot;
        return d;
      },
      py::arg("hip"), py::arg("foot"), py::arg("l0"), py::arg("l1"), py::arg("l2"), py::arg("ankle_direction"),
      py::arg("knee") = "forward", py::arg_v("reference", Eigen::Vector3d::UnitX(), "(1.0, 0.0, 0.0)"),
      "3-link leg: the ankle at foot + l2 ĉ (ĉ = ankle_direction/|ankle_direction|, any finite non-zero "
      "direction), then the 2-link IK (§6) with l0, l1; "
      "hip, foot [m]; knee and reference as two_link_ik. Returns a dict (hip, knee, ankle, foot).");

  m.def(
      "gait_feasibility",
      [](const wb::BalancerMotion& motion, const wb::FootprintTrack& track, double friction, py::handle normal,
         bool require_push, py::handle leg_lengths, const std::string& k, py::handle reference,
         py::handle ankle_direction) {
        constexpr const char* w = "gait_feasibility";
        wb::FeasibilityOptions o;
        o.friction = friction;
        o.normal = as_vector3(normal, w, "normal");
        o.require_push = require_push;
        if (!leg_lengths.is_none()) {
          o.check_reach = true;
          o.leg = leg_geometry(leg_lengths, k, reference, ankle_direction, w);
        }
        wb::GaitFeasibility f;
        {
          py::gil_scoped_release release;
          f = wb::gait_feasibility(motion, track, o);
        }
        py::dict d;
        d["feasible"] = f.feasible();
        d["normal_force"] = Eigen::MatrixXd(f.normal_force.transpose());
        d["friction_margin"] = Eigen::MatrixXd(f.friction_margin.transpose());
        d["push"] = Eigen::MatrixXd(f.push.transpose());
        d["reach_margin"] = Eigen::MatrixXd(f.reach_margin.transpose());
        d["lift_off"] = condition_dict(f.lift_off);
        d["friction"] = condition_dict(f.friction);
        d["push_condition"] = condition_dict(f.push_condition);
        d["reach"] = condition_dict(f.reach);
        return d;
      },
      py::arg("motion"), py::arg("track"), py::kw_only(), py::arg("friction") = 0.6,
      py::arg_v("normal", Eigen::Vector3d::UnitZ(), "(0.0, 0.0, 1.0)"), py::arg("require_push") = true,
      py::arg("leg_lengths") = py::none(), py::arg("knee") = "forward",
      py::arg_v("reference", Eigen::Vector3d::UnitX(), "(1.0, 0.0, 0.0)"),
      py::arg_v("ankle_direction", Eigen::Vector3d::UnitZ(), "(0.0, 0.0, 1.0)"),
      "The §5 conditions at every output time: per leg (n, 2) arrays and per condition the first "
      "violation time (NaN: never) and the worst margin.\n\n"
      "motion: BalancerMotion; track: its FootprintTrack; friction: coefficient K of (2.1); normal: ground "
      "normal; require_push: check (2.2); leg_lengths: 2 or 3 link lengths [m] to check the reach (None: "
      "skip), with knee, reference and ankle_direction as three_link_ik.");

  m.def(
      "leg_motion",
      [](const wb::BalancerMotion& motion, const wb::FootprintTrack& track, int leg, py::handle lengths,
         const std::string& k, py::handle reference, py::handle ankle_direction) {
        constexpr const char* w = "leg_motion";
        const wb::LegGeometry g = leg_geometry(lengths, k, reference, ankle_direction, w);
        wb::LegMotion L;
        {
          py::gil_scoped_release release;
          L = wb::leg_motion(motion, track, leg, g);
        }
        py::dict d;
        d["hip"] = rows(L.hip);
        d["knee"] = rows(L.knee);
        d["ankle"] = rows(L.ankle);
        d["foot"] = rows(L.foot);
        d["hip_torque"] = rows(L.torque[0]);
        d["knee_torque"] = rows(L.torque[1]);
        d["ankle_torque"] = rows(L.torque[2]);
        d["loaded"] = Eigen::VectorXi(L.loaded);
        return d;
      },
      py::arg("motion"), py::arg("track"), py::arg("leg"), py::arg("lengths"), py::kw_only(),
      py::arg("knee") = "forward", py::arg_v("reference", Eigen::Vector3d::UnitX(), "(1.0, 0.0, 0.0)"),
      py::arg_v("ankle_direction", Eigen::Vector3d::UnitZ(), "(0.0, 0.0, 1.0)"),
      "Joint positions [m] and the joint torques (2.3) u^i = (r^i - r_ν) × R_ν [N m] of one leg (0 or 1) "
      "over the motion (BalancerMotion) on the track (FootprintTrack); lengths: 2 or 3 link lengths [m]; "
      "knee, reference, ankle_direction as three_link_ik. Returns a dict of (n, 3) arrays and `loaded`.");

  m.def(
      "find_periodic_motion",
      [](const wb::Body& body, const wb::SuspensionTrajectory& traj, const wb::FootprintTrack& track, double t0,
         double period, const wb::BalancerState& guess, bool mirror, double tolerance, int max_iterations,
         double rtol) {
        wb::PeriodicMotionOptions o;
        o.mirror = mirror;
        o.tolerance = tolerance;
        o.max_iterations = max_iterations;
        o.integration.rtol = rtol;
        o.integration.atol = rtol * 1e-2;
        wb::PeriodicMotion p;
        {
          py::gil_scoped_release release;
          p = wb::find_periodic_motion(body, traj, track, t0, period, guess, o);
        }
        py::dict d;
        d["initial"] = p.initial;
        d["residual"] = p.residual;
        d["iterations"] = p.iterations;
        d["rank"] = p.rank;
        d["singular_values"] = Eigen::VectorXd(p.singular_values);
        return d;
      },
      py::arg("body"), py::arg("trajectory"), py::arg("track"), py::arg("t0"), py::arg("period"), py::arg("guess"),
      py::kw_only(), py::arg("mirror") = true, py::arg("tolerance") = 1e-10, py::arg("max_iterations") = 25,
      py::arg("rtol") = 1e-12,
      "A periodic 3-D gait by Newton (SVD steps): the state after half a period mirrored by "
      "S = diag(1, -1, 1) (mirror=True, the comfortable gait's symmetry) or after a full period returns.\n\n"
      "body, trajectory, track as simulate_balancer; t0: start time [s]; period [s]; guess: starting "
      "BalancerState; tolerance: on the residual; max_iterations; rtol: integration tolerance (atol = "
      "rtol/100). Returns a dict (initial, residual, iterations, rank, singular_values).");
}

}  // namespace walker::bindings
