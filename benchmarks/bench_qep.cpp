// benchmarks/bench_qep.cpp — speed (and accuracy) of walker::linalg::quadratic_eigen on a
// 24-DOF model (48 roots), K = K0 + k K1 over a sample of gains k. The model is the file named
// by the environment variable WALKER_BENCH_MODEL when set (written by
// `bench_hexapod.py --write-model FILE`: the six-leg hexapod model and the gains whose
// companions that script hands to numpy — so C++ and numpy solve the same matrices), else a
// built-in hexapod-shaped one: M SPD with cond ~2, K0 SPD, D = 0.02 K0 + 0.01 M plus a skew
// part, K1 non-symmetric; 64 gains, fixed seed.
//
// Peer (same run, same data): Eigen::EigenSolver<MatrixXd>(C, false) on the prebuilt plain
// companion C = [[0, E], [-M^{-1}K, -M^{-1}D]] (what one writes by hand). Target: our
// assembly + roots (BM_QepSolverAffine) within 1.1x of BM_PeerEigenSolver.
// Counters: max_backward_error in units of eps (eigenpair backward error for the vector
// benchmarks; sigma_min(Q(z)) / (|z|^2||M|| + |z|||D|| + ||K||) for the eigenvalue ones).
#include <walker/linalg.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <vector>

namespace {

using Eigen::MatrixXd;
using walker::linalg::QepOptions;
using walker::linalg::QuadraticEigenSolver;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kN = 24;

struct Model {
  MatrixXd M, D, K0, K1;
  std::vector<double> k;
  std::vector<MatrixXd> K;  // K0 + k K1
  std::vector<MatrixXd> C;  // plain companion matrices (the peer's input)
};

MatrixXd randn(std::mt19937& g, int r, int c) {
  std::normal_distribution<double> N;
  MatrixXd m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = N(g);
  return m;
}

MatrixXd spd(std::mt19937& g, int n, double lo, double hi) {
  std::uniform_real_distribution<double> U(std::log(lo), std::log(hi));
  Eigen::HouseholderQR<MatrixXd> qr(randn(g, n, n));
  const MatrixXd Q = qr.householderQ() * MatrixXd::Identity(n, n);
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = std::exp(U(g));
  return Q * d.asDiagonal() * Q.transpose();
}

MatrixXd companion(const MatrixXd& M, const MatrixXd& D, const MatrixXd& K) {
  const Eigen::Index n = M.rows();
  MatrixXd C = MatrixXd::Zero(2 * n, 2 * n);
  Eigen::PartialPivLU<MatrixXd> lu(M);
  C.topRightCorner(n, n).setIdentity();
  C.bottomLeftCorner(n, n) = -lu.solve(K);
  C.bottomRightCorner(n, n) = -lu.solve(D);
  return C;
}

/// WALKER_BENCH_MODEL's format: int64 n, then M, D, K0, K1 (n × n float64, column-major),
/// int64 count, count gains (float64).
bool read_model(const char* path, Model& r) {
  std::ifstream f(path, std::ios::binary);
  std::int64_t n = 0, count = 0;
  auto read = [&f](void* p, std::size_t bytes) {
    return static_cast<bool>(f.read(static_cast<char*>(p), static_cast<std::streamsize>(bytes)));
  };
  if (!read(&n, sizeof n) || n != kN) return false;
  for (MatrixXd* X : {&r.M, &r.D, &r.K0, &r.K1}) {
    X->resize(kN, kN);
    if (!read(X->data(), sizeof(double) * kN * kN)) return false;
  }
  if (!read(&count, sizeof count) || count < 8 || count > 100000) return false;
  r.k.resize(static_cast<std::size_t>(count));
  return read(r.k.data(), sizeof(double) * r.k.size());
}

const Model& model() {
  static const Model m = [] {
    Model r;
    if (const char* path = std::getenv("WALKER_BENCH_MODEL")) {
      if (!read_model(path, r)) {
        std::fprintf(stderr, "bench_qep: cannot read a %d-DOF model from WALKER_BENCH_MODEL=%s\n",
                     kN, path);
        std::exit(2);
      }
      for (double k : r.k) {
        r.K.push_back(r.K0 + k * r.K1);
        r.C.push_back(companion(r.M, r.D, r.K.back()));
      }
      return r;
    }
    constexpr int kGains = 64;
    std::mt19937 g(2024);
    r.M = 10.0 * spd(g, kN, 1.0, 2.0);
    r.K0 = spd(g, kN, 1e3, 1e6);
    const MatrixXd S = randn(g, kN, kN);
    r.D = 0.02 * r.K0 + 0.01 * r.M + 5.0 * (S - S.transpose());
    r.K1 = 1e3 * randn(g, kN, kN);
    for (int i = 0; i < kGains; ++i) {
      const double k = -2.0 + 4.0 * i / (kGains - 1);
      r.k.push_back(k);
      r.K.push_back(r.K0 + k * r.K1);
      r.C.push_back(companion(r.M, r.D, r.K.back()));
    }
    return r;
  }();
  return m;
}

/// The sample gain the accuracy counters are evaluated at.
std::size_t k7() { return 7 % model().k.size(); }

// Max over the roots of sigma_min(Q(z)) / (|z|^2||M|| + |z|||D|| + ||K||), in eps.
double eigenvalue_backward_error(const MatrixXd& M, const MatrixXd& D, const MatrixXd& K,
                                 const Eigen::VectorXcd& z) {
  double w = 0;
  for (Eigen::Index j = 0; j < z.size(); ++j) {
    const std::complex<double> s = z[j];
    const Eigen::MatrixXcd Q = (s * s) * M.cast<std::complex<double>>() +
                               s * D.cast<std::complex<double>>() + K.cast<std::complex<double>>();
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(Q);
    const double a = std::abs(s);
    w = std::max(w, svd.singularValues()(Q.rows() - 1) / (a * a * M.norm() + a * D.norm() + K.norm()));
  }
  return w / kEps;
}

void BM_QuadraticEigenFree(benchmark::State& st) {  // quadratic_eigen(): allocates per call
  const Model& m = model();
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = walker::linalg::quadratic_eigen(m.M, m.D, m.K[i]);
    benchmark::DoNotOptimize(r.values.data());
    i = (i + 1) % m.k.size();
  }
  const auto r = walker::linalg::quadratic_eigen(m.M, m.D, m.K[k7()]);
  st.counters["max_backward_error"] = eigenvalue_backward_error(m.M, m.D, m.K[k7()], r.values);
}

