// walker._core.biped: Beletsky's biped "balancer" (biped.md). This file: the reduced model of the
// comfortable gait (bind_biped_reduced); the 3-D balancer is in biped_balancer.cpp:
// the momentum (4.5) and the feasibility condition (4.4), the dimensionless parameters n0, n1,
// K0, the reduced Euler-angle equations (4.7) and their linear axis form, the Taylor axis
// integrator, the natural periodic solution (Newton on the half-period residual or the
// paper's fixed point (4.8)), the monodromy matrix, and the analytic approximations
// (4.10)-(4.13) vectorised over τ.
//
// Conversions happen with the GIL held (shapes checked so that a message names the Python
// argument); values are validated by the C++ functions (walker::Error → walker.*Error, see
// errors.cpp); every integration, search and vectorised evaluation runs with the GIL released.
// All objects are immutable values, so concurrent calls from several Python threads are safe.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "walker/biped/approximations.hpp"
#include "walker/biped/comfortable_gait.hpp"
#include "walker/biped/periodic_gait.hpp"
#include "walker/biped/reduced_model.hpp"
#include "walker/error.hpp"

namespace py = pybind11;

namespace walker::bindings {
namespace {

namespace wb = walker::biped;

// ------------------------------------------------------------------ helpers

/// numpy.asarray(obj) as a C-contiguous float64 array of any rank (0-D for a scalar), with
/// as_real_array's checks and messages.
RealArray as_real_any(py::handle obj, const char* where, const char* name) {
  int ndim = 1;  // None and unconvertible objects: let as_real_array raise its message
  if (!obj.is_none()) {
    try {
      ndim = static_cast<int>(to_numpy_array(obj).ndim());
    } catch (py::error_already_set&) {
    }
  }
  return as_real_array(obj, ndim, where, name);
}

/// f applied to every entry of the real array `tau` (GIL released): a float for a scalar (0-D)
/// input, otherwise an array of tau's shape.
template <class F>
py::object map_tau(py::handle tau, const char* where, F&& f) {
  const RealArray a = as_real_any(tau, where, "tau");
  const std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  RealArray out(shape);
  const double* in = a.data();
  double* o = out.mutable_data();
  const py::ssize_t n = a.size();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) o[i] = f(in[i]);
  }
  for (py::ssize_t i = 0; i < n; ++i)  // a finite tau with an inf/NaN value: the closed form overflowed
    require<NumericalError>(!std::isfinite(in[i]) || std::isfinite(o[i]), where, ": the value at tau = ", in[i],
                            " overflows the floating-point range (", o[i], "): parameters too large");
  if (a.ndim() == 0) return py::float_(o[0]);
  return std::move(out);
}

/// A closed form of finite scalar arguments: InvalidArgument for a non-finite argument,
/// NumericalError when the value overflows.
double closed_form(const char* where, std::initializer_list<std::pair<const char*, double>> args, double value) {
  for (const auto& a : args)
    require(std::isfinite(a.second), arg_context(where, a.first), "is not finite (", a.second, ")");
  require<NumericalError>(std::isfinite(value), where, ": the value overflows the floating-point range (", value,
                          "): parameters too large");
  return value;
}

/// (fx(τ), fy(τ)) for a function returning DeltaL, as map_tau.
template <class F>
py::tuple map_tau_pair(py::handle tau, const char* where, F&& f) {
  const RealArray a = as_real_any(tau, where, "tau");
  const std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  RealArray ox(shape), oy(shape);
  const double* in = a.data();
  double* x = ox.mutable_data();
  double* y = oy.mutable_data();
  const py::ssize_t n = a.size();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const wb::DeltaL d = f(in[i]);
      x[i] = d.x;
      y[i] = d.y;
    }
  }
  if (a.ndim() == 0) return py::make_tuple(py::float_(x[0]), py::float_(y[0]));
  return py::make_tuple(std::move(ox), std::move(oy));
}

wb::PeriodicMethod parse_method(const std::string& s, const char* where) {
  if (s == "newton") return wb::PeriodicMethod::Newton;
  if (s == "fixed_point") return wb::PeriodicMethod::FixedPoint;
  fail<InvalidArgument>(arg_context(where, "method"), "must be 'newton' or 'fixed_point', got '",
                        s, "'");
}

const char* method_name(wb::PeriodicMethod m) {
  return m == wb::PeriodicMethod::Newton ? "newton" : "fixed_point";
}

/// The Taylor options from Python: None → defaults.
wb::TaylorOptions taylor_or_default(const py::object& o, const char* where = "taylor") {
  if (o.is_none()) return {};
  return cast_arg<wb::TaylorOptions>(o, where, "taylor", "a walker.biped.TaylorOptions or None");
}

void validate_taylor(const wb::TaylorOptions& o, const char* where) {
  require(std::isfinite(o.tolerance) && o.tolerance > 0, arg_context(where, "tolerance"),
          "must be finite and positive, got ", o.tolerance);
  require(std::isfinite(o.rho_max) && o.rho_max > 0, arg_context(where, "rho_max"),
          "must be finite and positive, got ", o.rho_max);
  require(o.max_order >= 3 && o.max_order <= 1000, arg_context(where, "max_order"),
          "must be in [3, 1000], got ", o.max_order);
}

