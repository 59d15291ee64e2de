// benchmarks/bench_poly.cpp — speed AND accuracy of walker::poly root finding.
// Every benchmark reports `max_backward_error` (in units of eps): the max over the sample
// of the per-root normwise backward error |p(z)| / sum |c_i||z|^i, evaluated in long double.
#include <walker/poly.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

namespace {

using namespace walker::poly;
constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<Eigen::VectorXd> sample(int n, int count, unsigned seed = 12345) {
  std::mt19937 g(seed);
  std::normal_distribution<double> N;
  std::vector<Eigen::VectorXd> s(static_cast<std::size_t>(count));
  for (auto& c : s) {
    c.resize(n + 1);
    for (int i = 0; i <= n; ++i) c[i] = N(g);
  }
  return s;
}

double backward_error(const Eigen::VectorXd& c, std::complex<double> z) {
  using cld = std::complex<long double>;
  cld zz(z.real(), z.imag());
  bool rev = std::abs(zz) > 1;
  if (rev) zz = cld(1) / zz;
  cld y = 0;
  long double s = 0;
  const long double az = std::abs(zz);
  const Eigen::Index n = c.size() - 1;
  for (Eigen::Index k = 0; k <= n; ++k) {
    const long double ck = static_cast<long double>(rev ? c[k] : c[n - k]);
    y = y * zz + ck;
    s = s * az + std::abs(ck);
  }
  return static_cast<double>(std::abs(y) / s);
}

template <class Solve>
double max_backward(const std::vector<Eigen::VectorXd>& s, Solve solve) {
  double w = 0;
  for (const auto& c : s) {
    const Eigen::VectorXcd r = solve(c);
    for (Eigen::Index i = 0; i < r.size(); ++i) w = std::max(w, backward_error(c, r[i]));
  }
  return w / kEps;
}

void roots_solver(benchmark::State& st, int n, bool closed_form) {
  const auto s = sample(n, 1024);
  RootSolver<double> solver(n);
  solver.set_closed_form_start(closed_form);
  Eigen::VectorXcd out(n);
  Eigen::VectorXd bound(n);
  std::size_t i = 0;
  for (auto _ : st) {
    solver.solve(s[i], out, bound);
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) & 1023;
  }
  st.counters["max_backward_error"] = max_backward(s, [&](const Eigen::VectorXd& c) {
    solver.solve(c, out, bound);
    return Eigen::VectorXcd(out);
  });
}

void BM_RootsQuartic(benchmark::State& st) { roots_solver(st, 4, true); }
void BM_RootsQuarticGenericStart(benchmark::State& st) { roots_solver(st, 4, false); }
void BM_RootsDeg12(benchmark::State& st) { roots_solver(st, 12, true); }
void BM_RootsDeg48(benchmark::State& st) { roots_solver(st, 48, true); }

void BM_RootsFreeFunctionQuartic(benchmark::State& st) {  // roots(): allocates per call
  const auto s = sample(4, 1024);
  std::vector<Polynomial<double>> ps;
  for (const auto& c : s) ps.emplace_back(c);
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = roots(ps[i]);
    benchmark::DoNotOptimize(r.values.data());
    i = (i + 1) & 1023;
  }
}

void BM_RootsBatch100kQuartics(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  const int rows = 100000;
  const auto s = sample(4, rows, 777);
  RowMatrixXd m(rows, 5);
  for (int i = 0; i < rows; ++i) m.row(i) = s[static_cast<std::size_t>(i)].reverse().transpose();
  RowMatrixXcd r;
  for (auto _ : st) {
    r = roots_batch(m, threads);
    benchmark::DoNotOptimize(r.data());
  }
  st.SetItemsProcessed(st.iterations() * rows);
  double w = 0;
  for (int i = 0; i < rows; i += 97)
    for (int j = 0; j < 4; ++j) w = std::max(w, backward_error(s[static_cast<std::size_t>(i)], r(i, j)));
  st.counters["max_backward_error"] = w / kEps;
}

// In-process peer: eigenvalues of the companion matrix (what numpy.roots does).
Eigen::VectorXcd companion_roots(const Eigen::VectorXd& c) {
  const Eigen::Index n = c.size() - 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) C(0, j) = -c[n - 1 - j] / c[n];
  for (Eigen::Index i = 1; i < n; ++i) C(i, i - 1) = 1;
  Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
  return es.eigenvalues();
}

void BM_EigenCompanion(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const auto s = sample(n, 1024);
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = companion_roots(s[i]);
    benchmark::DoNotOptimize(r.data());
    i = (i + 1) & 1023;
  }
  st.counters["max_backward_error"] = max_backward(s, companion_roots);
}

}  // namespace

BENCHMARK(BM_RootsQuartic);
BENCHMARK(BM_RootsQuarticGenericStart);
BENCHMARK(BM_RootsFreeFunctionQuartic);
BENCHMARK(BM_RootsDeg12);
BENCHMARK(BM_RootsDeg48);
BENCHMARK(BM_RootsBatch100kQuartics)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EigenCompanion)->Arg(4)->Arg(12)->Arg(48);

BENCHMARK_MAIN();
