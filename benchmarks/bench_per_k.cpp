// benchmarks/bench_per_k.cpp — the per-gain eigenvalue solve of a root-locus sweep, and the two
// routes to a faster one, measured side by side on the same matrices:
//
//  (a) the structure: legs couple only through the body, so Q(z) = z²M + zD + K(k) is
//      block-arrow (a 6 x 6 body block, one 3 x 3 block per leg, 6 x 3 / 3 x 6 couplings).
//      With the Schur complement S(z) = Q_bb − Σ_i Q_bi Q_ii⁻¹ Q_ib,
//         det Q = det S · Π_i det Q_ii,   tr(Q⁻¹Q') = tr(S⁻¹S') + Σ_i tr(Q_ii⁻¹Q_ii'),
//      so the Newton correction 1 / (det Q)'/det Q costs O(N) small blocks. An Ehrlich–Aberth
//      iteration on det Q, warm-started from the previous gain's roots, refines all 2n roots
//      simultaneously (BM_ArrowAberthStep); BM_ArrowNewtonCorrection is one evaluation,
//      BM_DenseNewtonCorrection the same number from a dense complex LU of Q(z).
//  (b) a small dense Hessenberg-QR: where the dense time goes, Hessenberg reduction
//      (BM_HessenbergReduction) against the whole eigenvalues-only solve.
//
// Peers in the same run: Eigen::EigenSolver on the companion (eigenvalues only) and walker's
// QuadraticEigenSolver::compute_affine (eigenvalues only: the sweep's per-gain solve).
// Models: the MSU hexapod (six legs, n = 24, 48 roots: section-5 machine at reach 0.17 m,
// depth 0.14 m, tau = 0.6 s), and a random 14-leg model (n = 48, 96 roots). Gains: a 10^4-point
// grid on [0, 1000] (the grid benchmark's), cycled.
// Counters: evals_per_gain (Newton-correction evaluations per gain step), max_rel_dev (largest
// |z_aberth − z_dense| / |z_dense| over the roots, each matched to its nearest dense root),
// mismatched (dense roots no Aberth root converged to: the warm start's tracking failures).
#include <walker/hexapod.hpp>
#include <walker/linalg.hpp>
#include <walker/locus.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "hexapod_model_util.hpp"

