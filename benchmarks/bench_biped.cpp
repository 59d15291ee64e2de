// benchmarks/bench_biped.cpp — the reduced Euler-angle equations (4.7) of the comfortable gait
// (biped.md §9, §10): one half step τ ∈ [0, 2] of (θ, ψ) by the Taylor axis integrator
// (walker/biped/reduced_model.hpp) against the named peer CVODE Adams (rtol 1e-12) on the Euler
// angles, and the whole natural-periodic-solution search (Newton on the half-period residual).
// Case: n0 = n1 = 1, K0 = 2 at the natural l_y⁰, start θ0 = 0.1, ψ0 = 0.05.
//
// Counter achieved_error — max |Δθ|, |Δψ| at τ = 2 (periodic search: max |Δl_y⁰|, |Δψ0|)
// against the reference: the Taylor integrator refined (rho_max 0.25, tolerance 1e-20), itself
// checked against CVODE Adams rtol 1e-14 (counter reference_vs_cvode14).
#include "biped_reference.hpp"

#include <walker/biped.hpp>
#include <walker/ode/integrator.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace {

using namespace walker::biped;

constexpr double kTheta0 = 0.1, kPsi0 = 0.05;

ReducedParams natural_params() {
  static const ReducedParams p = find_periodic_gait(1.0, 1.0, 2.0).params;
  return p;
}

TaylorOptions fine() {
  TaylorOptions o;
  o.rho_max = 0.25;
  o.tolerance = 1e-20;
  return o;
}

/// (θ, ψ) at τ = 2 by the refined Taylor integrator.
Eigen::Vector2d reference_half_step() {
  const AxisAngles a =
      angles_from_axis(propagate_axis(natural_params(), 0, 2, axis_from_angles(kTheta0, kPsi0),
                                      fine()));
  return {a.theta, a.psi};
}

/// CVODE Adams on the (θ, ψ) lines of (4.7), [0, 2].
walker::ode::Integrator cvode_theta_psi(double rtol, double atol) {
  walker::ode::IntegratorOptions o;
  o.method = walker::ode::Method::Adams;
  o.rtol = rtol;
  o.atol = atol;
  o.max_steps = 1000000;
  const ReducedParams p = natural_params();
  return walker::ode::Integrator(
      2,
      [p](double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
        const Eigen::Vector3d r = reduced_rhs(t, Eigen::Vector3d(y[0], y[1], 0.0), p);
        dy[0] = r[0];
        dy[1] = r[1];
      },
      o);
}

double cvode_error(double rtol, double atol) {
  const auto I = cvode_theta_psi(rtol, atol);
  const Eigen::VectorXd y =
      I.solve(0.0, Eigen::Vector2d(kTheta0, kPsi0), Eigen::Vector2d(0, 2)).y_final;
  return (y - reference_half_step()).cwiseAbs().maxCoeff();
}

void BM_half_step_taylor(benchmark::State& state) {
  const ReducedParams p = natural_params();
  const Eigen::Vector3d e0 = axis_from_angles(kTheta0, kPsi0);
  Eigen::Vector3d e;
  for (auto _ : state) {
    e = propagate_axis(p, 0.0, 2.0, e0);
    benchmark::DoNotOptimize(e);
  }
  const AxisAngles a = angles_from_axis(e);
  state.counters["achieved_error"] =
      (Eigen::Vector2d(a.theta, a.psi) - reference_half_step()).cwiseAbs().maxCoeff();
  state.counters["reference_vs_cvode14"] = cvode_error(1e-14, 1e-16);
}
BENCHMARK(BM_half_step_taylor)->Unit(benchmark::kMicrosecond);

void BM_half_step_taylor_with_sensitivities(benchmark::State& state) {
  const ReducedParams p = natural_params();
  HalfPeriodResidual r;
  for (auto _ : state) {
    r = half_period_residual(p, kTheta0, kPsi0);
    benchmark::DoNotOptimize(r);
  }
  const AxisAngles a = angles_from_axis(r.e2);
  state.counters["achieved_error"] =
      (Eigen::Vector2d(a.theta, a.psi) - reference_half_step()).cwiseAbs().maxCoeff();
}
BENCHMARK(BM_half_step_taylor_with_sensitivities)->Unit(benchmark::kMicrosecond);

