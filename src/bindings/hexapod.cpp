// walker._core.hexapod: small motions of a walking machine (hexapod.md): the isotropic-leg
// quartic and estimates (§5), the generic small-motion model (1.6) and its roots (§3), the
// stiff-leg fast/slow reduced problems and the Metelitsyn conditions (§4), the isotropic-leg
// model (§5) and the frequency responses (§5.6).
//
// Conversions (matrices, vectors; shapes checked so that the message names the Python argument)
// happen with the GIL held; values are validated by the C++ constructors/functions (messages
// name the leg and the matrix); every analysis runs with the GIL released. Models are immutable
// after construction, so concurrent calls from several Python threads are safe.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <complex>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/hexapod/characteristic_roots.hpp"
#include "walker/hexapod/fast_slow.hpp"
#include "walker/hexapod/frequency_response.hpp"
#include "walker/hexapod/isotropic_model.hpp"
#include "walker/hexapod/isotropic_quartic.hpp"
#include "walker/hexapod/metelitsyn.hpp"
#include "walker/hexapod/small_motion_model.hpp"
#include "walker/linalg/quadratic_eigen.hpp"

namespace py = pybind11;

namespace walker::bindings {
namespace {

namespace wh = walker::hexapod;

wh::Form parse_form(const std::string& form, const char* where) {
  if (form == "symmetric") return wh::Form::Symmetric;
  if (form == "paper") return wh::Form::Paper;
  fail<InvalidArgument>(arg_context(where, "form"), "must be 'symmetric' or 'paper', got '", form,
                        "'");
}

/// A list of walker.hexapod.Leg (any sequence), the message naming the offending item.
std::vector<wh::Leg> as_legs(py::handle obj, const char* where) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
    fail<InvalidArgument>(arg_context(where, "legs"), "must be a sequence of walker.hexapod.Leg");
  const auto seq = py::reinterpret_borrow<py::sequence>(obj);
  std::vector<wh::Leg> legs;
  legs.reserve(seq.size());
  for (std::size_t i = 0; i < seq.size(); ++i) {
    py::object item = seq[i];
    if (!py::isinstance<wh::Leg>(item))
      fail<InvalidArgument>(arg_context(where, "legs"), "item ", i,
                            " is not a walker.hexapod.Leg (got ",
                            std::string(py::str(py::type::of(item).attr("__name__"))), ")");
    legs.push_back(item.cast<wh::Leg>());
  }
  return legs;
}

/// (N, 3) foot positions as a vector of 3-vectors.
std::vector<Eigen::Vector3d> as_feet(py::handle obj, const char* where) {
  const Eigen::MatrixXd f = as_matrix(obj, where, "feet", -1, 3);
  std::vector<Eigen::Vector3d> feet(static_cast<std::size_t>(f.rows()));
  for (Eigen::Index i = 0; i < f.rows(); ++i) feet[static_cast<std::size_t>(i)] = f.row(i).transpose();
  return feet;
}

/// A list of H matrices (each rows x cols) as one (len, rows, cols) complex array.
py::array_t<std::complex<double>> stack(const std::vector<Eigen::MatrixXcd>& H, Eigen::Index rows,
                                        Eigen::Index cols) {
  const auto n = static_cast<py::ssize_t>(H.size());
  py::array_t<std::complex<double>> out({n, static_cast<py::ssize_t>(rows),
                                         static_cast<py::ssize_t>(cols)});
  auto o = out.mutable_unchecked<3>();
  for (py::ssize_t w = 0; w < n; ++w)
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) o(w, i, j) = H[static_cast<std::size_t>(w)](i, j);
  return out;
}

py::tuple system_tuple(const wh::SecondOrderSystem& s) { return py::make_tuple(s.M, s.D, s.K); }

// Reprs use the shared helpers of bindings.hpp (repr_num: 6 significant digits; repr_array:
// shape and a few leading values), so every result class prints the same way.