namespace {

using Eigen::MatrixXd;
using cd = std::complex<double>;
using M3c = Eigen::Matrix<cd, 3, 3>;
using M6c = Eigen::Matrix<cd, 6, 6>;
using M36c = Eigen::Matrix<cd, 3, 6>;
using M63c = Eigen::Matrix<cd, 6, 3>;

/// One model as an affine family M, D, K0 + k K1, its gain grid and the dense roots per gain.
struct Case {
  MatrixXd M, D, K0, K1;
  std::vector<double> k;
  std::vector<Eigen::VectorXcd> roots;  // walker's dense eigenvalues at every grid gain
  std::vector<MatrixXd> C;              // plain companion [[0, E], [-M⁻¹K, -M⁻¹D]] per gain
};

/// Q(z) = z²M + zD + K in arrow blocks (body 6, legs 3 each), real coefficient blocks.
struct Arrow {
  int legs = 0;
  Eigen::Matrix<double, 6, 6> Mb, Db, Kb0, Kb1;
  std::vector<Eigen::Matrix3d> Ml, Dl, Kl0, Kl1;
  std::vector<Eigen::Matrix<double, 6, 3>> Mbl, Dbl, Kbl0, Kbl1;
  std::vector<Eigen::Matrix<double, 3, 6>> Mlb, Dlb, Klb0, Klb1;
};

Arrow arrow_of(const Case& c) {
  const Eigen::Index n = c.M.rows();
  Arrow a;
  a.legs = static_cast<int>((n - 6) / 3);
  // the pattern must be arrow: leg blocks couple to nothing but the body
  for (const MatrixXd* X : {&c.M, &c.D, &c.K0, &c.K1})
    for (int i = 0; i < a.legs; ++i)
      for (int j = 0; j < a.legs; ++j)
        if (i != j && X->block(6 + 3 * i, 6 + 3 * j, 3, 3).cwiseAbs().maxCoeff() != 0.0) {
          std::fprintf(stderr, "bench_per_k: the model is not block-arrow\n");
          std::exit(2);
        }
  a.Mb = c.M.topLeftCorner(6, 6);
  a.Db = c.D.topLeftCorner(6, 6);
  a.Kb0 = c.K0.topLeftCorner(6, 6);
  a.Kb1 = c.K1.topLeftCorner(6, 6);
  for (int i = 0; i < a.legs; ++i) {
    const Eigen::Index o = 6 + 3 * i;
    a.Ml.push_back(c.M.block(o, o, 3, 3));
    a.Dl.push_back(c.D.block(o, o, 3, 3));
    a.Kl0.push_back(c.K0.block(o, o, 3, 3));
    a.Kl1.push_back(c.K1.block(o, o, 3, 3));
    a.Mbl.push_back(c.M.block(0, o, 6, 3));
    a.Dbl.push_back(c.D.block(0, o, 6, 3));
    a.Kbl0.push_back(c.K0.block(0, o, 6, 3));
    a.Kbl1.push_back(c.K1.block(0, o, 6, 3));
    a.Mlb.push_back(c.M.block(o, 0, 3, 6));
    a.Dlb.push_back(c.D.block(o, 0, 3, 6));
    a.Klb0.push_back(c.K0.block(o, 0, 3, 6));
    a.Klb1.push_back(c.K1.block(o, 0, 3, 6));
  }
  return a;
}

/// tr(Q(z)⁻¹ Q'(z)) = (det Q)'/det Q at gain k, through the Schur complement on the body block.
cd arrow_log_derivative(const Arrow& a, double k, cd z) {
  const cd z2 = z * z, dz = 2.0 * z;
  M6c S = z2 * a.Mb.cast<cd>() + z * a.Db.cast<cd>() + (a.Kb0 + k * a.Kb1).cast<cd>();
  M6c Sp = dz * a.Mb.cast<cd>() + a.Db.cast<cd>();
  cd tr = 0;
  for (int i = 0; i < a.legs; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const M3c L = z2 * a.Ml[ii].cast<cd>() + z * a.Dl[ii].cast<cd>() + (a.Kl0[ii] + k * a.Kl1[ii]).cast<cd>();
    const M3c Lp = dz * a.Ml[ii].cast<cd>() + a.Dl[ii].cast<cd>();
    const M36c R = z2 * a.Mlb[ii].cast<cd>() + z * a.Dlb[ii].cast<cd>() + (a.Klb0[ii] + k * a.Klb1[ii]).cast<cd>();
    const M36c Rp = dz * a.Mlb[ii].cast<cd>() + a.Dlb[ii].cast<cd>();
    const M63c C = z2 * a.Mbl[ii].cast<cd>() + z * a.Dbl[ii].cast<cd>() + (a.Kbl0[ii] + k * a.Kbl1[ii]).cast<cd>();
    const M63c Cp = dz * a.Mbl[ii].cast<cd>() + a.Dbl[ii].cast<cd>();
    const M3c Li = L.inverse();
    const M36c X = Li * R;
    const M3c W = Li * Lp;
    S.noalias() -= C * X;
    Sp.noalias() -= C * (Li * Rp - W * X) + Cp * X;
    tr += W.trace();
  }
  const Eigen::PartialPivLU<M6c> lu(S);
  return tr + lu.solve(Sp).trace();
}

/// The same from a dense complex LU of Q(z) (n x n): tr(Q⁻¹Q').
cd dense_log_derivative(const Case& c, double k, cd z, Eigen::MatrixXcd& Q, Eigen::MatrixXcd& Qp) {
  Q = (z * z) * c.M.cast<cd>() + z * c.D.cast<cd>() + (c.K0 + k * c.K1).cast<cd>();
  Qp = (2.0 * z) * c.M.cast<cd>() + c.D.cast<cd>();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Q);
  return lu.solve(Qp).trace();
}

