// tests/cpp/biped_reference.hpp — the reference integration of the reduced equations (4.7)
// (walker/biped/reduced_model.hpp) by CVODE Adams on the Euler angles themselves: the
// independent computation the Taylor axis integrator is checked against (tests and
// benchmarks/bench_biped.cpp).
#pragma once

#include <walker/biped/reduced_model.hpp>
#include <walker/ode/integrator.hpp>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace walker_test {

/// (θ, ψ, φ) of (4.7) at `times` (≥ 0, non-decreasing) from y0 at τ = 0, CVODE Adams with the
/// given rtol and atol; restarts at the kinks (even τ) of (4.5).
inline Eigen::MatrixXd cvode_reduced(const walker::biped::ReducedParams& p,
                                     const Eigen::Vector3d& y0, const Eigen::VectorXd& times,
                                     double rtol, double atol) {
  walker::ode::IntegratorOptions o;
  o.method = walker::ode::Method::Adams;
  o.rtol = rtol;
  o.atol = atol;
  o.max_steps = 1000000;
  walker::ode::Integrator I(
      3,
      [p](double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
        // element-wise: GCC 12 -march=native warns (array-bounds) on a fixed-to-Ref copy
        const Eigen::Vector3d r =
            walker::biped::reduced_rhs(t, Eigen::Vector3d(y[0], y[1], y[2]), p);
        dy[0] = r[0];
        dy[1] = r[1];
        dy[2] = r[2];
      },
      o);
  std::vector<double> bp;
  for (double k = 2; k < times[times.size() - 1]; k += 2) bp.push_back(k);
  return I.solve(0.0, y0, times, {}, bp).y;
}

}  // namespace walker_test