void bind_isotropic_quartic(py::module_& m) {
  using walker::hexapod::IsotropicLeg;
  py::class_<IsotropicLeg>(m, "IsotropicLeg",
                           "Isotropic-leg parameters (3.1), SI units: A_i = mE, A_i^0 = m0 E, "
                           "C_i = cE, B_i = beta E, B_i^0 = beta0 E, G_i = gamma E.\n\n"
                           "Keywords: m, m0 [kg] (leg mass, rotor inertia at the foot), c [N/m]\n"
                           "(sensor stiffness), beta [N s/m] (sensor damping), beta0 [N s/m] (motor\n"
                           "damping), gamma [N/m] (servo stiffness); m >= 0, the others > 0 and all\n"
                           "finite, else InvalidArgumentError naming the parameter.")
      .def(py::init([](double mass, double m0, double c, double beta, double beta0,
                       double gamma) {
             IsotropicLeg leg{mass, m0, c, beta, beta0, gamma};
             leg.validate("IsotropicLeg");
             return leg;
           }),
           py::kw_only(), py::arg("m"), py::arg("m0"), py::arg("c"), py::arg("beta"),
           py::arg("beta0"), py::arg("gamma"))
      .def_readonly("m", &IsotropicLeg::m, "Leg mass m [kg] (A_i = m E).")
      .def_readonly("m0", &IsotropicLeg::m0, "Rotor inertia reduced to the foot m0 [kg] (A_i^0 = m0 E).")
      .def_readonly("c", &IsotropicLeg::c, "Sensor stiffness c [N/m] (C_i = c E).")
      .def_readonly("beta", &IsotropicLeg::beta, "Sensor damping beta [N s/m] (B_i = beta E).")
      .def_readonly("beta0", &IsotropicLeg::beta0, "Motor damping beta0 [N s/m] (B_i^0 = beta0 E).")
      .def_readonly("gamma", &IsotropicLeg::gamma, "Servo stiffness gamma [N/m] (G_i = gamma E).")
      .def("__repr__", [](const IsotropicLeg& l) {
        return "IsotropicLeg(m=" + repr_num(l.m) + ", m0=" + repr_num(l.m0) + ", c=" + repr_num(l.c) +
               ", beta=" + repr_num(l.beta) + ", beta0=" + repr_num(l.beta0) +
               ", gamma=" + repr_num(l.gamma) + ")";
      });

  m.def("isotropic_quartic", &walker::hexapod::isotropic_quartic<>, py::arg("leg"), py::arg("Mn"),
        py::arg("k"),
        "The quartic S_n(z; k) of (3.6) (corrected a2 = ... + beta*beta0, hexapod.md §5.2) as a\n"
        "walker.poly.Polynomial. leg: IsotropicLeg; Mn: the modal mass [kg] (normal_modes());\n"
        "k: force-feedback gain (dimensionless).");
  m.def(
      "isotropic_quartic_affine",
      [](const IsotropicLeg& leg, double Mn) {
        auto parts = walker::hexapod::isotropic_quartic_affine(leg, Mn);
        return py::make_tuple(parts.p0, parts.p1);
      },
      py::arg("leg"), py::arg("Mn"),
      "(p0, p1) with S_n(z; k) = p0(z) + k p1(z), p1 = c Mn z^2 (the quartic (3.6) split in k,\n"
      "for walker.poly.stable_gain_intervals). leg: IsotropicLeg; Mn: modal mass [kg].");
  m.def("printed_quartic", &walker::hexapod::printed_quartic<>, py::arg("leg"), py::arg("Mn"),
        py::arg("k"),
        "The quartic (3.6) with a2 AS PRINTED in the paper (without beta*beta0): a misprint\n"
        "(hexapod.md §11.12), provided only to show that its roots do not match the full model.\n"
        "leg: IsotropicLeg; Mn: modal mass [kg]; k: gain (dimensionless).");
  m.def("redistribution_quadratic", &walker::hexapod::redistribution_quadratic<>, py::arg("leg"),
        py::arg("k"),
        "The redistribution quadratic (m+m0) z^2 + (beta+beta0) z + (1+k) c + gamma (hexapod.md\n"
        "§5.1) of the IsotropicLeg leg at gain k (dimensionless).");
  m.def("rigid_leg_quadratic", &walker::hexapod::rigid_leg_quadratic<>, py::arg("leg"),
        py::arg("Mn"), py::arg("k"),
        "Rigid-leg limit (3.5): [(1+k)Mn + m0] z^2 + beta0 z + gamma, for the IsotropicLeg leg,\n"
        "modal mass Mn [kg] and gain k.");
  m.def("stability_degree_asymptote", &walker::hexapod::stability_degree_asymptote,
        py::arg("leg"), py::arg("Mn"), py::arg("k"),
        "Leading term of (3.7) for large k: (c beta0 + gamma beta) / (2 k c Mn) [1/s], for the\n"
        "IsotropicLeg leg, modal mass Mn [kg] and gain k > 0.");

  using walker::hexapod::Section4Estimates;
  py::class_<Section4Estimates>(m, "Section4Estimates",
                                "The paper's section-4 closed-form estimates (hexapod.md §5.5).")
      .def_readonly("fast_hz", &Section4Estimates::fast_hz,
                    "Fast frequency nu_f = (k c / m0)^(1/2) / 2pi [Hz].")
      .def_readonly("slow_hz", &Section4Estimates::slow_hz,
                    "Slow frequency nu_s = [gamma / (m0 + k M)]^(1/2) / 2pi [Hz].")
      .def_readonly("xi_paper", &Section4Estimates::xi_paper,
                    "The paper's damping coefficient xi = beta0 [gamma (m0 + k M)]^(-1/2).")
      .def_readonly("zeta_rigid", &Section4Estimates::zeta_rigid,
                    "Damping ratio of (3.5): beta0 / (2 [gamma (m0 + (1+k) M)]^(1/2)).")
      .def("__repr__", [](const Section4Estimates& e) {
        return "Section4Estimates(fast_hz=" + repr_num(e.fast_hz) + ", slow_hz=" +
               repr_num(e.slow_hz) + ", xi_paper=" + repr_num(e.xi_paper) +
               ", zeta_rigid=" + repr_num(e.zeta_rigid) + ")";
      });
  m.def("section4_estimates", &walker::hexapod::section4_estimates, py::arg("leg"), py::arg("M"),
        py::arg("k"),
        "The section-4 estimates (hexapod.md §5.5) as Section4Estimates: fast (kc/m0)^(1/2)/2pi,\n"
        "slow [gamma/(m0+kM)]^(1/2)/2pi [Hz], xi = beta0[gamma(m0+kM)]^(-1/2) and the (3.5)\n"
        "damping ratio. leg: IsotropicLeg; M: reduced body mass [kg]; k: gain.");
}


// ------------------------------------------------------------------ the small-motion model (1.6)