void BM_QepSolverCompute(benchmark::State& st) {  // reuse, M factorised every call
  const Model& m = model();
  QuadraticEigenSolver s(kN);
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& r = s.compute(m.M, m.D, m.K[i]);
    benchmark::DoNotOptimize(r.values.data());
    i = (i + 1) % m.k.size();
  }
}

/// compute_affine over the gain sample (a sweep: M's LU and M^{-1}D reused) with options `o`.
/// Counter max_backward_error (in eps): from the solver's own per-root estimates when it
/// computes vectors, else the smallest singular value of Q(z) at k[7].
void affine_sweep(benchmark::State& st, const QepOptions& o) {
  const Model& m = model();
  QuadraticEigenSolver s(kN);
  s.set_mass_damping(m.M, m.D);
  const bool vectors = o.eigenvectors || o.condition_numbers;
  std::size_t i = 0;
  double w = 0;
  for (auto _ : st) {
    const auto& r = s.compute_affine(m.K0, m.K1, m.k[i], o);
    benchmark::DoNotOptimize(r.values.data());
    if (vectors) w = std::max(w, r.backward_error.maxCoeff());
    i = (i + 1) % m.k.size();
  }
  st.counters["max_backward_error"] =
      vectors ? w / kEps
              : eigenvalue_backward_error(m.M, m.D, m.K[k7()],
                                          s.compute_affine(m.K0, m.K1, m.k[k7()], o).values);
}

QepOptions options(bool balance, walker::linalg::QepMethod method, bool vectors,
                   bool condition_numbers) {
  QepOptions o;
  o.balance = balance;
  o.method = method;
  o.eigenvectors = vectors;
  o.condition_numbers = condition_numbers;  // right + left vectors
  return o;
}

