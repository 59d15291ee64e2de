// walker._core.linalg: the quadratic eigenvalue problem Q(z) = z^2 M + z D + K
// (walker/linalg/quadratic_eigen.hpp).
//
// Arguments are converted with the GIL held (shape and dtype checked here, so that the
// message names the Python argument); values (finiteness, sizes relative to each other) are
// validated by the C++ library; the computation runs with the GIL released.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>

#include "bindings.hpp"
#include "walker/error.hpp"
#include "walker/linalg/quadratic_eigen.hpp"

namespace py = pybind11;

namespace walker::bindings {
namespace {

const char* method_name(walker::linalg::QepMethod m) {
  switch (m) {
    case walker::linalg::QepMethod::Companion: return "companion";
    case walker::linalg::QepMethod::QZ: return "qz";
    case walker::linalg::QepMethod::Auto: return "auto";
  }
  return "auto";
}

/// QuadraticEigenSolver for Python: the C++ workspace is not thread-safe, so each Python object
/// carries a mutex (taken after the GIL is released: several threads may share one solver, one
/// computes at a time). Results are returned as copies.
struct Solver {
  explicit Solver(Eigen::Index n) : s(n) {}
  walker::linalg::QuadraticEigenSolver s;
  std::mutex mu;
};

std::string result_repr(const walker::linalg::QepResult& r) {
  std::ostringstream os;
  os << "QepResult(n=" << r.values.size() << ", values=" << repr_array(r.values)
     << ", method='" << method_name(r.method_used) << "', mass_rcond=" << repr_num(r.mass_rcond)
     << ", right=" << repr_array(r.right) << ", left=" << repr_array(r.left) << ")";
  return os.str();
}

}  // namespace

const char* qep_method_name(const walker::linalg::QepResult& r) { return method_name(r.method_used); }

walker::linalg::QepOptions qep_options(const char* where, bool eigenvectors,
                                       bool left_eigenvectors, const std::string& method,
                                       bool scale, bool balance, bool condition_numbers) {
  walker::linalg::QepOptions o;
  o.eigenvectors = eigenvectors;
  o.left_eigenvectors = left_eigenvectors;
  o.scale = scale;
  o.balance = balance;
  o.condition_numbers = condition_numbers;
  if (method == "auto")
    o.method = walker::linalg::QepMethod::Auto;
  else if (method == "companion")
    o.method = walker::linalg::QepMethod::Companion;
  else if (method == "qz")
    o.method = walker::linalg::QepMethod::QZ;
  else
    fail<InvalidArgument>(arg_context(where, "method"),
                          "must be 'auto', 'companion' or 'qz', got '", method, "'");
  return o;
}

void bind_linalg(py::module_& m) {
  namespace wl = walker::linalg;

  py::class_<wl::QepResult>(
      m, "QepResult",
      "Eigenvalues (and optionally eigenvectors) of Q(z) = z^2 M + z D + K.\n\n"
      "values: the 2n eigenvalues, real part descending, ties by |imag| ascending, conjugate\n"
      "pairs adjacent (+imag first, exactly conjugate); infinite eigenvalues (QZ path, M\n"
      "singular) last, as complex(inf, 0). right/left: n x 2n, column j belongs to values[j],\n"
      "unit 2-norm, left satisfies y^H Q(z) = 0 (empty (0, 0) arrays unless requested).\n"
      "backward_error[j] = ||Q(z)v|| / ((|z|^2||M|| + |z|||D|| + ||K||)||v||) (with\n"
      "eigenvectors, else empty); condition[j]: the eigenvalue condition number (needs left and\n"
      "right eigenvectors, else empty). method: 'companion' or 'qz', the path taken.\n"
      "Arrays are read-only views into the result.")
      .def_readonly("values", &wl::QepResult::values, "The 2n eigenvalues (complex; ordered as described above).")
      .def_readonly("right", &wl::QepResult::right, "Right eigenvectors, n x 2n (column j for values[j]), or (0, 0).")
      .def_readonly("left", &wl::QepResult::left, "Left eigenvectors y^H Q(z) = 0, n x 2n, or (0, 0).")
      .def_readonly("backward_error", &wl::QepResult::backward_error,
                    "Normwise backward error of each eigenpair (with eigenvectors, else empty).")
      .def_readonly("condition", &wl::QepResult::condition,
                    "Eigenvalue condition numbers (with left and right eigenvectors, else empty).")
      .def_property_readonly(
          "method", [](const wl::QepResult& r) { return std::string(qep_method_name(r)); },
          "The path taken: 'companion' or 'qz'.")
      .def_readonly("mass_rcond", &wl::QepResult::mass_rcond,
                    "Reciprocal 1-norm condition estimate of M (decides method='auto').")
      .def("__len__", [](const wl::QepResult& r) { return r.values.size(); })
      .def("__repr__", &result_repr);

  m.def(
      "quadratic_eigen",
      [](py::object M, py::object D, py::object K, bool eigenvectors, bool left_eigenvectors,
         const std::string& method, bool scale, bool balance, bool condition_numbers) {
        const Eigen::MatrixXd m_ = as_matrix(M, "quadratic_eigen", "M");
        const Eigen::MatrixXd d_ = as_matrix(D, "quadratic_eigen", "D");
        const Eigen::MatrixXd k_ = as_matrix(K, "quadratic_eigen", "K");
        const wl::QepOptions opts = qep_options("quadratic_eigen", eigenvectors, left_eigenvectors,
                                                method, scale, balance, condition_numbers);
        py::gil_scoped_release release;
        return wl::quadratic_eigen(m_, d_, k_, opts);
      },
      py::arg("M"), py::arg("D"), py::arg("K"), py::kw_only(), py::arg("eigenvectors") = false,
      py::arg("left_eigenvectors") = false, py::arg("method") = "auto", py::arg("scale") = true,
      py::arg("balance") = true, py::arg("condition_numbers") = false,
      "Eigenvalues of the quadratic eigenvalue problem (z^2 M + z D + K) v = 0 for real square\n"
      "n x n M, D, K (general, non-symmetric allowed): a QepResult with 2n eigenvalues.\n\n"
      "method='auto' takes the companion linearisation [[0, E], [-M^-1 K, -M^-1 D]] (balanced,\n"
      "Eigen::EigenSolver) when the reciprocal condition estimate of M exceeds 1e-10, and the QZ\n"
      "algorithm on the pencil [[0, E], [-K, -D]] - z [[E, 0], [0, M]] otherwise; 'companion'\n"
      "/ 'qz' force a path (a singular M needs 'qz' or 'auto'; 'companion' raises\n"
      "NumericalError). scale=True applies Fan-Lin-Van Dooren scaling, balance=True diagonal\n"
      "balancing of the companion matrix. eigenvectors=True adds right eigenvectors and\n"
      "backward errors; left_eigenvectors=True left eigenvectors; condition numbers come with\n"
      "both (or condition_numbers=True, which implies both). Norms are Frobenius norms.\n"
      "Releases the GIL. Bad input (not 2-D, not square, different sizes, NaN/Inf) raises\n"
      "InvalidArgumentError / DimensionError naming 'M', 'D' or 'K'.");

  py::class_<Solver>(
      m, "QuadraticEigenSolver",
      "Reusable QEP workspace for sweeps: set_mass_damping(M, D) once, then\n"
      "compute_stiffness(K) or compute_affine(K0, K1, k) per stiffness (M's LU and M^-1 D are\n"
      "reused); compute(M, D, K) solves one problem. Options as quadratic_eigen. Each call\n"
      "returns a new QepResult. Safe to share between threads (calls are serialised).")
      .def(py::init([](Eigen::Index n) { return std::make_unique<Solver>(n); }), py::arg("n") = 0,
           "Workspace for size n (0: allocate on first use).")
      .def(
          "set_mass_damping",
          [](Solver& self, py::object M, py::object D) {
            const char* where = "QuadraticEigenSolver.set_mass_damping";
            const Eigen::MatrixXd m_ = as_matrix(M, where, "M");
            const Eigen::MatrixXd d_ = as_matrix(D, where, "D");
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(self.mu);
            self.s.set_mass_damping(m_, d_);
          },
          py::arg("M"), py::arg("D"),
          "Store and factorise the n x n mass M and damping D used by compute_stiffness and\n"
          "compute_affine.")
      .def(
          "compute_stiffness",
          [](Solver& self, py::object K, bool eigenvectors, bool left_eigenvectors,
             const std::string& method, bool scale) {
            const char* where = "QuadraticEigenSolver.compute_stiffness";
            const Eigen::MatrixXd k_ = as_matrix(K, where, "K");
            const auto opts = qep_options(where, eigenvectors, left_eigenvectors, method, scale);
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(self.mu);
            return wl::QepResult(self.s.compute_stiffness(k_, opts));
          },
          py::arg("K"), py::kw_only(), py::arg("eigenvectors") = false,
          py::arg("left_eigenvectors") = false, py::arg("method") = "auto",
          py::arg("scale") = true,
          "Solve with the stored M, D and stiffness K (n x n); eigenvectors, left_eigenvectors,\n"
          "method ('auto', 'companion', 'qz') and scale as quadratic_eigen. Returns a QepResult.")
      .def(
          "compute_affine",
          [](Solver& self, py::object K0, py::object K1, double k, bool eigenvectors,
             bool left_eigenvectors, const std::string& method, bool scale) {
            const char* where = "QuadraticEigenSolver.compute_affine";
            const Eigen::MatrixXd k0 = as_matrix(K0, where, "K0");
            const Eigen::MatrixXd k1 = as_matrix(K1, where, "K1");
            const auto opts = qep_options(where, eigenvectors, left_eigenvectors, method, scale);
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(self.mu);
            return wl::QepResult(self.s.compute_affine(k0, k1, k, opts));
          },
          py::arg("K0"), py::arg("K1"), py::arg("k"), py::kw_only(),
          py::arg("eigenvectors") = false, py::arg("left_eigenvectors") = false,
          py::arg("method") = "auto", py::arg("scale") = true,
          "Solve with the stored M, D and K = K0 + k K1 (K0, K1 n x n, k a scalar);\n"
          "eigenvectors, left_eigenvectors, method and scale as quadratic_eigen.")
      .def(
          "compute",
          [](Solver& self, py::object M, py::object D, py::object K, bool eigenvectors,
             bool left_eigenvectors, const std::string& method, bool scale) {
            const char* where = "QuadraticEigenSolver.compute";
            const Eigen::MatrixXd m_ = as_matrix(M, where, "M");
            const Eigen::MatrixXd d_ = as_matrix(D, where, "D");
            const Eigen::MatrixXd k_ = as_matrix(K, where, "K");
            const auto opts = qep_options(where, eigenvectors, left_eigenvectors, method, scale);
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(self.mu);
            return wl::QepResult(self.s.compute(m_, d_, k_, opts));
          },
          py::arg("M"), py::arg("D"), py::arg("K"), py::kw_only(), py::arg("eigenvectors") = false,
          py::arg("left_eigenvectors") = false, py::arg("method") = "auto",
          py::arg("scale") = true,
          "Solve one QEP (z^2 M + z D + K) v = 0 (factorises M; M, D, K n x n, stored for\n"
          "later calls); eigenvectors, left_eigenvectors, method and scale as quadratic_eigen.")
      .def_property_readonly(
          "size",
          [](Solver& self) {
            std::lock_guard<std::mutex> lock(self.mu);
            return self.s.size();
          },
          "n of the stored M, D (0 before set_mass_damping / compute).")
      .def_property_readonly(
          "mass_rcond",
          [](Solver& self) {
            std::lock_guard<std::mutex> lock(self.mu);
            return self.s.mass_rcond();
          },
          "Reciprocal 1-norm condition estimate of the stored M.")
      .def("__repr__", [](Solver& self) {
        std::lock_guard<std::mutex> lock(self.mu);
        return "QuadraticEigenSolver(size=" + std::to_string(self.s.size()) +
               ", mass_rcond=" + repr_num(self.s.size() ? self.s.mass_rcond() : 0.0) + ")";
      });
}

}  // namespace walker::bindings