void bind_small_motion(py::module_& m) {
  py::class_<wh::Leg>(
      m, "Leg",
      "One stance leg of the small-motion model (hexapod.md §1): foot position r (body frame)\n"
      "or an explicit 3x6 L (exactly one of the two), and the 3x3 matrices A (A_i, >= 0), A0\n"
      "(A_i^0), B, B0 (B_i^0), C, G (> 0, symmetric) and the 3x6 A_star (A_i^*). Shapes are\n"
      "checked here; values (finite, symmetric, definite) when the SmallMotionModel is built,\n"
      "whose messages name the leg index and the matrix.\n\n"
      "Units (SI): r [m]; A, A0 [kg]; A_star [kg, kg m]; B, B0 [N s/m]; C, G [N/m].\n"
      "Model (1.1)-(1.5): y_i = x_i + L_i q, kinetic energy (1.2), sensor force F_i = C y_i,\n"
      "drive force Q_i = -G x_i - k F_i + f_i (1.5).")
      .def(py::init([](py::object r, py::object L, py::object A, py::object A0, py::object A_star,
                       py::object B, py::object B0, py::object C, py::object G) {
             constexpr const char* where = "Leg";
             require(r.is_none() != L.is_none(), where,
                     ": exactly one of the arguments 'r' (foot position) and 'L' (explicit 3x6 "
                     "L_i) must be given, got ",
                     r.is_none() ? "neither" : "both");
             wh::Leg leg;
             if (!r.is_none()) {
               leg.r = as_vector(r, where, "r", 3);
               leg.has_L = false;
               leg.L.setZero();
             } else {
               leg.L = as_matrix(L, where, "L", 3, 6);
               leg.has_L = true;
             }
             leg.A = as_matrix(A, where, "A", 3, 3);
             leg.A0 = as_matrix(A0, where, "A0", 3, 3);
             leg.A_star = as_matrix(A_star, where, "A_star", 3, 6);
             leg.B = as_matrix(B, where, "B", 3, 3);
             leg.B0 = as_matrix(B0, where, "B0", 3, 3);
             leg.C = as_matrix(C, where, "C", 3, 3);
             leg.G = as_matrix(G, where, "G", 3, 3);
             return leg;
           }),
           py::kw_only(), py::arg("r") = py::none(), py::arg("L") = py::none(), py::arg("A"),
           py::arg("A0"), py::arg("A_star"), py::arg("B"), py::arg("B0"), py::arg("C"),
           py::arg("G"))
      .def_property_readonly(
          "r", [](const wh::Leg& g) -> py::object {
            if (g.has_L) return py::none();
            return py::cast(Eigen::Vector3d(g.r));
          },
          "Foot position (3,), or None when the leg was given an explicit L.")
      .def_property_readonly(
          "L", [](const wh::Leg& g) -> py::object {
            if (!g.has_L) return py::none();
            return py::cast(Eigen::Matrix<double, 3, 6>(g.L));
          },
          "The explicit 3x6 L_i, or None when the leg was given r (see SmallMotionModel.L(i)).")
      .def_readonly("has_L", &wh::Leg::has_L, "True when the leg was given an explicit L.")
      .def_readonly("A", &wh::Leg::A, "A_i (3x3, >= 0) [kg]: leg kinetic energy in y_i' (1.2).")
      .def_readonly("A0", &wh::Leg::A0, "A_i^0 (3x3, > 0) [kg]: rotor inertia reduced to the foot.")
      .def_readonly("A_star", &wh::Leg::A_star, "A_i^* (3x6) [kg, kg m]: kinetic cross term y_i' A_i^* q'.")
      .def_readonly("B", &wh::Leg::B, "B_i (3x3, > 0) [N s/m]: sensor (structural) damping.")
      .def_readonly("B0", &wh::Leg::B0, "B_i^0 (3x3, > 0) [N s/m]: motor damping reduced to the foot.")
      .def_readonly("C", &wh::Leg::C, "C_i (3x3, > 0) [N/m]: force-sensor stiffness.")
      .def_readonly("G", &wh::Leg::G, "G_i (3x3, > 0) [N/m]: position-servo stiffness reduced to the foot.")
      .def(py::pickle(
          [](const wh::Leg& g) {
            return py::make_tuple(g.has_L, Eigen::Vector3d(g.r), Eigen::Matrix<double, 3, 6>(g.L), g.A, g.A0,
                                  g.A_star, g.B, g.B0, g.C, g.G);
          },
          [](const py::tuple& t) {
            require<DimensionError>(t.size() == 10, "Leg: bad pickle state (", t.size(), " fields)");
            wh::Leg g;
            g.has_L = t[0].cast<bool>();
            g.r = t[1].cast<Eigen::Vector3d>();
            g.L = t[2].cast<Eigen::Matrix<double, 3, 6>>();
            g.A = t[3].cast<Eigen::Matrix3d>();
            g.A0 = t[4].cast<Eigen::Matrix3d>();
            g.A_star = t[5].cast<Eigen::Matrix<double, 3, 6>>();
            g.B = t[6].cast<Eigen::Matrix3d>();
            g.B0 = t[7].cast<Eigen::Matrix3d>();
            g.C = t[8].cast<Eigen::Matrix3d>();
            g.G = t[9].cast<Eigen::Matrix3d>();
            return g;
          }))
      .def("__repr__", [](const wh::Leg& g) {
        std::string s = g.has_L ? "Leg(L=array((3, 6))" : "Leg(r=" + repr_array(g.r);
        s += ", C_trace=" + repr_num(g.C.trace()) + ", G_trace=" + repr_num(g.G.trace()) +
             ", A0_trace=" + repr_num(g.A0.trace()) + ")";
        return s;
      });

  py::class_<wh::SmallMotionModel>(
      m, "SmallMotionModel",
      "The linear small-motion model (1.6) of a walking machine with force feedback\n"
      "(Gorinevsky & Shneider; hexapod.md §§1-3).\n\n"
      "SmallMotionModel(A, legs, *, symmetry_tol=1e-10, rank_tol=1e-10)\n\n"
      "A: the 6x6 kinetic-energy matrix of body + stance legs in q' = (R', phi')' (1.2),\n"
      "   symmetric positive definite [kg, kg m, kg m^2];\n"
      "legs: N >= 3 walker.hexapod.Leg (foot position r [m] or explicit L_i, and A_i, A_i^0 [kg],\n"
      "   A_i^* [kg, kg m], B_i, B_i^0 [N s/m], C_i, G_i [N/m]) with non-collinear feet.\n\n"
      "State z = (q, y_1, ..., y_N), dimension n = 6 + 3N (q: body translation [m] and rotation\n"
      "[rad], y_i: foot displacement = sensor deformation [m]); the equations of motion (1.6)\n"
      "read M z'' + D z' + K(k) z = forcing (0, f_1, ..., f_N) [N], k the dimensionless\n"
      "force-feedback gain of (1.5); matrices() gives M, D, K in the symmetric or the paper form.\n\n"
      "Validation (once, at construction; the model is immutable): every entry finite; A and\n"
      "the leg matrices A_i, A_i^0, B_i, B_i^0, C_i, G_i symmetric to symmetry_tol (relative:\n"
      "||X - X'||_F <= symmetry_tol ||X||_F); A, A_i^0, B_i, B_i^0, C_i, G_i positive definite,\n"
      "A_i positive semidefinite (to symmetry_tol); the feet span the body motions: lambda_min(L)\n"
      "> rank_tol * lambda_max(L), L = sum L_i'L_i (collinear feet fail). A failure raises\n"
      "walker.InvalidArgumentError (DimensionError for shapes) naming the leg index and the\n"
      "matrix. Pickles as plain data (validated again on load).")
      .def(py::init([](py::object A, py::object legs, double symmetry_tol, double rank_tol) {
             constexpr const char* where = "SmallMotionModel";
             const Eigen::Matrix<double, 6, 6> a = as_matrix(A, where, "A", 6, 6);
             std::vector<wh::Leg> l = as_legs(legs, where);
             wh::ModelTolerances tol;
             tol.symmetry = symmetry_tol;
             tol.rank = rank_tol;
             py::gil_scoped_release release;
             return wh::SmallMotionModel(a, std::move(l), tol);
           }),
           py::arg("A"), py::arg("legs"), py::kw_only(), py::arg("symmetry_tol") = 1e-10,
           py::arg("rank_tol") = 1e-10,
           "Validate and store the model (1.6). A: 6x6 body inertia [kg, kg m, kg m^2]; legs:\n"
           "sequence of walker.hexapod.Leg (N >= 3); symmetry_tol: relative symmetry tolerance\n"
           "||X - X'||_F <= tol ||X||_F (also the A_i >= 0 tolerance); rank_tol: the feet are\n"
           "accepted if lambda_min(L) > rank_tol * lambda_max(L), L = sum L_i'L_i.")
      .def(py::pickle(  // plain data: A, the legs and the tolerances; validated again on load
          [](const wh::SmallMotionModel& s) {
            return py::make_tuple(Eigen::Matrix<double, 6, 6>(s.A()), s.legs(), s.tolerances().symmetry,
                                  s.tolerances().rank);
          },
          [](const py::tuple& t) {
            require<DimensionError>(t.size() == 4, "SmallMotionModel: bad pickle state (", t.size(), " fields)");
            wh::ModelTolerances tol;
            tol.symmetry = t[2].cast<double>();
            tol.rank = t[3].cast<double>();
            return wh::SmallMotionModel(t[0].cast<Eigen::Matrix<double, 6, 6>>(), t[1].cast<std::vector<wh::Leg>>(),
                                        tol);
          }))
      .def_property_readonly("A", &wh::SmallMotionModel::A, "The body inertia A (6x6, symmetrised).")
      .def_property_readonly("legs", &wh::SmallMotionModel::legs,
                             "The legs as stored (symmetric matrices symmetrised), a new list.")
      .def_property_readonly("num_legs", &wh::SmallMotionModel::num_legs, "N, the number of stance legs.")
      .def_property_readonly("dimension", &wh::SmallMotionModel::dimension, "n = 6 + 3N, the size of z.")
      .def(
          "L",
          [](const wh::SmallMotionModel& s, Eigen::Index i) {
            require(i >= 0 && i < s.num_legs(), arg_context("SmallMotionModel.L", "i"),
                    "leg index ", i, " out of range [0, ", s.num_legs(), ")");
            return Eigen::Matrix<double, 3, 6>(s.L(i));
          },
          py::arg("i"), "L_i = [E, -[r_i]x] (1.1) of leg i (0-based), or its explicit L (3x6).")
      .def(
          "matrices",
          [](const wh::SmallMotionModel& s, double k, const std::string& form) {
            const wh::Form f = parse_form(form, "SmallMotionModel.matrices");
            wh::SecondOrderSystem sys;
            {
              py::gil_scoped_release release;
              sys = s.matrices(k, f);
            }
            return system_tuple(sys);
          },
          py::arg("k"), py::arg("form") = "symmetric",
          "(M, D, K) at gain k, n x n (hexapod.md §3 tables): form='symmetric' (M, D SPD,\n"
          "K = K0 + k K1) or 'paper' (the rows as printed in (1.6)).")
      .def(
          "stiffness",
          [](const wh::SmallMotionModel& s, const std::string& form) {
            const wh::Form f = parse_form(form, "SmallMotionModel.stiffness");
            wh::AffineStiffness st;
            {
              py::gil_scoped_release release;
              st = s.stiffness(f);
            }
            return py::make_tuple(st.K0, st.K1);
          },
          py::arg("form") = "symmetric",
          "(K0, K1) with K(k) = K0 + k K1 (n x n), form 'symmetric' or 'paper' as matrices().")
      .def(
          "transform", [](const wh::SmallMotionModel& s) { return s.paper_from_symmetric_transform(); },
          "The matrix T = [[E6, L_1', ..., L_N'], [0, E_3N]] with (M, D, K)_paper = T (M, D, K)_sym.")
      .def(
          "input_matrix",
          [](const wh::SmallMotionModel& s, const std::string& form) {
            return s.input_matrix(parse_form(form, "SmallMotionModel.input_matrix"));
          },
          py::arg("form") = "symmetric",
          "n x 3N input matrix of the foot forces f_i [N]: (0, f) for form='paper' or\n"
          "(-sum L_i'f_i, f) for form='symmetric'.")
      .def_property_readonly("foot_inertia", &wh::SmallMotionModel::foot_inertia,
                             "L = sum L_i'L_i (6x6).")
      .def_property_readonly("A_q", &wh::SmallMotionModel::A_q, "A_q = A + sum L_i'A_i^0 L_i (2.10).")
      .def_property_readonly("A_F", &wh::SmallMotionModel::A_F, "A_F = A + sum L_i'A_i^* (2.10).")
      .def_property_readonly("B_q", &wh::SmallMotionModel::B_q, "B_q = sum L_i'B_i^0 L_i (2.10).")
      .def_property_readonly("G_q", &wh::SmallMotionModel::G_q, "G_q = sum L_i'G_i L_i (2.10).")
      .def("__repr__", [](const wh::SmallMotionModel& s) {
        const Eigen::Matrix<double, 6, 6>& a = s.A();
        return "SmallMotionModel(num_legs=" + std::to_string(s.num_legs()) +
               ", dimension=" + std::to_string(s.dimension()) + ", mass=" + repr_num(a(0, 0)) +
               ", symmetry_tol=" + repr_num(s.tolerances().symmetry) +
               ", rank_tol=" + repr_num(s.tolerances().rank) + ")";
      });

  py::class_<wh::ModePair>(m, "ModePair",
                           "One conjugate pair (its +imag member) or one real root: natural\n"
                           "frequency |z|/2pi [Hz] and damping ratio -Re z/|z|.")
      .def_readonly("root", &wh::ModePair::root, "The root z [1/s] (+imag member of a pair).")
      .def_readonly("natural_frequency_hz", &wh::ModePair::natural_frequency_hz,
                    "Natural frequency |z| / 2pi [Hz].")
      .def_readonly("damping_ratio", &wh::ModePair::damping_ratio, "Damping ratio -Re z / |z|.")
      .def("__repr__", [](const wh::ModePair& p) {
        return "ModePair(root=" + repr_num(p.root) +
               ", natural_frequency_hz=" + repr_num(p.natural_frequency_hz) +
               ", damping_ratio=" + repr_num(p.damping_ratio) + ")";
      });

  using CR = wh::CharacteristicRoots;
  py::class_<CR>(m, "CharacteristicRoots",
                 "The 2n = 6N + 12 roots of det(M z^2 + D z + K(k)) = 0 (symmetric form) and their\n"
                 "summary. values/right/left/backward_error/condition/method: as walker.linalg.\n"
                 "QepResult (read-only views); modes: ModePair list (natural frequency ascending);\n"
                 "stability_degree = -max Re z; stable = stability_degree > 0.")
      .def_readonly("qep", &CR::qep, "The walker.linalg.QepResult.")
      .def_property_readonly("values", [](const CR& c) -> const Eigen::VectorXcd& { return c.qep.values; },
                             "The 6N + 12 roots z [1/s], real part descending.")
      .def_property_readonly("right", [](const CR& c) -> const Eigen::MatrixXcd& { return c.qep.right; },
                             "Right eigenvectors n x 2n (eigenvectors=True), else (0, 0).")
      .def_property_readonly("left", [](const CR& c) -> const Eigen::MatrixXcd& { return c.qep.left; },
                             "Left eigenvectors n x 2n (left_eigenvectors=True), else (0, 0).")
      .def_property_readonly("backward_error",
                             [](const CR& c) -> const Eigen::VectorXd& { return c.qep.backward_error; },
                             "Backward error per root (with eigenvectors), else empty.")
      .def_property_readonly("condition",
                             [](const CR& c) -> const Eigen::VectorXd& { return c.qep.condition; },
                             "Condition number per root (with left and right eigenvectors), else empty.")
      .def_property_readonly("method", [](const CR& c) { return std::string(qep_method_name(c.qep)); },
                             "The QEP path taken: 'companion' or 'qz'.")
      .def_readonly("modes", &CR::modes, "ModePair per pair / real root, natural frequency ascending.")
      .def_readonly("stability_degree", &CR::stability_degree,
                    "delta = -max Re z [1/s] (Tsypkin-Bromberg stability degree).")
      .def_readonly("stable", &CR::stable, "stability_degree > 0: every root has Re z < 0.")
      .def("__len__", [](const CR& c) { return c.qep.values.size(); })
      .def("__repr__", [](const CR& c) {
        return "CharacteristicRoots(n=" + std::to_string(c.qep.values.size()) +
               ", stable=" + repr_bool(c.stable) + ", stability_degree=" +
               repr_num(c.stability_degree) + ", modes=" + std::to_string(c.modes.size()) +
               ", method='" + qep_method_name(c.qep) + "', values=" + repr_array(c.qep.values) + ")";
      });

  m.def(
      "characteristic_roots",
      [](const wh::SmallMotionModel& s, double k, bool eigenvectors, bool left_eigenvectors,
         const std::string& method, bool condition_numbers) {
        const auto opts = qep_options("characteristic_roots", eigenvectors, left_eigenvectors,
                                      method, true, true, condition_numbers);
        py::gil_scoped_release release;
        return wh::characteristic_roots(s, k, opts);
      },
      py::arg("model"), py::arg("k"), py::kw_only(), py::arg("eigenvectors") = false,
      py::arg("left_eigenvectors") = false, py::arg("method") = "auto",
      py::arg("condition_numbers") = false,
      "All 6N + 12 characteristic roots of the model (1.6) at gain k (symmetric form, through\n"
      "walker.linalg.quadratic_eigen; hexapod.md §3) with modes, stability degree and stability.\n\n"
      "model: SmallMotionModel; k: force-feedback gain (dimensionless); eigenvectors /\n"
      "left_eigenvectors: also return right / left eigenvectors; method: 'auto', 'companion' or\n"
      "'qz' (as quadratic_eigen); condition_numbers: eigenvalue condition numbers (implies both\n"
      "eigenvector sets). Releases the GIL.");
  m.def(
      "stability_degree",
      [](const wh::SmallMotionModel& s, double k) {
        py::gil_scoped_release release;
        return wh::stability_degree(s, k);
      },
      py::arg("model"), py::arg("k"),
      "The stability degree delta = -max Re z [1/s] over the roots of the SmallMotionModel model\n"
      "(1.6) at gain k (dimensionless).");
  m.def(
      "is_stable",
      [](const wh::SmallMotionModel& s, double k) {
        py::gil_scoped_release release;
        return wh::is_stable(s, k);
      },
      py::arg("model"), py::arg("k"),
      "True when every root of the SmallMotionModel model (1.6) at gain k has Re z < 0\n"
      "(stability degree > 0).");
  m.def(
      "mode_pairs",
      [](py::object roots) {
        const Eigen::VectorXcd r = as_complex_vector(roots, "mode_pairs", "roots");
        py::gil_scoped_release release;
        return wh::mode_pairs(r);
      },
      py::arg("roots"),
      "ModePair per conjugate pair (+imag member) and per real root of the 1-D `roots`,\n"
      "natural frequency ascending.");
  m.def(
      "dominant_roots",
      [](py::object roots, Eigen::Index count) {
        const Eigen::VectorXcd r = as_complex_vector(roots, "dominant_roots", "roots");
        py::gil_scoped_release release;
        return Eigen::VectorXcd(wh::dominant_roots(r, count));
      },
      py::arg("roots"), py::arg("count").noconvert(),
      "The `count` entries of the 1-D complex `roots` with the largest real parts (ties: smaller\n"
      "|imag| first). A NaN entry raises InvalidArgumentError; +-inf entries are ordered.");
}

