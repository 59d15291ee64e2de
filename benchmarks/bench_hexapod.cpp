// benchmarks/bench_hexapod.cpp — the isotropic-leg model's closed decomposition (hexapod.md §5:
// six quartics (3.6) + the redistribution pair (5.1)) against the full 6N+12 = 48-root
// quadratic eigenvalue problem of the same model (N = 6, n = 24), and frequency responses.
//
// Named peer: linalg::QuadraticEigenSolver on the symmetric-form (𝐌, 𝐃, 𝐊(k)) of
// IsotropicModel::to_small_motion_model() — eigenvalues only, workspace reused, M and D
// factorised once (compute_affine: the fastest full-model sweep). Counters:
//   max_relative_error  — max over the optimal-assignment matching of |z_iso − z_qep|/|z_qep|
//                         (checked on every k of the sample; the decomposition is exact);
//   speedup_vs_qep      — (QEP time per k) / (isotropic time per k), both timed in this run.
#include "hexapod_model_util.hpp"

#include <walker/hexapod/characteristic_roots.hpp>
#include <walker/hexapod/frequency_response.hpp>
#include <walker/hexapod/isotropic_model.hpp>
#include <walker/linalg/assignment.hpp>
#include <walker/linalg/quadratic_eigen.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace {

using walker::hexapod::IsotropicLeg;
using walker::hexapod::IsotropicModel;

/// The shared test fixture: random body inertia and feet, moderate isotropic legs.
IsotropicModel make_model(int N, unsigned seed = 2024) {
  std::mt19937 g(seed);
  return walker_test::random_isotropic_model(g, N, walker_test::moderate_leg());
}

std::vector<double> gains(int count) {
  std::vector<double> k(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) k[static_cast<std::size_t>(i)] = 10.0 * i;  // 0 .. 10(count-1)
  return k;
}

/// Max relative matching error between two root sets (optimal assignment).
double match_error(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const Eigen::Index n = a.size();
  Eigen::MatrixXd cost(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) cost(i, j) = std::norm(a[i] - b[j]);
  const auto perm = walker::linalg::optimal_assignment(cost);
  double w = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto j = perm[static_cast<std::size_t>(i)];
    w = std::max(w, std::abs(a[i] - b[j]) / std::abs(b[j]));
  }
  return w;
}

template <class F>
double seconds_per_call(F&& f, int reps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) f(r);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count() / reps;
}

void BM_IsotropicRoots(benchmark::State& st) {
  const int N = static_cast<int>(st.range(0));
  const IsotropicModel model = make_model(N);
  const auto ks = gains(64);
  Eigen::VectorXcd out(model.num_roots());
  std::size_t i = 0;
  for (auto _ : st) {
    model.roots(ks[i], out);
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) & 63;
  }
  // the peer, timed in the same run, and the accuracy of the decomposition against it
  const auto smm = model.to_small_motion_model();
  const auto M = smm.mass_matrix(walker::hexapod::Form::Symmetric);
  const auto sys0 = smm.matrices(0.0);
  const auto Ks = smm.stiffness(walker::hexapod::Form::Symmetric);
  walker::linalg::QuadraticEigenSolver qep(smm.dimension());
  qep.set_mass_damping(M, sys0.D);
  double err = 0;
  for (double k : ks) {
    model.roots(k, out);
    err = std::max(err, match_error(out, qep.compute_affine(Ks.K0, Ks.K1, k).values));
  }
  const double t_qep = seconds_per_call(
      [&](int r) {
        benchmark::DoNotOptimize(qep.compute_affine(Ks.K0, Ks.K1, ks[r & 63]).values.data());
      },
      200);
  const double t_iso = seconds_per_call(
      [&](int r) {
        model.roots(ks[r & 63], out);
        benchmark::DoNotOptimize(out.data());
      },
      20000);
  st.counters["max_relative_error"] = err;
  st.counters["speedup_vs_qep"] = t_qep / t_iso;
}

void BM_FullQepAffine(benchmark::State& st) {  // the peer: eigenvalues only, M and D reused
  const int N = static_cast<int>(st.range(0));
  const auto smm = make_model(N).to_small_motion_model();
  const auto Ks = smm.stiffness(walker::hexapod::Form::Symmetric);
  const auto sys0 = smm.matrices(0.0);
  walker::linalg::QuadraticEigenSolver qep(smm.dimension());
  qep.set_mass_damping(sys0.M, sys0.D);
  const auto ks = gains(64);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(qep.compute_affine(Ks.K0, Ks.K1, ks[i]).values.data());
    i = (i + 1) & 63;
  }
}

void BM_CharacteristicRoots(benchmark::State& st) {  // the allocating one-shot full solve
  const int N = static_cast<int>(st.range(0));
  const auto smm = make_model(N).to_small_motion_model();
  const auto ks = gains(64);
  std::size_t i = 0;
  for (auto _ : st) {
    auto r = walker::hexapod::characteristic_roots(smm, ks[i]);
    benchmark::DoNotOptimize(r.qep.values.data());
    i = (i + 1) & 63;
  }
}

void BM_IsotropicIsStable(benchmark::State& st) {  // exact Routh–Sturm tests, 6 quartics + pair
  const IsotropicModel model = make_model(6);
  const auto ks = gains(64);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(model.is_stable(ks[i]));
    i = (i + 1) & 63;
  }
}

Eigen::VectorXd omegas(int n) {
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w[i] = 0.01 * std::pow(5e4, static_cast<double>(i) / (n - 1));
  return w;
}

void BM_FrequencyResponse200(benchmark::State& st) {  // n = 24, 18 inputs, 200 ω
  const int N = static_cast<int>(st.range(0));
  const auto smm = make_model(N).to_small_motion_model();
  const Eigen::VectorXd w = omegas(200);
  for (auto _ : st) {
    auto fr = walker::hexapod::frequency_response(smm, 100.0, w);
    benchmark::DoNotOptimize(fr.H.data());
  }
  st.SetItemsProcessed(st.iterations() * w.size());
}

void BM_ModeResponse200(benchmark::State& st) {  // (3.8) closed 2×2 form, six modes, 200 ω
  const IsotropicModel model = make_model(6);
  const Eigen::VectorXd w = omegas(200);
  for (auto _ : st) {
    auto X = walker::hexapod::mode_response(model, 100.0, w);
    benchmark::DoNotOptimize(X.data());
  }
  st.SetItemsProcessed(st.iterations() * w.size());
}

void BM_ModeResponseFull200(benchmark::State& st) {  // §5.6 check through the full model
  const IsotropicModel model = make_model(6);
  const Eigen::VectorXd w = omegas(200);
  for (auto _ : st) {
    auto X = walker::hexapod::mode_response_full(model, 100.0, w);
    benchmark::DoNotOptimize(X.data());
  }
  st.SetItemsProcessed(st.iterations() * w.size());
}

}  // namespace

BENCHMARK(BM_IsotropicRoots)->Arg(3)->Arg(6);
BENCHMARK(BM_FullQepAffine)->Arg(3)->Arg(6);
BENCHMARK(BM_CharacteristicRoots)->Arg(6);
BENCHMARK(BM_IsotropicIsStable);
BENCHMARK(BM_FrequencyResponse200)->Arg(3)->Arg(6);
BENCHMARK(BM_ModeResponse200);
BENCHMARK(BM_ModeResponseFull200);

BENCHMARK_MAIN();