/// Ehrlich–Aberth on det Q(z; k) from the starting values z (in place, Gauss–Seidel sweeps)
/// until every correction is below 1e-12 |z| (the dense solve's accuracy on these roots);
/// returns the number of Newton-correction evaluations (50 sweeps at most).
int aberth(const Arrow& a, double k, Eigen::VectorXcd& z, std::vector<char>& done) {
  const Eigen::Index m = z.size();
  std::fill(done.begin(), done.end(), 0);
  int evals = 0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool all = true;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (done[static_cast<std::size_t>(j)]) continue;
      const cd N = 1.0 / arrow_log_derivative(a, k, z[j]);
      ++evals;
      cd s = 0;
      for (Eigen::Index l = 0; l < m; ++l)
        if (l != j) s += 1.0 / (z[j] - z[l]);
      const cd w = N / (1.0 - N * s);
      z[j] -= w;
      if (std::abs(w) <= 1e-12 * std::abs(z[j]))
        done[static_cast<std::size_t>(j)] = 1;
      else
        all = false;
    }
    if (all) break;
  }
  return evals;
}

Case make_case(const walker::hexapod::SmallMotionModel& model) {
  Case c;
  c.M = model.mass_matrix();
  c.D = model.damping_matrix();
  const walker::hexapod::AffineStiffness ks = model.stiffness();
  c.K0 = ks.K0;
  c.K1 = ks.K1;
  const Eigen::Index n = c.M.rows();
  walker::linalg::QuadraticEigenSolver s(n);
  s.set_mass_damping(c.M, c.D);
  constexpr int kGrid = 10000;
  const Eigen::PartialPivLU<MatrixXd> lu(c.M);
  const MatrixXd MinvD = lu.solve(c.D);
  for (int i = 0; i < kGrid; ++i) {
    const double k = 1000.0 * i / (kGrid - 1);
    c.k.push_back(k);
    c.roots.push_back(s.compute_affine(c.K0, c.K1, k).values);
    if (i < 64) {  // the companion peer cycles through the first 64 gains
      MatrixXd C = MatrixXd::Zero(2 * n, 2 * n);
      C.topRightCorner(n, n).setIdentity();
      C.bottomLeftCorner(n, n) = -lu.solve(c.K0 + k * c.K1);
      C.bottomRightCorner(n, n) = -MinvD;
      c.C.push_back(C);
    }
  }
  return c;
}

const Case& msu() {
  static const Case c = [] {
    const auto h = walker::hexapod::msu_hexapod();
    return make_case(walker::hexapod::build_model(h, 0.17, 0.14, {0, 1, 2, 3, 4, 5}).model);
  }();
  return c;
}

/// 14 random legs around a random body: n = 6 + 42 = 48, 96 roots.
const Case& fourteen_legs() {
  static const Case c = [] {
    std::mt19937 g(96);
    walker_test::RandomModelSpec spec;
    walker_test::ModelData d = walker_test::random_model_data(g, spec);
    std::uniform_real_distribution<double> U(-1, 1);
    while (d.legs.size() < 14) {
      walker::hexapod::Leg leg = d.legs[d.legs.size() % 6];
      leg.r += Eigen::Vector3d(0.1 * U(g), 0.1 * U(g), 0.02 * U(g));
      leg.C = walker_test::random_spd3(g, 10, 100);
      leg.B = walker_test::random_spd3(g, 0.5, 5);
      d.legs.push_back(leg);
    }
    return make_case(d.build());
  }();
  return c;
}

const Case& pick(const benchmark::State& st) { return st.range(0) == 48 ? msu() : fourteen_legs(); }

void BM_WalkerQepValues(benchmark::State& st) {  // the sweep's per-gain solve
  const Case& c = pick(st);
  walker::linalg::QuadraticEigenSolver s(c.M.rows());
  s.set_mass_damping(c.M, c.D);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.compute_affine(c.K0, c.K1, c.k[i]).values.data());
    i = (i + 97) % c.k.size();
  }
}

void BM_EigenSolverCompanion(benchmark::State& st) {  // the peer: EigenSolver, values only
  const Case& c = pick(st);
  Eigen::EigenSolver<MatrixXd> es(c.C[0].rows());
  std::size_t i = 0;
  for (auto _ : st) {
    es.compute(c.C[i], false);
    benchmark::DoNotOptimize(es.eigenvalues().data());
    i = (i + 1) % c.C.size();
  }
}