// ------------------------------------------------------------------ fast/slow split, Metelitsyn (§4)

void bind_fast_slow(py::module_& m) {
  py::class_<wh::FastReduced>(m, "FastReduced",
                              "The fast reduced problem (2.4)-(2.5) with C^1 = C, B^1 = B:\n"
                              "det(Lambda w^2 + Mcal w + Ncal) = 0, 6N roots.")
      .def_readonly("Lambda", &wh::FastReduced::Lambda,
                    "Lambda (3N x 3N, SPD) [kg]: Schur complement of A_q in the mass matrix (2.4).")
      .def_readonly("Mcal", &wh::FastReduced::Mcal, "Mcal = diag(B_j) (3N x 3N, SPD) [N s/m].")
      .def_readonly("Ncal", &wh::FastReduced::Ncal,
                    "Ncal (3N x 3N, non-symmetric) [N/m]: diag((1+k) C_j) - k [U_i' A_q^-1 L_j' C_j].")
      .def_readonly("roots", &wh::FastReduced::roots, "The 6N roots w (QEP order) [1/s].")
      .def("__repr__", [](const wh::FastReduced& f) {
        return "FastReduced(Lambda=" + repr_array(f.Lambda) + ", roots=" + repr_array(f.roots) + ")";
      });
  m.def(
      "fast_reduced",
      [](const wh::SmallMotionModel& s, double k) {
        py::gil_scoped_release release;
        return wh::fast_reduced(s, k);
      },
      py::arg("model"), py::arg("k"),
      "The fast reduced problem (2.4)-(2.5) of the SmallMotionModel model at gain k\n"
      "(hexapod.md §4.1): a FastReduced.");

  py::class_<wh::SlowReduced>(m, "SlowReduced",
                              "The slow reduced problem (2.10): det(P z^2 + Bq z + Gq) = 0,\n"
                              "P = Aq + k AF = Ps + Pa, 12 roots.")
      .def_readonly("Aq", &wh::SlowReduced::Aq, "A_q = A + sum L_i'A_i^0 L_i (6x6) (2.10) [as A].")
      .def_readonly("AF", &wh::SlowReduced::AF, "A_F = A + sum L_i'A_i^* (6x6) (2.10) [as A].")
      .def_readonly("Bq", &wh::SlowReduced::Bq, "B_q = sum L_i'B_i^0 L_i (6x6) (2.10) [N s/m, ...].")
      .def_readonly("Gq", &wh::SlowReduced::Gq, "G_q = sum L_i'G_i L_i (6x6) (2.10) [N/m, ...].")
      .def_readonly("P", &wh::SlowReduced::P, "P = A_q + k A_F (6x6).")
      .def_readonly("Ps", &wh::SlowReduced::Ps, "sym P = (P + P')/2.")
      .def_readonly("Pa", &wh::SlowReduced::Pa, "asym P = (P - P')/2.")
      .def_readonly("roots", &wh::SlowReduced::roots,
                    "The 12 roots z [1/s] (QEP order; infinite ones last if P is singular).")
      .def_readonly("min_eig_Ps", &wh::SlowReduced::min_eig_Ps, "lambda_min(Ps).")
      .def_readonly("Ps_positive_definite", &wh::SlowReduced::Ps_positive_definite,
                    "lambda_min(Ps) > 0 (the caveat of hexapod.md §4.2).")
      .def_readonly("det_Ps", &wh::SlowReduced::det_Ps,
                    "det Ps (a sign change = a root through infinity, §4.2).")
      .def("__repr__", [](const wh::SlowReduced& s) {
        return "SlowReduced(min_eig_Ps=" + repr_num(s.min_eig_Ps) +
               ", Ps_positive_definite=" + repr_bool(s.Ps_positive_definite) +
               ", det_Ps=" + repr_num(s.det_Ps) + ", roots=" + repr_array(s.roots) + ")";
      });
  m.def(
      "slow_reduced",
      [](const wh::SmallMotionModel& s, double k) {
        py::gil_scoped_release release;
        return wh::slow_reduced(s, k);
      },
      py::arg("model"), py::arg("k"),
      "The slow reduced problem (2.8)-(2.10) of the SmallMotionModel model at gain k\n"
      "(hexapod.md §4.2): a SlowReduced.");

  py::class_<wh::RootSplit>(m, "RootSplit",
                            "The full roots split into fast (the 6N largest moduli) and slow\n"
                            "(the other 12), each matched to its reduced problem's roots.")
      .def_readonly("fast", &wh::RootSplit::fast, "Indices into the full root vector.")
      .def_readonly("slow", &wh::RootSplit::slow, "Indices into the full root vector.")
      .def_readonly("separation", &wh::RootSplit::separation, "min |fast| / max |slow|.")
      .def_readonly("Ps_positive_definite", &wh::RootSplit::Ps_positive_definite,
                    "Whether Ps of the slow problem is positive definite (caveat §4.2).")
      .def_readonly("fast_match_error", &wh::RootSplit::fast_match_error,
                    "|z_fast[i] - matched fast reduced root| [1/s], parallel to `fast`.")
      .def_readonly("slow_match_error", &wh::RootSplit::slow_match_error,
                    "|z_slow[i] - matched slow reduced root| [1/s], parallel to `slow`.")
      .def_readonly("fast_reference", &wh::RootSplit::fast_reference,
                    "The fast reduced root matched to fast[i].")
      .def_readonly("slow_reference", &wh::RootSplit::slow_reference,
                    "The slow reduced root matched to slow[i].")
      .def("__repr__", [](const wh::RootSplit& r) {
        const double fe = r.fast_match_error.size() ? r.fast_match_error.maxCoeff() : 0.0;
        const double se = r.slow_match_error.size() ? r.slow_match_error.maxCoeff() : 0.0;
        return "RootSplit(fast=" + std::to_string(r.fast.size()) + ", slow=" + std::to_string(r.slow.size()) +
               ", separation=" + repr_num(r.separation) + ", max_fast_match_error=" + repr_num(fe) +
               ", max_slow_match_error=" + repr_num(se) +
               ", Ps_positive_definite=" + repr_bool(r.Ps_positive_definite) + ")";
      });
  m.def(
      "split_roots",
      [](const wh::SmallMotionModel& s, double k, py::object roots) {
        if (roots.is_none()) {
          py::gil_scoped_release release;
          return wh::split_roots(s, k);
        }
        const Eigen::VectorXcd r = as_complex_vector(roots, "split_roots", "roots");
        py::gil_scoped_release release;
        return wh::split_roots(s, k, r);
      },
      py::arg("model"), py::arg("k"), py::arg("roots") = py::none(),
      "Split the model's full roots (e.g. characteristic_roots(model, k).values; computed when\n"
      "roots is None) into fast (the 6N largest moduli) and slow, and match them against\n"
      "fast_reduced / slow_reduced (optimal assignment).");

  py::class_<wh::MetelitsynMargins>(
      m, "MetelitsynMargins",
      "The Metelitsyn sufficient conditions (2.7)/(2.12) for det(Acal w^2 + Bcal w + Pcal) = 0\n"
      "(hexapod.md §4.3): matrix form (mu > 0 <=> rho > 1), scalar form, and the exact\n"
      "per-eigenvector test b^2 p > e^2 a. Scalar => matrix => exact => stable.")
      .def_readonly("b0", &wh::MetelitsynMargins::b0, "b_0 = lambda_min(Bcal).")
      .def_readonly("e0_sq", &wh::MetelitsynMargins::e0_sq, "e_0^2 = sigma_max(Pcal_a)^2.")
      .def_readonly("mu", &wh::MetelitsynMargins::mu,
                    "mu = lambda_min(b_0^2 Pcal_s - e_0^2 Acal) (matrix form; > 0 sufficient).")
      .def_readonly("rho", &wh::MetelitsynMargins::rho,
                    "rho = b_0^2 lambda_min(Pcal_s, Acal) / e_0^2 (> 1 <=> mu > 0; +-inf if Pcal_a = 0).")
      .def_readonly("mu_scalar", &wh::MetelitsynMargins::mu_scalar,
                    "mu_scalar = b_0^2 lambda_min(Pcal_s) - e_0^2 lambda_max(Acal) (scalar form).")
      .def_readonly("rho_scalar", &wh::MetelitsynMargins::rho_scalar,
                    "rho_scalar = b_0^2 lambda_min(Pcal_s) / (e_0^2 lambda_max(Acal)).")
      .def_readonly("matrix_condition", &wh::MetelitsynMargins::matrix_condition, "mu > 0.")
      .def_readonly("scalar_condition", &wh::MetelitsynMargins::scalar_condition, "mu_scalar > 0.")
      .def_readonly("exact_margin", &wh::MetelitsynMargins::exact_margin,
                    "b^2 p - e^2 a per eigenvector (column j of the eigenvectors, root roots[j]).")
      .def_readonly("exact_condition", &wh::MetelitsynMargins::exact_condition,
                    "Every eigenvector has a, b, p > 0 and b^2 p > e^2 a.")
      .def_readonly("a", &wh::MetelitsynMargins::a, "u*Acal u per eigenvector (exact test).")
      .def_readonly("b", &wh::MetelitsynMargins::b, "u*Bcal u per eigenvector.")
      .def_readonly("p", &wh::MetelitsynMargins::p, "u*Ps u per eigenvector.")
      .def_readonly("e", &wh::MetelitsynMargins::e, "2 u1'Pa u2 per eigenvector.")
      .def_readonly("roots", &wh::MetelitsynMargins::roots,
                    "The 2n eigenvalues w of the problem (QEP order; column j of the exact-test\n"
                    "arrays belongs to roots[j]).")
      .def_readonly("ell", &wh::MetelitsynMargins::ell, "Length unit used (slow only; else NaN).")
      .def("__repr__", [](const wh::MetelitsynMargins& g) {
        return "MetelitsynMargins(rho=" + repr_num(g.rho) + ", rho_scalar=" + repr_num(g.rho_scalar) +
               ", mu=" + repr_num(g.mu) + ", matrix_condition=" + repr_bool(g.matrix_condition) +
               ", scalar_condition=" + repr_bool(g.scalar_condition) +
               ", exact_condition=" + repr_bool(g.exact_condition) + ", ell=" + repr_num(g.ell) +
               ", roots=" + repr_array(g.roots) + ")";
      });
  m.def(
      "metelitsyn",
      [](py::object Acal, py::object Bcal, py::object Pcal, double symmetry_tol) {
        const Eigen::MatrixXd a = as_matrix(Acal, "metelitsyn", "Acal");
        const Eigen::MatrixXd b = as_matrix(Bcal, "metelitsyn", "Bcal");
        const Eigen::MatrixXd p = as_matrix(Pcal, "metelitsyn", "Pcal");
        py::gil_scoped_release release;
        return wh::metelitsyn(a, b, p, symmetry_tol);
      },
      py::arg("Acal"), py::arg("Bcal"), py::arg("Pcal"), py::kw_only(),
      py::arg("symmetry_tol") = 1e-10,
      "Metelitsyn margins (hexapod.md §4.3; the conditions (2.7)/(2.12)) of\n"
      "det(Acal w^2 + Bcal w + Pcal) = 0: Acal, Bcal symmetric positive definite (relative\n"
      "symmetry tolerance symmetry_tol), Pcal any real square matrix of the same size.");
  m.def(
      "fast_metelitsyn",
      [](const wh::SmallMotionModel& s, double k) {
        py::gil_scoped_release release;
        return wh::fast_metelitsyn(s, k);
      },
      py::arg("model"), py::arg("k"),
      "(2.7): metelitsyn(Lambda, Mcal, Ncal) of the fast problem (2.4) of the SmallMotionModel\n"
      "model at gain k.");
  m.def(
      "slow_metelitsyn",
      [](const wh::SmallMotionModel& s, double k, double ell) {
        py::gil_scoped_release release;
        return wh::slow_metelitsyn(s, k, ell);
      },
      py::arg("model"), py::arg("k"), py::arg("ell"),
      "(2.12): metelitsyn(Gq, Bq, Aq + k AF) of the slow problem of the SmallMotionModel model\n"
      "at gain k in the w = 1/z form (2.11), every 6x6 matrix X\n"
      "replaced by S X S, S = diag(E3, E3/ell) (ell: length unit; hexapod.md §6.4 uses l_d).");
}

