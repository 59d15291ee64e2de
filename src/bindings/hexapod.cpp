// walker._core.hexapod: the isotropic-leg model of hexapod.md §5 (the analysis core of the
// small-motion model lands in its own issue).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "walker/hexapod/isotropic_quartic.hpp"

namespace py = pybind11;

namespace walker::bindings {

void bind_hexapod(py::module_& m) {
  using walker::hexapod::IsotropicLeg;
  py::class_<IsotropicLeg>(m, "IsotropicLeg",
                           "Isotropic-leg parameters (3.1), SI units: A_i = mE, A_i^0 = m0 E, "
                           "C_i = cE, B_i = beta E, B_i^0 = beta0 E, G_i = gamma E.")
      .def(py::init([](double mass, double m0, double c, double beta, double beta0,
                       double gamma) {
             IsotropicLeg leg{mass, m0, c, beta, beta0, gamma};
             leg.validate("IsotropicLeg");
             return leg;
           }),
           py::kw_only(), py::arg("m"), py::arg("m0"), py::arg("c"), py::arg("beta"),
           py::arg("beta0"), py::arg("gamma"))
      .def_readonly("m", &IsotropicLeg::m)
      .def_readonly("m0", &IsotropicLeg::m0)
      .def_readonly("c", &IsotropicLeg::c)
      .def_readonly("beta", &IsotropicLeg::beta)
      .def_readonly("beta0", &IsotropicLeg::beta0)
      .def_readonly("gamma", &IsotropicLeg::gamma)
      .def("__repr__", [](const IsotropicLeg& l) {
        std::ostringstream os;
        os << "IsotropicLeg(m=" << l.m << ", m0=" << l.m0 << ", c=" << l.c << ", beta=" << l.beta
           << ", beta0=" << l.beta0 << ", gamma=" << l.gamma << ")";
        return os.str();
      });

  m.def("isotropic_quartic", &walker::hexapod::isotropic_quartic, py::arg("leg"), py::arg("Mn"),
        py::arg("k"), "The quartic S_n(z; k) of (3.6) (corrected a2 = ... + beta*beta0).");
  m.def(
      "isotropic_quartic_affine",
      [](const IsotropicLeg& leg, double Mn) {
        auto parts = walker::hexapod::isotropic_quartic_affine(leg, Mn);
        return py::make_tuple(parts.p0, parts.p1);
      },
      py::arg("leg"), py::arg("Mn"), "(p0, p1) with S_n(z; k) = p0(z) + k p1(z), p1 = c Mn z^2.");
  m.def("redistribution_quadratic", &walker::hexapod::redistribution_quadratic, py::arg("leg"),
        py::arg("k"), "(m+m0) z^2 + (beta+beta0) z + (1+k) c + gamma (hexapod.md §5.1).");
  m.def("rigid_leg_quadratic", &walker::hexapod::rigid_leg_quadratic, py::arg("leg"),
        py::arg("Mn"), py::arg("k"), "Rigid-leg limit (3.5): [(1+k)Mn + m0] z^2 + beta0 z + gamma.");
  m.def("stability_degree_asymptote", &walker::hexapod::stability_degree_asymptote,
        py::arg("leg"), py::arg("Mn"), py::arg("k"),
        "Leading term of (3.7): (c beta0 + gamma beta) / (2 k c Mn).");

  using walker::hexapod::Section4Estimates;
  py::class_<Section4Estimates>(m, "Section4Estimates",
                                "The paper's section-4 closed-form estimates (hexapod.md §5.5).")
      .def_readonly("fast_hz", &Section4Estimates::fast_hz)
      .def_readonly("slow_hz", &Section4Estimates::slow_hz)
      .def_readonly("xi_paper", &Section4Estimates::xi_paper)
      .def_readonly("zeta_rigid", &Section4Estimates::zeta_rigid);
  m.def("section4_estimates", &walker::hexapod::section4_estimates, py::arg("leg"), py::arg("M"),
        py::arg("k"),
        "fast (kc/m0)^(1/2)/2pi, slow [gamma/(m0+kM)]^(1/2)/2pi, xi = beta0[gamma(m0+kM)]^(-1/2)"
        " and the (3.5) damping ratio.");
}

}  // namespace walker::bindings