void validate_periodic(const wb::PeriodicOptions& o, const char* where) {
  require(std::isfinite(o.tolerance) && o.tolerance > 0, arg_context(where, "tolerance"),
          "must be finite and positive, got ", o.tolerance);
  require(o.max_iterations >= 1, arg_context(where, "max_iterations"), "must be at least 1, got ",
          o.max_iterations);
  require(std::isnan(o.ly0_guess) || std::isfinite(o.ly0_guess), arg_context(where, "ly0_guess"),
          "is not finite (", o.ly0_guess, ")");
  require(std::isnan(o.psi0_guess) || std::isfinite(o.psi0_guess),
          arg_context(where, "psi0_guess"), "is not finite (", o.psi0_guess, ")");
}

/// An optional float: None → NaN (the C++ "not given"); NaN itself is rejected.
double optional_guess(const py::object& v, const char* where, const char* name) {
  if (v.is_none()) return std::numeric_limits<double>::quiet_NaN();
  const double x = cast_arg<double>(v, where, name, "a number or None");
  require(std::isfinite(x), arg_context(where, name), "is not finite (", x, ")");
  return x;
}

py::object nan_to_none(double x) {
  if (std::isnan(x)) return py::none();
  return py::float_(x);
}

std::string params_repr(const wb::ReducedParams& p) {
  std::ostringstream os;
  os.precision(17);
  os << "ReducedParams(n0=" << p.n0 << ", n1=" << p.n1 << ", K0=" << p.K0 << ", lx0=" << p.lx0
     << ", ly0=" << p.ly0 << ", lz=" << p.lz << ")";
  return os.str();
}

// ------------------------------------------------------------------ the reduced model