void BM_half_step_cvode_adams(benchmark::State& state) {
  const auto I = cvode_theta_psi(1e-12, 1e-14);
  const Eigen::Vector2d y0(kTheta0, kPsi0), times(0, 2);
  Eigen::VectorXd y;
  long steps = 0;
  for (auto _ : state) {
    const auto s = I.solve(0.0, y0, times);
    y = s.y_final;
    steps = s.stats.steps;
    benchmark::DoNotOptimize(y);
  }
  state.counters["achieved_error"] = (y - reference_half_step()).cwiseAbs().maxCoeff();
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_half_step_cvode_adams)->Unit(benchmark::kMicrosecond);

void periodic_search(benchmark::State& state, PeriodicMethod m) {
  PeriodicOptions o;
  o.tolerance = 1e-12;
  o.method = m;
  PeriodicOptions ref_o;
  ref_o.tolerance = 1e-14;
  ref_o.taylor = fine();
  const PeriodicGait ref = find_periodic_gait(1.0, 1.0, 2.0, kTheta0, ref_o);
  PeriodicGait g;
  for (auto _ : state) {
    g = find_periodic_gait(1.0, 1.0, 2.0, kTheta0, o);
    benchmark::DoNotOptimize(g);
  }
  state.counters["achieved_error"] =
      std::max(std::abs(g.ly0() - ref.ly0()), std::abs(g.psi0 - ref.psi0));
  state.counters["iterations"] = g.iterations;
  state.counters["residual"] = g.residual;
  // the residual of the found (l_y⁰, ψ0) by CVODE Adams rtol 1e-14 on the Euler angles
  const Eigen::MatrixXd y = walker_test::cvode_reduced(
      g.params, Eigen::Vector3d(kTheta0, g.psi0, 0), Eigen::Vector2d(0, 2), 1e-14, 1e-16);
  state.counters["cvode14_residual"] =
      std::max(std::abs(y(1, 0) - kTheta0), std::abs(y(1, 1) + g.psi0));
}

void BM_periodic_search_newton(benchmark::State& state) {
  periodic_search(state, PeriodicMethod::Newton);
}
BENCHMARK(BM_periodic_search_newton)->Unit(benchmark::kMicrosecond);

void BM_periodic_search_fixed_point(benchmark::State& state) {
  periodic_search(state, PeriodicMethod::FixedPoint);
}
BENCHMARK(BM_periodic_search_fixed_point)->Unit(benchmark::kMicrosecond);

/// The 3-D balancer (walker/biped/balancer_simulate.hpp) over one period T of the comfortable
/// gait, from the reduced natural solution's state (the link of biped.md §10), CVODE Adams at
/// rtol = state.range(0) exponent; achieved error: max |Δθ|, |Δψ| at T against the reduced
/// model (Taylor, refined).
void BM_balancer_one_period(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const ReducedParams p = natural_params();
  // n0 = n1 = 1, K0 = 2 from M = 70 kg, g = 9.81, V = 1.2 m/s, T = 1.2 s
  const double M = 70, g = 9.81, V = 1.2, T = 1.2, T0 = T / 4, P = M * g;
  const double A = P * V * T0 * T0 * T0, C = A / 2, y0 = A / (P * T0 * T0);
  const Body body = Body::symmetric(M, g, A, C);
  ComfortableGaitSpec gs;
  gs.V = V;
  gs.T = T;
  gs.y0 = y0;
  gs.steps = 3;
  const FootprintTrack track = comfortable_gait_track(gs);
  const SuspensionTrajectory traj = comfortable_line(0, 0.9, V);
  const Eigen::Vector3d L0(-P * y0 * T0, P * V * T0 * T0 * (p.ly0 + 1.0 / 3), 0);
  const BalancerState x0 = BalancerState::from_momentum(body, rotation_from_euler(kPsi0, kTheta0, 0), L0);
  BalancerOptions o;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;
  BalancerMotion m;
  for (auto _ : state) {
    m = simulate_balancer(body, traj, track, x0, Eigen::Vector2d(0, T), o);
    benchmark::DoNotOptimize(m);
  }
  const AxisAngles ref = angles_from_axis(propagate_axis(p, 0, 4, axis_from_angles(kTheta0, kPsi0), fine()));
  state.counters["achieved_error"] = std::max(std::abs(m.euler(1, 1) - ref.theta), std::abs(m.euler(0, 1) - ref.psi));
  state.counters["steps"] = static_cast<double>(m.stats.steps);
}
BENCHMARK(BM_balancer_one_period)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
