// The numpy → Eigen converters every binding uses (declared in bindings.hpp). Shape and dtype
// are checked here, with the GIL held, so that a message names the Python argument; values
// (finiteness, sizes relative to each other) are validated by the C++ library.
#include <pybind11/gil_safe_call_once.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "walker/error.hpp"

namespace py = pybind11;

namespace walker::bindings {
namespace {

bool is_real_kind(char kind) {
  return kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b' || kind == 'O';
}

}  // namespace

py::array to_numpy_array(py::handle obj) {
  if (py::isinstance<py::array>(obj)) return py::reinterpret_borrow<py::array>(obj);
  // numpy.asarray looked up once: importing per call costs microseconds, more than a quartic.
  PYBIND11_CONSTINIT static py::gil_safe_call_once_and_store<py::object> asarray;
  const py::object& f =
      asarray.call_once_and_store_result([] { return py::module_::import("numpy").attr("asarray"); })
          .get_stored();
  return f(obj);
}

py::array as_numeric_array(py::handle obj, const char* where, const char* name) {
  py::array raw;
  try {
    raw = to_numpy_array(obj);
  } catch (py::error_already_set& e) {
    // e.g. a ragged list: numpy's own ValueError becomes walker's InvalidArgumentError.
    const std::string msg = e.what();
    fail<InvalidArgument>(arg_context(where, name), "cannot be converted to an array of numbers (",
                          msg, ")");
  }
  const char kind = raw.dtype().kind();
  if (!(kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b' || kind == 'c'))
    fail<InvalidArgument>(arg_context(where, name), "must be numeric, got dtype '",
                          std::string(py::str(raw.dtype())), "'");
  return raw;
}

RealArray as_real_array(py::handle obj, int ndim, const char* where, const char* name,
                        const char* complex_message) {
  // (messages are built only on failure: this runs on every call from Python)
  if (obj.is_none())
    fail<InvalidArgument>(arg_context(where, name), "is None (expected a ", ndim,
                          "-D array of real numbers)");
  py::array raw;
  try {
    raw = to_numpy_array(obj);
  } catch (py::error_already_set& e) {
    const std::string msg = e.what();
    fail<InvalidArgument>(arg_context(where, name),
                          "cannot be converted to an array of real numbers (", msg, ")");
  }
  const char kind = raw.dtype().kind();
  if (kind == 'c')
    fail<InvalidArgument>(arg_context(where, name), complex_message);
  if (!is_real_kind(kind))
    fail<InvalidArgument>(arg_context(where, name), "must be an array of real numbers, got dtype '",
                          std::string(py::str(raw.dtype())), "'");
  if (raw.ndim() != ndim)
    fail<DimensionError>(arg_context(where, name), "must be a ", ndim, "-D array, got ",
                         raw.ndim(), "-D");
  RealArray out;
  try {
    out = RealArray(raw);  // converting constructor: raises (keeps numpy's error) on failure
  } catch (py::error_already_set& e) {
    const std::string msg = e.what();
    fail<InvalidArgument>(arg_context(where, name), "cannot be converted to float64 (", msg, ")");
  }
  return out;
}

Eigen::MatrixXd as_matrix(py::handle obj, const char* where, const char* name, Eigen::Index rows,
                          Eigen::Index cols) {
  const RealArray a = as_real_array(obj, 2, where, name);
  const auto r = static_cast<Eigen::Index>(a.shape(0));
  const auto c = static_cast<Eigen::Index>(a.shape(1));
  if ((rows >= 0 && r != rows) || (cols >= 0 && c != cols)) {
    std::ostringstream want;
    want << "(" << (rows >= 0 ? std::to_string(rows) : std::string("n")) << ", "
         << (cols >= 0 ? std::to_string(cols) : std::string("m")) << ")";
    fail<DimensionError>(arg_context(where, name), "must have shape ", want.str(), ", got (", r,
                         ", ", c, ")");
  }
  using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMatrixXd>(a.data(), r, c);
}

std::string type_name(py::handle obj) {
  if (py::isinstance<py::array>(obj)) {
    const auto a = py::reinterpret_borrow<py::array>(obj);
    return std::to_string(a.ndim()) + "-d numpy array of " + py::str(a.dtype()).cast<std::string>();
  }
  return py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>();
}

py::sequence as_sequence(py::handle obj, const char* where, const char* name, const char* of) {
  bool ok = py::isinstance<py::sequence>(obj) && !py::isinstance<py::str>(obj) && !py::isinstance<py::bytes>(obj);
  if (ok && PySequence_Size(obj.ptr()) < 0) {  // e.g. a 0-d numpy array: no len()
    PyErr_Clear();
    ok = false;
  }
  require(ok, arg_context(where, name), "must be a sequence of ", of, ", got ", type_name(obj));
  return py::reinterpret_borrow<py::sequence>(obj);
}

Eigen::VectorXd as_vector(py::handle obj, const char* where, const char* name, Eigen::Index size) {
  const RealArray a = as_real_array(obj, 1, where, name);
  const auto n = static_cast<Eigen::Index>(a.shape(0));
  if (size >= 0 && n != size)
    fail<DimensionError>(arg_context(where, name), "must have length ", size, ", got ", n);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), n);
}

Eigen::VectorXcd as_complex_vector(py::handle obj, const char* where, const char* name) {
  const py::array raw = as_numeric_array(obj, where, name);
  if (raw.ndim() != 1)
    fail<DimensionError>(arg_context(where, name), "must be a 1-D array, got ", raw.ndim(), "-D");
  using ZArray = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>;
  const ZArray a = ZArray::ensure(raw);
  if (!a) throw py::error_already_set();
  return Eigen::Map<const Eigen::VectorXcd>(a.data(), static_cast<Eigen::Index>(a.shape(0)));
}

std::string repr_num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string repr_num(std::complex<double> z) {
  const std::string re = repr_num(z.real());
  std::string im = repr_num(z.imag());
  if (!(z.imag() < 0) && im[0] != '-' && im != "nan") im = "+" + im;
  if (im == "nan") im = "+nan";
  return "(" + re + im + "j)";
}

std::string repr_shape(Eigen::Index rows, Eigen::Index cols, bool is_vector) {
  if (is_vector) return "(" + std::to_string(rows * cols) + ",)";
  return "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")";
}

std::string repr_array(const std::vector<double>& v, int lead) {
  return repr_array(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())),
                    lead);
}

}  // namespace walker::bindings