// ------------------------------------------------------------------ isotropic model, responses (§5)

void bind_isotropic_model(py::module_& m) {
  using wh::IsotropicModel;
  py::class_<IsotropicModel>(
      m, "IsotropicModel",
      "The isotropic-leg model (3.1) (hexapod.md §5): body inertia A (6x6 SPD), (N, 3) feet\n"
      "(N >= 3, not collinear), one IsotropicLeg for all legs. Its 6N + 12 roots are those of\n"
      "six quartics (3.6) and 3N - 6 copies of the redistribution pair (5.1).\n\n"
      "A [kg, kg m, kg m^2]; feet [m] (body frame); leg: IsotropicLeg; symmetry_tol: relative\n"
      "symmetry tolerance of A. Bad input raises InvalidArgumentError naming the argument.")
      .def(py::init([](py::object A, py::object feet, const wh::IsotropicLeg& leg,
                       double symmetry_tol) {
             constexpr const char* where = "IsotropicModel";
             const Eigen::Matrix<double, 6, 6> a = as_matrix(A, where, "A", 6, 6);
             std::vector<Eigen::Vector3d> f = as_feet(feet, where);
             py::gil_scoped_release release;
             return IsotropicModel(a, std::move(f), leg, symmetry_tol);
           }),
           py::arg("A"), py::arg("feet"), py::arg("leg"), py::kw_only(),
           py::arg("symmetry_tol") = 1e-10)
      .def_property_readonly("A", &IsotropicModel::A, "The body inertia A (6x6) [kg, kg m, kg m^2].")
      .def_property_readonly(
          "feet",
          [](const IsotropicModel& s) {
            Eigen::MatrixXd f(s.num_legs(), 3);
            for (Eigen::Index i = 0; i < s.num_legs(); ++i)
              f.row(i) = s.feet()[static_cast<std::size_t>(i)].transpose();
            return f;
          },
          "(N, 3) foot positions.")
      .def_property_readonly("leg", &IsotropicModel::leg, "The IsotropicLeg shared by all legs.")
      .def_property_readonly("num_legs", &IsotropicModel::num_legs, "N, the number of legs.")
      .def_property_readonly("dimension", &IsotropicModel::dimension, "n = 6 + 3N.")
      .def_property_readonly("num_roots", &IsotropicModel::num_roots, "2n = 6N + 12.")
      .def(
          "L", [](const IsotropicModel& s, Eigen::Index i) { return s.L(i); }, py::arg("i"),
          "L_i = [E, -[r_i]x] (1.1) of leg i (0-based), 3x6.")
      .def(
          "to_small_motion_model",
          [](const IsotropicModel& s) {
            py::gil_scoped_release release;
            return s.to_small_motion_model();
          },
          "The same system as a generic SmallMotionModel (legs by (3.1)).")
      .def(
          "normal_modes",
          [](const IsotropicModel& s) {
            const auto& nm = s.normal_modes();
            return py::make_tuple(nm.R, nm.Mn);
          },
          "(R, Mn): R'LR = E, R'AR = diag(Mn), Mn ascending (§5.2).")
      .def_property_readonly(
          "foot_inertia", [](const IsotropicModel& s) { return s.normal_modes().L; },
          "L = sum L_i'L_i (6x6) (as SmallMotionModel.foot_inertia).")
      .def_property_readonly(
          "Lsum", [](const IsotropicModel& s) { return s.normal_modes().L; },
          "L = sum L_i'L_i (6x6); the same as foot_inertia.")
      .def(
          "quartics_affine",
          [](const IsotropicModel& s) {
            py::list out;
            for (const auto& q : s.quartics_affine()) out.append(py::make_tuple(q.p0, q.p1));
            return out;
          },
          "The six quartics split as (p0, p1), S_n = p0 + k p1 (for stable_gain_intervals).")
      .def("quartics", &IsotropicModel::quartics, py::arg("k"),
           "The six quartics (3.6) (corrected a2) at gain k, mode order of normal_modes().")
      .def("printed_quartics", &IsotropicModel::printed_quartics, py::arg("k"),
           "The six quartics at gain k with the printed a2 (without beta*beta0; the misprint §11.12).")
      .def("redistribution_quadratic", &IsotropicModel::redistribution_quadratic, py::arg("k"),
           "The redistribution quadratic (5.1) at gain k (its roots appear 3N - 6 times).")
      .def("rigid_leg_quadratics", &IsotropicModel::rigid_leg_quadratics, py::arg("k"),
           "The six rigid-leg quadratics (3.5) at gain k.")
      .def(
          "roots",
          [](const IsotropicModel& s, double k) {
            py::gil_scoped_release release;
            return s.roots(k);
          },
          py::arg("k"), "All 6N + 12 roots [1/s] at gain k (quartics and pairs), walker.poly's order.")
      .def(
          "mode_hurwitz",
          [](const IsotropicModel& s, double k) {
            const auto h = s.mode_hurwitz(k);
            return std::vector<bool>(h.begin(), h.end());
          },
          py::arg("k"), "Hurwitz test (§5.3) of each mode's quartic at gain k (list of 6 bool).")
      .def("is_stable", &IsotropicModel::is_stable, py::arg("k"),
           "True when at gain k every quartic (3.6) and the redistribution pair (5.1) are Hurwitz.")
      .def("stability_degree", &IsotropicModel::stability_degree, py::arg("k"),
           "Exact stability degree -max Re z [1/s] over all roots at gain k.")
      .def("stability_degree_asymptote", &IsotropicModel::stability_degree_asymptote,
           py::arg("k"), "(3.7): (c beta0 + gamma beta) / (2 k c max Mn), k > 0.")
      .def("section4_estimates", &IsotropicModel::section4_estimates, py::arg("k"), py::arg("M"),
           "The section-4 closed-form estimates (§5.5) for reduced mass M at gain k.")
      .def("__repr__", [](const IsotropicModel& s) {
        const auto& l = s.leg();
        return "IsotropicModel(num_legs=" + std::to_string(s.num_legs()) + ", dimension=" +
               std::to_string(s.dimension()) + ", mass=" + repr_num(s.A()(0, 0)) +
               ", leg=IsotropicLeg(m=" + repr_num(l.m) + ", m0=" + repr_num(l.m0) +
               ", c=" + repr_num(l.c) + ", beta=" + repr_num(l.beta) + ", beta0=" +
               repr_num(l.beta0) + ", gamma=" + repr_num(l.gamma) + "))";
      });

  m.def(
      "frequency_response",
      [](const wh::SmallMotionModel& s, double k, py::object omega) {
        const Eigen::VectorXd w = as_vector(omega, "frequency_response", "omega");
        wh::FrequencyResponse fr;
        {
          py::gil_scoped_release release;
          fr = wh::frequency_response(s, k, w);
        }
        return stack(fr.H, s.dimension(), 3 * s.num_legs());
      },
      py::arg("model"), py::arg("k"), py::arg("omega"),
      "H(i omega) = (-omega^2 M + i omega D + K)^-1 restricted to the leg-force inputs (paper\n"
      "form, forcing (0, f_1..f_N)) of the SmallMotionModel model at gain k (hexapod.md §5.6):\n"
      "complex array (len(omega), n, 3N) [m/N, rad/N]. omega >= 0 [rad/s].\n"
      "Releases the GIL.");
  m.def(
      "mode_response",
      [](const IsotropicModel& s, double k, py::object omega) {
        const Eigen::VectorXd w = as_vector(omega, "mode_response", "omega");
        py::gil_scoped_release release;
        return Eigen::MatrixXcd(wh::mode_response(s, k, w));
      },
      py::arg("iso"), py::arg("k"), py::arg("omega"),
      "(3.8): xi_n / Phi_n per mode of the IsotropicModel iso at gain k, complex\n"
      "(len(omega), 6); omega [rad/s].");
  m.def(
      "rigid_leg_amplitude",
      [](const IsotropicModel& s, double k, py::object omega) {
        const Eigen::VectorXd w = as_vector(omega, "rigid_leg_amplitude", "omega");
        py::gil_scoped_release release;
        return Eigen::MatrixXd(wh::rigid_leg_amplitude(s, k, w));
      },
      py::arg("iso"), py::arg("k"), py::arg("omega"),
      "(3.10): W_n(omega) = {[gamma - omega^2(Mn(1+k) + m0)]^2 + beta0^2 omega^2}^(-1/2)\n"
      "[m/N] of the IsotropicModel iso at gain k, (len(omega), 6); omega [rad/s].");
  m.def(
      "modal_transfer_full",
      [](const IsotropicModel& s, double k, py::object omega) {
        const Eigen::VectorXd w = as_vector(omega, "modal_transfer_full", "omega");
        std::vector<Eigen::Matrix<std::complex<double>, 6, 6>> T;
        {
          py::gil_scoped_release release;
          T = wh::modal_transfer_full(s, k, w);
        }
        std::vector<Eigen::MatrixXcd> H(T.begin(), T.end());
        return stack(H, 6, 6);
      },
      py::arg("iso"), py::arg("k"), py::arg("omega"),
      "The full model of the IsotropicModel iso at gain k forced mode by mode (f_i = L_i R e_n;\n"
      "omega [rad/s]): complex (len(omega), 6, 6), entry\n"
      "[j, m, n] = xi_m at omega[j] for forcing of mode n (diagonal = (3.8), off-diagonal =\n"
      "cross-coupling).");
  m.def(
      "mode_response_full",
      [](const IsotropicModel& s, double k, py::object omega) {
        const Eigen::VectorXd w = as_vector(omega, "mode_response_full", "omega");
        py::gil_scoped_release release;
        return Eigen::MatrixXcd(wh::mode_response_full(s, k, w));
      },
      py::arg("iso"), py::arg("k"), py::arg("omega"),
      "The §5.6 check of (3.8): mode n excited in the full model of the IsotropicModel iso at\n"
      "gain k (f_i = L_i R e_n), xi_n of xi = R^-1 q, complex (len(omega), 6); omega [rad/s].");
}

}  // namespace

void bind_hexapod(py::module_& m) {
  bind_isotropic_quartic(m);
  bind_small_motion(m);
  bind_fast_slow(m);
  bind_isotropic_model(m);
}

}  // namespace walker::bindings
