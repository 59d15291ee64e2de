// Translation of the walker::Error hierarchy into Python exceptions:
//   walker.Error(Exception)
//   walker.InvalidArgumentError(walker.Error, ValueError)   <- walker::InvalidArgument
//   walker.DimensionError(walker.InvalidArgumentError)       <- walker::DimensionError
//   walker.NumericalError(walker.Error, RuntimeError)        <- walker::NumericalError
//   walker.SolverError(walker.NumericalError)                <- walker::SolverError (+ .flag, .flag_name)
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "walker/error.hpp"

namespace py = pybind11;

namespace walker::bindings {
namespace {

// Exception type objects live as long as the interpreter: the module owns a reference
// (module attribute), these handles only point at them for the translator.
struct ErrorTypes {
  py::handle base, invalid, dimension, numerical, solver;
};

ErrorTypes& types() {
  static ErrorTypes t;
  return t;
}

py::handle make_type(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("walker.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (t == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(t));  // steals the new reference
  return py::handle(t);
}

}  // namespace

void bind_errors(py::module_& m) {
  auto& t = types();
  t.base = make_type(m, "Error", py::make_tuple(py::handle(PyExc_Exception)),
                     "Base class of every exception walker raises.");
  t.invalid = make_type(m, "InvalidArgumentError",
                        py::make_tuple(t.base, py::handle(PyExc_ValueError)),
                        "An argument is unusable (wrong size, NaN/Inf, not SPD, out of range).");
  t.dimension = make_type(m, "DimensionError", py::make_tuple(t.invalid),
                          "An argument has the wrong dimensions.");
  t.numerical = make_type(m, "NumericalError",
                          py::make_tuple(t.base, py::handle(PyExc_RuntimeError)),
                          "A computation on valid input could not deliver a trustworthy result.");
  t.solver = make_type(m, "SolverError", py::make_tuple(t.numerical),
                       "An external solver (SUNDIALS CVODE) failed; see .flag and .flag_name.");

  // NOLINTNEXTLINE(performance-unnecessary-value-param): pybind11's ExceptionTranslator is the function pointer type void (*)(std::exception_ptr)
  py::register_exception_translator([](std::exception_ptr p) {
    auto& ty = types();
    try {
      if (p) std::rethrow_exception(p);
    } catch (const walker::SolverError& e) {
      py::object exc = py::reinterpret_steal<py::object>(
          PyObject_CallFunction(ty.solver.ptr(), "s", e.what()));
      if (!exc) throw py::error_already_set();
      exc.attr("flag") = e.flag();
      exc.attr("flag_name") = e.flag_name();
      PyErr_SetObject(ty.solver.ptr(), exc.ptr());
    } catch (const walker::NumericalError& e) {
      PyErr_SetString(ty.numerical.ptr(), e.what());
    } catch (const walker::DimensionError& e) {
      PyErr_SetString(ty.dimension.ptr(), e.what());
    } catch (const walker::InvalidArgument& e) {
      PyErr_SetString(ty.invalid.ptr(), e.what());
    } catch (const walker::Error& e) {
      PyErr_SetString(ty.base.ptr(), e.what());
    }
  });
}

}  // namespace walker::bindings