void bind_biped_reduced(py::module_& m) {
  // ---------------------------------------------------------------- comfortable gait (§8)
  m.def(
      "delta_l",
      [](py::handle tau) { return map_tau_pair(tau, "delta_l", wb::delta_l); }, py::arg("tau"),
      "(Δl_x, Δl_y) of (4.5): the zero-mean periodic part of the dimensionless angular\n"
      "momentum of the comfortable gait, period 4 in τ = (t − t_i)/T0 (kinks at even τ; the\n"
      "branch 2 ≤ τ < 4 is taken at τ = 2). Vectorised: tau may be a float or an array of any\n"
      "shape; returns two floats or two arrays of that shape. Releases the GIL.");
  m.def(
      "delta_l_derivative",
      [](py::handle tau) {
        return map_tau_pair(tau, "delta_l_derivative", wb::delta_l_derivative);
      },
      py::arg("tau"),
      "dΔl/dτ of (4.5) (the right derivative at the kinks τ = 0, 2 mod 4), vectorised as\n"
      "delta_l: tau (dimensionless time τ) a float or an array.");
  m.def("feasible_offset", &wb::feasible_offset, py::arg("V"), py::arg("T"),
        "The foothold offset Δ0 = x0 − x_ν⁰ [m] of the feasible gait (4.4): Δ0 = −VT/4 (the hip is\n"
        "symmetric with respect to the foothold; only then the angular momentum stays bounded).\n"
        "V: walking speed [m/s]; T: gait period (two steps) [s].");
  m.def("is_feasible", &wb::is_feasible, py::arg("Delta0"), py::arg("V"), py::arg("T"),
        py::arg("rel_tol") = 1e-12,
        "Whether the offset Delta0 (Δ0 [m]) satisfies the feasibility condition (4.4) Δ0 = −VT/4 to\n"
        "|Δ0 + VT/4| <= rel_tol |VT/4|; V: speed [m/s], T: gait period [s].");

  py::class_<wb::GaitPhysical>(
      m, "GaitPhysical",
      "Physical data of the comfortable gait (SI units): weight P = Mg [N] > 0, speed V of the\n"
      "suspension point O along x [m/s] >= 0, gait period T (two steps) [s] > 0 (T0 = T/4),\n"
      "half track width y0 [m] >= 0, equatorial and polar moments of inertia about O, A and C\n"
      "[kg m²] > 0. Checked by dimensionless_parameters.")
      .def(py::init([](double P, double V, double T, double y0, double A, double C) {
             return wb::GaitPhysical{P, V, T, y0, A, C};
           }),
           py::kw_only(), py::arg("P"), py::arg("V"), py::arg("T"), py::arg("y0"), py::arg("A"),
           py::arg("C"))
      .def_readonly("P", &wb::GaitPhysical::P, "Weight P = Mg [N].")
      .def_readonly("V", &wb::GaitPhysical::V, "Speed of the suspension point along x [m/s].")
      .def_readonly("T", &wb::GaitPhysical::T, "Gait period (two steps) [s]; T0 = T/4.")
      .def_readonly("y0", &wb::GaitPhysical::y0, "Half track width [m].")
      .def_readonly("A", &wb::GaitPhysical::A, "Equatorial moment of inertia about O [kg m²].")
      .def_readonly("C", &wb::GaitPhysical::C, "Polar moment of inertia about O [kg m²].")
      .def("__repr__", [](const wb::GaitPhysical& g) {
        return "GaitPhysical(P=" + repr_num(g.P) + ", V=" + repr_num(g.V) + ", T=" + repr_num(g.T) +
               ", y0=" + repr_num(g.y0) + ", A=" + repr_num(g.A) + ", C=" + repr_num(g.C) + ")";
      });

  // Registered before GaitParameters.reduced_params so that its signature names the Python type.
  py::class_<wb::ReducedParams> reduced_params_cls(
      m, "ReducedParams",
      "Parameters of the reduced equations (4.7): n0, n1, K0 = A/C (> 0) and the mean\n"
      "dimensionless momenta l_x⁰, l_y⁰ and l_z (constant); l = l⁰ + Δl(τ) with Δl of (4.5).\n"
      "All finite (checked at construction); the natural periodic gait has l_x⁰ = l_z = 0.\n\n"
      "ReducedParams(n0, n1, K0, *, lx0=0, ly0=0, lz=0): lx0, ly0, lz are l_x⁰, l_y⁰, l_z.");

  py::class_<wb::GaitParameters>(
      m, "GaitParameters",
      "The dimensionless parameters of (4.7): n0 = P V T0³/A, n1 = P y0 T0²/A, K0 = A/C.")
      .def(py::init([](double n0, double n1, double K0) { return wb::GaitParameters{n0, n1, K0}; }),
           py::kw_only(), py::arg("n0"), py::arg("n1"), py::arg("K0"))
      .def_readonly("n0", &wb::GaitParameters::n0, "n0 = P V T0³/A (dimensionless).")
      .def_readonly("n1", &wb::GaitParameters::n1, "n1 = P y0 T0²/A (dimensionless).")
      .def_readonly("K0", &wb::GaitParameters::K0, "K0 = A/C (dimensionless).")
      .def(
          "reduced_params",
          [](const wb::GaitParameters& g, double lx0, double ly0, double lz) {
            wb::ReducedParams p{g.n0, g.n1, g.K0, lx0, ly0, lz};
            wb::validate(p, "GaitParameters.reduced_params");
            return p;
          },
          py::kw_only(), py::arg("lx0") = 0.0, py::arg("ly0") = 0.0, py::arg("lz") = 0.0,
          "ReducedParams with these n0, n1, K0 and the given mean momenta lx0, ly0, lz\n"
          "(l_x⁰, l_y⁰, l_z of (4.7), dimensionless).")
      .def("__repr__", [](const wb::GaitParameters& g) {
        std::ostringstream os;
        os.precision(17);
        os << "GaitParameters(n0=" << g.n0 << ", n1=" << g.n1 << ", K0=" << g.K0 << ")";
        // (17 digits: the parameters round-trip)
        return os.str();
      });
  m.def("dimensionless_parameters", &wb::dimensionless_parameters, py::arg("gait"),
        "n0 = P V T0³/A, n1 = P y0 T0²/A, K0 = A/C with T0 = T/4 (biped.md §1, (4.7)) from the\n"
        "physical data gait (a GaitPhysical); raises InvalidArgumentError naming the offending\n"
        "quantity. Returns a GaitParameters.");

  // ---------------------------------------------------------------- the reduced equations (§9)
  reduced_params_cls
      .def(py::init([](double n0, double n1, double K0, double lx0, double ly0, double lz) {
             wb::ReducedParams p{n0, n1, K0, lx0, ly0, lz};
             wb::validate(p, "ReducedParams");
             return p;
           }),
           py::arg("n0"), py::arg("n1"), py::arg("K0"), py::kw_only(), py::arg("lx0") = 0.0,
           py::arg("ly0") = 0.0, py::arg("lz") = 0.0)
      .def_readonly("n0", &wb::ReducedParams::n0, "n0 = P V T0³/A of (4.7).")
      .def_readonly("n1", &wb::ReducedParams::n1, "n1 = P y0 T0²/A of (4.7).")
      .def_readonly("K0", &wb::ReducedParams::K0, "K0 = A/C of (4.7).")
      .def_readonly("lx0", &wb::ReducedParams::lx0, "Mean momentum l_x⁰ (dimensionless).")
      .def_readonly("ly0", &wb::ReducedParams::ly0, "Mean momentum l_y⁰ (dimensionless).")
      .def_readonly("lz", &wb::ReducedParams::lz, "Momentum l_z (constant, dimensionless).")
      .def(
          "replace",
          [](const wb::ReducedParams& p, py::object n0, py::object n1, py::object K0,
             py::object lx0, py::object ly0, py::object lz) {
            wb::ReducedParams q = p;
            auto set = [](double& dst, const py::object& v, const char* name) {
              if (!v.is_none()) dst = cast_arg<double>(v, "ReducedParams.replace", name, "a number or None");
            };
            set(q.n0, n0, "n0");
            set(q.n1, n1, "n1");
            set(q.K0, K0, "K0");
            set(q.lx0, lx0, "lx0");
            set(q.ly0, ly0, "ly0");
            set(q.lz, lz, "lz");
            wb::validate(q, "ReducedParams.replace");
            return q;
          },
          py::kw_only(), py::arg("n0") = py::none(), py::arg("n1") = py::none(),
          py::arg("K0") = py::none(), py::arg("lx0") = py::none(), py::arg("ly0") = py::none(),
          py::arg("lz") = py::none(),
          "A copy with the given fields changed (each of n0, n1, K0, lx0, ly0, lz: None keeps\n"
          "the current value); validated like the constructor.")
      .def("__eq__",
           [](const wb::ReducedParams& a, const py::object& other) {
             if (!py::isinstance<wb::ReducedParams>(other)) return false;
             const auto& b = other.cast<const wb::ReducedParams&>();
             return a.n0 == b.n0 && a.n1 == b.n1 && a.K0 == b.K0 && a.lx0 == b.lx0 &&
                    a.ly0 == b.ly0 && a.lz == b.lz;
           },
           py::arg("other"), "True when other is a ReducedParams with all six fields equal.")
      .def("__hash__",
           [](const wb::ReducedParams& p) {
             return py::hash(py::make_tuple(p.n0, p.n1, p.K0, p.lx0, p.ly0, p.lz));
           },
           "Hash of the six fields (consistent with __eq__; the fields are read-only).")
      .def("__repr__", &params_repr);

  py::class_<wb::TaylorOptions>(
      m, "TaylorOptions",
      "Controls of the Taylor-series integrator of the axis form e' = Ω(τ) × e: a series ends\n"
      "when three consecutive terms are below tolerance·|sum| (default 1e-17: truncation below\n"
      "rounding); steps satisfy Σ_j |W_j| |h|^(j+1) <= rho_max (default 3: a half period in 2-4\n"
      "steps for n0, n1 ~ 1); a series not converged after max_order terms halves the step.")
      .def(py::init([](double tolerance, double rho_max, int max_order) {
             wb::TaylorOptions o;
             o.tolerance = tolerance;
             o.rho_max = rho_max;
             o.max_order = max_order;
             validate_taylor(o, "TaylorOptions");
             return o;
           }),
           py::kw_only(), py::arg("tolerance") = 1e-17, py::arg("rho_max") = 3.0,
           py::arg("max_order") = 60)
      .def_readonly("tolerance", &wb::TaylorOptions::tolerance,
                    "Relative truncation tolerance of a series.")
      .def_readonly("rho_max", &wb::TaylorOptions::rho_max, "Step-size bound sum_j |W_j| |h|^(j+1).")
      .def_readonly("max_order", &wb::TaylorOptions::max_order, "Terms allowed per series.")
      .def("__repr__", [](const wb::TaylorOptions& o) {
        return "TaylorOptions(tolerance=" + repr_num(o.tolerance) + ", rho_max=" +
               repr_num(o.rho_max) + ", max_order=" + std::to_string(o.max_order) + ")";
      });

  m.def("momentum", &wb::momentum, py::arg("tau"), py::arg("params"),
        "l(τ) = l⁰ + Δl(τ) (4.5): (l_x, l_y, l_z) at the dimensionless time tau for the\n"
        "ReducedParams params.");
  m.def("axis_omega", &wb::axis_omega, py::arg("tau"), py::arg("params"),
        "Ω(τ) = (n1 l_x, n0 l_y, n0 l_z) at time tau for the ReducedParams params: the symmetry\n"
        "axis obeys e' = Ω × e (biped.md §9).");
  m.def("axis_from_angles",
        [](double theta, double psi) {
          for (const auto& a : {std::pair<const char*, double>{"theta", theta}, {"psi", psi}})
            require(std::isfinite(a.second), arg_context("axis_from_angles", a.first), "is not finite (", a.second,
                    ")");
          return wb::axis_from_angles(theta, psi);
        },
        py::arg("theta"), py::arg("psi"),
        "The symmetry axis e = Q (0, 0, 1)ᵀ = (sin θ, −cos θ sin ψ, cos θ cos ψ) for the Euler\n"
        "angles theta (θ) and psi (ψ) [rad].");
  m.def(
      "angles_from_axis",
      [](py::handle e) {
        const wb::AxisAngles a = wb::angles_from_axis(as_vector3(e, "angles_from_axis", "e"));
        return py::make_tuple(a.theta, a.psi);
      },
      py::arg("e"),
      "(θ, ψ) of an axis e (not necessarily unit): θ = atan2(e_x, |(e_y, e_z)|) ∈ [−π/2, π/2],\n"
      "ψ = atan2(−e_y, e_z) ∈ (−π, π].");
  m.def(
      "reduced_rhs",
      [](double tau, py::handle y, const wb::ReducedParams& p, py::handle l) {
        const Eigen::Vector3d yv = as_vector3(y, "reduced_rhs", "y");
        if (l.is_none()) return wb::reduced_rhs(tau, yv, p);
        require(std::isfinite(tau), arg_context("reduced_rhs", "tau"), "is not finite (", tau, ")");
        return wb::reduced_rhs_momentum(yv, as_vector3(l, "reduced_rhs", "momentum"), p, tau);
      },
      py::arg("tau"), py::arg("y"), py::arg("params"), py::kw_only(), py::arg("momentum") = py::none(),
      "(θ', ψ', φ') of the reduced equations (4.7), general form with l_z, at y = (θ, ψ, φ):\n"
      "(tau: dimensionless time; params: ReducedParams; momentum: None for the comfortable gait's\n"
      "l = (lx0 + Δl_x(τ), ly0 + Δl_y(τ), lz) (4.5), or the full dimensionless momenta (l_x, l_y, l_z)\n"
      "at this instant, any values (biped.md §9.2), which replace them: then only n0, n1, K0 of\n"
      "params are used)\n"
      "θ' = n0 (l_y cos ψ + l_z sin ψ), ψ' = n1 l_x + n0 (l_y sin ψ − l_z cos ψ) tan θ,\n"
      "φ' = n1 (K0 − 1) l_x sin θ + n0 (l_z cos ψ − l_y sin ψ)(sin²θ + K0 cos²θ)/cos θ.\n"
      "Raises NumericalError when |θ| reaches π/2 (the Euler angles are singular there).");
  m.def(
      "phi_rate",
      [](double tau, py::handle e, const wb::ReducedParams& p) {
        return wb::phi_rate(tau, as_vector3(e, "phi_rate", "e"), p);
      },
      py::arg("tau"), py::arg("e"), py::arg("params"),
      "φ' of (4.7) at time tau in terms of the unit axis e (valid off the poles e_x = ±1), for\n"
      "the ReducedParams params.");
  m.def(
      "propagate_axis",
      [](const wb::ReducedParams& p, double tau0, double tau1, py::handle e0,
         const py::object& taylor) {
        const Eigen::Vector3d e = as_vector3(e0, "propagate_axis", "e0");
        const wb::TaylorOptions o = taylor_or_default(taylor, "propagate_axis");
        py::gil_scoped_release release;
        return wb::propagate_axis(p, tau0, tau1, e, o);
      },
      py::arg("params"), py::arg("tau0"), py::arg("tau1"), py::arg("e0"), py::kw_only(),
      py::arg("taylor") = py::none(),
      "e(τ1) of the linear axis equation e' = Ω(τ) × e from e(τ0) = e0, by Taylor series on\n"
      "each half period (Ω is a quadratic polynomial in τ there); either direction, any τ0,\n"
      "τ1 (split at the kinks of (4.5)). params: ReducedParams; tau0, tau1: start and end\n"
      "times; taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.");
  m.def(
      "axis_fundamental_matrix",
      [](const wb::ReducedParams& p, double tau0, double tau1, const py::object& taylor) {
        const wb::TaylorOptions o = taylor_or_default(taylor, "axis_fundamental_matrix");
        py::gil_scoped_release release;
        return wb::axis_fundamental_matrix(p, tau0, tau1, o);
      },
      py::arg("params"), py::arg("tau0"), py::arg("tau1"), py::kw_only(),
      py::arg("taylor") = py::none(),
      "The fundamental matrix Φ(τ1, τ0) of e' = Ω × e (3x3, a rotation) from tau0 to tau1 for\n"
      "the ReducedParams params; taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.");

  py::class_<wb::HalfPeriodResidual>(
      m, "HalfPeriodResidual",
      "The half-period residual of the natural periodicity conditions θ(2) = θ0, ψ(2) = −ψ0:\n"
      "F = (θ(2) − θ0, ψ(2) + ψ0) (ψ part reduced to (−π, π]), its exact Jacobian\n"
      "J = ∂F/∂(l_y⁰, ψ0) from the variational equations, and the axis e(2).")
      .def_readonly("F", &wb::HalfPeriodResidual::F, "F = (θ(2) − θ0, ψ(2) + ψ0) [rad].")
      .def_readonly("J", &wb::HalfPeriodResidual::J, "J = ∂F/∂(l_y⁰, ψ0) (2x2).")
      .def_readonly("e2", &wb::HalfPeriodResidual::e2, "The symmetry axis e(2).")
      .def("__repr__", [](const wb::HalfPeriodResidual& r) {
        return "HalfPeriodResidual(F=" + repr_array(r.F) + ", J=" + repr_array(r.J) +
               ", e2=" + repr_array(r.e2) + ")";
      });
  m.def(
      "half_period_residual",
      [](const wb::ReducedParams& p, double theta0, double psi0, const py::object& taylor) {
        const wb::TaylorOptions o = taylor_or_default(taylor, "half_period_residual");
        py::gil_scoped_release release;
        return wb::half_period_residual(p, theta0, psi0, o);
      },
      py::arg("params"), py::arg("theta0"), py::arg("psi0"), py::kw_only(),
      py::arg("taylor") = py::none(),
      "F and J of the half-period conditions at params.ly0 and (θ0, ψ0) = (theta0, psi0) [rad]\n"
      "(biped.md §10, step 2 of the algorithm); taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.");

  py::class_<wb::ReducedTrajectory>(
      m, "ReducedTrajectory",
      "Samples of (θ, ψ, φ) of (4.7): angles[j] = (θ, ψ, φ) at tau[j]; ψ continuous\n"
      "(unwrapped). Unpacks as tau, theta, psi, phi = trajectory.")
      .def_readonly("tau", &wb::ReducedTrajectory::tau, "Sample times τ (dimensionless).")
      .def_readonly("angles", &wb::ReducedTrajectory::angles, "(len(tau), 3): θ, ψ, φ.")
      .def_property_readonly(
          "theta", [](const wb::ReducedTrajectory& s) { return Eigen::VectorXd(s.angles.col(0)); },
          "Pitch θ(τ) about the intermediate y axis.")
      .def_property_readonly(
          "psi", [](const wb::ReducedTrajectory& s) { return Eigen::VectorXd(s.angles.col(1)); },
          "Lateral tilt ψ(τ) about the fixed x axis.")
      .def_property_readonly(
          "phi", [](const wb::ReducedTrajectory& s) { return Eigen::VectorXd(s.angles.col(2)); },
          "Spin φ(τ) about the body axis z'.")
      .def("__repr__", [](const wb::ReducedTrajectory& s) {
        std::string out = "ReducedTrajectory(tau=" + repr_array(s.tau) + ", angles=" + repr_array(s.angles);
        if (s.tau.size() > 0) {
          const Eigen::Index j = s.tau.size() - 1;
          out += ", final=(theta=" + repr_num(s.angles(j, 0)) + ", psi=" + repr_num(s.angles(j, 1)) +
                 ", phi=" + repr_num(s.angles(j, 2)) + ")";
        }
        return out + ")";
      })
      .def("__iter__", [](const wb::ReducedTrajectory& s) {
        py::tuple t = py::make_tuple(s.tau, Eigen::VectorXd(s.angles.col(0)),
                                     Eigen::VectorXd(s.angles.col(1)),
                                     Eigen::VectorXd(s.angles.col(2)));
        return py::iter(t);
      });
  m.def(
      "integrate_reduced",
      [](const wb::ReducedParams& p, double theta0, double psi0, double phi0, py::handle taus,
         const py::object& taylor) {
        const Eigen::VectorXd t = as_vector(taus, "integrate_reduced", "taus");
        const wb::TaylorOptions o = taylor_or_default(taylor, "integrate_reduced");
        py::gil_scoped_release release;
        return wb::integrate_reduced(p, theta0, psi0, phi0, t, o);
      },
      py::arg("params"), py::arg("theta0"), py::arg("psi0"), py::arg("phi0"), py::arg("taus"),
      py::kw_only(), py::arg("taylor") = py::none(),
      "θ, ψ, φ of the reduced equations (4.7) at the non-decreasing times taus >= 0, started at\n"
      "τ = 0 from (θ0, ψ0, φ0): the axis by the Taylor integrator, φ by Gauss-Legendre\n"
      "quadrature of φ'(τ, e(τ)); the branches of (4.5) switch at even τ. Raises NumericalError\n"
      "if the axis reaches a pole (θ = ±π/2). params: ReducedParams; theta0, psi0, phi0 [rad];\n"
      "taylor: TaylorOptions of the axis integrator (None: defaults). Releases the GIL.");

  // ---------------------------------------------------------------- the natural periodic gait (§10)
  py::class_<wb::PeriodicOptions>(
      m, "PeriodicOptions",
      "Controls of find_periodic_gait: method 'newton' (default; the recommended algorithm of\n"
      "biped.md §10: Newton on the half-period residual with the exact Jacobian) or\n"
      "'fixed_point' (the paper's scheme: start from (4.10) with ψ0 = 0, new l_y⁰ and ψ0 from\n"
      "the integrals (4.8), re-integrate, repeat); tolerance on ‖F‖∞ (Newton) or on the change\n"
      "of (l_y⁰, ψ0) (fixed point); max_iterations; the Newton start (default the paper's\n"
      "l_y⁰ = −(2/315) n1², ψ0 = 0); the Taylor integrator's options.")
      .def(py::init([](const std::string& method, double tolerance, int max_iterations,
                       const py::object& ly0_guess, const py::object& psi0_guess,
                       const py::object& taylor) {
             constexpr const char* where = "PeriodicOptions";
             wb::PeriodicOptions o;
             o.method = parse_method(method, where);
             o.tolerance = tolerance;
             o.max_iterations = max_iterations;
             o.ly0_guess = optional_guess(ly0_guess, where, "ly0_guess");
             o.psi0_guess = optional_guess(psi0_guess, where, "psi0_guess");
             o.taylor = taylor_or_default(taylor, where);
             validate_periodic(o, where);
             return o;
           }),
           py::kw_only(), py::arg("method") = "newton", py::arg("tolerance") = 1e-13,
           py::arg("max_iterations") = 50, py::arg("ly0_guess") = py::none(),
           py::arg("psi0_guess") = py::none(), py::arg("taylor") = py::none(),
           "Keywords: method, tolerance, max_iterations, ly0_guess (None: the paper's value),\n"
           "psi0_guess [rad] (None: 0), taylor (TaylorOptions; None: defaults).")
      .def_property_readonly("method",
                             [](const wb::PeriodicOptions& o) { return method_name(o.method); },
                             "'newton' or 'fixed_point'.")
      .def_readonly("tolerance", &wb::PeriodicOptions::tolerance,
                    "Convergence tolerance (on ‖F‖∞ for Newton, on the update for fixed point).")
      .def_readonly("max_iterations", &wb::PeriodicOptions::max_iterations, "Iterations allowed.")
      .def_property_readonly("ly0_guess",
                             [](const wb::PeriodicOptions& o) { return nan_to_none(o.ly0_guess); },
                             "Newton start for l_y⁰ (None: −(2/315) n1²).")
      .def_property_readonly(
          "psi0_guess", [](const wb::PeriodicOptions& o) { return nan_to_none(o.psi0_guess); },
          "Newton start for ψ0 [rad] (None: 0).")
      .def_readonly("taylor", &wb::PeriodicOptions::taylor, "TaylorOptions of the axis integrator.")
      .def("__repr__", [](const wb::PeriodicOptions& o) {
        return std::string("PeriodicOptions(method='") + method_name(o.method) +
               "', tolerance=" + repr_num(o.tolerance) +
               ", max_iterations=" + std::to_string(o.max_iterations) +
               ", ly0_guess=" + (std::isnan(o.ly0_guess) ? std::string("None") : repr_num(o.ly0_guess)) +
               ", psi0_guess=" + (std::isnan(o.psi0_guess) ? std::string("None") : repr_num(o.psi0_guess)) + ")";
      });

  py::class_<wb::PeriodicGait>(
      m, "PeriodicGait",
      "The natural periodic solution of (4.7) for the comfortable gait: θ(τ + 2) = θ(τ),\n"
      "ψ(τ + 2) = −ψ(τ), l_x⁰ = l_z = 0 and the natural mean momentum l_y⁰; delta_phi is the\n"
      "spin per step φ(2) − φ0 (φ(4) = φ0).")
      .def_readonly("params", &wb::PeriodicGait::params,
                    "n0, n1, K0 and the natural l_y⁰ (l_x⁰ = l_z = 0).")
      .def_property_readonly("ly0", &wb::PeriodicGait::ly0, "The natural mean momentum l_y⁰.")
      .def_readonly("theta0", &wb::PeriodicGait::theta0, "θ(0) = θ(2) [rad].")
      .def_readonly("psi0", &wb::PeriodicGait::psi0, "ψ(0) = −ψ(2) [rad].")
      .def_readonly("phi0", &wb::PeriodicGait::phi0, "φ(0) [rad].")
      .def_readonly("iterations", &wb::PeriodicGait::iterations,
                    "Newton updates or fixed-point sweeps.")
      .def_readonly("residual", &wb::PeriodicGait::residual,
                    "‖F‖∞ of the half-period residual at the solution.")
      .def_readonly("delta_phi", &wb::PeriodicGait::delta_phi, "Δφ = φ(2) − φ0.")
      .def_property_readonly("method",
                             [](const wb::PeriodicGait& g) { return method_name(g.method); },
                             "The method used: 'newton' or 'fixed_point'.")
      .def_readonly("taylor", &wb::PeriodicGait::taylor, "TaylorOptions used (and used by sample).")
      .def(
          "sample",
          [](const wb::PeriodicGait& g, py::handle taus) {
            const Eigen::VectorXd t = as_vector(taus, "PeriodicGait.sample", "taus");
            py::gil_scoped_release release;
            return wb::sample(g, t);
          },
          py::arg("taus"),
          "θ, ψ, φ of the periodic solution at taus (>= 0, non-decreasing): a ReducedTrajectory.")
      .def("__repr__", [](const wb::PeriodicGait& g) {
        return "PeriodicGait(n0=" + repr_num(g.params.n0) + ", n1=" + repr_num(g.params.n1) +
               ", K0=" + repr_num(g.params.K0) + ", theta0=" + repr_num(g.theta0) +
               ", ly0=" + repr_num(g.params.ly0) + ", psi0=" + repr_num(g.psi0) +
               ", delta_phi=" + repr_num(g.delta_phi) + ", method='" + method_name(g.method) +
               "', iterations=" + std::to_string(g.iterations) + ", residual=" + repr_num(g.residual) + ")";
      });

  m.def(
      "find_periodic_gait",
      [](double n0, double n1, double K0, double theta0, const py::object& options,
         const py::object& method) {
        constexpr const char* where = "find_periodic_gait";
        wb::PeriodicOptions o;
        if (!options.is_none())
          o = cast_arg<wb::PeriodicOptions>(options, where, "options", "a walker.biped.PeriodicOptions or None");
        if (!method.is_none())
          o.method = parse_method(cast_arg<std::string>(method, where, "method", "'newton', 'fixed_point' or None"), where);
        py::gil_scoped_release release;
        return wb::find_periodic_gait(n0, n1, K0, theta0, o);
      },
      py::arg("n0"), py::arg("n1"), py::arg("K0"), py::arg("theta0") = 0.0,
      py::arg("options") = py::none(), py::kw_only(), py::arg("method") = py::none(),
      "The natural periodic solution for (n0, n1, K0, θ0 = theta0 [rad]) (biped.md §10): unknowns\n"
      "(l_y⁰, ψ0), conditions θ(2) = θ0, ψ(2) = −ψ0. method ('newton' or 'fixed_point')\n"
      "overrides options.method. n0 = 0 gives the limit n0 → 0 ((4.8) with ψ = ψ1, ψ0 = 0).\n"
      "Raises InvalidArgumentError for bad input, SolverError if the iteration does not\n"
      "converge (the message gives the residual and the iteration count), NumericalError if\n"
      "the Euler angles become singular. Releases the GIL.");
  m.def(
      "sample",
      [](const wb::PeriodicGait& g, py::handle taus) {
        const Eigen::VectorXd t = as_vector(taus, "sample", "taus");
        py::gil_scoped_release release;
        return wb::sample(g, t);
      },
      py::arg("gait"), py::arg("taus"),
      "θ, ψ, φ of the periodic solution gait (a PeriodicGait) at taus (>= 0, non-decreasing): a\n"
      "ReducedTrajectory.");
  m.def(
      "monodromy_matrix",
      [](const wb::ReducedParams& p, const py::object& taylor) {
        const wb::TaylorOptions o = taylor_or_default(taylor, "monodromy_matrix");
        py::gil_scoped_release release;
        return wb::monodromy_matrix(p, o);
      },
      py::arg("params"), py::kw_only(), py::arg("taylor") = py::none(),
      "The monodromy matrix Φ(4) = (S Φ(2))², S = diag(1, −1, 1), of the axis form; requires\n"
      "l_x⁰ = l_z = 0. At the natural l_y⁰ it is the identity (every start is 4-periodic).\n"
      "params: ReducedParams; taylor: TaylorOptions of the axis integrator (None: defaults).");
  m.def(
      "floquet_multipliers",
      [](py::handle monodromy) {
        const Eigen::Matrix3d M = as_matrix(monodromy, "floquet_multipliers", "monodromy", 3, 3);
        return wb::floquet_multipliers(M);
      },
      py::arg("monodromy"),
      "The Floquet multipliers: eigenvalues of the 3x3 monodromy matrix (a rotation: 1, e^±iα).");

  // ---------------------------------------------------------------- approximations (§11)
  m.def(
      "theta_first",
      [](py::handle tau, double n0, double theta0) {
        return map_tau(tau, "theta_first",
                       [=](double t) { return wb::theta_first(t, n0, theta0); });
      },
      py::arg("tau"), py::arg("n0"), py::arg("theta0") = 0.0,
      "First approximation (4.10) θ1 = n0 τ(τ−1)(τ−2)/6 + θ0 on [0, 2), continued by\n"
      "θ(τ) → θ(ξ), ξ = τ − 2 (period 2), theta0 = θ0 [rad]. Vectorised over tau (float or array).");
  m.def(
      "psi_first",
      [](py::handle tau, double n1, double psi0) {
        return map_tau(tau, "psi_first", [=](double t) { return wb::psi_first(t, n1, psi0); });
      },
      py::arg("tau"), py::arg("n1"), py::arg("psi0") = 0.0,
      "First approximation (4.10) ψ1 = n1 τ(τ−2)/2 + ψ0 (psi0 [rad]) on [0, 2), continued by ψ(τ) → −ψ(ξ).\n"
      "Vectorised over tau.");
  m.def("ly0_first", [](double n1) { return closed_form("ly0_first", {{"n1", n1}}, wb::ly0_first(n1)); },
        py::arg("n1"),
        "The paper's mean momentum l_y⁰ ≈ −(2/315) n1² (§11).");
  m.def("ly0_first_resummed",
        [](double n1) { return closed_form("ly0_first_resummed", {{"n1", n1}}, wb::ly0_first_resummed(n1)); },
        py::arg("n1"),
        "l_y⁰ ≈ −(2/315) n1² / (1 − n1²/15) (§11; requires n1² < 15).");
  m.def(
      "theta_second_correction",
      [](py::handle tau, double n0, double n1) {
        return map_tau(tau, "theta_second_correction",
                       [=](double t) { return wb::theta_second_correction(t, n0, n1); });
      },
      py::arg("tau"), py::arg("n0"), py::arg("n1"),
      "Second-order correction of (4.11): θ2 = −n0 n1² τ(τ−1)(τ−2) P4(τ)/5040,\n"
      "P4 = 45τ⁴ − 180τ³ + 168τ² + 24τ + 16 (θ0 = ψ0 = 0), continued with period 2.\n"
      "Vectorised over tau.");
  m.def(
      "psi_second_correction",
      [](py::handle tau, double n0, double n1) {
        return map_tau(tau, "psi_second_correction",
                       [=](double t) { return wb::psi_second_correction(t, n0, n1); });
      },
      py::arg("tau"), py::arg("n0"), py::arg("n1"),
      "Second-order correction of (4.11): ψ2 = n0² n1 τ³(τ−2)³(3τ−4)(3τ−2)/1728 (the printed\n"
      "1748 corrected to 1728 = 12³), continued by ψ(τ) → −ψ(ξ). Vectorised over tau.");
  m.def(
      "theta_second",
      [](py::handle tau, double n0, double n1) {
        return map_tau(tau, "theta_second",
                       [=](double t) { return wb::theta_second(t, n0, n1); });
      },
      py::arg("tau"), py::arg("n0"), py::arg("n1"),
      "Second approximation θ ≈ θ1 + θ2 of (4.10), (4.11) (θ0 = 0) for n0, n1. Vectorised over tau.");
  m.def(
      "psi_second",
      [](py::handle tau, double n0, double n1) {
        return map_tau(tau, "psi_second", [=](double t) { return wb::psi_second(t, n0, n1); });
      },
      py::arg("tau"), py::arg("n0"), py::arg("n1"),
      "Second approximation ψ ≈ ψ1 + ψ2 of (4.10), (4.11) (ψ0 = 0) for n0, n1. Vectorised over tau.");
  m.def(
      "phi_approx",
      [](py::handle tau, double n0, double n1, double K0, double phi0) {
        return map_tau(tau, "phi_approx",
                       [=](double t) { return wb::phi_approx(t, n0, n1, K0, phi0); });
      },
      py::arg("tau"), py::arg("n0"), py::arg("n1"), py::arg("K0"), py::arg("phi0") = 0.0,
      "The spin (4.12): φ − φ0 = (n1 n0/180) τ² {(K0 − 1) Φ1(τ) − K0 Φ2(τ)} on [0, 2],\n"
      "Φ1 = 2(3τ³ − 15τ² + 25τ − 15), Φ2 = 9τ³ − 45τ² + 70τ − 30, continued by (4.13)\n"
      "φ(τ) → φ(2) + φ0 − φ(τ − 2) on [2, 4) (period 4), phi0 = φ0 [rad]. Vectorised over tau.");
  m.def("delta_phi_approx",
        [](double n0, double n1, double K0) {
          return closed_form("delta_phi_approx", {{"n0", n0}, {"n1", n1}, {"K0", K0}}, wb::delta_phi_approx(n0, n1, K0));
        },
        py::arg("n0"), py::arg("n1"), py::arg("K0"),
        "The spin per step of (4.12): Δφ = φ(2) − φ0 ≈ (2/45) n0 n1 (1 − 2K0) [rad], for the\n"
        "dimensionless n0, n1 and K0 = A/C.");
}

}  // namespace

void bind_biped(py::module_& m) { bind_biped_reduced(m); }

}  // namespace walker::bindings