using walker::linalg::QepMethod;
void BM_QepSolverAffine(benchmark::State& st) {
  affine_sweep(st, options(true, QepMethod::Auto, false, false));
}
void BM_QepSolverAffineNoBalance(benchmark::State& st) {
  affine_sweep(st, options(false, QepMethod::Auto, false, false));
}
void BM_QepSolverQZ(benchmark::State& st) {
  affine_sweep(st, options(true, QepMethod::QZ, false, false));
}
void BM_QepSolverRightVectors(benchmark::State& st) {
  affine_sweep(st, options(true, QepMethod::Auto, true, false));
}
void BM_QepSolverVectors(benchmark::State& st) {
  affine_sweep(st, options(true, QepMethod::Auto, false, true));
}

// The peer: a fresh EigenSolver on the prebuilt plain companion.
void BM_PeerEigenSolver(benchmark::State& st) {
  const Model& m = model();
  std::size_t i = 0;
  for (auto _ : st) {
    Eigen::EigenSolver<MatrixXd> es(m.C[i], false);
    benchmark::DoNotOptimize(es.eigenvalues().data());
    i = (i + 1) % m.k.size();
  }
  Eigen::EigenSolver<MatrixXd> es(m.C[k7()], false);
  st.counters["max_backward_error"] = eigenvalue_backward_error(m.M, m.D, m.K[k7()], es.eigenvalues());
}

// The peer with a reused EigenSolver object (no allocation).
void BM_PeerEigenSolverReused(benchmark::State& st) {
  const Model& m = model();
  Eigen::EigenSolver<MatrixXd> es(2 * kN);
  std::size_t i = 0;
  for (auto _ : st) {
    es.compute(m.C[i], false);
    benchmark::DoNotOptimize(es.eigenvalues().data());
    i = (i + 1) % m.k.size();
  }
}

// Companion assembly alone, as QuadraticEigenSolver::compute_affine does it (K = K0 + kK1,
// M^{-1}K from the stored LU, fill, balancing), without the eigenvalues.
void BM_CompanionAssembly(benchmark::State& st) {
  const Model& m = model();
  Eigen::PartialPivLU<MatrixXd> lu(m.M);
  const MatrixXd MinvD = lu.solve(m.D);
  MatrixXd K(kN, kN), C(2 * kN, 2 * kN);
  Eigen::VectorXd d(2 * kN);
  std::size_t i = 0;
  for (auto _ : st) {
    K = m.K0 + m.k[i] * m.K1;
    const double gamma = std::exp2(std::round(std::log2(std::sqrt(K.norm() / m.M.norm()))));
    C.topLeftCorner(kN, kN).setZero();
    C.topRightCorner(kN, kN).setIdentity();
    C.bottomLeftCorner(kN, kN).noalias() = lu.solve(K);
    C.bottomLeftCorner(kN, kN) *= -1.0 / (gamma * gamma);
    C.bottomRightCorner(kN, kN) = (-1.0 / gamma) * MinvD;
    d.setOnes();
    walker::linalg::detail::balance(C, d);
    benchmark::DoNotOptimize(C.data());
    i = (i + 1) % m.k.size();
  }
}

// Balancing alone (on the scaled companion).
void BM_BalanceAlone(benchmark::State& st) {
  const Model& m = model();
  MatrixXd C(2 * kN, 2 * kN);
  Eigen::VectorXd d(2 * kN);
  std::size_t i = 0;
  for (auto _ : st) {
    C = m.C[i];
    d.setOnes();
    walker::linalg::detail::balance(C, d);
    benchmark::DoNotOptimize(C.data());
    i = (i + 1) % m.k.size();
  }
}

}  // namespace

BENCHMARK(BM_PeerEigenSolver)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PeerEigenSolverReused)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadraticEigenFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QepSolverCompute)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QepSolverAffine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QepSolverAffineNoBalance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QepSolverQZ)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QepSolverRightVectors)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QepSolverVectors)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CompanionAssembly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BalanceAlone)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
