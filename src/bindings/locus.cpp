// walker._core.locus: root-locus sweeps over an affine parameter (walker/locus/): tracked
// branches on a grid or adaptively, imaginary-axis crossings refined by Newton, stable
// intervals, power-law asymptotics. Computations release the GIL and use C++ threads.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/hexapod/small_motion_model.hpp"
#include "walker/locus/adaptive.hpp"
#include "walker/locus/affine_qep.hpp"
#include "walker/locus/asymptotics.hpp"
#include "walker/locus/batch.hpp"
#include "walker/locus/crossings.hpp"
#include "walker/locus/gain_family.hpp"
#include "walker/locus/root_locus.hpp"

namespace py = pybind11;
namespace wl = walker::locus;

namespace walker::bindings {
namespace {

wl::LocusOptions locus_options(const char* where, int threads, double vector_weight, const std::string& method) {
  require(threads >= 0, arg_context(where, "threads"), "must be >= 0, got ", threads);
  wl::LocusOptions o;
  o.threads = static_cast<unsigned>(threads);
  o.vector_weight = vector_weight;
  if (method == "auto") o.method = linalg::QepMethod::Auto;
  else if (method == "companion") o.method = linalg::QepMethod::Companion;
  else if (method == "qz") o.method = linalg::QepMethod::QZ;
  else fail<InvalidArgument>(arg_context(where, "method"), "must be 'auto', 'companion' or 'qz', got '", method, "'");
  return o;
}

/// A family from an AffineQep or a SmallMotionModel (gain k, symmetric form).
wl::AffineQep family(py::handle obj, const char* where, const std::string& name = "family") {
  if (py::isinstance<wl::AffineQep>(obj)) return obj.cast<wl::AffineQep>();
  if (py::isinstance<hexapod::SmallMotionModel>(obj)) return wl::gain_family(obj.cast<const hexapod::SmallMotionModel&>());
  fail<InvalidArgument>(arg_context(where, name.c_str()),
                        "must be a walker.locus.AffineQep or a walker.hexapod.SmallMotionModel (swept in k)");
}

py::dict crossing_dict(const wl::Crossing& c) {
  py::dict d;
  d["p"] = c.p;
  d["omega"] = c.omega;
  d["branch"] = c.branch;
  d["direction"] = c.direction == wl::CrossingDirection::Destabilising ? "destabilising" : "stabilising";
  d["z"] = c.z;
  d["dre_dp"] = c.dre_dp;
  d["multiplicity"] = c.multiplicity;
  d["iterations"] = c.iterations;
  return d;
}

std::vector<wl::AffineQep> families(py::handle objs, const char* where) {
  const py::sequence seq = as_sequence(objs, where, "families", "AffineQep / SmallMotionModel");
  std::vector<wl::AffineQep> out;
  for (py::handle h : seq) out.push_back(family(h, where, "families[" + std::to_string(out.size()) + "]"));
  return out;
}

}  // namespace

void bind_locus(py::module_& m) {
  py::class_<wl::AffineQep>(m, "AffineQep",
                            "Q(z; p) = z²(M0 + p M1) + z(D0 + p D1) + (K0 + p K1): any parameter that enters "
                            "the mass, damping and stiffness affinely (k, a damping scale, a stiffness scale).\n\n"
                            "AffineQep(M0, D0, K0, *, M1=None, D1=None, K1=None): real n x n matrices; M1, D1, K1 "
                            "None are zero. Validated (finite, square, equal sizes) with messages naming the "
                            "matrix. Pickles as plain arrays.")
      .def(py::init([](py::handle M0, py::handle D0, py::handle K0, py::handle M1, py::handle D1, py::handle K1) {
             constexpr const char* w = "AffineQep";
             wl::AffineQep q;
             q.M0 = as_matrix(M0, w, "M0");
             q.D0 = as_matrix(D0, w, "D0");
             q.K0 = as_matrix(K0, w, "K0");
             const Eigen::Index n = q.M0.rows();
             auto opt = [&](py::handle h, const char* name) {
               return h.is_none() ? Eigen::MatrixXd(Eigen::MatrixXd::Zero(n, n)) : as_matrix(h, w, name);
             };
             q.M1 = opt(M1, "M1");
             q.D1 = opt(D1, "D1");
             q.K1 = opt(K1, "K1");
             wl::validate(q, w);
             return q;
           }),
           py::arg("M0"), py::arg("D0"), py::arg("K0"), py::kw_only(), py::arg("M1") = py::none(),
           py::arg("D1") = py::none(), py::arg("K1") = py::none())
      .def_readonly("M0", &wl::AffineQep::M0, "Mass at p = 0 (n x n).")
      .def_readonly("M1", &wl::AffineQep::M1, "Mass slope dM/dp (n x n).")
      .def_readonly("D0", &wl::AffineQep::D0, "Damping at p = 0 (n x n).")
      .def_readonly("D1", &wl::AffineQep::D1, "Damping slope dD/dp (n x n).")
      .def_readonly("K0", &wl::AffineQep::K0, "Stiffness at p = 0 (n x n).")
      .def_readonly("K1", &wl::AffineQep::K1, "Stiffness slope dK/dp (n x n).")
      .def("__repr__", [](const wl::AffineQep& q) {
        return "AffineQep(n=" + std::to_string(q.M0.rows()) + ", M1_zero=" + repr_bool(q.M1.isZero(0)) +
               ", D1_zero=" + repr_bool(q.D1.isZero(0)) + ", K1_zero=" + repr_bool(q.K1.isZero(0)) + ")";
      })
      .def(py::pickle(
          [](const wl::AffineQep& q) { return py::make_tuple(q.M0, q.M1, q.D0, q.D1, q.K0, q.K1); },
          [](const py::tuple& t) {
            wl::AffineQep q{t[0].cast<Eigen::MatrixXd>(), t[1].cast<Eigen::MatrixXd>(), t[2].cast<Eigen::MatrixXd>(),
                            t[3].cast<Eigen::MatrixXd>(), t[4].cast<Eigen::MatrixXd>(), t[5].cast<Eigen::MatrixXd>()};
            wl::validate(q, "AffineQep");
            return q;
          }));

  m.def("gain_family", [](const hexapod::SmallMotionModel& model) { return wl::gain_family(model); }, py::arg("model"),
        "The SmallMotionModel model (1.6) swept in the force-feedback gain k: an AffineQep with M, D fixed,\n"
        "K(k) = K0 + k K1 (symmetric form, hexapod.md §3).");

  py::class_<wl::RootLocus>(m, "RootLocus",
                            "Tracked branches: roots[i, b] is branch b at p[i] (columns continuous in p).")
      .def_property_readonly("p", [](const wl::RootLocus& L) { return Eigen::VectorXd(L.p); },
                             "The parameter values (n_p,), increasing (the adaptive sweep's points).")
      .def_property_readonly("roots", [](const wl::RootLocus& L) { return Eigen::MatrixXcd(L.roots); },
                             "(n_p, 2n) complex: column b is branch b.")
      .def_property_readonly("slope", [](const wl::RootLocus& L) { return Eigen::MatrixXcd(L.slope); },
                             "dz/dp per point and branch (n_p, 2n) from the eigenvectors (NaN where skipped).")
      .def_property_readonly("predictor_error", [](const wl::RootLocus& L) { return Eigen::MatrixXd(L.predictor_error); },
                             "|z_pred - z| per step and branch (n_p, 2n); row 0 is 0.")
      .def_property_readonly("max_predictor_error",
                             [](const wl::RootLocus& L) { return Eigen::VectorXd(L.max_predictor_error); },
                             "Per branch: max over the steps of predictor_error / (1 + |z|) (2n,).")
      .def_readonly("forced_steps", &wl::RootLocus::forced_steps,
                    "Steps accepted at the minimum step although above tolerance.")
      .def_readonly("rejected_steps", &wl::RootLocus::rejected_steps,
                    "Rejected trial steps (tolerance, uncertified assignment, event refinement; on a grid also "
                    "the values-only steps that were not certified).")
      .def_readonly("internal_steps", &wl::RootLocus::internal_steps,
                    "Accepted continuation steps from p[0] to p[-1]: the adaptive sweep len(p) - 1; a grid "
                    "len(p) - 1 plus the steps taken between its points (as many as the certified tracking "
                    "needs).")
      .def("__repr__", [](const wl::RootLocus& L) {
        double lo = 0, hi = 0;
        if (L.p.size() > 0) { lo = L.p[0]; hi = L.p[L.p.size() - 1]; }
        return "RootLocus(points=" + std::to_string(L.p.size()) + ", branches=" + std::to_string(L.roots.cols()) +
               ", p=[" + repr_num(lo) + ", " + repr_num(hi) + "], roots=" + repr_array(L.roots) +
               ", internal_steps=" + std::to_string(L.internal_steps) +
               ", forced_steps=" + std::to_string(L.forced_steps) +
               ", rejected_steps=" + std::to_string(L.rejected_steps) + ")";
      })
      .def(py::pickle(
          [](const wl::RootLocus& L) {
            return py::make_tuple(L.p, L.roots, L.slope, L.predictor_error, L.max_predictor_error, L.forced_steps,
                                  L.rejected_steps, L.internal_steps);
          },
          [](const py::tuple& t) {
            wl::RootLocus L;
            L.p = t[0].cast<Eigen::VectorXd>();
            L.roots = t[1].cast<Eigen::MatrixXcd>();
            L.slope = t[2].cast<Eigen::MatrixXcd>();
            L.predictor_error = t[3].cast<Eigen::MatrixXd>();
            L.max_predictor_error = t[4].cast<Eigen::VectorXd>();
            L.forced_steps = t[5].cast<Eigen::Index>();
            L.rejected_steps = t[6].cast<Eigen::Index>();
            L.internal_steps = t[7].cast<Eigen::Index>();
            return L;
          }));

  m.def(
      "root_locus",
      [](py::handle fam, py::handle ps, double tol, int threads, double vector_weight, const std::string& method,
         bool vectors, std::size_t max_points) {
        constexpr const char* w = "root_locus";
        const wl::AffineQep q = family(fam, w);
        wl::LocusOptions o = locus_options(w, threads, vector_weight, method);
        o.vectors = vectors;
        require(max_points >= 2, arg_context(w, "max_points"), "must be >= 2, got ", max_points);
        o.max_points = max_points;
        const Eigen::VectorXd grid = as_vector(ps, w, "ps");
        py::gil_scoped_release release;
        if (grid.size() == 2 && tol > 0) return wl::root_locus_adaptive(q, grid[0], grid[1], tol, o);
        return wl::root_locus(q, grid, o);
      },
      py::arg("family"), py::arg("ps"), py::kw_only(), py::arg("tol") = 0.0, py::arg("threads") = 0,
      py::arg("vector_weight") = 1.0, py::arg("method") = "auto", py::arg("vectors") = false,
      py::arg("max_points") = 200000,
      "Root locus with tracked branches. `ps` a grid of parameter values, or (pmin, pmax) with "
      "tol > 0 for the adaptive sweep (the points it used are in .p; RuntimeError beyond max_points). "
      "Tracking: predictor from the left/right eigenvectors plus optimal assignment with an eigenvector "
      "correlation term (never greedy), each step accepted only when its assignment is certified (every "
      "branch's new root 4x nearer to its prediction than any other candidate; a real-axis collision "
      "passes as a pair). On a grid the points are output points: between two of them the branches are "
      "continued by as many internal steps as that needs (.internal_steps; walker.NumericalError naming p "
      "if a step cannot be certified even at the minimum step, or if more than max_points internal steps "
      "are needed). Grid steps certified by a 4x distance "
      "margin to a quadratic extrapolation (then provably the optimal assignment) cost one eigenvalue solve "
      "unless vectors=True (.slope is NaN there). Eigenproblems on `threads` C++ threads (0: all cores); "
      "results do not depend on the thread count.\n\n"
      "family: AffineQep or SmallMotionModel (swept in k); vector_weight: weight of the eigenvector "
      "correlation term in the assignment; method: 'auto', 'companion' or 'qz' (as quadratic_eigen). "
      "Returns a RootLocus.");

  m.def(
      "root_locus_batch",
      [](py::handle fams, py::handle ps, double tol, int threads, bool vectors) {
        constexpr const char* w = "root_locus_batch";
        const std::vector<wl::AffineQep> qs = families(fams, w);
        wl::LocusOptions o = locus_options(w, threads, 1.0, "auto");
        o.vectors = vectors;
        const Eigen::VectorXd grid = as_vector(ps, w, "ps");
        py::gil_scoped_release release;
        if (grid.size() == 2 && tol > 0) return wl::root_locus_adaptive_batch(qs, grid[0], grid[1], tol, o);
        return wl::root_locus_batch(qs, grid, o);
      },
      py::arg("families"), py::arg("ps"), py::kw_only(), py::arg("tol") = 0.0, py::arg("threads") = 0,
      py::arg("vectors") = false,
      "root_locus of every family (same ps / tol) in one call: the families are spread over `threads` C++ "
      "threads (each swept on one); every result equals the one-by-one call. A list in input order.\n"
      "families: AffineQep / SmallMotionModel list; vectors: as root_locus.");

  m.def(
      "imaginary_axis_crossings_batch",
      [](py::handle fams, double pmin, double pmax, int threads, double crossing_rtol, double sweep_tol) {
        constexpr const char* w = "imaginary_axis_crossings_batch";
        const std::vector<wl::AffineQep> qs = families(fams, w);
        wl::LocusOptions o = locus_options(w, threads, 1.0, "auto");
        require(std::isfinite(crossing_rtol) && crossing_rtol > 0, arg_context(w, "crossing_rtol"),
                "must be finite and > 0, got ", crossing_rtol);
        require(std::isfinite(sweep_tol) && sweep_tol > 0, arg_context(w, "sweep_tol"), "must be finite and > 0, got ",
                sweep_tol);
        o.crossing_rtol = crossing_rtol;
        o.sweep_tol = sweep_tol;
        std::vector<std::vector<wl::Crossing>> all;
        {
          py::gil_scoped_release release;
          all = wl::imaginary_axis_crossings_batch(qs, pmin, pmax, o);
        }
        py::list out;
        for (const auto& cr : all) {
          py::list one;
          for (const auto& c : cr) one.append(crossing_dict(c));
          out.append(one);
        }
        return out;
      },
      py::arg("families"), py::arg("pmin"), py::arg("pmax"), py::kw_only(), py::arg("threads") = 0,
      py::arg("crossing_rtol") = 1e-12, py::arg("sweep_tol") = 1e-2,
      "imaginary_axis_crossings of every family in one call (families spread over C++ threads): a list of "
      "crossing lists in input order, each equal to the one-by-one call. families: AffineQep / "
      "SmallMotionModel list; pmin, pmax, crossing_rtol, sweep_tol as imaginary_axis_crossings.");

  m.def(
      "imaginary_axis_crossings",
      [](py::handle fam, double pmin, double pmax, int threads, double crossing_rtol, int grid, double sweep_tol,
         const std::optional<wl::RootLocus>& loc) {  // optional: typed 'RootLocus | None' in the stubs
        constexpr const char* w = "imaginary_axis_crossings";
        const wl::AffineQep q = family(fam, w);
        wl::LocusOptions o = locus_options(w, threads, 1.0, "auto");
        o.crossing_rtol = crossing_rtol;
        require(std::isfinite(sweep_tol) && sweep_tol > 0, arg_context(w, "sweep_tol"), "must be finite and > 0, got ",
                sweep_tol);
        o.sweep_tol = sweep_tol;
        require(grid == 0 || grid >= 2, arg_context(w, "grid"), "must be 0 (adaptive sweep) or >= 2 points, got ", grid);
        std::vector<wl::Crossing> cr;
        {
          py::gil_scoped_release release;
          if (loc.has_value()) {
            require(grid == 0, arg_context(w, "grid"), "cannot be combined with 'locus'");
            cr = wl::imaginary_axis_crossings(q, *loc, o);  // (*loc: the RootLocus)
          } else if (grid > 0) {
            require(std::isfinite(pmin) && std::isfinite(pmax) && pmin < pmax, arg_context(w, "pmin"),
                    "must be finite and < pmax, got pmin = ", pmin, ", pmax = ", pmax);
            cr = wl::imaginary_axis_crossings(q, wl::root_locus(q, wl::uniform_grid(pmin, pmax, grid), o), o);
          } else {
            cr = wl::imaginary_axis_crossings(q, pmin, pmax, o);
          }
        }
        py::list out;
        for (const auto& c : cr) out.append(crossing_dict(c));
        return out;
      },
      py::arg("family"), py::arg("pmin"), py::arg("pmax"), py::kw_only(), py::arg("threads") = 0,
      py::arg("crossing_rtol") = 1e-12, py::arg("grid") = 0, py::arg("sweep_tol") = 1e-2,
      py::arg("locus") = py::none(),
      "Every p in [pmin, pmax] where a tracked branch crosses the imaginary axis, bracketed on the "
      "adaptive sweep (tolerance sweep_tol; steps with a sign change of Re z, or two hidden in a cubic "
      "Hermite interpolant, are split) and refined by Newton on the critical eigenvalue (dRe z/dp from "
      "the QEP eigenvalue derivative, bisection safeguard): dicts with p, omega (crossing frequency), "
      "branch, direction, z, dre_dp, multiplicity. grid > 0: bracket on a uniform grid of that many "
      "points instead of the adaptive sweep; locus=L: bracket on the steps of a locus already computed "
      "for this family (e.g. root_locus(family, (pmin, pmax), tol=...); pmin, pmax are then not used).\n\n"
      "family: AffineQep or SmallMotionModel; threads: C++ threads (0: all cores); crossing_rtol: relative "
      "tolerance of the Newton refinement in p.");

  m.def(
      "stable_intervals",
      [](py::handle fam, double pmin, double pmax, int threads, py::handle crossings) {
        constexpr const char* w = "stable_intervals";
        const wl::AffineQep q = family(fam, w);
        const wl::LocusOptions o = locus_options(w, threads, 1.0, "auto");
        // crossings=: the list imaginary_axis_crossings returned (only each entry's p is read)
        std::vector<wl::Crossing> given;
        if (!crossings.is_none()) {
          as_sequence(crossings, w, "crossings", "crossing dicts (as imaginary_axis_crossings returns)");
          std::size_t i = 0;
          for (py::handle c : crossings) {
            py::object pv;
            if (py::isinstance<py::dict>(c) && c.cast<py::dict>().contains("p")) pv = c.cast<py::dict>()["p"];
            bool number = false;
            wl::Crossing cr;
            if (pv && !py::isinstance<py::str>(pv)) {
              try {
                cr.p = pv.cast<double>();
                number = true;
              } catch (const py::cast_error&) {
              }
            }
            require(number, arg_context(w, "crossings"), "entry ", i,
                    " is not a crossing dict with a number 'p' (as imaginary_axis_crossings returns)");
            require(std::isfinite(cr.p), arg_context(w, "crossings"), "entry ", i, " has p = ", cr.p, " (not finite)");
            require(given.empty() || cr.p >= given.back().p, arg_context(w, "crossings"),
                    "must be sorted by p (entry ", i, ": p = ", cr.p, " after ", given.empty() ? 0.0 : given.back().p, ")");
            given.push_back(cr);
            ++i;
          }
        }
        std::vector<wl::StableInterval> iv;
        {
          py::gil_scoped_release release;
          iv = crossings.is_none() ? wl::stable_intervals(q, pmin, pmax, o)
                                   : wl::stable_intervals(q, pmin, pmax, given, o);
        }
        py::list out;
        for (const auto& s : iv) out.append(py::make_tuple(s.lower, s.upper, s.lower_closed, s.upper_closed));
        return out;
      },
      py::arg("family"), py::arg("pmin"), py::arg("pmax"), py::kw_only(), py::arg("threads") = 0,
      py::arg("crossings") = py::none(),
      "The p intervals in [pmin, pmax] where every root of the family (AffineQep or SmallMotionModel) has "
      "Re z < 0: (lower, upper, lower_closed, upper_closed) tuples, from imaginary_axis_crossings on "
      "`threads` C++ threads; crossings=: the list imaginary_axis_crossings already returned for this family "
      "on a range covering [pmin, pmax] (e.g. bracketed on a locus with locus=L: one sweep for the locus, the "
      "crossings and the intervals); only each entry's p is read.");

  m.def(
      "branch_power_fits",
      [](const wl::RootLocus& L, double p_from) {
        py::list out;
        for (const auto& f : wl::branch_power_fits(L, p_from)) out.append(py::make_tuple(f.exponent, f.coefficient, f.residual));
        return out;
      },
      py::arg("locus"), py::arg("p_from"),
      "Per branch of the RootLocus locus, |z| ≈ c p^e fitted over p >= p_from: (exponent, coefficient, "
      "residual) (the fast roots grow like √k).");
}

}  // namespace walker::bindings
