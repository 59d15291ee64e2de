// Declarations of the per-domain binding functions of walker._core.
#pragma once

#include <pybind11/pybind11.h>

namespace walker::bindings {
void bind_errors(pybind11::module_& m);
void bind_poly(pybind11::module_& m);
void bind_ode(pybind11::module_& m);
void bind_hexapod(pybind11::module_& m);
}  // namespace walker::bindings
