// walker._core: the compiled half of the walker package; python/walker/ wraps it.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "walker compiled core (use the walker package, not this module directly)";
  m.attr("__version__") = WALKER_VERSION_STRING;
  walker::bindings::bind_errors(m);
  auto poly = m.def_submodule("poly", "Characteristic polynomials: roots and stability tests");
  walker::bindings::bind_poly(poly);
  auto ode = m.def_submodule("ode", "Time-domain integration on SUNDIALS CVODE");
  walker::bindings::bind_ode(ode);
  auto linalg = m.def_submodule("linalg", "Dense linear algebra: the quadratic eigenvalue problem");
  walker::bindings::bind_linalg(linalg);
  auto hexapod = m.def_submodule("hexapod", "Small motions of a walking machine (Gorinevsky & Shneider)");
  walker::bindings::bind_hexapod(hexapod);
  walker::bindings::bind_hexapod_simulate(hexapod);
  walker::bindings::bind_hexapod_physical(hexapod);
  auto biped = m.def_submodule("biped", "Biped walking: the balancer model (Beletsky)");
  walker::bindings::bind_biped(biped);
  walker::bindings::bind_biped_balancer(biped);
  auto locus = m.def_submodule("locus", "Root-locus sweeps over an affine parameter");
  walker::bindings::bind_locus(locus);
}
