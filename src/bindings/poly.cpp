// walker._core.poly: characteristic polynomials — roots, Hurwitz/Routh tests, stable gains.
//
// Coefficient order at this boundary: Python takes and returns coefficients HIGHEST DEGREE
// FIRST (numpy.roots / numpy.polyval convention); walker::poly stores them ascending. The
// conversion happens here and only here (as_poly / descending_array).
//
// Every function that takes a polynomial accepts either a walker.poly.Polynomial or a 1-D
// array-like of real coefficients (descending); as_poly() is the one converter. Arguments are
// converted with the GIL held, the computation runs with the GIL released.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/poly/batch.hpp"
#include "walker/poly/gain_intervals.hpp"
#include "walker/poly/hurwitz.hpp"
#include "walker/poly/polynomial.hpp"
#include "walker/poly/roots.hpp"

namespace py = pybind11;

namespace walker::bindings {
namespace {

using Poly = walker::poly::Polynomial<double>;
using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using CArray = RealArray;
/// What the complex-dtype message says at this boundary.
constexpr const char* kRealOnly =
    "complex coefficients are not supported (walker.poly works with real polynomials)";
using ZArray = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>;

// ------------------------------------------------------------------ conversion helpers

/// Descending 1-D array-like -> Polynomial, checked here so that the message names the
/// Python argument and counts coefficients in the caller's (descending) order.
Poly poly_from_descending(py::handle obj, const char* where, const char* name) {
  const CArray a = as_real_array(obj, 1, where, name, kRealOnly);
  const auto n = static_cast<Eigen::Index>(a.shape(0));
  if (n == 0)
    fail<InvalidArgument>(arg_context(where, name),
                          "is empty (a polynomial needs at least one coefficient)");
  if (n - 1 > walker::poly::kMaxDegree)
    fail<InvalidArgument>(arg_context(where, name), "degree ", n - 1,
                          " exceeds the maximum degree ", walker::poly::kMaxDegree);
  const double* d = a.data();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(d[i]))
      fail<InvalidArgument>(arg_context(where, name), "coefficient ", i,
                            " (highest degree first) is not finite (", d[i], ")");
  return Poly::from_descending(Eigen::Map<const Eigen::VectorXd>(d, n));
}

/// The one converter: a Polynomial as is, anything else as descending coefficients.
Poly as_poly(py::handle obj, const char* where, const char* name) {
  if (py::isinstance<Poly>(obj)) return obj.cast<Poly>();
  return poly_from_descending(obj, where, name);
}

/// Descending coefficients of p as a new numpy array.
py::array_t<double> descending_array(const Poly& p) {
  const Eigen::VectorXd& asc = p.coefficients();
  const auto n = static_cast<py::ssize_t>(asc.size());
  py::array_t<double> out(n);
  auto* d = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) d[i] = asc(n - 1 - i);
  return out;
}

std::string poly_repr(const Poly& p) {
  py::list c;
  const Eigen::VectorXd& asc = p.coefficients();
  for (Eigen::Index i = asc.size() - 1; i >= 0; --i) c.append(py::float_(asc(i)));
  return "Polynomial(" + std::string(py::repr(c)) + ")";
}

Poly constant(double x) { return Poly(Eigen::VectorXd::Constant(1, x)); }

/// Membership of k in a GainInterval, respecting open/closed ends.
bool interval_contains(const walker::poly::GainInterval& g, double k) {
  const bool above = g.lower_closed ? k >= g.lower : k > g.lower;
  const bool below = g.upper_closed ? k <= g.upper : k < g.upper;
  return above && below;
}

/// p(z) for a Python scalar (float -> float, complex -> complex) or elementwise over an
/// array-like (real dtype -> float64 array, complex dtype -> complex128 array, same shape).
py::object call_poly(const Poly& p, py::handle z) {
  if (PyFloat_Check(z.ptr()) || PyLong_Check(z.ptr())) return py::float_(p(z.cast<double>()));
  if (PyComplex_Check(z.ptr())) return py::cast(p(z.cast<std::complex<double>>()));
  const py::array raw = as_numeric_array(z, "Polynomial.__call__", "z");
  const char kind = raw.dtype().kind();
  std::vector<py::ssize_t> shape(raw.shape(), raw.shape() + raw.ndim());
  if (kind == 'c') {
    const ZArray a = ZArray::ensure(raw);
    ZArray out(shape);
    const auto n = a.size();
    const auto* in = a.data();
    auto* o = out.mutable_data();
    {
      py::gil_scoped_release release;
      for (py::ssize_t i = 0; i < n; ++i) o[i] = p(in[i]);
    }
    if (raw.ndim() == 0) return py::cast(o[0]);
    return std::move(out);
  }
  const CArray a = CArray::ensure(raw);
  CArray out(shape);
  const auto n = a.size();
  const auto* in = a.data();
  auto* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) o[i] = p(in[i]);
  }
  if (raw.ndim() == 0) return py::float_(o[0]);
  return std::move(out);
}

