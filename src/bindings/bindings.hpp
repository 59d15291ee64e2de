// Declarations of the per-domain binding functions of walker._core, and the numpy → Eigen
// converters every binding shares (defined in arrays.cpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <walker/error.hpp>

#include <complex>
#include <string>
#include <vector>

namespace walker::ode {
enum class Method;
}

namespace walker::linalg {
struct QepOptions;
struct QepResult;
}

namespace walker::bindings {
void bind_errors(pybind11::module_& m);
void bind_poly(pybind11::module_& m);
void bind_ode(pybind11::module_& m);
void bind_linalg(pybind11::module_& m);
void bind_hexapod(pybind11::module_& m);
void bind_hexapod_simulate(pybind11::module_& m);  // after bind_hexapod
void bind_hexapod_physical(pybind11::module_& m);  // after bind_hexapod
void bind_biped(pybind11::module_& m);
void bind_biped_balancer(pybind11::module_& m);  // after bind_biped
void bind_locus(pybind11::module_& m);  // after bind_hexapod (takes SmallMotionModel)

/// C-contiguous float64 array (what as_real_array returns).
using RealArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// numpy.asarray(obj) (numpy.asarray looked up once; arrays pass through untouched).
pybind11::array to_numpy_array(pybind11::handle obj);

/// numpy.asarray(obj) of a numeric dtype (bool, integer, real or complex; any rank), or
/// InvalidArgument naming `where` and `name`.
pybind11::array as_numeric_array(pybind11::handle obj, const char* where, const char* name);

/// numpy.asarray(obj) as a C-contiguous float64 array of rank `ndim`, or InvalidArgument /
/// DimensionError whose message starts with arg_context(where, name): None, complex (the
/// message then ends with `complex_message`) or non-numeric dtypes and ragged sequences are
/// rejected.
RealArray as_real_array(
    pybind11::handle obj, int ndim, const char* where, const char* name,
    const char* complex_message = "complex entries are not supported (a real array is expected)");

/// numpy.asarray(obj) as a real 2-D matrix (copied, column-major), or InvalidArgument /
/// DimensionError whose message starts with arg_context(where, name): complex or non-numeric
/// dtypes and ragged sequences are rejected, the rank must be 2, and the shape must be
/// (rows, cols) when those are >= 0. Values are NOT checked for finiteness: the C++ analysis
/// validates them (and names the leg/matrix in its message).
Eigen::MatrixXd as_matrix(pybind11::handle obj, const char* where, const char* name,
                          Eigen::Index rows = -1, Eigen::Index cols = -1);

/// numpy.asarray(obj) as a real 1-D vector (copied), same rules as as_matrix; the length must
/// be `size` when size >= 0.
Eigen::VectorXd as_vector(pybind11::handle obj, const char* where, const char* name,
                          Eigen::Index size = -1);

/// as_vector with length 3, as a fixed-size 3-vector (positions, axes, angular momenta).
inline Eigen::Vector3d as_vector3(pybind11::handle obj, const char* where, const char* name) {
  return as_vector(obj, where, name, 3);
}

/// The Python type name of obj (for messages: "got str").
std::string type_name(pybind11::handle obj);

/// obj converted to T; a value pybind11 cannot convert raises walker::InvalidArgument naming
/// `where`, the argument and the expected type (instead of pybind11's bare "Unable to cast").
template <class T>
T cast_arg(pybind11::handle obj, const char* where, const char* name, const char* expected) {
  try {
    return obj.cast<T>();
  } catch (const pybind11::cast_error&) {
    walker::fail<walker::InvalidArgument>(walker::arg_context(where, name), "must be ", expected, ", got ",
                                          type_name(obj));
  }
}

/// obj as a Python sequence with a length (list, tuple, 1-D array): a str, a 0-d array or a
/// non-sequence raises walker::InvalidArgument naming the argument.
pybind11::sequence as_sequence(pybind11::handle obj, const char* where, const char* name, const char* of);

/// numpy.asarray(obj) as a complex 1-D vector (real input is promoted).
Eigen::VectorXcd as_complex_vector(pybind11::handle obj, const char* where, const char* name);

/// QepOptions from the Python keywords; `method` is "auto", "companion" or "qz"
/// (InvalidArgument naming `where` and 'method' otherwise).
walker::linalg::QepOptions qep_options(const char* where, bool eigenvectors,
                                       bool left_eigenvectors, const std::string& method,
                                       bool scale = true, bool balance = true,
                                       bool condition_numbers = false);

/// walker::ode::Method from "bdf" / "adams" (InvalidArgument naming `where` and 'method').
walker::ode::Method ode_method(const std::string& s, const char* where);

/// The path a QepResult took: "companion" or "qz".
const char* qep_method_name(const walker::linalg::QepResult& r);

// ---------------------------------------------------------------- __repr__ helpers
// The result classes' reprs show what they hold: scalars by value (6 significant digits, as
// Python's f"{x:.6g}"), arrays by shape and, for short vectors, a few leading values.

/// x as "%.6g" ("nan", "inf", "-inf" for the non-finite values, as Python prints them).
std::string repr_num(double x);
/// z as Python prints a complex with 6 significant digits: "(-0.5+1.2j)".
std::string repr_num(std::complex<double> z);
/// "True" / "False".
inline const char* repr_bool(bool b) { return b ? "True" : "False"; }
/// A numpy-style shape: "(r, c)" for a matrix, "(n,)" for a vector.
std::string repr_shape(Eigen::Index rows, Eigen::Index cols, bool is_vector);

/// An Eigen array as "array(shape)" and, for a vector with at most `lead` entries, its values
/// ("[1, 2, 3]"); longer vectors show their first `lead` values then "...".
template <class Derived>
std::string repr_array(const Eigen::DenseBase<Derived>& a, int lead = 3) {
  const bool vec = Derived::ColsAtCompileTime == 1 || Derived::RowsAtCompileTime == 1;
  std::string out = "array(" + repr_shape(a.rows(), a.cols(), vec);
  if (vec && a.size() > 0) {
    out += ", [";
    const Eigen::Index n = a.size() < lead ? a.size() : lead;
    for (Eigen::Index i = 0; i < n; ++i) out += (i ? ", " : "") + repr_num(a.derived().coeff(i));
    if (a.size() > n) out += ", ...";
    out += "]";
  }
  return out + ")";
}
/// A std::vector<double> as a vector (repr_array's rules).
std::string repr_array(const std::vector<double>& v, int lead = 3);
}  // namespace walker::bindings