void BM_HessenbergReduction(benchmark::State& st) {  // route (b): the reduction alone
  const Case& c = pick(st);
  Eigen::HessenbergDecomposition<MatrixXd> hd(c.C[0].rows());
  std::size_t i = 0;
  for (auto _ : st) {
    hd.compute(c.C[i]);
    benchmark::DoNotOptimize(hd.packedMatrix().data());
    i = (i + 1) % c.C.size();
  }
  const double n = static_cast<double>(c.C[0].rows());
  st.counters["flops"] = benchmark::Counter(10.0 / 3.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ArrowNewtonCorrection(benchmark::State& st) {  // route (a): one structured evaluation
  const Case& c = pick(st);
  const Arrow a = arrow_of(c);
  std::size_t i = 0;
  for (auto _ : st) {
    const Eigen::VectorXcd& z = c.roots[100];
    benchmark::DoNotOptimize(arrow_log_derivative(a, c.k[100], z[static_cast<Eigen::Index>(i)] * 1.001));
    i = (i + 1) % static_cast<std::size_t>(z.size());
  }
  // the structured number equals the dense one (relative)
  Eigen::MatrixXcd Q, Qp;
  double dev = 0;
  for (Eigen::Index j = 0; j < c.roots[100].size(); ++j) {
    const cd z = c.roots[100][j] * 1.001;
    const cd x = arrow_log_derivative(a, c.k[100], z), y = dense_log_derivative(c, c.k[100], z, Q, Qp);
    dev = std::max(dev, std::abs(x - y) / std::abs(y));
  }
  st.counters["max_rel_dev_vs_dense"] = dev;
}

void BM_DenseNewtonCorrection(benchmark::State& st) {  // the same from a dense complex LU
  const Case& c = pick(st);
  Eigen::MatrixXcd Q, Qp;
  std::size_t i = 0;
  for (auto _ : st) {
    const Eigen::VectorXcd& z = c.roots[100];
    benchmark::DoNotOptimize(dense_log_derivative(c, c.k[100], z[static_cast<Eigen::Index>(i)] * 1.001, Q, Qp));
    i = (i + 1) % static_cast<std::size_t>(z.size());
  }
}

/// Route (a) end to end: from the dense roots at k_i, Ehrlich–Aberth to the roots at k_{i+s}
/// (s = st.range(1) grid steps of 0.1: s = 1 is the 10^4-point grid).
void BM_ArrowAberthStep(benchmark::State& st) {
  const Case& c = pick(st);
  const Arrow a = arrow_of(c);
  const auto stride = static_cast<std::size_t>(st.range(1));
  const std::size_t n_steps = c.k.size() - stride;
  std::vector<char> done(static_cast<std::size_t>(c.roots[0].size()));
  Eigen::VectorXcd z;
  std::size_t i = 0;
  double evals = 0, iters = 0;
  for (auto _ : st) {
    z = c.roots[i];
    evals += aberth(a, c.k[i + stride], z, done);
    iters += 1;
    benchmark::DoNotOptimize(z.data());
    i = (i + 97) % n_steps;
  }
  st.counters["evals_per_gain"] = evals / iters;
  // accuracy and tracking over a sample of steps: nearest dense root of every Aberth root
  double dev = 0;
  int mismatched = 0;
  for (std::size_t s = 0; s < n_steps; s += 211) {
    z = c.roots[s];
    aberth(a, c.k[s + stride], z, done);
    const Eigen::VectorXcd& ref = c.roots[s + stride];
    std::vector<char> hit(static_cast<std::size_t>(ref.size()), 0);
    for (Eigen::Index j = 0; j < z.size(); ++j) {
      Eigen::Index best = 0;
      (ref.array() - z[j]).abs().minCoeff(&best);
      hit[static_cast<std::size_t>(best)] = 1;
      dev = std::max(dev, std::abs(ref[best] - z[j]) / std::abs(ref[best]));
    }
    mismatched += static_cast<int>(std::count(hit.begin(), hit.end(), 0));
  }
  st.counters["max_rel_dev"] = dev;
  st.counters["mismatched"] = mismatched;
}

}  // namespace

BENCHMARK(BM_WalkerQepValues)->Arg(48)->Arg(96)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EigenSolverCompanion)->Arg(48)->Arg(96)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HessenbergReduction)->Arg(48)->Arg(96)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArrowNewtonCorrection)->Arg(48)->Arg(96)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseNewtonCorrection)->Arg(48)->Arg(96)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArrowAberthStep)->Args({48, 1})->Args({48, 10})->Args({96, 1})->Args({96, 10})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