const char* const kPolyArg =
    "Every `p`, `p0`, `p1` below is a walker.poly.Polynomial or a 1-D array-like of real\n"
    "coefficients, HIGHEST DEGREE FIRST (numpy.roots convention).";

}  // namespace

void bind_poly(py::module_& m) {
  namespace wp = walker::poly;

  // ---------------------------------------------------------------- Polynomial
  py::class_<Poly>(m, "Polynomial",
                   "A real polynomial. Constructed from coefficients HIGHEST DEGREE FIRST\n"
                   "(numpy.polyval convention): Polynomial([1, -3, 2]) is z**2 - 3 z + 2.")
      .def(py::init([](py::object coeffs) {
             return poly_from_descending(coeffs, "Polynomial", "coeffs");
           }),
           py::arg("coeffs"),
           "Polynomial from coeffs: a non-empty 1-D array-like of finite real coefficients,\n"
           "highest degree first. Leading zeros are kept (see trimmed()).")
      .def_property_readonly("coeffs", &descending_array,
                             "Coefficients, highest degree first (a new float64 array).")
      .def_property_readonly("degree", [](const Poly& p) { return p.degree(); },
                             "Degree: len(coeffs) - 1 (leading zeros included; see trimmed()).")
      .def_property_readonly("leading", [](const Poly& p) { return p.leading(); },
                             "The leading coefficient coeffs[0].")
      .def("trimmed", [](const Poly& p) { return p.trimmed(); },
           "Copy with leading zero coefficients removed (the zero polynomial keeps one).")
      .def("is_zero", [](const Poly& p) { return p.is_zero(); },
           "True when every coefficient is zero.")
      .def("__call__", &call_poly, py::arg("z"),
           "p(z) by Horner's rule: float -> float, complex -> complex, or elementwise over an\n"
           "array-like (real -> float64 array, complex -> complex128 array, same shape).")
      .def(
          "evaluate",
          [](const Poly& p, py::handle z) -> py::tuple {
            if (PyFloat_Check(z.ptr()) || PyLong_Check(z.ptr())) {
              const auto e = p.evaluate(z.cast<double>());
              return py::make_tuple(e.value, e.error_bound);
            }
            if (!PyComplex_Check(z.ptr())) {  // numpy scalars of other widths, 0-d arrays
              py::array a = to_numpy_array(z);
              require(a.ndim() == 0, arg_context("Polynomial.evaluate", "z"),
                      "must be a scalar, got a ", a.ndim(), "-D array (use p(z) for arrays)");
              const char kind = a.dtype().kind();
              require(kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b' || kind == 'c',
                      arg_context("Polynomial.evaluate", "z"), "must be a real or complex number");
              if (kind != 'c') {
                const auto e = p.evaluate(a.attr("item")().cast<double>());
                return py::make_tuple(e.value, e.error_bound);
              }
              const auto e = p.evaluate(a.attr("item")().cast<std::complex<double>>());
              return py::make_tuple(e.value, e.error_bound);
            }
            const auto e = p.evaluate(z.cast<std::complex<double>>());
            return py::make_tuple(e.value, e.error_bound);
          },
          py::arg("z"),
          "(p(z), bound) for a real or complex scalar z: Horner's value and a running\n"
          "rounding-error bound with |p(z) - value| <= bound (p(z) exact at the given z).")
      .def("derivative", [](const Poly& p) { return p.derivative(); },
           "The derivative dp/dz as a Polynomial.")
      .def("__add__", [](const Poly& a, const Poly& b) { return a + b; }, py::is_operator())
      .def("__add__", [](const Poly& a, double b) { return a + constant(b); }, py::is_operator())
      .def("__radd__", [](const Poly& a, double b) { return constant(b) + a; }, py::is_operator())
      .def("__sub__", [](const Poly& a, const Poly& b) { return a - b; }, py::is_operator())
      .def("__sub__", [](const Poly& a, double b) { return a - constant(b); }, py::is_operator())
      .def("__rsub__", [](const Poly& a, double b) { return constant(b) - a; }, py::is_operator())
      .def("__mul__", [](const Poly& a, const Poly& b) { return a * b; }, py::is_operator())
      .def("__mul__", [](const Poly& a, double b) { return a * b; }, py::is_operator())
      .def("__rmul__", [](const Poly& a, double b) { return a * b; }, py::is_operator())
      .def("__neg__", [](const Poly& a) { return -a; }, py::is_operator())
      .def("__repr__", &poly_repr)
      .def(py::pickle([](const Poly& p) { return py::make_tuple(descending_array(p)); },
                      [](const py::tuple& t) {
                        require(t.size() == 1, "Polynomial.__setstate__: bad state");
                        return poly_from_descending(t[0], "Polynomial.__setstate__", "state");
                      }));

  // ---------------------------------------------------------------- roots
  m.def(
      "roots",
      [](py::object p, bool strip_leading_zeros, bool return_error) -> py::object {
        const Poly poly = as_poly(p, "roots", "p");
        wp::RootOptions opt;
        opt.strip_leading_zeros = strip_leading_zeros;
        wp::Roots<double> r;
        {
          py::gil_scoped_release release;
          r = wp::roots(poly, opt);
        }
        py::object values = py::cast(std::move(r.values));
        if (!return_error) return values;
        return py::make_tuple(values, py::cast(std::move(r.error_bound)));
      },
      py::arg("p"), py::kw_only(), py::arg("strip_leading_zeros") = false,
      py::arg("return_error") = false,
      "All complex roots of p, coefficients HIGHEST DEGREE FIRST (as numpy.roots).\n\n"
      "Order: real part descending, ties by |imag| ascending; a conjugate pair is adjacent,\n"
      "+imag first, and exactly conjugate. Exact trailing zero coefficients give exact zero\n"
      "roots. A zero leading coefficient is an error unless strip_leading_zeros=True (then the\n"
      "degree drops). With return_error=True returns (roots, error_bound): error_bound[i] is\n"
      "the radius of a disc around roots[i] that contains a root of p (Newton inclusion from\n"
      "a running error bound; 0 for exact zero roots, large or inf at multiple roots).\n"
      "Method: Aberth-Ehrlich simultaneous iteration (closed forms for degree <= 2).");

  m.def(
      "roots_batch",
      [](py::object descending_coeffs, int threads) {
        const CArray a = as_real_array(descending_coeffs, 2, "roots_batch",
                                         "descending_coeffs", kRealOnly);
        Eigen::Map<const RowMatrixXd> c(a.data(), a.shape(0), a.shape(1));
        py::gil_scoped_release release;
        return wp::roots_batch(c, threads);
      },
      py::arg("descending_coeffs"), py::kw_only(), py::arg("threads") = 0,
      "Roots of many polynomials of one degree d: descending_coeffs is (n, d+1), one\n"
      "polynomial per row, HIGHEST DEGREE FIRST, every leading coefficient nonzero. Returns an\n"
      "(n, d) complex array, row i = roots(descending_coeffs[i])\n"
      "(same order, bit-identical for any `threads`). threads=0: all hardware threads.\n"
      "Releases the GIL; safe to call from several Python threads.");

  m.def(
      "roots_sweep",
      [](py::object p0, py::object p1, py::object ks, int threads) {
        const Poly a = as_poly(p0, "roots_sweep", "p0");
        const Poly b = as_poly(p1, "roots_sweep", "p1");
        const CArray k = as_real_array(ks, 1, "roots_sweep", "ks");
        Eigen::Map<const Eigen::VectorXd> kv(k.data(), k.shape(0));
        py::gil_scoped_release release;
        return wp::roots_sweep(a, b, kv, threads);
      },
      py::arg("p0"), py::arg("p1"), py::arg("ks"), py::kw_only(), py::arg("threads") = 0,
      "Roots of p0 + k p1 for every k in the 1-D `ks`: a (len(ks), d) complex array, row j =\n"
      "roots(p0 + ks[j] * p1) in the documented order (no branch tracking), d = the larger\n"
      "degree of p0, p1 without leading zeros. Coefficients HIGHEST DEGREE FIRST. Raises\n"
      "InvalidArgumentError naming the entry of ks at which the leading coefficient of\n"
      "p0 + k p1 vanishes. threads=0: all hardware threads. Releases the GIL.");

  // ---------------------------------------------------------------- Hurwitz / Routh
  py::class_<wp::RouthCount>(m, "RouthCount",
                             "Root counts from the Routh array: left/right half plane, on the\n"
                             "imaginary axis; degenerate when the array had a zero pivot or a\n"
                             "row of zeros (then the auxiliary-polynomial rules were used).")
      .def_readonly("left", &wp::RouthCount::left, "Roots with negative real part (with multiplicity).")
      .def_readonly("imaginary", &wp::RouthCount::imaginary, "Roots on the imaginary axis (with multiplicity).")
      .def_readonly("right", &wp::RouthCount::right, "Roots with positive real part (with multiplicity).")
      .def_readonly("degenerate", &wp::RouthCount::degenerate,
                    "True when the Routh array had a zero pivot or a row of zeros.")
      .def("__repr__", [](const wp::RouthCount& c) {
        std::ostringstream os;
        os << "RouthCount(left=" << c.left << ", imaginary=" << c.imaginary
           << ", right=" << c.right << ", degenerate=" << (c.degenerate ? "True" : "False")
           << ")";
        return os.str();
      });

  m.def(
      "routh_array",
      [](py::object p) {
        const Poly poly = as_poly(p, "routh_array", "p");
        py::gil_scoped_release release;
        return Eigen::MatrixXd(wp::routh_array(poly));
      },
      py::arg("p"),
      "The textbook Routh array of p (coefficients HIGHEST DEGREE FIRST, leading coefficient\n"
      "made positive), for display: (degree + 1) rows, degree // 2 + 1 columns, row 0 =\n"
      "coeffs[0::2], row 1 = coeffs[1::2]; a row of zeros is replaced by the derivative of the\n"
      "auxiliary polynomial, a zero pivot by eps * max|row| (routh_count does not use it).");
  m.def(
      "routh_count",
      [](py::object p) {
        const Poly poly = as_poly(p, "routh_count", "p");
        py::gil_scoped_release release;
        return wp::routh_count(poly);
      },
      py::arg("p"),
      "RouthCount of p (coefficients HIGHEST DEGREE FIRST): how many roots lie left of, on,\n"
      "and right of the imaginary axis, with multiplicity, by the Routh criterion in its exact\n"
      "Sturm-chain form (zero pivots and rows of zeros handled without epsilon; double-double\n"
      "arithmetic when a sign is uncertain). Leading zeros are ignored.");
  m.def(
      "is_hurwitz",
      [](py::object p) {
        const Poly poly = as_poly(p, "is_hurwitz", "p");
        py::gil_scoped_release release;
        return wp::is_hurwitz(poly);
      },
      py::arg("p"),
      "True when every root of p (coefficients HIGHEST DEGREE FIRST) has negative real part.");
  m.def(
      "count_right_half_plane",
      [](py::object p) {
        const Poly poly = as_poly(p, "count_right_half_plane", "p");
        py::gil_scoped_release release;
        return wp::count_right_half_plane(poly);
      },
      py::arg("p"),
      "Number of roots of p (coefficients HIGHEST DEGREE FIRST) with positive real part.");
  m.def(
      "hurwitz_minors",
      [](py::object p) {
        const Poly poly = as_poly(p, "hurwitz_minors", "p");
        py::gil_scoped_release release;
        return Eigen::VectorXd(wp::hurwitz_minors(poly));
      },
      py::arg("p"),
      "The leading principal minors Delta_1..Delta_n of the Hurwitz matrix of p\n"
      "(coefficients HIGHEST DEGREE FIRST, leading coefficient > 0): all positive <=> Hurwitz.");
  m.def(
      "stability_degree",
      [](py::object p) {
        const Poly poly = as_poly(p, "stability_degree", "p");
        py::gil_scoped_release release;
        return wp::stability_degree(poly);
      },
      py::arg("p"),
      "The stability degree -max Re(root) of p (coefficients HIGHEST DEGREE FIRST), from\n"
      "roots(): positive iff p is Hurwitz.");

  // ---------------------------------------------------------------- stable gain intervals
  py::class_<wp::GainInterval>(m, "GainInterval",
                               "An interval of gains k on which p0 + k p1 is Hurwitz.")
      .def_readonly("lower", &wp::GainInterval::lower, "Lower end of the interval (gain units of k).")
      .def_readonly("upper", &wp::GainInterval::upper, "Upper end of the interval (gain units of k).")
      .def_readonly("lower_closed", &wp::GainInterval::lower_closed,
                    "True when `lower` itself is stable (kmin or a degree-drop point).")
      .def_readonly("upper_closed", &wp::GainInterval::upper_closed,
                    "True when `upper` itself is stable (kmax or a degree-drop point).")
      .def("contains", &interval_contains,
           py::arg("k"), "True when k lies in the interval (respecting open/closed ends).")
      .def("__repr__", [](const wp::GainInterval& g) {
        std::ostringstream os;
        os.precision(17);
        os << "GainInterval(" << (g.lower_closed ? "[" : "(") << g.lower << ", " << g.upper
           << (g.upper_closed ? "]" : ")") << ")";
        return os.str();
      });
  py::class_<wp::GainCrossing>(m, "GainCrossing",
                               "A gain where a root crosses the imaginary axis: kind 0 = a real\n"
                               "root through 0, 1 = a pair through +-i*omega, 2 = the leading\n"
                               "coefficient of p0 + k p1 vanishes (a root through infinity).")
      .def_readonly("k", &wp::GainCrossing::k, "The crossing gain k.")
      .def_readonly("omega", &wp::GainCrossing::omega,
                    "Crossing frequency: 0 for kind 0, omega > 0 for kind 1 (the roots +-i*omega), inf for kind 2.")
      .def_property_readonly("kind", [](const wp::GainCrossing& c) { return static_cast<int>(c.kind); },
                             "0: a real root through 0, 1: a pair through +-i*omega, 2: through infinity.")
      .def("__repr__", [](const wp::GainCrossing& c) {
        std::ostringstream os;
        os.precision(17);
        os << "GainCrossing(k=" << c.k << ", omega=" << c.omega
           << ", kind=" << static_cast<int>(c.kind) << ")";
        return os.str();
      });
  py::class_<wp::StableGainSet>(m, "StableGainSet",
                                "The gains k in [kmin, kmax] for which p0 + k p1 is Hurwitz.")
      .def_readonly("intervals", &wp::StableGainSet::intervals,
                    "Disjoint GainInterval objects, increasing.")
      .def_readonly("crossings", &wp::StableGainSet::crossings,
                    "GainCrossing objects in [kmin, kmax], increasing in k.")
      .def("contains", [](const wp::StableGainSet& s, double k) {
        for (const auto& g : s.intervals) if (interval_contains(g, k)) return true;
        return false;
      }, py::arg("k"), "True when k lies in one of the intervals.")
      .def("__repr__", [](const wp::StableGainSet& s) {
        std::ostringstream os;
        os.precision(17);
        os << "StableGainSet([";
        for (std::size_t i = 0; i < s.intervals.size(); ++i) {
          const auto& g = s.intervals[i];
          os << (i ? ", " : "") << (g.lower_closed ? "[" : "(") << g.lower << ", " << g.upper
             << (g.upper_closed ? "]" : ")");
        }
        os << "], " << s.crossings.size() << " crossings)";
        return os.str();
      });

  m.def(
      "stable_gain_intervals",
      [](py::object p0, py::object p1, double kmin, double kmax) {
        const Poly a = as_poly(p0, "stable_gain_intervals", "p0");
        const Poly b = as_poly(p1, "stable_gain_intervals", "p1");
        py::gil_scoped_release release;
        return wp::stable_gain_intervals(a, b, kmin, kmax);
      },
      py::arg("p0"), py::arg("p1"), py::arg("kmin"), py::arg("kmax"),
      "The gains k in [kmin, kmax] for which p0 + k p1 is Hurwitz (coefficients HIGHEST\n"
      "DEGREE FIRST), found from the crossing gains rather than by sampling: a real root\n"
      "through 0, a pair through +-i*omega (positive roots of Im(p0(iw) conj p1(iw))), or the\n"
      "leading coefficient vanishing; one Hurwitz test between consecutive crossings. Ends at\n"
      "a crossing are open, kmin/kmax and degree-drop points are closed when stable.\n"
      "Releases the GIL.");

  m.attr("__doc__") = py::str(std::string(py::str(m.attr("__doc__"))) + "\n\n" + kPolyArg);
}

}  // namespace walker::bindings
